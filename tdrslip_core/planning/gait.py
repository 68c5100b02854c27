"""Alternating tripod gait from a TDR-SLIP plan: schedule and hip trajectories, pure in time.

A plan (``ModelPlan``) is one model stance in robot time: theta(t) from touchdown to liftoff,
stance time T_s, flight time T_f, landing angle beta and the hip torque per leg. The model
period is T = T_s + T_f; its stances alternate between tripod A (L1, R2, L3) and tripod B
(R1, L2, R3), so each leg's cycle is 2 T (Section III):

- stance, T_s: the hip angle follows the plan, q = pi/2 - theta(t) (level body; q = 0 is the
  beam straight down, q increasing turns the leg forward), feedforward effort +tau_per_leg
  (it does positive work on forward running, which is +q);
- recirculation, T_s + 2 T_f (two model flights and the other tripod's stance): from
  (q_LO, qdot_LO) to (q_TD + 2 pi, qdot_TD), continuous in position and velocity, effort 0, with
  the flat-topped rate profile of ``recirculation`` (shape p = ``ModelPlan.recirculation_shape``):
  qdot = linear between the end rates + c (1 - |2s - 1|^p), s the fraction of the recirculation.
  p = 2 is the cubic Hermite (parabolic rate); a larger p flattens the top towards the mean
  rate, lowering the peak hip speed at the cost of a larger acceleration near the ends (the
  planner picks p against the motor's torque-speed line). The rate is non-negative whenever both
  end rates are >= 0 and the mean rate exceeds their mean - true for running plans.

All three legs of a tripod get the identical trajectory, and q_B(t) = q_A(t - T) in steady
running, so the tripods are synchronized and in antiphase by construction.

Model strides are numbered k = 0, 1, 2, ...: even k is a stance of tripod A, odd k of tripod
B; stride k adds 2 pi floor(k / 2) to q. They run on a schedule time w; stride 0 touches
down at w = 0 and stride 1 (tripod B) at w = T, where the start-up ramp begins.

Start-up ramp, from t = start_s for ramp_s: from standing (all q = 0, at rest) to running,
    q(t) = q_run(w(t)) - (1 - b(s)) q_run(w_0),   s = (t - start_s) / ramp_s,
with the schedule time slowed down at first, dw/dt = 3 s^2 - 2 s^3 (0 -> 1), and the offset
from the standing pose blended out with the quintic smoothstep b(s) = 10 s^3 - 15 s^4 + 6 s^5.
Position and velocity are continuous, the velocity is 0 at the start, and the legs only turn
forward (q_run(w_0) >= 0 for both tripods when beta <= 90 deg). Effort is scaled by b.

Start-up walk (``start_duty``, optional): with the plan's own timing the ramp passes through
slow strides in which neither tripod is down (a 1M plan has a leg-cycle stance fraction of
0.17), and the body drops onto recirculating legs. With start_duty = d (> 0.5) each tripod
follows u = w + lambda(t) D(w - c_x) instead of w: a periodic time warp (``_WalkWarp``) that
spreads the plan's stance over d of the leg cycle and speeds the recirculation up to match,
so the stances of the two tripods overlap (a walk; the ramp begins with both tripods down,
tripod A ending and tripod B starting its stance). lambda is 1 for the first half of the
ramp and blends to 0 by its end (smoothstep), where the gait is the plan's running gait
exactly; the standing offset is blended out over that first half. Rates stay >= 0.

Plan switch (``TripodGait.with_plan``): at the first liftoff of tripod A at or after the
requested time (and after the ramp), when both tripods are in the air in the model. From
there the schedule follows the new plan: tripod B, in recirculation, is re-targeted from its
current position and velocity to touch down one new flight later (at q_TD of the new plan);
tripod A recirculates from the old plan's liftoff to the new plan's touchdown one new
period after B's. Nothing before the switch changes, so commands already sent stay valid.

Everything is a pure function of the plans, start, ramp and time: evaluating on a fixed
time grid gives the same commands in every run, independent of message timing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tdrslip_core.planning.tripods import HIP_JOINTS, PREDICTION_CHANNELS, TRIPOD_A, TRIPOD_B, TRIPOD_LEGS

if TYPE_CHECKING:
    from tdrslip_core.maps.return_map import FixedPoint
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.recirc_phasing import RecirculationTiming

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

#: Columns of HIP_JOINTS (the command order) that belong to tripod A and B.
TRIPOD_COLUMNS: tuple[tuple[int, ...], tuple[int, ...]] = (
    tuple(HIP_JOINTS.index(f'{leg}_hip') for leg in TRIPOD_A),
    tuple(HIP_JOINTS.index(f'{leg}_hip') for leg in TRIPOD_B),
)
TWO_PI = 2.0 * math.pi
#: Range of the recirculation's shape exponent p: 2 is the cubic Hermite; beyond ~64 the rate
#: profile is a rectangle with near-vertical edges (unbounded acceleration).
RECIRCULATION_SHAPE_MIN = 2.0
RECIRCULATION_SHAPE_MAX = 64.0

Tripod = Literal[0, 1]
Phase = Literal['standing', 'ramp', 'running']


class GaitError(ValueError):
    """A plan or a gait request is unusable; the message names the offending value."""


def _array(name: str, value: ArrayLike) -> FloatArray:
    a = np.array(value, dtype=np.float64)
    if a.ndim != 1 or a.size < 2:
        msg = f'{name} must be a 1-D array of at least 2 samples, got shape {a.shape}'
        raise GaitError(msg)
    if not np.all(np.isfinite(a)):
        msg = f'{name} must be finite'
        raise GaitError(msg)
    a.setflags(write=False)
    return a


def _set_sample_arrays(obj: object, names: tuple[str, ...]) -> None:
    """Validate the frozen dataclass fields ``names`` as 1-D sample arrays of one length (that
    of the first) and store them back as read-only float arrays."""
    n = None
    for name in names:
        a = _array(name, getattr(obj, name))
        if n is not None and a.size != n:
            msg = f'{name} has {a.size} samples, {names[0]} has {n}'
            raise GaitError(msg)
        n = a.size
        object.__setattr__(obj, name, a)


def _finite(name: str, value: float, *, positive: bool = False, nonnegative: bool = False) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        msg = f'{name} must be a number, got {value!r}'
        raise GaitError(msg) from None
    if not math.isfinite(x) or (positive and x <= 0.0) or (nonnegative and x < 0.0):
        need = ' > 0' if positive else ' >= 0' if nonnegative else ''
        msg = f'{name} = {value!r} must be finite{need}'
        raise GaitError(msg)
    return x


@dataclass(frozen=True, eq=False)
class ModelPlan:
    """One model stance in robot units: the leg angle the tripod in stance follows.

    t: sample times from touchdown (0) to liftoff (= stance_s), s, strictly increasing;
    theta, theta_dot, phi, phi_dot: the model's coordinates (rad) and rates (rad/s) at t;
    stance_s, flight_s: model stance and flight times (s); beta: landing angle (rad, = theta[0]);
    tau_per_leg: hip torque of one leg (N m, > 0 does positive work on forward running; the
    model's tripod torque is TRIPOD_LEGS times this; it rises over tau_rise_s after touchdown,
    ``effort_at``); plan_id: increments per new plan;
    recirculation_shape: the exponent p of the recirculation's rate profile (``recirculation``).
    """

    plan_id: int
    t: FloatArray
    theta: FloatArray
    theta_dot: FloatArray
    phi: FloatArray
    phi_dot: FloatArray
    stance_s: float
    flight_s: float
    beta: float
    tau_per_leg: float
    tau_rise_s: float = 0.0
    recirculation_shape: float = 2.0

    def __post_init__(self) -> None:
        if isinstance(self.plan_id, bool) or not isinstance(self.plan_id, (int, np.integer)):
            msg = f'plan_id must be an integer, got {self.plan_id!r}'
            raise GaitError(msg)
        object.__setattr__(self, 'plan_id', int(self.plan_id))
        _set_sample_arrays(self, ('t', 'theta', 'theta_dot', 'phi', 'phi_dot'))
        object.__setattr__(self, 'stance_s', _finite('stance_s', self.stance_s, positive=True))
        object.__setattr__(self, 'flight_s', _finite('flight_s', self.flight_s, positive=True))
        object.__setattr__(self, 'beta', _finite('beta', self.beta))
        object.__setattr__(self, 'tau_per_leg', _finite('tau_per_leg', self.tau_per_leg))
        object.__setattr__(self, 'tau_rise_s', _finite('tau_rise_s', self.tau_rise_s, nonnegative=True))
        p = _finite('recirculation_shape', self.recirculation_shape)
        if not RECIRCULATION_SHAPE_MIN <= p <= RECIRCULATION_SHAPE_MAX:
            msg = (f'recirculation_shape = {self.recirculation_shape!r} must be in '
                   f'[{RECIRCULATION_SHAPE_MIN:g}, {RECIRCULATION_SHAPE_MAX:g}]')
            raise GaitError(msg)
        object.__setattr__(self, 'recirculation_shape', p)
        t = self.t
        if t[0] != 0.0 or np.any(np.diff(t) <= 0.0):
            msg = 't must start at 0 (touchdown) and strictly increase'
            raise GaitError(msg)
        if abs(t[-1] - self.stance_s) > 1e-6 * max(1.0, self.stance_s):
            msg = f'the last sample t = {t[-1]!r} s is not liftoff (stance_s = {self.stance_s!r} s)'
            raise GaitError(msg)
        if abs(self.theta[0] - self.beta) > 1e-6:
            msg = f'theta at touchdown ({self.theta[0]!r} rad) differs from beta ({self.beta!r} rad)'
            raise GaitError(msg)

    @property
    def period_s(self) -> float:
        """Model period T = T_s + T_f (s): the time between successive tripod touchdowns."""
        return self.stance_s + self.flight_s

    @property
    def duty_factor(self) -> float:
        return self.stance_s / self.period_s

    @property
    def flight_fraction(self) -> float:
        return self.flight_s / self.period_s

    @property
    def tau_tripod(self) -> float:
        """The model's hip torque (N m): the tripod's legs together."""
        return TRIPOD_LEGS * self.tau_per_leg

    @property
    def q_touchdown(self) -> float:
        return math.pi / 2.0 - float(self.theta[0])

    @property
    def q_liftoff(self) -> float:
        return math.pi / 2.0 - float(self.theta[-1])

    @property
    def qdot_touchdown(self) -> float:
        return -float(self.theta_dot[0])

    @property
    def qdot_liftoff(self) -> float:
        return -float(self.theta_dot[-1])

    def effort_at(self, s: ArrayLike) -> FloatArray:
        """Hip torque of one leg (N m) at times s from touchdown: the model's torque profile."""
        s = np.asarray(s, dtype=np.float64)
        if self.tau_rise_s == 0.0:
            return np.full(s.shape, self.tau_per_leg)
        x = np.clip(s / self.tau_rise_s, 0.0, 1.0)
        return self.tau_per_leg * x * x * (3.0 - 2.0 * x)  # dynamics.torque_ramp, vectorized

    def theta_at(self, s: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """theta and theta_dot at times s from touchdown (clipped to the stance), cubic Hermite
        through the samples (exact at them)."""
        s = np.clip(np.asarray(s, dtype=np.float64), 0.0, float(self.t[-1]))
        t = self.t
        i = np.clip(np.searchsorted(t, s, side='right') - 1, 0, t.size - 2)
        h = t[i + 1] - t[i]
        return _hermite((s - t[i]) / h, h, self.theta[i], self.theta_dot[i], self.theta[i + 1],
                        self.theta_dot[i + 1])


@dataclass(frozen=True, eq=False)
class StridePrediction:
    """The model's prediction over one stride (stance then flight), robot units.

    t (s from touchdown), vx, vz (CoM velocity, m/s, x forward, z up), fx, fz (ground force
    on the robot, N).
    """

    t: FloatArray
    vx: FloatArray
    vz: FloatArray
    fx: FloatArray
    fz: FloatArray

    CHANNELS = PREDICTION_CHANNELS

    def __post_init__(self) -> None:
        _set_sample_arrays(self, ('t', 'vx', 'vz', 'fx', 'fz'))
        if np.any(np.diff(self.t) < 0.0):
            msg = 't must not decrease'
            raise GaitError(msg)

    def as_array(self) -> FloatArray:
        """The channels as rows, shape (5, N), in the order of CHANNELS."""
        return np.stack([self.t, self.vx, self.vz, self.fx, self.fz])


def plan_from_fixed_point(fp: FixedPoint, robot: RobotParams, *, plan_id: int, samples: int = 201,
                          flight_samples: int = 0, recirculation_shape: float = 2.0
                          ) -> tuple[ModelPlan, StridePrediction]:
    """The plan and the stride prediction of a fixed point, in the units of ``robot``.

    ``fp.params`` is dimensionless with the length unit robot.l0 / fp.params.l0 (exactly
    robot.l0 for ``robot.to_model()``), mass robot.mass and gravity robot.g. The stance is
    sampled ``samples`` times uniformly; the flight part of the prediction ``flight_samples``
    times (0: in proportion to the stance samples, at least 2).
    """
    from tdrslip_core.model.stride import simulate_stride

    if samples < 2:
        msg = f'samples = {samples!r} must be >= 2'
        raise GaitError(msg)
    stride = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=samples)
    if not stride.ok or stride.stance is None:
        msg = f'the fixed point (beta = {math.degrees(fp.beta):g} deg) gives no stride: {stride.reason}'
        raise GaitError(msg)
    length = robot.l0 / fp.params.l0
    time = math.sqrt(length / robot.g)
    speed = math.sqrt(robot.g * length)
    force = robot.mass * robot.g
    st = stride.stance
    tau_leg = fp.params.tau * force * length / TRIPOD_LEGS
    plan = ModelPlan(plan_id=plan_id, t=st.t * time, theta=st.theta, theta_dot=st.theta_dot / time,
                     phi=st.phi, phi_dot=st.phi_dot / time, stance_s=stride.stance_time * time,
                     flight_s=stride.flight_time * time, beta=fp.beta, tau_per_leg=tau_leg,
                     tau_rise_s=fp.params.tau_rise * time, recirculation_shape=recirculation_shape)
    nf = flight_samples or max(2, round(samples * stride.flight_time / stride.stance_time))
    tf = np.linspace(0.0, stride.flight_time, nf)[1:]
    lo = stride.liftoff
    zeros = np.zeros_like(tf)
    prediction = StridePrediction(
        t=np.concatenate([st.t, stride.stance_time + tf]) * time,
        vx=np.concatenate([st.xdot, np.full_like(tf, lo.xdot)]) * speed,
        vz=np.concatenate([st.ydot, lo.ydot - tf]) * speed,
        fx=np.concatenate([st.fx, zeros]) * force,
        fz=np.concatenate([st.fy, zeros]) * force,
    )
    return plan, prediction


