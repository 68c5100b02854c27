"""tdrslip experiment run: the six params files, and short real runs of the whole node graph.

Real processes over Fast DDS (the conftest domain), the real simulator, a real (small) atlas for
the planner, bags read back with rosbags. A robot that falls in a short run is a failed run
with its reason, not a test failure.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from tdrslip_ros.graph import NODE_NAMES, SIM_TIME_NODES
from tdrslip_ros.orchestration.experiment import (
    ExperimentConfigError,
    load_experiment,
    node_command,
    run_experiment,
    with_params,
)

REPO = Path(__file__).resolve().parents[2]
EXPERIMENTS = REPO / 'config' / 'experiments'
BIN = Path(sys.prefix) / 'bin'
PAPER = {  # file stem -> (speed m/s, damper)
    'rslip_1p5mps': (1.5, 'none'), 'rslip_2p0mps': (2.0, 'none'),
    'tdr_500k_1p5mps': (1.5, '500k'), 'tdr_500k_2p0mps': (2.0, '500k'),
    'tdr_1m_1p5mps': (1.5, '1M'), 'tdr_1m_2p0mps': (2.0, '1M'),
}
SENSOR_TOPICS = ('/joint_states', '/odom', '/force_plate_1/wrench', '/force_plate_2/wrench')
RATES = {'/joint_states': 500, '/odom': 250, '/force_plate_1/wrench': 1000, '/force_plate_2/wrench': 1000}


@pytest.fixture(scope='module')
def atlas_file(small_1m_atlas_file: Path) -> Path:
    """A small atlas (1M-like damping, two torques, landing angles 85-89 deg): 2 m/s is feasible."""
    return small_1m_atlas_file


def derive(tmp: Path, stem: str, name: str, changes: dict[str, dict[str, Any]]) -> Path:
    """A copy of config/experiments/<stem>.yaml with some node sections' parameters changed."""
    doc = yaml.safe_load((EXPERIMENTS / f'{stem}.yaml').read_text())
    for node, params in changes.items():
        doc.setdefault(node, {'ros__parameters': {}})['ros__parameters'].update(params)
    path = tmp / f'{name}.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def run_cli(config: Path, out: Path, *params: str, runs: int = 1) -> subprocess.CompletedProcess[str]:
    cmd = [str(BIN / 'tdrslip'), 'experiment', 'run', str(config), '--runs', str(runs), '--out', str(out)]
    for p in params:
        cmd += ['-p', p]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=400)


def assert_processes_gone(record: dict[str, Any]) -> None:
    assert set(record['pids']) == set(record['exit_codes'])
    for exe, pid in record['pids'].items():
        assert record['exit_codes'][exe] is not None, f'{exe} has no exit code'
        try:
            cmdline = Path(f'/proc/{pid}/cmdline').read_bytes()
        except FileNotFoundError:
            continue
        assert exe.encode() not in cmdline, f'{exe} (pid {pid}) is still running'


# ---------------------------------------------------------------------- the params files


