"""Issue 11: why the robot's ground contact per stance is shorter than the model's stance.

The robot alone (pybullet World + TripodGait, as hexapod_sim_node.tools.run_offline: 2 s ramp, start
duty 0.6, config/sim.yaml's seed) on the similar-ICs plans of the experiments, recorded every
physics step over the window [--t0, --duration] s. For every model stance of a tripod in the window
and every leg of that tripod, compared with the model's stance (plan theta(t), phi(t), Fz(t), y(t)):
- contact: the leg's rim touchdown / liftoff against the model's (ms, and % of the period);
- leg angle to the GROUND (from the world positions of the passive joint and the hip, i.e. hip
  angle + body pitch) at the model's touchdown and at the rim's liftoff, against theta(t);
- knee deflection psi = phi - phi0 (deepest), the knee spring torque 3 k_t |psi| against the model's
  k |phi - phi0|, and the rim's contact point along its 180 deg arc (the arc's end is 180 deg);
- the tripod's vertical ground force and its impulse over the stance against the model's;
- the hip height (the model's mass) and the whole-robot CoM height and vertical velocity at the
  rim's liftoff and at the model's liftoff, against the model's y, ydot;
- body pitch, pitch rate and roll (towards the middle leg's side) at the model's touchdown;
- touchdown / liftoff and hip height per leg position (front, middle, rear); legs that never touch;
- the recirculating tripod: the vertical force its hips put on its legs during the other's stance
  (the body feels the opposite), and the hips' summed torques in the flight before and in the stance.
Tests: `--set NAME=VALUE` (robot.* fields, e.g. rim_mass=0.018) and `--rim-inertia-scale S` (the
rims' inertia about their own CoM x S, mass and CoM unchanged). `--timing`: the recirculation
(tdrslip_core.planning.recirc_phasing; single = today's, phased, phased-noff, single-ff). Results:
docs/decisions.md, "Issue 11: why the robot's stance is shorter" and "Issue 11: anchor mapping
(session 4)".

Usage: .venv/bin/python benchmarks/stance_diagnosis.py [--atlas results/atlas.json]
       [--experiments tdr_1m_1p5 rslip_1p5 ...] [--duration 5] [--t0 3.5] [--set NAME=VALUE ...]
       [--rim-inertia-scale S]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

EXPERIMENTS = {'rslip_1p5': ('none', 1.5), 'rslip_2p0': ('none', 2.0), 'tdr_500k_1p5': ('500k', 1.5),
               'tdr_500k_2p0': ('500k', 2.0), 'tdr_1m_1p5': ('1M', 1.5), 'tdr_1m_2p0': ('1M', 2.0)}


def record(gait: Any, robot: Any, sim: Any, duration: float, rim_inertia_scale: float = 1.0,
           cancel_recirc_inertia: bool = False) -> dict[str, np.ndarray]:
    """Per physics step: hip / knee world positions per leg, knee angle, rim contact, per-leg
    vertical force, contact point angle along the arc, pitch, pitch rate, CoM z / vz."""
    import pybullet as pb

    from hexapod_sim_node.robot_model import leg_com_about_hip
    from hexapod_sim_node.world import World
    from tdrslip_core.planning.gait import TRIPOD_COLUMNS
    from tdrslip_ros.graph import HIP_JOINTS, KNEE_JOINTS

    n = round(duration / sim.physics_step_s)
    t = (np.arange(n) + 1) * sim.physics_step_s
    cmd = gait.command(t)
    # The test --cancel-recirc-inertia: a force on the body at each recirculating leg's hip cancels
    # the vertical inertial load of that leg's motion relative to the hip, m z_rel'' from the
    # commanded q(t) (gravity and the body's own acceleration stay): a leg massless in recirculation
    # as far as the body's vertical motion goes, the model's assumption.
    xc, zc = leg_com_about_hip(robot)
    m_leg = robot.beam_mass + robot.rim_mass
    q, qd = cmd.q, cmd.qdot
    qdd = np.gradient(qd, sim.physics_step_s, axis=0)
    z_rel = -xc * np.sin(q) + zc * np.cos(q)
    zdd_rel = (-xc * np.cos(q) - zc * np.sin(q)) * qdd - z_rel * qd**2
    recirc = np.zeros_like(q, dtype=bool)
    for x, cols in enumerate(TRIPOD_COLUMNS):
        recirc[:, list(cols)] = (~gait.in_stance(t, 0 if x == 0 else 1) & (t > gait.ramp_end_s))[:, None]
    keys = ('t', 'hip', 'knee', 'psi', 'rim', 'fz', 'arc', 'pitch', 'wy', 'comz', 'comvz', 'q', 'pz', 'roll',
            'tau')
    rec: dict[str, list[Any]] = {k: [] for k in keys}
    with World(robot, sim) as w:
        c = w.client
        names = {pb.getJointInfo(w.robot, j, physicsClientId=c)[1].decode(): j
                 for j in range(pb.getNumJoints(w.robot, physicsClientId=c))}
        beams = [names[j] for j in HIP_JOINTS]
        rims = [names[j] for j in KNEE_JOINTS]
        leg_of = {r: i for i, r in enumerate(rims)}
        centre = np.array(robot.rim_center)
        mass = np.array([pb.getDynamicsInfo(w.robot, j, physicsClientId=c)[0] for j in beams + rims])
        if rim_inertia_scale != 1.0:  # the rim's own rotary inertia only: same mass, same CoM
            for j in rims:
                diag = pb.getDynamicsInfo(w.robot, j, physicsClientId=c)[2]
                pb.changeDynamics(w.robot, j, localInertiaDiagonal=[v * rim_inertia_scale for v in diag],
                                  physicsClientId=c)
            if not record.__dict__.get('said'):
                _, com_rim = pb.getDynamicsInfo(w.robot, rims[0], physicsClientId=c)[2:4]
                d2 = float(np.sum(np.array(com_rim) ** 2))
                i_cm = pb.getDynamicsInfo(w.robot, rims[0], physicsClientId=c)[2][1]
                print(f'rim inertia about the passive joint: {i_cm + mass[6] * d2:.3e} kg m^2 '
                      f'(of which about its CoM {i_cm:.3e}, scaled by {rim_inertia_scale:g})')
                record.__dict__['said'] = True
        for i in range(n):
            w.set_hip_targets(cmd.q[i], cmd.qdot[i], cmd.effort[i])
            if cancel_recirc_inertia and rec['hip']:
                for leg in np.flatnonzero(recirc[i]):
                    pb.applyExternalForce(w.robot, -1, [0.0, 0.0, float(m_leg * zdd_rel[i, leg])],
                                          list(rec['hip'][-1][leg]), pb.WORLD_FRAME, physicsClientId=c)
            w.step()
            st = pb.getLinkStates(w.robot, beams + rims, computeForwardKinematics=1, computeLinkVelocity=1,
                                  physicsClientId=c)
            vz = mass * np.array([s[6][2] for s in st])
            rec['pz'].append(vz[:6] + vz[6:])  # each leg's vertical momentum (beam + rim)
            hip = np.array([s[4] for s in st[:6]])
            knee = np.array([s[4] for s in st[6:]])
            fz = np.zeros(6)
            arc = np.full(6, np.nan)
            for cp in w._contacts:  # the ground's vertical force on each rim
                if cp[1] != w.robot or cp[3] not in leg_of:
                    continue
                leg = leg_of[cp[3]]
                fz[leg] += cp[9] * cp[7][2] + cp[10] * cp[11][2] + cp[12] * cp[13][2]
                # where on the rim: angle from the arc's start (the passive joint), rim frame
                rot = np.array(pb.getMatrixFromQuaternion(st[6 + leg][5])).reshape(3, 3)
                p = rot.T @ (np.array(cp[5]) - knee[leg]) - centre
                a0 = math.atan2(-math.cos(robot.phi0), -math.sin(robot.phi0))
                arc[leg] = math.degrees((math.atan2(p[2], p[0]) - a0) % (2 * math.pi))
            com, vcom = w.center_of_mass()
            rec['t'].append(w.time)
            rec['hip'].append(hip)
            rec['knee'].append(knee)
            rec['psi'].append(w.knee_position.copy())
            rec['rim'].append(w.rim_in_contact.copy())
            rec['fz'].append(fz)
            rec['arc'].append(arc)
            rec['roll'].append(w.roll_pitch()[0])
            rec['pitch'].append(w.roll_pitch()[1])
            rec['wy'].append(w.base_angular_velocity[1])
            rec['comz'].append(com[2])
            rec['comvz'].append(vcom[2])
            rec['q'].append(w.hip_position.copy())
            rec['tau'].append(w.hip_effort.copy())
            if i % 10 == 9 and (f := w.fault()) is not None:
                raise RuntimeError(f'{f} at {w.time:.2f} s')
    return {k: np.array(v) for k, v in rec.items()}


def analyse(name: str, plan: Any, pred: Any, stance: Any, robot: Any, gait: Any, a: dict[str, np.ndarray],
            t0: float, g: float) -> list[str]:
    """The comparison table (module docstring); g: the simulator's gravity (forces in m g)."""
    from tdrslip_core.model.params import G_EARTH  # the model's g (RobotParams.g)
    from tdrslip_core.planning.gait import TRIPOD_COLUMNS
    from tdrslip_ros.graph import LEG_NAMES

    t = a['t']
    h = t[1] - t[0]
    T, Ts = plan.period_s, plan.stance_s
    k_model = robot.k_t * 3
    theta_r = np.arctan2(a['hip'][:, :, 2] - a['knee'][:, :, 2], a['hip'][:, :, 0] - a['knee'][:, :, 0])
    rows: dict[str, list[float]] = {}

    def add(key: str, v: float) -> None:
        rows.setdefault(key, []).append(v)

    for x, cols in enumerate(TRIPOD_COLUMNS):
        s = gait.in_stance(t, 0 if x == 0 else 1)
        tds = np.flatnonzero(s[1:] & ~s[:-1]) + 1
        for itd in tds:
            if t[itd] < t0 or t[itd] + T > t[-1]:
                continue
            ilo = itd + round(Ts / h)
            win = slice(itd - round(0.5 * T / h), itd + round(1.5 * T / h))
            add('pitch_td_deg', math.degrees(a['pitch'][itd]))
            add('pitch_rate_td', a['wy'][itd])
            # roll towards the tripod's middle leg's side (> 0: the middle leg's hip is up)
            side = 1.0 if LEG_NAMES[cols[1]][0] == 'L' else -1.0
            add('roll_td_middle_up_deg', side * math.degrees(a['roll'][itd]))
            fz_tri = a['fz'][:, list(cols)].sum(axis=1)
            in_st = pred.t <= Ts
            add('impulse_ratio', float(fz_tri[win].sum() * h / np.trapezoid(pred.fz[in_st], pred.t[in_st])))
            add('fz_peak_mg', float(fz_tri[itd:ilo].max() / (robot.mass * g)))
            # the other tripod, recirculating: the vertical force the hips put on its legs
            # (d p_z / dt + m g, no ground contact); the body feels minus this
            other = list(TRIPOD_COLUMNS[1 - x])
            pull = np.gradient(a['pz'][:, other].sum(axis=1), h) + 3 * robot.leg_mass * g
            seg = pull[itd:ilo] / (robot.mass * g)
            add('recirc_pull_mean_mg', float(seg.mean()))
            add('recirc_pull_min_mg', float(seg.min()))
            add('model_fz_mean_mg', float(np.mean(pred.fz[pred.t <= Ts]) / (robot.mass * g)))
            # the hips' torque on the legs (the body feels minus it: > 0 pitches the nose up), per
            # tripod, mean over the model flight before this touchdown and over the stance
            fl = slice(itd - round(plan.flight_s / h), itd)
            add('hip_torque_recirc_flight_Nm', float(a['tau'][fl][:, other].sum(axis=1).mean()))
            add('hip_torque_stance_flight_Nm', float(a['tau'][fl][:, list(cols)].sum(axis=1).mean()))
            add('hip_torque_recirc_stance_Nm', float(a['tau'][itd:ilo][:, other].sum(axis=1).mean()))
            add('hip_torque_stance_stance_Nm', float(a['tau'][itd:ilo][:, list(cols)].sum(axis=1).mean()))
            for c in cols:
                on = a['rim'][win, c]
                idx = np.flatnonzero(on)
                if idx.size == 0:
                    add(f'no_contact_{LEG_NAMES[c]}', 1.0)
                    continue
                first = idx[0]
                # the contact run that holds the first touchdown (gaps <= 3 ms bridged)
                last = first
                for j in idx[1:]:
                    if j - last > 3:
                        break
                    last = j
                td = t[win][first] - t[itd]
                lo = t[win][last] - t[itd]
                add('td_ms', td * 1e3)
                add('lo_ms', (lo - Ts) * 1e3)
                pos = ('front', 'middle', 'rear')[int(LEG_NAMES[c][1]) - 1]
                add(f'td_ms_{pos}', td * 1e3)
                add(f'lo_ms_{pos}', (lo - Ts) * 1e3)
                add(f'hip_z_td_mm_{pos}', a['hip'][itd, c, 2] * 1e3)
                add('contact_pct_of_period', 100 * (lo - td) / T)
                ilo_r = win.start + last
                th_lo = theta_r[ilo_r, c]
                add('theta_td_deg', math.degrees(theta_r[itd, c]))
                add('theta_lo_robot_deg', math.degrees(th_lo))
                add('theta_model_at_robot_lo_deg', math.degrees(float(np.interp(lo, plan.t, plan.theta))))
                add('hip_q_lo_deg', math.degrees(a['q'][ilo_r, c] % (2 * math.pi)))
                psi = a['psi'][win.start + first:ilo_r + 1, c]
                add('psi_min_deg', math.degrees(psi.min()))
                add('psi_lo_deg', math.degrees(a['psi'][ilo_r, c]))
                add('knee_torque_peak_x3', 3 * robot.k_t * float(-psi.min()))
                add('arc_max_deg', float(np.nanmax(a['arc'][win.start + first:ilo_r + 1, c])))
                add('hip_z_lo_mm', a['hip'][ilo_r, c, 2] * 1e3)
                add('hip_z_td_mm', a['hip'][itd, c, 2] * 1e3)
            add('comz_model_lo_mm', a['comz'][ilo] * 1e3)
            add('comvz_model_lo', a['comvz'][ilo])
            add('comvz_td', a['comvz'][itd])
    psi_model = plan.phi - robot.phi0
    y = stance.y * robot.l0  # the stance is dimensionless in robot.l0 (robot.to_model())
    ydot = stance.ydot * math.sqrt(G_EARTH * robot.l0)
    model = {'td_ms': 0.0, 'lo_ms': 0.0, 'contact_pct_of_period': 100 * Ts / T,
             'theta_td_deg': math.degrees(plan.beta), 'theta_lo_robot_deg': math.degrees(plan.theta[-1]),
             'hip_q_lo_deg': math.degrees(math.pi / 2 - plan.theta[-1]),
             'psi_min_deg': math.degrees(psi_model.min()), 'psi_lo_deg': math.degrees(psi_model[-1]),
             'knee_torque_peak_x3': k_model * float(-psi_model.min()),
             'hip_z_td_mm': y[0] * 1e3, 'hip_z_lo_mm': y[-1] * 1e3,
             'comvz_model_lo': ydot[-1], 'comvz_td': ydot[0],
             'impulse_ratio': 1.0, 'hip_torque_stance_stance_Nm': 3 * plan.tau_per_leg,
             'fz_peak_mg': float(pred.fz.max() / (robot.mass * g))}
    out = [f'### {name}: plan T {T * 1e3:.1f} ms, stance {Ts * 1e3:.1f} ms, flight '
           f'{100 * plan.flight_fraction:.1f} %', '| quantity | robot mean +- sd (n) | model |',
           '|---|---|---|']
    for key, v in rows.items():
        arr = np.array(v)
        m = model.get(key)
        out.append(f'| {key} | {arr.mean():.3f} +- {arr.std():.3f} ({arr.size}) | '
                   f'{"" if m is None else f"{m:.3f}"} |')
    return out


