"""Time per campaign run against the physics alone of the same runs, in one process (issue 16 item 2).

    .venv/bin/python benchmarks/campaign.py [--runs 1 | --all] [--fresh-graph]
        [--atlas results/atlas.json] [--out DIR | --existing DIR] [CONFIG ...]

1. `tdrslip_ros.orchestration.campaign.run_campaign` (the fast path unless --fresh-graph; no analysis)
   into a temporary folder: each run's wall time is run_once's (graph start to every node gone).
2. The same runs' physics alone: for each run, `World` + `HipCommander` of hexapod_sim_node with the
   run's robot and simulator parameters (config/robot.yaml, config/sim.yaml, the experiment file, its
   seed and duration) and the run's own /hip_trajectory windows read from its bag, stepped for the
   run's duration with the plate wrenches computed every step, as the node does, but nothing
   published. The body's final x is compared with the bag's last /odom (the same run: equal).
Printed: per run both times, then the ratio of the medians (goal < 3) and of the sums, and the
campaign's wall time per run against the physics alone (with --jobs > 1 the runs overlap, so a
run's own time is longer and the campaign's shorter).
--existing DIR: no campaign; step 2 for the runs of a campaign folder made before (then the two
times come from different moments of a shared machine: say so when quoting the ratio).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from hexapod_sim_node.robot_model import _flatten, robot_config_from_params  # noqa: E402
from hexapod_sim_node.trajectory import HipCommander  # noqa: E402
from hexapod_sim_node.world import SimConfig, World, sim_config_from_params  # noqa: E402
from tdrslip_ros.graph import COMMAND_TOPIC, HIP_JOINTS, ODOM_TOPIC, SIM_NODE  # noqa: E402
from tdrslip_ros.orchestration.campaign import DEFAULT_JOBS, default_configs, run_campaign  # noqa: E402
from tdrslip_ros.orchestration.experiment import base_params_files, confine_this_process  # noqa: E402


def _section(path: Path, node: str, key: str | None = None) -> dict[str, Any]:
    doc = yaml.safe_load(path.read_text()) or {}
    params = (doc.get(node) or {}).get('ros__parameters') or {}
    if key is not None:
        params = params.get(key) or {}
    return _flatten(params)


def run_configs(config: Path, seed: int, duration: float) -> tuple[Any, SimConfig]:
    """The robot and simulator configuration of one run, layered as the node's params files are."""
    robot_yaml, sim_yaml = base_params_files()
    robot: dict[str, Any] = {}
    for f in (robot_yaml, sim_yaml, config):
        robot.update(_section(f, '/**', 'robot'))
        robot.update(_section(f, SIM_NODE, 'robot'))
    names = {f.name for f in dataclasses.fields(SimConfig)}
    sim: dict[str, Any] = {}
    for f in (sim_yaml, config):
        sim.update({k: v for k, v in _section(f, SIM_NODE).items() if k in names})
    sim.update(seed=seed, duration_s=duration)
    return robot_config_from_params(robot), sim_config_from_params(sim)


def bag_commands(bag: Path) -> tuple[list[tuple[np.ndarray, ...]], float | None]:
    """The run's /hip_trajectory windows (t, q, v, effort in HIP_JOINTS order) and its last /odom x."""
    from rosbags.highlevel import AnyReader

    windows: list[tuple[np.ndarray, ...]] = []
    last_x = None
    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic in (COMMAND_TOPIC, ODOM_TOPIC)]
        for conn, _, raw in reader.messages(connections=conns):
            msg = reader.deserialize(raw, conn.msgtype)
            if conn.topic == ODOM_TOPIC:
                last_x = float(msg.pose.pose.position.x)
                continue
            cols = [list(msg.joint_names).index(j) for j in HIP_JOINTS]
            t0 = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
            pts = msg.points
            # In integer ns, then seconds, as the node does (HexapodSimNode._insert): the same floats.
            t = (t0 + np.array([p.time_from_start.sec * 1_000_000_000 + p.time_from_start.nanosec
                                for p in pts], dtype=np.int64)) * 1e-9
            q = np.array([np.asarray(p.positions)[cols] for p in pts])
            v = np.array([np.asarray(p.velocities)[cols] for p in pts]) if len(pts[0].velocities) else None
            e = np.array([np.asarray(p.effort)[cols] for p in pts]) if len(pts[0].effort) else None
            windows.append((t, q, v, e))
    return windows, last_x


