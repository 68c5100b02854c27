"""planner_node's tau_rise parameter over DDS. A module of its own: test_planner_node.py keeps a
planner running for its whole module, and two planners would both publish the latched /plan/*."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from planner_process import ROBOT_YAML, planner_process
from test_planner_node import Client, _values, _write_params, atlas_file  # noqa: F401

from tdrslip_core.maps.atlas import Atlas
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import simulate_stride
from tdrslip_core.planning.planner import plan_running
from tdrslip_core.planning.planner_index import SPEED_STEP_MPS, lattice_index, lattice_speed
from tdrslip_ros.cli.plan import load_robot

pytestmark = [pytest.mark.ros, pytest.mark.slow]


def test_tau_rise_plans_the_ramped_model(rclpy_context: Any, atlas_file: Path,  # noqa: F811 (the fixture)
                                         tmp_path: Path) -> None:
    """-p tau_rise (s): the plan is a fixed point of the ramped model (continued from the tau_rise 0
    atlas), its effort follows the ramp, and the parameter is read-only."""
    from tdrslip_core.model.dynamics import torque_ramp
    from tdrslip_ros.nodes.plan_msgs import parse_plan

    rise = 0.02
    # The ramp slows the same branches down: a speed feasible for the ramped model.
    probe = plan_running(load_robot(ROBOT_YAML), 100.0, '1M', atlas=Atlas.load(atlas_file), tau_rise=rise)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    speed = lo + 0.5 * (hi - lo)
    params = _write_params(tmp_path / 'planner.yaml', speed=speed, damper='1M', atlas=str(atlas_file),
                           tau_rise=rise)
    with planner_process(params, tmp_path / 'planner.log', cwd=tmp_path) as proc:
        c = Client(rclpy_context, proc)
        try:
            traj, summary, _ = c.latched()
            v = _values(summary)
            robot = load_robot(ROBOT_YAML)
            assert float(v['tau_rise_s']) == pytest.approx(rise, rel=1e-12)
            assert float(v['model_tau_rise']) == pytest.approx(rise / robot.time_scale, rel=1e-12)
            # Off the speed lattice: solved at its nearest point (PlannerIndex).
            solved = float(v['solved_speed_mps'])
            assert abs(solved - speed) < SPEED_STEP_MPS and lattice_speed(lattice_index(solved)) == solved
            assert float(v['average_speed_mps']) == pytest.approx(float(v['solved_speed_mps']), rel=1e-6)
            model = ModelParams(l=float(v['model_l']), r=float(v['model_r']), phi0=float(v['model_phi0_rad']),
                                k=float(v['model_k']), c=float(v['model_c']), tau=float(v['tau']),
                                tau_rise=float(v['model_tau_rise']))
            stride = simulate_stride(model, float(v['beta_rad']), float(v['v_star']),
                                     float(v['alpha_star_rad']), samples=0, method='reference')
            assert abs(stride.next_v - float(v['v_star'])) < 1e-7
            plan = parse_plan(traj, summary)
            eff = np.array([p.effort[0] for p in traj.points])
            expect = 3 * plan.tau_per_leg * np.array([torque_ramp(t / rise) for t in plan.t])
            np.testing.assert_allclose(eff, expect, rtol=0, atol=1e-6)
            assert eff[0] == 0.0 and eff[-1] == pytest.approx(3 * plan.tau_per_leg, rel=1e-12)
            result = c.set('tau_rise', 0.0)
            assert not result.successful and 'tau_rise' in result.reason
        finally:
            c.close()
