"""Issue 11, anchor mapping: the phased recirculation (tdrslip_core.planning.recirc_phasing) of the six
experiments' plans (similar-ICs criterion, the planner's limits from config/robot.yaml): the
recirculating legs' mean vertical pull on the body during the other tripod's stance, single
against phased, and the motor demand of the phasing chosen. Results: docs/decisions.md,
"Issue 11: anchor mapping (session 4)".

Usage: .venv/bin/python benchmarks/recirc_phasing_plans.py [--atlas results/atlas.json]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

EXPERIMENTS = (('rslip_1p5mps', 'none', 1.5), ('rslip_2p0mps', 'none', 2.0), ('tdr_500k_1p5mps', '500k', 1.5),
               ('tdr_500k_2p0mps', '500k', 2.0), ('tdr_1m_1p5mps', '1M', 1.5), ('tdr_1m_2p0mps', '1M', 2.0))


def main() -> int:
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import SIM_GRAVITY as G
    from tdrslip_core.planning import planner
    from tdrslip_core.planning.gait import leg_cycle, plan_from_fixed_point
    from tdrslip_core.planning.recirc_phasing import choose_phasing
    from tdrslip_core.planning.tripods import TRIPOD_LEGS
    from tdrslip_ros.cli.plan import load_limits, load_robot

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, default=Path('results/atlas.json'))
    args = ap.parse_args()
    atlas = Atlas.load(args.atlas)
    robot = load_robot(Path('config/robot.yaml'))
    limits = load_limits(Path('config/robot.yaml'), 1.0)
    print('| experiment | plan T / T_s ms, shape p | single: peak rad/s, tripod pull m g | phased: '
          'first-flight travel deg, rate through the other stance rad/s, tripod pull m g, stall torque N m |')
    print('|---|---|---|---|')
    for name, damper, speed in EXPERIMENTS:
        new = planner.plan_running(robot, speed, damper, atlas=atlas, limits=limits, criterion='similar_ics')
        if not new.ok or new.fixed_point is None:
            print(f'| {name} | no plan: {new.message} | | |')
            continue
        plan, _ = plan_from_fixed_point(new.fixed_point, new.robot, plan_id=1,
                                        recirculation_shape=new.recirculation_shape)
        mg = robot.mass * G / TRIPOD_LEGS  # a leg's pull x 3 legs / m g
        ph = choose_phasing(plan, limits)
        single = (f'{leg_cycle(plan).peak_recirculation_speed:.1f}, '
                  f'{(ph.pull_single_n if ph else _single_pull(plan, limits)) / mg:.2f}')
        phased = ('none pulls less within the motor line: single kept' if ph is None else
                  f'{math.degrees(ph.travel_first):.0f}, {ph.rate:.1f}, {ph.pull_n / mg:.2f}, '
                  f'{ph.stall_torque:.2f}')
        timing = f'{plan.period_s * 1e3:.1f} / {plan.stance_s * 1e3:.1f}, {plan.recirculation_shape:g}'
        print(f'| {name} | {timing} | {single} | {phased} |')
    return 0


def _single_pull(plan: object, limits: object) -> float:
    import numpy as np

    from tdrslip_core.planning.gait import TWO_PI, recirculation
    from tdrslip_core.planning.recirc_phasing import mean_pull

    ts, tf = plan.stance_s, plan.flight_s  # type: ignore[attr-defined]
    h = ts + 2.0 * tf
    q, v, _ = recirculation(np.array([tf / h, (tf + ts) / h]), h, plan.q_liftoff,  # type: ignore[attr-defined]
                            plan.qdot_liftoff, plan.q_touchdown + TWO_PI,  # type: ignore[attr-defined]
                            plan.qdot_touchdown, plan.recirculation_shape)  # type: ignore[attr-defined]
    return float(mean_pull(q[0], v[0], q[1], v[1], ts, limits))  # type: ignore[arg-type]


if __name__ == '__main__':
    raise SystemExit(main())
