"""The indexed planner (tdrslip_core.planning.planner_index) gives plan_running's answers, and the
per-robot atlas cache (tdrslip_ros.orchestration.atlas_cache)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from planner_process import ROBOT_YAML

from tdrslip_core.maps.atlas import Atlas, AtlasError, AtlasSpec
from tdrslip_core.model.params import RobotParams
from tdrslip_core.planning import planner_index
from tdrslip_core.planning.planner import Plan, RobotLimits, plan_running
from tdrslip_core.planning.planner_index import SPEED_STEP_MPS, PlannerIndex, lattice_index, lattice_speed
from tdrslip_ros.cli.plan import load_limits
from tdrslip_ros.orchestration import atlas_cache
from tdrslip_ros.orchestration.sweep import run_sweep


@pytest.fixture(scope='module')
def atlas(tmp_path_factory: pytest.TempPathFactory) -> Atlas:
    """A small atlas around the 500k (c~ 0.61) and 1M (c~ 1.0) dampings and R-SLIP."""
    spec = AtlasSpec(c_values=(0.6, 1.0), tau_values=(0.4, 0.6, 0.8),
                     beta_values=tuple(math.radians(b) for b in range(84, 90)),
                     rslip_v_values=(1.6, 1.7, 1.8))
    out = tmp_path_factory.mktemp('index') / 'atlas.json'
    return run_sweep(spec, out, workers=1)


@pytest.fixture(scope='module')
def limits() -> RobotLimits:
    return load_limits(ROBOT_YAML, 1.0)


def _answer(plan: Plan) -> tuple[Any, ...]:
    """Everything a plan says (Plan's own == would compare the stride's arrays elementwise)."""
    fp = plan.fixed_point
    point = None if fp is None else (fp.params, fp.beta, fp.v, fp.alpha, fp.eigenvalues, fp.stability,
                                     fp.residual, fp.stride.stance_time, fp.stride.flight_time,
                                     fp.stride.peak_friction)
    return (plan.ok, plan.reason, plan.message, plan.speed_mps, plan.damper, plan.robot,
            plan.feasible_speed_mps, plan.feasible_intervals_mps, plan.limits, plan.criterion, point)


def _speeds(atlas: Atlas) -> list[float]:
    """Inside, at the edges of and beyond each damper's feasible intervals; on and off the lattice."""
    out = {0.3, 100.0}
    probe = plan_running(RobotParams(), 100.0, '1M', atlas=atlas)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    # The edges, a lattice speed (the search's answer itself) and one off the lattice.
    out.update((lo, hi, lattice_speed(lattice_index(lo + (hi - lo) / 3.0)), lo + 2.0 * (hi - lo) / 3.0))
    return sorted(out)


def _check_answer(index: PlannerIndex, robot: RobotParams, speed: float, damper: str | float, criterion: str,
                  limits: RobotLimits | None, atlas: Atlas) -> Plan:
    """The index's answer is plan_running's at the request's lattice speed, every field, except the
    requested speed and the note in the message; its plan runs within the lattice step."""
    got = index.plan(speed, damper, criterion)
    at = speed if got.solved_speed_mps is None else got.solved_speed_mps
    if got.solved_speed_mps is None:
        assert lattice_speed(lattice_index(speed)) == speed
    else:
        assert abs(at - speed) < SPEED_STEP_MPS and lattice_speed(lattice_index(at)) == at
    want = plan_running(robot, at, damper, atlas=atlas, limits=limits, criterion=criterion)
    assert got.message.startswith(want.message)
    assert _answer(replace(got, speed_mps=at, message=want.message)) == _answer(want), speed
    if got.ok:
        assert abs(got.average_speed_mps - speed) <= SPEED_STEP_MPS
        assert got.average_speed_mps == pytest.approx(at, rel=1e-6)
    return want


@pytest.mark.parametrize(('criterion', 'damper', 'with_limits'), [
    ('robust', '1M', False), ('robust', '1M', True), ('robust', 0.14, True),
    ('similar_ics', '1M', True), ('similar_ics', 0.14, False)])
