"""SIGINT and SIGTERM stop the simulator, the gait node and the recorder cleanly at any moment.

Each node process is signalled during start-up (as soon as it catches SIGTERM, i.e. once the
node module's first statement ran; the imports, rclpy.init and the pybullet world follow), while
it waits (the simulator for /hip_trajectory, the gait node for a plan, the recorder for its
topic's publishers) and, for the simulator, while it runs (standing, require_commands:=false).
Every one must exit 0 without a traceback. The gait node and the recorder while running are
stopped at the end of every run of test_start_order.py. The processes of one moment run at once.
(Only the interpreter's own start, before any project code runs, is not covered: a signal then
has Python's default effect.)
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = [pytest.mark.ros]

BIN = Path(sys.executable).parent
REPO = Path(__file__).resolve().parents[2]
SIM_FILES = ['--params-file', str(REPO / 'config' / 'robot.yaml'),
             '--params-file', str(REPO / 'config' / 'sim.yaml')]
SIGNALS = (signal.SIGINT, signal.SIGTERM)


def _commands(tmp: Path, tag: str) -> dict[str, tuple[list[str], str, str]]:
    """node -> (command line, log line that marks 'waiting', log line that marks 'running' or '')."""
    return {
        'hexapod_sim': ([str(BIN / 'hexapod_sim_node'), '--ros-args', *SIM_FILES,
                         '-p', 'hexapod_sim:wait_for_first_command_s:=600.0'],
                        'waiting for /hip_trajectory', ''),
        'hexapod_sim_standing': ([str(BIN / 'hexapod_sim_node'), '--ros-args', *SIM_FILES,
                                  '-p', 'hexapod_sim:require_commands:=false',
                                  '-p', 'hexapod_sim:duration_s:=0.0',
                                  '-p', 'hexapod_sim:real_time_factor:=1.0'], '', 'running from t = 0'),
        'tripod_gait': ([str(BIN / 'tripod_gait_node'), '--ros-args', '-p', 'use_sim_time:=true'],
                        'no plan yet: waiting', ''),
        'recorder': ([str(BIN / 'recorder_node'), '--ros-args', '-p', f'output:={tmp / f"bag_{tag}"}',
                      '-p', 'topics:=[/nothing_published]'], 'waiting for publishers of', ''),
    }


def _catches_sigterm(pid: int) -> bool:
    """Whether the process has a SIGTERM handler (Python has none of its own: the node's)."""
    try:
        status = Path(f'/proc/{pid}/status').read_text()
    except OSError:
        return False
    caught = next(int(line.split()[1], 16) for line in status.splitlines() if line.startswith('SigCgt:'))
    return bool(caught & (1 << (signal.SIGTERM - 1)))


def _run(tmp: Path, moment: str, nodes: list[str]) -> list[str]:
    """Start each node once per signal, signal it at `moment`, and return the failures."""
    procs = []
    for name in nodes:
        for sig in SIGNALS:
            tag = f'{moment}_{name}_{sig.name}'
            cmd, waiting, running = _commands(tmp, tag)[name]
            marker = {'start-up': None, 'waiting': waiting, 'running': running}[moment]
            log = tmp / f'{tag}.log'
            with log.open('wb') as out:
                proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT)
            procs.append((tag, proc, sig, marker, log, time.monotonic()))
    failures = []
    pending = list(procs)
    deadline = time.monotonic() + 120.0
    while pending and time.monotonic() < deadline:
        for item in list(pending):
            tag, proc, sig, marker, log, _ = item
            due = (marker is None and _catches_sigterm(proc.pid)) or \
                (marker is not None and marker in log.read_text(errors='replace'))
            if due or proc.poll() is not None:
                if proc.poll() is None:
                    os.kill(proc.pid, sig)
                else:
                    failures.append(f'{tag}: exited {proc.returncode} before the signal')
                pending.remove(item)
        time.sleep(0.05)
    failures += [f'{tag}: never reached its {moment} state' for tag, *_ in pending]
    for tag, proc, _, _, log, _ in procs:
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            failures.append(f'{tag}: still running 60 s after the signal')
            continue
        text = log.read_text(errors='replace')
        if proc.returncode != 0 or 'Traceback' in text:
            failures.append(f'{tag}: exit {proc.returncode}\n{text[-2000:]}')
    return failures


def test_start_up_and_waiting_nodes_stop_cleanly_on_sigint_and_sigterm(tmp_path: Path) -> None:
    nodes = ['hexapod_sim', 'tripod_gait', 'recorder']
    failures = _run(tmp_path, 'start-up', nodes) + _run(tmp_path, 'waiting', nodes)
    assert not failures, '\n'.join(failures)


def test_running_simulator_stops_cleanly_on_sigint_and_sigterm(tmp_path: Path) -> None:
    failures = _run(tmp_path, 'running', ['hexapod_sim_standing'])
    assert not failures, '\n'.join(failures)


def test_a_hanging_teardown_ends_the_process_with_its_status() -> None:
    """spinning.exit_if_teardown_hangs: a teardown that never returns (here a sleep) is cut short
    with the node's exit status and one line saying so; one that returns in time is not."""
    code = ('import sys, time; from tdrslip_ros.nodes import spinning; '
            'spinning.exit_if_teardown_hangs(3, "probe", float(sys.argv[1])); time.sleep(float(sys.argv[2]))')
    hung = subprocess.run([sys.executable, '-c', code, '0.3', '60'], capture_output=True, text=True,
                          timeout=30)
    assert hung.returncode == 3 and 'probe: the DDS teardown did not finish within 0.3 s' in hung.stderr
    quick = subprocess.run([sys.executable, '-c', code, '30', '0'], capture_output=True, text=True,
                           timeout=30)
    assert quick.returncode == 0 and quick.stderr == '', quick.stderr
