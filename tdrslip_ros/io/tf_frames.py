"""/tf and /tf_static for recorded bags, computed from the URDF and the simulator's topics.

No tf2_msgs type support is installable here (no wheel on the registries; see README, "In a ROS 2
workspace"), so nothing publishes tf over DDS: the recorder derives the transforms from what it
records and writes them as tf2_msgs/msg/TFMessage, serialized by rosbags' Jazzy type store.
- /tf_static: the URDF's fixed joints and the force plates' frames (odom -> <plate name>, at the
  centre of the plate's top surface, parallel to odom, as the wrench frames).
- /tf: odom -> base_link from each /odom message; parent link -> child link of every moving URDF
  joint from each /joint_states message (the joint's origin, then its rotation about its axis).
Pure numpy and xml: no ROS, no pybullet.
"""

from __future__ import annotations

import json
import math
import struct
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tdrslip_ros.graph import ODOM_FRAME
from tdrslip_ros.io.cdr import (
    HEADER_SIZE,
    STAMP,
    after_header,
    align,
    read_stamp,
    read_strings,
    skip_string,
    skip_strings,
)

TF_TYPE = 'tf2_msgs/msg/TFMessage'

#: (parent frame, child frame, translation xyz, rotation quaternion xyzw)
Transform = tuple[str, str, tuple[float, float, float], tuple[float, float, float, float]]


def quat_from_rpy(r: float, p: float, y: float) -> tuple[float, float, float, float]:
    """URDF fixed-axis roll, pitch, yaw as a quaternion (x, y, z, w)."""
    cr, sr, cp, sp, cy, sy = (math.cos(r / 2), math.sin(r / 2), math.cos(p / 2), math.sin(p / 2),
                              math.cos(y / 2), math.sin(y / 2))
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def quat_mul(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float, float]:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def quat_rotate(q: Sequence[float], v: Sequence[float] | np.ndarray) -> np.ndarray:
    x, y, z, w = q
    u = np.array([x, y, z])
    vv = np.asarray(v, dtype=float)
    rotated: np.ndarray = 2.0 * np.dot(u, vv) * u + (w * w - np.dot(u, u)) * vv + 2.0 * w * np.cross(u, vv)
    return rotated


@dataclass(frozen=True)
class Joint:
    name: str
    kind: str  # fixed, continuous, revolute, prismatic
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rotation: tuple[float, float, float, float]
    axis: tuple[float, float, float]


def _vector(element: ET.Element | None, key: str, default: str) -> tuple[float, float, float]:
    values = [float(v) for v in (element.get(key, default) if element is not None else default).split()]
    if len(values) != 3:
        msg = f'URDF: {key}="{" ".join(map(str, values))}" is not a 3-vector'
        raise ValueError(msg)
    return values[0], values[1], values[2]


def urdf_joints(urdf: str) -> list[Joint]:
    """The joints of a URDF, in file order."""
    root = ET.fromstring(urdf)
    out = []
    for j in root.iter('joint'):
        origin, axis_el = j.find('origin'), j.find('axis')
        xyz = _vector(origin, 'xyz', '0 0 0')
        rpy = _vector(origin, 'rpy', '0 0 0')
        axis = _vector(axis_el, 'xyz', '1 0 0')
        parent, child = j.find('parent'), j.find('child')
        if parent is None or child is None:
            msg = f'URDF joint {j.get("name")!r}: needs a parent and a child link'
            raise ValueError(msg)
        out.append(Joint(str(j.get('name')), str(j.get('type')), str(parent.get('link')),
                         str(child.get('link')), xyz, quat_from_rpy(*rpy), axis))
    return out


def urdf_links(urdf: str) -> list[str]:
    return [str(link.get('name')) for link in ET.fromstring(urdf).iter('link')]


def joint_transform(joint: Joint, position: float) -> Transform:
    """parent -> child of one joint at `position` (rad or m)."""
    if joint.kind in ('continuous', 'revolute'):
        ax, ay, az = joint.axis
        s = math.sin(position / 2.0) / math.sqrt(ax * ax + ay * ay + az * az)
        turn = (ax * s, ay * s, az * s, math.cos(position / 2.0))
        return joint.parent, joint.child, joint.xyz, quat_mul(joint.rotation, turn)
    if joint.kind == 'prismatic':
        shift = quat_rotate(joint.rotation, np.asarray(joint.axis) * position)
        xyz = (joint.xyz[0] + float(shift[0]), joint.xyz[1] + float(shift[1]), joint.xyz[2] + float(shift[2]))
        return joint.parent, joint.child, xyz, joint.rotation
    return joint.parent, joint.child, joint.xyz, joint.rotation


