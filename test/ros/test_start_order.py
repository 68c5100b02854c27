"""Any start order runs the robot: the four nodes started by hand one after another.

Issue 13: with a volatile /hip_trajectory, a gait node that had its plan before the simulator
matched published its first windows to nobody and the run never started. Now /hip_trajectory is
transient local (tdrslip_ros.graph.COMMAND_QOS) and every node waits for what it needs.

Orders: sim, gait, recorder, planner and its reverse hold every one of the 12 ordered pairs of
nodes (each pair once each way), so every "X before Y" is run; gait, planner, sim, recorder adds
the case that failed most (a plan and windows published before the simulator exists), with the
recorder joining a running simulator. Each node is started once the previous one is on the graph.
Each run: the simulator reaches the duration, the robot moves forward (/odom received here), the
bag is readable with the latched topics in it; then the gait node and the recorder, running, are
stopped with SIGINT or SIGTERM (alternating) and exit 0 without a traceback.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tdrslip_core.maps.atlas import Atlas, AtlasSpec
from tdrslip_core.planning.planner import plan_running
from tdrslip_ros.cli.plan import load_robot
from tdrslip_ros.graph import COMMAND_TOPIC, GAIT_STATUS_TOPIC, NODE_NAMES, SUMMARY_TOPIC, TRAJECTORY_TOPIC
from tdrslip_ros.orchestration.experiment import load_experiment, node_command, with_params
from tdrslip_ros.orchestration.sweep import run_sweep

pytestmark = [pytest.mark.ros, pytest.mark.slow]

REPO = Path(__file__).resolve().parents[2]
EXPERIMENT = REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml'
DURATION_S = 2.0
SIM, GAIT, REC, PLAN = 'hexapod_sim_node', 'tripod_gait_node', 'recorder_node', 'planner_node'
ORDERS = [(SIM, GAIT, REC, PLAN), (PLAN, REC, GAIT, SIM), (GAIT, PLAN, SIM, REC)]
LATCHED_TOPICS = (SUMMARY_TOPIC, TRAJECTORY_TOPIC, GAIT_STATUS_TOPIC, COMMAND_TOPIC)  # transient local


@pytest.fixture(scope='module')
def planner_params(tmp_path_factory: pytest.TempPathFactory) -> list[str]:
    """A small atlas (as test_planner_node.py) and a feasible speed of the 1M legs in it."""
    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.6, 0.8), beta_values=tuple(math.radians(b) for b in
                                                                               range(85, 90)),
                     rslip_v_values=(1.6,))
    atlas = tmp_path_factory.mktemp('start_order') / 'atlas.json'
    run_sweep(spec, atlas, workers=1)
    probe = plan_running(load_robot(REPO / 'config' / 'robot.yaml'), 100.0, '1M', atlas=Atlas.load(atlas))
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    return [f'planner:atlas:={atlas}', f'planner:speed:={lo + 0.5 * (hi - lo)!r}']


class Observer:
    """Watches the graph, /odom and the simulator's final status."""

    def __init__(self, context: Any) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from nav_msgs.msg import Odometry
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

        self.node = rclpy.create_node('start_order_observer', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.x: list[float] = []
        self.finals: list[dict[str, str]] = []
        self.node.create_subscription(Odometry, '/odom', lambda m: self.x.append(m.pose.pose.position.x),
                                      QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self._on_diag, QoSProfile(
            depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))

    def _on_diag(self, msg: Any) -> None:
        for s in msg.status:
            values = {v.key: v.value for v in s.values}
            if 'end_reason' in values:
                self.finals.append(values)

    def spin(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)

    def wait_for_node(self, name: str, proc: subprocess.Popen[bytes], timeout: float = 60.0) -> None:
        deadline = time.monotonic() + timeout
        while name not in self.node.get_node_names() and time.monotonic() < deadline:
            assert proc.poll() is None, f'{name} exited with {proc.returncode} at start-up'
            self.spin(0.05)
        assert name in self.node.get_node_names(), f'{name} never joined the graph'
        count = self.node.get_node_names().count(name)
        assert count == 1, (f'{count} nodes named {name}: another graph shares ROS_DOMAIN_ID '
                            f'{os.environ.get("ROS_DOMAIN_ID")}')

    def wait_for_subscriber(self, name: str, topics: tuple[str, ...], proc: subprocess.Popen[bytes],
                            timeout: float = 60.0) -> None:
        """Until node `name` subscribes to every one of `topics`, then 1 s for matching and delivery."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and proc.poll() is None:
            if all(any(info.node_name == name for info in self.node.get_subscriptions_info_by_topic(t))
                   for t in topics):
                break
            self.spin(0.05)
        self.spin(1.0)

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=0.0)
        self.node.destroy_node()


@pytest.fixture
def observer(rclpy_context: Any) -> Iterator[Observer]:
    obs = Observer(rclpy_context)
    yield obs
    obs.close()


def _run_in_order(order: tuple[str, ...], k: int, observer: Observer, out: Path,
                  extra: list[str]) -> tuple[list[str], dict[str, str], Path]:
    """Start the nodes in `order`, wait for the simulator's end, stop the rest; failures, logs, bag."""
    # node_command sets hexapod_sim:wait_for_subscriber:=recorder; 60 s of waiting covers any order's
    # start-up on a loaded machine.
    config = with_params(load_experiment(EXPERIMENT), [f'experiment:duration_s:={DURATION_S}',
                                                        'hexapod_sim:real_time_factor:=1.0',
                                                        'hexapod_sim:wait_for_first_command_s:=60.0', *extra])
    bag = out / 'bag'
    procs: dict[str, subprocess.Popen[bytes]] = {}
    logs = {exe: out / f'{exe}.log' for exe in order}
    failures: list[str] = []
    try:
        for exe in order:
            with logs[exe].open('wb') as log:
                procs[exe] = subprocess.Popen(node_command(config, exe, seed=1, bag=bag), stdout=log,
                                              stderr=subprocess.STDOUT)
            observer.wait_for_node(NODE_NAMES[exe], procs[exe])
            if exe == REC:
                observer.spin(1.5)  # its graph search (every 0.1 s) subscribes the topics already there
        deadline = time.monotonic() + 120.0
        while procs[SIM].poll() is None and time.monotonic() < deadline:
            observer.spin(0.1)
        observer.spin(0.5)
        if procs[SIM].poll() is None:
            failures.append('the simulator did not end within 120 s')
        # A recorder that joined late takes the latched topics once it has subscribed to them (its
        # graph search) and matched their writers: stop nothing before that.
        observer.wait_for_subscriber(NODE_NAMES[REC], LATCHED_TOPICS, procs[REC])
        signals = {GAIT: (signal.SIGINT, signal.SIGTERM)[k % 2], REC: (signal.SIGTERM, signal.SIGINT)[k % 2],
                   PLAN: signal.SIGINT}
        for exe, sig in signals.items():
            if procs[exe].poll() is None:
                os.kill(procs[exe].pid, sig)
            else:
                failures.append(f'{exe} exited ({procs[exe].returncode}) before it was stopped')
        for exe in (GAIT, REC, PLAN):
            procs[exe].wait(timeout=60)
    finally:
        for proc in procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    texts = {exe: log.read_text(errors='replace') for exe, log in logs.items()}
    for exe in (SIM, GAIT, REC):
        if procs[exe].returncode != 0 or 'Traceback' in texts[exe]:
            failures.append(f'{exe} exit {procs[exe].returncode}:\n{texts[exe][-1500:]}')
    return failures, texts, bag


@pytest.mark.parametrize('k', range(len(ORDERS)), ids=['-'.join(NODE_NAMES[e] for e in o) for o in ORDERS])
def test_any_start_order_runs_the_robot(k: int, observer: Observer, planner_params: list[str],
                                        tmp_path: Path) -> None:
    from rosbags.highlevel import AnyReader

    order = ORDERS[k]
    failures, texts, bag = _run_in_order(order, k, observer, tmp_path, planner_params)
    assert not failures, '\n'.join(failures)
    final = observer.finals[-1] if observer.finals else {}
    assert final.get('end_reason') == 'duration reached', (final, texts[SIM][-2000:])
    assert float(final['sim_time_s']) >= DURATION_S
    assert int(final['commands_received']) >= 8 and final['commands_rejected'] == '0', final
    with AnyReader([bag]) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        odom = [c for c in reader.connections if c.topic == '/odom']
        # connections=[] would mean every topic to rosbags: only read /odom when the bag has it.
        bag_x = [reader.deserialize(raw, c.msgtype).pose.pose.position.x
                 for c, _, raw in reader.messages(connections=odom)] if odom else []
        status = [c for c in reader.connections if c.topic == GAIT_STATUS_TOPIC]
        statuses = [reader.deserialize(raw, c.msgtype).message
                    for c, _, raw in reader.messages(connections=status)] if status else []
    # The robot ran forward: by the simulator's final status (latched, so seen however late the
    # observer matched), and by /odom where the observer or the bag saw the whole run.
    assert float(final['distance_x_m']) > 0.2, ('the robot did not move forward', final)
    assert abs(float(final['distance_y_m'])) < float(final['distance_x_m']), final
    moved = [xs[-1] - xs[0] for xs in (observer.x, bag_x) if len(xs) >= 250 * DURATION_S * 0.99]
    assert all(m == pytest.approx(float(final['distance_x_m']), abs=0.1) for m in moved), (moved, final)
    for topic in LATCHED_TOPICS:
        assert counts.get(topic, 0) > 0, (topic, counts)
    # /gait/status keeps its start-up statuses for a recorder that joins later (STATUS_QOS): every
    # order's bag begins with the gait node's first one.
    assert statuses[:1] == ['waiting for a plan'], statuses
    # The simulator held t = 0 until the recorder had subscribed to its streamed topics
    # (wait_for_subscriber): in every order the bag has the whole run, from t = 0.
    for topic in ('/robot_description', '/force_plates', '/diagnostics', '/odom', '/tf', '/tf_static'):
        assert counts.get(topic, 0) > 0, f'{topic} not in the bag: {counts}\n{texts[REC][-3000:]}'
    assert counts['/odom'] >= 250 * DURATION_S, counts
    assert counts['/joint_states'] >= 500 * DURATION_S, counts
    if order.index(REC) > order.index(SIM):
        assert 'waiting for recorder to subscribe' in texts[SIM], texts[SIM][-2000:]
    if k == 0:
        _check_tf(bag)
    # A node that waited said what for.
    if order.index(SIM) > order.index(GAIT):
        assert 'waiting for a plan' in texts[GAIT] or 'no plan yet' in texts[GAIT]


def _compose(chain: list[tuple[Any, Any]]) -> tuple[Any, Any]:
    """Position and quaternion (xyzw) of the last frame of a chain of (translation, rotation)."""
    import numpy as np

    from tdrslip_ros.io.tf_frames import quat_mul, quat_rotate

    p, q = np.zeros(3), (0.0, 0.0, 0.0, 1.0)
    for t, r in chain:
        p = p + quat_rotate(q, t)
        q = quat_mul(q, r)
    return p, np.array(q)


def _check_tf(bag: Path) -> None:
    """/tf and /tf_static: readable by rosbags and mcap_ros2, every URDF frame and the plates in
    them, and a leg frame where pybullet's forward kinematics of the same state puts it."""
    import numpy as np
    import pybullet as pb
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    from rosbags.highlevel import AnyReader

    from hexapod_sim_node.robot_model import load_robot_config, read_params_section, rim_mesh_obj
    from hexapod_sim_node.world import World, sim_config_from_params
    from tdrslip_ros.graph import SIM_NODE
    from tdrslip_ros.io.tf_frames import urdf_links

    tf: dict[int, dict[str, tuple[str, Any, Any]]] = {}
    static: dict[str, tuple[str, Any, Any]] = {}
    with AnyReader([bag]) as reader:
        conns = {c.topic: c for c in reader.connections}
        assert conns['/tf'].msgtype == 'tf2_msgs/msg/TFMessage' and '/tf_static' in conns
        urdf = plates = joints = None
        for con, _, raw in reader.messages(connections=[conns[t] for t in
                                                         ('/tf', '/tf_static', '/robot_description',
                                                          '/force_plates', '/joint_states')]):
            msg = reader.deserialize(raw, con.msgtype)
            if con.topic == '/robot_description':
                urdf = msg.data
            elif con.topic == '/force_plates':
                plates = msg.data
            elif con.topic == '/joint_states':
                # a running state (t >= 1 s) at a stamp /odom shares (250 Hz vs 500 Hz)
                if joints is None and msg.header.stamp.sec >= 1 and msg.header.stamp.nanosec % 4_000_000 == 0:
                    joints = msg
            else:
                for x in msg.transforms:
                    stamp = x.header.stamp.sec * 1_000_000_000 + x.header.stamp.nanosec
                    tr, ro = x.transform.translation, x.transform.rotation
                    entry = (x.header.frame_id, np.array([tr.x, tr.y, tr.z]), (ro.x, ro.y, ro.z, ro.w))
                    frames = static if con.topic == '/tf_static' else tf.setdefault(stamp, {})
                    frames[x.child_frame_id] = entry
    assert urdf and plates and joints is not None
    assert 'package://tdrslip_hexapod/meshes/rim.obj' in urdf and 'file://' not in urdf
    assert (REPO / 'meshes' / 'rim.obj').read_text() == rim_mesh_obj(load_robot_config())
    children = set(static) | {c for frames in tf.values() for c in frames}
    assert set(urdf_links(urdf)) <= children | {'base_link'} and 'base_link' in children
    layers = [read_params_section(f, '', (SIM_NODE,))
              for f in (REPO / 'config' / 'sim.yaml', EXPERIMENT)]
    sim = sim_config_from_params({**layers[0], **layers[1]})
    assert set(sim.plate_names) <= set(static)
    assert static['force_plate_1'][1][0] == sim.plate_x[0]
    with next(bag.glob('*.mcap')).open('rb') as f:
        decoded = sum(1 for *_, msg in make_reader(f, decoder_factories=[DecoderFactory()])
                      .iter_decoded_messages(topics=['/tf', '/tf_static']) if msg.transforms)
    assert decoded == sum(conns[t].msgcount for t in ('/tf', '/tf_static'))

    # One state: odom -> base_link -> L1_beam -> L1_rim, composed from /tf, against pybullet.
    stamp = joints.header.stamp.sec * 1_000_000_000 + joints.header.stamp.nanosec
    frames = tf[stamp]
    chain = [frames[c] for c in ('base_link', 'L1_beam', 'L1_rim')]
    assert [parent for parent, _, _ in chain] == ['odom', 'base_link', 'L1_beam']
    p, q = _compose([(t, r) for _, t, r in chain])
    with World(load_robot_config().with_damper('1M'), sim) as world:
        c, rob = world.client, world.robot
        pb.resetBasePositionAndOrientation(rob, chain[0][1].tolist(), chain[0][2], physicsClientId=c)
        names = {pb.getJointInfo(rob, j, physicsClientId=c)[1].decode(): j for j in
                 range(pb.getNumJoints(rob, physicsClientId=c))}
        for name, value in zip(joints.name, joints.position, strict=True):
            pb.resetJointState(rob, names[name], value, 0.0, physicsClientId=c)
        state = pb.getLinkState(rob, names['L1_knee'], computeForwardKinematics=True, physicsClientId=c)
    assert np.allclose(p, state[4], atol=1e-6), (p, state[4])
    q = q if np.dot(q, state[5]) >= 0 else -q  # q and -q are the same rotation
    assert np.allclose(q, state[5], atol=1e-6), (q, state[5])  # pybullet's quaternions carry ~7 digits
