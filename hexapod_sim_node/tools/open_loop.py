"""A simple open-loop alternating tripod gait (Buehler clock) for tests and the benchmark.

Not the TDR-SLIP gait (that is the tripod gait node's job): each leg turns forward
continuously, slowly through a stance sweep [q_touchdown, q_touchdown + sweep] during half of
the period and quickly through the rest of the turn during the other half; tripod B runs half a
period behind tripod A, so one tripod is always on the ground. Angles follow robot_model's
convention (0 = beam straight down, positive = turning forward), unwrapped.
"""

from __future__ import annotations

import math

import numpy as np

from tdrslip_ros.graph import HIP_JOINTS, TRIPOD_A


def clock_angle(s: np.ndarray, q_touchdown: float, sweep: float) -> np.ndarray:
    """Leg angle at clock phase s (cycles, unwrapped); s = 0 at touchdown."""
    s = np.asarray(s, dtype=float)
    k = np.floor(s)
    f = s - k
    stance = q_touchdown + sweep * (f / 0.5)
    flight = q_touchdown + sweep + (2.0 * math.pi - sweep) * ((f - 0.5) / 0.5)
    angle: np.ndarray = 2.0 * math.pi * k + np.where(f < 0.5, stance, flight)
    return angle


def tripod_trajectory(t: np.ndarray, *, period: float = 1.0, ramp: float = 0.5, start: float = 0.2,
                      q_touchdown: float = math.radians(-20.0), sweep: float = math.radians(60.0)
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Hip angles (len(t), 6) and the initial angles (6,), order of HIP_JOINTS.

    Tripod A starts mid-stance, tripod B mid-flight; the clock rate ramps linearly from 0 at
    `start` to 1 / period at `start + ramp` (sim seconds).
    """
    t = np.asarray(t, dtype=float)
    u = np.clip(t - start, 0.0, None)
    cycles = np.where(u < ramp, u**2 / (2.0 * ramp), u - ramp / 2.0) / period
    offsets = np.array([0.25 if j[:2] in TRIPOD_A else 0.75 for j in HIP_JOINTS])
    s = offsets[None, :] + cycles[:, None]
    return clock_angle(s, q_touchdown, sweep), clock_angle(offsets, q_touchdown, sweep)
