"""The six experiments' plans with and without the robot limits (issue 11), as a markdown table.

For each experiment (1.5 / 2.0 m/s x none / 500k / 1M): the plan before issue 11 (most robust,
template only, cubic Hermite recirculation), the most robust plan within the robot limits, and
the similar-ICs plan the experiment files use; plus the peak recirculation speed of the old
plans, of the new ones and what the cubic Hermite would need on the new ones, and whether the
new plans stay feasible with the cubic Hermite alone (the shape's share of the fix).

With --simulate, the robot alone runs each old and new (similar-ICs) plan in pybullet
(hexapod_sim_node.tools.run_offline: 2 s ramp with start_duty 0.6 as tripod_gait_node, 5 s, seed of
config/sim.yaml): speed and flight fraction over the last 1.5 s, and the hips' worst lag behind
the commanded angle there, in stance and in recirculation (all six hips; open loop, no
template-to-anchor correction).

Usage: .venv/bin/python benchmarks/plan_limits.py [--atlas results/atlas.json] [--robot config/robot.yaml]
       [--simulate]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

EXPERIMENTS = (('rslip', 'none'), ('tdr_500k', '500k'), ('tdr_1m', '1M'))
SPEEDS = (1.5, 2.0)


def _row(name: str, label: str, plan: Any, report: Any) -> str:
    fp = plan.fixed_point
    checks = {c.name: c for c in report.checks}
    return (f'| {name} | {label} | {math.degrees(fp.beta):.2f} | {math.degrees(fp.alpha):.2f} | '
            f'{fp.v * plan.robot.speed_scale:.3f} | {fp.params.tau:.3f} | {plan.period_s * 1e3:.1f} | '
            f'{100 * fp.flight_fraction:.1f} | {report.recirculation_shape:g} | '
            f'{report.peak_recirculation_speed:.1f} | {report.peak_recirculation_speed_hermite:.1f} | '
            f'{checks["hip_speed"].margin:.2f} | {checks["hip_torque"].margin:.2f} | '
            f'{checks["hip_torque_loaded"].margin:.2f} | {checks["friction"].demand:.2f} |')


def simulate(plan: Any, damper: str, robot_yaml: Path) -> str:
    """Speed, flight fraction and hip lag of the robot alone on ``plan`` (module docstring)."""
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.tools.run_offline import run_gait
    from tdrslip_core.planning.gait import TRIPOD_COLUMNS, WALK_START_DUTY, TripodGait, plan_from_fixed_point

    model_plan, _ = plan_from_fixed_point(plan.fixed_point, plan.robot, plan_id=1,
                                          recirculation_shape=plan.recirculation_shape)
    gait = TripodGait(model_plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY)
    run = run_gait(gait, 5.0, robot=load_robot_config(robot_yaml).with_damper(damper), record_every=5)
    if run.fault is not None:
        return f'fault: {run.fault}'
    w = run.window(3.5, 5.0)
    lag = np.abs(run.hip_q_ref[w] - run.hip_q[w])
    stance = np.empty(lag.shape, dtype=bool)
    for x, cols in enumerate(TRIPOD_COLUMNS):
        stance[:, list(cols)] = gait.in_stance(run.t[w], 0 if x == 0 else 1)[:, None]
    speed = run.average_speed(3.5, 5.0)
    flight = run.flight_fraction(3.5, 5.0)
    return (f'{speed:.2f} m/s ({100 * (speed / plan.speed_mps - 1):+.0f} %), flight {100 * flight:.0f} % '
            f'(plan {100 * model_plan.flight_fraction:.0f} %), hip lag <= {np.max(lag[stance]):.2f} rad in '
            f'stance, {np.max(lag[~stance]):.2f} rad in recirculation')


def main() -> int:
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning import planner
    from tdrslip_ros.cli.plan import load_limits, load_robot

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, default=Path('results/atlas.json'))
    ap.add_argument('--robot', type=Path, default=Path('config/robot.yaml'))
    ap.add_argument('--simulate', action='store_true', help='run the robot alone on the old and new plans')
    args = ap.parse_args()
    atlas = Atlas.load(args.atlas)
    robot = load_robot(args.robot)
    limits = load_limits(args.robot, 1.0)
    print('| experiment | plan | beta deg | alpha deg | v m/s | tau~ | period ms | flight % | shape p '
          '| peak recirc. rad/s | cubic Hermite rad/s | margin hip speed rad/s | margin hip torque N m '
          '| margin loaded N m (soft) | friction demand |')
    print('|' + '---|' * 15)
    hermite_only = []
    sims = []
    jobs = [(s, e, d) for s in SPEEDS for e, d in EXPERIMENTS]
    for speed, stem, damper in tqdm(jobs, desc='experiments', leave=False):
        name = f'{stem}_{speed:.1f}'.replace('.', 'p') + 'mps'
        old = planner.plan_running(robot, speed, damper, atlas=atlas)
        print(_row(name, 'before (robust, no limits)', old,
                   planner.assess_limits(old.fixed_point, old.robot, limits, shapes=(2.0,))))
        for criterion in planner.CRITERIA:
            new = planner.plan_running(robot, speed, damper, atlas=atlas, limits=limits, criterion=criterion)
            if not new.ok:
                print(f'| {name} | {criterion} | refused: {new.message} |')
                continue
            print(_row(name, criterion, new, new.limits))
            if args.simulate and criterion == 'similar_ics':
                sims.append(f'{name}: before {simulate(old, damper, args.robot)}; '
                            f'similar ICs {simulate(new, damper, args.robot)}')
        herm = planner.plan_running(robot, speed, damper, atlas=atlas, limits=limits,
                                    criterion='similar_ics', shapes=(2.0,))
        hermite_only.append(f'{name}: {"ok" if herm.ok else herm.message}'
                            + (f' (period {herm.period_s * 1e3:.1f} ms, margin hip speed '
                               f'{herm.limits.check("hip_speed").margin:.2f} rad/s)' if herm.ok else ''))
    print('\nWith the cubic Hermite only (shapes = (2,)), similar ICs:')
    for line in hermite_only:
        print(f'- {line}')
    if sims:
        print('\nThe robot alone (run_offline, last 1.5 s of 5 s):')
        for line in sims:
            print(f'- {line}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
