"""tdrslip_core.planning.gait on plans of the real model: antiphase, stance = theta(t), continuity, switch."""

from __future__ import annotations

import math

import numpy as np
import pytest
from model_plans import robot_with_model_tau, stable_fixed_point

from tdrslip_core.model.stride import simulate_stride
from tdrslip_core.planning.gait import (
    HIP_JOINTS,
    TRIPOD_COLUMNS,
    GaitError,
    ModelPlan,
    TripodGait,
    plan_from_fixed_point,
    recirculation_speed_range,
)

START, RAMP = 0.4, 0.5
TWO_PI = 2.0 * math.pi


@pytest.fixture(scope='module')
def real():
    """Two plans of the real model (k ~ 5, c ~ 1, tau = 0.3): beta 80 deg and 82 deg."""
    robot = robot_with_model_tau(0.3)
    fp1, fp2 = stable_fixed_point(robot, 80.0), stable_fixed_point(robot, 82.0)
    p1, pred1 = plan_from_fixed_point(fp1, robot, plan_id=1)
    p2, _ = plan_from_fixed_point(fp2, robot, plan_id=2)
    return {'robot': robot, 'fp1': fp1, 'fp2': fp2, 'p1': p1, 'p2': p2, 'pred1': pred1}


def touchdown_time(k: int, plan: ModelPlan) -> float:
    """Touchdown (sim time) of model stride k after the ramp, derived from the documented schedule:
    stride 1 touches down at schedule time T when the ramp starts; w = t - START - RAMP / 2 + T
    after the ramp (the ramp's time warp integrates to RAMP / 2)."""
    return START + RAMP / 2 + (k - 1) * plan.period_s


def test_plan_is_the_model_stance_in_robot_units(real):
    p, fp, robot = real['p1'], real['fp1'], real['robot']
    ts = robot.time_scale
    assert p.stance_s == pytest.approx(fp.stride.stance_time * ts, rel=1e-12)
    assert p.flight_s == pytest.approx(fp.stride.flight_time * ts, rel=1e-12)
    assert p.beta == fp.beta == pytest.approx(math.radians(80.0))
    assert p.tau_per_leg == pytest.approx(robot.tau, rel=1e-12)
    assert p.t[0] == 0.0 and p.t[-1] == pytest.approx(p.stance_s, rel=1e-12)
    assert 0.3 < p.flight_fraction < 0.45  # the paper's 35-40 % flight
    pred = real['pred1']
    assert pred.as_array().shape[0] == 5
    assert pred.t[-1] == pytest.approx(p.period_s, rel=1e-12)
    # Ballistic flight, and the prediction closes the stride: the next touchdown speed is v*.
    flight = np.arange(pred.t.size) >= p.t.size
    assert np.all(pred.fz[flight] == 0.0)
    v_td = math.hypot(pred.vx[-1], pred.vz[-1]) / robot.speed_scale
    assert v_td == pytest.approx(fp.v, rel=1e-6)
    assert np.all(pred.fz[~flight][:-1] > 0.0)


def test_tripods_are_exactly_half_a_leg_cycle_apart(real):
    p = real['p1']
    g = TripodGait(p, start_s=START, ramp_s=RAMP)
    T = p.period_s
    t = np.linspace(g.ramp_end_s + T, g.ramp_end_s + 12 * T, 20001)
    qa, va, ea = g.tripod(t - T, 0)
    qb, vb, eb = g.tripod(t, 1)
    np.testing.assert_allclose(qb, qa, rtol=0, atol=1e-12)
    np.testing.assert_allclose(vb, va, rtol=0, atol=1e-10)
    np.testing.assert_array_equal(eb, ea)
    # All three legs of a tripod get one trajectory; the two tripods differ.
    c = g.command(t)
    for cols in TRIPOD_COLUMNS:
        for j in cols[1:]:
            np.testing.assert_array_equal(c.q[:, j], c.q[:, cols[0]])
    assert {HIP_JOINTS[j][:2] for j in TRIPOD_COLUMNS[0]} == {'L1', 'R2', 'L3'}
    assert np.abs(c.q[:, TRIPOD_COLUMNS[0][0]] - c.q[:, TRIPOD_COLUMNS[1][0]]).max() > 1.0