def test_index_answers_as_the_search(atlas: Atlas, limits: RobotLimits, criterion: str,
                                     damper: str | float, with_limits: bool) -> None:
    """A grid of speeds for both criteria, a preset and a c_t, with and without limits."""
    robot = RobotParams()
    applied = limits if with_limits else None
    index = PlannerIndex(robot, atlas, limits=applied, dampers=())
    speeds = _speeds(atlas)
    if criterion == 'similar_ics':  # three or four searches per request: fewer speeds
        speeds = [speeds[0], *speeds[2:4]]
    answered = {'ok': 0, 'refused': 0}
    for speed in speeds:
        want = _check_answer(index, robot, speed, damper, criterion, applied, atlas)
        answered['ok' if want.ok else 'refused'] += 1
    # The grid must exercise both answers, or the comparison says little.
    assert answered['ok'] >= 1 and answered['refused'] >= 1, answered


def test_precomputed_lattice_answers_without_a_search(atlas: Atlas, monkeypatch: pytest.MonkeyPatch) -> None:
    """After ``precompute`` every request inside the feasible interval is a look-up (a search would
    raise here), and a lattice point between two requests is made once."""
    robot = RobotParams()
    index = PlannerIndex(robot, atlas, dampers=('1M',))
    points = index.lattice_points('1M')
    lo, hi = index.feasible_intervals_mps('1M')[0]
    assert lattice_speed(points[0]) <= lo and lattice_speed(points[-1]) >= hi
    assert index.precompute('1M', 'robust', near_mps=0.5 * (lo + hi)) == len(points)
    assert index.precompute('1M', 'robust') == 0

    def no_search(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError('searched after precompute')

    monkeypatch.setattr(planner_index, 'search_at_speed', no_search)
    for speed in np.linspace(lo, hi, 7):
        plan = index.plan(float(speed), '1M')
        assert plan.speed_mps == float(speed)
        if plan.ok:
            assert abs(plan.average_speed_mps - speed) <= SPEED_STEP_MPS


def test_index_refuses_bad_requests_as_the_search(atlas: Atlas) -> None:
    index = PlannerIndex(RobotParams(), atlas)
    for speed, damper, criterion in ((math.nan, '1M', 'robust'), (-1.0, '1M', 'robust'),
                                     (2.0, 'oil9', 'robust'), (2.0, '1M', 'closest'),
                                     (2.0, 'oil9', 'similar_ics')):
        with pytest.raises(ValueError) as want:
            plan_running(RobotParams(), speed, damper, atlas=atlas, criterion=criterion)
        with pytest.raises(ValueError) as got:
            index.plan(speed, damper, criterion)
        assert str(got.value) == str(want.value)


def test_atlas_cache_is_keyed_by_the_robot(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                           atlas: Atlas) -> None:
    monkeypatch.setenv(atlas_cache.CACHE_ENV, str(tmp_path / 'cache'))
    model = RobotParams().to_model()
    got, path = atlas_cache.load_cached(model)
    assert got is None and path.parent == tmp_path / 'cache'
    # Another robot (stiffer spring), another file; the same robot with another damper, the same.
    other = atlas_cache.cache_path(atlas_cache.robot_spec(model.replace(k=2.0 * model.k)))
    assert other != path
    assert atlas_cache.cache_path(atlas_cache.robot_spec(model.replace(c=0.3, tau=0.5))) == path
    # A file there made for another robot is an error naming it, not silently used.
    path.parent.mkdir(parents=True)
    Atlas(spec=AtlasSpec(k=2.0 * model.k), points=()).save(path)
    with pytest.raises(AtlasError, match=str(path)):
        atlas_cache.load_cached(model)
    atlas.save(path)
    loaded, _ = atlas_cache.load_cached(model)
    assert loaded == atlas


def test_cache_location_follows_xdg(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv(atlas_cache.CACHE_ENV, raising=False)
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path))
    assert atlas_cache.cache_dir() == tmp_path / 'tdrslip_hexapod'
