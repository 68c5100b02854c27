"""The leg's rotary damper (Section III): viscometer design rule, Table II, free-vibration fit.

The damper is a coaxial-cylinder (Couette) viscometer run backwards: an inner cylinder of
radius r1 turns in an outer one of radius r2, the gap filled with silicone oil of dynamic
viscosity eta over a length l. Eq. (26) gives the torque per relative angular velocity,

    c_t = tau / d_omega = 4 pi l eta / (1/r1^2 - 1/r2^2) = 4 pi l eta r1^2 r2^2 / (r2^2 - r1^2),

written here with the denominator in the order that makes c_t > 0 (the paper prints
1/r2^2 - 1/r1^2, which is negative for r1 < r2).

The built dampers were measured by free vibration: the leg's spring k_t and damper c_t
with the leg's inertia I form I theta'' + c_t theta' + k_t theta = 0, so a released leg
rings down as theta(t) = A exp(-s t) cos(w_d t + psi) + offset with s = c_t / 2I and
w_n^2 = k_t / I = w_d^2 + s^2. Hence c_t / k_t = 2 s / w_n^2, and c_t follows from k_t.
Table II reports w (read as the undamped w_n: it is the only reading under which its c/k
row follows from its w and c/2I rows), c/2I, c/k, the design c_t and the measured c_t.

The free-vibration records are read by tdrslip_ros.io.decay_csv.
"""

from __future__ import annotations

import itertools
import math
import warnings
from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import OptimizeWarning, curve_fit

FloatArray = NDArray[np.float64]

#: Per-leg torsional spring of the built legs, N m/rad (the c_t row of Table II is c/k times this).
TABLE_II_K_T: Final = 7.0


class DamperError(ValueError):
    """Bad damper input or data that cannot be identified; the message is one line."""


# ---------------------------------------------------------------------------------------------
# Design: eq. (23)-(26)
# ---------------------------------------------------------------------------------------------

def _positive(name: str, value: float) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        msg = f'{name} must be a number, got {value!r}'
        raise DamperError(msg) from None
    if not math.isfinite(x) or x <= 0.0:
        msg = f'{name} must be a positive finite number, got {value!r}'
        raise DamperError(msg)
    return x


def dynamic_viscosity(kinematic_viscosity_cst: float, density: float) -> float:
    """Dynamic viscosity in Pa s from kinematic viscosity in cSt (= mm^2/s) and density in kg/m^3."""
    nu = _positive('kinematic_viscosity_cst', kinematic_viscosity_cst)
    rho = _positive('density', density)
    return nu * 1e-6 * rho


def design_damping(inner_radius: float, outer_radius: float, length: float, viscosity: float) -> float:
    """Rotational damping c_t (N m s/rad) of a coaxial-cylinder damper, eq. (26) with c_t > 0.

    inner_radius r1 and outer_radius r2 in m (r1 < r2), wetted ``length`` in m, dynamic
    ``viscosity`` in Pa s. Laminar Couette flow, no slip, no end effects (assumptions (i)-(v)).
    """
    r1 = _positive('inner_radius', inner_radius)
    r2 = _positive('outer_radius', outer_radius)
    length_m = _positive('length', length)
    eta = _positive('viscosity', viscosity)
    if r1 >= r2:
        msg = f'inner_radius ({r1:g} m) must be smaller than outer_radius ({r2:g} m)'
        raise DamperError(msg)
    return 4.0 * math.pi * length_m * eta * r1 * r1 * r2 * r2 / ((r2 - r1) * (r2 + r1))


# ---------------------------------------------------------------------------------------------
# Table II and the presets the rest of the project uses
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class OilRow:
    """One column of Table II as printed (per leg)."""

    name: str
    kinematic_viscosity_cst: float  # mm^2/s
    natural_frequency: float  # w, rad/s
    decay_rate: float  # c/2I, 1/s
    c_over_k: float  # s
    design_c_t: float  # N m s/rad
    measured_c_t: float  # N m s/rad
    error: float  # |design - measured| / design, as printed


TABLE_II: Final[tuple[OilRow, ...]] = (
    OilRow('200k', 200_000.0, 64.88, 21.0, 0.0099, 0.07, 0.069, 0.005),
    OilRow('500k', 500_000.0, 62.07, 28.5, 0.0148, 0.09, 0.1036, 0.15),
    OilRow('1M', 1_000_000.0, 62.831, 47.2, 0.0239, 0.17, 0.1674, 0.015),
)