def test_six_paper_experiments_load_as_ros_params_files(tmp_path: Path, ros_domain: int) -> None:
    import rclpy
    from rclpy.context import Context

    assert sorted(p.stem for p in EXPERIMENTS.glob('*.yaml')) == sorted(PAPER)
    for stem, (speed, damper) in PAPER.items():
        cfg = load_experiment(EXPERIMENTS / f'{stem}.yaml')
        assert cfg.runs == 5 and len(cfg.seeds) == 5 and len(set(cfg.seeds)) == 5
        assert cfg.nodes[0] == 'hexapod_sim_node' and set(cfg.nodes) == set(NODE_NAMES)
        assert 2.0 <= cfg.duration_s <= 6.0
        assert set(SENSOR_TOPICS) | {'/plan/summary', '/plan/trajectory'} <= set(cfg.recorded_topics)
        # What each node sees when started the way the orchestrator starts it: rcl parses the
        # files (robot.yaml, sim.yaml, the experiment) and the node-scoped -p overrides.
        for exe, node_name in NODE_NAMES.items():
            cmd = node_command(cfg, exe, seed=42, bag=tmp_path / 'bag')
            ctx = Context()
            rclpy.init(args=['test', *cmd[1:]], context=ctx, domain_id=ros_domain)
            try:
                node = rclpy.create_node(node_name, context=ctx,
                                         automatically_declare_parameters_from_overrides=True)
                value = {name: node.get_parameter(name).value for name in
                         ('use_sim_time', 'robot.damper', 'speed', 'damper', 'seed', 'duration_s', 'output')
                         if node.has_parameter(name)}
                node.destroy_node()
            finally:
                rclpy.try_shutdown(context=ctx)
            assert value['robot.damper'] == damper, (stem, exe)  # the experiment's /** beats robot.yaml's
            assert value['use_sim_time'] is (exe in SIM_TIME_NODES), (stem, exe)
            if exe == 'planner_node':
                assert value['speed'] == speed and value['damper'] == damper
            if exe == 'hexapod_sim_node':  # the per-run -p beats sim.yaml's hexapod_sim section
                assert value['seed'] == 42 and value['duration_s'] == cfg.duration_s
            if exe == 'recorder_node':
                assert value['output'] == str(tmp_path / 'bag')


