"""TDR-SLIP stance dynamics, derived from eq. (1)-(7) (not transcribed from eq. (8)).

Dimensionless (m = g = 1). Generalized coordinates q = (theta, phi), eq. (1):

    x = r (phi - phi0 - theta + beta) - r cos(phi - theta) + l cos(theta)
    y = r + r sin(phi - theta) + l sin(theta)

with theta0 = beta, so x is measured from the touchdown contact point. With J = d(x, y)/dq,
the kinetic energy eq. (3) is T = 1/2 m |J qdot|^2, so the Lagrange equations (7) with the
potential eq. (4), the Rayleigh function eq. (5) and the generalized forces eq. (6) read

    m J^T (J qddot + Jdot qdot + g e_y) = Q,    Q = (Q_theta, -k (phi - phi0) - c phidot).

For the massless leg the ground reaction on the mass is F = m (a + g e_y), so the same
equation says J^T F = Q: the ground force is F = J^-T Q, and the accelerations follow from
J qddot = F/m - g e_y - Jdot qdot. Both are 2x2 solves; det J = -l r (sin phi + cos theta).

Every function here takes plain floats so that numba compiles them unchanged
(``tdrslip_core.model.kernel`` jits them); the pure-Python versions serve the reference
integrator and the symbolic test.
"""

from __future__ import annotations

import math


def mass_position(theta: float, phi: float, l: float, r: float, phi0: float,
                  beta: float) -> tuple[float, float]:
    """Eq. (1): the mass position, x from the touchdown contact point (theta0 = beta)."""
    u = phi - theta
    x = r * (phi - phi0 - theta + beta) - r * math.cos(u) + l * math.cos(theta)
    y = r + r * math.sin(u) + l * math.sin(theta)
    return x, y


def jacobian(theta: float, phi: float, l: float, r: float) -> tuple[float, float, float, float]:
    """J = d(x, y)/d(theta, phi) as (dx/dtheta, dx/dphi, dy/dtheta, dy/dphi); eq. (2)."""
    u = phi - theta
    su = math.sin(u)
    cu = math.cos(u)
    a11 = -r * (1.0 + su) - l * math.sin(theta)
    a12 = r * (1.0 + su)
    a21 = -r * cu + l * math.cos(theta)
    a22 = r * cu
    return a11, a12, a21, a22


def mass_velocity(theta: float, phi: float, theta_dot: float, phi_dot: float, l: float,
                  r: float) -> tuple[float, float]:
    """Eq. (2): the mass velocity J qdot."""
    a11, a12, a21, a22 = jacobian(theta, phi, l, r)
    return a11 * theta_dot + a12 * phi_dot, a21 * theta_dot + a22 * phi_dot


def joint_rates(theta: float, phi: float, xdot: float, ydot: float, l: float,
                r: float) -> tuple[float, float]:
    """Inverse of eq. (2): qdot = J^-1 (xdot, ydot) (unique for the massless leg)."""
    a11, a12, a21, a22 = jacobian(theta, phi, l, r)
    det = a11 * a22 - a12 * a21
    return (a22 * xdot - a12 * ydot) / det, (-a21 * xdot + a11 * ydot) / det


def torque_ramp(s: float) -> float:
    """The torque profile's shape at s = t / tau_rise: 3 s^2 - 2 s^3 on [0, 1], 1 after.

    Why this shape: the paper's model builds the torque instantly at touchdown, "yielding the
    nonzero forces during leg touchdown", while the robot's ground forces "rise gradually"
    (robot experiments). Starting from 0 removes that force step; zero slope at both ends (C1) keeps
    the torque rate continuous, so the adaptive integrators see no kink where the ramp starts
    or ends, and the full torque is reached exactly at tau_rise (no tail, unlike a lag).
    """
    if s >= 1.0:
        return 1.0
    if s <= 0.0:
        return 0.0
    return s * s * (3.0 - 2.0 * s)


def q_theta_at(t: float, q_full: float, tau_rise: float) -> float:
    """Q_theta at time t after touchdown, eq. (6) with the torque profile: q_full times the
    ramp over tau_rise. tau_rise = 0 (and t >= tau_rise) return q_full itself, untouched."""
    if tau_rise > 0.0 and t < tau_rise:
        return q_full * torque_ramp(t / tau_rise)
    return q_full


