"""recorder_node end to end: real publishers, the recorder as a subprocess, bags read back.

The recorder runs through its console script over Fast DDS on loopback (the conftest isolates
the domain); bags are read with rosbags' AnyReader and mcap_ros2, salvaged with the CLI.
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from tdrslip_ros.io import bags

REC_OVERHEAD = 31  # bytes of an MCAP message record around its CDR payload
N_JOINTS = 12
SIM_T0 = 1000.0  # s, the first /clock value the test publishes


def recorder_exe() -> str:
    exe = shutil.which('recorder_node', path=os.path.join(sys.prefix, 'bin')) or shutil.which('recorder_node')
    if exe is None:
        pytest.fail('recorder_node console script not installed (pip install -e .)')
    return exe


def start_recorder(out: Path, *params: str, log: Path) -> subprocess.Popen[bytes]:
    args = [recorder_exe(), '--ros-args', '-p', f'output:={out}']
    for param in params:
        args += ['-p', param]
    with log.open('wb') as err:
        return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=err)


def stop(proc: subprocess.Popen[bytes], sig: int = signal.SIGINT, timeout: float = 30.0) -> int:
    proc.send_signal(sig)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        pytest.fail(f'recorder did not stop within {timeout} s of signal {sig}')


def wait_until(cond: Callable[[], bool], what: str, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > deadline:
            pytest.fail(f'timed out waiting for {what}')
        time.sleep(0.05)


@pytest.fixture
def pub_node(rclpy_context: Any) -> Iterator[Any]:
    import rclpy

    node = rclpy.create_node('recorder_test_pub', context=rclpy_context)
    try:
        yield node
    finally:
        node.destroy_node()


def joint_state(i: int, stamp: Any = None) -> Any:
    from sensor_msgs.msg import JointState

    msg = JointState()
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = 'base_link'
    msg.name = [f'leg{k // 2}_{"hip" if k % 2 == 0 else "knee"}' for k in range(N_JOINTS)]
    msg.position = [i + 0.01 * k for k in range(N_JOINTS)]
    msg.velocity = [float(-i)] * N_JOINTS
    msg.effort = [0.5 * k for k in range(N_JOINTS)]
    return msg


def wrench(i: int) -> Any:
    from geometry_msgs.msg import WrenchStamped

    msg = WrenchStamped()
    msg.header.frame_id = 'plate_left'
    msg.wrench.force.x = float(i)
    msg.wrench.force.z = 100.0 + i
    msg.wrench.torque.y = -float(i)
    return msg


def read_any(bag: Path) -> dict[str, list[Any]]:
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    out: dict[str, list[Any]] = {}
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        for conn, log_time, raw in reader.messages():
            out.setdefault(conn.topic, []).append((log_time, reader.deserialize(raw, conn.msgtype)))
    return out


def read_mcap_ros2(bag: Path) -> dict[str, list[Any]]:
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    out: dict[str, list[Any]] = {}
    with bags.find_storage(bag).open('rb') as bio:
        reader = make_reader(bio, decoder_factories=[DecoderFactory()])
        for _, channel, _, ros_msg in reader.iter_decoded_messages(log_time_order=False):
            out.setdefault(channel.topic, []).append(ros_msg)
    return out


@pytest.mark.ros
def test_records_counts_contents_qos_and_sim_time(tmp_path: Path, pub_node: Any) -> None:
    """Latched (published before start), reliable, late-joining and best-effort topics."""
    from geometry_msgs.msg import WrenchStamped
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    latched = pub_node.create_publisher(
        String, '/robot_description', QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    )
    latched.publish(String(data='<robot name="hexapod"/>'))
    joints = pub_node.create_publisher(JointState, '/joint_states', QoSProfile(depth=100))
    clock = pub_node.create_publisher(
        Clock, '/clock', QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
    )

    out = tmp_path / 'bag'
    proc = start_recorder(out, 'use_sim_time:=true', 'discovery_period_s:=0.2', log=tmp_path / 'rec.log')
    try:
        # /clock has two subscribers in the recorder: its time source and its recording.
        wait_until(lambda: joints.get_subscription_count() > 0 and clock.get_subscription_count() >= 2,
                   'the recorder to subscribe to /joint_states and /clock')
        # A publisher that appears after the recorder started is found by re-discovery.
        late = pub_node.create_publisher(WrenchStamped, '/plate_left/wrench', QoSProfile(depth=100))
        wait_until(lambda: late.get_subscription_count() > 0, 'the recorder to find the late publisher')
        wait_until(lambda: latched.get_subscription_count() > 0, 'the recorder to subscribe to the latch')

        def sim_time(k: int) -> Any:
            t = SIM_T0 + 0.001 * k
            msg = Clock()
            msg.clock.sec = int(t)
            msg.clock.nanosec = round((t - int(t)) * 1e9)
            return msg

        for _ in range(20):  # let the recorder's clock reach SIM_T0 before the data starts
            clock.publish(sim_time(0))
            time.sleep(0.02)
        n_joints, n_wrench = 300, 150
        for i in range(n_joints):
            clock.publish(sim_time(i + 1))
            joints.publish(joint_state(i))
            if i % 2 == 0:
                late.publish(wrench(i // 2))
            time.sleep(0.001)
        assert joints.wait_for_all_acked(Duration(seconds=20))
        assert late.wait_for_all_acked(Duration(seconds=20))
        time.sleep(1.0)  # acked = in the recorder's queue; give its executor time to take them
    finally:
        status = stop(proc)
    log = (tmp_path / 'rec.log').read_text()
    assert status == 0, log
    assert 'Traceback' not in log
    assert (out / 'metadata.yaml').is_file()

    got = read_any(out)
    assert len(got['/robot_description']) == 1
    assert got['/robot_description'][0][1].data == '<robot name="hexapod"/>'
    assert len(got['/joint_states']) == n_joints
    assert len(got['/plate_left/wrench']) == n_wrench
    assert '/rosout' not in got and '/parameter_events' not in got
    for i, (_, msg) in enumerate(got['/joint_states']):
        assert list(msg.position) == pytest.approx([i + 0.01 * k for k in range(N_JOINTS)])
        assert msg.name[3] == 'leg1_knee' and msg.header.frame_id == 'base_link'
    for i, (_, msg) in enumerate(got['/plate_left/wrench']):
        assert (msg.wrench.force.x, msg.wrench.force.z, msg.wrench.torque.y) == (i, 100.0 + i, -i)
    assert 0 < len(got['/clock']) <= 20 + n_joints  # best effort: may drop, never invents

    # Log times are the node clock, i.e. sim time here, and never go backwards.
    times = [t for t, _ in got['/joint_states']]
    assert times == sorted(times)
    assert SIM_T0 * 1e9 <= times[0] and times[-1] <= (SIM_T0 + 0.001 * (n_joints + 1)) * 1e9 + 1

    # The same bag through mcap_ros2's decoder.
    via_mcap = read_mcap_ros2(out)
    assert len(via_mcap['/joint_states']) == n_joints
    assert len(via_mcap['/plate_left/wrench']) == n_wrench
    assert via_mcap['/joint_states'][-1].position[0] == n_joints - 1
    assert via_mcap['/robot_description'][0].data == '<robot name="hexapod"/>'

    # The offered QoS is stored, so the latch replays latched and /clock best effort.
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosReliability

    with AnyReader([out]) as reader:
        qos = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
    assert qos['/robot_description'][0].durability == QosDurability.TRANSIENT_LOCAL
    assert qos['/robot_description'][0].reliability == QosReliability.RELIABLE
    assert qos['/clock'][0].reliability == QosReliability.BEST_EFFORT
    assert qos['/joint_states'][0].durability == QosDurability.VOLATILE


@pytest.mark.ros
def test_sigterm_closes_the_bag(tmp_path: Path, pub_node: Any) -> None:
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile
    from sensor_msgs.msg import JointState

    joints = pub_node.create_publisher(JointState, '/joint_states', QoSProfile(depth=100))
    out = tmp_path / 'bag'
    proc = start_recorder(out, 'topics:=[/joint_states]', 'discovery_period_s:=0.2', log=tmp_path / 'rec.log')
    try:
        wait_until(lambda: joints.get_subscription_count() > 0, 'the recorder to subscribe')
        for i in range(50):
            joints.publish(joint_state(i))
        assert joints.wait_for_all_acked(Duration(seconds=20))
        time.sleep(1.0)
    finally:
        status = stop(proc, signal.SIGTERM)
    log = (tmp_path / 'rec.log').read_text()
    assert status == 0, log
    assert 'Traceback' not in log
    got = read_any(out)
    assert [m.position[0] for _, m in got['/joint_states']] == list(range(50))


@pytest.mark.ros
def test_sigkill_then_salvage_keeps_every_closed_chunk(tmp_path: Path, pub_node: Any) -> None:
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState

    chunk_size = 4096
    joints = pub_node.create_publisher(JointState, '/joint_states', QoSProfile(depth=1000))
    out = tmp_path / 'bag'
    proc = start_recorder(
        out, 'topics:=[/joint_states]', f'chunk_size:={chunk_size}', 'flush_period_s:=0.0',
        'discovery_period_s:=0.2', log=tmp_path / 'rec.log',
    )
    n = 500
    storage = out / f'{out.name}_0.mcap'
    try:
        wait_until(lambda: joints.get_subscription_count() > 0, 'the recorder to subscribe')
        for i in range(n):
            joints.publish(joint_state(i))
            if i % 50 == 0:
                time.sleep(0.01)
        assert joints.wait_for_all_acked(Duration(seconds=20))
        # Wait until the file has stopped growing: everything received is written or open.
        sizes: list[int] = []

        def settled() -> bool:
            sizes.append(storage.stat().st_size if storage.exists() else 0)
            return len(sizes) > 10 and sizes[-1] == sizes[-11] > 0

        wait_until(settled, 'the bag file to stop growing')
    finally:
        proc.kill()
        proc.wait()
    assert not (out / 'metadata.yaml').exists()  # SIGKILL: never closed

    # The unfinished bag is refused by a normal reader ...
    from rosbags.highlevel import AnyReader

    with pytest.raises(Exception):  # noqa: B017 - missing metadata or footer, whichever it checks first
        with AnyReader([storage]) as reader:
            list(reader.messages())

    # ... and salvaged by the CLI into a valid bag.
    fixed = tmp_path / 'fixed'
    result = subprocess.run(
        [shutil.which('tdrslip', path=os.path.join(sys.prefix, 'bin')) or 'tdrslip',
         'bag', 'salvage', str(out), '--out', str(fixed)],
        capture_output=True, text=True, timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert '/joint_states' in result.stdout and 'recovered' in result.stdout

    got = read_any(fixed)
    positions = [m.position[0] for _, m in got['/joint_states']]
    # Exactly a prefix of what was published: nothing reordered, nothing invented.
    assert positions == list(range(len(positions)))
    # Lost: at most the open chunk (chunk_size bytes of records, plus the one that overflowed it).
    record = len(serialize_message(joint_state(0))) + REC_OVERHEAD
    bound = math.floor(chunk_size / record) + 1
    assert n - bound <= len(positions) <= n, (n, bound, len(positions))
    print(f'published {n}, salvaged {len(positions)}, open-chunk bound {bound}')
    assert len(read_mcap_ros2(fixed)['/joint_states']) == len(positions)
    assert f'recovered {len(positions)} messages' in result.stdout


@pytest.mark.ros
@pytest.mark.parametrize(
    ('param', 'key'),
    [
        ('chunk_size:=big', 'chunk_size'),  # wrong type
        ('discovery_period_s:=0.0', 'discovery_period_s'),  # out of range
        ('compression:=gzip', 'compression'),
        (None, 'output'),  # output is an existing directory
    ],
)
def test_bad_parameter_fails_at_start_up(tmp_path: Path, param: str | None, key: str) -> None:
    existing = tmp_path / 'exists'
    existing.mkdir()
    args = [recorder_exe(), '--ros-args', '-p', f'output:={existing if param is None else tmp_path / "bag"}']
    if param is not None:
        args += ['-p', param]
    result = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert result.returncode != 0
    lines = [x for x in result.stderr.splitlines() if x.strip()]
    assert len(lines) == 1, result.stderr
    assert key in lines[0] and 'error' in lines[0]
    assert not (tmp_path / 'bag').exists()


def test_salvage_and_info_errors_name_the_file(tmp_path: Path) -> None:
    from tdrslip_ros.cli import main

    empty = tmp_path / 'empty'
    empty.mkdir()
    with pytest.raises(bags.BagError, match='no bag'):
        bags.salvage(empty)
    bad = tmp_path / 'bad'
    bad.mkdir()
    (bad / 'bad_0.mcap').write_bytes(b'not an mcap file at all')
    with pytest.raises(bags.BagError, match=r'bad_0\.mcap: not an MCAP file'):
        bags.bag_info(bad)
    assert main(['bag', 'salvage', str(bad)]) == 2
    assert main(['bag', 'info', str(tmp_path / 'missing')]) == 2


def test_writer_salvage_roundtrip_without_ros(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A file cut at every kind of place salvages to a prefix of what was written."""
    from rosbags.typesys import Stores, get_typestore

    from tdrslip_ros.cli import main

    store = get_typestore(Stores.ROS2_JAZZY)
    String = store.types['std_msgs/msg/String']
    msgdef, rihs01 = bags.message_definition('std_msgs/msg/String')
    spec = bags.TopicSpec('/chatter', 'std_msgs/msg/String', msgdef, rihs01,
                          (bags.OfferedQos(durability='transient_local', depth=1),))
    with bags.BagWriter(tmp_path / 'whole', chunk_size=2048, compression='lz4') as writer:
        channel = writer.add_topic(spec)
        for i in range(400):
            cdr = store.serialize_cdr(String(data=f'm{i}'), String.__msgtype__)
            writer.write(channel, 1000 + i, bytes(cdr))
    data = (tmp_path / 'whole' / 'whole_0.mcap').read_bytes()
    info = bags.bag_info(tmp_path / 'whole')
    assert info.complete and info.message_count == 400 and info.topics[0].durability == 'transient_local'
    assert main(['bag', 'info', str(tmp_path / 'whole')]) == 0
    listing = capsys.readouterr().out
    assert '/chatter' in listing and ' 400 ' in listing and 'latched' in listing
    previous = -1
    for cut in (20, len(data) // 3, len(data) // 2 + 7, len(data) - 40, len(data)):
        src = tmp_path / f'cut{cut}'
        src.mkdir()
        (src / 'cut_0.mcap').write_bytes(data[:cut])
        report = bags.salvage(src)
        got = read_any(report.output).get('/chatter', [])
        assert [m.data for _, m in got] == [f'm{i}' for i in range(len(got))]
        assert len(got) >= previous
        previous = len(got)
    assert previous == 400


@pytest.mark.parametrize('compression', ['zstd', 'none'])
def test_writer_fast_path_writes_what_mcap_writes(tmp_path: Path, compression: str) -> None:
    """BagWriter.write packs message records itself: the file is byte for byte what mcap's own
    Writer.add_message gives for the same messages (two channels interleaved, log times out of
    order, chunks closed by size and by flush, an empty message), and both readers read it."""
    import random

    from mcap.reader import make_reader
    from mcap.writer import Writer

    msgdef, rihs01 = bags.message_definition('std_msgs/msg/String')
    rnd = random.Random(7)
    messages = [(1 + rnd.randrange(2), 5000 + 3 * i - rnd.randrange(40), rnd.randbytes(rnd.randrange(0, 600)))
                for i in range(3000)]

    def write(name: str, fast: bool) -> bytes:
        with bags.BagWriter(tmp_path / name, chunk_size=16 * 1024, compression=compression) as writer:
            channels = [writer.add_topic(bags.TopicSpec(t, 'std_msgs/msg/String', msgdef, rihs01))
                        for t in ('/a', '/b')]
            mcap_writer: Writer = writer._writer
            for i, (channel, log_time, data) in enumerate(messages):
                if fast:
                    writer.write(channels[channel - 1], log_time, data)
                else:
                    mcap_writer.add_message(channel_id=channel, log_time=log_time, data=data,
                                            publish_time=log_time)
                    writer._topics[channel].count += 1
                    writer._start, writer._end = min(writer._start, log_time), max(writer._end, log_time)
                if i % 1000 == 999:
                    writer.flush()
        return (tmp_path / name / f'{name}_0.mcap').read_bytes()

    fast, reference = write('fast', True), write('reference', False)
    assert fast == reference
    assert (tmp_path / 'fast' / 'metadata.yaml').read_text() == (
        (tmp_path / 'reference' / 'metadata.yaml').read_text().replace('reference_0.mcap', 'fast_0.mcap'))
    info = bags.bag_info(tmp_path / 'fast')
    assert info.complete and info.message_count == len(messages)
    with (tmp_path / 'fast' / 'fast_0.mcap').open('rb') as f:
        got = [(m.channel_id, m.log_time, m.data)
               for _, _, m in make_reader(f).iter_messages(log_time_order=False)]
    assert got == messages


@pytest.mark.ros
def test_joint_states_before_the_urdf_still_get_their_tf(tmp_path: Path, pub_node: Any) -> None:
    """/joint_states taken before the latched /robot_description (either can match first) are
    turned into /tf when the URDF comes: every recorded joint state has its /tf, in either order."""
    from builtin_interfaces.msg import Time
    from rclpy.duration import Duration
    from rclpy.qos import QoSProfile
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    from hexapod_sim_node.robot_model import generate_urdf, load_robot_config
    from tdrslip_ros.graph import HIP_JOINTS, KNEE_JOINTS, LATCHED_QOS

    joints = pub_node.create_publisher(JointState, '/joint_states', QoSProfile(depth=100))
    names = [*HIP_JOINTS, *KNEE_JOINTS]

    def send(i: int) -> None:
        msg = JointState(name=names, position=[0.01 * i] * len(names))
        msg.header.stamp = Time(sec=i)
        joints.publish(msg)

    out = tmp_path / 'bag'
    proc = start_recorder(out, 'topics:=[/joint_states]', 'discovery_period_s:=0.2', log=tmp_path / 'rec.log')
    try:
        wait_until(lambda: joints.get_subscription_count() > 0, 'the recorder to subscribe to /joint_states')
        for i in range(20):
            send(i)
        assert joints.wait_for_all_acked(Duration(seconds=20))
        description = pub_node.create_publisher(String, '/robot_description', LATCHED_QOS)
        description.publish(String(data=generate_urdf(load_robot_config(), 'x.obj')))
        wait_until(lambda: description.get_subscription_count() > 0, 'the recorder to subscribe to the URDF')
        assert description.wait_for_all_acked(Duration(seconds=20))
        for i in range(20, 30):
            send(i)
        assert joints.wait_for_all_acked(Duration(seconds=20))
        time.sleep(1.0)
    finally:
        status = stop(proc)
    assert status == 0, (tmp_path / 'rec.log').read_text()
    got = read_any(out)
    assert [m.header.stamp.sec for _, m in got['/joint_states']] == list(range(30))
    beams = {t.header.stamp.sec for _, m in got['/tf'] for t in m.transforms
             if t.child_frame_id.endswith('_beam')}
    assert beams == set(range(30)), sorted(beams)


@pytest.mark.ros
def test_stop_writes_what_is_still_queued(tmp_path: Path, pub_node: Any) -> None:
    """SIGINT right after the last message is acknowledged (as after a simulator's end): the
    recorder writes what its subscription still holds before it closes the bag. 5000 latched
    messages reach it at once on matching, more than one callback's drain (DRAIN_ROUNDS x DRAIN_MAX)."""
    from rclpy.duration import Duration
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from sensor_msgs.msg import JointState

    n = 5000
    joints = pub_node.create_publisher(JointState, '/joint_states',
                                       QoSProfile(depth=n, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    for i in range(n):
        joints.publish(joint_state(i))
    out = tmp_path / 'bag'
    proc = start_recorder(out, 'topics:=[/joint_states]', 'discovery_period_s:=0.05',
                          log=tmp_path / 'rec.log')
    try:
        wait_until(lambda: joints.get_subscription_count() > 0, 'the recorder to subscribe')
        assert joints.wait_for_all_acked(Duration(seconds=20))
    finally:
        status = stop(proc)
    assert status == 0, (tmp_path / 'rec.log').read_text()
    got = read_any(out)
    assert [m.position[0] for _, m in got['/joint_states']] == list(range(n))
