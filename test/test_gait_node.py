"""tripod_gait_node as a real process over Fast DDS, fed a real plan and a lockstep /clock."""

from __future__ import annotations

import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from model_plans import robot_with_model_tau, stable_fixed_point

from tdrslip_core.gait import HIP_JOINTS, TRIPOD_COLUMNS, TripodGait, plan_from_fixed_point

pytestmark = [pytest.mark.ros, pytest.mark.slow]

EXE = Path(sys.executable).parent / 'tripod_gait_node'
DT, WINDOW, LEAD, RAMP, START = 0.002, 0.1, 0.05, 0.3, 0.2
TWO_PI = 2.0 * math.pi


@pytest.fixture(scope='module')
def plans():
    robot = robot_with_model_tau(0.3)
    extra = {'speed_mps': '1.5', 'average_speed_mps': '1.6', 'stability': 'asymptotically stable'}
    out = []
    for pid, beta in ((1, 80.0), (2, 82.0)):
        plan, pred = plan_from_fixed_point(stable_fixed_point(robot, beta), robot, plan_id=pid)
        out.append((plan, pred, extra))
    return out


def test_plan_messages_round_trip_and_pair_by_crc(plans):
    from tdrslip_ros.plan_msgs import (
        PREDICTION_LABEL,
        PlanMessageError,
        PlanMismatchError,
        make_plan_messages,
        parse_plan,
        parse_prediction,
        summary_values,
    )

    (p1, pred1, extra), (p2, pred2, _) = plans
    traj1, sum1, msg_pred = make_plan_messages(p1, pred1, extra)
    traj2, _, _ = make_plan_messages(p2, pred2, extra)
    back = parse_plan(traj1, sum1)
    assert back.plan_id == 1
    np.testing.assert_allclose(back.t, p1.t, rtol=0, atol=1e-9)  # time_from_start is in ns
    for name in ('theta', 'theta_dot', 'phi', 'phi_dot'):
        np.testing.assert_array_equal(getattr(back, name), getattr(p1, name))
    assert (back.stance_s, back.flight_s, back.tau_per_leg) == (p1.stance_s, p1.flight_s, p1.tau_per_leg)
    assert back.beta == pytest.approx(p1.beta, abs=1e-15)
    assert traj1.joint_names == ['theta', 'phi'] and traj1.header.frame_id == 'tdrslip_model'
    assert traj1.points[-1].effort[0] == pytest.approx(3 * p1.tau_per_leg)
    values = summary_values(sum1)
    for key in ('plan_id', 'period_s', 'stance_s', 'flight_s', 'beta_deg', 'tau_per_leg_nm', 'speed_mps',
                'average_speed_mps', 'stability', 'duty_factor', 'flight_fraction'):
        assert key in values, key
    assert float(values['period_s']) == p1.period_s and sum1.name == 'tdrslip_plan'
    assert msg_pred.layout.dim[0].label == PREDICTION_LABEL == 'channel:t_s,vx_mps,vz_mps,fx_n,fz_n'
    np.testing.assert_array_equal(parse_prediction(msg_pred).as_array(), pred1.as_array())
    with pytest.raises(PlanMismatchError):
        parse_plan(traj2, sum1)
    traj1.joint_names = ['theta', 'psi']
    with pytest.raises(PlanMessageError, match='joint_names'):
        parse_plan(traj1, sum1)
    with pytest.raises(ValueError, match='stability'):
        make_plan_messages(p1, pred1, {'speed_mps': '1', 'average_speed_mps': '1'})
    with pytest.raises(ValueError, match='plan_id'):
        make_plan_messages(p1, pred1, {**extra, 'plan_id': '7'})