def plates_json(names: Sequence[str], x: Sequence[float], y: Sequence[float], length: Sequence[float],
                width: Sequence[float]) -> str:
    """The /force_plates message text: per plate its frame (name), centre of its top surface in
    odom (x, y, z = 0) and size (m); the frames are parallel to odom."""
    return json.dumps({'frame': ODOM_FRAME, 'plates': [
        {'name': n, 'x': float(a), 'y': float(b), 'z': 0.0, 'length': float(lx), 'width': float(wy)}
        for n, a, b, lx, wy in zip(names, x, y, length, width, strict=True)]})


def plate_transforms(text: str) -> list[Transform]:
    doc = json.loads(text)
    return [(doc['frame'], p['name'], (p['x'], p['y'], p['z']), (0.0, 0.0, 0.0, 1.0)) for p in doc['plates']]


def odometry_pose(data: bytes) -> tuple[int, str, str, tuple[float, ...]] | None:
    """Stamp (ns), frame_id, child_frame_id and the pose's 7 numbers (x, y, z, qx, qy, qz, qw) of a
    nav_msgs/Odometry in little-endian CDR, read in place: rclpy's deserializer is much slower,
    on the covariance arrays (docs/decisions.md, "/tf and /tf_static"). None for another encoding."""
    if data[:2] != b'\x00\x01':
        return None
    sec, nsec = read_stamp(data)
    frames = []
    off = HEADER_SIZE + STAMP.size
    for _ in range(2):  # frame_id, child_frame_id
        off = align(off, 4)
        end = skip_string(data, off)
        frames.append(data[off + 4:end - 1].decode())
        off = end
    return sec * 1_000_000_000 + nsec, frames[0], frames[1], struct.unpack_from('<7d', data, align(off, 8))


class JointStateReader:
    """Stamp (ns), names and positions of sensor_msgs/JointState messages in little-endian CDR, read
    in place (rclpy's deserializer builds every field: ~45 us a message, docs/decisions.md, issue 16).
    The names are decoded once per distinct name list and returned as the same tuple each time."""

    def __init__(self) -> None:
        self._names: dict[bytes, tuple[str, ...]] = {}

    def read(self, data: bytes) -> tuple[int, tuple[str, ...], tuple[float, ...]] | None:
        """None for another encoding."""
        if data[:2] != b'\x00\x01':
            return None
        sec, nsec = read_stamp(data)
        start = after_header(data)
        _, off = skip_strings(data, start)
        key = data[start:off]
        names = self._names.get(key)
        if names is None:
            names = self._names[key] = tuple(read_strings(data, start))
        off = align(off, 4)
        (m,) = struct.unpack_from('<I', data, off)
        return sec * 1_000_000_000 + nsec, names, struct.unpack_from(f'<{m}d', data, align(off + 4, 8))


class _Template:
    """A TFMessage of fixed frames as CDR bytes, with the byte offsets of its stamps and numbers:
    filling it costs far less than rosbags' serializer (docs/decisions.md, "/tf and /tf_static").
    The offsets are found by serializing once with a distinct marker value in every field."""

    def __init__(self, writer: TfWriter, frames: Sequence[tuple[str, str]]) -> None:
        marks = [(parent, child, (1e6 + 8 * i, 1e6 + 8 * i + 1, 1e6 + 8 * i + 2),
                  (1e6 + 8 * i + 3, 1e6 + 8 * i + 4, 1e6 + 8 * i + 5, 1e6 + 8 * i + 6))
                 for i, (parent, child) in enumerate(frames)]
        stamp = 123_456_789 * 1_000_000_000 + 987_654_321
        data = writer.serialize(stamp, marks)
        self.data = bytearray(data)
        sec, nsec = struct.pack('<i', 123_456_789), struct.pack('<I', 987_654_321)
        self.stamps = []
        start = 0
        for _ in frames:
            k = data.index(sec + nsec, start)
            self.stamps.append(k)
            start = k + 8
        self.numbers = [data.index(struct.pack('<d', 1e6 + 8 * i)) for i in range(len(frames))]
        for i, k in enumerate(self.numbers):
            assert data[k:k + 56] == struct.pack('<7d', *(1e6 + 8 * i + j for j in range(7)))

    def fill(self, stamp_ns: int, values: Sequence[tuple[Sequence[float], Sequence[float]]]) -> bytes:
        buf = self.data
        sec, nsec = stamp_ns // 1_000_000_000, stamp_ns % 1_000_000_000
        for k in self.stamps:
            struct.pack_into('<iI', buf, k, sec, nsec)
        for k, (xyz, q) in zip(self.numbers, values, strict=True):
            struct.pack_into('<7d', buf, k, *xyz, *q)
        return bytes(buf)


