"""The gait node's ``control: stride_feedback`` mode: /odom in, shaped /hip_trajectory windows out.

The decisions are `tdrslip_core.stride_feedback`'s; this module holds the parameters, reads the
plan summary into the controller's operating point, buffers /odom and measures each touchdown.

Deterministic given the physics: window i (from sim time i W) is shaped with the decisions of
every model touchdown at or before i W - lead_s, and is published only once /odom has reached
each of those touchdowns (``FeedbackRuntime.ready``); the simulator waits for the window meanwhile.
The touchdown state comes from the last /odom sample at or before the touchdown (the body origin:
the whole robot's CoM differs from it by a leg-angle dependent offset that repeats every model
stride, so the stride's mean speed is the same; its vertical speed at touchdown is the body's).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from nav_msgs.msg import Odometry

from tdrslip_core.control import (
    ControlError,
    InputBounds,
    OperatingPoint,
    StrideController,
    deadbeat_gain,
    linearize,
)
from tdrslip_core.gait import HIP_JOINTS, TRIPOD_COLUMNS, GaitCommand, TripodGait
from tdrslip_core.params import ModelParams
from tdrslip_core.stride_feedback import (
    FeedbackSettings,
    LegShaper,
    StrideDecision,
    StrideFeedback,
)

#: s of /odom kept (a stride is ~0.15 s; the start pose is kept apart).
ODOM_KEEP_S = 2.0

#: Parameters of the mode: name: (default, low, high, description); doubles, read-only.
FEEDBACK_PARAMETERS: dict[str, tuple[float, float, float, str]] = {
    'heading_gain': (1.0, 0.0, 20.0,
                     'stride_feedback: per-side landing-angle offset per rad of heading error'),
    'heading_rate_gain': (0.0, 0.0, 20.0,
                          'stride_feedback: per-side offset per rad of heading-error change over one stride'),
    'heading_integral_gain': (0.0, 0.0, 5.0,
                              'stride_feedback: per-side offset added per stride per rad of heading error'),
    'sweep_gain': (0.0, 0.0, 20.0,
                   "stride_feedback: each side's stance sweep scaled by 1 + side x this x the heading "
                   'offset [1/rad] (0: landing-angle offset only)'),
    'heading_limit_deg': (10.0, 0.0, 30.0,
                          'stride_feedback: limit of the per-side landing-angle offset [deg]'),
    'lateral_gain_deg_per_m': (30.0, 0.0, 300.0,
                               'stride_feedback: heading reference towards the start line per m of lateral '
                               'offset [deg/m]'),
    'lateral_limit_deg': (10.0, 0.0, 45.0, 'stride_feedback: limit of that heading reference [deg]'),
    'stride_gain': (0.2, 0.0, 1.0,
                    'stride_feedback: fraction of the deadbeat gain on (v, alpha) for beta, tau'),
    'speed_integral_gain': (0.1, 0.0, 2.0,
                            'stride_feedback: integral of the relative speed error per stride (removes the '
                            "robot's steady offset from the plan)"),
    'speed_integral_limit': (0.3, 0.0, 2.0, 'stride_feedback: limit of that integral (relative speed)'),
    'alpha_weight': (0.0, 0.0, 1.0, 'stride_feedback: weight of the measured touchdown angle alpha in the '
                     'controller (0: speed only)'),
    'heading_stride_mean': (0.0, 0.0, 1.0,
                            'stride_feedback: 1 = the heading error is the mean over the stride that ended '
                            '(filters the within-stride yaw swing), 0 = the heading at touchdown'),
    'offset_rate': (2.0, 0.01, 100.0, 'stride_feedback: slew rate of a leg offset in recirculation [rad/s]'),
}


class FeedbackSetupError(ValueError):
    """The plan summary lacks what the controller needs."""


def _num(values: Mapping[str, str], key: str) -> float:
    try:
        return float(values[key])
    except KeyError:
        msg = f"stride_feedback: the plan summary has no '{key}'"
        raise FeedbackSetupError(msg) from None
    except ValueError:
        msg = f"stride_feedback: the plan summary's '{key}' = {values[key]!r} is not a number"
        raise FeedbackSetupError(msg) from None


def operating_point(values: Mapping[str, str]) -> tuple[OperatingPoint, float]:
    """The plan's fixed point (model units) and its average speed (m/s) from /plan/summary values."""
    params = ModelParams(l=_num(values, 'model_l'), r=_num(values, 'model_r'),
                         phi0=_num(values, 'model_phi0_rad'),
                         k=_num(values, 'model_k'), c=_num(values, 'model_c'), tau=_num(values, 'tau'),
                         tau_rise=_num(values, 'model_tau_rise'))
    point = OperatingPoint(params=params, beta=_num(values, 'beta_rad'), v=_num(values, 'v_star'),
                           alpha=_num(values, 'alpha_star_rad'))
    return point, _num(values, 'average_speed_mps')


