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
same layout; `read_joint_trajectory` reads the simulator's /hip_trajectory windows in place (rclpy's
deserializer builds a Python object of every point).
"""

from __future__ import annotations

import itertools
import struct
from typing import NamedTuple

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


def skip_strings(raw: bytes, offset: int) -> tuple[int, int]:
    """(count, offset after) of the sequence<string> (u32 count, then the strings) at `offset`."""
    offset = align(offset, 4)
    (count,) = struct.unpack_from('<I', raw, offset)
    offset += 4
    for _ in range(count):
        offset = skip_string(raw, offset)
    return int(count), offset


def read_strings(raw: bytes, offset: int) -> list[str]:
    """The strings of the sequence<string> at `offset`."""
    offset = align(offset, 4)
    (count,) = struct.unpack_from('<I', raw, offset)
    offset += 4
    out = []
    for _ in range(count):
        offset = align(offset, 4)
        (n,) = struct.unpack_from('<I', raw, offset)
        out.append(raw[offset + 4:offset + 3 + n].decode())
        offset += 4 + n
    return out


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


class TrajectoryArrays(NamedTuple):
    """A trajectory_msgs/JointTrajectory as arrays: header stamp (ns), joint names, per point its
    time_from_start (ns, shape (n,)) and positions, velocities, effort (n, len(names)); velocities
    and effort are None when every point leaves them empty."""

    stamp_ns: int
    joint_names: list[str]
    time_from_start_ns: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray | None
    effort: np.ndarray | None


def read_joint_trajectory(raw: bytes) -> TrajectoryArrays | None:
    """The arrays of a JointTrajectory in little-endian CDR whose points all have one position per
    joint, no accelerations and velocities and effort either per joint in every point or empty in
    every point (the gait node's windows). None for any other message: the caller then deserializes
    it and says what is wrong with it."""
    if raw[:2] != _ENCAPSULATION[:2] or len(raw) < HEADER_SIZE + STAMP.size + 4:
        return None
    u32 = struct.Struct('<I').unpack_from
    try:
        sec, nanosec = STAMP.unpack_from(raw, HEADER_SIZE)
        start = after_header(raw)
        n_names, off = skip_strings(raw, start)
        names = read_strings(raw, start)
        off = align(off, 4)
        (n_points,) = u32(raw, off)
        off += 4
        m = n_names
        if n_points == 0 or m == 0:
            return None
        starts = np.empty((3, n_points), dtype=np.int64)  # byte offsets of positions, velocities, effort
        counts = [0, 0, 0]
        t_ns = np.empty(n_points, dtype=np.int64)
        for i in range(n_points):
            for field in (0, 1, None, 2):  # positions, velocities, accelerations, effort
                off = align(off, 4)
                (n,) = u32(raw, off)
                off += 4
                if field is None:
                    if n:
                        return None
                    continue
                if n not in (0, m) or (field == 0 and n != m) or (i and n != counts[field]):
                    return None
                counts[field] = n
                if n:
                    off = align(off, 8)
                    starts[field, i] = off
                    off += 8 * n
            off = align(off, 4)
            t_sec, t_nsec = STAMP.unpack_from(raw, off)
            t_ns[i] = t_sec * 1_000_000_000 + t_nsec
            off += STAMP.size
    except (struct.error, UnicodeDecodeError):
        return None
    doubles = np.frombuffer(raw, dtype='<f8', offset=HEADER_SIZE, count=(len(raw) - HEADER_SIZE) // 8)
    cols = np.arange(m)

    def gather(field: int) -> np.ndarray | None:
        if not counts[field]:
            return None
        index = (starts[field] - HEADER_SIZE)[:, None] // 8 + cols  # doubles sit 8-aligned in the payload
        out: np.ndarray = doubles[index].astype(np.float64)
        return out

    positions = gather(0)
    assert positions is not None
    return TrajectoryArrays(sec * 1_000_000_000 + nanosec, names, t_ns, positions, gather(1), gather(2))
