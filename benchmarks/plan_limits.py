"""The six experiments' plans with and without the robot limits (issue 11), as a markdown table.

For each experiment (1.5 / 2.0 m/s x none / 500k / 1M): the plan before issue 11 (most robust,
template only, cubic Hermite recirculation), the most robust plan within the robot limits, and
the similar-ICs plan the experiment files use; plus the peak recirculation speed of the old
plans, of the new ones and what the cubic Hermite would need on the new ones, and whether the
new plans stay feasible with the cubic Hermite alone (the shape's share of the fix).

Usage: .venv/bin/python benchmarks/plan_limits.py [--atlas results/atlas.json] [--robot config/robot.yaml]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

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
            f'{checks["friction"].demand:.2f} |')


def main() -> int:
    from tdrslip_core import planner
    from tdrslip_core.atlas import Atlas
    from tdrslip_ros.cli.plan import load_limits, load_robot

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, default=Path('results/atlas.json'))
    ap.add_argument('--robot', type=Path, default=Path('config/robot.yaml'))
    args = ap.parse_args()
    atlas = Atlas.load(args.atlas)
    robot = load_robot(args.robot)
    limits = load_limits(args.robot, 1.0)
    print('| experiment | plan | beta deg | alpha deg | v m/s | tau~ | period ms | flight % | shape p '
          '| peak recirc. rad/s | cubic Hermite rad/s | margin hip speed rad/s | margin hip torque N m '
          '| friction demand |')
    print('|' + '---|' * 14)
    hermite_only = []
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
        herm = planner.plan_running(robot, speed, damper, atlas=atlas, limits=limits,
                                    criterion='similar_ics', shapes=(2.0,))
        hermite_only.append(f'{name}: {"ok" if herm.ok else herm.message}'
                            + (f' (period {herm.period_s * 1e3:.1f} ms, margin hip speed '
                               f'{herm.limits.check("hip_speed").margin:.2f} rad/s)' if herm.ok else ''))
    print('\nWith the cubic Hermite only (shapes = (2,)), similar ICs:')
    for line in hermite_only:
        print(f'- {line}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
