"""Stride feedback on the robot: touchdown states to per-stride leg commands (issue 15, item 2).

Pure: numbers in, numbers out (the gait node, tdrslip_ros.stride_feedback, feeds it from /odom and
turns its output into /hip_trajectory windows).

At every model touchdown k of the gait (a tripod's stance start, from the schedule) the caller
passes the measured state: the horizontal CoM speed averaged over the stride that just ended, the
vertical speed at touchdown, the heading (yaw) and the lateral offset from the start line.

- Speed (the return map's state x = (v, alpha), ``tdrslip_core.control``): the measured stride
  speed is scaled to the model's touchdown speed by v* / (the plan's average speed), alpha is the
  angle of the velocity below the horizontal at touchdown. A ``StrideController`` (deadbeat on
  (beta, tau) by default) gives the next stride's inputs, u = u* - g K (x - x*) clamped to the atlas's
  range, g = ``FeedbackSettings.stride_gain`` (the robot's commands for the next stride leave one stride
  after the measurement, so a full deadbeat gain would overshoot). The alpha error enters weighted by
  ``alpha_weight`` (default 0: the body's vertical speed at touchdown is not the template's - the
  legs' momentum and the body's pitch move it - and deadbeat turns 0.1 rad of it into ~0.2 rad of
  beta; the measured alpha is still reported). The robot runs a few per cent off
  its plan open loop (docs/decisions.md, issue 11), so an integral of the relative speed error
  (``speed_integral_gain`` per stride) shifts the measured v before the controller sees it.
- Heading: the reference is the heading at the gait start, turned back towards the start line by
  ``lateral_gain`` rad per m of lateral offset (at most ``lateral_limit``). The error e (rad) sets a
  per-side landing-angle offset d = clip(heading_gain e + heading_rate_gain de + I, +-heading_limit),
  I the sum of heading_integral_gain e over the strides (clipped to the same limit): the
  left legs' hip angle q + d, the right legs' q - d (``STEER_SIGN``), which turns the robot towards
  the right when d > 0 (the way RHex-style robots steer with per-side leg offsets).

``LegShaper`` applies the result to the gait's commands: a per-leg offset of the hip angle that
slews (at most ``offset_rate`` rad/s) only while the leg recirculates, so a stance always runs at
one offset, and a factor tau / tau* on each stance's feedforward effort, latched at its touchdown.
A landing-angle change Delta beta is the offset -Delta beta on q (q = pi/2 - theta): the stance sweep
moves as a whole, the robot's approximation of the model's new beta.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.control import OperatingPoint, StrideController

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: The side that gets +d for a heading offset d > 0 (robot turned left of its reference): -1 puts q + d on
#: the left legs and q - d on the right ones, which turns this robot right (the sign is measured:
#: docs/decisions.md, issue 15).
STEER_SIGN = -1.0
#: The control modes of the gait node (``control`` parameter): the paper's, and this module's.
CONTROL_MODES: tuple[str, ...] = ('open_loop', 'stride_feedback')


class FeedbackError(ValueError):
    """Bad feedback settings or input; the message names the value."""


@dataclass(frozen=True)
class FeedbackSettings:
    """Gains and limits (angles in rad; see the module docstring)."""

    heading_gain: float = 1.0
    heading_rate_gain: float = 0.0
    heading_limit: float = math.radians(10.0)
    lateral_gain: float = 0.5
    lateral_limit: float = math.radians(10.0)
    stride_gain: float = 0.2
    speed_integral_gain: float = 0.1
    speed_integral_limit: float = 0.3
    offset_rate: float = 2.0
    alpha_weight: float = 0.0
    heading_integral_gain: float = 0.0
    sweep_gain: float = 0.0

    def __post_init__(self) -> None:
        for name in ('heading_gain', 'heading_rate_gain', 'heading_limit', 'lateral_gain', 'lateral_limit',
                     'stride_gain', 'speed_integral_gain', 'speed_integral_limit', 'offset_rate',
                     'alpha_weight', 'heading_integral_gain', 'sweep_gain'):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                msg = f'{name} = {value!r} must be a finite number >= 0'
                raise FeedbackError(msg)
        if self.offset_rate <= 0.0:
            msg = f'offset_rate = {self.offset_rate!r} must be > 0'
            raise FeedbackError(msg)


@dataclass(frozen=True)
class StrideDecision:
    """What the feedback did at one touchdown: the measured state and the next stride's inputs."""

    t: float
    stride: int
    speed_mps: float
    v: float
    alpha: float
    heading_error: float
    lateral_offset_m: float
    beta: float
    tau: float
    heading_offset: float
    speed_control: bool


