"""tdrslip_core.planning.recirc_phasing: the phased recirculation as TripodGait commands it, checked against
independent computations from the commanded trajectory (finite differences of q(t), the planner's
torque-speed check, pybullet's inverse dynamics of the URDF)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from model_plans import robot_with_model_tau, stable_fixed_point

from tdrslip_core.planning.gait import TRIPOD_COLUMNS, TripodGait, plan_from_fixed_point
from tdrslip_core.planning.planner import _stall_torque_needed
from tdrslip_core.planning.recirc_phasing import (
    RecirculationTiming,
    choose_phasing,
    mean_pull,
    recirculation_feedforward,
)
from tdrslip_ros.cli.plan import load_limits

ROBOT_YAML = Path(__file__).resolve().parents[2] / 'config' / 'robot.yaml'
START, RAMP = 0.4, 0.5
DT = 1e-5


@pytest.fixture(scope='module')
def setup():
    # A plan the motors can recirculate (T 134 ms, peak 35 rad/s; k ~ 5, c ~ 1, tau~ 0.6, beta 88 deg).
    robot = robot_with_model_tau(0.6)
    plan, _ = plan_from_fixed_point(stable_fixed_point(robot, 88.0), robot, plan_id=1)
    limits = load_limits(ROBOT_YAML, 1.0)
    timing = RecirculationTiming(limits, feedforward=True)
    phased = TripodGait(plan, start_s=START, ramp_s=RAMP, timing=timing)
    single = TripodGait(plan, start_s=START, ramp_s=RAMP)
    # One leg cycle of tripod B well after the ramp, from its liftoff: tripod A's stance is
    # [t_td, t_td + T_s] with t_td = liftoff + T_f.
    t_sw = START + RAMP + 4.0 * plan.period_s
    t = np.arange(t_sw, t_sw + 4.0 * plan.period_s, DT)
    in_b = phased.in_stance(t, 1)
    lo = int(np.flatnonzero(in_b[:-1] & ~in_b[1:])[0]) + 1  # first liftoff of tripod B
    t_lo = float(t[lo])
    return {'plan': plan, 'limits': limits, 'timing': timing, 'phased': phased, 'single': single,
            't_lo': t_lo}


def _tripod_b(gait: TripodGait, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    cmd = gait.command(t)
    c = TRIPOD_COLUMNS[1][0]
    return cmd.q[:, c], cmd.qdot[:, c], cmd.effort[:, c]


def test_phasing_exists_and_lowers_the_pull(setup):
    ph = setup['timing'].phasing(setup['plan'])
    assert ph is not None
    assert abs(ph.pull_n) < abs(ph.pull_single_n)
    assert ph.pull_single_n > 0.0  # the single recirculation pulls the body up


def test_acceleration_is_zero_during_the_other_stance(setup):
    plan, t_lo = setup['plan'], setup['t_lo']
    t_td, ts = t_lo + plan.flight_s, plan.stance_s
    t = np.arange(t_td + 5 * DT, t_td + ts - 5 * DT, DT)
    assert setup['phased'].in_stance(t, 0).all() and not setup['phased'].in_stance(t, 1).any()
    _, v, _ = _tripod_b(setup['phased'], t)
    acc = np.gradient(v, DT)
    assert np.max(np.abs(acc)) < 1e-3
    _, v1, _ = _tripod_b(setup['single'], t)
    assert np.max(np.abs(np.gradient(v1, DT))) > 10.0  # the single one accelerates there


def test_recirculation_is_continuous_and_reaches_the_touchdown(setup):
    plan, t_lo = setup['plan'], setup['t_lo']
    t = np.arange(t_lo - 0.01, t_lo + plan.stance_s + 2 * plan.flight_s + 0.01, DT)
    q, v, _ = _tripod_b(setup['phased'], t)
    qs, vs, _ = _tripod_b(setup['single'], t)
    assert np.max(np.abs(np.diff(q))) < 50.0 * DT  # no jump: |dq| <= peak rate x dt
    assert np.max(np.abs(np.diff(v))) < 5e3 * DT  # rates continuous (bounded acceleration)
    assert q[0] == pytest.approx(qs[0], abs=1e-12) and q[-1] == pytest.approx(qs[-1], abs=1e-9)
    assert v[-1] == pytest.approx(vs[-1], abs=1e-6)


def test_phasing_stays_inside_the_motor_line_and_pull_matches_the_trajectory(setup):
    """Independent of the module's own sums: rate and stall torque from finite differences of the
    gait's commanded q(t), and the mean vertical pull as -m times the mean of the finite-difference
    acceleration of z_rel(q(t)) over the other tripod's stance."""
    plan, limits, t_lo = setup['plan'], setup['limits'], setup['t_lo']
    ph = setup['timing'].phasing(plan)
    t = np.arange(t_lo + 2 * DT, t_lo + plan.stance_s + 2 * plan.flight_s - 2 * DT, DT)
    q, v, _ = _tripod_b(setup['phased'], t)
    assert np.max(v) <= limits.hip_speed and np.min(v) >= 0.0
    acc = np.gradient(v, DT)
    need = _stall_torque_needed(limits.leg_inertia * acc, v, limits)
    # Within the motor line, or what the single recirculation already needs where that is more.
    _, vs_all, _ = _tripod_b(setup['single'], t)
    need_single = _stall_torque_needed(limits.leg_inertia * np.gradient(vs_all, DT), vs_all, limits)
    assert need <= max(limits.hip_torque, need_single) * 1.001
    assert need == pytest.approx(ph.stall_torque, rel=0.02)
    x0, z0 = limits.leg_com
    t_td = t_lo + plan.flight_s
    sel = (t >= t_td) & (t <= t_td + plan.stance_s)
    z = -x0 * np.sin(q) + z0 * np.cos(q)
    zdd = np.gradient(np.gradient(z, DT), DT)
    pull = -limits.leg_mass * float(np.mean(zdd[sel]))
    assert pull == pytest.approx(ph.pull_n, abs=0.02 * abs(ph.pull_single_n))
    # The single recirculation's pull from its own trajectory, as the module's formula has it.
    qs, vs, _ = _tripod_b(setup['single'], t)
    zs = -x0 * np.sin(qs) + z0 * np.cos(qs)
    pull_s = -limits.leg_mass * float(np.mean(np.gradient(np.gradient(zs, DT), DT)[sel]))
    assert pull_s == pytest.approx(ph.pull_single_n, rel=0.02)
    i0, i1 = np.flatnonzero(sel)[[0, -1]]
    assert float(mean_pull(qs[i0], vs[i0], qs[i1], vs[i1], plan.stance_s, limits)) == pytest.approx(
        pull_s, rel=0.02)


