"""Real-time factor of the hexapod simulator: physics alone vs the full node with publishing.

Both in one run on the same machine (shared and noisy, so the ratio is what to compare):
1. baseline: `World` + `HipCommander` stepping the open-loop tripod gait, no ROS;
2. the `hexapod_sim_node` process at full speed with the same gait sent as one /hip_trajectory
   window, every topic received by raw subscribers in this process (a recorder's load), and
   optionally (--record) the project's recorder_node writing a bag as well; --record-only is an
   experiment's graph: the node and recorder_node, nothing listening here (counts from the bag).
The node's real-time factor is the one it reports in its final /diagnostics status (wall time from
the first command to the end); CPU-time factors (sim time / process CPU time, the node's DDS
threads included) are printed too, since the wall-clock figures depend on other load.
Goal: >= 3x real time at a 1 kHz physics step.

    .venv/bin/python benchmarks/sim_speed.py [--duration 5] [--record | --record-only]
        [--experiment config/experiments/tdr_1m_2p0mps.yaml [--repeat 3]]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np
import yaml

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from hexapod_sim_node.robot_model import load_robot_config  # noqa: E402
from hexapod_sim_node.tools.open_loop import tripod_trajectory  # noqa: E402
from hexapod_sim_node.trajectory import HipCommander  # noqa: E402
from hexapod_sim_node.world import World, load_sim_config  # noqa: E402
from tdrslip_ros.graph import HIP_JOINTS  # noqa: E402
from tdrslip_ros.io.cdr import read_stamp  # noqa: E402


def physics_alone(duration: float, t: np.ndarray, q: np.ndarray, q0: np.ndarray
                  ) -> tuple[float, float, float]:
    sim = dataclasses.replace(load_sim_config(), initial_hip_positions=tuple(q0))
    with World(load_robot_config(), sim) as world:
        cmd = HipCommander(q0, timeout_s=sim.command_timeout_s, hold_torque_limit=sim.hold_torque_limit)
        cmd.trajectory.insert(t, q)
        n = round(duration / sim.physics_step_s)
        wall0 = time.perf_counter()
        cpu0 = time.process_time()
        for _ in range(n):
            sp = cmd.setpoint(world.time, world.hip_position)
            world.set_hip_targets(sp.position, sp.velocity, sp.effort, sp.torque_limit)
            world.step()
            world.plate_wrenches()
        wall = time.perf_counter() - wall0
        cpu = time.process_time() - cpu0
        return world.time / wall, world.time / cpu, world.base_position[0]


def full_node(duration: float, t: np.ndarray, q: np.ndarray, q0: np.ndarray,
              record: bool, reliable: bool, listen: bool = True) -> dict[str, object]:
    import rclpy
    from builtin_interfaces.msg import Duration
    from diagnostic_msgs.msg import DiagnosticArray
    from geometry_msgs.msg import WrenchStamped
    from nav_msgs.msg import Odometry
    from rclpy.experimental import EventsExecutor
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from tdrslip_ros.graph import COMMAND_QOS, COMMAND_TOPIC

    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 101))
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    tmp = Path(tempfile.mkdtemp(prefix='sim_speed_'))
    doc = yaml.safe_load((REPO / 'config' / 'sim.yaml').read_text())
    doc['hexapod_sim']['ros__parameters'].update(duration_s=duration, real_time_factor=0.0,
                                                 initial_hip_positions=[float(v) for v in q0],
                                                 wait_for_first_command_s=60.0, reliable_sensors=reliable)
    (tmp / 'sim.yaml').write_text(yaml.safe_dump(doc))
    rclpy.init()
    node = rclpy.create_node('sim_speed_listener')
    executor = EventsExecutor()
    executor.add_node(node)
    counts: Counter[str] = Counter()
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE if reliable
                     else ReliabilityPolicy.BEST_EFFORT)
    topics = {'/clock': Clock, '/joint_states': JointState, '/odom': Odometry,
              '/force_plate_1/wrench': WrenchStamped, '/force_plate_2/wrench': WrenchStamped}
    for topic, msg_type in topics.items() if listen else ():
        def cb(data: bytes, topic: str = topic) -> None:
            read_stamp(data)
            counts[topic] += 1
        node.create_subscription(msg_type, topic, cb, qos, raw=True)
    finals: list[dict[str, str]] = []

    def on_diag(msg: DiagnosticArray) -> None:
        for s in msg.status:
            values = {v.key: v.value for v in s.values}
            if 'end_reason' in values:
                finals.append(values)
    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag,
                             QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                        durability=DurabilityPolicy.TRANSIENT_LOCAL))
    pub = node.create_publisher(JointTrajectory, COMMAND_TOPIC, COMMAND_QOS)
    exe = Path(sys.executable).parent / 'hexapod_sim_node'
    sim = subprocess.Popen([str(exe), '--ros-args', '--params-file', str(REPO / 'config' / 'robot.yaml'),
                            '--params-file', str(tmp / 'sim.yaml')],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    recorder = None
    recorder_exe = Path(sys.executable).parent / 'recorder_node'
    if record and recorder_exe.exists():
        recorder = subprocess.Popen([str(recorder_exe), '--ros-args', '-p', f'output:={tmp / "bag"}'],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(3.0)
    try:
        deadline = time.monotonic() + 60
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        msg = JointTrajectory()
        msg.joint_names = list(HIP_JOINTS)
        for ti, qi in zip(t, q, strict=True):
            ns = round(ti * 1e9)
            stamp = Duration(sec=ns // 10**9, nanosec=ns % 10**9)
            msg.points.append(JointTrajectoryPoint(positions=[float(v) for v in qi], time_from_start=stamp))
        pub.publish(msg)
        while sim.poll() is None and time.monotonic() < deadline + 600:
            executor.spin_once(timeout_sec=0.05)
        end = time.monotonic() + 1.0
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.05)
    finally:
        if sim.poll() is None:
            sim.kill()
        if recorder is not None:
            recorder.send_signal(subprocess.signal.SIGINT)
            try:
                recorder.wait(timeout=30)
            except subprocess.TimeoutExpired:
                print('note: recorder_node did not exit within 30 s of SIGINT; killed')
                recorder.kill()
                recorder.wait()
        if not listen and recorder is not None:  # count what the recorder wrote instead
            from rosbags.highlevel import AnyReader

            with AnyReader([tmp / 'bag']) as reader:
                for conn, _, _ in reader.messages():
                    counts[conn.topic] += 1
        node.destroy_node()
        rclpy.try_shutdown()
        shutil.rmtree(tmp, ignore_errors=True)
    if not finals:
        err = sim.stderr.read() if sim.stderr else ''
        raise SystemExit(f'the simulator ended without a final status: {err}')
    rates = {'/clock': 1000, '/joint_states': 500, '/odom': 250,
             '/force_plate_1/wrench': 1000, '/force_plate_2/wrench': 1000}
    expected = {k: round(v * duration) + 1 for k, v in rates.items()}
    final = finals[-1]
    return {'rtf': float(final['real_time_factor']), 'end_reason': final['end_reason'],
            'cpu_rtf': float(final['sim_time_s']) / float(final['process_cpu_s']),
            'received': dict(counts), 'expected': expected}


def small_atlas(path: Path) -> Path:
    """An atlas just big enough for the 1M plans at 1.5 and 2 m/s (a few seconds to compute)."""
    from tdrslip_core.maps.atlas import AtlasSpec
    from tdrslip_ros.orchestration.sweep import run_sweep

    run_sweep(AtlasSpec(c_values=(1.0,), tau_values=(0.6, 0.8, 0.9),
                        beta_values=tuple(math.radians(b) for b in range(85, 90)),
                        rslip_v_values=(1.6,)), path, workers=1)
    return path


def experiment_graph(config: Path, atlas: Path) -> dict[str, object]:
    """One unpaced run of an experiment's whole graph (sim, gait, planner, recorder) through
    `tdrslip experiment run`; the simulator's real-time factor from its log, counts from the bag."""
    import re

    from rosbags.highlevel import AnyReader

    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 101))
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    tmp = Path(tempfile.mkdtemp(prefix='sim_speed_graph_'))
    try:
        out = tmp / 'out'
        subprocess.run([str(Path(sys.executable).parent / 'tdrslip'), 'experiment', 'run', str(config),
                        '--runs', '1', '--out', str(out), '-p', f'planner:atlas:={atlas}',
                        '-p', 'hexapod_sim:real_time_factor:=0.0'],
                       capture_output=True, text=True, timeout=900, check=False)
        run = yaml.safe_load((out / 'run_1' / 'run.json').read_text())
        if run['status'] != 'ok':  # keep the logs of a failed run to look at
            kept = Path(tempfile.mkdtemp(prefix='sim_speed_failed_run_'))
            shutil.copytree(out / 'run_1', kept, dirs_exist_ok=True)
            return {'rtf': float('nan'), 'status': f'{run["status"]}: {run.get("reason")} (logs in {kept})',
                    'received': {}, 'expected': {}}
        log = (out / 'run_1' / 'hexapod_sim_node.log').read_text()
        found = re.findall(r'real-time factor ([0-9.]+)', log)
        counts: Counter[str] = Counter()
        with AnyReader([out / 'run_1' / 'bag']) as reader:
            for conn, _, _ in reader.messages():
                counts[conn.topic] += 1
        duration = float(run['sim_time_s'])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    rates = {'/joint_states': 500, '/odom': 250, '/force_plate_1/wrench': 1000, '/force_plate_2/wrench': 1000}
    return {'rtf': float(found[-1]) if found else float('nan'), 'status': run['status'],
            'received': {k: counts.get(k, 0) for k in rates},
            'expected': {k: round(v * duration) + 1 for k, v in rates.items()}}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--duration', type=float, default=5.0, help='sim seconds per measurement')
    parser.add_argument('--record', action='store_true', help='also run recorder_node (if installed)')
    parser.add_argument('--best-effort', action='store_true', help='sensor topics BEST_EFFORT')
    parser.add_argument('--record-only', action='store_true',
                        help='the graph of an experiment: simulator + recorder_node only (no listener '
                             'in this process); messages counted in the bag')
    parser.add_argument('--experiment', type=Path, default=None,
                        help='also time unpaced runs of this experiment config (the whole graph)')
    parser.add_argument('--repeat', type=int, default=3,
                        help='runs of the whole graph with --experiment (the median is the figure)')
    args = parser.parse_args()
    if args.record_only:
        args.record = True
    t = np.arange(0.0, args.duration + 0.51, 0.01)
    q, q0 = tripod_trajectory(t)
    rtf_physics, cpu_rtf_physics, x_end = physics_alone(args.duration, t, q, q0)
    node = full_node(args.duration, t, q, q0, args.record, not args.best_effort, listen=not args.record_only)
    rtf_node = float(node['rtf'])  # type: ignore[arg-type]
    cpu_rtf_node = float(node['cpu_rtf'])  # type: ignore[arg-type]
    received, expected = node['received'], node['expected']
    print(f'physics alone (baseline): {rtf_physics:.2f}x real time at a 1 kHz step, '
          f'{cpu_rtf_physics:.2f}x per CPU second (gait moved the body {x_end:.2f} m in {args.duration:g} s)')
    what = ' and recorder_node only' if args.record_only else ' and recording' if args.record else ''
    print(f'full node with publishing{what}: {rtf_node:.2f}x real time, '
          f'{cpu_rtf_node:.2f}x per CPU second of the node process (end: {node["end_reason"]})')
    for topic, n in expected.items():  # type: ignore[union-attr]
        print(f'  {topic}: received {received.get(topic, 0)} of {n}')  # type: ignore[union-attr]
    print(f'ratio node / physics alone: {rtf_node / rtf_physics:.3f} (wall), '
          f'{cpu_rtf_node / cpu_rtf_physics:.3f} (CPU time; less sensitive to other load on the machine)')
    print(f'goal >= 3x real time for the node: {"met" if rtf_node >= 3.0 else "NOT met"}')
    if args.experiment is not None:
        rtfs = []
        atlas_dir = Path(tempfile.mkdtemp(prefix='sim_speed_atlas_'))
        atlas = small_atlas(atlas_dir / 'atlas.json')
        for k in range(max(1, args.repeat)):
            graph = experiment_graph(args.experiment, atlas)
            rtf_graph = float(graph['rtf'])  # type: ignore[arg-type]
            if math.isfinite(rtf_graph):
                rtfs.append(rtf_graph)
            print(f'whole experiment graph, run {k + 1} ({args.experiment.name}: sim, gait, planner, '
                  f'recorder; unpaced): {rtf_graph:.2f}x real time, run {graph["status"]}')
            for topic, n in graph['expected'].items():  # type: ignore[union-attr]
                print(f'  {topic}: recorded {graph["received"][topic]} of {n}')  # type: ignore[index]
        shutil.rmtree(atlas_dir, ignore_errors=True)
        if not rtfs:
            print('goal >= 3x real time for the whole graph: no run succeeded')
            return 1
        median = float(np.median(rtfs))
        print(f'whole experiment graph: median {median:.2f}x real time over {len(rtfs)} runs '
              f'(min {min(rtfs):.2f}, max {max(rtfs):.2f}); ratio to physics alone '
              f'{median / rtf_physics:.3f}')
        print(f'goal >= 3x real time for the whole graph: {"met" if median >= 3.0 else "NOT met"} (median)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
