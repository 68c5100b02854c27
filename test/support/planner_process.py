"""A real planner_node process for the planner tests (test helper, imported by test_planner_*.py)."""

from __future__ import annotations

import signal
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
EXE = Path(sys.executable).parent / 'planner_node'
ROBOT_YAML = REPO / 'config' / 'robot.yaml'


@contextmanager
def planner_process(params: Path, log_path: Path, *,
                    cwd: Path | None = None) -> Iterator[subprocess.Popen[bytes]]:
    """planner_node on config/robot.yaml and then ``params``, its output in ``log_path``; stopped with
    SIGINT on exit, where it must have exited 0 (the log is the assertion's message)."""
    log = log_path.open('wb')
    proc = subprocess.Popen([str(EXE), '--ros-args', '--params-file', str(ROBOT_YAML), '--params-file',
                             str(params)], stdout=log, stderr=subprocess.STDOUT, cwd=cwd)
    try:
        yield proc
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        log.close()
    assert proc.returncode == 0, log_path.read_text()
