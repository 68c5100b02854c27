"""One TDR-SLIP stride: touchdown -> stance -> liftoff -> flight -> next touchdown.

``simulate_stride`` returns a ``StrideResult``: ok or a named failure reason, the sampled
stance, the liftoff state, the energy budget and the next touchdown (v, alpha). Two
integrators give the same result type: the compiled DOP853 kernel (default, fast) and a
plain scipy ``solve_ivp`` reference (independent check).

Conventions (README, "Model conventions"): theta, phi as in eq. (1); beta = theta at
touchdown with phi = phi0; touchdown when the descending mass reaches the eq.-(1) height
for theta = beta, phi = phi0; v and alpha (below the horizontal) of the mass velocity;
liftoff when Fy = m (yddot + g) falls to zero; tau > 0 does positive work on forward running.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.model import dynamics as dyn
from tdrslip_core.model.failures import Failure
from tdrslip_core.model.params import ModelParams, ParameterError

FloatArray = NDArray[np.float64]


DEFAULT_RTOL = 1e-11
DEFAULT_ATOL = 1e-13
DEFAULT_T_MAX = 5.0


@dataclass(frozen=True)
class StanceTrajectory:
    """Sampled stance, dimensionless; angles in rad. Fx, Fy: ground force on the mass (m g)."""

    t: FloatArray
    theta: FloatArray
    phi: FloatArray
    theta_dot: FloatArray
    phi_dot: FloatArray
    x: FloatArray
    y: FloatArray
    xdot: FloatArray
    ydot: FloatArray
    fx: FloatArray
    fy: FloatArray

    def as_dict(self) -> dict[str, list[float]]:
        return {name: getattr(self, name).tolist() for name in
                ('t', 'theta', 'phi', 'theta_dot', 'phi_dot', 'x', 'y', 'xdot', 'ydot', 'fx', 'fy')}


@dataclass(frozen=True)
class LiftoffState:
    theta: float
    phi: float
    theta_dot: float
    phi_dot: float
    x: float
    y: float
    xdot: float
    ydot: float


@dataclass(frozen=True)
class StrideResult:
    """Outcome of one stride from touchdown (beta, v, alpha)."""

    ok: bool
    reason: str
    beta: float
    v: float
    alpha: float
    next_v: float
    next_alpha: float
    stance_time: float
    flight_time: float
    liftoff: LiftoffState
    work_tau: float
    dissipated: float
    dropped_at_reset: float
    energy_touchdown: float
    energy_liftoff: float
    peak_friction: float
    reverse_rotation: bool
    x_touchdown: float
    stance: StanceTrajectory | None

    @property
    def period(self) -> float:
        return self.stance_time + self.flight_time

    @property
    def duty_factor(self) -> float:
        return self.stance_time / self.period

    @property
    def flight_fraction(self) -> float:
        return self.flight_time / self.period

    @property
    def stride_length(self) -> float:
        """Forward travel of the mass over one stride (the next touchdown repeats x_TD)."""
        return self.liftoff.x - self.x_touchdown + self.liftoff.xdot * self.flight_time

    @property
    def average_speed(self) -> float:
        return self.stride_length / self.period


def _check_state(beta: float, v: float, alpha: float) -> None:
    for name, value in (('beta', beta), ('v', v), ('alpha', alpha)):
        if not math.isfinite(value):
            msg = f'{name} = {value!r} must be finite'
            raise ParameterError(msg)
    if v < 0.0:
        msg = f'v = {v!r} must be >= 0'
        raise ParameterError(msg)
    if not 0.0 < beta < math.pi:
        msg = f'beta = {beta!r} rad is outside (0, pi)'
        raise ParameterError(msg)


def params_row(params: ModelParams) -> FloatArray:
    """The kernel's parameter row (l, r, phi0, k, c, Q_theta at full torque, tau_rise)."""
    return np.array([params.l, params.r, params.phi0, params.k, params.c, params.q_theta,
                     params.tau_rise], dtype=np.float64)