def _hermite(s: FloatArray, h: FloatArray | float, q0: FloatArray | float, v0: FloatArray | float,
             q1: FloatArray | float, v1: FloatArray | float) -> tuple[FloatArray, FloatArray]:
    """Cubic Hermite at s in [0, 1] over a span of duration h: position and d/dt."""
    s2 = s * s
    s3 = s2 * s
    q = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * h * v0 + (3 * s2 - 2 * s3) * q1 \
        + (s3 - s2) * h * v1
    v = (6 * s2 - 6 * s) / h * (q0 - q1) + (3 * s2 - 4 * s + 1) * v0 + (3 * s2 - 2 * s) * v1
    return np.asarray(q, dtype=np.float64), np.asarray(v, dtype=np.float64)


def recirculation(s: ArrayLike, duration: FloatArray | float, q0: FloatArray | float,
                  v0: FloatArray | float, q1: FloatArray | float, v1: FloatArray | float,
                  shape: FloatArray | float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The recirculation from (q0, v0) to (q1, v1) over ``duration`` at fractions s in [0, 1]:
    position, rate and acceleration (d/dt).

    Rate: v(s) = v0 + (v1 - v0) s + c g(s), g(s) = 1 - |2s - 1|^p (p = ``shape`` >= 2), with c
    from the travel, mean of g = p / (p + 1):  c = (p + 1) / p ((q1 - q0) / duration - (v0 + v1) / 2).
    p = 2 is the cubic Hermite. As p grows the peak rate falls towards the mean rate and the
    acceleration at the ends, (v1 - v0 + 2 p c) / duration, grows: the shape trades hip speed for
    hip torque (leg inertia).
    """
    s = np.asarray(s, dtype=np.float64)
    p = np.asarray(shape, dtype=np.float64)
    h = np.asarray(duration, dtype=np.float64)
    q0a, v0a, v1a = (np.asarray(x, dtype=np.float64) for x in (q0, v0, v1))
    c = (p + 1.0) / p * ((np.asarray(q1, dtype=np.float64) - q0a) / h - 0.5 * (v0a + v1a))
    u = 2.0 * s - 1.0
    au = np.abs(u)
    aup = au**p
    g = 1.0 - aup
    big_g = s - (u * aup + 1.0) / (2.0 * (p + 1.0))  # integral of g from 0 to s
    dg = -2.0 * p * np.sign(u) * au ** (p - 1.0)
    q = q0a + h * (v0a * s + 0.5 * (v1a - v0a) * s * s + c * big_g)
    v = v0a + (v1a - v0a) * s + c * g
    a = ((v1a - v0a) + c * dg) / h
    return (np.asarray(q, dtype=np.float64), np.asarray(v, dtype=np.float64),
            np.asarray(a, dtype=np.float64))


#: Samples of the recirculation in ``recirculation_speed_range`` and ``leg_cycle``.
RECIRCULATION_SAMPLES = 2001


def recirculation_speed_range(plan: ModelPlan, next_plan: ModelPlan | None = None) -> tuple[float, float]:
    """Lowest and highest hip rate (rad/s) of the recirculation from ``plan``'s liftoff to
    ``next_plan``'s touchdown (default: the same plan) over T_s + 2 T_f of the next plan, in
    ``plan``'s recirculation shape."""
    nxt = plan if next_plan is None else next_plan
    duration = nxt.stance_s + 2.0 * nxt.flight_s
    _, v, _ = recirculation(np.linspace(0.0, 1.0, RECIRCULATION_SAMPLES), duration, plan.q_liftoff,
                            plan.qdot_liftoff, nxt.q_touchdown + TWO_PI, nxt.qdot_touchdown,
                            plan.recirculation_shape)
    return float(np.min(v)), float(np.max(v))


@dataclass(frozen=True, eq=False)
class LegCycle:
    """One leg's commanded cycle in steady running (2 T, from its touchdown): times t (s), hip
    angle q (rad, the cycle's first touchdown at q_TD), rate qdot (rad/s), acceleration qddot
    (rad/s^2), feedforward effort (N m) and a stance mask. What ``TripodGait`` commands after the
    ramp, from the same functions (the stance's acceleration by finite differences of its rates)."""

    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    qddot: FloatArray
    effort: FloatArray
    stance: NDArray[np.bool_]

    @property
    def peak_recirculation_speed(self) -> float:
        return float(np.max(np.abs(self.qdot[~self.stance])))


def leg_cycle(plan: ModelPlan, *, shape: float | None = None, samples: int = RECIRCULATION_SAMPLES
              ) -> LegCycle:
    """The leg cycle of ``plan`` in steady running (``shape`` overrides the plan's recirculation
    shape, e.g. to compare shapes)."""
    p = plan.recirculation_shape if shape is None else shape
    th = plan.theta
    q_st = math.pi / 2.0 - th
    v_st = -plan.theta_dot
    a_st = np.gradient(v_st, plan.t, edge_order=2)
    duration = plan.stance_s + 2.0 * plan.flight_s
    s = np.linspace(0.0, 1.0, samples)[1:]
    q_r, v_r, a_r = recirculation(s, duration, plan.q_liftoff, plan.qdot_liftoff,
                                  plan.q_touchdown + TWO_PI, plan.qdot_touchdown, p)
    n_st, n_r = plan.t.size, s.size
    return LegCycle(
        t=np.concatenate([plan.t, plan.stance_s + s * duration]),
        q=np.concatenate([q_st, q_r]), qdot=np.concatenate([v_st, v_r]),
        qddot=np.concatenate([a_st, a_r]),
        effort=np.concatenate([np.full(n_st, plan.tau_per_leg), np.zeros(n_r)]),
        stance=np.concatenate([np.ones(n_st, dtype=np.bool_), np.zeros(n_r, dtype=np.bool_)]))


@dataclass(frozen=True)
class _Epoch:
    """Strides k >= k0 (until the next epoch) follow ``plan``; stride k0 touches down at w0."""

    plan: ModelPlan
    k0: int
    w0: float


#: The start_duty that made the simulated robot run (hexapod_sim_node/tools/run_offline.py, 2 s ramp).
WALK_START_DUTY = 0.6
#: Fraction of the ramp spent walking at start_duty before the walk blends into the run.
_WALK_HOLD = 0.5
#: Overlap of the tripods' walk stances at the start of the ramp, in plan periods T.
_WALK_OVERLAP = 0.1
_WALK_TABLE = 4096


@dataclass(frozen=True)
class _EpochTable:
    """Per-epoch numbers of a gait as arrays (index: epoch), for the vectorised schedule."""

    w0: FloatArray
    k0: IntArray
    period: FloatArray
    stance: FloatArray
    q_touchdown: FloatArray
    qdot_touchdown: FloatArray
    q_liftoff: FloatArray
    qdot_liftoff: FloatArray
    shape: FloatArray

    @classmethod
    def of(cls, epochs: tuple[_Epoch, ...]) -> _EpochTable:
        return cls(w0=np.array([e.w0 for e in epochs]),
                   k0=np.array([e.k0 for e in epochs], dtype=np.int64),
                   period=np.array([e.plan.period_s for e in epochs]),
                   stance=np.array([e.plan.stance_s for e in epochs]),
                   q_touchdown=np.array([e.plan.q_touchdown for e in epochs]),
                   qdot_touchdown=np.array([e.plan.qdot_touchdown for e in epochs]),
                   q_liftoff=np.array([e.plan.q_liftoff for e in epochs]),
                   qdot_liftoff=np.array([e.plan.qdot_liftoff for e in epochs]),
                   shape=np.array([e.plan.recirculation_shape for e in epochs]))


class _WalkWarp:
    """The start-up walk: a periodic time warp that stretches each tripod's stance.

    G(w) maps the walk's schedule time to the plan's, with G' = r_s inside a window of
    start_duty * 2T around each stance centre c_x (raised-cosine edges 0.1 * 2T wide) and r_f
    outside; mean G' = 1 (so G(w + 2T) = G(w) + 2T) and G(c_x + start_duty T) - G(c_x) = T_s / 2
    (the stance of the plan is spread over start_duty of the leg cycle). With start_duty > 0.5
    the two tripods' stances overlap: a walk, one tripod always down. The displacement
    D = G(w) - w is periodic and odd about c_x; tripod x follows u = w + lambda D(w - c_x),
    lambda 1 -> 0 over the ramp, and G' stays > 0 for every lambda in [0, 1] (forward only).
    """

    def __init__(self, plan: ModelPlan, duty: float) -> None:
        period = 2.0 * plan.period_s
        self.period = period
        # Walk stance windows: tripod A's ends, and B's began, _WALK_OVERLAP T after / before the
        # ramp starts (schedule time T), so the gait starts with both tripods down.
        half_t = duty * period / 2.0
        lead = half_t - _WALK_OVERLAP * plan.period_s
        self.centres = (lead, plan.period_s + lead)
        self.shift = 0.5 * plan.stance_s - lead  # the plan's stance centres, for lambda = 1
        phi = np.linspace(-0.5 * period, 0.5 * period, _WALK_TABLE + 1)
        half, edge = 0.5 * duty * period, 0.1 * period
        a = np.clip((np.abs(phi) - (half - 0.5 * edge)) / edge, 0.0, 1.0)
        window = 0.5 * (1.0 + np.cos(math.pi * a))  # 1 inside the stance window, 0 outside
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (window[1:] + window[:-1]) * np.diff(phi))])
        cum -= np.interp(0.0, phi, cum)  # integral of the window from 0
        w_total = float(cum[-1] - cum[0])
        w_half = float(np.interp(half, phi, cum))
        # r_f P + (r_s - r_f) w_total = P;  r_f half + (r_s - r_f) w_half = T_s / 2
        m = np.array([[period - w_total, w_total], [half - w_half, w_half]])
        r_f, r_s = np.linalg.solve(m, np.array([period, 0.5 * plan.stance_s]))
        self.phi = phi
        self.d = r_f * phi + (r_s - r_f) * cum - phi
        self.dd = r_f + (r_s - r_f) * window - 1.0

    def displacement(self, w: FloatArray, x: Tripod) -> tuple[FloatArray, FloatArray]:
        """D(w - c_x) and D' (periodic)."""
        p = self.period
        phi = np.mod(w - self.centres[x] + 0.5 * p, p) - 0.5 * p
        # Cubic Hermite through the table with D' as the slopes: D' is the exact derivative of D.
        grid = self.phi
        i = np.clip(np.searchsorted(grid, phi, side='right') - 1, 0, grid.size - 2)
        h = grid[i + 1] - grid[i]
        d, dd = _hermite((phi - grid[i]) / h, h, self.d[i], self.dd[i], self.d[i + 1], self.dd[i + 1])
        return np.asarray(d + self.shift, dtype=np.float64), dd


