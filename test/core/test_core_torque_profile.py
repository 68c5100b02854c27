"""The torque profile (tau_rise): tau_rise = 0 reproduces the model of before bit for bit;
tau_rise > 0 keeps the energy balance (work computed independently by quadrature), both
integrators agree, and the torque really follows the ramp."""

from __future__ import annotations

import json
import math
import sys
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from tdrslip_core.maps.return_map import evaluate_map, find_fixed_points
from tdrslip_core.model import dynamics as dyn
from tdrslip_core.model.params import ModelParams, RobotParams
from tdrslip_core.model.stride import simulate_stride

DATA = Path(__file__).resolve().parents[1] / 'support' / 'data'
REF = {'method': 'reference', 'rtol': 1e-11, 'atol': 1e-13}
sys.path.insert(0, str(DATA))
import make_tau_rise0_reference as recorded  # noqa: E402  (the recorded cases and their layout)


@cache
def reference() -> dict:  # type: ignore[type-arg]
    return json.loads((DATA / 'tau_rise0_reference.json').read_text())


def _same(got: object) -> object:
    """Through JSON like the recording (json maps every NaN to one object, so NaN == NaN)."""
    return json.loads(json.dumps(got))


@pytest.mark.parametrize('method', ['compiled', 'reference'])
def test_tau_rise_zero_strides_are_bit_identical_to_the_recording(method: str) -> None:
    ref = reference()
    assert len(ref['strides']) == 40
    n_ok = 0
    for d in ref['strides']:
        p = ModelParams(**d['model'], tau_rise=0.0)
        got = _same(recorded._stride_doc(simulate_stride(p, d['beta'], d['v'], d['alpha'], samples=11,
                                                         method=method)))
        assert got == d[method], (d['model'], d['beta'], d['v'], d['alpha'])
        n_ok += bool(d[method]['ok'])
    assert n_ok >= 20  # not only failures


def test_tau_rise_zero_batched_map_is_bit_identical_to_the_recording() -> None:
    st = recorded._states()
    rows = evaluate_map([ModelParams(**m) for m, *_ in st], np.array([s[1] for s in st]),
                        np.array([s[2] for s in st]), np.array([s[3] for s in st])).rows
    assert _same(rows.tolist()) == reference()['batch_rows']


def test_tau_rise_zero_fixed_points_are_bit_identical_to_the_recording() -> None:
    for case in reference()['fixed']:
        fps = find_fixed_points(ModelParams(**case['model']),
                                [math.radians(b) for b in case['beta_deg']], v_values=case['v_values'])
        got = [{'beta': fp.beta, 'v': fp.v, 'alpha': fp.alpha, 'residual': fp.residual,
                'eigenvalues': [[e.real, e.imag] for e in fp.eigenvalues], 'stability': fp.stability,
                'period': fp.period, 'average_speed': fp.average_speed,
                'peak_friction': fp.peak_friction} for fp in fps]
        assert got and _same(got) == case['fixed_points']


def test_the_ramp_is_a_c1_smoothstep_reaching_full_torque_at_tau_rise() -> None:
    s = np.linspace(0.0, 1.0, 101)
    ramp = np.array([dyn.torque_ramp(float(x)) for x in s])
    assert ramp[0] == 0.0 and ramp[-1] == 1.0 and np.all(np.diff(ramp) > 0.0)
    np.testing.assert_allclose(ramp, 3 * s**2 - 2 * s**3, rtol=0, atol=1e-15)
    # Slope 0 at both ends (C1 with the constant parts).
    eps = 1e-6
    assert dyn.torque_ramp(eps) / eps < 1e-5 and (1.0 - dyn.torque_ramp(1.0 - eps)) / eps < 1e-5
    p = ModelParams(tau=0.4, tau_rise=0.2)
    assert p.q_theta_at(0.0) == 0.0 and p.q_theta_at(0.1) == pytest.approx(-0.2, abs=1e-15)
    assert p.q_theta_at(0.2) == -0.4 and p.q_theta_at(3.0) == -0.4
    assert ModelParams(tau=0.4).q_theta_at(0.0) == -0.4


def test_tau_rise_is_validated_and_converted_in_one_place() -> None:
    with pytest.raises(ValueError, match=r'^tau_rise = '):
        ModelParams(tau_rise=-0.1)
    with pytest.raises(ValueError, match=r'^tau_rise_s = '):
        RobotParams(tau_rise_s=math.nan)
    rb = RobotParams(tau=0.5, tau_rise_s=0.03)
    m = rb.to_model()
    assert m.tau_rise == pytest.approx(0.03 / math.sqrt(rb.l0 / rb.g), rel=1e-14)
    back = RobotParams.from_model(m, mass=rb.mass, l0=rb.l0)
    assert back.tau_rise_s == pytest.approx(0.03, rel=1e-14)
    assert m.replace(c=0.3).tau_rise == m.tau_rise


@cache
def ramped_strides(n: int = 40, seed: int = 7) -> list[tuple[ModelParams, float, float, float]]:
    rng = np.random.default_rng(seed)
    out: list[tuple[ModelParams, float, float, float]] = []
    while len(out) < n:
        p = ModelParams(k=float(rng.uniform(3, 30)), c=float(rng.uniform(0, 1.5)),
                        tau=float(rng.uniform(0.1, 0.8)), tau_rise=float(rng.uniform(0.02, 0.3)))
        b, v, a = math.radians(rng.uniform(65, 100)), float(rng.uniform(0.8, 3.5)), \
            math.radians(rng.uniform(2, 40))
        if simulate_stride(p, b, v, a, samples=0).ok:
            out.append((p, b, v, a))
    return out


