"""The rims' rubber tread: contact stiffness from the tread's material, a drop test, touchdown peaks.

1. Source: a tread of thickness t and width w (Table I: 30 mm) on a rim of radius r, modelled as
   a Winkler layer of modulus E (Gent's relation from the Shore A hardness), carries
   F(d) = 4/3 (E w / t) sqrt(2 r) d^1.5 at a penetration d. Linearised at the load of one leg at
   the model's touchdown peak (9 m g over the 3 legs of a tripod): k = dF/dd there; damping from
   the rubber's loss factor eta, c = eta sqrt(k m_leg) (damping ratio eta / 2 on the leg's mass).
2. Drop test: the robot, hips held at 0, dropped from `--drop-height` onto plate 1; per rim
   setting the first impact's peak plate Fz / (m g), its duration (Fz > 0) and the rebound.
3. Running: the robot alone (run_offline) on the atlas plan at `--speed` with `--damper`; the
   median over plate touchdowns of each touchdown's peak Fz / (m g) (the model's is ~9 m g).

Run: .venv/bin/python benchmarks/rim_contact.py [--shore 60 --thickness-mm 3 --eta 0.15]
       [--atlas results/atlas.json]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path

import numpy as np

MODEL_PEAK_MG = 9.0  # the model's touchdown-to-midstance peak vertical force (issue 11), in m g


def gent_modulus(shore_a: float) -> float:
    """Young's modulus (Pa) from Shore A hardness (A. N. Gent, 1958)."""
    return 0.0981e6 * (56.0 + 7.62336 * shore_a) / (0.137505 * (254.0 - 2.54 * shore_a))


def tread_contact(shore_a: float, thickness: float, width: float, radius: float, load: float,
                  leg_mass: float, eta: float) -> tuple[float, float]:
    """(stiffness N/m, damping N s/m) of the tread, linearised at `load` (N)."""
    a = 4.0 / 3.0 * gent_modulus(shore_a) * width / thickness * math.sqrt(2.0 * radius)
    d = (load / a) ** (2.0 / 3.0)
    k = 1.5 * a * math.sqrt(d)
    return k, eta * math.sqrt(k * leg_mass)


def drop(robot, sim, height: float) -> dict[str, float]:
    from hexapod_sim_node.world import World

    cfg = dataclasses.replace(sim, initial_x=2.0)
    with World(robot, cfg) as world:
        import pybullet as pb

        pos, orn = pb.getBasePositionAndOrientation(world.robot, physicsClientId=world.client)
        pb.resetBasePositionAndOrientation(world.robot, [pos[0], pos[1], pos[2] + height], orn,
                                           physicsClientId=world.client)
        world.set_hip_targets(np.zeros(6), np.zeros(6), np.zeros(6))
        fz, z = [], []
        for _ in range(600):
            world.step()
            fz.append(world.plate_wrenches(noise=False)[:, 2].sum())
            z.append(world.base_position[2])
    f = np.array(fz) / (robot.mass * sim.gravity)
    first = int(np.argmax(f > 0.0))
    after = f[first:]
    end = int(np.argmax(after <= 0.0)) if np.any(after <= 0.0) else after.size
    return {'peak_mg': float(f.max()), 'contact_ms': end * sim.physics_step_s * 1e3,
            'static_mg': float(np.mean(f[-100:])), 'settled_z_mm': float(np.mean(z[-100:]) * 1e3)}


def touchdown_peaks(robot, sim, atlas: Path | None, speed: float, damper: str) -> tuple[float, int]:
    from hexapod_sim_node.tools.run_offline import run_gait
    from tdrslip_core.experiments.strides import segment_contacts
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.gait import WALK_START_DUTY, TripodGait, plan_from_fixed_point
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli.plan import robot_params

    rp = robot_params(robot)
    plan = plan_running(rp, speed, damper, atlas=Atlas.load(atlas) if atlas else None)
    if not plan.ok or plan.fixed_point is None:
        raise SystemExit(f'no plan at {speed} m/s with damper {damper}: {plan.message}')
    model_plan, _ = plan_from_fixed_point(plan.fixed_point, plan.robot, plan_id=1)
    gait = TripodGait(model_plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY)
    # Two long plates (1-4 m and 4-7 m) so that every touchdown of the run is measured.
    long_plates = dataclasses.replace(sim, plate_x=(2.5, 5.5), plate_y=(0.0, 0.0), plate_length=(3.0, 3.0),
                                      plate_width=(0.6, 0.6))
    run = run_gait(gait, 5.0, robot=robot.with_damper(damper), sim=long_plates)
    fz = run.plate_fz.sum(axis=1)
    w = robot.mass * sim.gravity
    c = segment_contacts(run.t, fz, on=0.2 * w, off=0.05 * w, min_gap_s=0.01, min_contact_s=0.01)
    after_ramp = c.touchdown > gait.ramp_end_s
    peaks = [fz[(run.t >= a) & (run.t <= b)].max() / w
             for a, b in zip(c.touchdown[after_ramp], c.liftoff[after_ramp], strict=True)]
    return (float(np.median(peaks)) if peaks else math.nan), len(peaks)


def main() -> None:
    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--shore', type=float, default=60.0, help='tread hardness, Shore A')
    ap.add_argument('--thickness-mm', type=float, default=3.0, help='tread thickness (mm)')
    ap.add_argument('--eta', type=float, default=0.15, help='loss factor of the rubber')
    ap.add_argument('--drop-height', type=float, default=0.03, help='m')
    ap.add_argument('--atlas', type=Path, default=None)
    ap.add_argument('--speed', type=float, default=2.0)
    ap.add_argument('--damper', default='1M')
    a = ap.parse_args()
    robot, sim = load_robot_config(), load_sim_config()
    load = MODEL_PEAK_MG * robot.mass * sim.gravity / 3.0
    k, c = tread_contact(a.shore, a.thickness_mm * 1e-3, robot.leg_width, robot.leg_r, load, robot.leg_mass,
                         a.eta)
    print(f'tread: Shore {a.shore:g}A (E = {gent_modulus(a.shore) / 1e6:.2f} MPa), {a.thickness_mm:g} mm, '
          f'eta {a.eta:g}: k = {k:.3g} N/m, c = {c:.3g} N s/m at {load:.0f} N per rim '
          f'(config: {robot.rim_contact_stiffness:.3g}, {robot.rim_contact_damping:.3g})')
    settings = {'rigid': (0.0, 0.0), 'tread': (k, c), 'config': (robot.rim_contact_stiffness,
                                                                robot.rim_contact_damping)}
    for name, (ks, cs) in settings.items():
        r = dataclasses.replace(robot, rim_contact_stiffness=ks, rim_contact_damping=cs)
        d = drop(r, sim, a.drop_height)
        peak, n = touchdown_peaks(r, sim, a.atlas, a.speed, a.damper)
        print(f'{name:7s} k {ks:9.3g} c {cs:7.3g} | drop {a.drop_height * 100:g} cm: peak '
              f'{d["peak_mg"]:5.1f} m g, first contact {d["contact_ms"]:4.0f} ms, '
              f'standing {d["static_mg"]:.2f} m g '
              f'at z {d["settled_z_mm"]:.2f} mm | running {a.damper} {a.speed:g} m/s: median touchdown peak '
              f'{peak:5.1f} m g ({n} touchdowns)')


if __name__ == '__main__':
    main()
