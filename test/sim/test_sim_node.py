"""hexapod_sim_node as a real process over Fast DDS: rates, commands, faults, bad parameters."""

from __future__ import annotations

import re
import subprocess
import sys
import time
from collections import defaultdict
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import yaml

from tdrslip_ros.io.cdr import read_stamp

pytestmark = [pytest.mark.ros, pytest.mark.slow]

EXE = Path(sys.executable).parent / 'hexapod_sim_node'
REPO = Path(__file__).resolve().parents[2]
RATES = {'/clock': 1000, '/joint_states': 500, '/odom': 250,
         '/force_plate_1/wrench': 1000, '/force_plate_2/wrench': 1000}


def _params_file(tmp_path: Path, **overrides: object) -> Path:
    doc = yaml.safe_load((REPO / 'config' / 'sim.yaml').read_text())
    doc['hexapod_sim']['ros__parameters'].update(overrides)
    path = tmp_path / 'sim.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def _start(params: Path, *extra: str) -> subprocess.Popen[str]:
    cmd = [str(EXE), '--ros-args', '--params-file', str(REPO / 'config' / 'robot.yaml'),
           '--params-file', str(params), *extra]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


class Listener:
    """Real rclpy subscribers on every simulator topic (raw CDR for the fast ones)."""

    count = 0

    def __init__(self, context: object) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.experimental import EventsExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String
        from trajectory_msgs.msg import JointTrajectory

        from tdrslip_ros.graph import COMMAND_QOS, COMMAND_TOPIC

        Listener.count += 1
        self.node = rclpy.create_node(f'sim_test_listener_{Listener.count}', context=context)
        self.executor = EventsExecutor(context=context)
        self.executor.add_node(self.node)
        self.stamps: dict[str, list[int]] = defaultdict(list)
        self.raw: dict[str, list[bytes]] = defaultdict(list)
        self.diagnostics: list[DiagnosticArray] = []
        self.description: list[str] = []
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        types = {'/clock': Clock, '/joint_states': JointState, '/odom': Odometry,
                 '/force_plate_1/wrench': WrenchStamped, '/force_plate_2/wrench': WrenchStamped}
        for topic, msg_type in types.items():
            self.node.create_subscription(msg_type, topic, self._raw_cb(topic), qos, raw=True)
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self.diagnostics.append, latched)
        self.node.create_subscription(String, '/robot_description', lambda m: self.description.append(m.data),
                                      latched)
        self.pub = self.node.create_publisher(JointTrajectory, COMMAND_TOPIC, COMMAND_QOS)

    def _raw_cb(self, topic: str):
        def cb(data: bytes) -> None:
            sec, nsec = read_stamp(data)  # the layout itself: test_sim_cdr against rclpy
            self.stamps[topic].append(sec * 1_000_000_000 + nsec)
            self.raw[topic].append(data)
        return cb

    def spin_while(self, proc: subprocess.Popen[str], timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while proc.poll() is None and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        end = time.monotonic() + 1.0
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.05)

    def wait_for_subscriber(self, timeout: float = 30.0) -> None:
        deadline = time.monotonic() + timeout
        while self.pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        assert self.pub.get_subscription_count() > 0, 'the simulator never subscribed /hip_trajectory'

    def final_status(self) -> dict[str, str]:
        finals = [s for a in self.diagnostics for s in a.status
                  if any(v.key == 'end_reason' for v in s.values)]
        assert finals, 'no final diagnostics status received'
        return {'level': finals[-1].level, **{v.key: v.value for v in finals[-1].values}}

    def close(self) -> None:
        # The publisher is transient local: leave nothing behind that a later simulator would receive.
        self.executor.remove_node(self.node)
        self.node.destroy_publisher(self.pub)
        self.node.destroy_node()
        self.executor.shutdown()


@contextmanager
def _simulator(context: object, params: Path) -> Iterator[tuple[Listener, subprocess.Popen[str]]]:
    """A Listener and the simulator on ``params``; on exit the simulator is killed if still running
    and the listener closed."""
    listener = Listener(context)
    proc = _start(params)
    try:
        yield listener, proc
    finally:
        if proc.poll() is None:
            proc.kill()
        listener.close()