class TfWriter:
    """Turns URDF, /odom, /joint_states and /force_plates messages into TFMessage CDR bytes."""

    def __init__(self) -> None:
        from rosbags.typesys import Stores, get_typestore

        self._store = get_typestore(Stores.ROS2_JAZZY)
        t = self._store.types
        self._msg = (t[TF_TYPE], t['geometry_msgs/msg/TransformStamped'],
                     t['std_msgs/msg/Header'], t['builtin_interfaces/msg/Time'],
                     t['geometry_msgs/msg/Transform'], t['geometry_msgs/msg/Vector3'],
                     t['geometry_msgs/msg/Quaternion'])
        self.moving: dict[str, Joint] = {}
        self._static_joints: list[Transform] = []
        self._plates: list[Transform] = []
        self._templates: dict[tuple[tuple[str, str], ...], _Template] = {}
        self._plans: dict[tuple[str, ...], tuple[_Template | None, list[tuple[int, Joint]]]] = {}

    def set_urdf(self, urdf: str) -> None:
        joints = urdf_joints(urdf)
        self.moving = {j.name: j for j in joints if j.kind != 'fixed'}
        self._plans.clear()
        self._static_joints = [joint_transform(j, 0.0) for j in joints if j.kind == 'fixed']

    def set_plates(self, text: str) -> None:
        self._plates = plate_transforms(text)

    def static(self, stamp_ns: int) -> bytes:
        """All static transforms known so far (a /tf_static message replaces the earlier ones)."""
        return self.serialize(stamp_ns, [*self._static_joints, *self._plates])

    def joints(self, stamp_ns: int, names: Sequence[str], positions: Sequence[float]) -> bytes | None:
        """/tf of the moving joints named in one /joint_states message (None if none is known)."""
        key = tuple(names)
        plan = self._plans.get(key)
        if plan is None:
            plan = self._plans[key] = self._plan(key)
        template, entries = plan
        if len(positions) < len(key):  # fewer positions than names: the joints that have one
            entries = [(i, joint) for i, joint in entries if i < len(positions)]
            template = self.template([(j.parent, j.child) for _, j in entries]) if entries else None
        if template is None:
            return None
        values = [joint_transform(joint, float(positions[i]))[2:] for i, joint in entries]
        return template.fill(stamp_ns, values)

    def _plan(self, names: tuple[str, ...]) -> tuple[_Template | None, list[tuple[int, Joint]]]:
        """Per name list: the known moving joints (index in the message, joint) and their template."""
        entries = [(i, self.moving[n]) for i, n in enumerate(names) if n in self.moving]
        if not entries:
            return None, entries
        return self.template([(j.parent, j.child) for _, j in entries]), entries

    def template(self, frames: Sequence[tuple[str, str]]) -> _Template:
        key = tuple(frames)
        found = self._templates.get(key)
        if found is None:
            found = self._templates[key] = _Template(self, frames)
        return found

    def serialize(self, stamp_ns: int, transforms: Sequence[Transform]) -> bytes:
        tf_msg, stamped, header, time_, transform, vector, quat = self._msg
        stamp = time_(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        msg = tf_msg(transforms=[stamped(header=header(stamp=stamp, frame_id=parent), child_frame_id=child,
                                         transform=transform(translation=vector(x=xyz[0], y=xyz[1], z=xyz[2]),
                                                             rotation=quat(x=q[0], y=q[1], z=q[2], w=q[3])))
                                 for parent, child, xyz, q in transforms])
        data: Any = self._store.serialize_cdr(msg, TF_TYPE)
        return bytes(data)
