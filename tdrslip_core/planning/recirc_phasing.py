"""Recirculation phased against the other tripod's stance (issue 11, template to anchor).

The template's legs are massless; the robot's are 54 % of its mass. A recirculating leg
(mass m, centre of mass r(q) from the hip) pulls on the body with -m z_rel''(t), z_rel(q) the
height of its centre of mass above the hip. Over the other tripod's stance [t_s, t_e] the
mean of that pull is

    -m (z_rel'(t_e) - z_rel'(t_s)) / T_s,    z_rel' = dz_rel/dq qdot,

so it depends only on the leg's vertical velocity when the other tripod touches down and lifts
off. With the single recirculation of ``gait.recirculation`` the legs pass over the top at their
fastest during the other's stance, and the body is pulled up by 0.8-1.0 of the model's mean
stance force (docs/decisions.md, "Issue 11: why the robot's stance is shorter").

The phased recirculation splits the recirculation (from liftoff, T_s + 2 T_f) into three pieces:

1. the first flight (T_f): ``gait.recirculation`` (the plan's flat-topped shape p) from
   (q_LO, qdot_LO) to (q_a, omega);
2. the other tripod's stance (T_s): constant rate omega, q = q_a + omega (t - T_f): no tangential
   acceleration, so no hip-torque reaction on the body while the other tripod is on the ground;
3. the second flight (T_f): ``gait.recirculation`` from (q_a + omega T_s, omega) to
   (q_TD + 2 pi, qdot_TD).

Position and rate are continuous. (q_a, omega) is chosen (``choose_phasing``) to make the mean
pull above as small as the motors allow: among the grid's candidates whose two flight pieces keep
the rate in [0, the no-load speed] and need no more stall torque than the motor has on its
torque-speed line (leg inertia x acceleration, as the planner's hip_torque check; where the
single recirculation already needs more speed or torque, up to that), the smallest |mean pull|;
ties go to the smaller stall torque. When no candidate pulls less than the single recirculation
the gait keeps the single one.

``recirculation_feedforward``: the hip torque that the recirculating leg needs, leg inertia x
qddot + the leg's own weight about the hip, so that the PD does not supply it late (optional:
``RecirculationTiming.feedforward``; it did not help in simulation, docs/decisions.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tdrslip_core.model.params import SIM_GRAVITY as G
from tdrslip_core.planning.gait import TWO_PI, ModelPlan, recirculation

if TYPE_CHECKING:
    from tdrslip_core.planning.planner import RobotLimits

FloatArray = NDArray[np.float64]

#: Grid of the search in ``choose_phasing`` (per axis, coarse and refined): rates omega and the
#: share of the flights' travel in the first flight.
PHASING_GRID = 21
#: Samples per flight piece for the rate and torque checks.
PHASING_SAMPLES = 101


@dataclass(frozen=True)
class Phasing:
    """The phased recirculation of one plan: travel in the first flight q_a - q_LO (rad), the
    rate through the other tripod's stance omega (rad/s), and the figures it was chosen on: the
    mean vertical pull per leg on the body during the other's stance (N, > 0 upwards on the body;
    ``pull_single_n`` is the single recirculation's), and the stall torque it needs (N m)."""

    travel_first: float
    rate: float
    pull_n: float
    pull_single_n: float
    stall_torque: float


def _z_rel_slope(q: FloatArray | float, leg_com: tuple[float, float]) -> FloatArray:
    """dz_rel/dq: the leg's centre-of-mass height above the hip is z_rel = -x0 sin q + z0 cos q
    (R_y(q) of the URDF's (x0, z0) at q = 0)."""
    x0, z0 = leg_com
    q = np.asarray(q, dtype=np.float64)
    return np.asarray(-x0 * np.cos(q) - z0 * np.sin(q), dtype=np.float64)


def mean_pull(q_start: FloatArray | float, v_start: FloatArray | float, q_end: FloatArray | float,
              v_end: FloatArray | float, stance_s: float, limits: RobotLimits) -> FloatArray:
    """Mean vertical force (N, > 0 up) one recirculating leg puts on the body over the other
    tripod's stance, from its (q, qdot) at that stance's touchdown and liftoff:
    -m (z_rel'(t_e) - z_rel'(t_s)) / T_s (gravity and the body's own acceleration excluded)."""
    ze = _z_rel_slope(q_end, limits.leg_com) * np.asarray(v_end, dtype=np.float64)
    zs = _z_rel_slope(q_start, limits.leg_com) * np.asarray(v_start, dtype=np.float64)
    return np.asarray(-limits.leg_mass * (ze - zs) / stance_s, dtype=np.float64)


