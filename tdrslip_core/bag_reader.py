"""Read one experiment run's rosbag2/MCAP bag into arrays (rosbags ``AnyReader``; no rclpy).

What the analysis needs from a bag (see hexapod_sim_node/node.py and tdrslip_ros/plan_msgs.py):

- ``/odom`` nav_msgs/Odometry: body pose and twist; the twist is in the child (body) frame and is
  rotated into the world frame here.
- ``/joint_states`` sensor_msgs/JointState: hips then knees (names from the message).
- ``/<plate>/wrench`` geometry_msgs/WrenchStamped (every topic of that type is a plate).
- ``/plan/summary``, ``/plan/prediction`` (and ``/plan/trajectory``): the latched plan.
- ``/robot_description`` (URDF: total mass, hip positions, rim radius), ``/diagnostics``
  (the simulator's final 'end_reason').

Times are the messages' header stamps (sim time), not the recorder's log times.

Speed: the high-rate topics are decoded without deserialising each message. Every message of a
topic published by the simulator has the same CDR layout and length (fixed frame ids and joint
names), so the raw bytes are stacked into one (n, length) array and the float64 fields are cut
out as columns at offsets found by walking the CDR of the first message. A topic whose messages
differ in length falls back to rosbags' deserialiser, message by message.

The MCAP file is opened directly (rosbags' AnyReader on the ``.mcap``; ``metadata.yaml`` is not
needed). One that AnyReader cannot open (a killed recorder: no footer, no summary) is read by a
linear scan of its complete chunks (``tdrslip_core.bags.scan``) with a warning saying so.
"""

from __future__ import annotations

import math
import re
import struct
import xml.etree.ElementTree as ET
from collections import defaultdict
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import numpy as np
import numpy.typing as npt

from tdrslip_core.analysis import MassModel
from tdrslip_core.bags import BagError, ScanResult, find_storage, scan

FloatArray = npt.NDArray[np.float64]

ODOM_TOPIC: Final = '/odom'
JOINT_TOPIC: Final = '/joint_states'
SUMMARY_TOPIC: Final = '/plan/summary'
PREDICTION_TOPIC: Final = '/plan/prediction'
TRAJECTORY_TOPIC: Final = '/plan/trajectory'
DESCRIPTION_TOPIC: Final = '/robot_description'
DIAGNOSTICS_TOPIC: Final = '/diagnostics'
GAIT_STATUS_TOPIC: Final = '/gait/status'
WRENCH_TYPE: Final = 'geometry_msgs/msg/WrenchStamped'
PREDICTION_LABEL: Final = 'channel:t_s,vx_mps,vz_mps,fx_n,fz_n'
SIM_STATUS: Final = 'hexapod_sim'
_LATCHED: Final = (SUMMARY_TOPIC, PREDICTION_TOPIC, TRAJECTORY_TOPIC, DESCRIPTION_TOPIC, DIAGNOSTICS_TOPIC)


class BagReadError(ValueError):
    """A bag cannot be analysed; the message names the file and what is missing."""


@dataclass(frozen=True)
class Robot:
    """What the analysis needs from the URDF."""

    mass_kg: float
    hip_xyz: dict[str, tuple[float, float, float]]  # leg name ('L1') -> hip in the body frame
    knee_offset: tuple[float, float, float]  # passive joint in the beam frame
    rim_radius_m: float
    rim_center: tuple[float, float]  # (x, z) of the rim centre in the rim frame
    masses: MassModel | None = None  # link masses and CoMs (whole-robot CoM); None: URDF without them

    @property
    def reach_m(self) -> float:
        """Largest |x| of a hip plus the leg's length: how far ahead/behind the CoM a foot can be."""
        return max(abs(v[0]) for v in self.hip_xyz.values()) + math.hypot(*self.knee_offset)


@dataclass(frozen=True)
class PlanInfo:
    """The latched plan: summary key-values and the model's stride prediction (5, N)."""

    values: dict[str, str]
    prediction: FloatArray  # rows t_s, vx, vz, fx, fz

    def number(self, key: str) -> float:
        try:
            return float(self.values[key])
        except (KeyError, ValueError):
            return math.nan


