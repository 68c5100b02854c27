"""Hip command windows sampled at the simulator's own time (no ROS, no pybullet).

The gait node sends windows of hip set points stamped in sim time; the simulator samples
them at every physics step (cubic Hermite between points for position and velocity, linear
for the feedforward torque), so the motion does not depend on when messages are delivered.
A newer window replaces the stored points from its first point's time on. Where no window
covers the current time the hips hold where they were with a limited torque; if that lasts
`timeout_s` the commander reports a timeout.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

N_HIPS = 6


#: Windows whose hip speeds exceed this multiple of the motor's no-load speed are refused. The
#: plans' recirculation asks for more than the no-load speed (the legs lag there; figure in
#: docs/decisions.md, "Simulator windows"), so the factor only refuses commands no motor of this
#: kind could follow.
ENVELOPE_SPEED_FACTOR = 4.0
#: Slack on where a window's first point may lie (rad), beyond what the hips can reach at the
#: envelope's speed from the current set point: a new plan may restart the gait's phase.
REACH_MARGIN_RAD = math.pi
GAP_TOLERANCE_S = 1e-6  # windows on the gait's ns grid meet exactly; this absorbs float rounding


class TrajectoryError(ValueError):
    """A command window is unusable; the message says why and `reason` is a short key for counting."""

    def __init__(self, message: str, reason: str = 'malformed') -> None:
        super().__init__(message)
        self.reason = reason


class HipSetpoint(NamedTuple):
    """What the hip controllers track at one instant (arrays of 6, order of robot_model.HIP_JOINTS)."""

    position: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray
    torque_limit: float | None  # None: the motors' own limits
    covered: bool


class HipTrajectory:
    """Stored hip set points (absolute sim times), sampled by cubic Hermite interpolation."""

    def __init__(self) -> None:
        self._t = np.empty(0)
        self._q = np.empty((0, N_HIPS))
        self._v = np.empty((0, N_HIPS))
        self._e = np.empty((0, N_HIPS))
        self._i = 0
        self._rows: list[tuple[float, list[float], list[float], list[float]]] = []
        self._t0, self._t1 = math.inf, -math.inf

    def __len__(self) -> int:
        return len(self._t)

    @property
    def end_time(self) -> float:
        return float(self._t[-1]) if len(self._t) else -math.inf

    def insert(self, t: np.ndarray, q: np.ndarray, v: np.ndarray | None = None,
               e: np.ndarray | None = None) -> None:
        """Add a window: times (n,) and positions, velocities, efforts (n, 6); replaces from t[0] on."""
        t = np.asarray(t, dtype=float)
        q = np.asarray(q, dtype=float)
        n = len(t)
        if n == 0:
            raise TrajectoryError('the window has no points')
        if q.shape != (n, N_HIPS):
            raise TrajectoryError(f'positions must be {n} x {N_HIPS}, got shape {q.shape}')
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0.0):
            raise TrajectoryError('point times (header.stamp + time_from_start) must strictly increase',
                                  'non-monotonic')
        if not np.all(np.isfinite(q)):
            raise TrajectoryError('positions must be finite', 'non-finite')
        if v is None:
            v = np.gradient(q, t, axis=0) if n > 1 else np.zeros_like(q)
        v = np.asarray(v, dtype=float)
        e = np.zeros_like(q) if e is None else np.asarray(e, dtype=float)
        for name, a in (('velocities', v), ('effort', e)):
            if a.shape != (n, N_HIPS):
                raise TrajectoryError(f'{name} must be empty or {n} x {N_HIPS}, got shape {a.shape}')
            if not np.all(np.isfinite(a)):
                raise TrajectoryError(f'{name} must be finite', 'non-finite')
        keep = self._t < t[0]
        self._t = np.concatenate([self._t[keep], t])
        self._q = np.concatenate([self._q[keep], q])
        self._v = np.concatenate([self._v[keep], v])
        self._e = np.concatenate([self._e[keep], e])
        self._i = 0
        self._cache_rows()

    def _cache_rows(self) -> None:
        # Python floats for the per-step sampling: numpy's per-call overhead on arrays of 6
        # costs more than the arithmetic (about 3x slower here).
        self._rows = list(zip(self._t.tolist(), self._q.tolist(), self._v.tolist(), self._e.tolist(),
                              strict=True))
        self._t0 = float(self._t[0]) if len(self._t) else math.inf
        self._t1 = float(self._t[-1]) if len(self._t) else -math.inf

    @property
    def start_time(self) -> float:
        return self._t0

    def covers(self, t: float) -> bool:
        return self._t0 <= t <= self._t1

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Position, velocity and effort at time t, or None where no window covers t."""
        rows = self._rows
        n = len(rows)
        if n == 0 or t < self._t0 or t > self._t1:
            return None
        if n == 1:
            return self._q[0].copy(), self._v[0].copy(), self._e[0].copy()
        i = self._i
        if not (i + 1 < n and rows[i][0] <= t <= rows[i + 1][0]):
            i = int(np.searchsorted(self._t, t, side='right')) - 1
            i = min(max(i, 0), n - 2)
            self._i = i
        ta, q0, v0, e0 = rows[i]
        tb, q1, v1, e1 = rows[i + 1]
        h = tb - ta
        s = (t - ta) / h
        s2 = s * s
        s3 = s2 * s
        # Cubic Hermite basis (position) and its derivative (velocity); linear effort.
        a, b, c, d = 2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * h, 3 * s2 - 2 * s3, (s3 - s2) * h
        g, m, k = (6 * s2 - 6 * s) / h, 3 * s2 - 4 * s + 1, 3 * s2 - 2 * s
        r = 1.0 - s
        q = [a * x0 + b * w0 + c * x1 + d * w1 for x0, w0, x1, w1 in zip(q0, v0, q1, v1, strict=True)]
        v = [g * (x0 - x1) + m * w0 + k * w1 for x0, w0, x1, w1 in zip(q0, v0, q1, v1, strict=True)]
        e = [r * f0 + s * f1 for f0, f1 in zip(e0, e1, strict=True)]
        return np.array(q), np.array(v), np.array(e)

    def prune(self, t: float) -> None:
        """Forget points no longer needed at times >= t (keeps the one at or before t)."""
        k = int(np.searchsorted(self._t, t, side='right')) - 1
        if k > 0:
            self._t, self._q, self._v, self._e = self._t[k:], self._q[k:], self._v[k:], self._e[k:]
            self._i = 0
            self._cache_rows()


