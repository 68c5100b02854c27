"""Open against closed loop without DDS: World + TripodGait + the gait node's stride feedback (issue 15).

The plan comes from a recorded bag (/plan/trajectory + /plan/summary, e.g. a `tdrslip experiment run`
of the same experiment); the simulator's parameters from config/sim.yaml overlaid with the experiment
file's hexapod_sim section (disturbances, plates, noise) and the run's seed. The loop does what the
nodes do: windows of window_s (default 0.02 s, points every 2 ms) computed when sim time reaches
their start - lead_s, shaped by `tdrslip_ros.stride_feedback.FeedbackRuntime` (the gait node's own
class) from /odom-like samples at 250 Hz, fed to the simulator's HipCommander. What differs from the
node graph: no message latency (the node's result does not depend on it: ``FeedbackRuntime.ready``).

Run: .venv/bin/python hexapod_sim_node/closed_loop_offline.py BAG EXPERIMENT.yaml [--seed 1] [--duration 4.5]
     [--control open_loop|stride_feedback|both] [-p name=value ...]  (feedback parameters, e.g.
     -p heading_gain=2.0)
Prints per control mode: heading error, lateral drift (from the gait start), stride speeds after the
ramp, the disturbance time and strides to recover (tdrslip_core.course).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

from hexapod_sim_node.robot_model import read_params_section, robot_config_from_params
from hexapod_sim_node.trajectory import HipCommander
from hexapod_sim_node.world import World, load_sim_config, sim_config_from_params
from tdrslip_core import course as co
from tdrslip_core.gait import WALK_START_DUTY, TripodGait
from tdrslip_ros import stride_feedback as sf
from tdrslip_ros.plan_msgs import parse_plan

REPO = Path(__file__).resolve().parent.parent
ODOM_EVERY = 4  # physics steps per /odom sample (config/sim.yaml odom_rate 250 Hz at 1 kHz)


def plan_from_bag(bag: Path) -> tuple[Any, dict[str, str]]:
    from rosbags.highlevel import AnyReader

    msgs: dict[str, Any] = {}
    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic in ('/plan/trajectory', '/plan/summary')]
        for conn, _, raw in reader.messages(connections=conns):
            msgs[conn.topic] = reader.deserialize(raw, conn.msgtype)
    summary = msgs['/plan/summary']
    return parse_plan(msgs['/plan/trajectory'], summary), {kv.key: kv.value for kv in summary.values}


def configs(experiment: Path, seed: int, duration: float) -> tuple[Any, Any]:
    robot_params = read_params_section(REPO / 'config' / 'robot.yaml', 'robot')
    try:
        robot_params.update(read_params_section(experiment, 'robot'))
    except Exception:
        pass
    robot = robot_config_from_params(robot_params)
    base = dataclasses.asdict(load_sim_config())
    exp = read_params_section(experiment, '', ('hexapod_sim',))
    base.update({k: v for k, v in exp.items() if k in base})
    base.update(seed=seed, duration_s=duration)
    return robot, sim_config_from_params(base)


def _odom(world: World, t_ns: int) -> Any:
    p, o = world.base_position, world.base_orientation
    rot = world.rotation_matrix()
    v = rot.T @ np.asarray(world.base_linear_velocity)
    return SimpleNamespace(
        header=SimpleNamespace(stamp=SimpleNamespace(sec=t_ns // 1_000_000_000,
                                                     nanosec=t_ns % 1_000_000_000)),
        pose=SimpleNamespace(pose=SimpleNamespace(position=SimpleNamespace(x=p[0], y=p[1], z=p[2]),
                                                  orientation=SimpleNamespace(x=o[0], y=o[1], z=o[2],
                                                                              w=o[3]))),
        twist=SimpleNamespace(twist=SimpleNamespace(linear=SimpleNamespace(x=v[0], y=v[1], z=v[2]))))


def run(plan: Any, values: dict[str, str], robot: Any, sim: Any, *, control: str, window_s: float = 0.02,
        lead_s: float = 0.02, feedback: dict[str, float] | None = None) -> dict[str, Any]:
    h = sim.physics_step_s
    step_ns = round(h * 1e9)
    dt_ns = 2_000_000
    steps_per_window = round(window_s / 0.002)
    window_ns = steps_per_window * dt_ns
    lead_ns = round(lead_s * 1e9)
    gait = TripodGait(plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY)
    p = {k: v[0] for k, v in sf.FEEDBACK_PARAMETERS.items()}
    p.update(feedback or {})
    fb = (sf.FeedbackRuntime(values, sf.settings_from(p), heading_stride_mean=p['heading_stride_mean'] > 0.5)
          if control == 'stride_feedback' else None)
    commander = HipCommander(np.array(sim.initial_hip_positions), timeout_s=sim.command_timeout_s,
                             hold_torque_limit=sim.hold_torque_limit, require_commands=True)
    n_steps = round(sim.duration_s / h)
    rec: dict[str, list[float]] = {k: [] for k in ('t', 'x', 'y', 'yaw')}
    fault = None
    nxt = 0
    with World(robot, sim) as world:
        for i in range(n_steps + 1):
            now_ns = i * step_ns
            if i % ODOM_EVERY == 0:
                if fb is not None:
                    fb.on_odom(_odom(world, now_ns))
                import pybullet as pb

                rec['t'].append(now_ns * 1e-9)
                rec['x'].append(world.base_position[0])
                rec['y'].append(world.base_position[1])
                rec['yaw'].append(pb.getEulerFromQuaternion(world.base_orientation)[2])
            while nxt * window_ns - lead_ns <= now_ns:
                if fb is not None:
                    assert fb.ready(nxt * window_ns - lead_ns, gait)
                ns = [(nxt * steps_per_window + j) * dt_ns for j in range(steps_per_window + 1)]
                cmd = gait.command([t * 1e-9 for t in ns])
                if fb is not None:
                    cmd = fb.shape(cmd, gait)
                commander.accept(np.array(ns) * 1e-9, cmd.q, cmd.qdot, cmd.effort, now=world.time,
                                 horizon_s=sim.command_horizon_s, speed_limit=robot.hip_speed_limit)
                nxt += 1
            if i == n_steps:
                break
            sp = commander.setpoint(world.time, world.hip_position)
            world.set_hip_targets(sp.position, sp.velocity, sp.effort, sp.torque_limit)
            world.step()
            if world.steps % 10 == 0:
                fault = world.fault()
                if fault:
                    fault = f'{fault} at t = {world.time:.3f} s'
                    break
    a = {k: np.array(v) for k, v in rec.items()}
    heading, drift = co.heading_and_drift(a['t'], a['x'], a['y'], a['yaw'], t_start=gait.start_s)
    heading_run, drift_run = co.heading_and_drift(a['t'], a['x'], a['y'], a['yaw'], t_start=gait.ramp_end_s)
    strides = co.stride_speeds(a['t'], a['x'], a['y'], t0=gait.ramp_end_s, period_s=plan.period_s)
    dist = sim.disturbances()
    td = co.disturbance_time(a['t'], a['x'], dist)
    target = float(values['speed_mps'])
    out = {'control': control, 'fault': fault, 'heading_error_deg': math.degrees(heading),
           'lateral_drift_m': drift,
           'after_ramp_heading_deg': math.degrees(heading_run), 'after_ramp_drift_m': drift_run,
           'end_x_m': float(a['x'][-1]), 'end_y_m': float(a['y'][-1]),
           'stride_speed_mps': [round(float(v), 3) for v in strides.speed],
           'mean_speed_mps': float(np.mean(strides.speed)) if strides.speed.size else math.nan,
           'disturbance_t_s': td, 'strides_to_recover': None, 'strides_in_band_before': None}
    if td is not None:
        out['strides_to_recover'] = co.strides_to_recover(strides, t_disturbance=td, target_mps=target)
        before = strides.speed[strides.t + plan.period_s <= td]
        inside = int(np.sum(np.abs(before / target - 1) <= co.RECOVERY_BAND))
        out['strides_in_band_before'] = f'{inside}/{before.size}'
    if fb is not None:
        d = fb.feedback.decisions
        out['decisions'] = len(d)
        out['trace'] = ' '.join(f'{x.t:.2f}:{math.degrees(x.heading_error):+.1f}/'
                                f'{math.degrees(x.heading_offset):+.1f}/{x.speed_mps:.2f}' for x in d)
        out['beta_deg_range'] = (round(min(math.degrees(x.beta) for x in d), 2),
                                 round(max(math.degrees(x.beta) for x in d), 2)) if d else None
        out['tau_range'] = (round(min(x.tau for x in d), 3), round(max(x.tau for x in d), 3)) if d else None
        offsets = [math.degrees(x.heading_offset) for x in d]
        out['heading_offset_deg_range'] = (round(min(offsets), 2), round(max(offsets), 2)) if d else None
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('bag', type=Path)
    ap.add_argument('experiment', type=Path)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--duration', type=float, default=4.5)
    ap.add_argument('--control', default='both', choices=('open_loop', 'stride_feedback', 'both'))
    ap.add_argument('-p', action='append', default=[], metavar='NAME=VALUE')
    args = ap.parse_args(argv)
    plan, values = plan_from_bag(args.bag)
    robot, sim = configs(args.experiment, args.seed, args.duration)
    feedback = {k: float(v) for k, v in (s.split('=', 1) for s in args.p)}
    if 'steer_sign' in feedback:  # an experiment on the steering direction (tdrslip_core.stride_feedback)
        import tdrslip_core.stride_feedback as core_sf

        core_sf.STEER_SIGN = feedback.pop('steer_sign')
    modes = ('open_loop', 'stride_feedback') if args.control == 'both' else (args.control,)
    for mode in modes:
        out = run(plan, values, robot, sim, control=mode, feedback=feedback)
        print(f'{args.experiment.name} seed {args.seed} ' + ' '.join(f'{k}={v}' for k, v in out.items()),
              flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
