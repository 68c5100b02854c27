"""tdrslip_ros.io.tf_frames: URDF joints to transforms, and the fast TFMessage template (no ROS)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rosbags.typesys import Stores, get_typestore

from hexapod_sim_node.robot_model import generate_urdf, load_robot_config
from tdrslip_ros.graph import HIP_JOINTS, KNEE_JOINTS
from tdrslip_ros.io.tf_frames import (
    TF_TYPE,
    JointStateReader,
    TfWriter,
    joint_transform,
    odometry_pose,
    plates_json,
    quat_rotate,
    urdf_joints,
)


def test_revolute_joint_turns_about_its_axis():
    (joint,) = [j for j in urdf_joints(generate_urdf(load_robot_config(), 'x.obj')) if j.name == 'L1_knee']
    parent, child, xyz, q = joint_transform(joint, math.pi / 2)
    assert (parent, child) == ('L1_beam', 'L1_rim') and xyz[2] == pytest.approx(-load_robot_config().leg_l)
    # +90 deg about +y takes +x to -z
    assert quat_rotate(q, (1.0, 0.0, 0.0)) == pytest.approx(np.array([0.0, 0.0, -1.0]), abs=1e-12)


def test_template_bytes_equal_rosbags_serializer_and_read_back():
    tf = TfWriter()
    tf.set_urdf(generate_urdf(load_robot_config(), 'x.obj'))
    names, positions = [*HIP_JOINTS, *KNEE_JOINTS], [0.1 * i - 0.4 for i in range(12)]
    stamp = 12 * 1_000_000_000 + 345_678_901
    fast = tf.joints(stamp, names, positions)
    slow = tf.serialize(stamp, [joint_transform(tf.moving[n], q)
                                for n, q in zip(names, positions, strict=True)])
    assert fast == slow
    assert tf.joints(stamp + 1, names, positions) != fast  # the template is refilled, not reused stale
    msg = get_typestore(Stores.ROS2_JAZZY).deserialize_cdr(fast, TF_TYPE)
    assert [t.child_frame_id for t in msg.transforms] == [f'{n[:2]}_{"beam" if "hip" in n else "rim"}'
                                                           for n in names]
    assert msg.transforms[0].header.stamp.nanosec == 345_678_901


def test_static_transforms_hold_the_plates():
    tf = TfWriter()
    tf.set_plates(plates_json(['force_plate_1'], [2.0], [0.1], [0.6], [0.6]))
    msg = get_typestore(Stores.ROS2_JAZZY).deserialize_cdr(tf.static(0), TF_TYPE)
    (plate,) = msg.transforms
    assert (plate.header.frame_id, plate.child_frame_id) == ('odom', 'force_plate_1')
    assert (plate.transform.translation.x, plate.transform.translation.y) == (2.0, 0.1)


def test_odometry_pose_reads_rclpy_cdr():
    from nav_msgs.msg import Odometry
    from rclpy.serialization import serialize_message

    msg = Odometry(child_frame_id='base_link')
    msg.header.frame_id, msg.header.stamp.sec, msg.header.stamp.nanosec = 'odom', 3, 5
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    p.x, p.y, p.z, q.x, q.y, q.z, q.w = 1.5, -2.0, 0.25, 0.1, 0.2, 0.3, 0.9
    assert odometry_pose(serialize_message(msg)) == (3_000_000_005, 'odom', 'base_link',
                                                     (1.5, -2.0, 0.25, 0.1, 0.2, 0.3, 0.9))
    msg.header.frame_id = 'od'  # other string lengths, other padding
    msg.child_frame_id = 'b'
    assert odometry_pose(serialize_message(msg))[1:3] == ('od', 'b')


def test_joint_state_reader_reads_rclpy_cdr_and_joints_match_the_message_path():
    """The recorder's in-place JointState read gives what rclpy's deserializer gives, for other
    string lengths too, and the /tf bytes it makes equal those made from the message's fields."""
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import JointState

    tf = TfWriter()
    tf.set_urdf(generate_urdf(load_robot_config(), 'x.obj'))
    reader = JointStateReader()
    rng = np.random.default_rng(3)
    names = [*HIP_JOINTS, *KNEE_JOINTS]
    for frame_id, extra in (('', []), ('b', ['x']), ('base_link', ['wheel', 'ab'])):
        msg = JointState(name=names + extra, position=list(rng.normal(size=len(names) + len(extra))),
                         velocity=[0.5] * (len(names) + len(extra)))
        msg.header.frame_id, msg.header.stamp.sec, msg.header.stamp.nanosec = frame_id, 7, 11
        data = serialize_message(msg)
        stamp, got_names, positions = reader.read(data)
        back = deserialize_message(data, JointState)
        assert (stamp, got_names, positions) == (7_000_000_011, tuple(back.name), tuple(back.position))
        assert reader.read(data)[1] is got_names  # decoded once per name list
        pairs = zip(back.name, back.position, strict=True)
        expected = tf.serialize(stamp, [joint_transform(tf.moving[n], q) for n, q in pairs if n in tf.moving])
        assert tf.joints(stamp, got_names, positions) == expected
    # fewer positions than names: the joints that have one
    assert tf.joints(5, tuple(names), (0.1, 0.2)) == tf.serialize(
        5, [joint_transform(tf.moving[n], q) for n, q in zip(names[:2], (0.1, 0.2), strict=True)])
    assert tf.joints(5, ('nothing',), (1.0,)) is None
