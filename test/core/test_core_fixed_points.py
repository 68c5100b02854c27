"""Fixed points of the return map P(v, alpha | beta) and their stability, eq. (13).

Every fixed point the search returns is re-checked independently: the residual with the
compiled kernel, P(x*) = x* with scipy's DOP853 at rtol 1e-11, the eigenvalues against a
Jacobian built from reference strides, and the eigenvalues' prediction against 20 strides of
direct simulation from a 1 % perturbation.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from tdrslip_core.maps.return_map import (
    ASYMPTOTICALLY_STABLE,
    MARGINALLY_STABLE,
    STABILITY_TOL,
    UNSTABLE,
    FixedPoint,
    SearchGrid,
    classify,
    find_fixed_points,
    map_jacobian,
)
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import simulate_stride

STABLE = ModelParams(k=5.0, c=1.0, tau=0.3)
UNSTABLE_MODEL = ModelParams(k=5.0, c=0.25, tau=0.3)
R_SLIP = ModelParams(k=5.0, c=0.0, tau=0.0)
REF = {'method': 'reference', 'rtol': 1e-11, 'atol': 1e-13}
B80, B825, B85 = math.radians(80.0), math.radians(82.5), math.radians(85.0)


@cache
def searched() -> dict[str, list[FixedPoint]]:
    calls: list[tuple[int, int]] = []
    out = {
        'stable': find_fixed_points(STABLE, [B80, B825], progress=lambda i, n: calls.append((i, n))),
        'unstable': find_fixed_points(UNSTABLE_MODEL, [B85]),
        'rslip': find_fixed_points(R_SLIP, [B80], v_values=[1.67]),
    }
    assert calls == [(1, 2), (2, 2)]
    return out


def _all() -> list[FixedPoint]:
    return [fp for fps in searched().values() for fp in fps]


def _near(fps: list[FixedPoint], beta: float, v: float, alpha_deg: float) -> FixedPoint:
    """The fixed point the notes lead us to expect near (v, alpha) at beta (a seed, not a result)."""
    cands = [fp for fp in fps if fp.beta == beta and abs(fp.v - v) < 0.05
             and abs(math.degrees(fp.alpha) - alpha_deg) < 0.5]
    assert len(cands) == 1, [(fp.v, math.degrees(fp.alpha)) for fp in fps]
    return cands[0]


def stable_point() -> FixedPoint:
    return _near(searched()['stable'], B80, 1.452, 10.26)


def unstable_point() -> FixedPoint:
    return _near(searched()['unstable'], B85, 1.622, 18.06)


def rslip_point() -> FixedPoint:
    return _near(searched()['rslip'], B80, 1.67, 13.94)


def test_search_finds_the_expected_classes() -> None:
    s = stable_point()
    assert s.stability == ASYMPTOTICALLY_STABLE
    assert max(abs(e) for e in s.eigenvalues) < 1.0
    at825 = [fp for fp in searched()['stable'] if fp.beta == B825]
    assert any(fp.stability == ASYMPTOTICALLY_STABLE for fp in at825)
    u = unstable_point()
    assert u.stability == UNSTABLE
    assert max(abs(e) for e in u.eigenvalues) > 1.0
    # Sorted by beta, then v; eigenvalues by decreasing magnitude; margin = 1 - max|lambda|.
    fps = searched()['stable']
    assert [(fp.beta, fp.v) for fp in fps] == sorted((fp.beta, fp.v) for fp in fps)
    for fp in _all():
        assert abs(fp.eigenvalues[0]) >= abs(fp.eigenvalues[1])
        assert fp.stability_margin == pytest.approx(1.0 - abs(fp.eigenvalues[0]), abs=1e-15)
        assert fp.stride.ok
        assert 0.0 < fp.duty_factor < 1.0
        assert fp.period == pytest.approx(fp.stride.stance_time + fp.stride.flight_time)


def test_residual_below_tolerance_recomputed() -> None:
    worst = 0.0
    for fp in _all():
        r = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=0)
        assert r.ok
        res = max(abs(r.next_v - fp.v), abs(r.next_alpha - fp.alpha))
        assert res == pytest.approx(fp.residual, abs=1e-15)
        worst = max(worst, res)
    assert worst < 1e-9


def test_fixed_points_hold_with_the_reference_integrator() -> None:
    worst = 0.0
    for fp in _all():
        r = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=0, **REF)  # type: ignore[arg-type]
        assert r.ok, r.reason
        worst = max(worst, abs(r.next_v - fp.v), abs(r.next_alpha - fp.alpha))
    assert worst < 1e-7


def test_eigenvalues_match_a_reference_jacobian() -> None:
    """Central differences (h = 1e-4 relative) of reference strides: an independent Jacobian."""
    for fp in (stable_point(), unstable_point(), rslip_point()):
        hv, ha = 1e-4 * fp.v, 1e-4 * fp.alpha

        def p(v: float, a: float, fp: FixedPoint = fp) -> np.ndarray:
            r = simulate_stride(fp.params, fp.beta, v, a, samples=0, **REF)  # type: ignore[arg-type]
            assert r.ok
            return np.array([r.next_v, r.next_alpha])

        jac = np.column_stack([(p(fp.v + hv, fp.alpha) - p(fp.v - hv, fp.alpha)) / (2 * hv),
                               (p(fp.v, fp.alpha + ha) - p(fp.v, fp.alpha - ha)) / (2 * ha)])
        ev = sorted(np.linalg.eigvals(jac), key=lambda e: -abs(e))
        for got, want in zip(fp.eigenvalues, ev, strict=True):
            assert abs(got - want) < 1e-5, (fp.beta, fp.eigenvalues, ev)


def _orbit(fp: FixedPoint, n: int = 20) -> tuple[np.ndarray, np.ndarray]:
    """Distances |x_k - x*| of 20 strides of direct simulation from a 1 % perturbation, and
    |J^k dx0| of the linearisation."""
    xs = np.array([fp.v, fp.alpha])
    dx0 = 0.01 * xs
    jac = map_jacobian(fp.params, fp.beta, fp.v, fp.alpha)
    x = xs + dx0
    lin = dx0.copy()
    sim, pred = [], []
    for _ in range(n):
        r = simulate_stride(fp.params, fp.beta, float(x[0]), float(x[1]), samples=0)
        assert r.ok, r.reason
        x = np.array([r.next_v, r.next_alpha])
        lin = jac @ lin
        sim.append(float(np.linalg.norm(x - xs)))
        pred.append(float(np.linalg.norm(lin)))
    return np.array(sim), np.array(pred)


def test_stable_fixed_point_attracts_as_the_eigenvalues_say() -> None:
    fp = stable_point()
    lam = abs(fp.eigenvalues[0])
    d0 = 0.01 * math.hypot(fp.v, fp.alpha)
    sim, pred = _orbit(fp)
    assert sim[-1] < 0.2 * d0
    assert np.all(np.diff(sim) < 0.0)
    # The linearised map predicts every stride to a few per cent (1 % is not infinitesimal).
    assert np.max(np.abs(sim - pred) / pred) < 0.05
    # After the fast mode (|lambda_2| ~ 0.2) has died out the distance shrinks by |lambda_1|.
    rate = (sim[19] / sim[9]) ** (1 / 10)
    assert abs(rate - lam) < 0.01


def test_unstable_fixed_point_repels_as_the_eigenvalues_say() -> None:
    fp = unstable_point()
    lam = abs(fp.eigenvalues[0])
    d0 = 0.01 * math.hypot(fp.v, fp.alpha)
    sim, pred = _orbit(fp)
    assert sim[-1] > 5.0 * d0
    assert np.all(np.diff(sim[3:]) > 0.0)
    # Linear while small; the growth leaves the linear regime at the end.
    assert np.max(np.abs(sim[:10] - pred[:10]) / pred[:10]) < 0.05
    assert np.max(np.abs(sim - pred) / pred) < 0.25
    rate = (sim[12] / sim[4]) ** (1 / 8)
    assert abs(rate - lam) < 0.03


def test_forward_difference_jacobian_of_the_paper() -> None:
    """The paper's 1 % forward difference agrees with central differences to ~1e-2 where the
    map is mildly curved, and converges to them like O(h) everywhere."""
    for fp in (stable_point(), unstable_point(), rslip_point()):
        fwd = sorted(np.linalg.eigvals(map_jacobian(fp.params, fp.beta, fp.v, fp.alpha,
                                                    method='forward')), key=lambda e: -abs(e))
        for got, want in zip(fwd, fp.eigenvalues, strict=True):
            assert abs(got - want) < 1e-2, (fp.beta, fwd, fp.eigenvalues)
    # beta = 82.5 deg: the speed map bends strongly; the 1 % forward step is off by ~5e-2.
    fp = _near(searched()['stable'], B825, 1.26, 15.27)
    errs = []
    for h in (1e-2, 1e-3, 1e-4):
        ev = sorted(np.linalg.eigvals(map_jacobian(fp.params, fp.beta, fp.v, fp.alpha,
                                                   method='forward', rel_step=h)), key=lambda e: -abs(e))
        errs.append(abs(ev[0] - fp.eigenvalues[0]))
    assert errs[2] < 2e-3
    assert 5.0 < errs[0] / errs[1] < 20.0 and 5.0 < errs[1] / errs[2] < 20.0
    # The search can classify with the forward Jacobian too.
    fwd_fps = find_fixed_points(STABLE, [B80], jacobian='forward')
    assert any(f.stability == ASYMPTOTICALLY_STABLE and abs(f.v - stable_point().v) < 1e-9
               for f in fwd_fps)


def test_r_slip_energy_eigenvalue_is_one_and_the_branch_marginally_stable() -> None:
    fp = rslip_point()
    mags = sorted(abs(e) for e in fp.eigenvalues)
    assert abs(mags[1] - 1.0) < 1e-6
    assert mags[0] < 1.0 - 1e-3
    assert fp.stability == MARGINALLY_STABLE
    assert fp.v == 1.67  # the speed is given: v' = v by energy
    # Every R-SLIP fixed point has the energy eigenvalue; the others are unstable.
    for other in searched()['rslip']:
        assert min(abs(abs(e) - 1.0) for e in other.eigenvalues) < 1e-6
        if other is not fp:
            assert other.stability in (MARGINALLY_STABLE, UNSTABLE)


def test_classify_boundaries() -> None:
    tol = STABILITY_TOL
    assert classify([0.5, 0.1]) == ASYMPTOTICALLY_STABLE
    assert classify([0.3 + 0.4j, -0.2]) == ASYMPTOTICALLY_STABLE
    assert classify([1.0 - 2 * tol, 0.1]) == ASYMPTOTICALLY_STABLE
    assert classify([1.0, 0.5]) == MARGINALLY_STABLE
    assert classify([1.0 - 0.5 * tol, 0.5]) == MARGINALLY_STABLE
    assert classify([1.0 + 0.5 * tol, 0.5]) == MARGINALLY_STABLE
    assert classify([-1.0, 0.5]) == MARGINALLY_STABLE
    assert classify([0.6 + 0.8j, 0.6 - 0.8j]) == MARGINALLY_STABLE
    assert classify([1.0 + 2 * tol, 0.5]) == UNSTABLE
    assert classify([0.1, 1.0 + 2 * tol]) == UNSTABLE
    assert classify([1.0, 1.2j]) == UNSTABLE
    assert classify([1.0 + 2 * tol, 1.0]) == UNSTABLE
    # The tolerance is a parameter.
    assert classify([1.01, 0.5], tol=0.02) == MARGINALLY_STABLE
    assert classify([0.985, 0.5], tol=0.02) == MARGINALLY_STABLE
    assert classify([0.975, 0.5], tol=0.02) == ASYMPTOTICALLY_STABLE


def test_duplicates_are_merged() -> None:
    def check(fps: list[FixedPoint]) -> None:
        for i, a in enumerate(fps):
            for b in fps[i + 1:]:
                if a.beta == b.beta:
                    assert max(abs(a.v - b.v), abs(a.alpha - b.alpha)) > 1e-6
    for fps in searched().values():
        check(fps)
    # A much finer seeding grid seeds the same fixed points many times over: still unique, and
    # the same set as the default grid.
    fine = find_fixed_points(STABLE, [B80], grid=SearchGrid(n_v=96, n_alpha=144))
    check(fine)
    coarse = [fp for fp in searched()['stable'] if fp.beta == B80]
    for fp in coarse:
        assert any(abs(f.v - fp.v) < 1e-8 and abs(f.alpha - fp.alpha) < 1e-8 for f in fine)


def test_search_rejects_bad_arguments() -> None:
    with pytest.raises(ValueError, match='v_values'):
        find_fixed_points(STABLE, [B80], v_values=[1.5])
    with pytest.raises(ValueError, match='betas'):
        find_fixed_points(STABLE, [math.nan])
    with pytest.raises(ValueError, match='betas'):
        find_fixed_points(STABLE, [4.0])
    with pytest.raises(ValueError, match='method'):
        map_jacobian(STABLE, B80, 1.45, 0.18, method='backward')  # type: ignore[arg-type]
    with pytest.raises(ValueError, match='n_v'):
        SearchGrid(n_v=1)
    with pytest.raises(ValueError, match='v range'):
        SearchGrid(v_min=2.0, v_max=1.0)
