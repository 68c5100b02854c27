"""Compiled stride evaluator: adaptive DOP853 over the stance, exact liftoff, analytic flight.

One stride per state, many states per call (``stride_batch``, parallel over states). The
stance is integrated with the 8th-order Dormand-Prince pair (Hairer's DOP853 tableau,
taken from scipy so both integrators share one set of coefficients) with scipy's error
norm; liftoff (Fy falls through zero) is located by re-taking the final step with a
bracketing secant (Anderson-Bjoerck) on its length, so the liftoff state is as accurate
as any other step. Flight is the closed form of eq. (9).

Everything here is numba-compiled; the pure-Python equations live in ``dynamics``. This
module is private: ``stride`` and ``return_map`` wrap it with named results.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit, prange
from scipy.integrate._ivp import dop853_coefficients as _dop

from tdrslip_core.model import dynamics as _dyn
from tdrslip_core.model.failures import Failure

# The stage tableau: 12 stages, FSAL 13th evaluation for the error estimate.
N_STAGES = int(_dop.N_STAGES)
A = np.ascontiguousarray(_dop.A[:N_STAGES, :N_STAGES], dtype=np.float64)
B = np.ascontiguousarray(_dop.B, dtype=np.float64)
E3 = np.ascontiguousarray(_dop.E3, dtype=np.float64)
E5 = np.ascontiguousarray(_dop.E5, dtype=np.float64)
C = np.ascontiguousarray(_dop.C[:N_STAGES], dtype=np.float64)  # stage times (torque profile)

NSTATE = 6  # theta, phi, theta_dot, phi_dot, work of tau, damper dissipation

# Status codes as plain ints, compile-time constants for numba (the list: failures.Failure).
OK = int(Failure.OK)
FAIL_NEGATIVE_FORCE_TD = int(Failure.NEGATIVE_FORCE_AT_TOUCHDOWN)
FAIL_RIM_THROUGH_GROUND = int(Failure.RIM_THROUGH_GROUND)
FAIL_MASS_THROUGH_GROUND = int(Failure.MASS_THROUGH_GROUND)
FAIL_STANCE_TOO_LONG = int(Failure.STANCE_TOO_LONG)
FAIL_BACKWARD_LIFTOFF = int(Failure.BACKWARD_LIFTOFF)
FAIL_APEX_BELOW_TD = int(Failure.APEX_BELOW_TOUCHDOWN)
FAIL_SINGULAR = int(Failure.SINGULAR_LEG)
FAIL_NONFINITE = int(Failure.NON_FINITE)
FAIL_BAD_TOUCHDOWN = int(Failure.BAD_TOUCHDOWN)

# Output columns of a stride row.
O_STATUS, O_V, O_ALPHA, O_T_STANCE, O_T_FLIGHT = 0, 1, 2, 3, 4
O_TH, O_PH, O_THD, O_PHD = 5, 6, 7, 8
O_X, O_Y, O_XD, O_YD = 9, 10, 11, 12
O_WORK, O_DISS, O_DROP = 13, 14, 15
O_X_TD, O_FRICTION, O_REVERSE, O_STEPS = 16, 17, 18, 19
O_E_TD, O_E_LO, O_FY_TD = 20, 21, 22
NOUT = 23

# Params row: l, r, phi0, k, c, q_theta (at full torque), tau_rise.
P_L, P_R, P_PHI0, P_K, P_C, P_Q, P_TR = 0, 1, 2, 3, 4, 5, 6
NPARAM = 7

FRICTION_MIN_FY = 0.1  # friction demand |Fx|/Fy is reported where Fy >= 0.1 m g
MAX_STEPS = 20000  # accepted + rejected steps per stance, then give up
# Leg nearly straight: det J = -l r (sin phi + cos theta) close to 0.
SINGULAR_TOL = 2e-2

_acc = njit(cache=True, inline='always', error_model='numpy')(_dyn.accelerations)
_ramp = njit(cache=True, inline='always', error_model='numpy')(_dyn.torque_ramp)


@njit(cache=True, inline='always', error_model='numpy')
def _q(t: float, p: Any) -> Any:
    """Q_theta at time t after touchdown (``dynamics.q_theta_at``, with the jitted ramp):
    p[P_Q] itself when tau_rise = 0, the paper's constant torque, so that path is unchanged."""
    tr = p[P_TR]
    if tr > 0.0 and t < tr:
        return p[P_Q] * _ramp(t / tr)
    return p[P_Q]


