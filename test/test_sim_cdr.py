"""The simulator's pre-serialized messages decode to the intended messages, same size as rclpy's;
its JointTrajectory reader reads what rclpy serializes.

(rclpy leaves alignment padding uninitialised, so the bytes are compared through decoding.)
"""

from __future__ import annotations

import struct

import numpy as np
import pytest
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from hexapod_sim_node.cdr import (
    CdrReadError,
    clock_template,
    joint_state_template,
    odometry_template,
    read_joint_trajectory,
    wrench_stamped_template,
)
from hexapod_sim_node.robot_model import HIP_JOINTS, KNEE_JOINTS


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


def _window(n: int, velocities: bool, effort: bool, seed: int):
    from builtin_interfaces.msg import Duration
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    rng = np.random.default_rng(seed)
    msg = JointTrajectory()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 7, 123_456_789
    msg.header.frame_id = 'base_link' * seed  # '' for seed 0: shifts every later alignment
    msg.joint_names = [str(name) for name in rng.permutation(HIP_JOINTS)]
    for i in range(n):
        p = JointTrajectoryPoint(positions=rng.normal(size=6).tolist(),
                                 accelerations=rng.normal(size=i % 3).tolist())
        if velocities:
            p.velocities = rng.normal(size=6).tolist()
        if effort:
            p.effort = rng.normal(size=6).tolist()
        p.time_from_start = Duration(sec=i // 7, nanosec=(i * 2_000_003) % 1_000_000_000)
        msg.points.append(p)
    return msg


def test_joint_trajectory_reader_matches_rclpy():
    for seed, (n, velocities, effort) in enumerate([(125, True, True), (3, False, True), (1, True, False),
                                                    (0, False, False), (40, False, False)]):
        msg = _window(n, velocities, effort, seed)
        stamp, names, points = read_joint_trajectory(serialize_message(msg))
        assert stamp == 7 * 1_000_000_000 + 123_456_789
        assert names == list(msg.joint_names)
        assert len(points) == n
        for (pos, vel, eff, tfs), ref in zip(points, msg.points, strict=True):
            assert pos.tolist() == list(ref.positions)
            assert vel.tolist() == list(ref.velocities) and eff.tolist() == list(ref.effort)
            assert tfs == ref.time_from_start.sec * 1_000_000_000 + ref.time_from_start.nanosec


def test_joint_trajectory_reader_rejects_broken_bytes():
    data = serialize_message(_window(10, True, True, 1))
    for bad in (data[:len(data) // 2], data[:3], b'\x00\x00' + data[2:]):
        with pytest.raises(CdrReadError):
            read_joint_trajectory(bad)
    # a sequence length pointing past the end
    with pytest.raises(CdrReadError):
        read_joint_trajectory(data[:12] + struct.pack('<I', 10**9) + data[16:])
