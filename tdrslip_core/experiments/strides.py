"""Numerics of the running experiments' analysis (paper Sec. IV, Fig. 8 and 9): arrays in, arrays out.

Stride segmentation (`segment_contacts`, `strides_from_contacts`): the plates' summed vertical
force with hysteresis - a contact starts where the force rises above ``off`` and becomes one only
if it then exceeds ``on`` before falling below ``off`` again; touchdown and liftoff are the
linearly interpolated crossings of ``off``. Noise that crosses ``off`` but never ``on`` (flight,
sensor noise) is no contact; a bounce shorter than ``min_gap_s`` does not split a stance and a
graze shorter than ``min_contact_s`` is no stance (both 10 ms in the report). A stride runs
from one touchdown to the next (one model period: one tripod's stance, then flight).

Strides fully on the plates: the bag carries no plate poses, so the plates' span along x is an
input. `contacts_on_plates` (used when the URDF is in the bag): a stride counts when every rim
that touches the ground during it (kinematics below; lowest rim point within 1 cm of z = 0)
does so with its centre inside the span (x, and y less half the rim width) - then all the
ground force is on the plates.
`strides_on_plates` (fallback without URDF): the body CoM (odometry) stays, for the whole
stride, at least a reach (largest |hip x| + leg length) inside the span.

Normalisation and the model overlay (`normalise`, `model_on_grid`): each stride is resampled on
s = (t - t_touchdown) / T_stride in [0, 1]; the model's prediction (t from its touchdown over one
model period T_model) on s = t / T_model. Both are aligned at touchdown and each is stretched by
its own period, so a stride that is longer than the model's is compared phase by phase.

Foot slip (`rim_kinematics`): kinematics of each leg from odometry (position, orientation,
angular velocity) and /joint_states (hip q, passive joint psi, both about the body's +y): rim
centre c = p_body + R_body (hip + R_y(q) (knee + R_y(psi) c_rim)). On flat ground a circular rim
that rolls without slipping has its contact point at rest; slip velocity = forward velocity of
the rim's lowest point (dc/dt + omega_rim x (contact - c)), evaluated where that point is within
``contact_tol`` of the ground (z = 0).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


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


def segment_contacts(t: FloatArray, fz: FloatArray, *, on: float, off: float, min_gap_s: float = 0.0,
                     min_contact_s: float = 0.0) -> Contacts:
    """Contact intervals of a vertical force trace with hysteresis (see the module docstring).

    Then contacts separated by less than ``min_gap_s`` are merged (a rim bouncing at touchdown
    is one stance) and contacts shorter than ``min_contact_s`` dropped (a foot grazing a plate
    in flight). Contacts cut by the start or the end of the trace are dropped.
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
            td, lo = _crossing(t, fz, int(r), off), _crossing(t, fz, int(f), off)
            if los and td - los[-1] < min_gap_s:
                los[-1] = lo
            else:
                tds.append(td)
                los.append(lo)
    keep = [i for i in range(len(tds)) if los[i] - tds[i] >= min_contact_s]
    return Contacts(np.asarray([tds[i] for i in keep]), np.asarray([los[i] for i in keep]))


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


def without_gaps(strides: Strides, t: FloatArray, *, max_dt: float) -> npt.NDArray[np.bool_]:
    """Mask of the strides whose samples t have no gap longer than max_dt (lost messages)."""
    gaps = np.flatnonzero(np.diff(t) > max_dt)
    out = np.ones(len(strides), dtype=bool)
    for g in gaps:
        out &= ~((t[g + 1] > strides.start) & (t[g] < strides.end))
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
    hip_y: float = 0.0


@dataclass(frozen=True)
class RimKinematics:
    """One leg's rim over time (world): centre, slip velocity and contact."""

    cx: FloatArray
    cy: FloatArray
    cz: FloatArray
    slip: FloatArray  # forward (world x) velocity of the rim's lowest point
    contact: npt.NDArray[np.bool_]  # lowest point of the rim within contact_tol of the ground


def rim_kinematics(t: FloatArray, position: FloatArray, rotation: FloatArray, angular_velocity: FloatArray,
                   q: FloatArray, psi: FloatArray, qdot: FloatArray, psidot: FloatArray, leg: LegGeometry, *,
                   contact_tol: float = 0.005) -> RimKinematics:
    """Rim centre, slip velocity and contact of one leg; all inputs sampled at the times t.

    position (n, 3) world, rotation (n, 3, 3) body to world, angular_velocity (n, 3) body frame.
    The leg chain hip -> R_y(q) -> knee -> R_y(psi) -> rim centre lies in the body's x-z plane
    (all joint axes are the body's +y); it is placed in the world by the full body rotation, so
    roll and yaw count. The rim's lowest point is r sqrt(1 - n_z^2) below its centre (n: the
    rim's axis, the body's y in the world); the contact point's velocity is
    v_centre + omega_rim x (contact - centre), omega_rim = R (omega_body + (q_dot + psi_dot) e_y).
    """
    kx, kz = _rot(psi, np.full_like(psi, leg.rim_cx), np.full_like(psi, leg.rim_cz))
    bx, bz = _rot(q, leg.knee_x + kx, leg.knee_z + kz)
    local = np.stack([leg.hip_x + bx, np.full_like(bx, leg.hip_y), leg.hip_z + bz], axis=1)
    centre = position + np.einsum('nij,nj->ni', rotation, local)
    axis = rotation[:, :, 1]
    drop = leg.r * np.sqrt(np.clip(1.0 - axis[:, 2] ** 2, 0.0, 1.0))
    omega_body = angular_velocity.copy()
    omega_body[:, 1] += qdot + psidot
    omega = np.einsum('nij,nj->ni', rotation, omega_body)
    down = np.stack([axis[:, 0] * axis[:, 2], axis[:, 1] * axis[:, 2], axis[:, 2] ** 2 - 1.0], axis=1)
    norm = np.linalg.norm(down, axis=1)
    down = down / np.where(norm > 0.0, norm, 1.0)[:, None] * leg.r  # centre -> lowest point of the rim
    v_centre = np.gradient(centre, t, axis=0)
    v_contact = v_centre + np.cross(omega, down)
    cz = centre[:, 2]
    return RimKinematics(np.asarray(centre[:, 0]), np.asarray(centre[:, 1]), np.asarray(cz),
                         np.asarray(v_contact[:, 0], dtype=np.float64), np.asarray(cz - drop < contact_tol))


