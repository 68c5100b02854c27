"""One stride: energy budget, R-SLIP conservation, compiled vs scipy reference, convergence,
named failures where the physics puts them, the sampled stance, and time reversal."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from tdrslip_core.maps.return_map import evaluate_map
from tdrslip_core.model import dynamics as dyn
from tdrslip_core.model import kernel as K  # row columns of the batched map's raw rows
from tdrslip_core.model.failures import Failure
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import (
    DEFAULT_ATOL,
    DEFAULT_RTOL,
    StrideResult,
    simulate_stride,
)

REASON_NAMES = {f.reason for f in Failure}
CODE = {f.reason: int(f) for f in Failure}

R_SLIP = ModelParams(k=5.0, c=0.0, tau=0.0)
TDR = ModelParams(k=5.0, c=1.0, tau=0.3)
REF = {'method': 'reference', 'rtol': 1e-11, 'atol': 1e-13}


def _random_model(rng: np.random.Generator) -> ModelParams:
    return ModelParams(k=float(rng.uniform(3, 30)), c=float(rng.uniform(0, 1.5)),
                       tau=float(rng.uniform(0, 0.8)))


@cache
def ok_strides(n: int = 300, seed: int = 11) -> list[tuple[ModelParams, float, float, float]]:
    """Random touchdown states (model, beta, v, alpha) whose stride succeeds (compiled)."""
    rng = np.random.default_rng(seed)
    out: list[tuple[ModelParams, float, float, float]] = []
    while len(out) < n:
        p = _random_model(rng)
        b = math.radians(rng.uniform(65, 100))
        v = float(rng.uniform(0.8, 3.5))
        a = math.radians(rng.uniform(2, 40))
        if simulate_stride(p, b, v, a, samples=0).ok:
            out.append((p, b, v, a))
    return out


def _balance_error(r: StrideResult) -> tuple[float, float]:
    """|(E_LO - E_TD) - (W_tau - D_c)| relative to E_TD and to |W| + |D|."""
    bal = abs((r.energy_liftoff - r.energy_touchdown) - (r.work_tau - r.dissipated))
    return bal / abs(r.energy_touchdown), bal / max(abs(r.work_tau) + abs(r.dissipated), 1e-300)


# ---------------------------------------------------------------------------------------------
# Energy
# ---------------------------------------------------------------------------------------------

def test_energy_balance_compiled() -> None:
    worst_e = worst_wd = 0.0
    for p, b, v, a in ok_strides():
        r = simulate_stride(p, b, v, a, samples=0)
        e, wd = _balance_error(r)
        worst_e, worst_wd = max(worst_e, e), max(worst_wd, wd)
        # The touchdown energy is kinetic + gravity with the spring at rest.
        assert r.energy_touchdown == pytest.approx(0.5 * v * v + dyn.touchdown_height(b, p.l, p.r, p.phi0),
                                                   rel=1e-14)
        # Constant torque: W = integral Q_theta theta_dot dt = tau (beta - theta_LO), exactly.
        assert abs(r.work_tau - p.tau * (b - r.liftoff.theta)) < 1e-10 * max(1.0, abs(r.work_tau))
        # The damper only dissipates; the reset drops the spring energy left at liftoff.
        assert r.dissipated >= 0.0
        assert r.dropped_at_reset == pytest.approx(0.5 * p.k * (r.liftoff.phi - p.phi0) ** 2,
                                                   rel=1e-12, abs=1e-300)
    assert worst_e < 1e-8
    assert worst_wd < 1e-8


def test_energy_balance_reference() -> None:
    worst = 0.0
    for p, b, v, a in ok_strides()[:25]:
        r = simulate_stride(p, b, v, a, samples=0, **REF)  # type: ignore[arg-type]
        assert r.ok, r.reason
        e, wd = _balance_error(r)
        worst = max(worst, e, wd)
    assert worst < 1e-8


def test_forward_running_with_positive_torque_gains_energy_from_it() -> None:
    """tau > 0 does positive work on forward running (theta decreasing through stance)."""
    for p, b, v, a in ok_strides()[:60]:
        r = simulate_stride(p, b, v, a, samples=0)
        if p.tau > 0.05 and not r.reverse_rotation:
            assert r.liftoff.theta < b
            assert r.work_tau > 0.0


def test_r_slip_conserves_touchdown_speed_over_many_strides() -> None:
    b, v0, a = math.radians(80.0), 1.67, math.radians(12.0)
    worst = 0.0
    alphas = []
    for method in ('compiled', 'reference'):
        v, al = v0, a
        for _ in range(12):
            r = simulate_stride(R_SLIP, b, v, al, samples=0, **({} if method == 'compiled' else REF))
            assert r.ok, (method, r.reason)
            assert r.dissipated == 0.0 and r.work_tau == 0.0
            # Spring at rest at R-SLIP liftoff (Fy = 0 needs phi = phi0): nothing dropped.
            assert r.dropped_at_reset < 1e-20
            worst = max(worst, abs(r.next_v - v0))
            v, al = r.next_v, r.next_alpha
            alphas.append(al)
    assert worst < 1e-9
    # The angle does move (this is not a fixed point), so the check is not vacuous.
    assert max(alphas) - min(alphas) > 1e-3


# ---------------------------------------------------------------------------------------------
# Integrators
# ---------------------------------------------------------------------------------------------

def test_compiled_agrees_with_scipy_reference() -> None:
    worst = 0.0
    for p, b, v, a in ok_strides()[:30]:
        c = simulate_stride(p, b, v, a, samples=0)
        r = simulate_stride(p, b, v, a, samples=0, **REF)  # type: ignore[arg-type]
        assert r.ok, r.reason
        worst = max(worst, abs(c.next_v - r.next_v), abs(c.next_alpha - r.next_alpha))
        assert abs(c.stance_time - r.stance_time) < 1e-8
        assert abs(c.flight_time - r.flight_time) < 1e-8
        assert abs(c.work_tau - r.work_tau) < 1e-8 and abs(c.dissipated - r.dissipated) < 1e-8
        assert c.reverse_rotation == r.reverse_rotation
    assert worst < 1e-8


def test_result_converges_when_tolerance_is_reduced() -> None:
    """The kernel is adaptive: 'halving the step' is halving (and dividing by 10) the tolerances."""
    worst_10 = worst_half = 0.0
    for p, b, v, a in ok_strides()[:100]:
        r0 = simulate_stride(p, b, v, a, samples=0)
        r1 = simulate_stride(p, b, v, a, samples=0, rtol=DEFAULT_RTOL / 10, atol=DEFAULT_ATOL / 10)
        r2 = simulate_stride(p, b, v, a, samples=0, rtol=DEFAULT_RTOL / 2, atol=DEFAULT_ATOL / 2)
        for r in (r1, r2):
            assert r.ok
        d10 = max(abs(r0.next_v - r1.next_v), abs(r0.next_alpha - r1.next_alpha),
                  abs(r0.stance_time - r1.stance_time), abs(r0.liftoff.theta - r1.liftoff.theta))
        dh = max(abs(r0.next_v - r2.next_v), abs(r0.next_alpha - r2.next_alpha))
        worst_10, worst_half = max(worst_10, d10), max(worst_half, dh)
    assert worst_10 < 1e-8
    assert worst_half < 1e-8


def test_batched_map_equals_single_strides() -> None:
    states = ok_strides()[:40]
    params = [s[0] for s in states]
    b = np.array([s[1] for s in states])
    v = np.array([s[2] for s in states])
    a = np.array([s[3] for s in states])
    m = evaluate_map(params, b, v, a)
    assert m.ok.all()
    for i, (p, bi, vi, ai) in enumerate(states):
        r = simulate_stride(p, bi, vi, ai, samples=0)
        assert m.v[i] == r.next_v and m.alpha[i] == r.next_alpha
    with pytest.raises(ValueError, match='params'):
        evaluate_map(params[:3], b, v, a)


def test_bad_arguments_are_rejected_by_name() -> None:
    b, v, a = math.radians(80), 1.5, math.radians(10)
    with pytest.raises(ValueError, match=r'^beta'):
        simulate_stride(TDR, math.nan, v, a)
    with pytest.raises(ValueError, match=r'^beta'):
        simulate_stride(TDR, 4.0, v, a)
    with pytest.raises(ValueError, match=r'^v '):
        simulate_stride(TDR, b, -1.0, a)
    with pytest.raises(ValueError, match=r'^alpha'):
        simulate_stride(TDR, b, v, math.inf)
    with pytest.raises(ValueError, match=r'^samples'):
        simulate_stride(TDR, b, v, a, samples=1)
    with pytest.raises(ValueError, match=r'^method'):
        simulate_stride(TDR, b, v, a, method='euler')  # type: ignore[arg-type]


# ---------------------------------------------------------------------------------------------
# Named failures, where the physics says
# ---------------------------------------------------------------------------------------------

SCAN_MODELS = [
    TDR,
    R_SLIP,
    ModelParams(k=1.0, c=0.1, tau=0.0),
    ModelParams(k=40.0, c=0.5, tau=1.0),
    # A small rim and a long upper segment: a low leg can be driven into the ground by the mass.
    ModelParams.from_geometry(r_over_l0=0.05, phi0=math.radians(30.0), k=2.0, c=0.0, tau=0.0),
]


@cache
def scan() -> list[tuple[ModelParams, np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """Random touchdown states over the whole plausible range, through the batched map."""
    rng = np.random.default_rng(4)
    out = []
    for p in SCAN_MODELS:
        n = 6000
        low_leg = p.r < 0.1
        b = rng.uniform(0.05, 1.0, n) if low_leg else rng.uniform(0.5, 2.6, n)
        v = rng.uniform(0.05, 6.0 if low_leg else 4.0, n)
        a = rng.uniform(0.01, 1.55, n)
        m = evaluate_map(p, b, v, a)
        out.append((p, b, v, a, m.rows))
    return out


def _touchdown_force(p: ModelParams, b: float, v: float, a: float) -> float:
    _thd, phd = dyn.joint_rates(b, p.phi0, v * math.cos(a), -v * math.sin(a), p.l, p.r)
    return dyn.ground_force(b, p.phi0, phd, p.l, p.r, p.phi0, p.k, p.c, p.q_theta)[1]


def _pulls_right_after_touchdown(p: ModelParams, b: float, v: float, a: float) -> bool:
    """Fy(0) = 0 (R-SLIP lands with Q = 0) and Fy decreasing: the leg would pull at once."""
    if _touchdown_force(p, b, v, a) > 1e-12:
        return False
    thd, phd = dyn.joint_rates(b, p.phi0, v * math.cos(a), -v * math.sin(a), p.l, p.r)
    h = 1e-7
    fy_h = dyn.ground_force(b + h * thd, p.phi0 + h * phd, phd, p.l, p.r, p.phi0, p.k, p.c,
                            p.q_theta)[1]
    return fy_h / h < -1e-3


def test_every_failure_is_named_and_where_the_physics_puts_it() -> None:
    seen: set[str] = set()
    n_pull = n_rim = n_all = 0
    for p, b, v, a, rows in scan():
        y_td_all = p.r + p.r * np.sin(p.phi0 - b) + p.l * np.sin(b)
        n_all += b.size
        for i in range(b.size):
            row = rows[i]
            name = Failure(int(row[K.O_STATUS])).reason
            assert name in REASON_NAMES
            seen.add(name)
            if name != 'ok':
                # No fake next state on failure.
                assert math.isnan(row[K.O_V]) and math.isnan(row[K.O_ALPHA]), name
                assert math.isnan(row[K.O_T_FLIGHT])
            th, ph, xd, yd, y = row[K.O_TH], row[K.O_PH], row[K.O_XD], row[K.O_YD], row[K.O_Y]
            if _touchdown_force(p, b[i], v[i], a[i]) <= 1e-12 and row[K.O_T_STANCE] < 0.05:
                # Fy(0) = 0 exactly (R-SLIP lands with Q = 0) and a stance that ends inside the
                # kernel's first step: misnamed or a liftoff at Fy != 0 (xfail test below).
                n_pull += 1
                continue
            if name in ('ok', 'backward_liftoff', 'apex_below_touchdown') and math.cos(ph - th) <= 0.0:
                n_rim += 1
                continue  # rim through the ground in the liftoff step (xfail test below)
            y_td = y_td_all[i]
            if name in ('ok', 'backward_liftoff', 'apex_below_touchdown'):
                # These end at a liftoff: the vertical ground force is zero there.
                fy = dyn.ground_force(th, ph, row[K.O_PHD], p.l, p.r, p.phi0, p.k, p.c, p.q_theta)[1]
                assert abs(fy) < 1e-9, (name, fy)
            apex = y + max(yd, 0.0) ** 2 / 2.0
            if name == 'ok':
                assert xd > 0.0 and apex > y_td
                # The next touchdown is the ballistic flight, eq. (9), to y_TD, descending.
                tf = row[K.O_T_FLIGHT]
                assert tf > 0 and abs(y + yd * tf - 0.5 * tf * tf - y_td) < 1e-12
                assert yd - tf < 0.0
                assert abs(row[K.O_V] - math.hypot(xd, yd - tf)) < 1e-12
                assert 0.0 < row[K.O_ALPHA] < math.pi / 2
            elif name == 'backward_liftoff':
                assert xd <= 0.0  # eq. (11)
            elif name == 'apex_below_touchdown':
                assert xd > 0.0 and apex <= y_td + 1e-12  # eq. (12)
            elif name == 'negative_force_at_touchdown':
                assert _touchdown_force(p, b[i], v[i], a[i]) <= 1e-12
            elif name == 'rim_through_ground':
                assert math.cos(p.phi0 - b[i]) <= 0.0 or math.cos(ph - th) <= 0.0
            elif name == 'mass_through_ground':
                assert y <= 0.0
            elif name == 'singular_leg':
                assert abs(math.sin(ph) + math.cos(th)) < K.SINGULAR_TOL
            elif name == 'stance_too_long':
                assert row[K.O_T_STANCE] > 5.0
    expected = {'ok', 'negative_force_at_touchdown', 'rim_through_ground', 'mass_through_ground',
                'backward_liftoff', 'apex_below_touchdown', 'singular_leg'}
    assert expected <= seen, expected - seen
    # Most of the scan is checked in full (the known-bug classes excluded above are the rest).
    assert n_all - n_pull - n_rim > 0.7 * n_all


def test_negative_touchdown_force_is_always_caught() -> None:
    """Conversely: a touchdown where the leg would have to pull (Fy < 0) always fails so."""
    n_neg = 0
    for p, b, v, a, rows in scan():
        for i in range(b.size):
            if math.cos(p.phi0 - b[i]) <= 0.0:
                continue
            if _touchdown_force(p, b[i], v[i], a[i]) < -1e-9:
                n_neg += 1
                assert int(rows[i, K.O_STATUS]) == CODE['negative_force_at_touchdown']
    assert n_neg > 100


def test_slow_steep_touchdown_on_a_damped_leg_never_makes_a_stride() -> None:
    """Falling slowly and steeply on a damped leg: without torque the leg throws the mass
    backward (eq. (11)); with torque it cannot lift it back to the touchdown height (eq. (12))."""
    reasons: dict[float, set[str]] = {0.0: set(), 0.3: set()}
    for tau in reasons:
        p = ModelParams(k=5.0, c=1.0, tau=tau)
        for bd in (70.0, 80.0, 90.0):
            for v in (0.1, 0.2, 0.3):
                for ad in (60.0, 75.0, 89.0):
                    r = simulate_stride(p, math.radians(bd), v, math.radians(ad), samples=0)
                    assert not r.ok
                    assert math.isnan(r.next_v) and math.isnan(r.next_alpha)
                    reasons[tau].add(r.reason)
                    if r.reason == 'backward_liftoff':
                        assert r.liftoff.xdot <= 0.0
                    if r.reason == 'apex_below_touchdown':
                        apex = r.liftoff.y + max(r.liftoff.ydot, 0.0) ** 2 / 2
                        assert apex <= dyn.touchdown_height(math.radians(bd), p.l, p.r, p.phi0)
    assert 'backward_liftoff' in reasons[0.0]
    assert 'apex_below_touchdown' in reasons[0.3]
    assert reasons[0.0] | reasons[0.3] <= {'backward_liftoff', 'apex_below_touchdown', 'stance_too_long',
                                           'singular_leg', 'negative_force_at_touchdown',
                                           'rim_through_ground'}


def test_stance_bound_and_bad_touchdown_are_named() -> None:
    b, v, a = math.radians(80.0), 1.4522, math.radians(10.26)
    full = simulate_stride(TDR, b, v, a, samples=0)
    assert full.ok
    for method in ('compiled', 'reference'):
        r = simulate_stride(TDR, b, v, a, samples=0, t_max=0.5 * full.stance_time,
                            method=method)  # type: ignore[arg-type]
        assert r.reason == 'stance_too_long'
        assert not r.ok and math.isnan(r.next_v)
    # The batched map does no argument checks: a non-finite or negative speed is a named failure.
    m = evaluate_map(TDR, b, np.array([math.nan, -1.0, v]), a)
    assert m.ok.tolist() == [False, False, True]
    assert [Failure(int(c)).reason for c in m.rows[:2, K.O_STATUS]] == ['bad_touchdown'] * 2
    assert np.isnan(m.v[:2]).all() and np.isnan(m.alpha[:2]).all()


def test_reference_agrees_on_failure_reasons() -> None:
    """Both integrators name the same failure (reasons the reference implements)."""
    rng = np.random.default_rng(9)
    shared = {'ok', 'negative_force_at_touchdown', 'rim_through_ground', 'backward_liftoff',
              'apex_below_touchdown'}
    checked = 0
    for p in (TDR, ModelParams(k=1.0, c=0.1, tau=0.0)):
        n = 120
        b = rng.uniform(0.5, 2.6, n)
        v = rng.uniform(0.05, 4.0, n)
        a = rng.uniform(0.01, 1.55, n)
        rows = evaluate_map(p, b, v, a).rows
        for i in range(n):
            name = Failure(int(rows[i, K.O_STATUS])).reason
            if name not in shared:
                continue  # the reference has no singular-leg guard or step bound
            if name in ('ok', 'backward_liftoff', 'apex_below_touchdown') and \
                    math.cos(rows[i, K.O_PH] - rows[i, K.O_TH]) <= 0.0:
                continue  # the rim went through the ground in the liftoff step: see the xfail below
            r = simulate_stride(p, float(b[i]), float(v[i]), float(a[i]), samples=0, **REF)  # type: ignore[arg-type]
            assert r.reason == name, (p, b[i], v[i], a[i])
            checked += 1
    assert checked > 80


def test_zero_force_touchdown_is_handled() -> None:
    """R-SLIP lands with the spring at rest, so Fy(0) = 0. If the spring starts to extend, Fy < 0
    right after touchdown: negative force at touchdown. Otherwise the stance ends where Fy
    returns to zero, however short it is."""
    pulls: list[tuple[float, float, float, str]] = []
    bad_liftoff: list[tuple[float, float, float, float]] = []
    for p, b, v, a, rows in scan():
        if not p.is_conservative:
            continue
        for i in range(b.size):
            row = rows[i]
            name = Failure(int(row[K.O_STATUS])).reason
            if _pulls_right_after_touchdown(p, b[i], v[i], a[i]):
                if name != 'negative_force_at_touchdown':
                    pulls.append((b[i], v[i], a[i], name))
            elif name in ('ok', 'backward_liftoff', 'apex_below_touchdown'):
                fy = dyn.ground_force(row[K.O_TH], row[K.O_PH], row[K.O_PHD], p.l, p.r, p.phi0,
                                      p.k, p.c, p.q_theta)[1]
                if abs(fy) >= 1e-9:
                    bad_liftoff.append((b[i], v[i], a[i], fy))
    assert not pulls, f'{len(pulls)} pulling touchdowns misnamed, e.g. {pulls[:2]}'
    assert not bad_liftoff, f'{len(bad_liftoff)} liftoffs with Fy != 0, e.g. {bad_liftoff[:2]}'


def test_no_liftoff_with_the_rim_through_the_ground() -> None:
    bad = []
    for p, b, v, a, rows in scan():
        st = rows[:, K.O_STATUS].astype(int)
        lifted = np.isin(st, [0, 5, 6])
        cu = np.cos(rows[:, K.O_PH] - rows[:, K.O_TH])
        for i in np.flatnonzero(lifted & (cu <= 0.0)):
            bad.append((p.k, p.c, p.tau, b[i], v[i], a[i], Failure(st[i]).reason))
    assert not bad, f'{len(bad)} liftoffs with the rim through the ground, e.g. {bad[:2]}'


# ---------------------------------------------------------------------------------------------
# The sampled stance
# ---------------------------------------------------------------------------------------------

def _sampled_cases() -> list[tuple[ModelParams, float, float, float]]:
    return [(TDR, math.radians(80.0), 1.4522, math.radians(10.26)),
            (R_SLIP, math.radians(80.0), 1.67, math.radians(13.94)),
            *ok_strides()[:8]]


@pytest.mark.parametrize('method', ['compiled', 'reference'])
def test_sampled_stance(method: str) -> None:
    n = 401
    worst_fy_end = 0.0
    for p, b, v, a in _sampled_cases():
        kw = {} if method == 'compiled' else REF
        r = simulate_stride(p, b, v, a, samples=n, **kw)  # type: ignore[arg-type]
        assert r.ok
        s = r.stance
        assert s is not None
        arrays = s.as_dict()
        assert {len(x) for x in arrays.values()} == {n}
        assert s.t[0] == 0.0
        assert abs(s.t[-1] - r.stance_time) < 1e-9
        assert np.allclose(s.t, np.linspace(0.0, s.t[-1], n), rtol=0, atol=1e-9)
        # First sample: the touchdown state.
        assert s.theta[0] == pytest.approx(b, abs=1e-12) and s.phi[0] == pytest.approx(p.phi0, abs=1e-12)
        assert s.xdot[0] == pytest.approx(v * math.cos(a), abs=1e-12)
        assert s.ydot[0] == pytest.approx(-v * math.sin(a), abs=1e-12)
        assert s.x[0] == pytest.approx(r.x_touchdown, abs=1e-12)
        assert s.y[0] == pytest.approx(dyn.touchdown_height(b, p.l, p.r, p.phi0), abs=1e-12)
        # Last sample: the liftoff state.
        lo = r.liftoff
        for name in ('theta', 'phi', 'theta_dot', 'phi_dot', 'x', 'y', 'xdot', 'ydot'):
            assert abs(getattr(s, name)[-1] - getattr(lo, name)) < 1e-9, name
        worst_fy_end = max(worst_fy_end, abs(s.fy[-1]))
        # The ground only pushes.
        assert s.fy.min() > -1e-12
        assert s.fy[1:-1].min() > 0.0
        # Fx, Fy are the ground force m (a + g e_y): compare with the derivative of the sampled
        # velocity (central differences, interior).
        dt = s.t[1] - s.t[0]
        ax = (s.xdot[2:] - s.xdot[:-2]) / (2 * dt)
        ay = (s.ydot[2:] - s.ydot[:-2]) / (2 * dt)
        scale = max(1.0, float(np.abs(s.fy).max()))
        assert np.abs(ax - s.fx[1:-1]).max() < 1e-3 * scale
        assert np.abs(ay + 1.0 - s.fy[1:-1]).max() < 1e-3 * scale
        # Reverse rotation: does theta_dot change sign in the stance?
        assert r.reverse_rotation == bool(s.theta_dot.min() < 0.0 < s.theta_dot.max())
    assert worst_fy_end < 1e-9


def test_compiled_samples_match_reference_dense_output() -> None:
    worst = 0.0
    for p, b, v, a in _sampled_cases()[:6]:
        c = simulate_stride(p, b, v, a, samples=201)
        r = simulate_stride(p, b, v, a, samples=201, **REF)  # type: ignore[arg-type]
        assert c.stance is not None and r.stance is not None
        for name in ('theta', 'phi', 'theta_dot', 'phi_dot', 'fx', 'fy'):
            worst = max(worst, float(np.abs(getattr(c.stance, name) - getattr(r.stance, name)).max()))
    assert worst < 1e-7


def test_no_samples_means_no_stance() -> None:
    r = simulate_stride(TDR, math.radians(80.0), 1.4522, math.radians(10.26), samples=0)
    assert r.stance is None and r.ok


def test_many_samples_cover_the_whole_stance() -> None:
    r = simulate_stride(TDR, math.radians(80.0), 1.4522, math.radians(10.26), samples=30001)
    assert r.ok and r.stance is not None
    assert r.stance.t.size == 30001
    assert abs(r.stance.t[-1] - r.stance_time) < 1e-9


def test_peak_friction_is_the_stance_maximum() -> None:
    worst = 0.0
    for p, b, v, a in _sampled_cases():
        r = simulate_stride(p, b, v, a, samples=20001)
        s = r.stance
        assert s is not None
        keep = s.fy >= K.FRICTION_MIN_FY
        dense = float(np.max(np.abs(s.fx[keep]) / s.fy[keep]))
        # The dense samples are a lower bound of the true maximum and close to it.
        worst = max(worst, abs(r.peak_friction - dense) / dense)
        assert r.peak_friction >= dense * (1 - 1e-9)
    assert worst < 1e-2


# ---------------------------------------------------------------------------------------------
# Time reversal (R-SLIP)
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize('method', ['compiled', 'reference'])
def test_r_slip_stance_is_time_reversible(method: str) -> None:
    """R-SLIP is conservative, and its liftoff (Fy = 0) has the spring at rest, like a touchdown.
    Starting a stance at the liftoff pose with the velocity reversed retraces the stance and
    'lifts off' at the original touchdown pose with the original velocity reversed (which runs
    backward, so the stride is named backward_liftoff)."""
    kw = {} if method == 'compiled' else REF
    rng = np.random.default_rng(21)
    checked = 0
    while checked < 8:
        b = math.radians(rng.uniform(70, 100))
        v = float(rng.uniform(1.0, 3.0))
        a = math.radians(rng.uniform(5, 35))
        fwd = simulate_stride(R_SLIP, b, v, a, samples=0, **kw)  # type: ignore[arg-type]
        if not fwd.ok:
            continue
        lo = fwd.liftoff
        assert abs(lo.phi - R_SLIP.phi0) < 1e-12
        v_back = math.hypot(lo.xdot, lo.ydot)
        a_back = math.atan2(lo.ydot, -lo.xdot)  # velocity (-xdot, -ydot) = v (cos a, -sin a)
        back = simulate_stride(R_SLIP, lo.theta, v_back, a_back, samples=0, **kw)  # type: ignore[arg-type]
        assert back.reason == 'backward_liftoff'
        assert abs(back.stance_time - fwd.stance_time) < 1e-9
        assert abs(back.liftoff.theta - b) < 1e-9
        assert abs(back.liftoff.phi - R_SLIP.phi0) < 1e-9
        assert abs(back.liftoff.xdot + v * math.cos(a)) < 1e-9
        assert abs(back.liftoff.ydot - v * math.sin(a)) < 1e-9
        checked += 1
