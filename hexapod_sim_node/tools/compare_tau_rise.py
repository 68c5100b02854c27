"""Does the robot track its plan better when the model's torque is ramped (tau_rise)?

The robot alone (``run_offline``, no ROS) runs the plan for each requested speed and damper,
planned once with the torque built at touchdown (tau_rise 0) and once per given rise time,
in two ways: 'replanned', the planner's choice for the same request with that tau_rise
(another fixed point: the ramp moves the stable set), and 'same branch', the tau_rise-0 fixed
point itself (same c, tau, beta) continued by Newton to that tau_rise (it then runs slower).
The gait's stance feedforward follows the plan's torque profile. Protocol of issue 11: a 2 s
start-up ramp (start_duty 0.6), speed over the last 1.5 s of a 5 s run (body displacement),
flight fraction over the same window (no rim touching anything), ``--seeds`` seeds of the
simulator's initial-pose noise each (5 mm / 0.5 deg). The runway is widened as in
test_sim_running (nothing steers the robot). Prints one table; ``--json`` writes the rows.

    .venv/bin/python -m hexapod_sim_node.tools.compare_tau_rise --atlas results/atlas.json \\
        [--speed 1.5,2.0] [--damper 1M,500k] [--tau-rise-s 0.012,0.03] [--seeds 3]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

RAMP_S = 2.0
START_S = 0.3
DURATION_S = 5.0
WINDOW_S = 1.5


def _floats(text: str, name: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(',') if x.strip()]
    except ValueError:
        msg = f'{name}: {text!r} is not a comma list of numbers'
        raise SystemExit(f'compare_tau_rise: error: {msg}') from None
    if not values or not all(math.isfinite(v) and v >= 0.0 for v in values):
        raise SystemExit(f'compare_tau_rise: error: {name}: {text!r} needs finite numbers >= 0')
    return values


def _continued(fp: Any, tau_rise: float) -> Any:
    """The fixed point ``fp`` continued in tau_rise (dimensionless) at fixed c, tau, beta."""
    from tdrslip_core.maps.return_map import fixed_point_at, newton_refine

    steps = max(1, math.ceil((tau_rise - fp.params.tau_rise) / 0.05))
    v, a = fp.v, fp.alpha
    for i in range(1, steps + 1):
        x = fp.params.tau_rise + (tau_rise - fp.params.tau_rise) * i / steps
        res = newton_refine(fp.params.replace(tau_rise=x), fp.beta, v, a)
        if res is None:
            return None
        v, a = res[0], res[1]
    return fixed_point_at(fp.params.replace(tau_rise=tau_rise), fp.beta, v, a)


def run_case(atlas: Any, speed: float, damper: str, tau_rise_s: float, seeds: int,
             mode: str) -> dict[str, Any]:
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.tools.run_offline import run_gait
    from hexapod_sim_node.world import load_sim_config
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.gait import TripodGait, plan_from_fixed_point
    from tdrslip_ros.cli.plan import load_robot

    robot0 = load_robot(None)
    row: dict[str, Any] = {'speed_mps': speed, 'damper': damper, 'tau_rise_s': tau_rise_s, 'mode': mode}
    plan = plan_running_for(robot0, speed, damper, atlas, tau_rise_s if mode == 'replanned' else 0.0)
    row['ok'] = plan.ok
    if not plan.ok or plan.fixed_point is None:
        row['reason'] = plan.message
        return row
    fp, rb = plan.fixed_point, plan.robot
    if mode == 'same branch' and tau_rise_s > 0.0:
        fp = _continued(fp, tau_rise_s / rb.time_scale)
        if fp is None or fp.stability == 'unstable':
            row.update(ok=False, reason='the branch ends or turns unstable before this tau_rise')
            return row
        rb = RobotParams.from_model(fp.params, mass=rb.mass, l0=rb.l0, legs_in_stance=rb.legs_in_stance,
                                    g=rb.g)
    model_plan, _ = plan_from_fixed_point(fp, rb, plan_id=1)
    row.update(plan_speed_mps=fp.average_speed * rb.speed_scale, plan_flight=fp.flight_fraction,
               period_s=fp.period * rb.time_scale, beta_deg=math.degrees(fp.beta), tau=fp.params.tau,
               stability=fp.stability)
    base = load_sim_config()
    robot = load_robot_config().with_damper(damper)
    speeds, flights, faults = [], [], []
    for seed in range(seeds):
        sim = dataclasses.replace(base, runway_width=4.0, runway_length=12.0, plate_width=(3.9, 3.9),
                                  seed=seed, initial_position_noise=0.005, initial_angle_noise_deg=0.5)
        gait = TripodGait(model_plan, start_s=START_S, ramp_s=RAMP_S, start_duty=0.6)
        run = run_gait(gait, DURATION_S, robot=robot, sim=sim, record_every=2)
        if run.fault is not None:
            faults.append(run.fault)
            continue
        speeds.append(run.average_speed(DURATION_S - WINDOW_S, DURATION_S))
        flights.append(run.flight_fraction(DURATION_S - WINDOW_S, DURATION_S))
    row.update(runs=seeds, faults=faults, robot_speed_mps=speeds, robot_flight=flights)
    if speeds:
        row['speed_error'] = float(np.mean(speeds)) / row['plan_speed_mps'] - 1.0
        row['flight_error_pp'] = 100.0 * (float(np.mean(flights)) - fp.flight_fraction)
    return row


def plan_running_for(robot: Any, speed: float, damper: str, atlas: Any, tau_rise_s: float) -> Any:
    from tdrslip_core.planning.planner import plan_running

    return plan_running(robot, speed, damper, atlas=atlas, tau_rise=tau_rise_s)


def main(argv: list[str] | None = None) -> int:
    from tqdm import tqdm

    from tdrslip_core.maps.atlas import Atlas, AtlasError

    ap = argparse.ArgumentParser(prog='compare_tau_rise', description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, required=True, help='atlas (tdrslip atlas), tau_rise 0 or any')
    ap.add_argument('--speed', default='1.5,2.0', help='requested speeds, m/s')
    ap.add_argument('--damper', default='1M,500k', help='damper settings, comma list')
    ap.add_argument('--tau-rise-s', default='0.012,0.03', help='torque rise times besides 0, s')
    ap.add_argument('--seeds', type=int, default=3)
    ap.add_argument('--json', type=Path, default=None, help='write the rows here')
    args = ap.parse_args(argv)
    try:
        atlas = Atlas.load(args.atlas)
    except AtlasError as exc:
        print(f'compare_tau_rise: error: --atlas: {exc}', file=sys.stderr)
        return 2
    if args.seeds < 1:
        print(f'compare_tau_rise: error: --seeds: {args.seeds} must be >= 1', file=sys.stderr)
        return 2
    rises = _floats(args.tau_rise_s, '--tau-rise-s')
    requests = [(s, d) for d in args.damper.split(',') for s in _floats(args.speed, '--speed')]
    variants = [(0.0, 'replanned'), *((t, m) for m in ('replanned', 'same branch') for t in rises)]
    cases = [(s, d, t, m) for s, d in requests for t, m in variants]
    rows = [run_case(atlas, s, d.strip(), t, args.seeds, m)
            for s, d, t, m in tqdm(cases, desc='plans', unit='plan', file=sys.stderr)]
    print('| damper | m/s | tau_rise ms | plan | plan m/s | plan period ms | plan flight % | '
          'robot m/s (runs ok) | speed vs plan | robot flight % | flight vs plan (pp) |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        what = 'tau_rise 0' if r['tau_rise_s'] == 0.0 else r['mode']
        if not r['ok']:
            print(f"| {r['damper']} | {r['speed_mps']:g} | {1e3 * r['tau_rise_s']:.0f} | {what} | "
                  f"no plan: {r['reason']} |")
            continue
        sp = r['robot_speed_mps']
        runs = f"{np.mean(sp):.2f} ({len(sp)} of {r['runs']})" if sp else f"fell (0 of {r['runs']})"
        err = f"{100 * r['speed_error']:+.0f} %" if sp else '-'
        fl = f"{100 * np.mean(r['robot_flight']):.0f}" if sp else '-'
        ferr = f"{r['flight_error_pp']:+.0f}" if sp else '-'
        print(f"| {r['damper']} | {r['speed_mps']:g} | {1e3 * r['tau_rise_s']:.0f} | {what} | "
              f"{r['plan_speed_mps']:.2f} | {1e3 * r['period_s']:.0f} | {100 * r['plan_flight']:.0f} | "
              f"{runs} | {err} | {fl} | {ferr} |")
    if args.json is not None:
        args.json.write_text(json.dumps(rows, indent=1) + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