@dataclass(frozen=True)
class MassModel:
    """The robot's mass distribution from its URDF (link masses and centres of mass).

    body_com: the body link's CoM in the body frame; per leg (all six alike) the beam's CoM
    (x, z) in the beam frame (origin at the hip, rotated by the hip angle q) and the rim's CoM
    (x, z) in the rim frame (origin at the passive joint, rotated by psi); hips (x, y, z) in the
    body frame, in the order of the ``q`` / ``psi`` columns; knee (x, z): the passive joint in
    the beam frame.
    """

    body_mass: float
    body_com: tuple[float, float, float]
    beam_mass: float
    beam_com: tuple[float, float]
    rim_mass: float
    rim_com: tuple[float, float]
    hips: tuple[tuple[float, float, float], ...]
    knee: tuple[float, float]

    @property
    def total_mass(self) -> float:
        return self.body_mass + len(self.hips) * (self.beam_mass + self.rim_mass)


def whole_robot_com_offset(rotation: FloatArray, q: FloatArray, psi: FloatArray, masses: MassModel
                           ) -> FloatArray:
    """Whole-robot centre of mass minus the body origin (n, 3), world axes.

    rotation (n, 3, 3) body to world; q, psi (n, legs): hip and passive-joint angles (about the
    body's +y) in the order of ``masses.hips``. Forward kinematics of the chain body -> R_y(q)
    -> knee -> R_y(psi), each link's CoM weighted by its mass (the legs are 54 % of the robot's
    mass, so the body origin is not the robot's CoM when the legs swing).
    """
    m = masses
    n = q.shape[0]
    acc = np.zeros((n, 3))
    acc += m.body_mass * np.asarray(m.body_com)[None, :]
    bx0, bz0 = m.beam_com
    rx0, rz0 = m.rim_com
    kx0, kz0 = m.knee
    for j, (hx, hy, hz) in enumerate(m.hips):
        bx, bz = _rot(q[:, j], np.full(n, bx0), np.full(n, bz0))
        px, pz = _rot(psi[:, j], np.full(n, rx0), np.full(n, rz0))
        rx, rz = _rot(q[:, j], kx0 + px, kz0 + pz)
        acc[:, 0] += m.beam_mass * (hx + bx) + m.rim_mass * (hx + rx)
        acc[:, 1] += (m.beam_mass + m.rim_mass) * hy
        acc[:, 2] += m.beam_mass * (hz + bz) + m.rim_mass * (hz + rz)
    local = acc / m.total_mass
    return np.asarray(np.einsum('nij,nj->ni', rotation, local), dtype=np.float64)


def whole_robot_com(t: FloatArray, position: FloatArray, velocity: FloatArray, rotation: FloatArray,
                    q: FloatArray, psi: FloatArray, masses: MassModel) -> tuple[FloatArray, FloatArray]:
    """Whole-robot CoM position and velocity (n, 3) at the times t, world frame.

    position, velocity: the body origin's (odometry) at t. The velocity is the body's plus the
    time derivative of the CoM offset (``whole_robot_com_offset``, from the joint angles).
    """
    offset = whole_robot_com_offset(rotation, q, psi, masses)
    d_offset = np.gradient(offset, t, axis=0) if t.size > 1 else np.zeros_like(offset)
    return np.asarray(position + offset, dtype=np.float64), np.asarray(velocity + d_offset, dtype=np.float64)


def contacts_on_plates(strides: Strides, t: FloatArray, rims: Sequence[RimKinematics], *, x_min: float,
                       x_max: float, y_min: float = -math.inf, y_max: float = math.inf
                       ) -> npt.NDArray[np.bool_]:
    """Mask of the strides in which every rim touching the ground does so inside the plates' span.

    Needs samples covering each stride; a stride with a rim in contact outside the span (or
    with no samples) is not on the plates.
    """
    out = np.zeros(len(strides), dtype=bool)
    for i, (a, b) in enumerate(zip(strides.start, strides.end, strict=True)):
        sel = (t >= a) & (t <= b)
        if not sel.any() or t[0] > a or t[-1] < b:
            continue
        ok = True
        for rim in rims:
            c = sel & rim.contact
            ok &= bool(np.all((rim.cx[c] >= x_min) & (rim.cx[c] <= x_max) & (rim.cy[c] >= y_min)
                              & (rim.cy[c] <= y_max)))
        out[i] = ok
    return out