#: Per-leg c_t in N m s/rad: legs without oil and the measured row of Table II.
DAMPER_PRESETS: Final[dict[str, float]] = {'none': 0.0, **{row.name: row.measured_c_t for row in TABLE_II}}

_PRESET_ALIASES: Final[dict[str, str]] = {
    'none': 'none', '0k': 'none',
    '200k': '200k', '200000': '200k', '200,000': '200k',
    '500k': '500k', '500000': '500k', '500,000': '500k',
    '1m': '1M', '1000k': '1M', '1000000': '1M', '1,000,000': '1M', '1000,000': '1M',
}


def resolve_damper(setting: str | float) -> float:
    """Per-leg c_t in N m s/rad for a preset name or a non-negative number.

    Presets (case-insensitive): 'none', '200k', '500k', '1M' (also '1m', '1000k' and the
    viscosity spelled out, e.g. '500000'). Any other string must parse as a c_t >= 0.
    """
    valid = ', '.join(DAMPER_PRESETS)
    if isinstance(setting, str):
        key = setting.strip().lower()
        if key in _PRESET_ALIASES:
            return DAMPER_PRESETS[_PRESET_ALIASES[key]]
        try:
            value = float(key)
        except ValueError:
            msg = (f'damper setting {setting!r} is neither a preset ({valid}) '
                   'nor a non-negative c_t in N m s/rad')
            raise DamperError(msg) from None
    elif isinstance(setting, bool) or not isinstance(setting, int | float):
        msg = f'damper setting {setting!r} must be a preset name ({valid}) or a number'
        raise DamperError(msg)
    else:
        value = float(setting)
    if not math.isfinite(value) or value < 0.0:
        msg = f'damper setting {setting!r} must be a finite c_t >= 0 N m s/rad or a preset ({valid})'
        raise DamperError(msg)
    return value


# ---------------------------------------------------------------------------------------------
# Free-vibration identification
# ---------------------------------------------------------------------------------------------

MIN_SAMPLES: Final = 20
MIN_CYCLES: Final = 1.5
MIN_R_SQUARED: Final = 0.9
#: Below this total amplitude loss over the record a ring-down cannot be told from a sustained oscillation.
MIN_TOTAL_DECAY: Final = 0.05


@dataclass(frozen=True)
class FreeVibrationFit:
    """Damped-oscillator fit of a free-vibration record; every ``*_std`` is a 1-sigma uncertainty.

    natural_frequency w_n (rad/s), decay_rate s = c/2I (1/s), c_over_k = 2 s / w_n^2 (s),
    c_t = c_over_k * k_t (N m s/rad, k_t taken as exact). The fitted model is
    theta(t) = amplitude exp(-s (t - t0)) cos(w_d (t - t0) + phase) + offset, t0 = t[0].
    """

    natural_frequency: float
    natural_frequency_std: float
    decay_rate: float
    decay_rate_std: float
    c_over_k: float
    c_over_k_std: float
    c_t: float
    c_t_std: float
    damped_frequency: float
    damped_frequency_std: float
    damping_ratio: float
    amplitude: float
    phase: float
    offset: float
    k_t: float
    residual_rms: float
    r_squared: float
    n_samples: int
    cycles: float


def damped_oscillation(t: ArrayLike, amplitude: float, decay_rate: float, damped_frequency: float,
                       phase: float = 0.0, offset: float = 0.0) -> FloatArray:
    """theta(t) = amplitude exp(-decay_rate t) cos(damped_frequency t + phase) + offset."""
    tt = np.asarray(t, dtype=np.float64)
    out: FloatArray = amplitude * np.exp(-decay_rate * tt) * np.cos(damped_frequency * tt + phase) + offset
    return out


def _model(tt: FloatArray, a: float, b: float, s: float, wd: float, c: float) -> FloatArray:
    # Linear in (a, b, c): theta = exp(-s t) (a cos wd t + b sin wd t) + c; no phase wrap-around.
    env = np.exp(np.clip(-s * tt, -700.0, 700.0))
    out: FloatArray = env * (a * np.cos(wd * tt) + b * np.sin(wd * tt)) + c
    return out