def physics_alone(robot: Any, sim: SimConfig, windows: list[tuple[np.ndarray, ...]]
                  ) -> tuple[float, float, str]:
    """(wall s, final body x, end) of the run's physics with its commands, nothing published."""
    cmd = HipCommander(np.array(sim.initial_hip_positions), timeout_s=sim.command_timeout_s,
                       hold_torque_limit=sim.hold_torque_limit, require_commands=sim.require_commands)
    for t, q, v, e in windows:
        cmd.trajectory.insert(t, q, v, e)
    n = round(sim.duration_s / sim.physics_step_s)
    end = 'duration reached'
    with World(robot, sim) as world:
        wall0 = time.perf_counter()
        for i in range(n):
            sp = cmd.setpoint(world.time, world.hip_position)
            world.set_hip_targets(sp.position, sp.velocity, sp.effort, sp.torque_limit)
            world.step()
            world.plate_wrenches()
            if (i + 1) % 10 == 0 or i + 1 == n:
                fault = world.fault()
                if fault:
                    end = fault
                    break
        wall = time.perf_counter() - wall0
        return wall, float(world.base_position[0]), end


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('configs', nargs='*', type=Path)
    g = parser.add_mutually_exclusive_group()
    g.add_argument('--runs', type=int, default=1, help='runs per experiment (default 1)')
    g.add_argument('--all', action='store_true', help="every experiment's 5 runs")
    parser.add_argument('--fresh-graph', action='store_true',
                        help='the old path: every node from its executable')
    parser.add_argument('--atlas', type=Path, default=REPO / 'results/atlas.json')
    parser.add_argument('--out', type=Path, default=None, help='campaign folder (default: a temporary one)')
    parser.add_argument('--existing', type=Path, default=None, help='a finished campaign folder: no campaign')
    parser.add_argument('--jobs', type=int, default=DEFAULT_JOBS,
                        help=f'runs at once on the fast path (default {DEFAULT_JOBS}, as the CLI)')
    args = parser.parse_args(argv)
    configs = args.configs or default_configs()
    out = args.existing or args.out or Path(tempfile.mkdtemp(prefix='bench_campaign_'))
    t0 = time.perf_counter()
    if args.existing is None:
        confine_this_process()  # the observer on the runs' DDS profile, as `tdrslip campaign run` does
        result = run_campaign(configs, out, runs=None if args.all else args.runs, all_runs=args.all,
                              atlas=args.atlas, fresh_graph=args.fresh_graph, jobs=args.jobs,
                              progress=lambda s: print(s, file=sys.stderr))
        outcomes = [(o.run_dir, o.experiment, o.run, o.status, o.wall_time_s) for o in result.outcomes]
    else:
        outcomes = []
        for run_dir in sorted(out.glob('*/run_*')):
            rec = json.loads((run_dir / 'run.json').read_text())
            outcomes.append((run_dir, rec['experiment'], rec['run'], rec['status'], rec['wall_time_s']))
    campaign_wall = time.perf_counter() - t0
    rows = []
    for run_dir, experiment, k, status, run_wall in outcomes:
        rec = json.loads((run_dir / 'run.json').read_text())
        windows, odom_x = bag_commands(run_dir / 'bag')
        robot, sim = run_configs(Path(rec['config']), int(rec['seed']), float(rec['duration_s']))
        wall, x, end = physics_alone(robot, sim, windows)
        rows.append((run_wall, wall))
        same = 'same x' if odom_x is not None and abs(x - odom_x) < 1e-9 else f'x {x:.4f} vs bag {odom_x}'
        print(f'{experiment:<16} run {k}: {status:<6} run {run_wall:6.2f} s, physics alone '
              f'{wall:5.2f} s ({end}; {same}), ratio {run_wall / wall:5.2f}')
    runs = [r[0] for r in rows]
    phys = [r[1] for r in rows]
    path = ('runs of ' + str(out) if args.existing else 'fresh graph' if args.fresh_graph
            else 'fast path (zygote, shared planner index)')
    mr, mp = statistics.median(runs), statistics.median(phys)
    print(f'{len(rows)} runs, {path}: per run median {mr:.2f} s, physics alone median '
          f'{mp:.2f} s: ratio of medians {mr / mp:.2f}'
          f' (goal < 3), of sums {sum(runs) / sum(phys):.2f}; campaign wall {campaign_wall:.1f} s '
          f'(atlas given, no analysis)')
    if args.existing is None:  # with runs at once a run's own wall time is longer, the campaign shorter
        print(f'campaign wall per run {campaign_wall / len(rows):.2f} s ({args.jobs} at once): '
              f'ratio to the physics alone {campaign_wall / sum(phys):.2f}')
    if args.out is None and args.existing is None:
        shutil.rmtree(out, ignore_errors=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
