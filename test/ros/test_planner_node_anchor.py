"""planner_node's criterion 'anchor' and its anchor parameter over DDS. A module of its own:
test_planner_node.py keeps a planner running for its whole module, and two planners would both
publish the latched /plan/*."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml
from planner_process import ROBOT_YAML, planner_process
from test_planner_node import Client, _run_to_exit, _values, _write_params, atlas_file  # noqa: F401

from tdrslip_core.maps.atlas import Atlas
from tdrslip_core.planning.anchor import AnchorSample, fit_anchor_set
from tdrslip_core.planning.anchor_selection import anchor_score
from tdrslip_core.planning.planner import plan_running
from tdrslip_ros.cli.plan import load_robot

pytestmark = [pytest.mark.ros, pytest.mark.slow]


def _anchor_file(path: Path, speed: float) -> Path:
    # Five 1M runs: the robot's flight fraction rises with the plan's flight time, rho falls with it.
    runs = [AnchorSample(f'r{i}', 0.06, 0.06 + 0.01 * i, speed, speed * (1.0 - 0.3 * i), 0.55 + 0.02 * i,
                         setting='1M') for i in range(5)]
    path.write_text(yaml.safe_dump(fit_anchor_set(runs).to_dict()))
    return path


def test_anchor_criterion_summary_and_bad_anchor_file(rclpy_context: Any, atlas_file: Path,  # noqa: F811
                                                      tmp_path: Path) -> None:
    """criterion 'anchor': /plan/summary states the model's predicted robot speed and flight fraction
    for the plan it serves (recomputed here from the plan's times); setting anchor to a bad file is
    refused naming the file, the plan stays and the next request is planned."""
    robot = load_robot(ROBOT_YAML)
    atlas = Atlas.load(atlas_file)
    probe = plan_running(robot, 100.0, '1M', atlas=atlas)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    speed, second = lo + 0.5 * (hi - lo), lo + 0.6 * (hi - lo)
    anchor = _anchor_file(tmp_path / 'anchor.yaml', speed)
    model = fit_anchor_set([AnchorSample.from_dict(s) for s in
                            yaml.safe_load(anchor.read_text())['models']['1M']['samples']]).for_setting('1M')
    params = _write_params(tmp_path / 'planner.yaml', speed=speed, damper='1M', atlas=str(atlas_file),
                           criterion='anchor', anchor=str(anchor))
    bad = tmp_path / 'not_an_anchor.yaml'
    bad.write_text('format: something-else\n')
    with planner_process(params, tmp_path / 'planner.log', cwd=tmp_path) as proc:
        c = Client(rclpy_context, proc)
        try:
            _, summary, _ = c.latched()
            v = _values(summary)
            assert v['criterion'] == 'anchor'
            expect = anchor_score(model, float(v['stance_s']), float(v['flight_s']),
                                  float(v['average_speed_mps']), speed)
            assert float(v['anchor_robot_speed_mps']) == pytest.approx(expect.robot_speed_mps, rel=1e-9)
            assert float(v['anchor_robot_flight_fraction']) == pytest.approx(expect.robot_flight_fraction,
                                                                              rel=1e-9)
            assert float(v['anchor_goal_ratio']) == pytest.approx(expect.goal_ratio, rel=1e-9)
            first_id = int(v['plan_id'])
            for path in (bad, tmp_path / 'missing.yaml'):
                result = c.set('anchor', str(path))
                assert not result.successful and str(path) in result.reason, result.reason
            _, summary, _ = c.latched()
            assert int(_values(summary)['plan_id']) == first_id
            result = c.set('speed', second)
            assert result.successful, result.reason
            _, summary, _ = c.latched(newer_than=first_id)
            assert float(_values(summary)['average_speed_mps']) > 0.0
        finally:
            c.close()
    bad_start = _write_params(tmp_path / 'bad_start.yaml', speed=speed, damper='1M', atlas=str(atlas_file),
                              criterion='anchor', anchor=str(bad))
    r = _run_to_exit(bad_start, tmp_path)
    errors = [line for line in r.stderr.splitlines() if line.startswith('planner: error:')]
    assert r.returncode == 2, r.stderr
    assert len(errors) == 1 and str(bad) in errors[0] and "'anchor'" in errors[0], r.stderr
