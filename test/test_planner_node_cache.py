"""planner_node without an atlas (a real process over Fast DDS): it serves its parameters at once,
says "planning" on /plan/summary, refuses requests while it builds the robot's atlas into the cache
(tdrslip_core.atlas_cache), and a start with that atlas cached plans from it at once."""

from __future__ import annotations

import shutil
import time
from pathlib import Path
from typing import Any

import pytest
from planner_process import ROBOT_YAML, planner_process
from test_planner_node import START_TIMEOUT, Client, _write_params

from tdrslip_core import atlas_cache
from tdrslip_core.atlas import Atlas
from tdrslip_core.planner import plan_running
from tdrslip_ros.cli.plan import load_robot

pytestmark = [pytest.mark.ros, pytest.mark.slow]


def _summaries(client: Client) -> list[Any]:
    from diagnostic_msgs.msg import DiagnosticStatus

    from tdrslip_ros.plan_msgs import PLAN_QOS, SUMMARY_TOPIC

    got: list[Any] = []
    client.node.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, got.append, PLAN_QOS)
    return got


def _spin_until(client: Client, done: Any, what: str, timeout: float = START_TIMEOUT) -> None:
    deadline = time.monotonic() + timeout
    while not done():
        assert client.proc.poll() is None, f'planner_node exited with {client.proc.returncode} ({what})'
        assert time.monotonic() < deadline, what
        client.executor.spin_once(timeout_sec=0.05)


def test_no_atlas_serves_at_once_and_builds_the_cache(tmp_path: Path, rclpy_context: Any,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    from tdrslip_ros.plan_msgs import summary_values

    cache = tmp_path / 'cache'
    monkeypatch.setenv(atlas_cache.CACHE_ENV, str(cache))
    target = atlas_cache.cache_path(atlas_cache.robot_spec(load_robot(ROBOT_YAML).to_model()))
    params = _write_params(tmp_path / 'planner.yaml', speed=2.0, damper='1M')
    with planner_process(params, tmp_path / 'planner.log', cwd=tmp_path) as proc:
        client = Client(rclpy_context, proc)
        try:
            summaries = _summaries(client)
            got = client.wait(client.get_async('speed', 'damper')).values
            assert (got[0].double_value, got[1].string_value) == (2.0, '1M')
            _spin_until(client, lambda: summaries, 'a summary saying planning')
            v = summary_values(summaries[-1])
            assert (v['state'], v['plan_id'], v['atlas']) == ('planning', '0', str(target))
            assert summaries[-1].message.startswith('planning')
            result = client.set('speed', 1.8)
            assert not result.successful and 'building the atlas' in result.reason, result.reason
            assert str(target) in result.reason
            # The parameter keeps its value and the node keeps serving.
            got = client.wait(client.get_async('speed')).values
            assert got[0].double_value == 2.0
            # The build runs (in its own process): its journal of finished cells grows in the cache.
            journal = target.with_name(target.name + '.partial.jsonl')
            _spin_until(client, lambda: journal.exists() and len(journal.read_text().splitlines()) > 1,
                        'cells in the build journal', 900.0)
        finally:
            client.close()


def test_cached_atlas_plans_at_start(tmp_path: Path, rclpy_context: Any, small_1m_atlas_file: Path,
                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """A cached atlas for this robot (here the small test atlas, at the robot's cache path) is used
    as if given: the first plan is published from it, and it is what the summary names."""
    from tdrslip_ros.plan_msgs import summary_values

    monkeypatch.setenv(atlas_cache.CACHE_ENV, str(tmp_path / 'cache'))
    robot = load_robot(ROBOT_YAML)
    target = atlas_cache.cache_path(atlas_cache.robot_spec(robot.to_model()))
    target.parent.mkdir(parents=True)
    shutil.copy(small_1m_atlas_file, target)
    probe = plan_running(robot, 100.0, '1M', atlas=Atlas.load(target))
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    speed = 0.5 * (lo + hi)
    params = _write_params(tmp_path / 'planner.yaml', speed=speed, damper='1M')
    with planner_process(params, tmp_path / 'planner.log', cwd=tmp_path) as proc:
        client = Client(rclpy_context, proc)
        try:
            summaries = _summaries(client)
            _spin_until(client, lambda: any(summary_values(s)['plan_id'] == '1' for s in summaries),
                        'the first plan')
            v = summary_values(summaries[-1])
            assert v['atlas'] == str(target) and 'state' not in v
            assert float(v['speed_mps']) == speed
            result = client.set('speed', lo + 0.7 * (hi - lo))
            assert result.successful, result.reason
        finally:
            client.close()
    assert not target.with_name(target.name + '.partial.jsonl').exists()  # nothing was rebuilt