def wrap_angle(a: float) -> float:
    """a in (-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


@dataclass
class StrideFeedback:
    """Per-touchdown decisions (stateful: the speed integral, the last heading error). Without a
    controller (``controller`` None: the map cannot be linearised at the plan, e.g. an R-SLIP point on
    its feasibility edge) only the heading is held and every stride keeps the plan's beta and tau."""

    point: OperatingPoint
    controller: StrideController | None
    average_speed_mps: float
    settings: FeedbackSettings = field(default_factory=FeedbackSettings)
    decisions: list[StrideDecision] = field(default_factory=list)
    _integral: float = 0.0
    _last_error: float | None = None
    _heading_integral: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.average_speed_mps) and self.average_speed_mps > 0.0):
            msg = f'average_speed_mps = {self.average_speed_mps!r} must be > 0'
            raise FeedbackError(msg)
        names = self.controller.inputs if self.controller is not None else ('beta', 'tau')
        if 'beta' not in names or 'tau' not in names:
            msg = f'the controller must drive beta and tau, it drives {names!r}'
            raise FeedbackError(msg)

    @property
    def beta_star(self) -> float:
        return self.point.beta

    @property
    def tau_star(self) -> float:
        return float(self.point.params.tau)

    def touchdown(self, t: float, *, speed_mps: float, vz_mps: float, heading_error: float,
                  lateral_offset_m: float, speed_control: bool) -> StrideDecision:
        """The decision at a touchdown at time t: speed_mps the stride's mean horizontal speed,
        vz_mps the vertical CoM speed at touchdown, heading_error = heading - heading at the start
        (rad), lateral_offset_m to the left of the start line; speed_control False (e.g. during the
        start-up ramp) keeps u* and the integral."""
        for name, value in (('speed_mps', speed_mps), ('vz_mps', vz_mps), ('heading_error', heading_error),
                            ('lateral_offset_m', lateral_offset_m)):
            if not math.isfinite(value):
                msg = f'{name} = {value!r} must be finite'
                raise FeedbackError(msg)
        s = self.settings
        point = self.point
        ratio = speed_mps / self.average_speed_mps
        v = point.v * ratio
        alpha = math.atan2(-vz_mps, max(speed_mps, 1e-6))
        beta, tau = point.beta, float(point.params.tau)
        if speed_control and self.controller is not None:
            err = ratio - 1.0
            self._integral = float(np.clip(self._integral + s.speed_integral_gain * err,
                                           -s.speed_integral_limit, s.speed_integral_limit))
            x = np.array([v + point.v * self._integral - point.v, s.alpha_weight * (alpha - point.alpha)])
            u0 = point.input_values(self.controller.inputs)
            u = u0 - s.stride_gain * (self.controller.K @ x)
            bounds = self.controller.bounds
            u = np.clip(u, bounds.lower(self.controller.inputs), bounds.upper(self.controller.inputs))
            values = dict(zip(self.controller.inputs, (float(x) for x in u), strict=True))
            beta, tau = values['beta'], values['tau']
        # Heading towards the start line: left of it (offset > 0) aims right (negative reference).
        ref = -float(np.clip(s.lateral_gain * lateral_offset_m, -s.lateral_limit, s.lateral_limit))
        e = wrap_angle(heading_error - ref)
        rate = 0.0 if self._last_error is None else e - self._last_error
        self._last_error = e
        self._heading_integral = float(np.clip(self._heading_integral + s.heading_integral_gain * e,
                                               -s.heading_limit, s.heading_limit))
        d = float(np.clip(s.heading_gain * e + s.heading_rate_gain * rate + self._heading_integral,
                          -s.heading_limit, s.heading_limit))
        decision = StrideDecision(t=t, stride=len(self.decisions), speed_mps=speed_mps, v=v, alpha=alpha,
                                  heading_error=e, lateral_offset_m=lateral_offset_m, beta=beta, tau=tau,
                                  heading_offset=d, speed_control=speed_control)
        self.decisions.append(decision)
        return decision