def test_recirculation_effort_is_the_feedforward_and_stance_effort_unchanged(setup):
    plan, limits, t_lo = setup['plan'], setup['limits'], setup['t_lo']
    t = np.arange(t_lo - plan.stance_s * 0.5, t_lo + plan.stance_s + 2 * plan.flight_s, DT)
    q, v, e = _tripod_b(setup['phased'], t)
    _, _, e_single = _tripod_b(setup['single'], t)
    stance = setup['phased'].in_stance(t, 1)
    assert np.array_equal(e[stance], e_single[stance])
    rec = ~stance
    acc = np.gradient(v, DT)
    inner = rec & np.roll(rec, 2) & np.roll(rec, -2)
    ff = recirculation_feedforward(q[inner], acc[inner], limits)
    # Away from the pieces' joints, where the acceleration steps and differences smear it.
    err = np.abs(e[inner] - ff)
    assert np.mean(err < 0.01 * np.max(np.abs(ff))) > 0.999
    assert np.all(e_single[rec] == 0.0)


def test_feedforward_is_pybullets_inverse_dynamics(tmp_path: Path, setup):
    """I qddot + the leg's weight torque against pybullet's inverse dynamics of the generated URDF
    (fixed base, passive joint at rest)."""
    import pybullet as pb

    from hexapod_sim_node.robot_model import load_robot_config, write_robot_files

    limits = setup['limits']
    cfg = load_robot_config(ROBOT_YAML)
    c = pb.connect(pb.DIRECT)
    try:
        rid = pb.loadURDF(str(write_robot_files(cfg, tmp_path)), useFixedBase=True, physicsClientId=c,
                          flags=pb.URDF_USE_INERTIA_FROM_FILE)
        pb.setGravity(0.0, 0.0, -9.81, physicsClientId=c)
        n = pb.getNumJoints(rid, physicsClientId=c)
        hip = [pb.getJointInfo(rid, i, physicsClientId=c)[1].decode() for i in range(n)].index('R1_hip')
        for q, qd, qdd in ((0.3, 10.0, 800.0), (math.pi, 35.0, 0.0), (4.0, 20.0, -1500.0)):
            pos, vel, acc = [0.0] * n, [0.0] * n, [0.0] * n
            pos[hip], vel[hip], acc[hip] = q, qd, qdd
            tau = pb.calculateInverseDynamics(rid, pos, vel, acc, physicsClientId=c)[hip]
            ff = float(recirculation_feedforward(np.array([q]), np.array([qdd]), limits)[0])
            assert ff == pytest.approx(tau, rel=1e-6, abs=1e-6)
    finally:
        pb.disconnect(c)


def test_no_gain_keeps_the_single_recirculation_bit_for_bit(setup):
    """The same stance with the flat-topped shape p = 4: its single recirculation already pulls
    less than any phasing the motors allow, so the gait commands exactly the single one."""
    import dataclasses

    flat = dataclasses.replace(setup['plan'], recirculation_shape=4.0)
    assert choose_phasing(flat, setup['limits']) is None
    gait = TripodGait(flat, start_s=START, ramp_s=RAMP, timing=RecirculationTiming(setup['limits']))
    t = np.linspace(START + RAMP, START + RAMP + 0.5, 2001)
    a, b = gait.command(t), TripodGait(flat, start_s=START, ramp_s=RAMP).command(t)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.effort, b.effort)