def test_bad_experiment_files_and_requests_are_named(tmp_path: Path) -> None:
    with pytest.raises(ExperimentConfigError, match=r'nonexistent\.yaml'):
        load_experiment(tmp_path / 'nonexistent.yaml')
    bad = derive(tmp_path, 'tdr_1m_2p0mps', 'bad_seeds', {'experiment': {'seeds': [1, 2]}})
    with pytest.raises(ExperimentConfigError, match=r'experiment\.seeds'):
        load_experiment(bad)
    bad = derive(tmp_path, 'tdr_1m_2p0mps', 'bad_nodes', {'experiment': {'nodes': ['tripod_gait_node']}})
    with pytest.raises(ExperimentConfigError, match=r'experiment\.nodes.*hexapod_sim_node'):
        load_experiment(bad)
    bad = derive(tmp_path, 'tdr_1m_2p0mps', 'bad_duration', {'experiment': {'duration_s': -1.0}})
    with pytest.raises(ExperimentConfigError, match=r'experiment\.duration_s'):
        load_experiment(bad)
    bad = derive(tmp_path, 'tdr_1m_2p0mps', 'bad_damper', {'planner': {'damper': '500k'}})
    with pytest.raises(ExperimentConfigError, match=r'planner\.damper'):
        load_experiment(bad)
    cfg = load_experiment(EXPERIMENTS / 'tdr_1m_2p0mps.yaml')
    with pytest.raises(ExperimentConfigError, match='5 seeds for 6 runs'):
        run_experiment(cfg, tmp_path / 'out', runs=6)
    (tmp_path / 'out' / 'run_1').mkdir(parents=True)
    with pytest.raises(ExperimentConfigError, match='run_1 exists'):
        run_experiment(cfg, tmp_path / 'out', runs=1)
    for bad_param, match in (('planner:speed=2', 'NODE:PARAMETER:=VALUE'),
                             ('sim:seed:=1', "unknown node 'sim'"),
                             ('experiment:runs:=3', 'cannot be overridden'),
                             ('experiment:duration_s:=-1', 'must be a number > 0')):
        with pytest.raises(ExperimentConfigError, match=match):
            with_params(cfg, [bad_param])
    changed = with_params(cfg, ['experiment:duration_s:=2', 'planner:speed:=1.7'])
    assert changed.duration_s == 2.0
    cmd = node_command(changed, 'planner_node', seed=1, bag=tmp_path / 'bag')
    assert cmd[-2:] == ['-p', 'planner:speed:=1.7']
    assert 'planner:speed:=1.7' not in node_command(changed, 'hexapod_sim_node', seed=1, bag=tmp_path / 'bag')
    r = subprocess.run([str(BIN / 'tdrslip'), 'experiment', 'run', str(tmp_path / 'missing.yaml')],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and 'missing.yaml' in r.stderr and len(r.stderr.strip().splitlines()) == 1


# ---------------------------------------------------------------------- real runs


@pytest.mark.ros
@pytest.mark.slow
def test_short_experiment_end_to_end(tmp_path: Path, atlas_file: Path) -> None:
    from rosbags.highlevel import AnyReader

    duration = 1.5
    out = tmp_path / 'out'
    r = run_cli(EXPERIMENTS / 'tdr_1m_2p0mps.yaml', out, f'planner:atlas:={atlas_file}',
                f'experiment:duration_s:={duration}')
    record = json.loads((out / 'run_1' / 'run.json').read_text())
    assert_processes_gone(record)
    if record['status'] == 'ok':
        assert r.returncode == 0, r.stderr
        assert record['end_reason'] == 'duration reached' and record['sim_time_s'] == pytest.approx(duration)
        assert all(code == 0 for code in record['exit_codes'].values()), record
        assert all(how == 'SIGINT' for exe, how in record['stopped_by'].items() if exe != 'hexapod_sim_node')
    else:  # the robot fell or left the runway: a failed run with the simulator's reason
        assert r.returncode == 3, r.stderr
        assert record['failure'] == 'sim_fault' and record['reason'] == record['end_reason'] != ''
    assert record['seed'] == 1 and record['plan']['speed_mps'] == '2.0' and record['plan']['damper'] == '1M'
    assert 'run 1 (seed 1): all 4 nodes up' in r.stderr  # progress per run
    for exe in NODE_NAMES:
        assert (out / 'run_1' / f'{exe}.log').stat().st_size > 0
    end = record['sim_time_s']
    assert end is not None and 0 < end <= duration + 1e-9

    counts: dict[str, int] = {}
    hips: list[float] = []
    summary: dict[str, str] = {}
    first_stamp: dict[str, float] = {}
    last_stamp: dict[str, float] = {}
    last_log_ns = 0
    with AnyReader([out / 'run_1' / 'bag']) as reader:
        topics = {c.topic for c in reader.connections}
        assert set(SENSOR_TOPICS) | {'/plan/summary', '/plan/trajectory', '/hip_trajectory'} <= topics
        for conn, log_ns, raw in reader.messages():
            counts[conn.topic] = counts.get(conn.topic, 0) + 1
            last_log_ns = max(last_log_ns, log_ns)
            if conn.topic in RATES:
                msg = reader.deserialize(raw, conn.msgtype)
                stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
                first_stamp.setdefault(conn.topic, stamp)
                last_stamp[conn.topic] = stamp
                if conn.topic == '/joint_states':
                    hips.append(max(msg.position[:6]))
            elif conn.topic == '/plan/summary':
                msg = reader.deserialize(raw, conn.msgtype)
                summary = {kv.key: kv.value for kv in msg.values}
    assert summary['speed_mps'] == '2.0' and summary['stability'] == 'asymptotically stable'
    # The recorder ran on sim time: log times are seconds of simulation, not of the wall clock.
    assert last_log_ns <= (duration + 0.5) * 1e9
    # The sensors were recorded from t = 0 to the end of the run. Paced at real time, little is
    # lost, but on a loaded 2-core machine the recorder has lost up to ~8 % of a topic in gaps of
    # ~20-40 ms (see config/experiments): the bound below catches a recording that stopped or
    # never started, not those.
    for topic, rate in RATES.items():
        assert counts[topic] >= 0.75 * (rate * end + 1), (topic, counts[topic], end)
        assert first_stamp[topic] == 0.0 and last_stamp[topic] >= end - 0.05, topic
    # The gait reached the simulator through the graph: the hips turned forward (q increasing),
    # by more than a radian once the gait started (0.5 s) and ramped up.
    assert hips[0] == pytest.approx(0.0, abs=0.05)
    if end > 1.0:
        assert max(hips) > 1.0


@pytest.mark.ros
@pytest.mark.slow
def test_node_that_dies_is_named_and_everything_stops(tmp_path: Path, atlas_file: Path) -> None:
    # The planner refuses an infeasible speed at start-up (exit 2); two runs requested, one made.
    out = tmp_path / 'out'
    r = run_cli(EXPERIMENTS / 'tdr_1m_2p0mps.yaml', out, f'planner:atlas:={atlas_file}',
                'planner:speed:=100.0', runs=2)
    assert r.returncode == 1, r.stderr
    assert 'planner_node exited with code 2' in r.stderr.strip().splitlines()[-1]
    record = json.loads((out / 'run_1' / 'run.json').read_text())
    assert record['status'] == 'failed' and record['failure'] == 'node_died'
    assert record['failed_node'] == 'planner_node' and record['exit_codes']['planner_node'] == 2
    assert 'speed' in record['reason']
    assert_processes_gone(record)
    assert not (out / 'run_2').exists()
    # A bad parameter in the file of another node (out of its declared range) stops it at start-up.
    config = derive(tmp_path, 'tdr_1m_2p0mps', 'bad_gait', {'tripod_gait': {'window_s': -1.0}})
    r = run_cli(config, tmp_path / 'out2')
    assert r.returncode == 1, r.stderr
    last = r.stderr.strip().splitlines()[-1]
    assert 'tripod_gait_node exited with code 2' in last and 'window_s' in last
    record = json.loads((tmp_path / 'out2' / 'run_1' / 'run.json').read_text())
    assert record['failed_node'] == 'tripod_gait_node'
    assert_processes_gone(record)  # the others (all four start at once) stopped with it
    assert os.path.isdir(record['run_dir'])


@pytest.mark.ros
@pytest.mark.slow
def test_sigterm_mid_run_stops_every_node(tmp_path: Path, atlas_file: Path) -> None:
    """SIGTERM mid-run, then again while the nodes are being stopped (an impatient user): every
    node stops, the run is recorded interrupted and its bag closed. The simulator is paced at real
    time so the run is still going when the orchestrator reports it running (unpaced, on an idle
    machine, this small atlas's plan leaves the runway at t = 8 s within ~1 s of wall time)."""
    out = tmp_path / 'out'
    config = EXPERIMENTS / 'tdr_1m_2p0mps.yaml'
    proc = subprocess.Popen([str(BIN / 'tdrslip'), 'experiment', 'run', str(config),
                             '--out', str(out), '-p', f'planner:atlas:={atlas_file}',
                             '-p', 'experiment:duration_s:=60', '-p', 'hexapod_sim:real_time_factor:=1.0'],
                            stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    seen = []
    try:
        for line in proc.stderr:
            seen.append(line)
            if 'running 60 s of sim time' in line:
                break
        proc.terminate()
        time.sleep(0.1)
        proc.terminate()
        _, rest = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, ''.join(seen) + rest
    record = json.loads((out / 'run_1' / 'run.json').read_text())
    assert record['status'] == 'failed' and record['failure'] == 'interrupted'
    assert set(record['pids']) == set(NODE_NAMES)
    assert_processes_gone(record)
    assert (out / 'run_1' / 'bag' / 'metadata.yaml').is_file()  # the recorder closed its bag on SIGINT
    assert not (out / 'run_2').exists()


def _children(pid: int) -> list[int]:
    out = []
    for stat in Path('/proc').glob('[0-9]*/stat'):
        try:
            fields = stat.read_text().rsplit(')', 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except OSError:
        return False
    return state != 'Z'


def udp_sockets(pid: int) -> list[tuple[str, int]]:
    """(local IPv4 address, port) of every UDP socket of a process, from /proc (needs no iproute2)."""
    import socket
    import struct

    inodes = set()
    for fd in Path(f'/proc/{pid}/fd').iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith('socket:['):
            inodes.add(target[8:-1])
    out = []
    for line in Path('/proc/net/udp').read_text().splitlines()[1:]:
        f = line.split()
        if f[9] in inodes:
            addr, port = f[1].split(':')
            out.append((socket.inet_ntoa(struct.pack('<I', int(addr, 16))), int(port, 16)))
    udp6 = [ln.split()[9] for ln in Path('/proc/net/udp6').read_text().splitlines()[1:]]
    out += [('udp6', 0) for inode in udp6 if inode in inodes]
    return out


@pytest.mark.ros
@pytest.mark.slow
def test_sigkilled_orchestrator_leaves_no_node_and_dds_stays_on_loopback(tmp_path: Path, atlas_file: Path,
                                                                        ros_domain: int) -> None:
    """Issue 12 item 1: SIGKILL the orchestrator mid-run: every node stops (parent-death signal)
    and the recorder still closes its bag. Item 11: while running, each node's UDP sockets are
    bound to 127.0.0.1 (or the discovery multicast group, joined on loopback only), none to 0.0.0.0
    or the host's address; the run used a leased domain id, not the test run's."""
    out = tmp_path / 'out'
    config = EXPERIMENTS / 'tdr_1m_2p0mps.yaml'
    proc = subprocess.Popen([str(BIN / 'tdrslip'), 'experiment', 'run', str(config), '--out', str(out),
                             '-p', f'planner:atlas:={atlas_file}', '-p', 'experiment:duration_s:=60',
                             '-p', 'hexapod_sim:real_time_factor:=1.0'],  # paced: still running when seen up
                            stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    seen: list[str] = []
    nodes: list[int] = []
    try:
        for line in proc.stderr:
            seen.append(line)
            if 'running 60 s of sim time' in line:
                break
        nodes = _children(proc.pid)
        assert len(nodes) == len(NODE_NAMES), ''.join(seen)
        for pid in nodes:
            env = Path(f'/proc/{pid}/environ').read_bytes().split(b'\0')
            domain = next(int(e.split(b'=')[1]) for e in env if e.startswith(b'ROS_DOMAIN_ID='))
            assert domain >= 102 and domain != ros_domain
            sockets = udp_sockets(pid)
            assert sockets, pid
            assert all(addr in ('127.0.0.1', '239.255.0.1') for addr, _ in sockets), (pid, sockets)
        proc.kill()
        proc.wait(timeout=30)
        deadline = time.monotonic() + 60
        while any(_alive(pid) for pid in nodes):
            left = [Path(f'/proc/{p}/cmdline').read_bytes() for p in nodes if _alive(p)]
            assert time.monotonic() < deadline, f'still running 60 s after the SIGKILL: {left}'
            time.sleep(0.2)
    finally:
        if proc.poll() is None:
            proc.kill()
        for pid in nodes:
            if _alive(pid):
                os.kill(pid, 9)
    assert (out / 'run_1' / 'bag' / 'metadata.yaml').is_file()  # the recorder closed its bag on SIGTERM


def test_domain_leases_are_exclusive(tmp_path: Path) -> None:
    from tdrslip_ros.orchestration.experiment import DomainLease

    a = DomainLease(ids=range(150, 152), directory=tmp_path)
    b = DomainLease(ids=range(150, 152), directory=tmp_path)
    assert {a.domain_id, b.domain_id} == {150, 151}
    with pytest.raises(ExperimentConfigError, match='no free ROS domain id'):
        DomainLease(ids=range(150, 152), directory=tmp_path)
    a.release()
    assert DomainLease(ids=range(150, 152), directory=tmp_path).domain_id == a.domain_id
    b.release()


def test_end_of_run_is_read_from_the_simulator_log_when_the_final_status_is_missed(tmp_path: Path) -> None:
    from tdrslip_ros.orchestration.experiment import _end_from_log

    log = tmp_path / 'hexapod_sim_node.log'
    log.write_text('[INFO] [1.0] [hexapod_sim]: started\n'
                   '[INFO] [2.0] [hexapod_sim]: run ended at t = 1.234 s: fell over: roll 61.0 deg, '
                   'pitch 2.0 deg (limit 60) (real-time factor 3.10; waited 0.000 s wall for '
                   'commands 0 times)\n')
    assert _end_from_log(log) == ('fell over: roll 61.0 deg, pitch 2.0 deg (limit 60)', 1.234)
    log.write_text('[INFO] [1.0] [hexapod_sim]: started\n')
    assert _end_from_log(log) == (None, None)
    assert _end_from_log(tmp_path / 'missing.log') == (None, None)
