"""The simulated hexapod runs on a real TDR-SLIP plan (no ROS): run_offline + TripodGait.

The plan is the planner's 1M plan at 2.0 m/s from a small search grid (torques 0.8, 0.9;
landing angles 86-89 deg), built once per module (~5 s). The robot walks into the run over a
2 s ramp (start_duty 0.6) and then runs 3 s on the plan. The runway is widened to 4 m and
lengthened to 12 m, and the force plates span it: nothing steers the robot, and its heading
drifts 10-30 deg over the run.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hexapod_sim_node.robot_model import load_robot_config
from hexapod_sim_node.tools.run_offline import run_gait
from hexapod_sim_node.world import load_sim_config
from tdrslip_core.model.params import RobotParams
from tdrslip_core.planning.gait import TripodGait, plan_from_fixed_point
from tdrslip_core.planning.planner import plan_running

START_S = 0.3
RAMP_S = 2.0
RUN_S = 3.0


@pytest.fixture(scope='module')
def running():
    plan = plan_running(RobotParams(), 2.0, '1M', taus=(0.8, 0.9),
                        betas=[math.radians(b) for b in (86, 87, 88, 89)])
    assert plan.ok, plan.message
    model_plan, _ = plan_from_fixed_point(plan.fixed_point, plan.robot, plan_id=1)
    gait = TripodGait(model_plan, start_s=START_S, ramp_s=RAMP_S, start_duty=0.6)
    # Plates as wide as the runway, so the (unsteered) robot crosses them wherever it drifts.
    sim = dataclasses.replace(load_sim_config(), runway_width=4.0, runway_length=12.0,
                              plate_width=(3.9, 3.9))
    run = run_gait(gait, gait.ramp_end_s + RUN_S, robot=load_robot_config().with_damper('1M'), sim=sim)
    return plan, model_plan, gait, run


def test_runs_three_seconds_on_the_plan_without_falling(running):
    _, _, gait, run = running
    assert run.fault is None
    assert run.t[-1] == pytest.approx(gait.ramp_end_s + RUN_S, abs=2e-3)
    after = run.t > gait.ramp_end_s
    # The fault limit is 60 deg; running stays well inside it.
    assert np.degrees(np.abs(run.pitch[after])).max() < 45.0
    assert np.degrees(np.abs(run.roll[after])).max() < 45.0


def test_moves_forward_at_roughly_the_planned_speed(running):
    plan, _, gait, run = running
    v = run.average_speed(gait.ramp_end_s, run.t[-1])
    # 30 %: measured -6 %; across the damper settings and small changes of the hip gains the
    # achieved speed ranged 0.76-1.35 x plan (no speed feedback, slipping, leg-swing recoil).
    assert v == pytest.approx(plan.average_speed_mps, rel=0.3)
    # Forward along the heading the robot has, not just anywhere.
    assert run.x[-1] - run.x[run.t <= gait.ramp_end_s][-1] > 0.7 * plan.average_speed_mps * RUN_S


def test_flight_phases_occur_in_every_stride(running):
    _, model_plan, gait, run = running
    airborne = ~np.any(run.rim_contact, axis=1)
    period = model_plan.period_s
    starts = np.arange(gait.ramp_end_s, run.t[-1] - period, period)
    in_flight = [np.mean(airborne[(run.t >= a) & (run.t < a + period)]) for a in starts]
    # Model flight fraction 0.67; the robot's rims leave the ground for a good part of each
    # model period, and in nearly every one.
    assert np.mean(in_flight) > 0.25
    assert np.mean(np.array(in_flight) > 0.05) > 0.9
    # ... and they do touch down: stances too.
    assert np.mean(np.array(in_flight) < 0.95) > 0.9


def test_plates_read_zero_in_flight_and_carry_the_stances(running):
    _, _, gait, run = running
    # Body over the plates (x 1.7-2.91 m) with its rims well inside them.
    over = (run.t > gait.ramp_end_s) & (run.x > 1.9) & (run.x < 2.7)
    assert over.sum() > 200  # 0.2 s: about 1.5 model periods at 2 m/s
    fz = run.plate_fz[over].sum(axis=1)
    airborne = ~np.any(run.rim_contact[over], axis=1)
    assert 0.1 < np.mean(airborne) < 0.9
    assert np.abs(fz[airborne]).max() < 1e-6
    assert np.mean(np.abs(fz) < 1e-6) > 0.1  # the plates read zero for part of the crossing
    assert fz.max() > 2.0 * 2.9 * 9.81  # stance peaks well above the weight


def test_the_start_up_walk_keeps_a_tripod_down_and_is_smooth(running):
    _, model_plan, gait, _ = running
    t = np.arange(0.0, gait.ramp_end_s + 4 * model_plan.period_s, 1e-5)
    c = gait.command(t)
    walk = (t >= START_S) & (t < START_S + 0.5 * RAMP_S)
    down = gait.in_stance(t, 0) | gait.in_stance(t, 1)
    assert np.all(down[walk])
    assert np.all(gait.in_stance(np.array([START_S]), 0) & gait.in_stance(np.array([START_S]), 1))
    # Without the walk the plan's own timing leaves both tripods up for most of each period.
    plain = TripodGait(model_plan, start_s=START_S, ramp_s=RAMP_S)
    assert np.mean(~(plain.in_stance(t, 0) | plain.in_stance(t, 1))[walk]) > 0.2
    assert c.qdot.min() >= 0.0
    dq, dt = np.diff(c.q, axis=0), 1e-5
    assert np.abs(np.diff(c.qdot, axis=0)).max() <= 3000.0 * dt
    np.testing.assert_allclose(dq / dt, 0.5 * (c.qdot[1:] + c.qdot[:-1]), rtol=0, atol=0.01)
    # After the ramp the gait is the plan's running gait exactly.
    after = t >= gait.ramp_end_s
    np.testing.assert_array_equal(c.q[after], plain.command(t[after]).q)
