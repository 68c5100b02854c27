"""tdrslip_ros.tf_frames: URDF joints to transforms, and the fast TFMessage template (no ROS)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rosbags.typesys import Stores, get_typestore

from hexapod_sim_node.robot_model import HIP_JOINTS, KNEE_JOINTS, generate_urdf, load_robot_config
from tdrslip_ros.tf_frames import TF_TYPE, TfWriter, joint_transform, plates_json, quat_rotate, urdf_joints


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
