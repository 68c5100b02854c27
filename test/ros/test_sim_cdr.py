"""The simulator's pre-serialized messages decode to the intended messages, same size as rclpy's.

(rclpy leaves alignment padding uninitialised, so the bytes are compared through decoding.)
"""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from tdrslip_ros.graph import HIP_JOINTS, KNEE_JOINTS
from tdrslip_ros.io.cdr import (
    clock_template,
    joint_state_template,
    odometry_template,
    wrench_stamped_template,
)


def _same(data, msg):
    ref = serialize_message(msg)
    assert len(data) == len(ref)
    assert deserialize_message(ref, type(msg)) == deserialize_message(data, type(msg))


NS = 12 * 1_000_000_000 + 345_678_000


def test_clock():
    t = clock_template()
    t.set_stamp(NS)
    m = Clock()
    m.clock.sec, m.clock.nanosec = 12, 345_678_000
    _same(t.data(), m)


def test_wrench_stamped():
    t, view = wrench_stamped_template('force_plate_1')
    t.set_stamp(NS)
    view[:] = [1.5, -2.0, 30.25, 0.1, -0.2, 0.3]
    m = deserialize_message(t.data(), WrenchStamped)
    assert m.header.frame_id == 'force_plate_1' and m.header.stamp.nanosec == 345_678_000
    assert [m.wrench.force.x, m.wrench.force.z, m.wrench.torque.y] == [1.5, 30.25, -0.2]
    _same(t.data(), m)


def test_joint_state():
    names = [*HIP_JOINTS, *KNEE_JOINTS]
    t, pos, vel, eff = joint_state_template(names)
    t.set_stamp(NS)
    pos[:], vel[:], eff[:] = np.arange(12.0), -np.arange(12.0), np.full(12, 0.5)
    m = deserialize_message(t.data(), JointState)
    assert list(m.name) == names and list(m.velocity) == list(-np.arange(12.0))
    _same(t.data(), m)


def test_odometry():
    t, pose, twist = odometry_template('odom', 'base_link')
    t.set_stamp(NS)
    pose[:] = [1, 2, 3, 0, 0, 0.6, 0.8]
    twist[:] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    m = deserialize_message(t.data(), Odometry)
    assert m.child_frame_id == 'base_link' and m.pose.pose.orientation.w == 0.8
    assert m.twist.twist.angular.z == 0.6
    _same(t.data(), m)


def test_joint_trajectory():
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from tdrslip_ros.io.cdr import joint_trajectory_template

    rel = [j * 2_000_000 for j in range(126)] + [1_500_000_000]  # one point past a whole second
    t, q, v, e = joint_trajectory_template(list(HIP_JOINTS), rel)
    t.set_stamp(NS)
    rng = np.random.default_rng(1)
    values = rng.normal(size=(3, len(rel), 6))
    q[:], v[:], e[:] = values
    m = JointTrajectory(joint_names=list(HIP_JOINTS))
    m.header.stamp.sec, m.header.stamp.nanosec = 12, 345_678_000
    for j, ns in enumerate(rel):
        m.points.append(JointTrajectoryPoint(
            positions=values[0, j].tolist(), velocities=values[1, j].tolist(), effort=values[2, j].tolist(),
            time_from_start=Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)))
    # rclpy's serialize_message pads its buffer beyond the message here, so decode both and compare.
    assert deserialize_message(t.data(), JointTrajectory) == m
    assert deserialize_message(serialize_message(m), JointTrajectory) == m


def test_read_joint_trajectory_equals_the_message_path():
    """The simulator's in-place read of a window gives the arrays of the deserialized message, bit
    for bit, for the gait node's template and for rclpy-serialized windows (another joint order,
    velocities and effort empty, odd string lengths); any other layout is left to the message path."""
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from hexapod_sim_node.node import HexapodSimNode
    from tdrslip_ros.io.cdr import joint_trajectory_template, read_joint_trajectory

    def same(data):
        got = read_joint_trajectory(data)
        ref = HexapodSimNode._arrays(deserialize_message(data, JointTrajectory))
        assert got is not None
        assert (got.stamp_ns, got.joint_names) == (ref.stamp_ns, ref.joint_names)
        for a, b in zip(got[2:], ref[2:], strict=True):
            assert (a is None and b is None) or (a.dtype == b.dtype and np.array_equal(a, b))

    rng = np.random.default_rng(2)
    rel = [j * 2_000_000 for j in range(126)] + [1_500_000_000]
    t, q, v, e = joint_trajectory_template(list(HIP_JOINTS), rel)
    t.set_stamp(NS)
    q[:], v[:], e[:] = rng.normal(size=(3, len(rel), 6))
    same(t.data())

    def window(names, n_pos=6, vel=True, eff=True, acc=0, frame='', vel_from=0):
        m = JointTrajectory(joint_names=names)
        m.header.frame_id, m.header.stamp.sec, m.header.stamp.nanosec = frame, 3, 7
        for j in range(5):
            m.points.append(JointTrajectoryPoint(
                positions=rng.normal(size=n_pos).tolist(),
                velocities=rng.normal(size=6).tolist() if vel and j >= vel_from else [],
                accelerations=[0.0] * acc, effort=rng.normal(size=6).tolist() if eff else [],
                time_from_start=Duration(sec=j, nanosec=10 * j)))
        return serialize_message(m)

    same(window(list(reversed(HIP_JOINTS))))
    same(window(list(HIP_JOINTS), vel=False, eff=False, frame='odom'))
    same(window(list(HIP_JOINTS), eff=False, frame='ab'))
    for bad in (window(list(HIP_JOINTS), n_pos=5), window(list(HIP_JOINTS), acc=6),
                window(list(HIP_JOINTS), vel_from=2), b'\x00\x00\x00\x00' + b'\x00' * 40):
        assert read_joint_trajectory(bad) is None