def _trajectory(names: list[str], t: np.ndarray, q: np.ndarray):
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    msg = JointTrajectory()
    msg.joint_names = names
    for ti, qi in zip(t, q, strict=True):
        ns = round(ti * 1e9)
        msg.points.append(JointTrajectoryPoint(positions=[float(v) for v in qi],
                                               time_from_start=Duration(sec=ns // 10**9, nanosec=ns % 10**9)))
    return msg


def test_node_publishes_at_its_rates_and_the_gait_moves_it_forward(rclpy_context, tmp_path):
    from hexapod_sim_node.tools.open_loop import tripod_trajectory
    from tdrslip_ros.graph import HIP_JOINTS

    t = np.arange(0.0, 3.01, 0.01)
    q, q0 = tripod_trajectory(t)
    params = _params_file(tmp_path, duration_s=2.5, real_time_factor=1.0,
                          initial_hip_positions=[float(v) for v in q0], wait_for_first_command_s=30.0,
                          command_timeout_s=0.2)
    with _simulator(rclpy_context, params) as (listener, proc):
        listener.wait_for_subscriber()
        listener.pub.publish(_trajectory(['L1_hip', 'X_hip', 'L3_hip', 'R1_hip', 'R2_hip', 'R3_hip'], t, q))
        # Columns in another order than HIP_JOINTS: the simulator maps them by name.
        order = [5, 4, 3, 2, 1, 0]
        listener.pub.publish(_trajectory([HIP_JOINTS[i] for i in order], t, q[:, order]))
        listener.spin_while(proc, timeout=120.0)
        _, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    status = listener.final_status()
    assert status['end_reason'] == 'duration reached'
    assert status['commands_received'] == '1' and status['commands_rejected'] == '1'
    assert 'rejected' in err and 'X_hip' in err
    # Rates from the header stamps over one second of sim time, [1.0, 2.0).
    for topic, rate in RATES.items():
        stamps = np.array(listener.stamps[topic])
        n = np.count_nonzero((stamps >= 1_000_000_000) & (stamps < 2_000_000_000))
        assert n == pytest.approx(rate, rel=0.01), topic
    assert listener.description and '<joint name="L1_knee" type="continuous">' in listener.description[0]

    from nav_msgs.msg import Odometry
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    odom = [deserialize_message(d, Odometry) for d in listener.raw['/odom']]
    assert odom[-1].pose.pose.position.x - odom[0].pose.pose.position.x > 0.2
    joints = deserialize_message(listener.raw['/joint_states'][-1], JointState)
    assert len(joints.name) == 12 and len(joints.position) == 12
    # The hips followed the commanded gait (sampled at the sim's own time).
    i_l1 = list(joints.name).index('L1_hip')
    stamp = joints.header.stamp.sec + joints.header.stamp.nanosec * 1e-9
    assert joints.position[i_l1] == pytest.approx(np.interp(stamp, t, q[:, 0]), abs=0.15)


def test_without_commands_the_run_ends_with_a_command_timeout(rclpy_context, tmp_path):
    # The simulator waits 3 s (wall) for a first command - time for discovery - then runs without.
    params = _params_file(tmp_path, duration_s=5.0, wait_for_first_command_s=3.0, command_timeout_s=0.3)
    with _simulator(rclpy_context, params) as (listener, proc):
        listener.wait_for_subscriber()
        listener.spin_while(proc, timeout=60.0)
        proc.communicate(timeout=30)
    assert proc.returncode == 3
    status = listener.final_status()
    assert status['end_reason'].startswith('command timeout')
    assert status['level'] == b'\x02'  # ERROR
    assert float(status['sim_time_s']) == pytest.approx(0.3, abs=0.011)


def test_bad_parameter_is_a_one_line_error():
    proc = subprocess.run([str(EXE), '--ros-args', '-p', 'robot.damper:=2M'], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 2
    lines = [line for line in proc.stderr.splitlines() if 'hexapod_sim:' in line]
    assert len(lines) == 1 and 'robot.damper' in lines[0]


def _standing_run(rclpy_context, tmp_path: Path, seed: int) -> dict[str, list[bytes]]:
    from tdrslip_ros.graph import HIP_JOINTS

    params = _params_file(tmp_path, duration_s=0.5, real_time_factor=2.0, seed=seed, initial_x=2.3,
                          initial_position_noise=0.005, initial_angle_noise_deg=0.5,
                          ground_friction_noise=0.1, plate_force_noise=0.2, plate_moment_noise=0.01,
                          wait_for_first_command_s=30.0)
    with _simulator(rclpy_context, params) as (listener, proc):
        listener.wait_for_subscriber()
        t = np.array([0.0, 1.0])
        listener.pub.publish(_trajectory(list(HIP_JOINTS), t, np.zeros((2, 6))))
        listener.spin_while(proc, timeout=60.0)
        proc.communicate(timeout=30)
    assert proc.returncode == 0
    return {k: v for k, v in listener.raw.items() if k != '/clock'}


def test_same_seed_gives_the_same_messages(rclpy_context, tmp_path):
    a = _standing_run(rclpy_context, tmp_path, seed=7)
    b = _standing_run(rclpy_context, tmp_path, seed=7)
    c = _standing_run(rclpy_context, tmp_path, seed=8)
    assert set(a) == set(RATES) - {'/clock'}
    for topic in a:
        # 0.5 s at the topic's rate, from the initial state at t = 0 on.
        assert len(a[topic]) == round(0.5 * RATES[topic]) + 1, topic
        assert a[topic] == b[topic], topic
    assert a['/force_plate_1/wrench'] != c['/force_plate_1/wrench']


_PARAM_TYPES = {'float': 3, 'int': 2, 'bool': 1, 'str': 4, 'tuple[float, ...]': 8, 'tuple[str, ...]': 9,
                'tuple[float, float, float]': 8}  # rcl_interfaces ParameterType of each field type


def _check_descriptors(listener: Listener) -> None:
    """DescribeParameters gives every simulator parameter its own name, type, text and range."""
    import dataclasses

    from rcl_interfaces.srv import DescribeParameters, ListParameters
    from service_calls import call_idempotent, ready_client

    from hexapod_sim_node.robot_model import RobotConfig
    from hexapod_sim_node.world import SimConfig

    def call(srv_type, name, request):
        client = ready_client(listener.node, listener.executor, srv_type, f'/hexapod_sim/{name}')
        return call_idempotent(listener.executor, client, request)

    expected = {**{f'robot.{f.name}': str(f.type) for f in dataclasses.fields(RobotConfig)},
                **{f.name: str(f.type) for f in dataclasses.fields(SimConfig)}}
    names = [n for n in call(ListParameters, 'list_parameters', ListParameters.Request()).result.names
             if n not in ('use_sim_time', 'start_type_description_service')]  # rclpy's own
    assert sorted(names) == sorted(expected)
    descriptors = call(DescribeParameters, 'describe_parameters', DescribeParameters.Request(names=names))
    by_name = {d.name: d for d in descriptors.descriptors}
    assert sorted(by_name) == sorted(names)  # each its own name (one shared descriptor gave the last)
    for name, d in by_name.items():
        assert d.type == _PARAM_TYPES[expected[name]], name
        assert d.read_only and d.description, name
    assert 'Hz' in by_name['clock_rate'].description
    assert by_name['duration_s'].floating_point_range[0].from_value == 0.0
    assert by_name['spin_period_steps'].integer_range[0].from_value == 1
    assert 'no-load speed' in by_name['robot.hip_speed_limit'].description


def test_windows_refused_by_reason_parameters_described_and_sigint_while_running(rclpy_context, tmp_path):
    """Issue 12 items 4, 5, 10a and issue 13 items 2, 3 on one running simulator: a far-future,
    a stale, a gap-leaving and a 1e300 window are refused and counted by reason in /diagnostics
    while the stored gait goes on; then SIGINT stops it with exit 0 and no traceback."""
    import os
    import signal

    from hexapod_sim_node.tools.open_loop import tripod_trajectory
    from tdrslip_ros.graph import HIP_JOINTS

    t = np.arange(0.0, 2.01, 0.01)
    q, q0 = tripod_trajectory(t)
    params = _params_file(tmp_path, duration_s=0.0, real_time_factor=1.0, wait_for_first_command_s=60.0,
                          initial_hip_positions=[float(v) for v in q0], command_timeout_s=0.3)
    with _simulator(rclpy_context, params) as (listener, proc):
        names = list(HIP_JOINTS)

        def sim_time() -> float:
            stamps = listener.stamps['/clock']
            return stamps[-1] * 1e-9 if stamps else 0.0

        def spin_until(t_sim: float) -> None:
            deadline = time.monotonic() + 60.0
            while sim_time() < t_sim and proc.poll() is None and time.monotonic() < deadline:
                listener.executor.spin_once(timeout_sec=0.02)
            assert sim_time() >= t_sim, f'sim time {sim_time()} never reached {t_sim}'

        listener.wait_for_subscriber()
        _check_descriptors(listener)
        listener.pub.publish(_trajectory(names, np.array([30.0, 31.0]), np.zeros((2, 6))))  # beyond horizon
        listener.pub.publish(_trajectory(names, t[:50], np.full((50, 6), 1e300)))  # motor envelope
        listener.pub.publish(_trajectory(names, t, q))
        spin_until(0.5)
        listener.pub.publish(_trajectory(names, t[:20], q[:20]))  # stale: ends at 0.19 s
        listener.pub.publish(_trajectory(names, t[:50] + 2.3, q[:50]))  # a gap after the stored 2 s
        spin_until(1.5)
        os.kill(proc.pid, signal.SIGINT)
        listener.spin_while(proc, timeout=60.0)
        _, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert 'Traceback' not in err, err
    status = listener.final_status()
    assert status['end_reason'] == 'stopped by SIGINT', status
    assert float(status['sim_time_s']) >= 1.5
    assert float(status['uncovered_s']) == 0.0  # the stale window did not wipe the stored ones
    assert status['commands_received'] == '1' and status['commands_rejected'] == '4'
    for reason in ('beyond_horizon', 'motor_envelope', 'stale', 'gap'):
        assert status[f'rejected_{reason}'] == '1', (reason, status)
    assert re.search(r'waiting for /hip_trajectory \(\d+ publishers\)', err), err