class GaitHarness:
    """The planner's latched plan topics, a lockstep /clock and listeners for the gait node."""

    def __init__(self, context: object) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticStatus
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from std_msgs.msg import Float64MultiArray
        from trajectory_msgs.msg import JointTrajectory

        from tdrslip_ros.plan_msgs import PLAN_QOS

        self.node = rclpy.create_node('gait_test_harness', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.pub_traj = self.node.create_publisher(JointTrajectory, '/plan/trajectory', PLAN_QOS)
        self.pub_summary = self.node.create_publisher(DiagnosticStatus, '/plan/summary', PLAN_QOS)
        self.pub_pred = self.node.create_publisher(Float64MultiArray, '/plan/prediction', PLAN_QOS)
        self.pub_clock = self.node.create_publisher(Clock, '/clock', QoSProfile(depth=10))
        self.windows: list[JointTrajectory] = []
        self.status: list[DiagnosticStatus] = []
        self.sub = self.node.create_subscription(
            JointTrajectory, '/hip_trajectory', self.windows.append,
            QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
        self.node.create_subscription(
            DiagnosticStatus, '/gait/status', self.status.append,
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL))
        self.clock_ns = 0

    def publish_plan(self, plan, pred, extra):
        from tdrslip_ros.plan_msgs import make_plan_messages

        traj, summary, msg_pred = make_plan_messages(plan, pred, extra)
        self.pub_summary.publish(summary)  # the summary first: the node must wait for its trajectory
        self.spin(0.05)
        self.pub_traj.publish(traj)
        self.pub_pred.publish(msg_pred)
        return traj, summary

    def publish_clock(self) -> None:
        from rosgraph_msgs.msg import Clock

        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = divmod(self.clock_ns, 1_000_000_000)
        self.pub_clock.publish(msg)

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.01)

    def covered_until_ns(self) -> int:
        if not self.windows:
            return -1
        w = self.windows[-1]
        last = w.points[-1].time_from_start
        return w.header.stamp.sec * 10**9 + w.header.stamp.nanosec + last.sec * 10**9 + last.nanosec

    def run_lockstep(self, until_ns: int, step_ns: int, proc: subprocess.Popen[str], timeout: float) -> None:
        """Advance /clock like the simulator: only into time that received windows cover."""
        deadline = time.monotonic() + timeout
        while self.clock_ns < until_ns:
            assert proc.poll() is None, f'the gait node died: {proc.communicate()[1]}'
            assert time.monotonic() < deadline, f'no window beyond t = {self.covered_until_ns() * 1e-9} s'
            if self.covered_until_ns() >= self.clock_ns + step_ns:
                self.clock_ns += step_ns
            self.publish_clock()
            self.executor.spin_once(timeout_sec=0.005)

    def close(self) -> None:
        self.node.destroy_node()


