"""Open-loop error of the robot alone on the planner's plans, without and with the anchor correction.

For each of the paper's six requests (1.5 and 2.0 m/s x none / 500k / 1M): the planner's plan at
the requested speed, and the plan at the anchor-corrected template speed
(tdrslip_core.planning.anchor.template_speed_for with the identified model); the robot alone runs each
(tdrslip anchor identify's measurement: 2 s ramp, whole-robot CoM speed and flight fraction over
the last `--window` s of `--duration`, long runway). Printed per request: plan period, plan flight
fraction, anchor speed and its error against the request, anchor flight fraction.

Run: .venv/bin/python benchmarks/anchor_correction.py --atlas results/atlas.json
       [--anchor config/anchor.yaml]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path
from typing import Any


def main() -> None:
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.anchor import AnchorError, template_speed_for
    from tdrslip_core.planning.gait import plan_from_fixed_point
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli.anchor import default_path, load_model, measure
    from tdrslip_ros.cli.plan import robot_params

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, required=True)
    ap.add_argument('--anchor', type=Path, default=None)
    ap.add_argument('--duration', type=float, default=5.0)
    ap.add_argument('--window', type=float, default=1.5)
    ap.add_argument('--dampers', default='none,500k,1M')
    ap.add_argument('--iterations', type=int, default=4, help='of the speed correction (each plans once)')
    a = ap.parse_args()
    robot = load_robot_config()
    sim = dataclasses.replace(load_sim_config(), runway_length=40.0, runway_width=40.0)
    atlas = Atlas.load(a.atlas)
    models = load_model(a.anchor or default_path())
    rp = robot_params(robot)

    cache: dict[tuple[float, str], Any] = {}

    def plan_at(v: float, damper: str) -> Any:
        key = (round(v, 4), damper)
        if key not in cache:
            p = plan_running(rp, v, damper, atlas=atlas)
            cache[key] = p if p.ok and p.fixed_point is not None else None
        return cache[key]

    def times(v: float, damper: str) -> tuple[float, float] | None:
        p = plan_at(v, damper)
        return None if p is None else (p.stance_s, p.flight_s)

    print('request            | plan: v_t m/s  T ms  FF   | anchor m/s  err %  FF   | predicted rho  FF')
    for damper in a.dampers.split(','):
        model = models.for_setting(damper)
        for speed in (1.5, 2.0):
            rows = []
            try:
                v_t, _ = template_speed_for(speed, lambda v, d=damper: times(v, d), model,
                                            iterations=a.iterations, rtol=5e-3)
            except AnchorError as exc:
                v_t = None
                print(f'{damper:4s} {speed:.1f} m/s: no corrected plan ({exc})')
            for label, v in (('open loop', speed), ('corrected', v_t)):
                if v is None:
                    continue
                p = plan_at(v, damper)
                if p is None:
                    print(f'{damper:4s} {speed:.1f} {label}: no plan at {v:.3f} m/s')
                    continue
                plan, _ = plan_from_fixed_point(p.fixed_point, p.robot, plan_id=1)
                s = measure(plan, p.average_speed_mps, robot.with_damper(damper), sim, a.duration, a.window,
                            label)
                pr = model.predict(plan.stance_s, plan.flight_s, p.average_speed_mps,
                                   beta_deg=math.degrees(plan.beta), tau=p.fixed_point.params.tau)
                err = 100 * (s.anchor_speed / speed - 1)
                rows.append(f'{damper:4s} {speed:.1f} {label:9s} | {v:6.3f} {plan.period_s * 1e3:5.0f} '
                            f'{plan.flight_fraction:5.2f} | {s.anchor_speed:6.3f} {err:+6.1f} '
                            f'{s.anchor_flight_fraction:5.2f} | {pr.speed_ratio:6.3f} '
                            f'{pr.flight_fraction:5.2f}{"" if s.fault is None else "  " + s.fault}')
            print('\n'.join(rows), flush=True)


if __name__ == '__main__':
    main()