@njit(cache=True, inline='always', error_model='numpy')
def _rhs(t: float, y: Any, p: Any, out: Any) -> None:
    q = _q(t, p)
    thdd, phdd, _, _ = _acc(y[0], y[1], y[2], y[3], p[0], p[1], p[2], p[3], p[4], q)
    out[0] = y[2]
    out[1] = y[3]
    out[2] = thdd
    out[3] = phdd
    out[4] = q * y[2]             # dW/dt = Q_theta(t) theta_dot
    out[5] = p[4] * y[3] * y[3]   # dD/dt = c phi_dot^2


@njit(cache=True, error_model='numpy')
def _fy(t: float, y: Any, p: Any) -> float:
    return _acc(y[0], y[1], y[2], y[3], p[0], p[1], p[2], p[3], p[4], _q(t, p))[3]


@njit(cache=True, error_model='numpy')
def _step(t: float, y: Any, f0: Any, h: float, p: Any, K: Any, ynew: Any, fnew: Any,
          ytmp: Any) -> None:
    """One DOP853 step from (t, y) (with f0 = f(t, y)); fills ynew, fnew = f(t + h, ynew) and
    stages K."""
    n = NSTATE
    for j in range(n):
        K[0, j] = f0[j]
    for s in range(1, N_STAGES):
        for j in range(n):
            acc = 0.0
            for m in range(s):
                acc += A[s, m] * K[m, j]
            ytmp[j] = y[j] + h * acc
        _rhs(t + C[s] * h, ytmp, p, K[s])
    for j in range(n):
        acc = 0.0
        for m in range(N_STAGES):
            acc += B[m] * K[m, j]
        ynew[j] = y[j] + h * acc
    _rhs(t + h, ynew, p, fnew)
    for j in range(n):
        K[N_STAGES, j] = fnew[j]


@njit(cache=True, error_model='numpy')
def _error_norm(K: Any, h: float, y: Any, ynew: Any, rtol: float, atol: float) -> float:
    """scipy's DOP853 error norm (5th- and 3rd-order estimates blended)."""
    e5 = 0.0
    e3 = 0.0
    for j in range(NSTATE):
        sc = atol + max(abs(y[j]), abs(ynew[j])) * rtol
        a5 = 0.0
        a3 = 0.0
        for m in range(N_STAGES + 1):
            a5 += E5[m] * K[m, j]
            a3 += E3[m] * K[m, j]
        e5 += (a5 / sc) ** 2
        e3 += (a3 / sc) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * NSTATE)


@njit(cache=True, error_model='numpy')
def _hermite_fy(t: float, y: Any, f: Any, ynew: Any, fnew: Any, h: float, s: float, p: Any,
                tmp: Any) -> float:
    """Fy on the cubic Hermite interpolant of a step from t, at t + s, s in [0, h]."""
    x = s / h
    h00 = (1.0 + 2.0 * x) * (1.0 - x) ** 2
    h10 = x * (1.0 - x) ** 2
    h01 = x * x * (3.0 - 2.0 * x)
    h11 = x * x * (x - 1.0)
    for j in range(4):
        tmp[j] = h00 * y[j] + h10 * h * f[j] + h01 * ynew[j] + h11 * h * fnew[j]
    return _fy(t + s, tmp, p)


