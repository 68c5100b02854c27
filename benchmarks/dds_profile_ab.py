"""A/B of two Fast DDS profiles on warm campaign runs, alternating in one process (issue 16).

    .venv/bin/python benchmarks/dds_profile_ab.py BEFORE.xml [AFTER.xml] [--pairs 4]
        [--atlas results/atlas.json]

Runs tdr_1m_2p0mps (seed 1) through run_once with a zygote, alternating TDRSLIP_DDS_PROFILE between
BEFORE and AFTER (default: config/fastdds_loopback.xml), and prints for each run the simulated
duration (the simulator's "running from" to "run ended" log stamps), the end (its "run ended" to
run_once's return: acknowledgements, exits, bag closed) and the total, then the medians and the
ratio AFTER / BEFORE of each. Alternating cancels most of the shared machine's drifting load.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

import tdrslip_ros.orchestration.experiment as experiment  # noqa: E402
from tdrslip_ros.orchestration.zygote import Zygote  # noqa: E402

EXPERIMENT = REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml'


def _stamp(text: str, what: str) -> float:
    m = re.search(r'\[(\d+\.\d+)\] \[hexapod_sim\]: ' + what, text)
    if m is None:
        msg = f'no "{what}" line in the simulator log'
        raise SystemExit(msg)
    return float(m.group(1))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('before', type=Path)
    ap.add_argument('after', type=Path, nargs='?', default=REPO / 'config' / 'fastdds_loopback.xml')
    ap.add_argument('--pairs', type=int, default=4)
    ap.add_argument('--atlas', type=Path, default=REPO / 'results' / 'atlas.json')
    a = ap.parse_args()
    profiles = {'before': a.before.resolve(), 'after': a.after.resolve()}
    cfg = experiment.with_params(experiment.load_experiment(EXPERIMENT),
                                 [f'planner:atlas:={a.atlas.resolve()}'])
    out = Path(tempfile.mkdtemp(prefix='dds_profile_ab_'))
    res: dict[str, list[tuple[float, float, float]]] = {k: [] for k in profiles}
    with Zygote(log=out / 'zygote.log') as z:
        for rep in range(a.pairs):
            for name, prof in profiles.items():
                os.environ['TDRSLIP_DDS_PROFILE'] = str(prof)
                run_dir = out / f'{name}_{rep}'
                t0 = time.time()
                r = experiment.run_once(cfg, 1, run_dir, progress=lambda m: None, zygote=z,
                                        index_cache=out / 'index.pkl')
                t1 = time.time()
                text = (run_dir / 'run_1' / 'hexapod_sim_node.log').read_text(errors='replace')
                ended = _stamp(text, 'run ended')
                row = (ended - _stamp(text, 'running from'), t1 - ended, t1 - t0)
                res[name].append(row)
                print(f'{name:6s} {r.status}: simulated {row[0]:.2f} s, end {row[1]:.2f} s, '
                      f'total {row[2]:.2f} s', flush=True)
    med = {k: [statistics.median(x[i] for x in v) for i in range(3)] for k, v in res.items()}
    for i, what in enumerate(('simulated 4.5 s', 'end', 'total')):
        print(f'{what:16s} median before {med["before"][i]:.2f} s, after {med["after"][i]:.2f} s, '
              f'RATIO after/before {med["after"][i] / med["before"][i]:.2f}')
    print(f'bags in {out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