@dataclass(frozen=True)
class RunData:
    """One run's bag as arrays (sim-time seconds)."""

    path: Path
    odom_t: FloatArray  # (n,)
    position: FloatArray  # (n, 3) world
    quaternion: FloatArray  # (n, 4) x, y, z, w
    velocity: FloatArray  # (n, 3) world frame
    angular_velocity: FloatArray  # (n, 3) body frame
    joint_t: FloatArray
    joint_names: tuple[str, ...]
    joint_position: FloatArray  # (m, joints)
    joint_velocity: FloatArray
    plate_names: tuple[str, ...]
    plate_t: FloatArray  # common stamps of the plates
    plate_force: FloatArray  # (k, 3) summed over the plates
    plan: PlanInfo
    robot: Robot | None
    end_reason: str
    message_count: int
    warnings: tuple[str, ...] = field(default=())
    #: The simulator's last /diagnostics values (e.g. its disturbance_* keys, issue 15).
    sim_values: dict[str, str] = field(default_factory=dict)
    #: Every /gait/status message's values, in order (gait start, ramp end, the stride feedback's decisions).
    gait_status: tuple[dict[str, str], ...] = field(default=())

    @property
    def pitch(self) -> FloatArray:
        """Body pitch (rad, about +y; positive = nose down) from the quaternion."""
        x, y, z, w = self.quaternion.T
        s = np.clip(2.0 * (w * y - z * x), -1.0, 1.0)
        return np.asarray(np.arcsin(s), dtype=np.float64)

    @property
    def yaw(self) -> FloatArray:
        """Body yaw (rad, about +z) from the quaternion."""
        x, y, z, w = self.quaternion.T
        return np.asarray(np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)), dtype=np.float64)


# --- CDR layout ---------------------------------------------------------------------------------

def _align(off: int, n: int) -> int:
    """Align an offset into the CDR buffer (offsets count the 4-byte encapsulation header)."""
    rel = off - 4
    return 4 + (rel + n - 1) // n * n


def _skip_string(raw: bytes, off: int) -> int:
    off = _align(off, 4)
    (n,) = struct.unpack_from('<I', raw, off)
    return off + 4 + int(n)


def _skip_header(raw: bytes) -> int:
    return _skip_string(raw, 12)  # stamp (8 bytes after the encapsulation header), frame_id


def _stamps(block: npt.NDArray[np.uint8]) -> FloatArray:
    sec = block[:, 4:8].copy().view('<i4')[:, 0].astype(np.float64)
    nsec = block[:, 8:12].copy().view('<u4')[:, 0].astype(np.float64)
    return np.asarray(sec + nsec * 1e-9, dtype=np.float64)


def _doubles(block: npt.NDArray[np.uint8], off: int, count: int) -> FloatArray:
    return np.asarray(block[:, off:off + 8 * count].copy().view('<f8'), dtype=np.float64)


def _stack(raws: Sequence[bytes]) -> npt.NDArray[np.uint8] | None:
    size = len(raws[0])
    if any(len(r) != size for r in raws):
        return None
    return np.frombuffer(b''.join(raws), dtype=np.uint8).reshape(len(raws), size)


# --- decoders: fast path on stacked bytes, slow path through rosbags ------------------------------

def _decode_wrench(raws: Sequence[bytes], deser: Any) -> tuple[FloatArray, FloatArray]:
    block = _stack(raws)
    if block is not None:
        off = _align(_skip_header(raws[0]), 8)
        return _stamps(block), _doubles(block, off, 3)
    msgs = [deser(r, WRENCH_TYPE) for r in raws]
    t = np.array([m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in msgs])
    f = np.array([[m.wrench.force.x, m.wrench.force.y, m.wrench.force.z] for m in msgs])
    return t, f.reshape(-1, 3)


def _decode_odom(raws: Sequence[bytes], deser: Any) -> tuple[FloatArray, ...]:
    block = _stack(raws)
    if block is not None:
        off = _align(_skip_string(raws[0], _skip_header(raws[0])), 8)  # child_frame_id
        pose = _doubles(block, off, 7)
        twist = _doubles(block, off + 8 * (7 + 36), 6)
        t = _stamps(block)
    else:
        msgs = [deser(r, 'nav_msgs/msg/Odometry') for r in raws]
        t = np.array([m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in msgs])
        pose = np.array([[m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z,
                          m.pose.pose.orientation.x, m.pose.pose.orientation.y, m.pose.pose.orientation.z,
                          m.pose.pose.orientation.w] for m in msgs]).reshape(-1, 7)
        twist = np.array([[m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.linear.z,
                           m.twist.twist.angular.x, m.twist.twist.angular.y, m.twist.twist.angular.z]
                          for m in msgs]).reshape(-1, 6)
    quat = pose[:, 3:7]
    v_world = np.einsum('nij,nj->ni', rotation_matrices(quat), twist[:, :3])
    return t, pose[:, :3], quat, v_world, twist[:, 3:6]


