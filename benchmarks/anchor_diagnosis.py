"""Why the robot does not run as its plan says: the issue-11 candidates, one change at a time.

Five plans of the robot's model (R-SLIP beta 88 deg with periods near 194 and 273 ms, 1M tau~ 0.5
beta 86, 1M tau~ 0.9 beta 88, 500k tau~ 0.5 beta 88), the robot alone on each (2 s ramp, start
duty 0.6, `--duration` s, measured over the last 1.5 s, 30 m runway), with config/robot.yaml
changed by `--set NAME=VALUE` (any robot.* field, e.g. rim_contact_stiffness=0 for rigid rims,
leg_mass=0.026 rim_mass=0.018 hip_kp=6 hip_kd=0.08 for 10x lighter legs, friction=3.0, or
hip_kp=300 hip_kd=2 hip_torque_limit=200 hip_speed_limit=1000 for ideal hips). Printed per plan:
plan period, flight fraction and speed; the whole-robot CoM speed; the share of samples with no
rim on the ground; the hips' RMS tracking error in the planned stance; pitch mean and peak to
peak; median rim slip (contact-point speed); the largest plate Fz / m g; the fault, if any.

Run: .venv/bin/python benchmarks/anchor_diagnosis.py [--set NAME=VALUE ...] [--duration 5]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from typing import Any

import numpy as np


def plans() -> list[tuple[str, str, Any, float]]:
    from hexapod_sim_node.robot_model import load_robot_config
    from tdrslip_core.damper import resolve_damper
    from tdrslip_core.maps.return_map import find_fixed_points
    from tdrslip_core.planning.gait import plan_from_fixed_point
    from tdrslip_ros.cli.plan import robot_params

    robot = load_robot_config()
    out = []
    for damper, tau, beta, periods in (('none', 0.0, 88, (0.194, 0.273)), ('1M', 0.5, 86, (0.127,)),
                                       ('1M', 0.9, 88, (0.118,)), ('500k', 0.5, 88, (0.156,))):
        base = robot_params(robot, c_t=resolve_damper(damper))
        rp = dataclasses.replace(base, tau=tau * base.weight * base.l0 / base.legs_in_stance)
        found = [(plan_from_fixed_point(fp, rp, plan_id=1)[0], fp.average_speed * rp.speed_scale)
                 for fp in find_fixed_points(rp.to_model(), [math.radians(beta)])
                 if fp.stability != 'unstable' and fp.stride.ok]
        for period in periods:
            plan, v = min(found, key=lambda pv: abs(pv[0].period_s - period))
            out.append((f'{damper} tau~{tau:g} beta {beta}', damper, plan, v))
    return out


def run(plan: Any, robot: Any, sim: Any, duration: float) -> dict[str, Any]:
    import pybullet as pb

    from hexapod_sim_node.world import World
    from tdrslip_core.planning.gait import TRIPOD_COLUMNS, WALK_START_DUTY, TripodGait

    gait = TripodGait(plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY)
    n = round(duration / sim.physics_step_s)
    t = (np.arange(n) + 1) * sim.physics_step_s
    cmd = gait.command(t)
    stance = [gait.in_stance(t, 0), gait.in_stance(t, 1)]
    rec: dict[str, list[object]] = {k: [] for k in ('com', 'pitch', 'rim', 'q', 'slip', 'fz')}
    fault = None
    with World(robot, sim) as w:
        links = list(range(pb.getNumJoints(w.robot, physicsClientId=w.client)))
        for i in range(n):
            w.set_hip_targets(cmd.q[i], cmd.qdot[i], cmd.effort[i])
            w.step()
            states = pb.getLinkStates(w.robot, links, computeLinkVelocity=1, physicsClientId=w.client)
            slips = []
            for cp in w._contacts:  # the rim material's speed at its contact point
                if cp[1] == w.robot and cp[3] in w._rim_leg:
                    st = states[cp[3]]
                    vp = np.array(st[6]) + np.cross(np.array(st[7]), np.array(cp[5]) - np.array(st[0]))
                    slips.append(math.hypot(vp[0], vp[1]))
            rec['slip'].append(max(slips) if slips else math.nan)
            rec['com'].append(w.center_of_mass()[0][0])
            rec['pitch'].append(w.roll_pitch()[1])
            rec['rim'].append(w.rim_in_contact.copy())
            rec['q'].append(w.hip_position.copy())
            rec['fz'].append(w.plate_wrenches(noise=False)[:, 2].sum())
            if i % 10 == 9 and (f := w.fault()) is not None:
                fault = f'{f} at {w.time:.2f} s'
                break
    a = {k: np.array(v) for k, v in rec.items()}
    m = a['com'].size
    tt = t[:m]
    win = np.flatnonzero(tt >= duration - 1.5)
    if fault is not None or win.size < 3:
        return {'fault': fault}
    i, j = win[0], win[-1]
    sel = [stance[x][:m] & (tt >= tt[i]) for x in (0, 1)]
    err = np.concatenate([a['q'][sel[x], c] - cmd.q[:m][sel[x], c]
                          for x, cols in enumerate(TRIPOD_COLUMNS) for c in cols])
    return {'v_com': (a['com'][j] - a['com'][i]) / (tt[j] - tt[i]),
            'no_contact': float(np.mean(~np.any(a['rim'][win], axis=1))),
            'track_rms': float(np.sqrt(np.mean(err**2))), 'pitch_mean': float(np.mean(a['pitch'][win])),
            'pitch_pp': float(np.ptp(a['pitch'][win])), 'slip_median': float(np.nanmedian(a['slip'][win])),
            'peak_fz_mg': float(np.max(a['fz']) / (robot.mass * sim.gravity)), 'fault': None}


def main() -> None:
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--set', nargs='*', default=[], metavar='NAME=VALUE', help='robot.* overrides')
    ap.add_argument('--duration', type=float, default=5.0)
    a = ap.parse_args()
    robot = load_robot_config()
    changes = {k: float(v) for k, v in (s.split('=', 1) for s in a.set)}
    robot = dataclasses.replace(robot, **changes)
    sim = dataclasses.replace(load_sim_config(), runway_length=30.0, runway_width=30.0)
    print(f'robot.* changes: {changes or "none"}')
    for label, damper, plan, v in plans():
        r = run(plan, robot.with_damper(damper), sim, a.duration)
        head = f'{label:22s} T {plan.period_s * 1e3:4.0f} ms FF {plan.flight_fraction:.2f} v {v:.2f} m/s |'
        if r['fault']:
            print(head, r['fault'])
            continue
        print(head, f"CoM {r['v_com']:.2f} m/s, no contact {r['no_contact']:.2f}, "
              f"tracking {r['track_rms']:.3f} rad, pitch {r['pitch_mean']:+.3f} "
              f"(p-p {r['pitch_pp']:.2f}) rad, "
              f"slip {r['slip_median']:.2f} m/s, "
              f"peak Fz {r['peak_fz_mg']:.1f} m g")


if __name__ == '__main__':
    main()