def _model_jac(tt: FloatArray, a: float, b: float, s: float, wd: float, c: float) -> FloatArray:
    env = np.exp(np.clip(-s * tt, -700.0, 700.0))
    cos, sin = np.cos(wd * tt), np.sin(wd * tt)
    osc = a * cos + b * sin
    jac: FloatArray = np.column_stack((env * cos, env * sin, -tt * env * osc,
                                       tt * env * (b * cos - a * sin), np.ones_like(tt)))
    return jac


def _linear_part(tt: FloatArray, y: FloatArray, s: float, wd: float) -> tuple[FloatArray, float]:
    """Best (a, b, c) for fixed (s, wd) and the residual sum of squares (variable projection)."""
    env = np.exp(np.clip(-s * tt, -700.0, 700.0))
    basis = np.column_stack((env * np.cos(wd * tt), env * np.sin(wd * tt), np.ones_like(tt)))
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    resid = y - basis @ coef
    return coef.astype(np.float64), float(resid @ resid)


_GRID_SAMPLES: Final = 1500


def _initial_guess(tt: FloatArray, y: FloatArray) -> tuple[float, float]:
    """(s, w_d) to start the fit from: FFT peak, zero crossings and log-decrement, refined on a grid.

    A heavily damped ring-down (Table II's 1M oil has a damping ratio of 0.75) is down in the
    noise after a cycle, so the estimates use only the part of the record above the noise
    floor, taken from the record's last fifth.
    """
    n = tt.size
    span = float(tt[-1])
    dt = span / (n - 1)
    w_min, w_nyquist = 2.0 * math.pi / span, math.pi / dt
    # Uniform resampling for the FFT (the record may be unevenly sampled).
    tu = np.linspace(0.0, span, n)
    yu = np.interp(tu, tt, y)
    tail = yu[-max(n // 5, 2):]
    yc = yu - float(np.median(tail))
    noise = float(np.std(tail))
    above = np.flatnonzero(np.abs(yc) > 5.0 * noise)
    n_active = int(above[-1]) + 1 if above.size and above[-1] >= 8 else n
    # FFT peak of the active part, no window (a decay is its own window), zero-padded.
    m = max(8 * n_active, 4096)
    spec = np.abs(np.fft.rfft(yc[:n_active], n=m))
    freqs = 2.0 * math.pi * np.fft.rfftfreq(m, d=dt)
    spec[freqs < w_min] = 0.0
    wd_candidates = [float(freqs[int(np.argmax(spec))])]
    # Zero crossings with hysteresis (a crossing counts once the signal passes +-2 noise).
    level = np.where(yc[:n_active] > 2.0 * noise, 1, np.where(yc[:n_active] < -2.0 * noise, -1, 0))
    nonzero = np.flatnonzero(level)
    switches = nonzero[1:][level[nonzero[1:]] != level[nonzero[:-1]]]
    crossings = tu[switches]
    if crossings.size >= 2:
        wd_candidates.append(math.pi / float(np.median(np.diff(crossings))))
    wd_candidates = [w for w in wd_candidates if w_min <= w < w_nyquist] or [w_min]
    # Log-decrement between successive extrema of |yc| (one per half period).
    s_candidates: list[float] = []
    if crossings.size >= 2:
        extrema = [(float(tu[i0 + j]), float(abs(yc[i0 + j])))
                   for i0, i1 in itertools.pairwise(switches) if i1 > i0
                   for j in [int(np.argmax(np.abs(yc[i0:i1])))]]
        if len(extrema) >= 2:
            (ta, pa), (tb, pb) = extrema[:2]
            if pa > 0.0 and pb > 0.0 and tb > ta:
                s_candidates.append(math.log(pa / pb) / (tb - ta))
    # Refine on (s, w_d) grids, around the candidates and over the whole band, judged by the
    # residual of the linear least squares in the remaining parameters (variable projection).
    # Long records are thinned for the grid only, keeping >= 8 samples per candidate period.
    step = max(1, min(n // _GRID_SAMPLES, int(w_nyquist / (8.0 * max(wd_candidates)))))
    tg, yg = tt[::step], y[::step]
    zetas = np.array([-0.05, -0.01, 0.0, 0.01, 0.03, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.5])
    wd_grid = np.concatenate([w * np.geomspace(0.5, 2.0, 15) for w in wd_candidates]
                             + [np.geomspace(w_min, 0.5 * w_nyquist / step, 40)])
    best: tuple[float, float, float] = (math.inf, 0.0, wd_candidates[0])
    for wd in wd_grid:
        if not 0.0 < wd < w_nyquist / step:
            continue
        s_values = np.concatenate((np.array(s_candidates), wd * zetas))
        rss = _grid_rss(tg, yg, s_values, float(wd))
        k = int(np.argmin(rss))
        if rss[k] < best[0]:
            best = (float(rss[k]), float(s_values[k]), float(wd))
    return best[1], best[2]


def _grid_rss(tt: FloatArray, y: FloatArray, s_values: FloatArray, wd: float) -> FloatArray:
    """Residual sum of squares of the linear fit in (a, b, c) for each s at one w_d (normal equations)."""
    env = np.exp(np.clip(-np.outer(s_values, tt), -300.0, 300.0))
    basis = np.stack((env * np.cos(wd * tt), env * np.sin(wd * tt), np.ones_like(env)), axis=-1)  # (S, n, 3)
    basis /= np.maximum(np.linalg.norm(basis, axis=1, keepdims=True), 1e-300)  # scaling leaves the fit
    basis_t = basis.transpose(0, 2, 1)
    gram = basis_t @ basis
    rhs = basis_t @ y  # (S, 3)
    coef = (np.linalg.pinv(gram) @ rhs[:, :, None])[:, :, 0]
    rss: FloatArray = float(y @ y) - np.sum(coef * rhs, axis=1)
    return rss


def _too_few_cycles(wd: float, span: float) -> str:
    cycles = wd * span / (2.0 * math.pi)
    return (f'record spans {cycles:.2f} oscillation cycles (w_d = {wd:.3g} rad/s over {span:.3g} s), '
            f'fewer than {MIN_CYCLES} (too short, overdamped or not oscillating)')


def _checked_record(t: ArrayLike, angle: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """The record as float arrays, time from 0; DamperError unless it can be fitted at all."""
    tt = np.asarray(t, dtype=np.float64).ravel()
    y = np.asarray(angle, dtype=np.float64).ravel()
    if tt.shape != y.shape:
        msg = f't and angle must have the same length, got {tt.size} and {y.size}'
        raise DamperError(msg)
    if tt.size < MIN_SAMPLES:
        msg = f'too few samples for a free-vibration fit: {tt.size} < {MIN_SAMPLES}'
        raise DamperError(msg)
    if not (np.all(np.isfinite(tt)) and np.all(np.isfinite(y))):
        bad = int(np.flatnonzero(~(np.isfinite(tt) & np.isfinite(y)))[0])
        msg = f'non-finite time or angle at sample {bad}'
        raise DamperError(msg)
    steps = np.diff(tt)
    if np.any(steps <= 0.0):
        bad = int(np.flatnonzero(steps <= 0.0)[0]) + 1
        msg = f'time must be strictly increasing; it is not at sample {bad} (t = {tt[bad]:g} s)'
        raise DamperError(msg)
    if float(np.ptp(y)) <= 1e-12 * max(float(np.max(np.abs(y))), 1e-300):
        msg = 'angle is constant: no oscillation to fit'
        raise DamperError(msg)
    return tt - float(tt[0]), y


def _fit_oscillator(tt: FloatArray, y: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Least-squares damped oscillator (a, b, s, w_d, c) and its covariance, from a linear start."""
    span = float(tt[-1])
    s0, wd0 = _initial_guess(tt, y)
    (a0, b0, c0), _ = _linear_part(tt, y, s0, wd0)
    w_nyquist = math.pi * (tt.size - 1) / span
    try:
        # Non-decays may drive the optimiser through overflowing trial steps; they end in the checks below.
        with np.errstate(all='ignore'), warnings.catch_warnings():
            warnings.simplefilter('ignore', OptimizeWarning)
            popt, pcov = curve_fit(
                _model, tt, y, p0=[a0, b0, s0, wd0, c0],
                bounds=([-np.inf, -np.inf, -np.inf, 0.0, -np.inf],
                        [np.inf, np.inf, np.inf, w_nyquist, np.inf]),
                jac=_model_jac, x_scale='jac', max_nfev=1000,
            )
    except (RuntimeError, ValueError, FloatingPointError) as exc:
        if wd0 * span / (2.0 * math.pi) < MIN_CYCLES:  # e.g. overdamped: w_d creeps to 0 without converging
            msg = _too_few_cycles(wd0, span)
        else:
            reason = str(exc).splitlines()[0]
            msg = f'damped-oscillator fit did not converge ({reason}): not a free-vibration decay'
        raise DamperError(msg) from None
    return np.asarray(popt, dtype=np.float64), np.asarray(pcov, dtype=np.float64)


def _check_decay(s: float, s_std: float, wd: float, span: float, r_squared: float) -> None:
    """DamperError unless the fit is a good, decaying oscillation of enough cycles."""
    if r_squared < MIN_R_SQUARED:
        msg = (f'poor damped-oscillator fit (R^2 = {r_squared:.3f} < {MIN_R_SQUARED}): '
               'not a free-vibration decay')
        raise DamperError(msg)
    if s < -3.0 * s_std and math.expm1(-s * span) >= MIN_TOTAL_DECAY:
        msg = (f'amplitude grows (decay rate {s:.3g} +/- {s_std:.2g} 1/s < 0, '
               f'{100.0 * math.expm1(-s * span):.3g} % over the record): not a free-vibration decay')
        raise DamperError(msg)
    if wd * span / (2.0 * math.pi) < MIN_CYCLES:
        raise DamperError(_too_few_cycles(wd, span))
    total_decay = -math.expm1(-s * span)
    if s <= 3.0 * s_std or total_decay < MIN_TOTAL_DECAY:
        msg = (f'amplitude does not decay (decay rate {s:.3g} +/- {s_std:.2g} 1/s, '
               f'{100.0 * total_decay:.1f} % over the record): not a free-vibration decay')
        raise DamperError(msg)


def identify_free_vibration(t: ArrayLike, angle: ArrayLike, k_t: float) -> FreeVibrationFit:
    """Fit a free-vibration ring-down and return w_n, c/2I, c/k and c_t with 1-sigma uncertainties.

    ``t`` in s (strictly increasing), ``angle`` in rad, ``k_t`` in N m/rad. Raises
    DamperError when the record is not a usable decay: non-finite values, too few samples,
    time not increasing, fewer than 1.5 cycles, growing or undamped amplitude, or a poor
    fit (R^2 < 0.9).
    """
    k = _positive('k_t', k_t)
    tt, y = _checked_record(t, angle)
    span = float(tt[-1])
    popt, pcov = _fit_oscillator(tt, y)
    a, b, s, wd, c = (float(v) for v in popt)
    resid = y - _model(tt, a, b, s, wd, c)
    rss = float(resid @ resid)
    r_squared = 1.0 - rss / float(np.sum((y - y.mean()) ** 2))
    if not np.all(np.isfinite(pcov)):
        msg = 'damped-oscillator fit is degenerate (no finite covariance): not a free-vibration decay'
        raise DamperError(msg)
    s_std = math.sqrt(max(float(pcov[2, 2]), 0.0))
    _check_decay(s, s_std, wd, span, r_squared)

    # c/k = 2 s / w_n^2 with w_n^2 = w_d^2 + s^2; uncertainties by the gradients in (s, w_d).
    cov = pcov[2:4, 2:4]
    wn2 = wd * wd + s * s
    wn = math.sqrt(wn2)
    c_over_k = 2.0 * s / wn2
    g_wn = np.array([s / wn, wd / wn])
    g_cok = np.array([2.0 * (wd * wd - s * s) / (wn2 * wn2), -4.0 * s * wd / (wn2 * wn2)])

    def _std(g: FloatArray) -> float:
        return math.sqrt(max(float(g @ cov @ g), 0.0))

    c_over_k_std = _std(g_cok)
    return FreeVibrationFit(
        natural_frequency=wn,
        natural_frequency_std=_std(g_wn),
        decay_rate=s,
        decay_rate_std=s_std,
        c_over_k=c_over_k,
        c_over_k_std=c_over_k_std,
        c_t=c_over_k * k,
        c_t_std=c_over_k_std * k,
        damped_frequency=wd,
        damped_frequency_std=math.sqrt(max(float(cov[1, 1]), 0.0)),
        damping_ratio=s / wn,
        amplitude=math.hypot(a, b),
        phase=math.atan2(-b, a),
        offset=c,
        k_t=k,
        residual_rms=math.sqrt(rss / tt.size),
        r_squared=r_squared,
        n_samples=int(tt.size),
        cycles=wd * span / (2.0 * math.pi),
    )