@njit(cache=True, error_model='numpy')
def _hermite_root(t: float, y: Any, f: Any, ynew: Any, fnew: Any, h: float, fa: float, fb: float,
                  p: Any, tmp: Any) -> tuple[float, float]:
    """Root of Fy on the step's Hermite interpolant (Illinois) and the slope there."""
    a = 0.0
    b = h
    side = 0
    m = 0.5 * h
    for _ in range(100):
        m = (a * fb - b * fa) / (fb - fa)
        if not (a < m < b):
            m = 0.5 * (a + b)
        fm = _hermite_fy(t, y, f, ynew, fnew, h, m, p, tmp)
        if fm > 0.0:
            a = m
            fa = fm
            if side == 1:
                fb *= 0.5
            side = 1
        else:
            b = m
            fb = fm
            if side == -1:
                fa *= 0.5
            side = -1
        if abs(fm) < 1e-15 or b - a <= 1e-16 * h:
            break
    ds = 1e-6 * h
    lo = max(m - ds, 0.0)
    hi = min(m + ds, h)
    slope = (_hermite_fy(t, y, f, ynew, fnew, h, hi, p, tmp)
             - _hermite_fy(t, y, f, ynew, fnew, h, lo, p, tmp)) / (hi - lo)
    if not slope < 0.0:
        slope = (fb - fa) / h if fb != fa else -1.0
    return m, slope


@njit(cache=True, error_model='numpy')
def _friction_at_crossing(t: float, y: Any, f: Any, ynew: Any, fnew: Any, h: float, fa: float,
                          fb: float, p: Any, tmp: Any) -> float:
    """|Fx|/Fy where Fy crosses FRICTION_MIN_FY inside a step (Hermite interpolant, bisection).

    With a hip torque the friction demand grows as Fy falls, so its maximum over the loaded
    stance sits at this crossing; step ends alone would make it depend on the step sequence.
    """
    a = 0.0
    b = h
    ga = fa - FRICTION_MIN_FY
    for _ in range(50):
        m = 0.5 * (a + b)
        gm = _hermite_fy(t, y, f, ynew, fnew, h, m, p, tmp) - FRICTION_MIN_FY
        if (gm > 0.0) == (ga > 0.0):
            a = m
            ga = gm
        else:
            b = m
    s = 0.5 * (a + b)
    _hermite_fy(t, y, f, ynew, fnew, h, s, p, tmp)
    _, _, fx, fyv = _acc(tmp[0], tmp[1], tmp[2], tmp[3], p[0], p[1], p[2], p[3], p[4], _q(t + s, p))
    return abs(fx) / max(fyv, FRICTION_MIN_FY)


@njit(cache=True, inline='always', error_model='numpy')
def _pushes_at_touchdown(fy0: float, y: Any, f: Any, p: Any, K: Any, ynew: Any, fnew: Any,
                         ytmp: Any) -> bool:
    """The ground force at touchdown is not pulling: Fy > 0, or Fy = 0 and positive just after."""
    if not fy0 > -1e-12:
        return False
    if fy0 <= 1e-12:
        # Fy = 0 at touchdown (R-SLIP: spring at rest, no torque): its sign just after
        # touchdown decides, before any step could step over a short negative dip.
        _step(0.0, y, f, 1e-7, p, K, ynew, fnew, ytmp)
        if not _fy(1e-7, ynew, p) > 0.0:
            return False
    return True


