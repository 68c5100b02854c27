"""tdrslip bag play: a recorded experiment bag replayed over Fast DDS and recorded again.

One short real experiment (`tdrslip experiment run`, the small atlas of test_experiment) is recorded
once per module; the player runs through its console script, the recorder is the real
recorder_node, the bags are read back with tdrslip_ros.io.bags.
"""

from __future__ import annotations

import itertools
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_experiment import EXPERIMENTS, run_cli
from test_experiment import atlas_file as experiment_atlas  # noqa: F401  (a fixture)
from test_recorder import start_recorder, stop, wait_until

from tdrslip_ros.io import bags

BIN = Path(sys.prefix) / 'bin'
DURATION_S = 2.0  # s of sim time recorded: a late joiner joins while it plays
# Re-recorded log times (recorder on wall time, the median offset removed) against the original's
# at --rate 1: the bulk, the tail without the last 1 %, and the rate. A player that ignored the
# timing, or played at 2x, is ~0.5 s off over this bag. The slowest 1 % are the recorder's and the
# transport's on a loaded machine (Fast DDS repairs a lost packet at its next heartbeat, seconds
# later; docs/decisions.md, Issue 17), so the player's own lag behind its schedule is bounded too.
LOG_TIME_P50_TOL_S = 0.025
LOG_TIME_P99_TOL_S = 0.25
PLAYER_LAG_P99_TOL_S = 0.5
RATE_TOL = 0.1  # slope of re-recorded against original log times (medians of the halves): 1 +- this


def read_bag(path: Path) -> dict[str, list[tuple[int, bytes]]]:
    out: dict[str, list[tuple[int, bytes]]] = {}
    with bags.PlaySource(path) as src:
        for topic, log_ns, data in src.messages(list(src.topics)):
            out.setdefault(topic, []).append((log_ns, data))
    return out