def generalized_forces(phi: float, phi_dot: float, phi0: float, k: float, c: float,
                       q_theta: float) -> tuple[float, float]:
    """Non-inertial, non-gravity generalized forces: eq. (6) plus spring (4) and damper (5)."""
    return q_theta, -k * (phi - phi0) - c * phi_dot


def ground_force(theta: float, phi: float, phi_dot: float, l: float, r: float, phi0: float,
                 k: float, c: float, q_theta: float) -> tuple[float, float]:
    """Ground reaction on the mass F = J^-T Q (units of m g); Fy = m (yddot + g)."""
    a11, a12, a21, a22 = jacobian(theta, phi, l, r)
    det = a11 * a22 - a12 * a21
    qt, qp = generalized_forces(phi, phi_dot, phi0, k, c, q_theta)
    fx = (a22 * qt - a21 * qp) / det
    fy = (-a12 * qt + a11 * qp) / det
    return fx, fy


def accelerations(theta: float, phi: float, theta_dot: float, phi_dot: float, l: float,
                  r: float, phi0: float, k: float, c: float,
                  q_theta: float) -> tuple[float, float, float, float]:
    """Stance equations of motion: (theta_ddot, phi_ddot, Fx, Fy)."""
    u = phi - theta
    su = math.sin(u)
    cu = math.cos(u)
    st = math.sin(theta)
    ct = math.cos(theta)
    a11 = -r * (1.0 + su) - l * st
    a12 = r * (1.0 + su)
    a21 = -r * cu + l * ct
    a22 = r * cu
    det = a11 * a22 - a12 * a21
    qt = q_theta
    qp = -k * (phi - phi0) - c * phi_dot
    fx = (a22 * qt - a21 * qp) / det
    fy = (-a12 * qt + a11 * qp) / det
    ud = phi_dot - theta_dot
    # Jdot qdot
    bx = r * cu * ud * ud - l * ct * theta_dot * theta_dot
    by = -r * su * ud * ud - l * st * theta_dot * theta_dot
    rx = fx - bx
    ry = fy - 1.0 - by
    theta_dd = (a22 * rx - a12 * ry) / det
    phi_dd = (-a21 * rx + a11 * ry) / det
    return theta_dd, phi_dd, fx, fy


def mass_matrix(theta: float, phi: float, l: float, r: float) -> tuple[float, float, float]:
    """M = m J^T J of eq. (3) as (M11, M12, M22); m = 1."""
    a11, a12, a21, a22 = jacobian(theta, phi, l, r)
    return a11 * a11 + a21 * a21, a11 * a12 + a21 * a22, a12 * a12 + a22 * a22


def generalized_rhs(theta: float, phi: float, theta_dot: float, phi_dot: float, l: float,
                    r: float, phi0: float, k: float, c: float,
                    q_theta: float) -> tuple[float, float]:
    """f of M qddot = f: Q - dV/dq - dF/dqdot - m J^T Jdot qdot (eq. (7))."""
    a11, a12, a21, a22 = jacobian(theta, phi, l, r)
    u = phi - theta
    ud = phi_dot - theta_dot
    bx = r * math.cos(u) * ud * ud - l * math.cos(theta) * theta_dot * theta_dot
    by = -r * math.sin(u) * ud * ud - l * math.sin(theta) * theta_dot * theta_dot
    qt, qp = generalized_forces(phi, phi_dot, phi0, k, c, q_theta)
    return qt - a21 - (a11 * bx + a21 * by), qp - a22 - (a12 * bx + a22 * by)


def energy(theta: float, phi: float, theta_dot: float, phi_dot: float, l: float, r: float,
           phi0: float, k: float, beta: float) -> float:
    """Mechanical energy in stance: kinetic (3) + gravity and spring potential (4)."""
    xd, yd = mass_velocity(theta, phi, theta_dot, phi_dot, l, r)
    _, y = mass_position(theta, phi, l, r, phi0, beta)
    return 0.5 * (xd * xd + yd * yd) + y + 0.5 * k * (phi - phi0) ** 2


def touchdown_height(beta: float, l: float, r: float, phi0: float) -> float:
    """Mass height at touchdown: eq. (1) with theta = beta, phi = phi0 (our reading of eq. (10))."""
    return r + r * math.sin(phi0 - beta) + l * math.sin(beta)
