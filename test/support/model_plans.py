"""Real model plans for the gait tests (test helpers, imported by test_gait_*.py)."""

from __future__ import annotations

import math
from pathlib import Path

from tdrslip_core.maps.return_map import ASYMPTOTICALLY_STABLE, FixedPoint, find_fixed_points
from tdrslip_core.model.params import RobotParams


def robot_with_model_tau(tau: float) -> RobotParams:
    """The 1M-oil robot whose model torque (three legs) is tau (dimensionless)."""
    base = RobotParams(c_t=0.1674)
    return RobotParams(c_t=0.1674, tau=tau * base.mass * base.g * base.l0 / 3)


def stable_fixed_point(robot: RobotParams, beta_deg: float) -> FixedPoint:
    fps = [f for f in find_fixed_points(robot.to_model(), [math.radians(beta_deg)])
           if f.stability == ASYMPTOTICALLY_STABLE]
    assert fps, f'no stable fixed point at beta = {beta_deg} deg'
    return fps[0]


def small_1m_atlas(out: Path) -> Path:
    """A small atlas (1M-like damping, two torques, landing angles 85-89 deg): 2 m/s is feasible."""
    from tdrslip_core.maps.atlas import AtlasSpec
    from tdrslip_ros.orchestration.sweep import run_sweep

    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.6, 0.8),
                     beta_values=tuple(math.radians(b) for b in range(85, 90)), rslip_v_values=(1.6,))
    run_sweep(spec, out, workers=1)
    return out