def play(*args: str, **kw: Any) -> subprocess.Popen[str]:
    return subprocess.Popen([str(BIN / 'tdrslip'), 'bag', 'play', *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


@pytest.fixture(scope='module')
def experiment_bag(tmp_path_factory: pytest.TempPathFactory, experiment_atlas: Path) -> Path:  # noqa: F811
    out = tmp_path_factory.mktemp('bag_play') / 'exp'
    r = run_cli(EXPERIMENTS / 'tdr_1m_2p0mps.yaml', out, f'planner:atlas:={experiment_atlas}',
                f'experiment:duration_s:={DURATION_S}')
    bag = out / 'run_1' / 'bag'
    assert (bag / 'metadata.yaml').is_file(), r.stderr
    return bag


# ---------------------------------------------------------------------- without ROS


def test_playback_qos_keeps_the_recorded_offer_and_fills_unknown_history() -> None:
    latched = bags.OfferedQos(durability='transient_local', history='unknown', depth=0)
    sensor = bags.OfferedQos(reliability='best_effort', history='unknown', depth=0)
    assert bags.playback_qos([latched]).durability == 'transient_local'
    assert bags.playback_qos([latched]).depth == bags.PLAY_DEPTH_LATCHED
    assert bags.playback_qos([sensor]).reliability == 'best_effort'
    assert bags.playback_qos([sensor]).depth == bags.PLAY_DEPTH
    # Mixed publishers: the strictest offer, which every recorded subscriber matches.
    mixed = bags.playback_qos([sensor, bags.OfferedQos(depth=5), bags.OfferedQos(depth=7)])
    assert (mixed.reliability, mixed.durability, mixed.depth) == ('reliable', 'volatile', 7)
    assert bags.playback_qos([]) == bags.OfferedQos(depth=bags.PLAY_DEPTH)
    keep = bags.OfferedQos(history='keep_last', depth=3)
    assert bags.playback_qos([keep]) == keep


def test_select_topics() -> None:
    have = ['/a', '/b', '/c']
    assert bags.select_topics(have) == have
    assert bags.select_topics(have, ['/c', '/a']) == ['/a', '/c']
    assert bags.select_topics(have, exclude=['/b']) == ['/a', '/c']
    with pytest.raises(bags.BagError, match=r'topic /x not in the bag \(it has /a, /b, /c\)'):
        bags.select_topics(have, ['/a', '/x'])
    with pytest.raises(bags.BagError, match='/y'):
        bags.select_topics(have, exclude=['/y'])


def test_lag_quantiles_from_the_histogram() -> None:
    from tdrslip_ros.nodes.bag_play import PlayResult

    result = PlayResult()
    for lag_ms in [1.0] * 90 + [20.0] * 9 + [500.0]:
        result.add_lag(lag_ms * 1e-3)
    result.add_lag(-0.5)  # early (a clock step): counts as on time
    assert result.lag_quantile(0.5) == pytest.approx(1.1e-3)
    assert result.lag_quantile(0.95) == pytest.approx(20.1e-3)
    assert result.lag_quantile(1.0) == result.lag_max_s == pytest.approx(0.5)
    assert PlayResult().lag_quantile(0.99) == 0.0


# ---------------------------------------------------------------------- bad input


@pytest.mark.ros
@pytest.mark.slow
def test_bad_input_is_one_line_and_exit_2(experiment_bag: Path, tmp_path: Path) -> None:
    killed = tmp_path / 'killed.mcap'
    data = bags.find_storage(experiment_bag).read_bytes()
    killed.write_bytes(data[: len(data) // 2])  # a recorder killed mid-run: no summary, no footer
    cases = {
        (str(tmp_path / 'nothing'),): 'no such file or directory',
        (str(experiment_bag), '--topics', '/odom', '/nope'): 'topic /nope not in the bag',
        (str(experiment_bag), '--exclude', '/nope'): 'topic /nope not in the bag',
        (str(experiment_bag), '--rate', '0'): '--rate must be a number > 0',
        (str(experiment_bag), '--rate', '-2'): '--rate must be a number > 0',
        (str(experiment_bag), '--clock', '0'): '--clock must be a rate in Hz > 0',
        (str(experiment_bag), '--start-offset', '99'): 'past the end of the bag',
        (str(killed),): 'tdrslip bag salvage',
    }
    for args, text in cases.items():
        r = subprocess.run([str(BIN / 'tdrslip'), 'bag', 'play', *args], capture_output=True, text=True,
                           timeout=60)
        assert r.returncode == 2, (args, r.stderr)
        one_line = r.stderr.count('\n') == 1 and 'Traceback' not in r.stderr
        assert one_line and text in r.stderr, (args, r.stderr)


# ---------------------------------------------------------------------- replay and re-record


@pytest.mark.ros
@pytest.mark.slow
def test_replay_rerecorded_with_every_message_clock_and_latched_late_joiner(
    experiment_bag: Path, tmp_path: Path, rclpy_context: Any
) -> None:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState
    from std_msgs.msg import String

    original = read_bag(experiment_bag)
    # Play the bare .mcap of a salvaged copy: the same messages, the other way in.
    salvaged = bags.salvage(experiment_bag, tmp_path / 'salvaged')
    storage = bags.find_storage(salvaged.output)
    topics = sorted(original)
    # /tf and /tf_static are not played (no tf2_msgs type support): the re-recording recorder derives
    # them again from the played sources, from its first /robot_description on, which may arrive a
    # few /joint_states or /odom messages after the first of those.
    derived = {'/tf', '/tf_static'}
    played = [t for t in topics if t not in derived]
    rebag = tmp_path / 'rebag'
    # The recorder's default batching (2 ms): one wake-up per message would cost it most of a core.
    rec = start_recorder(rebag, f'topics:={topics!r}'.replace("'", '"'), 'discovery_period_s:=0.2',
                         log=tmp_path / 'recorder.log')

    node = rclpy.create_node('sim_time_probe', context=rclpy_context,
                             parameter_overrides=[Parameter('use_sim_time', value=True)])
    sim_ns: list[int] = []
    node.create_subscription(JointState, '/joint_states',
                             lambda _: sim_ns.append(node.get_clock().now().nanoseconds), 100)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)
    late: list[str] = []
    player = play(str(storage), '--clock', '100', '--wait-for-subscribers', '120')
    try:
        deadline = time.monotonic() + 180
        joined_at = None
        while player.poll() is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.02)
            if joined_at is None and sim_ns and sim_ns[-1] > 0:  # playback is under way
                joined_at = sim_ns[-1]
                node.create_subscription(String, '/robot_description', lambda m: late.append(m.data),
                                         QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                                    durability=DurabilityPolicy.TRANSIENT_LOCAL))
        _, err = player.communicate(timeout=60)
        quiet = time.monotonic() + 1.0  # the probe catches up with what is queued for it
        while time.monotonic() < min(quiet, deadline):
            n = len(sim_ns)
            executor.spin_once(timeout_sec=0.05)
            if len(sim_ns) != n:
                quiet = time.monotonic() + 1.0
    finally:
        if player.poll() is None:
            player.kill()
            player.communicate()
        executor.remove_node(node)
        node.destroy_node()
        code = stop(rec)
    assert player.returncode == 0, err
    assert code == 0, (tmp_path / 'recorder.log').read_text()
    assert 'done:' in err and 'Traceback' not in err, err
    assert 'no subscriber' not in err, err

    # The node on sim time followed the bag's /clock: the recording's 0..2 s, not the wall clock,
    # never backwards (its time source is the only /clock reader, so the player waited for it; a
    # probe starved of CPU lags behind, hence only past half the bag).
    end_ns = max(t for msgs in original.values() for t, _ in msgs)
    assert sim_ns and min(sim_ns) >= 0 and max(sim_ns) <= end_ns
    assert max(sim_ns) >= end_ns / 2, (max(sim_ns), end_ns)
    assert all(b >= a for a, b in itertools.pairwise(sim_ns))
    # The latched URDF reached a subscriber created after playback had started.
    assert joined_at is not None and joined_at > 0
    urdf = bags_string(original['/robot_description'][-1][1])
    assert late == [urdf]

    again = read_bag(rebag)
    assert {t: len(m) for t, m in again.items() if t not in derived} == {
        t: len(m) for t, m in original.items() if t not in derived}
    assert len(again['/tf_static']) == len(original['/tf_static'])
    # /tf is derived once the recorder holds the URDF: the played /joint_states before that give none,
    # more of them on a loaded machine (the rest must all be there).
    assert 0.9 * len(original['/tf']) <= len(again['/tf']) <= len(original['/tf'])
    for topic in played:
        assert [d for _, d in again[topic]] == [d for _, d in original[topic]], topic  # CDR bit for bit
    t0 = np.array([t for topic in played for t, _ in original[topic]], dtype=np.float64) * 1e-9
    t1 = np.array([t for topic in played for t, _ in again[topic]], dtype=np.float64) * 1e-9
    err_s = np.abs(t1 - t0 - np.median(t1 - t0))
    order = np.argsort(t0, kind='stable')
    early, late_half = order[: len(order) // 2], order[len(order) // 2 :]
    slope = float((np.median(t1[late_half]) - np.median(t1[early]))
                  / (np.median(t0[late_half]) - np.median(t0[early])))
    figures = (f'log time error vs the original: p50 {np.median(err_s) * 1e3:.2f} ms, '
               f'p90 {np.percentile(err_s, 90) * 1e3:.2f} ms, p99 {np.percentile(err_s, 99) * 1e3:.2f} ms, '
               f'max {err_s.max() * 1e3:.2f} ms, slope {slope:.4f}; player: {err}')
    print(figures)
    assert abs(slope - 1.0) < RATE_TOL, figures
    assert np.median(err_s) < LOG_TIME_P50_TOL_S, figures
    assert np.percentile(err_s, 99) < LOG_TIME_P99_TOL_S, figures
    lag = re.search(r'lag p99 ([0-9.]+) ms', err)
    assert lag is not None and float(lag.group(1)) * 1e-3 < PLAYER_LAG_P99_TOL_S, figures


def bags_string(cdr: bytes) -> str:
    """std_msgs/String data from its CDR bytes."""
    from rclpy.serialization import deserialize_message
    from std_msgs.msg import String

    return str(deserialize_message(cdr, String).data)


# ---------------------------------------------------------------------- selection and Ctrl-C


@pytest.mark.ros
@pytest.mark.slow
def test_topics_exclude_start_offset_and_ctrl_c(experiment_bag: Path, rclpy_context: Any) -> None:
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    original = read_bag(experiment_bag)
    start = min(t for msgs in original.values() for t, _ in msgs)
    offset_s = 1.0
    wanted = [d for t, d in original['/odom'] if t >= start + offset_s * 1e9]
    node = rclpy.create_node('play_selection_probe', context=rclpy_context)
    got: dict[str, list[bytes]] = {'/odom': [], '/robot_description': []}
    node.create_subscription(Odometry, '/odom', lambda m: got['/odom'].append(m), 10000, raw=True)
    node.create_subscription(String, '/robot_description', lambda m: got['/robot_description'].append(m),
                             QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                        durability=DurabilityPolicy.TRANSIENT_LOCAL), raw=True)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)
    try:
        player = play(str(experiment_bag), '--topics', '/odom', '/robot_description', '/joint_states',
                      '--exclude', '/joint_states', '--start-offset', str(offset_s), '--rate', '5',
                      '--wait-for-subscribers', '120')
        while player.poll() is None:
            executor.spin_once(timeout_sec=0.02)
        _, err = player.communicate(timeout=60)
        # Everything that is on its way (a packet repaired at the next heartbeat comes seconds late).
        end = time.monotonic() + 15.0
        while time.monotonic() < end and (len(got['/odom']) < len(wanted) or not got['/robot_description']):
            executor.spin_once(timeout_sec=0.05)
        for _ in range(20):
            executor.spin_once(timeout_sec=0.01)
    finally:
        executor.remove_node(node)
        node.destroy_node()
    assert player.returncode == 0, err
    assert got['/odom'] == wanted  # from the offset on, in order, nothing else
    # Logged at t = 0, before the offset: still played, as what the latched topic held then.
    assert got['/robot_description'] == [original['/robot_description'][-1][1]]
    assert 'on 2 topics' in err

    # Ctrl-C in a looping playback: exit 0, a last line saying so, no traceback.
    looping = play(str(experiment_bag), '--loop', '--rate', '4', '--topics', '/odom')
    try:
        wait_until(lambda: node_sees_publisher('/odom', rclpy_context), 'the looping player', timeout=60)
        time.sleep(3.0)  # passes of 0.5 s at rate 4: well into the loop
        looping.send_signal(signal.SIGINT)
        _, err = looping.communicate(timeout=30)
    finally:
        if looping.poll() is None:
            looping.kill()
            looping.communicate()
    assert looping.returncode == 0, err
    assert 'stopped by SIGINT' in err and 'Traceback' not in err, err
    assert 'in 0 passes' not in err, err  # it looped


