"""Recorder throughput: the highest publish rate recorded with zero drops, against the experiment's rate.

Two parts, both printed with a RATIO:
1. Writers, in this process: already-serialized JointState CDR (12 joints) into
   tdrslip_ros.io.bags.BagWriter (mcap's Writer) and into rosbags' Writer (the baseline).
2. End to end, in separate processes: one recorder_node subprocess records everything; for each
   step of a rate ramp a publisher subprocess publishes JointState (12 joints) and WrenchStamped
   (half each, reliable, depth `--depth`, default 10: the usual `create_publisher(T, topic, 10)`,
   which cannot repair a loss, where the simulator's depth would) at R msg/s for a few seconds on
   fresh topics; the bag is read back and the step's drops are published - recorded. Both processes
   use an experiment's Fast DDS profile (config/fastdds_loopback.xml, `--dds-profile ''`: Fast DDS's
   defaults). The ramp stops at the first step with drops or when the publisher cannot reach its
   rate. Per step the CPU per message of the recorder's threads (Python, Fast DDS's shared-memory
   receive) and of the publisher: the figures that stay put when the shared machine's load moves;
   and the runs of consecutive messages lost (the publisher numbers them in header.stamp.sec).
   Baseline: the experiment's load, /joint_states 500 Hz + /odom 250 Hz + 2 x WrenchStamped
   1 kHz + /clock 1 kHz = 3.75k msg/s of sim time, times a real-time factor of ~3 = 11.25k msg/s.

Run: .venv/bin/python benchmarks/recorder.py [--rates 1000,2000,...] [--step-s 3] [--depth 10]
(about 1-2 minutes; the machine is shared and noisy, so read the numbers as +-20 %).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from itertools import pairwise
from pathlib import Path

EXPERIMENT_RATE = (500 + 250 + 2 * 1000 + 1000) * 3.0  # msg/s of wall time at real-time factor 3
_COUNT = struct.Struct('<i')  # the publisher numbers its messages in header.stamp.sec
N_JOINTS = 12


def _joint_state_cdr(i: int) -> bytes:
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState

    msg = JointState()
    msg.header.frame_id = 'base_link'
    msg.header.stamp.sec = i
    msg.name = [f'leg{k // 2}_{"hip" if k % 2 == 0 else "passive"}' for k in range(N_JOINTS)]
    msg.position = [0.1 * i + k for k in range(N_JOINTS)]
    msg.velocity = [0.2 * k for k in range(N_JOINTS)]
    msg.effort = [0.3 * k for k in range(N_JOINTS)]
    return bytes(serialize_message(msg))


def _wrench_cdr(i: int) -> bytes:
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import serialize_message

    msg = WrenchStamped()
    msg.header.frame_id = 'plate'
    msg.header.stamp.sec = i
    msg.wrench.force.z = 100.0 + i
    return bytes(serialize_message(msg))


def bench_writers(n: int = 30_000) -> tuple[float, float]:
    """msg/s of BagWriter (mcap) and of rosbags' Writer for raw CDR bytes."""
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    from tdrslip_ros.io.bags import BagWriter, TopicSpec, message_definition

    pool = [_joint_state_cdr(i) for i in range(100)]
    msgdef, rihs01 = message_definition('sensor_msgs/msg/JointState')
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        with BagWriter(Path(tmp, 'mcap')) as writer:
            ch = writer.add_topic(TopicSpec('/joint_states', 'sensor_msgs/msg/JointState', msgdef, rihs01))
            for i in range(n):
                writer.write(ch, i, pool[i % 100])
        mcap_rate = n / (time.perf_counter() - t)
        t = time.perf_counter()
        with Writer(Path(tmp, 'rosbags'), version=9, storage_plugin=StoragePlugin.MCAP) as rwriter:
            conn = rwriter.add_connection('/joint_states', 'sensor_msgs/msg/JointState',
                                          typestore=get_typestore(Stores.ROS2_JAZZY))
            for i in range(n):
                rwriter.write(conn, i, pool[i % 100])
        rosbags_rate = n / (time.perf_counter() - t)
    return mcap_rate, rosbags_rate