def _trajectory(params: ModelParams, beta: float, t: FloatArray, q: FloatArray) -> StanceTrajectory:
    """Fill kinematics and ground force for sampled (theta, phi, theta_dot, phi_dot)."""
    p = params
    n = t.shape[0]
    x = np.empty(n)
    y = np.empty(n)
    xd = np.empty(n)
    yd = np.empty(n)
    fx = np.empty(n)
    fy = np.empty(n)
    for i in range(n):
        th, ph, thd, phd = (float(q[i, 0]), float(q[i, 1]), float(q[i, 2]), float(q[i, 3]))
        x[i], y[i] = dyn.mass_position(th, ph, p.l, p.r, p.phi0, beta)
        xd[i], yd[i] = dyn.mass_velocity(th, ph, thd, phd, p.l, p.r)
        fx[i], fy[i] = dyn.ground_force(th, ph, phd, p.l, p.r, p.phi0, p.k, p.c,
                                        p.q_theta_at(float(t[i])))
    return StanceTrajectory(t=t.copy(), theta=q[:, 0].copy(), phi=q[:, 1].copy(),
                            theta_dot=q[:, 2].copy(), phi_dot=q[:, 3].copy(),
                            x=x, y=y, xdot=xd, ydot=yd, fx=fx, fy=fy)


def _result_from_row(params: ModelParams, beta: float, v: float, alpha: float, row: FloatArray,
                     stance: StanceTrajectory | None) -> StrideResult:
    from tdrslip_core.model import kernel as K

    code = int(row[K.O_STATUS])
    lo = LiftoffState(*(float(row[i]) for i in (K.O_TH, K.O_PH, K.O_THD, K.O_PHD,
                                                K.O_X, K.O_Y, K.O_XD, K.O_YD)))
    return StrideResult(
        ok=code == Failure.OK, reason=Failure(code).reason, beta=beta, v=v, alpha=alpha,
        next_v=float(row[K.O_V]), next_alpha=float(row[K.O_ALPHA]),
        stance_time=float(row[K.O_T_STANCE]), flight_time=float(row[K.O_T_FLIGHT]),
        liftoff=lo, work_tau=float(row[K.O_WORK]), dissipated=float(row[K.O_DISS]),
        dropped_at_reset=float(row[K.O_DROP]), energy_touchdown=float(row[K.O_E_TD]),
        energy_liftoff=float(row[K.O_E_LO]), peak_friction=float(row[K.O_FRICTION]),
        reverse_rotation=bool(row[K.O_REVERSE] > 0.5), x_touchdown=float(row[K.O_X_TD]),
        stance=stance,
    )


