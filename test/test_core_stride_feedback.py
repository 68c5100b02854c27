"""Stride feedback and course keeping without ROS (tdrslip_core.stride_feedback, tdrslip_core.course)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tdrslip_core import course as co
from tdrslip_core.control import InputBounds, OperatingPoint, StrideController, deadbeat_gain, linearize
from tdrslip_core.params import ModelParams
from tdrslip_core.stride_feedback import FeedbackError, FeedbackSettings, LegShaper, StrideFeedback

# The stable fixed point of test_core_control (k = 5, c = 1, tau = 0.3, beta = 80 deg).
POINT = OperatingPoint(ModelParams(k=5.0, c=1.0, tau=0.3), math.radians(80.0), 1.45222, math.radians(10.258))


@pytest.fixture(scope='module')
def controller() -> StrideController:
    lin = linearize(POINT)
    bounds = InputBounds()
    return StrideController(lin, deadbeat_gain(lin, bounds), bounds)


def test_on_plan_the_feedback_keeps_the_plan_and_steers_against_the_heading_error(controller):
    fb = StrideFeedback(POINT, controller, 1.5, FeedbackSettings(lateral_gain=0.0, speed_integral_gain=0.0))
    d = fb.touchdown(3.0, speed_mps=1.5, vz_mps=-0.3, heading_error=0.0, lateral_offset_m=0.0,
                     speed_control=True)
    assert d.beta == pytest.approx(POINT.beta, abs=1e-12) and d.tau == pytest.approx(0.3, abs=1e-12)
    assert d.heading_offset == 0.0
    d = fb.touchdown(3.2, speed_mps=1.5, vz_mps=-0.3, heading_error=math.radians(2.0), lateral_offset_m=0.0,
                     speed_control=True)
    assert d.heading_offset == pytest.approx(math.radians(2.0))
    d = fb.touchdown(3.4, speed_mps=1.5, vz_mps=-0.3, heading_error=math.radians(40.0), lateral_offset_m=0.0,
                     speed_control=True)
    assert d.heading_offset == pytest.approx(FeedbackSettings().heading_limit)


def test_slow_stride_asks_for_the_deadbeat_input_change_scaled_and_clamped(controller):
    g = 0.5
    fb = StrideFeedback(POINT, controller, 1.5, FeedbackSettings(stride_gain=g, speed_integral_gain=0.0))
    d = fb.touchdown(3.0, speed_mps=1.5 * 0.97, vz_mps=0.0, heading_error=0.0, lateral_offset_m=0.0,
                     speed_control=True)
    du = -g * controller.K[:, 0] * (-0.03 * POINT.v)
    assert d.beta == pytest.approx(POINT.beta + du[0], rel=1e-9)
    assert d.tau == pytest.approx(0.3 + du[1], rel=1e-9)
    # Far off: clamped to the atlas range.
    d = fb.touchdown(3.2, speed_mps=0.2, vz_mps=0.0, heading_error=0.0, lateral_offset_m=0.0,
                     speed_control=True)
    b = InputBounds()
    assert b.beta[0] <= d.beta <= b.beta[1] and b.tau[0] <= d.tau <= b.tau[1]
    assert d.tau in b.tau or d.beta in b.beta
    # During the ramp: the plan's inputs.
    d = fb.touchdown(1.0, speed_mps=0.2, vz_mps=0.0, heading_error=0.0, lateral_offset_m=0.0,
                     speed_control=False)
    assert (d.beta, d.tau) == (POINT.beta, 0.3)


def test_the_integral_removes_a_steady_speed_offset_in_the_linear_map(controller):
    """A robot whose speed is the model's minus a constant 8 % (x_{k+1} = A x_k + B u_k - bias): the
    integral drives the measured speed to the plan's, proportional feedback alone does not."""
    lin = controller.lin

    def run(ki: float) -> float:
        fb = StrideFeedback(POINT, controller, 1.5, FeedbackSettings(speed_integral_gain=ki, stride_gain=0.5))
        x = np.zeros(2)
        for k in range(60):
            speed = 1.5 * (1.0 + x[0] / POINT.v) * 0.92
            d = fb.touchdown(3.0 + 0.1 * k, speed_mps=speed, vz_mps=0.0, heading_error=0.0,
                             lateral_offset_m=0.0, speed_control=True)
            u = np.array([d.beta - POINT.beta, d.tau - 0.3])
            x = lin.A @ x + lin.B @ u
        return speed / 1.5 - 1.0

    assert abs(run(0.3)) < 0.005
    assert abs(run(0.0)) > 0.01  # proportional feedback only reduces it (from 8 %)


def test_leg_offsets_change_only_in_recirculation_and_effort_is_latched_per_stance():
    sh = LegShaper([1.0, -1.0], offset_rate=1.0)
    t = np.arange(0.0, 0.2001, 0.002)
    stance = np.zeros((t.size, 2), dtype=bool)
    stance[50:, 0] = True  # leg 0 lands at t = 0.1
    stance[:30, 1] = True  # leg 1 is in stance until 0.058
    sh.set_targets(0.0, 0.05, 1.2)
    z = np.zeros((t.size, 2))
    q, qd, e = sh.shape(t, stance, z, z, np.ones((t.size, 2)))
    assert np.all(q[:30, 1] == 0.0)  # held through the stance
    assert q[-1, 1] == pytest.approx(-0.05)  # then slewed to -0.05: the right legs get q - d (STEER_SIGN)
    assert q[49, 0] == pytest.approx(0.05) and np.all(q[50:, 0] == q[50, 0])
    assert np.max(np.abs(qd)) == pytest.approx(1.0)
    assert np.all(e[50:, 0] == 1.2) and np.all(e[:50, 0] == 1.0)
    assert np.all(e[:30, 1] == 1.0)  # a stance started before the target keeps its effort
    # The next window starts at the last sample: it repeats it exactly.
    q2, _, _ = sh.shape(t[-1:], stance[-1:], z[-1:], z[-1:], np.ones((1, 2)))
    assert np.array_equal(q2[0], q[-1])


