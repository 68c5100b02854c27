"""The robot alone on the planner's six plans with each rim contact setting (issue 11's tread choice).

Per plan (1.5 / 2.0 m/s x none / 500k / 1M, from an atlas) and contact setting (rigid, 3 mm Shore
60A, 6 mm Shore 50A: benchmarks/rim_contact.py's derivation), 3 seeds with 5 mm / 0.5 deg initial
noise, 4.5 s runs on a 40 m runway: whole-robot CoM speed / flight fraction over the last 1.5 s, or
FELL. Run: .venv/bin/python benchmarks/tread_plans.py --atlas results/atlas.json
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

SETTINGS = {'rigid': (0.0, 0.0), '3mm60A': (453000.0, 51.5), '6mm50A': (221000.0, 36.0)}


def main() -> None:
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.gait import plan_from_fixed_point
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli.anchor import measure
    from tdrslip_ros.cli.plan import robot_params

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, required=True)
    a = ap.parse_args()
    robot = load_robot_config()
    atlas = Atlas.load(a.atlas)
    rp = robot_params(robot)
    plans = {}
    for damper in ('1M', '500k', 'none'):
        for speed in (1.5, 2.0):
            p = plan_running(rp, speed, damper, atlas=atlas)
            if p.ok and p.fixed_point is not None:
                plans[(damper, speed)] = (plan_from_fixed_point(p.fixed_point, p.robot, plan_id=1)[0],
                                          p.average_speed_mps)
    for name, (k, c) in SETTINGS.items():
        r = dataclasses.replace(robot, rim_contact_stiffness=k, rim_contact_damping=c)
        for (damper, speed), (plan, v) in plans.items():
            res = []
            for seed in (1, 2, 3):
                sim = dataclasses.replace(load_sim_config(), runway_length=40.0, runway_width=40.0, seed=seed,
                                          initial_position_noise=0.005, initial_angle_noise_deg=0.5)
                s = measure(plan, v, r.with_damper(damper), sim, 4.5, 1.5, '')
                res.append('FELL' if s.fault else f'{s.anchor_speed:.2f}/{s.anchor_flight_fraction:.2f}')
            print(f'{name:7s} {damper:4s} {speed:.1f} m/s T {plan.period_s * 1e3:.0f} ms: {" ".join(res)}',
                  flush=True)


if __name__ == '__main__':
    main()