def node_sees_publisher(topic: str, context: Any) -> bool:
    import rclpy

    node = rclpy.create_node('play_graph_probe', context=context)
    try:
        end = time.monotonic() + 0.5
        while time.monotonic() < end:
            if node.count_publishers(topic):
                return True
            time.sleep(0.05)
        return False
    finally:
        node.destroy_node()


@pytest.mark.ros
def test_recorded_clock_gives_way_to_clock_and_unknown_types_are_skipped(
    tmp_path: Path, rclpy_context: Any
) -> None:
    from rclpy.serialization import serialize_message
    from rosgraph_msgs.msg import Clock

    from tdrslip_ros.nodes.bag_play import BagPlayer, PlayOptions

    bag = tmp_path / 'clock_bag'
    msgdef, rihs = bags.message_definition('rosgraph_msgs/msg/Clock')
    with bags.BagWriter(bag) as writer:
        ch = writer.add_topic(bags.TopicSpec('/clock', 'rosgraph_msgs/msg/Clock', msgdef, rihs,
                                             (bags.OfferedQos(reliability='best_effort'),)))
        for k in range(5):
            msg = Clock()
            msg.clock.sec = k
            writer.write(ch, k * 10**9, serialize_message(msg))
        # A type without Python type support here (no tf2_msgs wheel): named and skipped, not fatal.
        tf_def, tf_hash = bags.message_definition('tf2_msgs/msg/TFMessage')
        tf = writer.add_topic(bags.TopicSpec('/tf', 'tf2_msgs/msg/TFMessage', tf_def, tf_hash))
        writer.write(tf, 0, b'\x00\x01\x00\x00\x00\x00\x00\x00')
    with bags.PlaySource(bag) as src:
        plain = BagPlayer(src, PlayOptions(), context=rclpy_context)
        with_clock = BagPlayer(src, PlayOptions(clock_hz=10.0), context=rclpy_context)
        try:
            assert plain.topics == ['/clock'] and list(plain.result.skipped) == ['/tf']
            assert 'tf2_msgs/msg/TFMessage' in plain.result.skipped['/tf']
            assert with_clock.topics == [] and '/clock' in with_clock.result.skipped
            assert with_clock.clock_pub is not None
        finally:
            plain.close()
            with_clock.close()