@dataclass(frozen=True, eq=False)
class GaitCommand:
    """Hip set points at times t (s): q (rad), qdot (rad/s), effort (N m), shape (n, 6), columns
    in HIP_JOINTS order."""

    t: FloatArray
    q: FloatArray
    qdot: FloatArray
    effort: FloatArray


class TripodGait:
    """The gait of one run: a first plan, a start-up ramp and later plan switches (immutable)."""

    def __init__(self, plan: ModelPlan, *, start_s: float, ramp_s: float,
                 start_duty: float | None = None, timing: RecirculationTiming | None = None) -> None:
        # timing: phase the recirculations against the other tripod's stance and feed forward the
        # legs' inertia (tdrslip_core.planning.recirc_phasing); None: the single recirculation, effort 0.
        self._timing = timing
        self._start = _finite('start_s', start_s, nonnegative=True)
        self._ramp = _finite('ramp_s', ramp_s, positive=True)
        self._epochs: tuple[_Epoch, ...] = (_Epoch(plan, 0, 0.0),)
        self._w_ramp0 = plan.period_s  # stride 1 (tripod B) touches down when the ramp begins
        self._start_duty = start_duty
        self._walk: _WalkWarp | None = None
        if start_duty is not None:
            d = _finite('start_duty', start_duty)
            if not plan.stance_s / (2.0 * plan.period_s) <= d < 0.9:
                msg = (f'start_duty = {start_duty!r} must be in [{plan.stance_s / (2.0 * plan.period_s):.3g}'
                       f' (the plan\'s stance fraction of a leg cycle), 0.9)')
                raise GaitError(msg)
            self._walk = _WalkWarp(plan, d)

    # ------------------------------------------------------------------ schedule

    @property
    def start_s(self) -> float:
        return self._start

    @property
    def ramp_s(self) -> float:
        return self._ramp

    @property
    def ramp_end_s(self) -> float:
        return self._start + self._ramp

    @property
    def plans(self) -> tuple[ModelPlan, ...]:
        return tuple(e.plan for e in self._epochs)

    @property
    def switch_times(self) -> tuple[float, ...]:
        """Sim times (s) of the plan switches (liftoffs of tripod A)."""
        return tuple(self._time_of(e.w0 - e.plan.flight_s) for e in self._epochs[1:])

    def _td(self, e: _Epoch, k: int) -> float:
        return e.w0 + (k - e.k0) * e.plan.period_s

    def schedule_time(self, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Schedule time w and dw/dt at sim times t (w is w_0 before the start)."""
        u = np.asarray(t, dtype=np.float64) - self._start
        r = self._ramp
        s = np.clip(u / r, 0.0, 1.0)
        w = np.where(u <= r, self._w_ramp0 + r * (s**3 - 0.5 * s**4), self._w_ramp0 + 0.5 * r + (u - r))
        dw = np.where(u <= r, 3.0 * s**2 - 2.0 * s**3, 1.0)
        return np.asarray(w, dtype=np.float64), np.asarray(dw, dtype=np.float64)

    def walk_weight(self, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Weight lambda of the start-up walk's time warp at sim times t and d lambda / dt: 1 for the
        first half of the ramp, then a smoothstep down to 0 at its end (0 without start_duty)."""
        u = np.asarray(t, dtype=np.float64) - self._start
        if self._walk is None:
            z = np.zeros_like(u)
            return z, z.copy()
        r = self._ramp
        s = np.clip((u / r - _WALK_HOLD) / (1.0 - _WALK_HOLD), 0.0, 1.0)
        lam = 1.0 - s * s * (3.0 - 2.0 * s)
        dlam = np.where((s > 0.0) & (s < 1.0), -6.0 * s * (1.0 - s) / ((1.0 - _WALK_HOLD) * r), 0.0)
        return np.asarray(lam, dtype=np.float64), np.asarray(dlam, dtype=np.float64)

    def tripod_time(self, t: ArrayLike, x: Tripod) -> tuple[FloatArray, FloatArray]:
        """Schedule time of tripod x and its rate at sim times t: the schedule time w, warped during
        the ramp by the start-up walk, u = w + lambda(t) D(w - c_x) (see ``_WalkWarp``)."""
        w, dw = self.schedule_time(t)
        if self._walk is None:
            return w, dw
        lam, dlam = self.walk_weight(t)
        d, dd = self._walk.displacement(w, x)
        return np.asarray(w + lam * d, dtype=np.float64), np.asarray(dw * (1.0 + lam * dd) + dlam * d,
                                                                    dtype=np.float64)

    def _time_of(self, w: float) -> float:
        """Sim time of schedule time w after the ramp."""
        return self._start + self._ramp + (w - self._w_ramp0 - 0.5 * self._ramp)

    def with_plan(self, plan: ModelPlan, *, not_before_s: float) -> TripodGait:
        """This gait with ``plan`` from the first liftoff of tripod A at or after ``not_before_s``
        (sim time, s) and after the ramp; if ``not_before_s`` <= start_s nothing has moved yet,
        and the gait restarts with ``plan`` (same start and ramp)."""
        t_min = _finite('not_before_s', not_before_s)
        if t_min <= self._start:
            return TripodGait(plan, start_s=self._start, ramp_s=self._ramp, start_duty=self._start_duty,
                              timing=self._timing)
        w_min = max(float(self.schedule_time(t_min)[0]), self._w_ramp0 + 0.5 * self._ramp)
        last = self._epochs[-1]
        T, ts = last.plan.period_s, last.plan.stance_s
        k = last.k0 + (last.k0 % 2)  # first stride of tripod A in the last epoch
        lo = self._td(last, k) + ts
        if lo < w_min:
            k += 2 * math.ceil((w_min - lo) / (2.0 * T))
            lo = self._td(last, k) + ts
            if lo < w_min:  # rounding
                k += 2
                lo = self._td(last, k) + ts
        gait = TripodGait.__new__(TripodGait)
        gait._start, gait._ramp, gait._w_ramp0 = self._start, self._ramp, self._w_ramp0
        gait._start_duty, gait._walk, gait._timing = self._start_duty, self._walk, self._timing
        gait._epochs = (*self._epochs, _Epoch(plan, k + 1, lo + plan.flight_s))
        return gait

    @cached_property
    def _table(self) -> _EpochTable:
        """The epochs' numbers as arrays, built once per gait (a gait's epochs never change:
        with_plan makes a new gait)."""
        return _EpochTable.of(self._epochs)

    def _epoch_index(self, k: IntArray) -> IntArray:
        return np.asarray(np.searchsorted(self._table.k0, k, side='right') - 1, dtype=np.int64)

    def _latest_stride(self, w: FloatArray, x: Tripod) -> IntArray:
        """Index of the last stride of tripod x that touched down at or before w (-1: none)."""
        k = np.full(w.shape, -1, dtype=np.int64)
        epochs = self._epochs
        for i, e in enumerate(epochs):
            first = e.k0 + ((x - e.k0) % 2)
            last = None
            if i + 1 < len(epochs):
                nxt = epochs[i + 1].k0 - 1
                last = nxt - ((nxt - x) % 2)
                if last < first:
                    continue
            td = self._td(e, first)
            sel = w >= td
            n = np.floor((w[sel] - td) / (2.0 * e.plan.period_s)).astype(np.int64)
            kk = first + 2 * n
            k[sel] = kk if last is None else np.minimum(kk, last)
        return k

    def _running(self, w: FloatArray, x: Tripod) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The running gait of tripod x (no ramp) at schedule times w: q, dq/dw, effort."""
        k = self._latest_stride(w, x)
        if np.any(k < 0):
            msg = 'schedule time before the first stride of the tripod'
            raise GaitError(msg)
        epochs = self._epochs
        e_of_k = self._epoch_index(k)
        e_next = self._epoch_index(k + 2)
        tab = self._table
        W0, K0, T, TS, P = tab.w0, tab.k0, tab.period, tab.stance, tab.shape
        QTD, VTD, QLO, VLO = tab.q_touchdown, tab.qdot_touchdown, tab.q_liftoff, tab.qdot_liftoff

        turns = TWO_PI * (k // 2)
        td = W0[e_of_k] + (k - K0[e_of_k]) * T[e_of_k]
        lo = td + TS[e_of_k]
        q = np.empty_like(w)
        v = np.empty_like(w)
        effort = np.zeros_like(w)

        stance = w <= lo
        for i, e in enumerate(epochs):
            sel = stance & (e_of_k == i)
            if np.any(sel):
                th, thd = e.plan.theta_at(w[sel] - td[sel])
                q[sel] = math.pi / 2.0 - th + turns[sel]
                v[sel] = -thd
                effort[sel] = e.plan.effort_at(w[sel] - td[sel])

        rec = ~stance
        if np.any(rec):
            wr, er, en, kr = w[rec], e_of_k[rec], e_next[rec], k[rec]
            q0, v0 = QLO[er] + turns[rec], VLO[er]
            t0 = lo[rec]
            t1 = W0[en] + (kr + 2 - K0[en]) * T[en]
            q1, v1 = QTD[en] + turns[rec] + TWO_PI, VTD[en]
            # Re-targeted at a switch: stride k + 2 opens the next epoch (tripod B at the switch).
            retarget = (en != er) & (kr + 2 == K0[en])
            t_old = W0[er] + (kr + 2 - K0[er]) * T[er]  # the target without the switch
            t_sw = W0[er] + (kr + 1 - K0[er]) * T[er] + TS[er]  # liftoff of tripod A
            q1_old, v1_old = QTD[er] + turns[rec] + TWO_PI, VTD[er]
            tb = np.where(retarget, t_old, t1)
            qb = np.where(retarget, q1_old, q1)
            vb = np.where(retarget, v1_old, v1)
            h = tb - t0
            qa, va, aa = recirculation((wr - t0) / h, h, q0, v0, qb, vb, P[er])
            if self._timing is not None:
                qa, va, aa = self._phased(wr - t0, h, q0, v0, qb, vb, er, en, retarget, qa, va, aa)
            if np.any(retarget):
                late = retarget & (wr > t_sw)
                hs = t_old - t0
                qs, vs, _ = recirculation((t_sw - t0) / hs, hs, q0, v0, q1_old, v1_old, P[er])
                h2 = np.where(late, t1 - t_sw, 1.0)
                q2, v2, a2 = recirculation((wr - t_sw) / h2, h2, qs, vs, q1, v1, P[en])
                qa = np.where(late, q2, qa)
                va = np.where(late, v2, va)
                aa = np.where(late, a2, aa)
            q[rec] = qa
            v[rec] = va
            if self._timing is not None and self._timing.feedforward:
                # d2q/dw2: the leg's acceleration after the ramp (during it, scaled by the ramp's blend).
                from tdrslip_core.planning.recirc_phasing import recirculation_feedforward
                effort[rec] = recirculation_feedforward(qa, aa, self._timing.limits)
        return q, v, effort

    def _phased(self, tau: FloatArray, h: FloatArray, q0: FloatArray, v0: FloatArray, q1: FloatArray,
                v1: FloatArray, er: IntArray, en: IntArray, retarget: NDArray[np.bool_], qa: FloatArray,
                va: FloatArray, aa: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The single recirculation (qa, va, aa) replaced by the phased one
        (tdrslip_core.planning.recirc_phasing) where it runs between two strides of one plan."""
        from tdrslip_core.planning.recirc_phasing import phased_recirculation

        assert self._timing is not None
        qa, va, aa = qa.copy(), va.copy(), aa.copy()
        for i, e in enumerate(self._epochs):
            sel = (er == i) & (en == i) & ~retarget
            if not np.any(sel):
                continue
            ph = self._timing.phasing(e.plan)
            if ph is None:
                continue
            tf, ts = e.plan.flight_s, e.plan.stance_s
            q, v, a = phased_recirculation(tau[sel], tf, ts, h[sel] - tf - ts, q0[sel], v0[sel], q1[sel],
                                           v1[sel], ph.travel_first, ph.rate, e.plan.recirculation_shape)
            qa[sel], va[sel], aa[sel] = q, v, a
        return qa, va, aa

    # ------------------------------------------------------------------ commands

    def tripod(self, t: ArrayLike, x: Tripod) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Hip angle (rad), rate (rad/s) and effort (N m) of tripod x (0 = A, 1 = B) at sim times t."""
        t = np.atleast_1d(np.asarray(t, dtype=np.float64))
        u = t - self._start
        blend = self._ramp * (_WALK_HOLD if self._walk is not None else 1.0)
        s = np.clip(u / blend, 0.0, 1.0)
        b = s**3 * (10.0 - 15.0 * s + 6.0 * s**2)
        db = 30.0 * s**2 * (1.0 - s) ** 2 / blend
        w, dw = self.tripod_time(t, x)
        q_run, v_run, e_run = self._running(w, x)
        q_start = float(self._running(self.tripod_time(np.array([self._start]), x)[0], x)[0][0])
        q = q_run - (1.0 - b) * q_start
        v = v_run * dw + db * q_start
        effort = e_run * b
        before = u < 0.0
        q[before] = 0.0
        v[before] = 0.0
        effort[before] = 0.0
        return q, v, effort

    def command(self, t: ArrayLike) -> GaitCommand:
        """Set points of the six hips at sim times t (s)."""
        t = np.atleast_1d(np.asarray(t, dtype=np.float64))
        q = np.empty((t.size, len(HIP_JOINTS)))
        v = np.empty_like(q)
        e = np.empty_like(q)
        for x, cols in enumerate(TRIPOD_COLUMNS):
            qx, vx, ex = self.tripod(t, 0 if x == 0 else 1)
            for c in cols:
                q[:, c], v[:, c], e[:, c] = qx, vx, ex
        return GaitCommand(t=t, q=q, qdot=v, effort=e)

    def in_stance(self, t: ArrayLike, x: Tripod) -> NDArray[np.bool_]:
        """True where tripod x is in a model stance (standing before the start counts as not)."""
        t = np.atleast_1d(np.asarray(t, dtype=np.float64))
        w, _ = self.tripod_time(t, x)
        k = self._latest_stride(w, x)
        e = self._epoch_index(k)
        W0 = np.array([ep.w0 for ep in self._epochs])
        K0 = np.array([ep.k0 for ep in self._epochs], dtype=np.int64)
        T = np.array([ep.plan.period_s for ep in self._epochs])
        TS = np.array([ep.plan.stance_s for ep in self._epochs])
        lo = W0[e] + (k - K0[e]) * T[e] + TS[e]
        return np.asarray((w <= lo) & (t >= self._start), dtype=np.bool_)

    def phase(self, t: float) -> Phase:
        if t < self._start:
            return 'standing'
        return 'ramp' if t < self.ramp_end_s else 'running'

    def plan_at(self, t: float) -> ModelPlan:
        """The plan in use at sim time t (the newest whose switch is at or before t)."""
        plan = self._epochs[0].plan
        for e, ts in zip(self._epochs[1:], self.switch_times, strict=True):
            if t >= ts:
                plan = e.plan
        return plan