def simulate_stride(params: ModelParams, beta: float, v: float, alpha: float, *,
                    samples: int = 101, rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL,
                    t_max: float = DEFAULT_T_MAX,
                    method: Literal['compiled', 'reference'] = 'compiled') -> StrideResult:
    """Simulate one stride from touchdown.

    Parameters
    ----------
    params : ModelParams
        Dimensionless model.
    beta, v, alpha : float
        Landing angle (rad), touchdown speed, touchdown angle below the horizontal (rad).
    samples : int
        Number of stance samples (uniform in time, the last one at liftoff); 0 for none.
    rtol, atol : float
        Integrator tolerances.
    method : {'compiled', 'reference'}
        The compiled DOP853 kernel, or scipy's solve_ivp(DOP853) as an independent reference.
    """
    _check_state(beta, v, alpha)
    if samples < 0 or samples == 1:
        msg = f'samples = {samples!r} must be 0 or >= 2'
        raise ParameterError(msg)
    if method == 'reference':
        return _reference_stride(params, beta, v, alpha, samples=samples, rtol=rtol, atol=atol,
                                 t_max=t_max)
    if method != 'compiled':
        msg = f"method = {method!r} must be 'compiled' or 'reference'"
        raise ParameterError(msg)
    from tdrslip_core.model import kernel as K

    p = params_row(params)
    row = np.empty(K.NOUT)
    empty_t = np.empty(0)
    K.stride_one(p, beta, v, alpha, rtol, atol, t_max, empty_t, np.empty((1, K.NSTATE + 1)), row)
    stance = None
    # Stance ended at liftoff (flight checks come after): sample it.
    if samples and int(row[K.O_STATUS]) in (Failure.OK, Failure.BACKWARD_LIFTOFF,
                                            Failure.APEX_BELOW_TOUCHDOWN):
        t_end = float(row[K.O_T_STANCE])
        t_s = np.linspace(0.0, t_end, samples)[:-1]
        buf = np.empty((samples + 2, K.NSTATE + 1))
        row2 = np.empty(K.NOUT)
        n = K.stride_one(p, beta, v, alpha, rtol, atol, t_max, t_s, buf, row2)
        if row2[K.O_STATUS] != row[K.O_STATUS] or n != samples:
            msg = (f'sampled re-integration disagrees with the first pass (status '
                   f'{int(row2[K.O_STATUS])} vs {int(row[K.O_STATUS])}, {n} of {samples} samples)')
            raise RuntimeError(msg)
        stance = _trajectory(params, beta, buf[:n, 0], buf[:n, 1:5])
        # The dense samples can only raise the friction peak found at step ends and crossings.
        loaded = stance.fy >= K.FRICTION_MIN_FY
        if loaded.any():
            row[K.O_FRICTION] = max(float(row[K.O_FRICTION]),
                                    float(np.max(np.abs(stance.fx[loaded]) / stance.fy[loaded])))
    return _result_from_row(params, beta, v, alpha, row, stance)


