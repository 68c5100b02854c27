"""Planner support: the most robust stable fixed point at a requested speed."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from tdrslip_core.maps.atlas import Atlas
from tdrslip_core.model.params import RobotParams
from tdrslip_core.model.stride import simulate_stride
from tdrslip_core.planning.planner import SPEED_RTOL, plan_running

TAUS = (0.6, 0.8)
BETAS = tuple(math.radians(b) for b in range(85, 90))
BIN = Path(sys.prefix) / 'bin'


@pytest.fixture(scope='module')
def atlas_file(small_1m_atlas_file: Path) -> Path:
    return small_1m_atlas_file


@pytest.fixture(scope='module')
def atlas(atlas_file: Path) -> Atlas:
    return Atlas.load(atlas_file)


def _target(atlas: Atlas) -> float:
    probe = plan_running(RobotParams(), 100.0, '1M', atlas=atlas)
    assert not probe.ok and probe.reason == 'speed_out_of_range'
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    assert hi > lo
    return 0.5 * (lo + hi)


def test_plan_matches_speed_and_is_stable(atlas: Atlas) -> None:
    robot = RobotParams()
    speed = _target(atlas)
    plan = plan_running(robot, speed, '1M', atlas=atlas)
    assert plan.ok, plan.message
    fp = plan.fixed_point
    assert fp is not None
    assert abs(plan.average_speed_mps - speed) <= SPEED_RTOL * speed
    assert fp.stability == 'asymptotically stable'
    assert max(abs(e) for e in fp.eigenvalues) < 1.0
    # The robot used carries the damper's c_t and the planned torque, per leg.
    assert plan.robot.c_t == pytest.approx(0.1674, rel=1e-12)
    assert plan.robot.to_model().tau == pytest.approx(fp.params.tau, rel=1e-12)
    assert plan.robot.to_model().c == pytest.approx(fp.params.c, rel=1e-12)
    # Independent check: the fixed point is one, by the scipy reference integrator.
    ref = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=0, rtol=1e-11, atol=1e-13,
                          method='reference')
    assert ref.ok
    assert abs(ref.next_v - fp.v) < 1e-7 and abs(ref.next_alpha - fp.alpha) < 1e-7
    assert ref.average_speed * robot.speed_scale == pytest.approx(speed, rel=1e-6)
    # Seconds: period = (stance + flight) * sqrt(l0 / g).
    assert plan.period_s == pytest.approx(fp.period * robot.time_scale, rel=1e-12)


def test_plan_without_atlas_agrees(atlas: Atlas) -> None:
    speed = _target(atlas)
    with_atlas = plan_running(RobotParams(), speed, '1M', atlas=atlas)
    cold = plan_running(RobotParams(), speed, '1M', taus=TAUS, betas=BETAS)
    assert with_atlas.ok and cold.ok
    a, b = with_atlas.fixed_point, cold.fixed_point
    assert a is not None and b is not None
    assert abs(a.beta - b.beta) < 1e-6 and abs(a.v - b.v) < 1e-6 and abs(a.params.tau - b.params.tau) < 1e-6


def test_infeasible_requests(atlas: Atlas) -> None:
    plan = plan_running(RobotParams(), 50.0, '1M', atlas=atlas)
    assert not plan.ok and plan.reason == 'speed_out_of_range'
    assert plan.feasible_speed_mps is not None and 'm/s' in plan.message
    lo, hi = plan.feasible_speed_mps
    assert f'{lo:.3f}' in plan.message and f'{hi:.3f}' in plan.message
    with pytest.raises(ValueError, match='speed'):
        plan_running(RobotParams(), float('nan'), '1M', atlas=atlas)
    with pytest.raises(ValueError, match='speed'):
        plan_running(RobotParams(), -1.0, '1M', atlas=atlas)
    with pytest.raises(ValueError, match='oil9'):
        plan_running(RobotParams(), 2.0, 'oil9', atlas=atlas)


def test_plan_cli_json(atlas_file: Path, atlas: Atlas) -> None:
    speed = _target(atlas)
    r = subprocess.run([str(BIN / 'tdrslip'), 'plan', '--speed', repr(speed), '--damper', '1M',
                        '--atlas', str(atlas_file), '--json'], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for key in ('ok', 'reason', 'beta_deg', 'v', 'alpha_deg', 'tau', 'average_speed_mps', 'eigenvalues',
                'stability', 'period_s', 'flight_fraction', 'robot'):
        assert key in d
    assert d['ok'] and abs(d['average_speed_mps'] - speed) <= 1e-6 * speed
    r = subprocess.run([str(BIN / 'tdrslip'), 'plan', '--speed', '2', '--atlas', '/nonexistent/atlas.json'],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and '/nonexistent/atlas.json' in r.stderr