def publisher(prefix: str, rate: float, duration: float, depth: int) -> None:
    """Child process: publish at `rate` msg/s for `duration` s, print what was sent as JSON."""
    import rclpy
    from geometry_msgs.msg import WrenchStamped
    from rclpy.duration import Duration
    from sensor_msgs.msg import JointState

    rclpy.init()
    node = rclpy.create_node('bench_publisher')
    pubs = [node.create_publisher(JointState, f'{prefix}/joint_states', depth),
            node.create_publisher(WrenchStamped, f'{prefix}/wrench', depth)]
    pools = [[_joint_state_cdr(i) for i in range(64)], [_wrench_cdr(i) for i in range(64)]]
    deadline = time.monotonic() + 20.0
    while any(p.get_subscription_count() == 0 for p in pubs):
        if time.monotonic() > deadline:
            print(json.dumps({'error': 'recorder never subscribed'}))
            return
        time.sleep(0.02)
    time.sleep(0.3)  # let the recorder's subscriptions finish matching both ways
    sent = [0, 0]
    total = 0
    cpu0 = time.process_time()
    t0 = time.perf_counter()
    while (elapsed := time.perf_counter() - t0) < duration:
        due = int(rate * elapsed)
        while total < due:
            k = total & 1
            cdr = pools[k][sent[k] & 63]  # header.stamp.sec (after the CDR header) = the count
            pubs[k].publish(cdr[:4] + _COUNT.pack(sent[k] & 0x7FFFFFFF) + cdr[8:])
            sent[k] += 1
            total += 1
        time.sleep(0.0005)
    elapsed = time.perf_counter() - t0
    cpu = time.process_time() - cpu0
    for p in pubs:
        p.wait_for_all_acked(Duration(seconds=5))
    print(json.dumps({'joint_states': sent[0], 'wrench': sent[1], 'achieved': total / elapsed, 'cpu_s': cpu}))
    node.destroy_node()
    rclpy.try_shutdown()


def _thread_cpu(pid: int) -> dict[str, float]:
    """CPU seconds per thread name of a process (/proc; Fast DDS names its threads dds.*)."""
    out: dict[str, float] = {}
    tick = os.sysconf('SC_CLK_TCK')
    for tid in os.listdir(f'/proc/{pid}/task'):
        try:
            raw = Path(f'/proc/{pid}/task/{tid}/stat').read_text()
        except OSError:
            continue
        name = raw[raw.index('(') + 1 : raw.rindex(')')]
        name = 'dds.shm' if name.startswith('dds.shm') else name  # one per port: dds.shm.<port>
        fields = raw[raw.rindex(')') + 2 :].split()
        out[name] = out.get(name, 0.0) + (int(fields[11]) + int(fields[12])) / tick
    return out