def _decode_joints(raws: Sequence[bytes], deser: Any
                   ) -> tuple[FloatArray, tuple[str, ...], FloatArray, FloatArray]:
    block = _stack(raws)
    if block is not None:
        raw = raws[0]
        off = _align(_skip_header(raw), 4)
        (count,) = struct.unpack_from('<I', raw, off)
        off += 4
        names = []
        for _ in range(count):
            off = _align(off, 4)
            (n,) = struct.unpack_from('<I', raw, off)
            names.append(raw[off + 4:off + 4 + n - 1].decode())
            off += 4 + n
        cols = []
        for _ in range(2):  # position, velocity
            off = _align(off, 4)
            (k,) = struct.unpack_from('<I', raw, off)
            off = _align(off + 4, 8)
            cols.append(_doubles(block, off, k) if k == count else np.full((len(raws), count), np.nan))
            off += 8 * k
        return _stamps(block), tuple(names), cols[0], cols[1]
    msgs = [deser(r, 'sensor_msgs/msg/JointState') for r in raws]
    names = list(msgs[0].name)
    keep = [m for m in msgs if list(m.name) == names and len(m.position) == len(names)
            and len(m.velocity) == len(names)]
    t = np.array([m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in keep])
    q = np.array([list(m.position) for m in keep]).reshape(-1, len(names))
    v = np.array([list(m.velocity) for m in keep]).reshape(-1, len(names))
    return t, tuple(names), q, v


def rotation_matrices(quat: FloatArray) -> FloatArray:
    """Rotation matrices (n, 3, 3), body to world, of unit quaternions (n, 4) x, y, z, w."""
    x, y, z, w = quat.T
    return np.asarray(np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], axis=-1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], axis=-1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1), dtype=np.float64)


# --- URDF -----------------------------------------------------------------------------------------

def _xyz(elem: ET.Element | None) -> tuple[float, float, float]:
    if elem is None:
        return (0.0, 0.0, 0.0)
    vals = [float(v) for v in elem.get('xyz', '0 0 0').split()]
    return (vals[0], vals[1], vals[2])


def parse_urdf(text: str) -> Robot:
    """Mass, hip positions and rim geometry from the simulator's URDF.

    The rim is a thin half ring of radius r (hexapod_sim_node.robot_model.rim_inertia): its
    inertia about its centre of mass is m r^2 (1 - 4 / pi^2), which gives r; its centre of mass
    lies 2 r / pi from the rim centre towards the middle of the arc, which gives phi0 and with
    it the rim centre (r sin phi0, r cos phi0) in the rim frame.
    """
    root = ET.fromstring(text)
    mass = 0.0
    rim: tuple[float, tuple[float, float, float], float] | None = None
    inertials: dict[str, tuple[float, tuple[float, float, float]]] = {}
    for link in root.iter('link'):
        inertial = link.find('inertial')
        if inertial is None:
            continue
        m_el = inertial.find('mass')
        m = float(m_el.get('value', '0')) if m_el is not None else 0.0
        mass += m
        inertials[link.get('name', '')] = (m, _xyz(inertial.find('origin')))
        if link.get('name', '').endswith('_rim') and rim is None:
            i_el = inertial.find('inertia')
            iyy = float(i_el.get('iyy', 'nan')) if i_el is not None else math.nan
            rim = (m, _xyz(inertial.find('origin')), iyy)
    hips: dict[str, tuple[float, float, float]] = {}
    knee = (0.0, 0.0, 0.0)
    for joint in root.iter('joint'):
        name = joint.get('name', '')
        if name.endswith('_hip'):
            hips[name[:-4]] = _xyz(joint.find('origin'))
        elif name.endswith('_knee'):
            knee = _xyz(joint.find('origin'))
    if mass <= 0.0 or not hips or rim is None:
        msg = 'robot_description: URDF without link masses, *_hip joints or *_rim links'
        raise BagReadError(msg)
    m_rim, com, iyy = rim
    # The URDF inertia is about the CoM and includes a width term only in ixx/izz.
    r = math.sqrt(iyy / (m_rim * (1.0 - 4.0 / math.pi**2)))
    phi0 = math.atan2(com[0], com[2]) - math.atan2(2.0 / math.pi, 1.0)
    return Robot(mass_kg=mass, hip_xyz=hips, knee_offset=knee, rim_radius_m=r,
                 rim_center=(r * math.sin(phi0), r * math.cos(phi0)),
                 masses=_mass_model(inertials, hips, knee))


