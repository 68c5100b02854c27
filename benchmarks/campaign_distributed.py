"""The same campaign run locally and on a Dask LocalCluster: wall times and bag verdicts.

    .venv/bin/python benchmarks/campaign_distributed.py [--workers 2] [--runs 1] [--duration 4.5]
        [--atlas results/atlas.json] [--out DIR] [CONFIG ...]

Runs `tdrslip campaign run CONFIG... --runs R -p experiment:duration_s:=D --no-analysis` twice into
DIR/local and DIR/dist, the second with --scheduler pointing at a LocalCluster of --workers worker
processes (one thread each) on 127.0.0.1, started before and not counted. Prints both wall times,
their ratio, the machine's load average before and after, and benchmarks/bag_identity.py's verdict
for every run (EQUIVALENT is what two local runs of one seed give; IDENTICAL never happens).
The default CONFIGs: the paper's six experiments. Both campaigns compete with whatever else runs on
the machine: compare the ratio, and repeat.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.prefix) / 'bin'


def _campaign(configs: list[Path], out: Path, args: argparse.Namespace, *extra: str) -> tuple[float, str]:
    cmd = [str(BIN / 'tdrslip'), 'campaign', 'run', *map(str, configs), '--runs', str(args.runs),
           '--out', str(out), '--atlas', str(args.atlas), '-p', f'experiment:duration_s:={args.duration}',
           '--no-analysis', *extra]
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.monotonic() - t0
    if r.returncode not in (0, 3):  # 3: some runs failed (a result)
        sys.exit(f'{" ".join(cmd)}: exit {r.returncode}\n{r.stderr}')
    return wall, r.stderr


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('configs', nargs='*', type=Path)
    parser.add_argument('--workers', type=int, default=2)
    parser.add_argument('--runs', type=int, default=1)
    parser.add_argument('--duration', type=float, default=4.5)
    parser.add_argument('--atlas', type=Path, default=REPO / 'results' / 'atlas.json')
    parser.add_argument('--out', type=Path, default=None)
    args = parser.parse_args()
    from distributed import LocalCluster

    configs = args.configs or sorted((REPO / 'config' / 'experiments').glob('*.yaml'))
    out = args.out or Path(tempfile.mkdtemp(prefix='campaign_distributed_'))
    for sub in ('local', 'dist'):
        shutil.rmtree(out / sub, ignore_errors=True)
    load0 = os.getloadavg()
    local_wall, _ = _campaign(configs, out / 'local', args)
    with LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, host='127.0.0.1',
                      dashboard_address=None) as cluster:
        dist_wall, _ = _campaign(configs, out / 'dist', args, '--scheduler', cluster.scheduler_address)
    load1 = os.getloadavg()
    spec = importlib.util.spec_from_file_location('bag_identity', REPO / 'benchmarks' / 'bag_identity.py')
    assert spec is not None and spec.loader is not None
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    runs = sorted(p.relative_to(out / 'local') for p in (out / 'local').glob('*/run_*'))
    verdicts = []
    for rel in runs:
        a, b = (json.loads((out / side / rel / 'run.json').read_text()) for side in ('local', 'dist'))
        verdict = tool.compare_bag_dirs(out / 'local' / rel / 'bag', out / 'dist' / rel / 'bag')[0] \
            if (out / 'dist' / rel / 'bag').is_dir() else 'MISSING'
        same = all(a.get(k) == b.get(k) for k in ('status', 'failure', 'end_reason'))
        verdicts.append(verdict)
        print(f'{rel}: bag {verdict}, run.json verdict {"same" if same else "DIFFERENT"} ({a["status"]} / '
              f'{b["status"]}), run wall {a["wall_time_s"]:.1f} s local, '
              f'{b["wall_time_s"]:.1f} s on a worker')
    print(f'{len(runs)} runs of {args.duration:g} s sim time: local campaign {local_wall:.1f} s wall, '
          f'{args.workers}-worker LocalCluster {dist_wall:.1f} s wall (ratio {dist_wall / local_wall:.2f}); '
          f'load average {load0[0]:.1f} before, {load1[0]:.1f} after; {os.cpu_count()} cores; out {out}')
    return 0 if all(v in ('IDENTICAL', 'EQUIVALENT') for v in verdicts) else 1


if __name__ == '__main__':
    sys.exit(main())
