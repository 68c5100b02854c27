"""Stance dynamics against an independent symbolic derivation from eq. (1) and (3)-(7).

sympy derives the Lagrange equations from the positions of eq. (1), T = 1/2 m |v|^2,
V = 1/2 k (phi0 - phi)^2 + m g y, F = 1/2 c phidot^2 and Q = (-tau, 0) (torque positive when it
does positive work on forward running, which has theta decreasing); the implementation in
``tdrslip_core.model.dynamics`` is checked against it at random states.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np
import pytest
import sympy as sp

from tdrslip_core.model import dynamics as dyn

TOL = 1e-12


class Symbolic:
    """Lambdified symbolic quantities of (theta, phi, thd, phd, l, r, phi0, k, c, tau, beta)."""

    def __init__(self) -> None:
        th, ph, thd, phd, thdd, phdd = sp.symbols('theta phi thd phd thdd phdd', real=True)
        l, r, phi0, k, c, tau, beta = sp.symbols('l r phi0 k c tau beta', positive=True)
        m, g = sp.Integer(1), sp.Integer(1)  # the dimensionless model: m = g = 1
        q, qd, qdd = [th, ph], [thd, phd], [thdd, phdd]

        def ddt(expr: Any) -> Any:
            return sum(sp.diff(expr, q[i]) * qd[i] + sp.diff(expr, qd[i]) * qdd[i] for i in range(2))

        # Eq. (1), theta0 = beta.
        x = r * (ph - phi0 - th + beta) - r * sp.cos(ph - th) + l * sp.cos(th)
        y = r + r * sp.sin(ph - th) + l * sp.sin(th)
        xd, yd = ddt(x), ddt(y)
        xdd, ydd = ddt(xd), ddt(yd)
        T = sp.Rational(1, 2) * m * (xd ** 2 + yd ** 2)
        V = sp.Rational(1, 2) * k * (phi0 - ph) ** 2 + m * g * y
        F = sp.Rational(1, 2) * c * phd ** 2
        Q = [-tau, sp.Integer(0)]
        L = T - V
        # Eq. (7): d/dt dL/dqd - dL/dq + dF/dqd = Q  ->  M qdd = f.
        eom = [ddt(sp.diff(L, qd[i])) - sp.diff(L, q[i]) + sp.diff(F, qd[i]) - Q[i] for i in range(2)]
        M = [[sp.diff(eom[i], qdd[j]) for j in range(2)] for i in range(2)]
        f = [-eom[i].subs({thdd: 0, phdd: 0}) for i in range(2)]

        self.T_paper_minus_T = self._paper_T(th, ph, thd, phd, l, r, m) - T
        self.M_expr = M
        self.T_expr = T
        self.qd = qd
        args = (th, ph, thd, phd, l, r, phi0, k, c, tau, beta)
        lam = self._lam
        self.xy = lam(args, [x, y])
        self.jac = lam(args, [sp.diff(x, th), sp.diff(x, ph), sp.diff(y, th), sp.diff(y, ph)])
        self.vel = lam(args, [xd, yd])
        self.M = lam(args, [M[0][0], M[0][1], M[1][1]])
        self.M21 = lam(args, [M[1][0]])
        self.f = lam(args, f)
        self.energy = lam(args, [T + V])
        # Second derivatives of the mass position as functions of (q, qd, qdd).
        self.acc = lam((*args, thdd, phdd), [xdd, ydd])
        # The paper's eq. (8) mass-matrix terms (m = 1).
        s = 1 + sp.sin(ph - th)
        cp = sp.cos(ph) - sp.sin(th)
        self.M_paper = [[l ** 2 - 2 * r * l * cp + 2 * r ** 2 * s, r * l * cp - 2 * r ** 2 * s],
                        [r * l * cp - 2 * r ** 2 * s, 2 * r ** 2 * s]]

    @staticmethod
    def _paper_T(th: Any, ph: Any, thd: Any, phd: Any, l: Any, r: Any, m: Any) -> Any:
        """Eq. (3) as printed."""
        return m * (r ** 2 * (1 + sp.sin(ph - th)) * (phd - thd) ** 2
                    + r * l * (sp.cos(ph) - sp.sin(th)) * (phd * thd - thd ** 2)
                    + sp.Rational(1, 2) * l ** 2 * thd ** 2)

    @staticmethod
    def _lam(args: tuple[Any, ...], exprs: list[Any]) -> Callable[..., list[float]]:
        fn = sp.lambdify(args, exprs, modules='math')
        return lambda *a: [float(v) for v in fn(*a)]


@cache
def symbolic() -> Symbolic:
    return Symbolic()


def _random_states(n: int, seed: int) -> list[tuple[float, ...]]:
    """(theta, phi, thd, phd, l, r, phi0, k, c, tau, beta), legs away from the straight-leg
    singularity |sin phi + cos theta| small."""
    rng = np.random.default_rng(seed)
    out: list[tuple[float, ...]] = []
    while len(out) < n:
        th = rng.uniform(math.radians(20), math.radians(130))
        ph = rng.uniform(math.radians(10), math.radians(120))
        if abs(math.sin(ph) + math.cos(th)) < 0.2:
            continue
        r = rng.uniform(0.1, 0.7)
        phi0 = rng.uniform(math.radians(20), math.radians(100))
        l = 1.0 - r * (1.0 - math.cos(phi0))
        out.append((th, ph, rng.uniform(-6, 6), rng.uniform(-6, 6), l, r, phi0,
                    rng.uniform(0.5, 40), rng.uniform(0, 3), rng.uniform(0, 1.5),
                    rng.uniform(math.radians(40), math.radians(120))))
    return out


STATES = _random_states(60, seed=3)


def _err(a: list[float] | tuple[float, ...], b: list[float] | tuple[float, ...]) -> float:
    """Largest error, relative to the vector's scale (or absolute below 1)."""
    scale = max(1.0, *(abs(v) for v in b))
    return max(abs(u - v) for u, v in zip(a, b, strict=True)) / scale