def _mass_model(inertials: dict[str, tuple[float, tuple[float, float, float]]],
                hips: dict[str, tuple[float, float, float]], knee: tuple[float, float, float]
                ) -> MassModel | None:
    """The links' masses and CoMs (every leg alike: the first leg's beam and rim), or None."""
    body = [v for k, v in inertials.items() if not k.endswith(('_beam', '_rim'))]
    leg = next(iter(hips))
    beam, rim = inertials.get(f'{leg}_beam'), inertials.get(f'{leg}_rim')
    if len(body) != 1 or beam is None or rim is None:
        return None
    return MassModel(body_mass=body[0][0], body_com=body[0][1], beam_mass=beam[0],
                     beam_com=(beam[1][0], beam[1][2]), rim_mass=rim[0], rim_com=(rim[1][0], rim[1][2]),
                     hips=tuple(hips.values()), knee=(knee[0], knee[2]))


# --- reading --------------------------------------------------------------------------------------

def _typestore() -> Any:
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def _raw_messages(bag: Path, warnings: list[str]) -> tuple[Iterator[tuple[str, str, bytes]], Any]:
    """(topic, msgtype, raw CDR) of every message but /clock, and a deserialiser(raw, msgtype)."""
    from rosbags.highlevel import AnyReader, AnyReaderError

    storage = find_storage(bag)
    try:
        # The bare .mcap: rosbags then skips metadata.yaml (parsing it costs as much as the messages).
        reader = AnyReader([storage], default_typestore=_typestore())
        reader.open()
    except (AnyReaderError, Exception) as exc:  # rosbags raises several types for damaged files
        why = f'{type(exc).__name__}: {exc}'.splitlines()[0]
    else:
        conns = [c for c in reader.connections if c.topic != '/clock']

        def gen() -> Iterator[tuple[str, str, bytes]]:
            try:
                for conn, _, raw in reader.messages(connections=conns):
                    yield conn.topic, conn.msgtype, raw
            finally:
                reader.close()

        return gen(), reader.typestore.deserialize_cdr  # close() swaps the reader's typestore
    from rosbags.typesys import get_types_from_msg

    store = _typestore()
    result = ScanResult()
    registered: set[int] = set()

    def scanned() -> Iterator[tuple[str, str, bytes]]:
        for message in scan(storage, result):
            channel = result.channels.get(message.channel_id)
            if channel is None or channel.topic == '/clock':
                continue
            schema = result.schemas.get(channel.schema_id)
            if schema is not None and schema.id not in registered:
                registered.add(schema.id)
                store.register(get_types_from_msg(schema.data.decode(), schema.name))
            yield channel.topic, schema.name if schema else '', bytes(message.data)
        if not result.complete:
            warnings.append(f'{storage}: truncated ({result.stopped_by or "no footer"}); analysed what its '
                            f'{result.complete_chunks} complete chunks hold')
        else:
            warnings.append(f'{storage}: rosbags cannot open it ({why}); read by a linear scan')

    return scanned(), store.deserialize_cdr


