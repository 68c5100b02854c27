"""The CDR layout of the messages the simulator publishes: written (templates) and read (offsets).

Writing: pre-serialized messages that the sim loop updates in place and publishes as bytes (and
the gait node's /hip_trajectory windows, whose point layout is the same in every window).

Publishing a Python message from rclpy converts it field by field (~11 us for a WrenchStamped
here); publishing ready CDR bytes costs ~4 us. Each template is laid out once (little-endian
CDR, XCDR1 as Fast DDS writes for ROS 2: primitives aligned to their size from the start of the
payload, after the 4-byte encapsulation header); the loop then writes the stamp and the numeric
fields through numpy views. test_sim_cdr.py checks every template against rclpy's own
serialize_message.

Reading (the bag reader's fast path): `align`, `skip_string`, `after_header` and `STAMP` walk the
same layout.
"""

from __future__ import annotations

import itertools
import struct

import numpy as np

_ENCAPSULATION = b'\x00\x01\x00\x00'  # CDR, little endian
HEADER_SIZE = len(_ENCAPSULATION)  # offsets into a CDR buffer count the encapsulation header
STAMP = struct.Struct('<iI')  # builtin_interfaces/Time (sec, nanosec), first in every stamped message


def align(offset: int, n: int) -> int:
    """`offset` rounded up to a multiple of `n` counted from the start of the payload."""
    rel = offset - HEADER_SIZE
    return HEADER_SIZE + (rel + n - 1) // n * n


def skip_string(raw: bytes, offset: int) -> int:
    """The offset after the string (u32 length with its NUL, then the bytes) at `offset`."""
    offset = align(offset, 4)
    (n,) = struct.unpack_from('<I', raw, offset)
    return offset + 4 + int(n)


def after_header(raw: bytes) -> int:
    """The offset after a std_msgs/Header (stamp, frame_id) at the start of the payload."""
    return skip_string(raw, HEADER_SIZE + STAMP.size)


def read_stamp(raw: bytes) -> tuple[int, int]:
    """(sec, nanosec) of a stamped message (or of a Clock)."""
    sec, nanosec = STAMP.unpack_from(raw, HEADER_SIZE)
    return int(sec), int(nanosec)


class CdrTemplate:
    """A message's CDR bytes with writable views on its float64 fields."""

    def __init__(self) -> None:
        self.buf = bytearray(_ENCAPSULATION)
        self._views: list[tuple[int, int]] = []

    # building
    def _align(self, n: int) -> None:
        self.buf += b'\x00' * (align(len(self.buf), n) - len(self.buf))

    def stamp(self) -> CdrTemplate:
        assert len(self.buf) == HEADER_SIZE, 'the stamp must come first'
        self.buf += STAMP.pack(0, 0)
        return self

    def u32(self, value: int) -> CdrTemplate:
        self._align(4)
        self.buf += struct.pack('<I', value)
        return self

    def string(self, text: str) -> CdrTemplate:
        data = text.encode() + b'\x00'
        self.u32(len(data))
        self.buf += data
        return self

    def strings(self, texts: list[str]) -> CdrTemplate:
        self.u32(len(texts))
        for text in texts:
            self.string(text)
        return self

    def doubles(self, n: int, sequence: bool = False) -> CdrTemplate:
        """n float64 (a fixed array, or a sequence with its length when `sequence`); adds a view."""
        if sequence:
            self.u32(n)
        self._align(8)
        self._views.append((len(self.buf), n))
        self.buf += b'\x00' * (8 * n)
        return self

    def finish(self) -> list[np.ndarray]:
        """Writable float64 views, in the order the doubles blocks were added."""
        return [np.frombuffer(self.buf, dtype='<f8', count=n, offset=off) for off, n in self._views]

    # updating
    def set_stamp(self, ns: int) -> None:
        STAMP.pack_into(self.buf, HEADER_SIZE, ns // 1_000_000_000, ns % 1_000_000_000)

    def data(self) -> bytes:
        return bytes(self.buf)


def clock_template() -> CdrTemplate:
    """rosgraph_msgs/Clock: builtin_interfaces/Time clock."""
    t = CdrTemplate().stamp()
    t.finish()
    return t


def wrench_stamped_template(frame_id: str) -> tuple[CdrTemplate, np.ndarray]:
    """geometry_msgs/WrenchStamped; the view holds force x, y, z then torque x, y, z."""
    t = CdrTemplate().stamp().string(frame_id).doubles(6)
    return t, t.finish()[0]


def joint_state_template(names: list[str]) -> tuple[CdrTemplate, np.ndarray, np.ndarray, np.ndarray]:
    """sensor_msgs/JointState with empty frame_id; views: position, velocity, effort."""
    n = len(names)
    t = CdrTemplate().stamp().string('').strings(names)
    t.doubles(n, sequence=True).doubles(n, sequence=True).doubles(n, sequence=True)
    pos, vel, eff = t.finish()
    return t, pos, vel, eff


def odometry_template(frame_id: str, child_frame_id: str) -> tuple[CdrTemplate, np.ndarray, np.ndarray]:
    """nav_msgs/Odometry, zero covariances; views: pose (x y z qx qy qz qw), twist (linear, angular)."""
    t = CdrTemplate().stamp().string(frame_id).string(child_frame_id)
    t.doubles(7).doubles(36).doubles(6).doubles(36)
    pose, _, twist, _ = t.finish()
    return t, pose, twist


def joint_trajectory_template(names: list[str], rel_ns: list[int]
                              ) -> tuple[CdrTemplate, np.ndarray, np.ndarray, np.ndarray]:
    """trajectory_msgs/JointTrajectory, empty frame_id, one point per time_from_start in `rel_ns`
    (>= 0, ns), each with positions, velocities and effort of len(names) and no accelerations.
    Views (n_points, n_joints): positions, velocities, effort (the gait node's windows: filling
    them replaces a Python message of every point that rclpy then converts)."""
    n = len(names)
    t = CdrTemplate().stamp().string('').strings(names).u32(len(rel_ns))
    for ns in rel_ns:
        t.doubles(n, sequence=True).doubles(n, sequence=True).u32(0).doubles(n, sequence=True)
        t.u32(ns // 1_000_000_000).u32(ns % 1_000_000_000)  # builtin_interfaces/Duration: int32, uint32
    blocks = []
    for k in range(3):
        offsets = [off for off, _ in t._views[k::3]]
        stride = offsets[1] - offsets[0] if len(offsets) > 1 else 8 * n
        assert all(b - a == stride for a, b in itertools.pairwise(offsets)), 'uneven point layout'
        blocks.append(np.ndarray((len(rel_ns), n), dtype='<f8', buffer=t.buf, offset=offsets[0],
                                 strides=(stride, 8)))
    return t, blocks[0], blocks[1], blocks[2]