def test_kinematics_match_eq1_and_its_derivative() -> None:
    s = symbolic()
    worst = 0.0
    for st in STATES:
        th, ph, thd, phd, l, r, phi0, _k, _c, _tau, beta = st
        worst = max(worst, _err(dyn.mass_position(th, ph, l, r, phi0, beta), s.xy(*st)),
                    _err(dyn.jacobian(th, ph, l, r), s.jac(*st)),
                    _err(dyn.mass_velocity(th, ph, thd, phd, l, r), s.vel(*st)))
        # joint_rates inverts eq. (2).
        xd, yd = s.vel(*st)
        worst = max(worst, _err(dyn.joint_rates(th, ph, xd, yd, l, r), (thd, phd)))
    assert worst < TOL


def test_touchdown_height_is_eq1_at_beta_with_spring_at_rest() -> None:
    s = symbolic()
    for st in STATES:
        _th, _ph, _thd, _phd, l, r, phi0, _k, _c, _tau, beta = st
        y_sym = s.xy(beta, phi0, 0.0, 0.0, l, r, phi0, 1.0, 0.0, 0.0, beta)
        assert abs(dyn.touchdown_height(beta, l, r, phi0) - y_sym[1]) < TOL
        # The contact point is the origin of x at touchdown: x = -r cos(phi0 - beta) + l cos(beta).
        assert abs(y_sym[0] - (-r * math.cos(phi0 - beta) + l * math.cos(beta))) < TOL


def test_mass_matrix_matches_symbolic_lagrangian() -> None:
    s = symbolic()
    worst = 0.0
    for st in STATES:
        th, ph, _thd, _phd, l, r = st[:6]
        m11, m12, m22 = dyn.mass_matrix(th, ph, l, r)
        worst = max(worst, _err((m11, m12, m22), s.M(*st)))
        assert abs(s.M21(*st)[0] - s.M(*st)[1]) < TOL  # symmetric
    assert worst < TOL


def test_generalized_rhs_matches_symbolic_lagrangian() -> None:
    s = symbolic()
    worst = 0.0
    for st in STATES:
        th, ph, thd, phd, l, r, phi0, k, c, tau, _beta = st
        f = dyn.generalized_rhs(th, ph, thd, phd, l, r, phi0, k, c, -tau)
        worst = max(worst, _err(f, s.f(*st)))
    assert worst < TOL