@njit(cache=True, inline='always', error_model='numpy')
def _liftoff_step(t: float, y: Any, f: Any, ynew: Any, fnew: Any, h_try: float, fy_prev: float,
                  fy_new: float, p: Any, K: Any, ytmp: Any, fl: Any, yl: Any) -> tuple[float, bool]:
    """(h, pulls): the step from t to liftoff (Fy = 0, eq. (10)) within an accepted step whose end
    has Fy <= 0, by safeguarded Newton from the Hermite estimate, the state there left in ytmp;
    pulls when the force is already negative just after a touchdown with Fy = 0."""
    a_h = 0.0
    fa_root = fy_prev
    if fy_prev <= 1e-12:
        # Only at touchdown (R-SLIP has Fy = 0 exactly there): look just after it.
        # If the force is already negative the leg would pull on the ground.
        h_probe = 1e-6 * h_try
        _step(t, y, f, h_probe, p, K, ytmp, fl, yl)
        fa_root = _fy(t + h_probe, ytmp, p)
        if not fa_root > 0.0:
            return 0.0, True
        a_h = h_probe
    b_h = h_try
    m_h, slope = _hermite_root(t, y, f, ynew, fnew, h_try, max(fy_prev, fa_root), fy_new, p, ytmp)
    for _ in range(60):
        if not (a_h < m_h < b_h):
            m_h = 0.5 * (a_h + b_h)
        _step(t, y, f, m_h, p, K, ytmp, fl, yl)
        fm = _fy(t + m_h, ytmp, p)
        if fm > 0.0:
            a_h = m_h
        else:
            b_h = m_h
        if abs(fm) < 1e-14 or b_h - a_h <= 1e-15:
            break
        m_h = m_h - fm / slope
    return m_h, False


@njit(cache=True, inline='always', error_model='numpy')
def _leg_geometry_failure(th: float, ph: float, l: float, r: float) -> int:
    """OK, or why the leg pose is impossible: rim or mass through the ground, leg singular."""
    if math.cos(ph - th) <= 0.0:
        return FAIL_RIM_THROUGH_GROUND
    if r + r * math.sin(ph - th) + l * math.sin(th) <= 0.0:
        return FAIL_MASS_THROUGH_GROUND
    if abs(math.sin(ph) + math.cos(th)) < SINGULAR_TOL:
        return FAIL_SINGULAR
    return OK


@njit(cache=True, inline='always', error_model='numpy')
def _write_stance(out: Any, status: int, t: float, y: Any, friction: float, reversed_: bool,
                  steps: int) -> None:
    """The stance's columns of a stride row: status, duration, end state, work, statistics."""
    out[O_STATUS] = status
    out[O_T_STANCE] = t
    out[O_TH] = y[0]
    out[O_PH] = y[1]
    out[O_THD] = y[2]
    out[O_PHD] = y[3]
    out[O_WORK] = y[4]
    out[O_DISS] = y[5]
    out[O_FRICTION] = friction
    out[O_REVERSE] = 1.0 if reversed_ else 0.0
    out[O_STEPS] = steps


