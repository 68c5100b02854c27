"""Numerics of the running experiments' analysis (paper Sec. IV, Fig. 8 and 9): arrays in, arrays out.

Stride segmentation (`segment_contacts`, `strides_from_contacts`): the plates' summed vertical
force with hysteresis - a contact starts where the force rises above ``off`` and becomes one only
if it then exceeds ``on`` before falling below ``off`` again; touchdown and liftoff are the
linearly interpolated crossings of ``off``. Noise that crosses ``off`` but never ``on`` (flight,
sensor noise) is no contact. A stride runs from one touchdown to the next (one model period:
one tripod's stance, then flight).

Strides fully on the plates (`strides_on_plates`): the bag carries no plate poses, so the plate
layout along x is an input; a stride counts when the body CoM (odometry) stays, for the whole
stride, at least the robot's reach (largest |hip x| + leg length, from the URDF) inside the
plates' span - then every foot of either tripod is on a plate.

Normalisation and the model overlay (`normalise`, `model_on_grid`): each stride is resampled on
s = (t - t_touchdown) / T_stride in [0, 1]; the model's prediction (t from its touchdown over one
model period T_model) on s = t / T_model. Both are aligned at touchdown and each is stretched by
its own period, so a stride that is longer than the model's is compared phase by phase.

Foot slip (`contact_slip`): planar kinematics of each leg in the x-z plane from odometry
(position, pitch) and /joint_states (hip q, passive joint psi, both about +y like the pitch):
rim centre c = p_body + R(pitch) (hip + R(q) (knee + R(psi) c_rim)). On flat ground a circular
rim that rolls without slipping has its contact point at rest: slip velocity = dc_x/dt - r
d(pitch + q + psi)/dt, evaluated where the rim's lowest point is within ``contact_tol`` of the
ground (z = 0).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
G = 9.81


@dataclass(frozen=True)
class Contacts:
    """Contact intervals: touchdown and liftoff times (s), same length, td[i] < lo[i] < td[i + 1]."""

    touchdown: FloatArray
    liftoff: FloatArray


@dataclass(frozen=True)
class Strides:
    """Strides from touchdown k to touchdown k + 1, with the liftoff in between."""

    start: FloatArray
    liftoff: FloatArray
    end: FloatArray

    @property
    def period(self) -> FloatArray:
        return np.asarray(self.end - self.start, dtype=np.float64)

    @property
    def flight_fraction(self) -> FloatArray:
        """Share of each stride without ground contact (eq.: (T - T_stance) / T)."""
        return np.asarray((self.end - self.liftoff) / self.period, dtype=np.float64)

    def select(self, mask: npt.NDArray[np.bool_]) -> Strides:
        return Strides(self.start[mask], self.liftoff[mask], self.end[mask])

    def __len__(self) -> int:
        return int(self.start.size)


def _crossing(t: FloatArray, y: FloatArray, i: int, level: float) -> float:
    """Time where y crosses level between samples i and i + 1 (linear interpolation)."""
    y0, y1 = y[i], y[i + 1]
    if y1 == y0:
        return float(t[i + 1])
    return float(t[i] + (level - y0) / (y1 - y0) * (t[i + 1] - t[i]))


def segment_contacts(t: FloatArray, fz: FloatArray, *, on: float, off: float) -> Contacts:
    """Contact intervals of a vertical force trace with hysteresis (see the module docstring).

    Contacts cut by the start or the end of the trace are dropped.
    """
    t = np.asarray(t, dtype=np.float64)
    fz = np.asarray(fz, dtype=np.float64)
    if t.shape != fz.shape or t.ndim != 1:
        msg = f't and fz must be 1-D of the same length, got {t.shape} and {fz.shape}'
        raise ValueError(msg)
    if not off < on:
        msg = f'off = {off!r} must be below on = {on!r}'
        raise ValueError(msg)
    above = fz > off
    if t.size < 2:
        return Contacts(np.empty(0), np.empty(0))
    edges = np.diff(above.astype(np.int8))
    rises = np.flatnonzero(edges == 1)  # above[i] False, above[i + 1] True
    falls = np.flatnonzero(edges == -1)
    tds: list[float] = []
    los: list[float] = []
    strong = fz > on
    cum = np.concatenate([[0], np.cumsum(strong)])
    for r in rises:
        k = np.searchsorted(falls, r)
        if k >= falls.size:
            break  # still in contact at the end of the trace
        f = falls[k]
        if cum[f + 1] - cum[r + 1] > 0:  # some sample in (r, f] exceeds on
            tds.append(_crossing(t, fz, int(r), off))
            los.append(_crossing(t, fz, int(f), off))
    return Contacts(np.asarray(tds), np.asarray(los))


def strides_from_contacts(c: Contacts) -> Strides:
    """Stride k: touchdown k, its liftoff, touchdown k + 1."""
    if c.touchdown.size < 2:
        return Strides(np.empty(0), np.empty(0), np.empty(0))
    return Strides(c.touchdown[:-1].copy(), c.liftoff[:-1].copy(), c.touchdown[1:].copy())


def strides_on_plates(strides: Strides, t: FloatArray, x: FloatArray, *, x_min: float, x_max: float,
                      reach: float) -> npt.NDArray[np.bool_]:
    """Mask of the strides during which x(t) stays in [x_min + reach, x_max - reach]."""
    lo, hi = x_min + reach, x_max - reach
    out = np.zeros(len(strides), dtype=bool)
    for i, (a, b) in enumerate(zip(strides.start, strides.end, strict=True)):
        sel = (t >= a) & (t <= b)
        if sel.any() and t[0] <= a and t[-1] >= b:
            xs = np.interp([a, b], t, x)
            out[i] = bool(np.all(x[sel] >= lo) and np.all(x[sel] <= hi) and np.all(xs >= lo)
                          and np.all(xs <= hi))
    return out


def grid(n: int = 101) -> FloatArray:
    """Normalised stride time s in [0, 1]."""
    return np.linspace(0.0, 1.0, n)


def normalise(t: FloatArray, y: FloatArray, strides: Strides, s: FloatArray) -> FloatArray:
    """y resampled on each stride's normalised time: shape (len(strides), s.size)."""
    out = np.empty((len(strides), s.size))
    for i, (a, b) in enumerate(zip(strides.start, strides.end, strict=True)):
        out[i] = np.interp(a + s * (b - a), t, y)
    return out