def _samples(windows) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Concatenated points of contiguous windows (shared end points once): t_ns, q, qdot, effort."""
    ts, qs, vs, es = [], [], [], []
    prev_end = None
    for w in windows:
        assert list(w.joint_names) == list(HIP_JOINTS)
        stamp = w.header.stamp.sec * 10**9 + w.header.stamp.nanosec
        t = np.array([stamp + p.time_from_start.sec * 10**9 + p.time_from_start.nanosec for p in w.points])
        q = np.array([p.positions for p in w.points])
        v = np.array([p.velocities for p in w.points])
        e = np.array([p.effort for p in w.points])
        assert t[0] == stamp and len(t) == round(WINDOW / DT) + 1
        if prev_end is not None:
            assert stamp == prev_end[0], 'windows are not contiguous'
            np.testing.assert_array_equal(q[0], prev_end[1])
        prev_end = (t[-1], q[-1])
        sl = slice(0 if not ts else 1, None)
        ts.append(t[sl])
        qs.append(q[sl])
        vs.append(v[sl])
        es.append(e[sl])
    return np.concatenate(ts), np.concatenate(qs), np.concatenate(vs), np.concatenate(es)


def _status_values(status) -> dict[str, str]:
    return {kv.key: kv.value for kv in status.values}


@pytest.mark.parametrize('recirculation', ['default', 'phased_ff'])
def test_gait_node_follows_the_plan_over_dds(rclpy_context, plans, recirculation):
    from tdrslip_core.recirc_phasing import RecirculationTiming
    from tdrslip_ros.cli.plan import load_limits
    from tdrslip_ros.plan_msgs import parse_plan

    (p1, pred1, extra), (p2, pred2, _) = plans
    harness = GaitHarness(rclpy_context)
    cmd = [str(EXE), '--ros-args', '-p', 'use_sim_time:=true', '-p', f'command_dt_s:={DT}',
           '-p', f'window_s:={WINDOW}', '-p', f'lead_s:={LEAD}', '-p', f'ramp_s:={RAMP}',
           '-p', f'start_delay_s:={START}', '-p', 'start_duty:=0.0']
    if recirculation != 'default':
        cmd += ['-p', f'recirculation:={recirculation}']
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # Up and waiting: the latched status says so, and without a plan nothing is commanded.
        deadline = time.monotonic() + 30.0
        while not harness.status and time.monotonic() < deadline:
            assert proc.poll() is None, proc.communicate()[1]
            harness.publish_clock()
            harness.spin(0.05)
        assert harness.status, 'no /gait/status from the gait node'
        assert _status_values(harness.status[-1])['phase'] == 'waiting for plan'
        while harness.pub_traj.get_subscription_count() == 0 and time.monotonic() < deadline:
            harness.spin(0.05)
        harness.spin(0.5)
        assert harness.windows == []

        # The first plan, with the clock standing at 0 (as the simulator does): windows through
        # the gait start come at once.
        traj1, sum1 = harness.publish_plan(p1, pred1, extra)
        harness.spin(0.5)
        assert harness.windows, 'no window after the plan arrived'
        assert harness.covered_until_ns() >= round(START * 1e9)
        assert harness.windows[0].header.stamp.sec == 0 and harness.windows[0].header.stamp.nanosec == 0

        harness.run_lockstep(round(1.2e9), 5_000_000, proc, timeout=30.0)
        traj2, sum2 = harness.publish_plan(p2, pred2, extra)
        harness.run_lockstep(round(2.4e9), 5_000_000, proc, timeout=30.0)
        harness.spin(0.3)
        # open_loop (the default) does not listen to /odom: nothing the robot does changes the commands.
        odom_subscribers = harness.node.count_subscribers('/odom')
    finally:
        proc.terminate()
        try:
            # It must leave on SIGTERM (exit 0 / -15; a kill fails the assertion below): with
            # rclpy's own signal handlers it once in a while stayed blocked in rcl_wait on a busy
            # machine; tdrslip_ros.spinning handles the signal in Python now.
            _, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            _, err = proc.communicate()
    status = _status_values(harness.status[-1])
    harness.close()

    t_ns, q, v, e = _samples(harness.windows)
    assert np.all(t_ns % round(DT * 1e9) == 0) and np.all(np.diff(t_ns) == round(DT * 1e9))
    assert t_ns[0] == 0 and t_ns[-1] >= 2.4e9
    t = t_ns * 1e-9

    # The same gait, evaluated here from the messages as received over DDS.
    assert status['phase'] == 'running' and status['plan_id'] == '2', status
    assert odom_subscribers == 0 and 'control' not in status  # the status of before issue 15
    switches = [float(s) for s in status['switch_times_s'].split(',')]
    assert len(switches) == 1 and 1.2 < switches[0] < 1.2 + 2 * p1.period_s + 0.2
    # The node's default is the single recirculation; phased_ff within config/robot.yaml's limits
    # (the node's robot.* defaults are that file's values).
    timing = None if recirculation == 'default' else RecirculationTiming(
        load_limits(Path(__file__).resolve().parents[1] / 'config' / 'robot.yaml', 1.0), feedforward=True)
    gait = TripodGait(parse_plan(traj1, sum1), start_s=START, ramp_s=RAMP, timing=timing)
    gait = gait.with_plan(parse_plan(traj2, sum2), not_before_s=switches[0] - 1e-6)
    assert gait.switch_times[0] == pytest.approx(switches[0], abs=1e-12)
    ref = gait.command(t)
    np.testing.assert_allclose(q, ref.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v, ref.qdot, rtol=0, atol=1e-9)
    np.testing.assert_allclose(e, ref.effort, rtol=0, atol=1e-12)

    # Physics of the commands, independent of the gait code: standing before the start, the three
    # legs of a tripod identical, tripods half a model period apart, stance = pi/2 - theta(t).
    assert np.all(q[t < START] == 0.0) and np.all(v[t < START] == 0.0)
    for cols in TRIPOD_COLUMNS:
        for j in cols[1:]:
            np.testing.assert_array_equal(q[:, j], q[:, cols[0]])
    qa, qb = q[:, TRIPOD_COLUMNS[0][0]], q[:, TRIPOD_COLUMNS[1][0]]
    va, vb = v[:, TRIPOD_COLUMNS[0][0]], v[:, TRIPOD_COLUMNS[1][0]]

    def hermite_at(tq, qs, vs):
        i = np.clip(np.searchsorted(t, tq, side='right') - 1, 0, t.size - 2)
        h = t[i + 1] - t[i]
        s = (tq - t[i]) / h
        return ((2 * s**3 - 3 * s**2 + 1) * qs[i] + (s**3 - 2 * s**2 + s) * h * vs[i]
                + (3 * s**2 - 2 * s**3) * qs[i + 1] + (s**3 - s**2) * h * vs[i + 1])

    # (Hermite interpolation of the 2 ms samples is good to ~1e-3 rad where the acceleration jumps
    # at touchdown and liftoff; a shift by one sample would be ~0.1 rad.)
    T1 = p1.period_s
    steady = (t >= START + RAMP + T1) & (t <= switches[0])
    np.testing.assert_allclose(qb[steady], hermite_at(t[steady] - T1, qa, va), rtol=0, atol=1e-3)
    T2 = p2.period_s
    steady2 = t >= switches[0] + p2.flight_s + 2 * T2
    np.testing.assert_allclose(qa[steady2], hermite_at(t[steady2] - T2, qb, vb) + TWO_PI, rtol=0,
                               atol=1e-3)
    # Stance of tripod A under plan 1: touchdowns at START + RAMP / 2 + (k - 1) T1, k even.
    checked = 0
    for k in range(2, 40, 2):
        td = START + RAMP / 2 + (k - 1) * T1
        if td < START + RAMP or td + p1.stance_s > switches[0]:
            continue
        sel = (t > td) & (t < td + p1.stance_s)
        theta, _ = p1.theta_at(t[sel] - td)
        # The node uses the plan as received (times in whole ns): equal to the original to ~1e-8.
        np.testing.assert_allclose(qa[sel], math.pi / 2 - theta + TWO_PI * (k // 2), rtol=0, atol=1e-7)
        assert np.all(e[sel, TRIPOD_COLUMNS[0][0]] == pytest.approx(p1.tau_per_leg))
        checked += 1
    assert checked >= 5
    assert v.min() >= 0.0  # the legs only turn forward
    assert proc.returncode in (0, -15), err
    assert 'ignoring the plan' not in err and 'switch at t = ' in err, err


@pytest.mark.parametrize(('arg', 'key'), [('command_dt_s:=-1', 'command_dt_s'),
                                          ('ramp_s:=-0.5', 'ramp_s'),
                                          ('window_s:=0.002', 'window_s'),
                                          ('recirculation:=twice', 'recirculation'),
                                          ('robot.rim_mass:=0.3', 'robot.rim_mass'),
                                          ('control:=closed', 'control'),
                                          ('heading_limit_deg:=-1.0', 'heading_limit_deg')])
def test_bad_parameter_stops_the_node_naming_it(arg, key):
    proc = subprocess.run([str(EXE), '--ros-args', '-p', arg], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if 'error' in line]
    assert len(lines) == 1 and key in lines[0], proc.stderr