class LegShaper:
    """Per-leg hip-angle offsets and per-stance effort factors applied to gait commands, in time
    order (stateful: windows must be shaped in order, each starting where the last ended)."""

    def __init__(self, sides: Sequence[float], *, offset_rate: float, sweep_gain: float = 0.0) -> None:
        """sides: +1 for a left leg, -1 for a right leg, per command column; sweep_gain: the heading
        offset also scales each side's stance sweep by 1 + side sweep_gain d (from its touchdown angle;
        what the sweep adds is kept as offset at liftoff and slewed back in recirculation)."""
        self.sides = np.asarray(sides, dtype=np.float64)
        self.sweep_gain = float(sweep_gain)
        self.rate = float(offset_rate)
        n = self.sides.size
        self.offset = np.zeros(n)
        self.target = np.zeros(n)
        self.factor = np.ones(n)
        self.factor_target = 1.0
        self._was_stance = np.zeros(n, dtype=np.bool_)
        self._rate = np.zeros(n)
        self._t: float | None = None
        self.sweep = np.zeros(n)
        self.sweep_target = np.zeros(n)
        self._q0 = np.zeros(n)
        self._extra = np.zeros(n)

    def set_targets(self, beta_change: float, heading_offset: float, tau_factor: float) -> None:
        """Targets for the next stances: q offset -beta_change - STEER_SIGN * side * heading_offset
        (side +1 left, -1 right), effort factor tau_factor."""
        self.target = -beta_change - STEER_SIGN * self.sides * heading_offset
        self.factor_target = float(tau_factor)
        self.sweep_target = self.sweep_gain * self.sides * heading_offset

    def shape(self, t: FloatArray, stance: BoolArray, q: FloatArray, qdot: FloatArray, effort: FloatArray
              ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Commands (n, legs) at times t with the offsets and factors; stance (n, legs) True where a
        leg is in a model stance. A sample at the time of the previous call's last sample is the
        same sample (windows share their end points) and gets the same values."""
        raw_q, raw_v = q, qdot
        q, qdot, effort = q.copy(), qdot.copy(), effort.copy()
        for i in range(t.size):
            ti = float(t[i])
            st = stance[i]
            if self._t is not None and ti > self._t:
                dt = ti - self._t
                down = st & ~self._was_stance
                up = ~st & self._was_stance
                self.offset = self.offset + np.where(up, self._extra, 0.0)  # keep the sweep's last value
                self._extra = np.where(up, 0.0, self._extra)
                free = ~st & ~self._was_stance
                step = np.clip(self.target - self.offset, -self.rate * dt, self.rate * dt)
                rate = np.where(free, step / dt, 0.0)
                self.offset = self.offset + np.where(free, step, 0.0)
                self.factor = np.where(down, self.factor_target, self.factor)
                self.sweep = np.where(down, self.sweep_target, self.sweep)
                self._q0 = np.where(down, raw_q[i], self._q0)
                self._was_stance = st.copy()
                self._rate = rate
                self._t = ti
            elif self._t is None:
                self._was_stance = st.copy()
                self._q0 = raw_q[i].copy()
                self._t = ti
            extra = np.where(st, self.sweep * (raw_q[i] - self._q0), 0.0)
            self._extra = np.where(st, extra, self._extra)
            q[i] += self.offset + extra
            qdot[i] += self._rate + np.where(st, self.sweep * raw_v[i], 0.0)
            effort[i] *= np.where(st, self.factor, 1.0)
        return q, qdot, effort
