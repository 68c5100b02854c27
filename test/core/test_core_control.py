"""Stride-to-stride control at the model level (tdrslip_core.planning.control, issue 15 item 1).

The Jacobians A = dP/dx and B = dP/du from the compiled batched map are checked against the
same differences of the independent scipy stride; the controllers are judged on the nonlinear
map: a 10 % speed perturbation of a stable fixed point (deadbeat back within 1 % in at most
3 strides, against the open loop's eigenvalue decay) and an unstable fixed point made stable.
Run as a script to print the figures quoted in docs/decisions.md ("Issue 15").
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from tdrslip_core.maps.return_map import map_jacobian, newton_refine
from tdrslip_core.model.params import ModelParams
from tdrslip_core.planning.control import (
    ControlError,
    InputBounds,
    OperatingPoint,
    StrideController,
    deadbeat_gain,
    linearize,
    lqr_gain,
    simulate_strides,
)

STABLE = ModelParams(k=5.0, c=1.0, tau=0.3)
UNSTABLE_MODEL = ModelParams(k=5.0, c=0.25, tau=0.3)
B80, B85 = math.radians(80.0), math.radians(85.0)
ALL_INPUTS = ('beta', 'tau', 'tau_rise')


def _refined(params: ModelParams, beta: float, v0: float, alpha0_deg: float) -> OperatingPoint:
    """The fixed point near a seed (test_core_fixed_points finds these by search)."""
    res = newton_refine(params, beta, v0, math.radians(alpha0_deg))
    assert res is not None
    return OperatingPoint(params=params, beta=beta, v=res[0], alpha=res[1])


@cache
def stable_point() -> OperatingPoint:
    return _refined(STABLE, B80, 1.45, 10.3)


@cache
def unstable_point() -> OperatingPoint:
    return _refined(UNSTABLE_MODEL, B85, 1.62, 18.1)


def test_jacobians_match_the_independent_scipy_stride() -> None:
    pt = stable_point()
    lin = linearize(pt, ALL_INPUTS)
    ref = linearize(pt, ALL_INPUTS, method='reference')
    assert lin.one_sided == ('tau_rise',)  # tau_rise* = 0 is the domain's edge
    got = np.hstack([lin.A, lin.B])
    want = np.hstack([ref.A, ref.B])
    assert np.all(np.abs(want) > 1e-2)  # every entry matters: beta, tau and tau_rise all act
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-5)
    # The one-sided tau_rise column is second order too: ten times the step moves it by ~1e-7,
    # where a first-order difference would move it by ~3e-5.
    coarse = linearize(pt, ALL_INPUTS, rel_step=1e-3)
    np.testing.assert_allclose(coarse.B[:, 2], lin.B[:, 2], rtol=0, atol=1e-6)
    # A is eq. (13)'s Jacobian: return_map's own central differences (step 1e-5) agree.
    np.testing.assert_allclose(lin.A, map_jacobian(pt.params, pt.beta, pt.v, pt.alpha), atol=1e-6)
    # Central differences in tau_rise away from 0 (a state off the fixed point is fine).
    off = OperatingPoint(params=STABLE.replace(tau_rise=0.2), beta=B80, v=pt.v, alpha=pt.alpha)
    lin2, ref2 = linearize(off, ALL_INPUTS), linearize(off, ALL_INPUTS, method='reference')
    assert lin2.one_sided == ()
    np.testing.assert_allclose(lin2.B, ref2.B, rtol=0, atol=1e-5)
    assert abs(lin2.B[0, 2] - lin.B[0, 2]) > 1e-3  # the ramp's effect depends on tau_rise


def test_ten_percent_speed_perturbation_deadbeat_vs_open_loop() -> None:
    pt = stable_point()
    lin = linearize(pt)
    lam = lin.spectral_radius
    assert 0.5 < lam < 1.0  # stable, but slow: 0.1 lam^3 > 1 %
    ctl = StrideController(lin, deadbeat_gain(lin))
    assert ctl.closed_loop_radius < 1e-8
    bounds = ctl.bounds
    for sign in (1.0, -1.0):
        v0 = pt.v * (1.0 + 0.1 * sign)
        closed = simulate_strides(pt, v0, pt.alpha, 5, controller=ctl)
        assert closed.failure == ''
        k = closed.strides_to_within(pt.v, 0.01)
        assert k is not None and k <= 3, closed.speed_error(pt.v)
        assert np.all(closed.u >= bounds.lower(ctl.inputs)) and np.all(closed.u <= bounds.upper(ctl.inputs))
        np.testing.assert_allclose(closed.u[-1], pt.input_values(ctl.inputs), atol=1e-6)
        opened = simulate_strides(pt, v0, pt.alpha, 40)
        assert opened.failure == ''
        k_open = opened.strides_to_within(pt.v, 0.01)
        assert k_open is not None and k_open > 10
        # The open loop decays at the dominant eigenvalue once the other mode has died out.
        err = np.hypot(opened.v - pt.v, opened.alpha - pt.alpha)
        assert abs(err[-1] / err[-2] - lam) < 0.01
    # +10 % asks for less torque than the atlas has: the first stride is clamped to its bound.
    closed = simulate_strides(pt, 1.1 * pt.v, pt.alpha, 1, controller=ctl)
    assert closed.u[0, 1] == bounds.tau[0]


def test_lqr_is_stabilising_and_converges() -> None:
    pt = stable_point()
    lin = linearize(pt)
    ctl = StrideController(lin, lqr_gain(lin))
    assert ctl.closed_loop_radius < lin.spectral_radius
    run = simulate_strides(pt, 1.1 * pt.v, pt.alpha, 12, controller=ctl)
    assert run.failure == '' and run.speed_error(pt.v)[-1] < 1e-3


def test_unstable_fixed_point_becomes_stable() -> None:
    pt = unstable_point()
    lin = linearize(pt)
    assert lin.spectral_radius > 1.05
    opened = simulate_strides(pt, 1.01 * pt.v, pt.alpha, 30)
    assert opened.failure != '' or opened.speed_error(pt.v)[-1] > 0.1  # runs away
    single = linearize(pt, ('tau',))  # B 2x1: no deadbeat, but LQR on the torque alone
    with pytest.raises(ControlError, match='rank 1'):
        deadbeat_gain(single)
    for lin_k, gain in ((lin, deadbeat_gain(lin)), (lin, lqr_gain(lin)), (single, lqr_gain(single))):
        ctl = StrideController(lin_k, gain)
        assert ctl.closed_loop_radius < 0.9
        run = simulate_strides(pt, 1.01 * pt.v, pt.alpha, 30, controller=ctl)
        assert run.failure == ''
        assert run.speed_error(pt.v)[-1] < 1e-5 and abs(run.alpha[-1] - pt.alpha) < 1e-5


def test_three_inputs_deadbeat_uses_the_least_scaled_change() -> None:
    pt = stable_point()
    lin = linearize(pt, ALL_INPUTS)
    bounds = InputBounds(tau_rise=(0.0, 0.5))
    k3 = deadbeat_gain(lin, bounds)
    assert np.abs(lin.A - lin.B @ k3).max() < 1e-10
    # Least norm in span-scaled inputs: smaller than the square (beta, tau) deadbeat's change.
    k2 = deadbeat_gain(linearize(pt))
    span3, span2 = bounds.span(ALL_INPUTS), bounds.span(('beta', 'tau'))
    dx = np.array([0.1 * pt.v, 0.0])
    assert np.linalg.norm(k3 @ dx / span3) < np.linalg.norm(k2 @ dx / span2)
    ctl = StrideController(lin, k3, bounds)
    run = simulate_strides(pt, 1.05 * pt.v, pt.alpha, 4, controller=ctl)
    assert run.failure == '' and run.speed_error(pt.v)[-1] < 1e-4


def test_bad_requests_name_the_offending_argument() -> None:
    pt = stable_point()
    with pytest.raises(ControlError, match='inputs'):
        linearize(pt, ('beta', 'k'))
    with pytest.raises(ControlError, match='rel_step'):
        linearize(pt, rel_step=0.5)
    with pytest.raises(ControlError, match='tau bounds'):
        InputBounds(tau=(1.0, 0.1))
    with pytest.raises(ControlError, match='beta bounds'):
        InputBounds(beta=(0.0, 1.0))
    lin = linearize(pt)
    with pytest.raises(ControlError, match='K has shape'):
        StrideController(lin, np.zeros((3, 2)))
    with pytest.raises(ControlError, match='q must be'):
        lqr_gain(lin, q=[1.0, 1.0, 1.0])
    with pytest.raises(ControlError, match='n = '):
        simulate_strides(pt, pt.v, pt.alpha, -1)
    b = InputBounds.from_atlas([math.radians(70), math.radians(85)], [0.2, 0.6], tau_rise=0.1)
    assert b.tau == (0.2, 0.6) and b.tau_rise == (0.1, 0.1) and b.beta[1] == math.radians(85)


if __name__ == '__main__':
    for name, pt in (('stable', stable_point()), ('unstable', unstable_point())):
        lin = linearize(pt)
        print(f'{name}: beta {math.degrees(pt.beta):g} deg, v* {pt.v:.6f}, '
              f'alpha* {math.degrees(pt.alpha):.4f} deg, open-loop |eig| '
              f'{np.round(np.abs(lin.eigenvalues), 4)}')
        print('  A =', np.round(lin.A, 5).tolist(), ' B(beta, tau) =', np.round(lin.B, 5).tolist())
        for label, gain in (('deadbeat', deadbeat_gain(lin)), ('lqr', lqr_gain(lin)), ('open', None)):
            ctl = None if gain is None else StrideController(lin, gain)
            rho = lin.spectral_radius if ctl is None else ctl.closed_loop_radius
            for f in ((0.1, -0.1) if name == 'stable' else (0.01,)):
                run = simulate_strides(pt, (1 + f) * pt.v, pt.alpha, 40, controller=ctl)
                err = run.speed_error(pt.v)
                print(f'  {label:8s} rho {rho:.3g}  dv0 {f:+.0%}: |dv|/v* strides 1-3 '
                      f'{np.round(err[1:4], 5).tolist()}, back within 1 % at stride '
                      f'{run.strides_to_within(pt.v, 0.01)} {run.failure}')
    pt = stable_point()
    for h in (1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7):
        lin = linearize(pt, ALL_INPUTS, rel_step=h)
        ref = linearize(pt, ALL_INPUTS, rel_step=h, method='reference')
        best = linearize(pt, ALL_INPUTS, rel_step=1e-4)
        print(f'rel_step {h:.0e}: max|J - J(1e-4)| '
              f'{np.abs(np.hstack([lin.A - best.A, lin.B - best.B])).max():.2e}, '
              f'max|J - J_ref| {np.abs(np.hstack([lin.A - ref.A, lin.B - ref.B])).max():.2e}')