def test_stance_follows_theta_of_the_plan_and_effort_only_there(real):
    p, fp = real['p1'], real['fp1']
    g = TripodGait(p, start_s=START, ramp_s=RAMP)
    # At the plan's own samples the stance is exact: q = pi/2 - theta + 2 pi floor(k / 2).
    for k in range(4, 10):
        x = k % 2
        qk, vk, ek = g.tripod(touchdown_time(k, p) + p.t, x)
        np.testing.assert_allclose(qk, math.pi / 2 - p.theta + TWO_PI * (k // 2), rtol=0, atol=1e-9)
        np.testing.assert_allclose(vk, -p.theta_dot, rtol=0, atol=1e-6)
        assert np.all(ek[1:-1] == p.tau_per_leg)  # touchdown and liftoff instants may round either way
    # Between the samples: against an independent, 8x denser integration of the same stance.
    ref = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=1601).stance
    assert ref is not None
    ts = real['robot'].time_scale
    q4, _, _ = g.tripod(touchdown_time(4, p) + ref.t * ts, 0)
    np.testing.assert_allclose(q4, math.pi / 2 - ref.theta + TWO_PI * 2, rtol=0, atol=1e-7)
    # Effort is tau_per_leg exactly in stance and 0 in recirculation (after the ramp).
    t = np.linspace(g.ramp_end_s, g.ramp_end_s + 8 * p.period_s, 40001)
    for x in (0, 1):
        _, _, e = g.tripod(t, x)
        k_last = x + 2 * np.floor((t - touchdown_time(x, p)) / (2 * p.period_s))
        since = t - (START + RAMP / 2 + (k_last - 1) * p.period_s)
        stance = since <= p.stance_s
        np.testing.assert_array_equal(g.in_stance(t, x), stance)
        assert np.all(e[stance] == p.tau_per_leg) and np.all(e[~stance] == 0.0)


def test_each_leg_turns_once_per_leg_cycle_and_only_forward(real):
    p = real['p1']
    g = TripodGait(p, start_s=START, ramp_s=RAMP)
    t = np.linspace(g.ramp_end_s, g.ramp_end_s + 6 * p.period_s, 5001)
    for x in (0, 1):
        q0, _, _ = g.tripod(t, x)
        q1, _, _ = g.tripod(t + 2 * p.period_s, x)
        np.testing.assert_allclose(q1 - q0, TWO_PI, rtol=0, atol=1e-9)
    lo, hi = recirculation_speed_range(p)
    assert lo > 0 and hi > lo
    c = g.command(np.linspace(0.0, 3.0, 30001))
    assert c.qdot.min() >= 0.0  # standing, ramp and running: never backwards
    assert c.qdot.max() == pytest.approx(hi, rel=1e-3)


def _check_continuous(g: TripodGait, t0: float, t1: float, dt: float) -> None:
    """Finite differences on a fine grid: no jump in position or velocity, and the velocity is
    the derivative of the position."""
    t = np.arange(t0, t1, dt)
    c = g.command(t)
    dq = np.diff(c.q, axis=0)
    dv = np.diff(c.qdot, axis=0)
    vmax = np.abs(c.qdot).max()
    assert np.abs(dq).max() <= vmax * dt * 1.001 + 1e-12
    assert np.abs(dv).max() <= 3000.0 * dt  # |qddot| < 3000 rad/s^2: a jump of 0.03 rad/s would fail
    np.testing.assert_allclose(dq / dt, 0.5 * (c.qdot[1:] + c.qdot[:-1]), rtol=0, atol=0.01)


def test_positions_and_velocities_are_continuous_through_ramp_and_switch(real):
    p1, p2 = real['p1'], real['p2']
    g = TripodGait(p1, start_s=START, ramp_s=RAMP).with_plan(p2, not_before_s=1.3)
    (t_sw,) = g.switch_times
    assert t_sw >= 1.3
    _check_continuous(g, 0.0, 3.0, 1e-5)
    # Left and right limits at the ramp's ends and at the switch.
    for tc in (START, g.ramp_end_s, t_sw, t_sw + p2.flight_s):
        a, b = g.command([tc - 1e-9, tc + 1e-9]).q
        assert np.abs(b - a).max() < 1e-6
    before = g.command([START - 1e-6, START])
    assert np.all(before.q == 0.0) and np.all(before.qdot == 0.0) and np.all(before.effort == 0.0)


def test_plan_switch_happens_at_a_liftoff_of_tripod_a_and_settles_on_the_new_plan(real):
    p1, p2 = real['p1'], real['p2']
    g1 = TripodGait(p1, start_s=START, ramp_s=RAMP)
    g = g1.with_plan(p2, not_before_s=1.3)
    (t_sw,) = g.switch_times
    # A liftoff of tripod A under the old plan, the first one at or after 1.3 s:
    k = round((t_sw - p1.stance_s - START - RAMP / 2) / p1.period_s) + 1
    assert k % 2 == 0
    assert t_sw == pytest.approx(touchdown_time(k, p1) + p1.stance_s, abs=1e-12)
    assert t_sw - 2 * p1.period_s < 1.3 <= t_sw
    # Nothing changes before the switch.
    t_old = np.linspace(0.0, t_sw, 5001)
    np.testing.assert_array_equal(g.command(t_old).q, g1.command(t_old).q)
    assert g.plan_at(t_sw - 1e-9) is p1 and g.plan_at(t_sw) is p2
    # Tripod B touches down one new flight later at the new plan's touchdown angle, then A one
    # new period after B; from there everything is the new plan's gait, half a period apart.
    t_b = t_sw + p2.flight_s
    qb, _, _ = g.tripod(t_b + p2.t, 1)
    turns = TWO_PI * ((k + 1) // 2)
    np.testing.assert_allclose(qb, math.pi / 2 - p2.theta + turns, rtol=0, atol=1e-9)
    qa, _, _ = g.tripod(t_b + p2.period_s + p2.t, 0)
    np.testing.assert_allclose(qa, math.pi / 2 - p2.theta + turns + TWO_PI, rtol=0, atol=1e-9)
    t = np.linspace(t_b + p2.period_s, t_b + 10 * p2.period_s, 5001)
    np.testing.assert_allclose(g.tripod(t, 0)[0], g.tripod(t - p2.period_s, 1)[0] + TWO_PI,
                               rtol=0, atol=1e-9)
    c = g.command(np.linspace(t_sw - 0.2, t_sw + 0.5, 20001))
    assert c.qdot.min() >= 0.0


def test_commands_are_a_pure_function_of_plan_and_time(real):
    p = real['p1']
    t = np.arange(0, 1500) * 0.002
    a = TripodGait(p, start_s=START, ramp_s=RAMP).command(t)
    b = TripodGait(p, start_s=START, ramp_s=RAMP).command(t[::-1])
    np.testing.assert_array_equal(a.q, b.q[::-1])
    parts = np.concatenate([TripodGait(p, start_s=START, ramp_s=RAMP).command(c).q for c in np.split(t, 15)])
    np.testing.assert_array_equal(a.q, parts)


def test_restart_before_the_gait_moves_and_bad_input(real):
    p1, p2 = real['p1'], real['p2']
    g = TripodGait(p1, start_s=START, ramp_s=RAMP).with_plan(p2, not_before_s=START)
    assert g.plans == (p2,) and g.switch_times == ()
    with pytest.raises(GaitError, match='ramp_s'):
        TripodGait(p1, start_s=0.0, ramp_s=0.0)
    with pytest.raises(GaitError, match='start_s'):
        TripodGait(p1, start_s=math.nan, ramp_s=1.0)
    good = {'plan_id': 1, 't': p1.t, 'theta': p1.theta, 'theta_dot': p1.theta_dot, 'phi': p1.phi,
            'phi_dot': p1.phi_dot, 'stance_s': p1.stance_s, 'flight_s': p1.flight_s, 'beta': p1.beta,
            'tau_per_leg': p1.tau_per_leg}
    for change, name in (({'flight_s': 0.0}, 'flight_s'), ({'theta': p1.theta[:-1]}, 'theta'),
                         ({'t': p1.t[::-1]}, 't must start'), ({'stance_s': 1.0}, 'stance_s'),
                         ({'beta': 0.1}, 'beta'), ({'phi_dot': p1.phi_dot * np.nan}, 'phi_dot'),
                         ({'plan_id': 1.5}, 'plan_id')):
        with pytest.raises(GaitError, match=name):
            ModelPlan(**{**good, **change})