class HipCommander:
    """Turns stored windows into set points; holds position with a limited torque when uncovered."""

    def __init__(self, initial_positions: np.ndarray, *, timeout_s: float, hold_torque_limit: float,
                 require_commands: bool = True) -> None:
        self.trajectory = HipTrajectory()
        self.timeout_s = timeout_s
        self.hold_torque_limit = hold_torque_limit
        self.require_commands = require_commands
        self._hold = np.asarray(initial_positions, dtype=float).copy()
        self._zeros = np.zeros(N_HIPS)
        self._uncovered_since: float | None = 0.0
        self._steps = 0

    def accept(self, t: np.ndarray, q: np.ndarray, v: np.ndarray | None, e: np.ndarray | None, *,
               now: float, horizon_s: float, speed_limit: float) -> None:
        """Check a window against the current sim time `now` and store it (`HipTrajectory.insert`).

        Refused, with the stored windows kept: a window that ends before `now` (stale: it would
        wipe the future windows), one that starts more than `horizon_s` ahead of `now` (it would
        count as covering the time until then), one that starts after both `now` and the stored
        windows' end (a gap), and hip speeds or a start position outside what a motor of no-load
        speed `speed_limit` could follow (ENVELOPE_SPEED_FACTOR, REACH_MARGIN_RAD).
        """
        t = np.asarray(t, dtype=float)
        q = np.asarray(q, dtype=float)
        if len(t) and np.all(np.isfinite(t)):
            if t[-1] < now:
                raise TrajectoryError(f'stale: the window ends at t = {t[-1]:.6f} s, before the current '
                                      f'sim time {now:.6f} s', 'stale')
            if t[0] > now + horizon_s:
                raise TrajectoryError(f'the window starts at t = {t[0]:.6f} s, more than command_horizon_s '
                                      f'= {horizon_s:g} s after the current sim time {now:.6f} s',
                                      'beyond horizon')
            covered_until = max(self.trajectory.end_time, now)
            if t[0] > covered_until + GAP_TOLERANCE_S:
                raise TrajectoryError(f'gap: the window starts at t = {t[0]:.6f} s, after the stored windows '
                                      f'and the current sim time ({covered_until:.6f} s)', 'gap')
        max_speed = ENVELOPE_SPEED_FACTOR * speed_limit
        if q.ndim == 2 and q.shape[1] == N_HIPS and np.all(np.isfinite(q)) and len(t) == len(q):
            if v is not None and np.all(np.isfinite(v)) and np.max(np.abs(v), initial=0.0) > max_speed:
                raise TrajectoryError(f'hip velocities up to {np.max(np.abs(v)):.4g} rad/s exceed '
                                      f'{ENVELOPE_SPEED_FACTOR:g} x the motor no-load speed '
                                      f'({speed_limit:g} rad/s)', 'motor envelope')
            if len(t) > 1 and np.all(np.diff(t) > 0.0):
                implied = np.max(np.abs(np.diff(q, axis=0)) / np.diff(t)[:, None])
                if implied > max_speed:
                    raise TrajectoryError(f'hip positions change at up to {implied:.4g} rad/s between '
                                          'points, '
                                          f'more than {ENVELOPE_SPEED_FACTOR:g} x the motor no-load speed '
                                          f'({speed_limit:g} rad/s)', 'motor envelope')
            ref = self._reference(float(t[0]))
            reach = max_speed * max(float(t[0]) - now, 0.0) + REACH_MARGIN_RAD
            jump = float(np.max(np.abs(q[0] - ref)))
            if jump > reach:
                raise TrajectoryError(f"the first point is {jump:.4g} rad from the hips' set point, more "
                                      f'than they can reach by its time ({reach:.4g} rad)', 'motor envelope')
        self.trajectory.insert(t, q, v, e)

    def _reference(self, t: float) -> np.ndarray:
        """Where the hips are meant to be at t: the stored windows' set point, else the hold position."""
        sample = self.trajectory.sample(t)
        if sample is not None:
            return sample[0]
        return self._hold

    def setpoint(self, t: float, measured_positions: np.ndarray) -> HipSetpoint:
        sample = self.trajectory.sample(t)
        if sample is not None:
            self._uncovered_since = None
            self._steps += 1
            if self._steps % 1000 == 0:
                self.trajectory.prune(t)
            return HipSetpoint(sample[0], sample[1], sample[2], None, True)
        if self._uncovered_since is None:
            self._uncovered_since = t
            self._hold = np.asarray(measured_positions, dtype=float).copy()
        return HipSetpoint(self._hold, self._zeros, self._zeros, self.hold_torque_limit, False)

    def uncovered_for(self, t: float) -> float:
        """Sim time since a window last covered the current time (0 while covered)."""
        return 0.0 if self._uncovered_since is None else t - self._uncovered_since

    def timed_out(self, t: float) -> bool:
        return self.require_commands and self.uncovered_for(t) >= self.timeout_s