def ramp(rates: list[float], step_s: float, depth: int, profile: str) -> list[dict[str, float]]:
    from tdrslip_ros.io.bags import bag_info
    from tdrslip_ros.orchestration.experiment import DomainLease, dds_env

    lease = DomainLease()
    os.environ['TDRSLIP_DDS_PROFILE'] = profile  # '' = Fast DDS's defaults (dds_env)
    env = dds_env(dict(os.environ), lease.domain_id)
    if not profile:
        env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    env.setdefault('AMENT_PREFIX_PATH', sys.prefix)
    exe = shutil.which('recorder_node', path=os.path.join(sys.prefix, 'bin'))
    if exe is None:
        sys.exit('recorder_node is not installed: pip install -e .')
    steps: list[dict[str, float]] = []
    with tempfile.TemporaryDirectory() as tmp:
        bag = Path(tmp, 'bag')
        rec = subprocess.Popen([exe, '--ros-args', '-p', f'output:={bag}', '-p', 'discovery_period_s:=0.1'],
                               env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        sent: list[dict[str, float]] = []
        try:
            for i, rate in enumerate(rates):
                cpu0 = _thread_cpu(rec.pid)
                out = subprocess.run(
                    [sys.executable, __file__, '--publisher', f'/bench{i}', str(rate), str(step_s),
                     str(depth)],
                    env=env, capture_output=True, text=True, timeout=120,
                )
                lines = out.stdout.strip().splitlines()
                result = json.loads(lines[-1]) if lines else {'error': out.stderr.strip()[-300:]}
                if 'error' in result:
                    sys.exit(f'publisher at {rate:.0f} msg/s failed: {result["error"]}')
                result['rate'] = rate
                sent.append(result)
                print(f'  step {i}: asked {rate:7.0f} msg/s, published {result["achieved"]:7.0f} msg/s',
                      flush=True)
                time.sleep(1.0)  # let the recorder drain its queues before the next step
                cpu1 = _thread_cpu(rec.pid)
                # the recorder's CPU over the step (and the publisher's start-up, discovery, drain)
                result['rec_main_s'] = cpu1.get('recorder_node', 0.0) - cpu0.get('recorder_node', 0.0)
                result['rec_dds_s'] = sum(v - cpu0.get(k, 0.0) for k, v in cpu1.items()
                                          if k.startswith('dds'))
                if result['achieved'] < 0.95 * rate:
                    print('  publisher cannot keep this rate; ramp ends')
                    break
                if i >= 1 and _drops_so_far(rec, bag, sent):
                    break
        finally:
            rec.send_signal(signal.SIGINT)
            rec.wait(timeout=60)
            lease.release()
        counts = {t.name: t.count for t in bag_info(bag).topics}
        gaps = _gaps(bag)
    for i, result in enumerate(sent):
        recorded = counts.get(f'/bench{i}/joint_states', 0) + counts.get(f'/bench{i}/wrench', 0)
        published = result['joint_states'] + result['wrench']
        steps.append({'rate': result['rate'], 'achieved': result['achieved'],
                      'published': published, 'recorded': recorded, 'drops': published - recorded,
                      'rec_main_us': 1e6 * result['rec_main_s'] / published,
                      'rec_dds_us': 1e6 * result['rec_dds_s'] / published,
                      'pub_us': 1e6 * result['cpu_s'] / published,
                      'gaps': gaps.get(i, (0, 0))[0], 'longest_gap': gaps.get(i, (0, 0))[1]})
    return steps


def _gaps(bag: Path) -> dict[int, tuple[int, int]]:
    """Per step: how many runs of consecutive messages are missing, and the longest (both topics)."""
    from mcap.reader import make_reader

    from tdrslip_ros.io.bags import find_storage

    seen: dict[str, list[int]] = {}
    with find_storage(bag).open('rb') as f:
        for _, channel, message in make_reader(f).iter_messages(log_time_order=False):
            if channel.topic.startswith('/bench'):
                seen.setdefault(channel.topic, []).append(_COUNT.unpack_from(message.data, 4)[0])
    out: dict[int, tuple[int, int]] = {}
    for topic, numbers in seen.items():
        step = int(topic.split('/')[1][len('bench'):])
        runs = [b - a - 1 for a, b in pairwise([-1, *sorted(numbers)]) if b - a > 1]
        n, longest = out.get(step, (0, 0))
        out[step] = (n + len(runs), max([longest, *runs]))
    return out


def _drops_so_far(rec: subprocess.Popen[bytes], bag: Path, sent: list[dict[str, float]]) -> bool:
    """Whether the last step dropped messages, from the bag's closed chunks (the bag stays open)."""
    from tdrslip_ros.io.bags import bag_info

    time.sleep(1.2)  # the recorder closes its open chunk every second (flush_period_s)
    counts = {t.name: t.count for t in bag_info(bag).topics}
    i = len(sent) - 1
    recorded = counts.get(f'/bench{i}/joint_states', 0) + counts.get(f'/bench{i}/wrench', 0)
    return recorded < sent[-1]['joint_states'] + sent[-1]['wrench']


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--rates', default='2000,5000,8000,11250,15000,20000,25000,30000,40000',
                        help='comma-separated publish rates to ramp through [msg/s]')
    parser.add_argument('--step-s', type=float, default=3.0, help='seconds of publishing per step')
    parser.add_argument('--depth', type=int, default=10, help="the publisher's KEEP_LAST depth (reliable)")
    parser.add_argument('--dds-profile', default=None,
                        help="Fast DDS XML profile of both processes; default an experiment's, '' = none")
    parser.add_argument('--publisher', nargs=4, metavar=('PREFIX', 'RATE', 'DURATION', 'DEPTH'),
                        help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.publisher:
        prefix, rate, duration, depth = args.publisher
        publisher(prefix, float(rate), float(duration), int(depth))
        return

    mcap_rate, rosbags_rate = bench_writers()
    print('writers, raw JointState CDR (12 joints), in-process:')
    print(f'  BagWriter (mcap Writer): {mcap_rate:9.0f} msg/s')
    print(f'  rosbags Writer:          {rosbags_rate:9.0f} msg/s')
    print(f'  RATIO mcap/rosbags = {mcap_rate / rosbags_rate:.2f}; '
          f'mcap writer vs experiment rate = {mcap_rate / EXPERIMENT_RATE:.1f}x')

    if args.dds_profile is None:
        from tdrslip_ros.io.share import config_dir
        from tdrslip_ros.orchestration.experiment import DDS_PROFILE

        args.dds_profile = str(config_dir() / DDS_PROFILE)
    print(f'recorder_node end to end (publisher and recorder in separate processes, publisher depth '
          f'{args.depth}, Fast DDS profile {args.dds_profile or "none"}):', flush=True)
    rates = [float(r) for r in args.rates.split(',')]
    steps = ramp(rates, args.step_s, args.depth, args.dds_profile)
    print('  CPU per message published [us]: recorder Python thread, recorder DDS threads, publisher')
    for s in steps:
        print(f'  {s["achieved"]:7.0f} msg/s: published {s["published"]:6.0f}, '
              f'recorded {s["recorded"]:6.0f}, drops {s["drops"]:5.0f}; CPU/msg {s["rec_main_us"]:5.1f} '
              f'{s["rec_dds_us"]:5.1f} {s["pub_us"]:5.1f} us; '
              f'gaps {s["gaps"]:.0f} (longest {s["longest_gap"]:.0f})')
    clean = [s['achieved'] for s in steps if s['drops'] == 0]
    best = max(clean, default=0.0)
    print(f'max zero-drop rate: {best:.0f} msg/s; experiment needs {EXPERIMENT_RATE:.0f} msg/s '
          f'(3.75k msg/s sim time x real-time factor 3)')
    print(f'RATIO max zero-drop / experiment = {best / EXPERIMENT_RATE:.2f}')


if __name__ == '__main__':
    main()