def model_on_grid(prediction: FloatArray, s: FloatArray, period_s: float | None = None) -> FloatArray:
    """The model's channels vx, vz, fx, fz (4, s.size) at normalised time s = t / T_model.

    prediction: (5, N) rows t_s (from touchdown), vx, vz, fx, fz; T_model = period_s, by default
    the last sample time (the prediction covers exactly one stride).
    """
    t = prediction[0]
    period = float(t[-1] - t[0]) if period_s is None else float(period_s)
    if not period > 0.0:
        msg = f'model period = {period!r} s must be > 0'
        raise ValueError(msg)
    tt = t[0] + s * period
    return np.stack([np.interp(tt, t, row) for row in prediction[1:]])


@dataclass(frozen=True)
class MeanStd:
    mean: FloatArray
    std: FloatArray
    n: int


def mean_std(traces: Sequence[FloatArray] | FloatArray) -> MeanStd:
    """Mean and (population, ddof = 0) standard deviation over the first axis."""
    arr = np.asarray(traces, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[0] == 0:
        shape = arr.shape[1:] if arr.ndim > 1 else ()
        nan = np.full(shape, np.nan)
        return MeanStd(nan, nan.copy(), 0)
    return MeanStd(np.asarray(arr.mean(axis=0)), np.asarray(arr.std(axis=0)), int(arr.shape[0]))


def rmse(a: FloatArray, b: FloatArray) -> float:
    """Root mean square of a - b (NaN for empty input)."""
    d = np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64)
    return float(np.sqrt(np.mean(d * d))) if d.size else math.nan


def amplitude(traces: FloatArray) -> FloatArray:
    """Half peak-to-peak of each row."""
    arr = np.asarray(traces, dtype=np.float64)
    return np.asarray(0.5 * (arr.max(axis=1) - arr.min(axis=1)), dtype=np.float64)


def stride_mean(t: FloatArray, y: FloatArray, strides: Strides) -> FloatArray:
    """Time average of y over each whole stride (trapezoid on the samples plus the ends)."""
    out = np.empty(len(strides))
    for i, (a, b) in enumerate(zip(strides.start, strides.end, strict=True)):
        inner = (t > a) & (t < b)
        tt = np.concatenate([[a], t[inner], [b]])
        yy = np.concatenate([[np.interp(a, t, y)], y[inner], [np.interp(b, t, y)]])
        out[i] = np.trapezoid(yy, tt) / (b - a)
    return out


def stride_speed(t: FloatArray, x: FloatArray, strides: Strides) -> FloatArray:
    """Average forward speed of each stride: displacement over period."""
    return np.asarray((np.interp(strides.end, t, x) - np.interp(strides.start, t, x)) / strides.period,
                      dtype=np.float64)


def _rot(a: FloatArray, x: FloatArray, z: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Rotate (x, z) about +y by angle a (x' = x cos a + z sin a, z' = -x sin a + z cos a)."""
    c, s = np.cos(a), np.sin(a)
    return x * c + z * s, -x * s + z * c


@dataclass(frozen=True)
class LegGeometry:
    hip_x: float
    hip_z: float
    knee_x: float
    knee_z: float
    rim_cx: float
    rim_cz: float
    r: float


def contact_slip(t: FloatArray, body_x: FloatArray, body_z: FloatArray, pitch: FloatArray,
                 q: FloatArray, psi: FloatArray, qdot: FloatArray, psidot: FloatArray,
                 pitch_rate: FloatArray, leg: LegGeometry, *, contact_tol: float = 0.005
                 ) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
    """Slip velocity of one leg's rim contact (m/s, + = forward) and the in-contact mask.

    All inputs are sampled at the times t (see the module docstring for the kinematics).
    """
    kx, kz = _rot(psi, np.full_like(psi, leg.rim_cx), np.full_like(psi, leg.rim_cz))
    bx, bz = _rot(q, leg.knee_x + kx, leg.knee_z + kz)
    wx, wz = _rot(pitch, leg.hip_x + bx, leg.hip_z + bz)
    cx, cz = body_x + wx, body_z + wz
    vx = np.gradient(cx, t)
    omega = pitch_rate + qdot + psidot
    slip = np.asarray(vx - leg.r * omega, dtype=np.float64)
    contact = np.asarray(cz - leg.r < contact_tol)
    return slip, contact