def _reference_stride(params: ModelParams, beta: float, v: float, alpha: float, *, samples: int,
                      rtol: float, atol: float, t_max: float) -> StrideResult:
    """The same stride with scipy solve_ivp(DOP853) and a terminal liftoff event."""
    from scipy.integrate import solve_ivp

    from tdrslip_core.model import kernel as K

    p = params
    row = np.full(K.NOUT, math.nan)
    th0, ph0 = beta, p.phi0
    xd0, yd0 = v * math.cos(alpha), -v * math.sin(alpha)
    thd0, phd0 = dyn.joint_rates(th0, ph0, xd0, yd0, p.l, p.r)
    y_td = dyn.touchdown_height(beta, p.l, p.r, p.phi0)
    row[K.O_X_TD] = dyn.mass_position(th0, ph0, p.l, p.r, p.phi0, beta)[0]
    row[K.O_E_TD] = 0.5 * v * v + y_td
    fy0 = dyn.ground_force(th0, ph0, phd0, p.l, p.r, p.phi0, p.k, p.c, p.q_theta_at(0.0))[1]
    row[K.O_FY_TD] = fy0

    def rhs(t: float, s: FloatArray) -> list[float]:
        q = p.q_theta_at(t)  # eq. (6) with the torque profile
        thdd, phdd, _, _ = dyn.accelerations(s[0], s[1], s[2], s[3], p.l, p.r, p.phi0, p.k, p.c, q)
        return [s[2], s[3], thdd, phdd, q * s[2], p.c * s[3] * s[3]]

    def liftoff(t: float, s: FloatArray) -> float:
        return dyn.ground_force(s[0], s[1], s[3], p.l, p.r, p.phi0, p.k, p.c, p.q_theta_at(t))[1]

    def rim(_t: float, s: FloatArray) -> float:
        return math.cos(s[1] - s[0])

    def straight(_t: float, s: FloatArray) -> float:
        return abs(math.sin(s[1]) + math.cos(s[0])) - K.SINGULAR_TOL

    liftoff.terminal = True  # type: ignore[attr-defined]
    liftoff.direction = -1.0  # type: ignore[attr-defined]
    rim.terminal = True  # type: ignore[attr-defined]
    rim.direction = -1.0  # type: ignore[attr-defined]
    straight.terminal = True  # type: ignore[attr-defined]
    straight.direction = -1.0  # type: ignore[attr-defined]

    if fy0 < -1e-12:
        row[K.O_STATUS] = Failure.NEGATIVE_FORCE_AT_TOUCHDOWN
        return _result_from_row(params, beta, v, alpha, row, None)
    sol = solve_ivp(rhs, (0.0, t_max), [th0, ph0, thd0, phd0, 0.0, 0.0], method='DOP853',
                    rtol=rtol, atol=atol, events=[liftoff, rim, straight], dense_output=samples > 0,
                    first_step=1e-6)
    if sol.status == 1 and sol.t_events[0].size:
        code = Failure.OK
        t_end = float(sol.t_events[0][0])
        s_end = sol.y_events[0][0]
    elif sol.status == 1:
        which = 1 if sol.t_events[1].size else 2
        code = Failure.RIM_THROUGH_GROUND if which == 1 else Failure.SINGULAR_LEG
        t_end = float(sol.t_events[which][0])
        s_end = sol.y_events[which][0]
    else:
        code = Failure.STANCE_TOO_LONG if sol.status == 0 else Failure.NON_FINITE
        t_end = float(sol.t[-1])
        s_end = sol.y[:, -1]
    th, ph, thd, phd = (float(s_end[0]), float(s_end[1]), float(s_end[2]), float(s_end[3]))
    if code == Failure.OK and liftoff(float(sol.t[1]), sol.y[:, 1]) <= 0.0 and fy0 <= 1e-12:
        code = Failure.NEGATIVE_FORCE_AT_TOUCHDOWN
    x, y = dyn.mass_position(th, ph, p.l, p.r, p.phi0, beta)
    xd, yd = dyn.mass_velocity(th, ph, thd, phd, p.l, p.r)
    spring = 0.5 * p.k * (ph - p.phi0) ** 2
    row[[K.O_T_STANCE, K.O_TH, K.O_PH, K.O_THD, K.O_PHD, K.O_X, K.O_Y, K.O_XD, K.O_YD]] = (
        t_end, th, ph, thd, phd, x, y, xd, yd)
    row[K.O_WORK], row[K.O_DISS], row[K.O_DROP] = float(s_end[4]), float(s_end[5]), spring
    row[K.O_E_LO] = 0.5 * (xd * xd + yd * yd) + y + spring
    thd_all = sol.y[2]
    row[K.O_REVERSE] = float(thd_all.min() < 0.0 < thd_all.max())
    row[K.O_STEPS] = sol.t.size - 1
    stance = None
    if samples and sol.sol is not None:
        t_s = np.linspace(0.0, t_end, samples)
        q = sol.sol(t_s).T
        q[-1, :] = s_end
        stance = _trajectory(params, beta, t_s, q[:, :4])
        ok = stance.fy >= K.FRICTION_MIN_FY
        row[K.O_FRICTION] = float(np.max(np.abs(stance.fx[ok]) / stance.fy[ok])) if ok.any() else 0.0
    if code == Failure.OK:
        if not xd > 0.0:
            code = Failure.BACKWARD_LIFTOFF
        else:
            disc = yd * yd + 2.0 * (y - y_td)
            tf = yd + math.sqrt(disc) if disc > 0.0 else -1.0
            if not tf > 0.0:
                code = Failure.APEX_BELOW_TOUCHDOWN
            else:
                yd_td = yd - tf
                row[K.O_T_FLIGHT] = tf
                row[K.O_V] = math.hypot(xd, yd_td)
                row[K.O_ALPHA] = math.atan2(-yd_td, xd)
    row[K.O_STATUS] = code
    return _result_from_row(params, beta, v, alpha, row, stance)