def read_run(bag: Path | str) -> RunData:
    """Read one bag (directory or .mcap); BagReadError names the file and what is wrong."""
    bag = Path(bag)
    warnings: list[str] = []
    try:
        messages, deser = _raw_messages(bag, warnings)
        by_topic: dict[str, list[bytes]] = defaultdict(list)
        types: dict[str, str] = {}
        for topic, msgtype, raw in messages:
            by_topic[topic].append(raw)
            types[topic] = msgtype
    except BagError as exc:
        raise BagReadError(str(exc)) from None
    count = sum(len(v) for v in by_topic.values())
    plates = sorted(t for t, ty in types.items() if ty == WRENCH_TYPE and by_topic[t])
    if not plates:
        msg = f'{bag}: no force plate topics (geometry_msgs/msg/WrenchStamped) in the bag'
        raise BagReadError(msg)
    for topic in (SUMMARY_TOPIC, PREDICTION_TOPIC):
        if not by_topic.get(topic):
            msg = f'{bag}: no plan in the bag ({topic} missing)'
            raise BagReadError(msg)
    for topic in (ODOM_TOPIC, JOINT_TOPIC):
        if not by_topic.get(topic):
            msg = f'{bag}: no {topic} messages in the bag'
            raise BagReadError(msg)
    plan = _plan(bag, deser(by_topic[SUMMARY_TOPIC][-1], types[SUMMARY_TOPIC]),
                 deser(by_topic[PREDICTION_TOPIC][-1], types[PREDICTION_TOPIC]))
    robot = None
    if by_topic.get(DESCRIPTION_TOPIC):
        try:
            robot = parse_urdf(deser(by_topic[DESCRIPTION_TOPIC][-1], types[DESCRIPTION_TOPIC]).data)
        except (BagReadError, ET.ParseError, ValueError) as exc:
            warnings.append(f'{bag}: {exc}')
    else:
        warnings.append(f'{bag}: no {DESCRIPTION_TOPIC}; mass from the plan, no slip estimate')
    end_reason = ''
    sim_values: dict[str, str] = {}
    for raw in by_topic.get(DIAGNOSTICS_TOPIC, []):
        for status in deser(raw, types[DIAGNOSTICS_TOPIC]).status:
            if status.name == SIM_STATUS:
                sim_values = {kv.key: kv.value for kv in status.values}
                for kv in status.values:
                    if kv.key == 'end_reason':
                        end_reason = kv.value
    gait_status = tuple({kv.key: kv.value for kv in deser(raw, types[GAIT_STATUS_TOPIC]).values}
                        for raw in by_topic.get(GAIT_STATUS_TOPIC, []))
    ot, pos, quat, vel, omega = _decode_odom(by_topic[ODOM_TOPIC], deser)
    jt, names, q, qd = _decode_joints(by_topic[JOINT_TOPIC], deser)
    plate_t, force = _sum_plates([_decode_wrench(by_topic[p], deser) for p in plates])
    return RunData(path=bag, odom_t=ot, position=pos, quaternion=quat, velocity=vel, angular_velocity=omega,
                   joint_t=jt, joint_names=names, joint_position=q, joint_velocity=qd,
                   plate_names=tuple(p.strip('/').removesuffix('/wrench') for p in plates),
                   plate_t=plate_t, plate_force=force, plan=plan, robot=robot, end_reason=end_reason,
                   message_count=count, warnings=tuple(warnings), sim_values=sim_values,
                   gait_status=gait_status)


def _sum_plates(series: Sequence[tuple[FloatArray, FloatArray]]) -> tuple[FloatArray, FloatArray]:
    """Sum the plates' forces at the stamps all of them have (the simulator stamps them alike)."""
    common = series[0][0]
    for t, _ in series[1:]:
        common = np.intersect1d(common, t)
    total = np.zeros((common.size, 3))
    for t, f in series:
        idx = np.searchsorted(t, common)
        total += f[idx]
    return common, total


def _plan(bag: Path, summary: Any, prediction: Any) -> PlanInfo:
    values = {str(kv.key): str(kv.value) for kv in summary.values}
    dims = prediction.layout.dim
    if len(dims) != 2 or dims[0].label != PREDICTION_LABEL or dims[0].size != 5:
        msg = f"{bag}: {PREDICTION_TOPIC} layout is not dim[0] '{PREDICTION_LABEL}' (5) x 'sample'"
        raise BagReadError(msg)
    data = np.asarray(prediction.data, dtype=np.float64)
    n = int(dims[1].size)
    if data.size != 5 * n or n < 2:
        msg = f'{bag}: {PREDICTION_TOPIC} holds {data.size} values for 5 x {n}'
        raise BagReadError(msg)
    for key in ('period_s', 'speed_mps'):
        if not re.fullmatch(r'[-+0-9.eEinfa]+', values.get(key, '')):
            msg = f"{bag}: {SUMMARY_TOPIC} lacks a numeric '{key}'"
            raise BagReadError(msg)
    return PlanInfo(values=values, prediction=data.reshape(5, n))