def main() -> int:
    import dataclasses

    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.stride import simulate_stride
    from tdrslip_core.planning import planner
    from tdrslip_core.planning.gait import WALK_START_DUTY, TripodGait, plan_from_fixed_point
    from tdrslip_ros.cli.plan import load_limits, load_robot

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--atlas', type=Path, default=Path('results/atlas.json'))
    ap.add_argument('--experiments', nargs='*', default=['tdr_1m_1p5', 'rslip_1p5'],
                    choices=list(EXPERIMENTS))
    ap.add_argument('--duration', type=float, default=5.0)
    ap.add_argument('--t0', type=float, default=3.5)
    ap.add_argument('--rim-inertia-scale', type=float, default=1.0,
                    help="scale the rims' inertia about their own CoM (mass and CoM unchanged)")
    ap.add_argument('--cancel-recirc-inertia', action='store_true',
                    help="cancel the recirculating legs' vertical inertial load on the body (a test)")
    ap.add_argument('--set', nargs='*', default=[], metavar='NAME=VALUE', help='robot.* overrides')
    ap.add_argument('--timing', choices=('single', 'phased', 'phased-noff', 'single-ff'), default='single',
                    help='recirculation: single (today), phased against the other stance '
                    '(tdrslip_core.planning.recirc_phasing) with / without (-noff) the legs\' feedforward '
                    'torque, '
                    'or single with the feedforward')
    args = ap.parse_args()
    atlas = Atlas.load(args.atlas)
    robot_p = load_robot(Path('config/robot.yaml'))
    limits = load_limits(Path('config/robot.yaml'), 1.0)
    changes = {k: float(v) for k, v in (s.split('=', 1) for s in args.set)}
    sim = dataclasses.replace(load_sim_config(), runway_length=30.0, runway_width=30.0)
    print(f'robot.* changes: {changes or "none"}')
    for name in tqdm(args.experiments, desc='experiments', leave=False):
        damper, speed = EXPERIMENTS[name]
        new = planner.plan_running(robot_p, speed, damper, atlas=atlas, limits=limits,
                                   criterion='similar_ics')
        if not new.ok or new.fixed_point is None:
            print(f'### {name}: no plan: {new.message}')
            continue
        plan, pred = plan_from_fixed_point(new.fixed_point, new.robot, plan_id=1,
                                           recirculation_shape=new.recirculation_shape)
        fp = new.fixed_point
        stance = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=201).stance
        cfg = dataclasses.replace(load_robot_config().with_damper(damper), **changes)
        timing = None
        if args.timing != 'single':
            from tdrslip_core.planning.recirc_phasing import RecirculationTiming, describe
            lim = load_limits(Path('config/robot.yaml'), 1.0)
            timing = RecirculationTiming(lim, feedforward=args.timing != 'phased-noff')
            if args.timing == 'single-ff':
                timing.phasing = lambda _plan: None  # type: ignore[method-assign]
            print(f'{name}: {describe(timing.phasing(plan))}')
        gait = TripodGait(plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY, timing=timing)
        try:
            a = record(gait, cfg, sim, args.duration, args.rim_inertia_scale, args.cancel_recirc_inertia)
        except RuntimeError as e:
            print(f'### {name}: {e}')
            continue
        print('\n'.join(analyse(name, plan, pred, stance, cfg, gait, a, args.t0, sim.gravity)))
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
