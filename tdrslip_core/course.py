"""Course keeping of one run: heading, lateral drift, stride speeds and recovery (issue 15).

Pure: arrays in, numbers out. Strides are the plan's model strides on the clock: stride k spans
[t0 + k T, t0 + (k + 1) T) from t0 (the end of the start-up ramp; the gait is the plan's there) with
T the plan's period; its speed is the horizontal distance covered over T. The heading error and the
lateral drift are against the pose at the gait start (the robot stands still until then).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: The issue's recovery band: within 5 % of the planned speed.
RECOVERY_BAND = 0.05


@dataclass(frozen=True)
class StrideSpeeds:
    """t: each stride's start (s); speed: its mean horizontal speed (m/s)."""

    t: FloatArray
    speed: FloatArray


def _interp(t: FloatArray, y: FloatArray, at: FloatArray) -> FloatArray:
    return np.asarray(np.interp(at, t, y), dtype=np.float64)


def stride_speeds(t: FloatArray, x: FloatArray, y: FloatArray, *, t0: float, period_s: float) -> StrideSpeeds:
    """Mean horizontal speed of every whole model stride from t0 within the data."""
    if not period_s > 0.0:
        msg = f'period_s = {period_s!r} must be > 0'
        raise ValueError(msg)
    if t.size < 2 or t0 >= t[-1]:
        return StrideSpeeds(np.empty(0), np.empty(0))
    n = math.floor((t[-1] - t0) / period_s + 1e-9)
    edges = t0 + period_s * np.arange(n + 1)
    xe, ye = _interp(t, x, edges), _interp(t, y, edges)
    speed = np.hypot(np.diff(xe), np.diff(ye)) / period_s
    return StrideSpeeds(edges[:-1], np.asarray(speed, dtype=np.float64))


def heading_and_drift(t: FloatArray, x: FloatArray, y: FloatArray, yaw: FloatArray, *, t_start: float
                      ) -> tuple[float, float]:
    """Largest |heading - heading at t_start| (rad) and largest distance from the start line (m, along
    the heading at t_start) over t >= t_start."""
    sel = t >= t_start
    if not np.any(sel):
        return math.nan, math.nan
    i0 = int(np.argmax(sel))
    yaw0 = float(yaw[i0])
    err = np.arctan2(np.sin(yaw[sel] - yaw0), np.cos(yaw[sel] - yaw0))
    dx, dy = x[sel] - x[i0], y[sel] - y[i0]
    lateral = -dx * math.sin(yaw0) + dy * math.cos(yaw0)
    return float(np.max(np.abs(err))), float(np.max(np.abs(lateral)))


def strides_to_recover(strides: StrideSpeeds, *, t_disturbance: float, target_mps: float,
                       band: float = RECOVERY_BAND) -> int | None:
    """Strides after the one holding t_disturbance until the speed stays within ``band`` of the target
    to the end of the data (0: it never left the band), or None if it never settles (or no stride
    follows the disturbance)."""
    after = strides.t + (strides.t[1] - strides.t[0] if strides.t.size > 1 else 0.0) > t_disturbance
    idx = np.flatnonzero(after)
    if idx.size == 0:
        return None
    first = int(idx[0])  # the stride in which the disturbance happens
    inside = np.abs(strides.speed[first:] / target_mps - 1.0) <= band
    for k in range(inside.size):
        if bool(np.all(inside[k:])):
            return k
    return None


def disturbance_time(t: FloatArray, x: FloatArray, values: dict[str, str]) -> float | None:
    """When the run's disturbance happened, from the simulator's disturbance_* values: the push's
    time, else the first time the body crosses the step or the patch's start; None without one."""
    if 'disturbance_push_time_s' in values:
        return float(values['disturbance_push_time_s'])
    for key in ('disturbance_step_down_x_m', 'disturbance_friction_patch_x_m'):
        if key in values:
            where = float(values[key])
            past = np.flatnonzero(x >= where)
            return float(t[past[0]]) if past.size else None
    return None