@njit(cache=True, error_model='numpy')
def integrate_stance(p: Any, beta: float, y0: Any, rtol: float, atol: float, t_max: float,
                     t_samples: Any, samples: Any, out: Any) -> int:
    """Integrate one stance from touchdown state y0 to liftoff.

    Fills ``out`` (a stride row) with the liftoff state and stance statistics, and, when
    ``t_samples`` is non-empty, ``samples[i] = (t, theta, phi, theta_dot, phi_dot, W, D)``
    at those times (steps are shortened to land on them) followed by the liftoff state.
    Returns the number of sample rows written.
    """
    n = NSTATE
    K = np.empty((N_STAGES + 1, n))
    y = y0.copy()
    f = np.empty(n)
    ynew = np.empty(n)
    fnew = np.empty(n)
    ytmp = np.empty(n)
    yl = np.empty(n)
    fl = np.empty(n)
    _rhs(0.0, y, p, f)
    l, r = p[P_L], p[P_R]

    fy0 = _fy(0.0, y, p)
    out[O_FY_TD] = fy0
    if not _pushes_at_touchdown(fy0, y, f, p, K, ynew, fnew, ytmp):
        out[O_STATUS] = FAIL_NEGATIVE_FORCE_TD
        return 0
    n_samp = t_samples.shape[0]
    i_samp = 0
    n_rec = 0
    t = 0.0
    h = 2e-2  # typical accepted step at rtol 1e-12; the controller adapts at once
    fy_prev = fy0
    thd_min = y[2]
    thd_max = y[2]
    friction = 0.0
    steps = 0
    rejects = 0
    status = -1
    while status < 0:
        # Shorten the step to hit the next sample time.
        h_try = h
        hit_sample = False
        if i_samp < n_samp:
            if t_samples[i_samp] <= t:
                samples[n_rec, 0] = t
                for j in range(n):
                    samples[n_rec, 1 + j] = y[j]
                n_rec += 1
                i_samp += 1
                continue
            if t + h_try >= t_samples[i_samp]:
                h_try = t_samples[i_samp] - t
                hit_sample = True
        if (h_try < 1e-12 * (1.0 + t) and not hit_sample) or steps + rejects > MAX_STEPS + n_samp:
            status = FAIL_NONFINITE  # step size underflow or runaway step count
            break
        _step(t, y, f, h_try, p, K, ynew, fnew, ytmp)
        err = _error_norm(K, h_try, y, ynew, rtol, atol)
        if not math.isfinite(err):
            rejects += 1
            h = 0.2 * h_try
            continue
        if err > 1.0:
            rejects += 1
            h = h_try * max(0.2, 0.9 * err ** (-1.0 / 8.0))
            continue
        # Accepted.
        steps += 1
        if err == 0.0:
            fac = 10.0
        else:
            fac = min(10.0, max(0.2, 0.9 * err ** (-1.0 / 8.0)))
        h_next = h_try * fac
        fy_new = _fy(t + h_try, ynew, p)
        if fy_new <= 0.0:
            m_h, pulls = _liftoff_step(t, y, f, ynew, fnew, h_try, fy_prev, fy_new, p, K, ytmp, fl, yl)
            if pulls:
                status = FAIL_NEGATIVE_FORCE_TD
                break
            # Liftoff state: the last trial step (|Fy| at round-off level), in ytmp.
            t = t + m_h
            for j in range(n):
                y[j] = ytmp[j]
            status = OK
        else:
            if (fy_prev - FRICTION_MIN_FY) * (fy_new - FRICTION_MIN_FY) < 0.0:
                dem = _friction_at_crossing(t, y, f, ynew, fnew, h_try, fy_prev, fy_new, p, ytmp)
                if dem > friction:
                    friction = dem
            t = t + h_try
            for j in range(n):
                y[j] = ynew[j]
                f[j] = fnew[j]
            fy_prev = fy_new
            if hit_sample:
                t = t_samples[i_samp]  # land exactly; h keeps the controller's value
            else:
                h = h_next
        # Checks on the new state.
        if y[2] < thd_min:
            thd_min = y[2]
        if y[2] > thd_max:
            thd_max = y[2]
        th = y[0]
        ph = y[1]
        _, _, fx, fyv = _acc(th, ph, y[2], y[3], p[0], p[1], p[2], p[3], p[4], _q(t, p))
        if fyv >= FRICTION_MIN_FY:
            dem = abs(fx) / fyv
            if dem > friction:
                friction = dem
        for j in range(n):
            if not math.isfinite(y[j]):
                status = FAIL_NONFINITE
        if status > 0:
            break
        # The leg-geometry checks apply to the liftoff state too (a liftoff step may end
        # with the rim through the ground).
        bad_leg = _leg_geometry_failure(th, ph, l, r)
        if bad_leg != OK:
            status = bad_leg
            break
        if status == OK:
            break
        if t > t_max:
            status = FAIL_STANCE_TOO_LONG
            break
    _write_stance(out, status, t, y, friction, thd_min < 0.0 < thd_max, steps)
    if n_samp > 0:
        samples[n_rec, 0] = t
        for j in range(n):
            samples[n_rec, 1 + j] = y[j]
        n_rec += 1
    return n_rec