def test_accelerations_are_inverse_mass_matrix_times_rhs() -> None:
    s = symbolic()
    worst = 0.0
    for st in STATES:
        th, ph, thd, phd, l, r, phi0, k, c, tau, _beta = st
        m11, m12, m22 = s.M(*st)
        qdd = np.linalg.solve(np.array([[m11, m12], [m12, m22]]), np.array(s.f(*st)))
        got = dyn.accelerations(th, ph, thd, phd, l, r, phi0, k, c, -tau)
        worst = max(worst, _err(got[:2], tuple(qdd)))
    assert worst < TOL


def test_ground_force_is_mass_times_acceleration_plus_gravity() -> None:
    """For the massless leg the ground pushes the mass with m (a + g e_y); a from the symbolic
    second derivative of eq. (1) at the symbolic accelerations."""
    s = symbolic()
    worst = 0.0
    for st in STATES:
        th, ph, thd, phd, l, r, phi0, k, c, tau, _beta = st
        m11, m12, m22 = s.M(*st)
        qdd = np.linalg.solve(np.array([[m11, m12], [m12, m22]]), np.array(s.f(*st)))
        xdd, ydd = s.acc(*st, float(qdd[0]), float(qdd[1]))
        expected = (xdd, ydd + 1.0)
        fx, fy = dyn.ground_force(th, ph, phd, l, r, phi0, k, c, -tau)
        acc = dyn.accelerations(th, ph, thd, phd, l, r, phi0, k, c, -tau)
        worst = max(worst, _err((fx, fy), expected), _err(acc[2:], expected))
    assert worst < TOL


def test_energy_is_kinetic_plus_gravity_plus_spring() -> None:
    s = symbolic()
    for st in STATES:
        th, ph, thd, phd, l, r, phi0, k, _c, _tau, beta = st
        e = dyn.energy(th, ph, thd, phd, l, r, phi0, k, beta)
        assert abs(e - s.energy(*st)[0]) < TOL * max(1.0, abs(e))


def test_paper_kinetic_energy_eq3_equals_half_m_v_squared() -> None:
    """The note says eq. (3) as printed is exactly 1/2 m |v|^2 of eq. (2): check symbolically."""
    s = symbolic()
    diff = sp.expand(sp.expand_trig(s.T_paper_minus_T))
    assert sp.simplify(diff) == 0


def test_paper_eq8_mass_matrix_terms_agree() -> None:
    s = symbolic()
    for i in range(2):
        for j in range(2):
            d = sp.expand(sp.expand_trig(s.M_expr[i][j] - s.M_paper[i][j]))
            assert sp.simplify(d) == 0, (i, j)


def test_signs_positive_torque_drives_forward_running() -> None:
    """Forward running has theta decreasing; tau > 0 then does positive work (Q_theta = -tau)."""
    th, ph, l, r, phi0 = math.radians(80), math.radians(60), 0.76, 0.48, math.radians(60)
    base = dyn.accelerations(th, ph, -1.0, 0.0, l, r, phi0, 5.0, 0.0, 0.0)
    push = dyn.accelerations(th, ph, -1.0, 0.0, l, r, phi0, 5.0, 0.0, -0.3)
    # The torque makes theta decrease faster and pushes the mass forward (Fx larger).
    assert push[0] < base[0]
    assert push[2] > base[2]


@pytest.mark.parametrize('theta_deg', [60.0, 80.0, 100.0])
def test_jacobian_determinant_formula(theta_deg: float) -> None:
    """det J = -l r (sin phi + cos theta): the straight-leg singularity used by the kernel."""
    l, r = 0.76, 0.48
    for ph in np.radians(np.linspace(10, 150, 15)):
        a11, a12, a21, a22 = dyn.jacobian(math.radians(theta_deg), float(ph), l, r)
        det = a11 * a22 - a12 * a21
        assert abs(det + l * r * (math.sin(ph) + math.cos(math.radians(theta_deg)))) < 1e-14