def test_energy_balance_with_a_torque_ramp_and_work_by_quadrature() -> None:
    """E_LO - E_TD = W_tau - D_c, with W_tau = int tau(t) (-theta_dot) dt by Simpson's rule on
    the reference integrator's dense output (not the integrated work state)."""
    from scipy.integrate import simpson

    ramped = 0
    for p, b, v, a in ramped_strides()[:20]:
        r = simulate_stride(p, b, v, a, samples=4001, **REF)  # type: ignore[arg-type]
        assert r.ok and r.stance is not None
        t, thd = r.stance.t, r.stance.theta_dot
        tau_t = p.tau * np.array([dyn.torque_ramp(float(x) / p.tau_rise) for x in t])
        w_quad = float(simpson(tau_t * -thd, x=t))
        # The ramp is only C1, so Simpson's rule is second-order at its end: 4000 intervals.
        assert abs(w_quad - r.work_tau) < 1e-6 * max(1.0, abs(r.work_tau))
        bal = (r.energy_liftoff - r.energy_touchdown) - (w_quad - r.dissipated)
        assert abs(bal) < 1e-6 * r.energy_touchdown
        # ... and not the constant-torque work tau (beta - theta_LO) when the ramp is in stance.
        if p.tau_rise < 0.8 * r.stance_time:
            ramped += 1
            assert abs(r.work_tau - p.tau * (b - r.liftoff.theta)) > 1e-4
    assert ramped >= 5
    for p, b, v, a in ramped_strides():
        c = simulate_stride(p, b, v, a, samples=0)
        bal = (c.energy_liftoff - c.energy_touchdown) - (c.work_tau - c.dissipated)
        assert abs(bal) < 1e-8 * c.energy_touchdown


def test_compiled_agrees_with_scipy_reference_with_a_torque_ramp() -> None:
    worst = 0.0
    for p, b, v, a in ramped_strides()[:30]:
        c = simulate_stride(p, b, v, a, samples=0)
        r = simulate_stride(p, b, v, a, samples=0, **REF)  # type: ignore[arg-type]
        assert r.ok, r.reason
        worst = max(worst, abs(c.next_v - r.next_v), abs(c.next_alpha - r.next_alpha))
        assert abs(c.stance_time - r.stance_time) < 1e-8
        assert abs(c.flight_time - r.flight_time) < 1e-8
        assert abs(c.work_tau - r.work_tau) < 1e-8 and abs(c.dissipated - r.dissipated) < 1e-8
    assert worst < 1e-8


def test_the_ramp_removes_the_torque_from_the_touchdown_force() -> None:
    """A torque built instantly at touchdown pulls the undamped leg off the ground
    (F = J^-T (-tau, 0) has Fy < 0); ramped from 0 the same touchdowns make strides whose
    touchdown force is zero, and the torque is felt once the ramp has built it up."""
    p0 = ModelParams(k=5.0, c=0.0, tau=0.5)
    pr = p0.replace(tau_rise=0.1)
    made = 0
    for b_deg in (80.0, 85.0, 90.0):
        b, v, a = math.radians(b_deg), 1.5, math.radians(10.0)
        r0 = simulate_stride(p0, b, v, a, samples=0)
        rr = simulate_stride(pr, b, v, a, samples=101)
        assert r0.reason == 'negative_force_at_touchdown'
        assert rr.ok and rr.stance is not None, rr.reason
        made += 1
        assert math.hypot(rr.stance.fx[0], rr.stance.fy[0]) < 1e-12
        assert rr.work_tau > 0.0
        # The recorded force after the ramp is F = J^-T Q with the full torque.
        i = int(np.searchsorted(rr.stance.t, 0.15))
        s = rr.stance
        fx, fy = dyn.ground_force(s.theta[i], s.phi[i], s.phi_dot[i], pr.l, pr.r, pr.phi0, pr.k, pr.c,
                                  pr.q_theta)
        assert (fx, fy) == pytest.approx((s.fx[i], s.fy[i]), abs=1e-12)
    assert made == 3


def _print_figures() -> None:
    """The figures quoted in docs/decisions.md, from the strides of the tests above."""
    from scipy.integrate import simpson

    wq = bal = cmp = 0.0
    for p, b, v, a in ramped_strides()[:20]:
        r = simulate_stride(p, b, v, a, samples=4001, **REF)  # type: ignore[arg-type]
        assert r.stance is not None
        t = r.stance.t
        w = float(simpson(p.tau * np.array([dyn.torque_ramp(float(x) / p.tau_rise) for x in t])
                          * -r.stance.theta_dot, x=t))
        wq = max(wq, abs(w - r.work_tau) / max(1.0, abs(r.work_tau)))
        bal = max(bal, abs((r.energy_liftoff - r.energy_touchdown) - (w - r.dissipated)) / r.energy_touchdown)
    for p, b, v, a in ramped_strides()[:30]:
        c = simulate_stride(p, b, v, a, samples=0)
        r = simulate_stride(p, b, v, a, samples=0, **REF)  # type: ignore[arg-type]
        cmp = max(cmp, abs(c.next_v - r.next_v), abs(c.next_alpha - r.next_alpha))
    print(f'W by quadrature vs integrated: {wq:.2e}; energy balance with it: {bal:.2e} of E_TD; '
          f'compiled vs reference (v\', alpha\'): {cmp:.2e}')


if __name__ == '__main__':  # .venv/bin/python test/core/test_core_torque_profile.py
    _print_figures()