@njit(cache=True, error_model='numpy')
def stride_one(p: Any, beta: float, v: float, alpha: float, rtol: float, atol: float,
               t_max: float, t_samples: Any, samples: Any, out: Any) -> int:
    """One stride from touchdown (beta, v, alpha) to the next touchdown; fills ``out``."""
    for j in range(NOUT):
        out[j] = math.nan
    out[O_STATUS] = FAIL_BAD_TOUCHDOWN
    l, r, phi0, k = p[P_L], p[P_R], p[P_PHI0], p[P_K]
    if not (math.isfinite(v) and math.isfinite(alpha) and math.isfinite(beta)) or v < 0.0:
        return 0
    th = beta
    ph = phi0
    a11 = -r * (1.0 + math.sin(ph - th)) - l * math.sin(th)
    a12 = r * (1.0 + math.sin(ph - th))
    a21 = -r * math.cos(ph - th) + l * math.cos(th)
    a22 = r * math.cos(ph - th)
    det = a11 * a22 - a12 * a21
    if abs(det) < 1e-12 or math.cos(ph - th) <= 0.0:
        out[O_STATUS] = FAIL_SINGULAR if abs(det) < 1e-12 else FAIL_RIM_THROUGH_GROUND
        return 0
    xd = v * math.cos(alpha)
    yd = -v * math.sin(alpha)
    y0 = np.empty(NSTATE)
    y0[0] = th
    y0[1] = ph
    y0[2] = (a22 * xd - a12 * yd) / det
    y0[3] = (-a21 * xd + a11 * yd) / det
    y0[4] = 0.0
    y0[5] = 0.0
    y_td = r + r * math.sin(ph - th) + l * math.sin(th)
    x_td = -r * math.cos(ph - th) + l * math.cos(th)
    out[O_X_TD] = x_td
    out[O_E_TD] = 0.5 * v * v + y_td
    n_rec = integrate_stance(p, beta, y0, rtol, atol, t_max, t_samples, samples, out)
    # Liftoff kinematics.
    th = out[O_TH]
    ph = out[O_PH]
    thd = out[O_THD]
    phd = out[O_PHD]
    u = ph - th
    x = r * (ph - phi0 - th + beta) - r * math.cos(u) + l * math.cos(th)
    y = r + r * math.sin(u) + l * math.sin(th)
    xdl = r * (1.0 + math.sin(u)) * (phd - thd) - l * math.sin(th) * thd
    ydl = r * math.cos(u) * (phd - thd) + l * math.cos(th) * thd
    out[O_X] = x
    out[O_Y] = y
    out[O_XD] = xdl
    out[O_YD] = ydl
    spring = 0.5 * k * (ph - phi0) ** 2
    out[O_DROP] = spring
    out[O_E_LO] = 0.5 * (xdl * xdl + ydl * ydl) + y + spring
    if out[O_STATUS] != OK:
        return n_rec
    # Eq. (11): forward motion at liftoff.
    if not xdl > 0.0:
        out[O_STATUS] = FAIL_BACKWARD_LIFTOFF
        return n_rec
    # Eq. (9), (10), (12): ballistic flight to the touchdown height, descending.
    disc = ydl * ydl + 2.0 * (y - y_td)
    if disc <= 0.0:
        out[O_STATUS] = FAIL_APEX_BELOW_TD
        return n_rec
    tf = ydl + math.sqrt(disc)
    if not tf > 0.0:
        out[O_STATUS] = FAIL_APEX_BELOW_TD
        return n_rec
    yd_td = ydl - tf
    out[O_T_FLIGHT] = tf
    out[O_V] = math.sqrt(xdl * xdl + yd_td * yd_td)
    out[O_ALPHA] = math.atan2(-yd_td, xdl)
    out[O_STATUS] = OK
    return n_rec


@njit(cache=True, parallel=True, error_model='numpy')
def stride_batch(params: Any, beta: Any, v: Any, alpha: Any, rtol: float, atol: float,
                 t_max: float) -> Any:
    """Strides for N states; params (N, NPARAM), beta/v/alpha (N,). Returns (N, NOUT)."""
    n = v.shape[0]
    out = np.empty((n, NOUT))
    for i in prange(n):
        t_s = np.empty(0)
        s = np.empty((1, NSTATE + 1))
        stride_one(params[i], beta[i], v[i], alpha[i], rtol, atol, t_max, t_s, s, out[i])
    return out
