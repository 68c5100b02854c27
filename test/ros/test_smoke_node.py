"""Smoke test of the foundation: the recorder_node executable joins the ROS graph and stops cleanly."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest


@pytest.mark.ros
def test_recorder_node_joins_graph_and_stops_on_sigint(tmp_path: Path, rclpy_context: Any) -> None:
    import rclpy

    exe = shutil.which('recorder_node', path=os.path.join(sys.prefix, 'bin'))
    assert exe, 'recorder_node console script not installed'
    err = tmp_path / 'stderr.log'
    with err.open('wb') as stream:
        proc = subprocess.Popen(
            [exe, '--ros-args', '-p', f'output:={tmp_path / "bag"}'],
            stdout=subprocess.DEVNULL, stderr=stream,
        )
    node = rclpy.create_node('smoke_observer', context=rclpy_context)
    try:
        deadline = time.monotonic() + 30.0
        while 'recorder' not in node.get_node_names():
            assert proc.poll() is None, err.read_text()
            assert time.monotonic() < deadline, 'recorder never appeared on the graph'
            time.sleep(0.1)
    finally:
        node.destroy_node()
        proc.send_signal(signal.SIGINT)
        try:
            status = proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            raise
    log = err.read_text()
    assert status == 0, log
    assert 'Traceback' not in log
    assert (tmp_path / 'bag' / 'metadata.yaml').is_file()