def _stall_needed(tau: FloatArray, qdot: FloatArray, hip_speed: float) -> FloatArray:
    """Per row: the stall torque for which tau stays on the torque-speed line (planner's
    _stall_torque_needed, vectorized over the last axis)."""
    w = np.abs(qdot)
    driving = tau * qdot > 0.0
    room = 1.0 - w / hip_speed
    with np.errstate(divide='ignore', invalid='ignore'):
        need = np.where(driving, np.where(room > 0.0, np.abs(tau) / np.maximum(room, 1e-300), np.inf),
                        np.abs(tau))
    return np.asarray(np.max(need, axis=-1), dtype=np.float64)


def choose_phasing(plan: ModelPlan, limits: RobotLimits) -> Phasing | None:
    """The phased recirculation of ``plan`` within ``limits`` (module docstring), or None when no
    candidate on the grid keeps the flights inside the motor's torque-speed line (or within what the
single recirculation already demands, where that is more) with less pull than the single
recirculation. The search: a
    PHASING_GRID x PHASING_GRID grid over (omega, share of the flights' travel in the first flight),
    then the same grid again over the best cell's neighbours."""
    ts, tf, p = plan.stance_s, plan.flight_s, plan.recirculation_shape
    q0, v0 = plan.q_liftoff, plan.qdot_liftoff
    q1, v1 = plan.q_touchdown + TWO_PI, plan.qdot_touchdown
    travel = q1 - q0
    # The single recirculation's state at the other tripod's touchdown and liftoff.
    h = ts + 2.0 * tf
    qs, vs, _ = recirculation(np.array([tf / h, (tf + ts) / h]), h, q0, v0, q1, v1, p)
    pull_single = float(mean_pull(qs[0], vs[0], qs[1], vs[1], ts, limits))
    s = np.linspace(0.0, 1.0, PHASING_SAMPLES)[None, :]
    # What the single recirculation already demands (the planner may have accepted a plan whose
    # recirculation needs more than the motor line): the phased one may demand as much, no more.
    _, vr, ar = recirculation(np.linspace(0.0, 1.0, 2 * PHASING_SAMPLES), h, q0, v0, q1, v1, p)
    speed_cap = max(limits.hip_speed, float(np.max(vr)))
    need_single = float(_stall_needed(limits.leg_inertia * ar, vr, limits.hip_speed))
    torque_cap = max(limits.hip_torque, need_single) if math.isfinite(need_single) else limits.hip_torque

    def evaluate(om: FloatArray, fr: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        d1 = fr * (travel - om * ts)  # the first flight's share of the travel left for the flights
        _, va, aa = recirculation(s, tf, 0.0, v0, d1[:, None], om[:, None], p)
        _, vb, ab = recirculation(s, tf, 0.0, om[:, None], (travel - om * ts - d1)[:, None], v1, p)
        ok = ((va.min(axis=1) >= 0.0) & (vb.min(axis=1) >= 0.0)
              & (va.max(axis=1) <= speed_cap) & (vb.max(axis=1) <= speed_cap))
        stall = np.maximum(_stall_needed(limits.leg_inertia * aa, va, limits.hip_speed),
                           _stall_needed(limits.leg_inertia * ab, vb, limits.hip_speed))
        ok &= stall <= torque_cap
        pull = mean_pull(q0 + d1, om, q0 + d1 + om * ts, om, ts, limits)
        return ok, stall, pull, d1

    om_max = min(limits.hip_speed, travel / ts)
    d_om, d_fr = om_max / (PHASING_GRID - 1), 1.0 / (PHASING_GRID - 1)
    best: tuple[float, float, float, float, float] | None = None  # |pull|, stall, om, fr, d1
    om_lo, om_hi, fr_lo, fr_hi = 0.0, om_max, 0.0, 1.0
    for _ in range(2):
        om, fr = (x.ravel() for x in np.meshgrid(np.linspace(om_lo, om_hi, PHASING_GRID),
                                                 np.linspace(fr_lo, fr_hi, PHASING_GRID), indexing='ij'))
        ok, stall, pull, d1 = evaluate(om, fr)
        if np.any(ok):
            idx = np.flatnonzero(ok)
            i = int(idx[np.lexsort((stall[idx], np.abs(pull[idx])))[0]])
            cand = (abs(float(pull[i])), float(stall[i]), float(om[i]), float(fr[i]), float(d1[i]))
            if best is None or cand[:2] < best[:2]:
                best = cand
        if best is None:
            return None
        om_lo, om_hi = max(0.0, best[2] - d_om), min(om_max, best[2] + d_om)
        fr_lo, fr_hi = max(0.0, best[3] - d_fr), min(1.0, best[3] + d_fr)
    assert best is not None
    om_b, d1_b = best[2], best[4]
    pull_b = float(mean_pull(q0 + d1_b, om_b, q0 + d1_b + om_b * ts, om_b, ts, limits))
    if abs(pull_b) >= abs(pull_single):
        return None  # no gain over the single recirculation
    return Phasing(d1_b, om_b, pull_b, pull_single, best[1])


def phased_recirculation(tau: ArrayLike, first_s: FloatArray | float, other_s: FloatArray | float,
                         second_s: FloatArray | float, q0: FloatArray | float, v0: FloatArray | float,
                         q1: FloatArray | float, v1: FloatArray | float, travel_first: FloatArray | float,
                         rate: FloatArray | float, shape: FloatArray | float
                         ) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Position, rate and acceleration of the phased recirculation at times tau (s) from liftoff:
    first flight (``first_s``), the other tripod's stance at constant ``rate`` (``other_s``), second
    flight (``second_s``), from (q0, v0) to (q1, v1)."""
    tau = np.asarray(tau, dtype=np.float64)
    f1, f2, st = (np.asarray(x, dtype=np.float64) for x in (first_s, second_s, other_s))
    om = np.asarray(rate, dtype=np.float64)
    qa = np.asarray(q0, dtype=np.float64) + np.asarray(travel_first, dtype=np.float64)
    qb = qa + om * st
    s1 = np.clip(tau / f1, 0.0, 1.0)
    s3 = np.clip((tau - f1 - st) / f2, 0.0, 1.0)
    qa1, va1, aa1 = recirculation(s1, f1, q0, v0, qa, om, shape)
    qc, vc, ac = recirculation(s3, f2, qb, om, q1, v1, shape)
    first = tau <= f1
    second = tau >= f1 + st
    q = np.where(first, qa1, np.where(second, qc, qa + om * (tau - f1)))
    v = np.where(first, va1, np.where(second, vc, om))
    a = np.where(first, aa1, np.where(second, ac, 0.0))
    return (np.asarray(q, dtype=np.float64), np.asarray(v, dtype=np.float64),
            np.asarray(a, dtype=np.float64))


def recirculation_feedforward(q: ArrayLike, qddot: ArrayLike, limits: RobotLimits) -> FloatArray:
    """Hip torque (N m) that moves a recirculating leg along q(t): leg inertia about the hip x
    qddot + the leg's weight about the hip, m g dz_rel/dq (the motor holds the leg up; body's
    acceleration excluded)."""
    q = np.asarray(q, dtype=np.float64)
    return np.asarray(limits.leg_inertia * np.asarray(qddot, dtype=np.float64)
                      + limits.leg_mass * G * _z_rel_slope(q, limits.leg_com), dtype=np.float64)


@dataclass
class RecirculationTiming:
    """What ``TripodGait`` needs to phase its recirculations: the robot's limits, with the
    phasing of each plan computed once (``phasing``). ``feedforward``: also command the leg's
    inertia and weight torque in recirculation (``recirculation_feedforward``)."""

    limits: RobotLimits
    feedforward: bool = False
    # Keyed by id(plan); the plan is kept alongside so that its id cannot be reused.
    _cache: dict[int, tuple[ModelPlan, Phasing | None]] = field(default_factory=dict, repr=False)

    def phasing(self, plan: ModelPlan) -> Phasing | None:
        key = id(plan)
        if key not in self._cache:
            self._cache[key] = (plan, choose_phasing(plan, self.limits))
        return self._cache[key][1]


def describe(ph: Phasing | None) -> str:
    """One line for logs."""
    if ph is None:
        return 'phased recirculation: none within the limits, single recirculation kept'
    return (f'phased recirculation: {math.degrees(ph.travel_first):.0f} deg in the first flight, '
            f'{ph.rate:.1f} rad/s through the other stance; mean pull {ph.pull_n:.2f} N per leg '
            f'(single {ph.pull_single_n:.2f} N), stall torque {ph.stall_torque:.2f} N m')