def test_without_a_controller_only_the_heading_is_held():
    fb = StrideFeedback(POINT, None, 1.5)
    d = fb.touchdown(3.0, speed_mps=1.0, vz_mps=0.0, heading_error=0.05, lateral_offset_m=0.0,
                     speed_control=True)
    assert (d.beta, d.tau) == (POINT.beta, 0.3)
    assert d.heading_offset == pytest.approx(0.05)


def test_sweep_scales_the_stance_from_touchdown_and_is_continuous_at_liftoff():
    sh = LegShaper([1.0], offset_rate=1.0, sweep_gain=2.0)
    t = np.arange(0.0, 0.1001, 0.002)
    stance = np.zeros((t.size, 1), dtype=bool)
    stance[10:30, 0] = True  # touchdown at 0.02 s, liftoff after 0.058 s
    raw = 10.0 * t[:, None]  # the gait's hip angle, 10 rad/s
    sh.set_targets(0.0, 0.05, 1.0)  # left leg: offset -STEER_SIGN d, sweep 1 + 2 x 0.05
    q, qd, _ = sh.shape(t, stance, raw, np.full_like(raw, 10.0), np.ones_like(raw))
    d = q - raw
    assert qd[20, 0] == pytest.approx(10.0 * 1.1)  # the sweep's rate in stance
    sweep_at_lo = 0.1 * (raw[29, 0] - raw[10, 0])
    assert d[29, 0] - d[10, 0] == pytest.approx(sweep_at_lo)
    assert d[30, 0] == pytest.approx(d[29, 0], abs=1e-12)  # kept at liftoff, then slewed back
    assert abs(d[-1, 0] - 0.05) < abs(d[30, 0] - 0.05)


def test_bad_settings_name_the_value():
    with pytest.raises(FeedbackError, match='heading_gain'):
        FeedbackSettings(heading_gain=-1.0)
    with pytest.raises(FeedbackError, match='offset_rate'):
        FeedbackSettings(offset_rate=0.0)


def test_course_numbers():
    t = np.linspace(0.0, 4.0, 1001)
    v = np.where(t < 2.0, 2.0, np.where(t < 2.5, 1.6, 2.0))
    x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    y = 0.02 * t
    yaw = np.radians(1.0) * (t - 0.5)
    heading, drift = co.heading_and_drift(t, x, y, yaw, t_start=0.5)
    assert math.degrees(heading) == pytest.approx(3.5, rel=1e-6)
    assert drift == pytest.approx(0.07, rel=0.05)
    st = co.stride_speeds(t, x, y, t0=1.0, period_s=0.25)
    assert st.t.size == 12
    assert st.speed[0] == pytest.approx(np.hypot(2.0, 0.02), rel=1e-3)
    # Slowed at 2.0 for 2 strides, back from the stride starting at 2.5.
    assert co.strides_to_recover(st, t_disturbance=2.0, target_mps=2.0) == 2
    assert co.disturbance_time(t, x, {'disturbance_step_down_x_m': '4.0'}) == pytest.approx(2.0, abs=0.01)
    assert co.disturbance_time(t, x, {'disturbance_push_time_s': '3.0'}) == 3.0
    assert co.disturbance_time(t, x, {}) is None


def test_analyse_course_reads_the_gait_status_and_the_disturbance():
    from pathlib import Path

    from tdrslip_core.analysis_report import analyse_course, control_mode
    from tdrslip_core.bag_reader import PlanInfo, RunData

    t = np.linspace(0.0, 4.0, 1001)
    v = np.where((t > 3.0) & (t < 3.25), 2.6, 2.0)  # pushed at 3.0 s, back after one 0.25 s stride
    x = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    pos = np.stack([x, np.zeros_like(t), np.full_like(t, 0.1)], axis=1)
    quat = np.tile([0.0, 0.0, 0.0, 1.0], (t.size, 1))
    zeros3 = np.zeros((t.size, 3))
    run = RunData(path=Path('x'), odom_t=t, position=pos, quaternion=quat, velocity=zeros3,
                  angular_velocity=zeros3, joint_t=t, joint_names=(), joint_position=np.zeros((t.size, 0)),
                  joint_velocity=np.zeros((t.size, 0)), plate_names=(), plate_t=t, plate_force=zeros3,
                  plan=PlanInfo({'period_s': '0.25', 'speed_mps': '2.0'}, np.zeros((5, 2))), robot=None,
                  end_reason='duration reached', message_count=0,
                  sim_values={'disturbance_push_time_s': '3.0', 'end_reason': 'duration reached'},
                  gait_status=({'phase': 'standing', 'gait_start_s': '0.5', 'ramp_end_s': '2.5',
                                'control': 'stride_feedback'},))
    assert control_mode(run) == 'stride_feedback'
    c = analyse_course(run)
    assert c['heading_error_deg'] == 0.0 and c['lateral_drift_m'] == 0.0
    assert c['disturbance_t_s'] == 3.0
    assert len(c['stride_speed_mps']) == 6 and c['stride_speed_mps'][2] == pytest.approx(2.6, rel=0.02)
    assert c['strides_to_recover'] == 1
    assert c['disturbances'] == {'disturbance_push_time_s': '3.0'}
