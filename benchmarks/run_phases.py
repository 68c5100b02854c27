"""Where the wall time of one experiment run goes (issue 16 item 1).

    .venv/bin/python benchmarks/run_phases.py [--config config/experiments/tdr_1m_2p0mps.yaml]
        [--runs 2] [--atlas results/atlas.json] [--warm]

Runs `tdrslip_ros.orchestration.experiment.run_once` (the campaign's path) and cuts each run's wall time
into phases from the orchestrator's progress lines (time-stamped here) and the nodes' own log lines
(rcutils stamps them with the wall time):
- start-up of the first three nodes (process, the ROS wheels' re-exec, imports, rclpy.init, the node's
  construction) up to the graph check passing (every node on the graph, the recorder subscribed);
- the planner's start (process, imports, atlas load, index, first plan) up to its plan on the graph;
- from the plan to the simulator leaving t = 0 (the gait node's first windows);
- the simulated duration (the simulator's "running from" to "run ended" lines);
- the end: the final status, SIGINT to every node, each exiting (the recorder closing its bag).
The import cost of each node module alone (a fresh interpreter, `import <module>`, minus a bare
interpreter) is printed as well. Medians over the runs. --warm: the campaign's fast path (the nodes
forked from one zygote, the planners sharing their atlas index: tdrslip_ros.orchestration.zygote).
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from tdrslip_ros.orchestration.experiment import (  # noqa: E402
    confine_this_process,
    load_experiment,
    run_once,
    with_params,
)
from tdrslip_ros.orchestration.zygote import Zygote  # noqa: E402

MODULES = {'hexapod_sim_node': 'hexapod_sim_node.node', 'tripod_gait_node': 'tdrslip_ros.nodes.tripod_gait',
           'recorder_node': 'tdrslip_ros.nodes.recorder', 'planner_node': 'tdrslip_ros.nodes.planner'}
_STAMP = re.compile(r'^\[\w+\] \[(\d+\.\d+)\] \[[^\]]+\]: (.*)$')


def import_cost(module: str) -> float:
    def once(code: str) -> float:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, '-c', code], check=True, capture_output=True)
        return time.perf_counter() - t0
    bare = once('pass')
    return once(f'import {module}') - bare


def log_lines(path: Path) -> list[tuple[float, str]]:
    out = []
    for line in path.read_text(errors='replace').splitlines():
        m = _STAMP.match(line)
        if m:
            out.append((float(m.group(1)), m.group(2)))
    return out


def first(lines: list[tuple[float, str]], text: str) -> float:
    """The time of the first line holding `text`."""
    return next(t for t, s in lines if text in s)


def seconds_in(lines: list[tuple[float, str]], text: str, pattern: str) -> float:
    """A duration the node logged itself: `pattern`'s number in the first line holding `text`."""
    line = next(s for _, s in lines if text in s)
    return float(re.findall(pattern, line)[-1])


def phases(run_dir: Path, marks: dict[str, float], t0: float, t_end: float) -> dict[str, float]:
    sim = log_lines(run_dir / 'hexapod_sim_node.log')
    running, ended = first(sim, 'running from t = '), first(sim, 'run ended at t = ')
    graph = marks['graph up']
    planner = log_lines(run_dir / 'planner_node.log')
    index_s = seconds_in(planner, 'atlas index', r' in (\d+\.\d+) s')
    plan_s = seconds_in(planner, 'planned in', r'planned in (\d+\.\d+) s')
    return {
        'first three nodes up (start, imports, init, discovery, recorder subscribed)': graph - t0,
        'planner up (start, imports, atlas, index, first plan, on the graph)': marks['all up'] - graph,
        'planner up -> simulator leaves t = 0 (plan to the gait, first windows)': running - marks['all up'],
        "  of which the planner's atlas index (made, or loaded from the shared one)": index_s,
        '  of which its first plan after the index': plan_s - index_s,
        'simulated duration (physics + publishing + gait + recording)': ended - running,
        'end: final status, SIGINT, nodes exit, bag closed': t_end - ended,
        'total (run_once)': t_end - t0,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--config', type=Path, default=REPO / 'config/experiments/tdr_1m_2p0mps.yaml')
    parser.add_argument('--runs', type=int, default=2)
    parser.add_argument('--atlas', type=Path, default=REPO / 'results/atlas.json')
    parser.add_argument('--no-imports', action='store_true', help='skip the per-module import timing')
    parser.add_argument('--warm', action='store_true', help="the campaign's fast path (zygote, shared index)")
    args = parser.parse_args(argv)
    confine_this_process()  # the observer on the runs' DDS profile, as the CLIs do
    zygote = Zygote() if args.warm else None
    index_cache = Path(tempfile.mkdtemp(prefix='run_phases_index_')) if args.warm else None
    config = with_params(load_experiment(args.config), [f'planner:atlas:={args.atlas.resolve()}'])
    out = Path(tempfile.mkdtemp(prefix='run_phases_'))
    rows: list[dict[str, float]] = []
    for k in range(1, args.runs + 1):
        marks: dict[str, float] = {}

        def progress(line: str, marks: dict[str, float] = marks) -> None:
            now = time.time()
            for key, text in (('graph up', 'graph up after'), ('all up', 'nodes up after')):
                if text in line and key not in marks:
                    marks[key] = now
            print(f'{now:.3f} {line}', file=sys.stderr)

        t0 = time.time()
        result = run_once(config, k, out, progress=progress, zygote=zygote, index_cache=index_cache)
        t_end = time.time()
        print(f'run {k}: {result.status} {result.reason} {result.wall_time_s:.2f} s', file=sys.stderr)
        rows.append(phases(Path(result.run_dir), marks, t0, t_end))
    if zygote is not None:
        zygote.close()
    warm = ' (warm)' if args.warm else ''
    print(f'{config.name}, {args.runs} runs{warm}, medians (s of wall time); bags in {out}')
    for key in rows[0]:
        values = [r[key] for r in rows]
        print(f'  {key:<80} {statistics.median(values):6.2f}   ({", ".join(f"{v:.2f}" for v in values)})')
    if not args.no_imports:
        print('import of each node module alone (fresh interpreter minus a bare one):')
        for exe, module in MODULES.items():
            print(f'  {exe:<20} {import_cost(module):6.2f} s')
    return 0


if __name__ == '__main__':
    sys.exit(main())