def settings_from(p: Mapping[str, float]) -> FeedbackSettings:
    return FeedbackSettings(
        heading_gain=p['heading_gain'], heading_rate_gain=p['heading_rate_gain'],
        heading_limit=math.radians(p['heading_limit_deg']),
        lateral_gain=math.radians(p['lateral_gain_deg_per_m']),
        lateral_limit=math.radians(p['lateral_limit_deg']),
        stride_gain=p['stride_gain'], speed_integral_gain=p['speed_integral_gain'],
        speed_integral_limit=p['speed_integral_limit'], offset_rate=p['offset_rate'],
        alpha_weight=p['alpha_weight'], heading_integral_gain=p['heading_integral_gain'],
        sweep_gain=p['sweep_gain'])


def _yaw(qx: float, qy: float, qz: float, qw: float) -> float:
    return math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))


@dataclass(frozen=True)
class _Pose:
    t_ns: int
    x: float
    y: float
    yaw: float
    vz: float  # world frame


class FeedbackRuntime:
    """One run's feedback: the controller of the first plan, /odom, touchdowns and the shaper."""

    def __init__(self, summary_values: Mapping[str, str], settings: FeedbackSettings, *,
                 heading_stride_mean: bool = False) -> None:
        self._stride_mean = heading_stride_mean
        point, avg = operating_point(summary_values)
        self.controller_error = ''
        controller: StrideController | None = None
        try:
            lin = linearize(point)
            bounds = InputBounds()
            controller = StrideController(lin, deadbeat_gain(lin, bounds), bounds)
        except ControlError as exc:  # e.g. R-SLIP on its feasibility edge: hold the heading only
            self.controller_error = str(exc)
        self.feedback = StrideFeedback(point, controller, avg, settings)
        sides = [1.0 if name.startswith('L') else -1.0 for name in HIP_JOINTS]
        self.shaper = LegShaper(sides, offset_rate=settings.offset_rate, sweep_gain=settings.sweep_gain)
        self._odom: list[_Pose] = []
        self._odom_t: list[int] = []
        self._start: _Pose | None = None
        self._pending: list[int] = []  # touchdown times (ns) from shaped windows, not yet decided
        self._last_td: _Pose | None = None
        self._decided_ns = -1  # the latest touchdown decided
        self.waiting_for_ns: int | None = None  # the /odom time a held-back window waits for
        self.last: StrideDecision | None = None

    # ------------------------------------------------------------------ inputs

    def on_odom(self, msg: Odometry) -> None:
        st = msg.header.stamp
        t = st.sec * 1_000_000_000 + st.nanosec
        if self._odom_t and t <= self._odom_t[-1]:
            return
        p, o, v = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear
        # Twist is in the body frame: world vz = third row of R times v.
        qx, qy, qz, qw = o.x, o.y, o.z, o.w
        r20, r21, r22 = 2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy)
        pose = _Pose(t, p.x, p.y, _yaw(qx, qy, qz, qw), r20 * v.x + r21 * v.y + r22 * v.z)
        self._odom.append(pose)
        self._odom_t.append(t)
        cut = bisect.bisect_left(self._odom_t, t - round(ODOM_KEEP_S * 1e9))
        if cut > 0:
            del self._odom[:cut]
            del self._odom_t[:cut]

    @property
    def odom_until_ns(self) -> int | None:
        return self._odom_t[-1] if self._odom_t else None

    def _at(self, t_ns: int) -> _Pose | None:
        """The last /odom sample at or before t_ns once a later one (or one at t_ns) is in."""
        if not self._odom_t or self._odom_t[-1] < t_ns:
            return None
        i = bisect.bisect_right(self._odom_t, t_ns) - 1
        return self._odom[max(i, 0)]

    # ------------------------------------------------------------------ decisions

    def ready(self, cutoff_ns: int, gait: TripodGait) -> bool:
        """Decide every pending touchdown at or before cutoff_ns; False while /odom lags behind one."""
        start_ns = round(gait.start_s * 1e9)
        self.waiting_for_ns = None
        if self._start is None:
            if cutoff_ns < start_ns:
                return True
            self._start = self._at(start_ns)
            if self._start is None:
                self.waiting_for_ns = start_ns
                return False
        while self._pending and self._pending[0] <= cutoff_ns:
            td = self._pending[0]
            pose = self._at(td)
            if pose is None:
                self.waiting_for_ns = td
                return False
            self._decide(td, pose, gait)
            self._decided_ns = td
            self._pending.pop(0)
        return True

    def _decide(self, td_ns: int, pose: _Pose, gait: TripodGait) -> None:
        s0 = self._start
        assert s0 is not None
        prev = self._last_td
        self._last_td = pose
        if prev is None or pose.t_ns <= prev.t_ns:
            return  # the first touchdown: no stride to measure yet
        dt = (pose.t_ns - prev.t_ns) * 1e-9
        speed = math.hypot(pose.x - prev.x, pose.y - prev.y) / dt
        dx, dy = pose.x - s0.x, pose.y - s0.y
        lateral = -dx * math.sin(s0.yaw) + dy * math.cos(s0.yaw)
        t = td_ns * 1e-9
        heading = pose.yaw - s0.yaw
        if self._stride_mean:
            i0 = bisect.bisect_right(self._odom_t, prev.t_ns)
            i1 = bisect.bisect_right(self._odom_t, pose.t_ns)
            yaws = np.array([p.yaw for p in self._odom[i0:i1]]) - s0.yaw
            if yaws.size:
                heading = float(np.arctan2(np.mean(np.sin(yaws)), np.mean(np.cos(yaws))))
        decision = self.feedback.touchdown(t, speed_mps=speed, vz_mps=pose.vz,
                                           heading_error=heading,
                                           lateral_offset_m=lateral, speed_control=t >= gait.ramp_end_s)
        self.last = decision
        fb = self.feedback
        self.shaper.set_targets(decision.beta - fb.beta_star, decision.heading_offset,
                                decision.tau / fb.tau_star if fb.tau_star > 0.0 else 1.0)

    # ------------------------------------------------------------------ commands

    def shape(self, cmd: GaitCommand, gait: TripodGait) -> GaitCommand:
        """The window's commands with the current offsets and factors; notes its touchdowns."""
        stance = np.zeros(cmd.q.shape, dtype=np.bool_)
        for x, cols in enumerate(TRIPOD_COLUMNS):
            s = gait.in_stance(cmd.t, 0 if x == 0 else 1)
            for c in cols:
                stance[:, c] = s
            rising = np.flatnonzero(s[1:] & ~s[:-1]) + 1
            for i in rising:
                td = round(float(cmd.t[i]) * 1e9)
                if td not in self._pending and td > self._decided_ns:
                    bisect.insort(self._pending, td)
        q, qdot, effort = self.shaper.shape(cmd.t, stance, cmd.q, cmd.qdot, cmd.effort)
        return GaitCommand(t=cmd.t, q=q, qdot=qdot, effort=effort)

    def status_values(self) -> dict[str, Any]:
        d = self.last
        out = {'control': 'stride_feedback', 'feedback_strides': str(len(self.feedback.decisions)),
               'feedback_speed_loop': 'off: ' + self.controller_error if self.controller_error else 'on'}
        if d is not None:
            out.update({
                'feedback_t_s': repr(d.t), 'feedback_speed_mps': repr(d.speed_mps),
                'feedback_v': repr(d.v), 'feedback_alpha_deg': repr(math.degrees(d.alpha)),
                'feedback_beta_deg': repr(math.degrees(d.beta)), 'feedback_tau': repr(d.tau),
                'feedback_heading_error_deg': repr(math.degrees(d.heading_error)),
                'feedback_heading_offset_deg': repr(math.degrees(d.heading_offset)),
                'feedback_lateral_offset_m': repr(d.lateral_offset_m),
                'feedback_speed_control': 'true' if d.speed_control else 'false',
                'plan_beta_deg': repr(math.degrees(self.feedback.beta_star)),
                'plan_tau': repr(self.feedback.tau_star),
            })
        return out
