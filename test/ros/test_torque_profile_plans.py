"""The torque profile beyond the model: CLI, planner (with and without an atlas), the plan
messages and the gait's feedforward effort all carry tau_rise."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from model_plans import robot_with_model_tau, stable_fixed_point

from tdrslip_core.maps.atlas import Atlas, AtlasSpec
from tdrslip_core.maps.return_map import fixed_point_at
from tdrslip_core.model import dynamics as dyn
from tdrslip_core.model.params import ModelParams, RobotParams
from tdrslip_core.model.stride import simulate_stride
from tdrslip_core.planning.gait import TripodGait, plan_from_fixed_point
from tdrslip_core.planning.planner import SPEED_RTOL, plan_running
from tdrslip_ros.orchestration.sweep import run_sweep

TDRSLIP = str(Path(sys.prefix) / 'bin' / 'tdrslip')
TAUS = (0.6, 0.8)
BETAS = tuple(math.radians(b) for b in range(85, 90))
TAU_RISE_S = 0.02


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([TDRSLIP, *args], capture_output=True, text=True, timeout=300)


def test_stride_and_fixed_points_cli_take_tau_rise() -> None:
    r = run('stride', '--k', '5', '--c', '1', '--tau', '0.3', '--tau-rise', '0.1', '--beta-deg', '80',
            '--v', '1.45', '--alpha-deg', '10', '--samples', '0', '--json')
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    lib = simulate_stride(ModelParams(k=5, c=1, tau=0.3, tau_rise=0.1), math.radians(80), 1.45,
                          math.radians(10), samples=0)
    flat = simulate_stride(ModelParams(k=5, c=1, tau=0.3), math.radians(80), 1.45, math.radians(10),
                           samples=0)
    assert d['next']['v'] == lib.next_v != flat.next_v
    assert d['energy']['work_tau'] == lib.work_tau
    f = run('fixed-points', '--k', '5', '--c', '1', '--tau', '0.3', '--tau-rise', '0.1', '--beta-deg', '80',
            '--json', '--no-progress')
    assert f.returncode == 0, f.stderr
    doc = json.loads(f.stdout)
    assert doc['model']['tau_rise'] == 0.1 and doc['fixed_points']
    fp = doc['fixed_points'][0]
    again = fixed_point_at(ModelParams(k=5, c=1, tau=0.3, tau_rise=0.1), math.radians(80), fp['v'],
                           math.radians(fp['alpha_deg']))
    assert again.residual < 1e-9
    for args in (('stride', '--k', '5', '--c', '1', '--tau', '0.3', '--tau-rise', '-0.1', '--beta-deg', '80',
                  '--v', '1', '--alpha-deg', '10'),
                 ('atlas', '--tau-rise', 'nan', '--out', '/tmp/never.json'),
                 ('plan', '--speed', '2', '--tau-rise-s', '-1')):
        bad = run(*args)
        assert bad.returncode == 2, (args, bad.stderr)
        assert '--tau-rise' in bad.stderr.strip().splitlines()[-1] and 'Traceback' not in bad.stderr


@pytest.fixture(scope='module')
def atlases(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp('tr_atlas')
    out = {}
    for name, tr in (('flat', 0.0), ('ramped', TAU_RISE_S / RobotParams().time_scale)):
        spec = AtlasSpec(c_values=(1.0,), tau_values=TAUS, beta_values=BETAS, rslip_v_values=(1.6,),
                         tau_rise=tr)
        out[name] = d / f'{name}.json'
        run_sweep(spec, out[name], workers=1)
    return out


def test_planner_with_tau_rise_from_either_atlas_and_cold(atlases: dict[str, Path]) -> None:
    robot = RobotParams()
    flat = Atlas.load(atlases['flat'])
    ramped = Atlas.load(atlases['ramped'])
    probe = plan_running(robot, 100.0, '1M', atlas=ramped, tau_rise=TAU_RISE_S)
    assert not probe.ok
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    speed = 0.5 * (lo + hi)
    plans = {'ramped atlas': plan_running(robot, speed, '1M', atlas=ramped, tau_rise=TAU_RISE_S),
             'continued from a tau_rise 0 atlas': plan_running(robot, speed, '1M', atlas=flat,
                                                               tau_rise=TAU_RISE_S),
             'cold': plan_running(robot, speed, '1M', taus=TAUS, betas=BETAS, tau_rise=TAU_RISE_S)}
    fps = {}
    for name, plan in plans.items():
        assert plan.ok, (name, plan.message)
        fp = plan.fixed_point
        assert fp is not None
        assert fp.params.tau_rise == pytest.approx(TAU_RISE_S / robot.time_scale, rel=1e-12), name
        assert plan.robot.tau_rise_s == pytest.approx(TAU_RISE_S, rel=1e-12), name
        assert abs(plan.average_speed_mps - speed) <= SPEED_RTOL * speed
        # A fixed point of the ramped model by the scipy reference integrator.
        ref = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=0, method='reference')
        assert abs(ref.next_v - fp.v) < 1e-7 and abs(ref.next_alpha - fp.alpha) < 1e-7
        fps[name] = fp
    a = fps['ramped atlas']
    for name in ('continued from a tau_rise 0 atlas', 'cold'):
        b = fps[name]
        assert abs(a.beta - b.beta) < 1e-6 and abs(a.v - b.v) < 1e-6
        assert abs(a.params.tau - b.params.tau) < 1e-6
    # Not the constant-torque plan.
    flat_plan = plan_running(robot, speed, '1M', atlas=flat)
    assert flat_plan.ok and flat_plan.fixed_point is not None
    assert abs(flat_plan.fixed_point.v - a.v) > 1e-4
    r = run('plan', '--speed', repr(speed), '--damper', '1M', '--atlas', str(atlases['flat']),
            '--tau-rise-s', repr(TAU_RISE_S), '--no-limits', '--json')  # as the calls above
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d['tau_rise_s'] == pytest.approx(TAU_RISE_S, rel=1e-12)
    assert d['robot']['tau_rise_s'] == d['tau_rise_s']
    assert d['v'] == pytest.approx(a.v, abs=1e-6)


def test_gait_effort_and_plan_messages_follow_the_ramp() -> None:
    from tdrslip_ros.nodes.plan_msgs import make_plan_messages, parse_plan

    robot = robot_with_model_tau(0.3)
    ramped_robot = RobotParams(**{**vars(robot), 'tau_rise_s': TAU_RISE_S})
    fp = stable_fixed_point(ramped_robot, 80.0)
    assert fp.params.tau_rise > 0.0
    plan, pred = plan_from_fixed_point(fp, robot, plan_id=1)
    assert plan.tau_rise_s == pytest.approx(TAU_RISE_S, rel=1e-12)
    s = np.linspace(0.0, plan.stance_s, 501)
    expect = plan.tau_per_leg * np.array([dyn.torque_ramp(float(x) / TAU_RISE_S) for x in s])
    np.testing.assert_allclose(plan.effort_at(s), expect, rtol=0, atol=1e-15)
    assert plan.effort_at(0.0) == 0.0 and plan.effort_at(plan.stance_s) == plan.tau_per_leg
    # The prediction's touchdown force has no torque term (only the damper's).
    assert pred.fx[0] == pytest.approx(
        dyn.ground_force(fp.beta, fp.params.phi0, simulate_stride(fp.params, fp.beta, fp.v, fp.alpha)
                         .stance.phi_dot[0], fp.params.l, fp.params.r, fp.params.phi0,  # type: ignore[union-attr]
                         fp.params.k, fp.params.c, 0.0)[0] * robot.mass * robot.g, rel=1e-9)
    # The gait's stance effort is the ramp from each touchdown.
    g = TripodGait(plan, start_s=0.4, ramp_s=0.5)
    td = 0.4 + 0.5 / 2 + 3 * plan.period_s  # touchdown of stride 4 (tripod A) after the ramp
    _, _, e = g.tripod(td + s, 0)
    np.testing.assert_allclose(e[1:-1], expect[1:-1], rtol=0, atol=1e-9)
    # Messages carry the profile and parse back to it; a constant effort is refused for it.
    extra = {'speed_mps': '1', 'average_speed_mps': '1', 'stability': 'asymptotically stable'}
    traj, summary, _ = make_plan_messages(plan, pred, extra)
    eff = np.array([p.effort[0] for p in traj.points])
    assert eff[0] == 0.0 and eff[-1] == pytest.approx(plan.tau_tripod, rel=1e-12)
    back = parse_plan(traj, summary)
    assert back.tau_rise_s == plan.tau_rise_s
    np.testing.assert_allclose(back.effort_at(back.t), plan.effort_at(plan.t), rtol=0, atol=1e-6)  # ns times
    from tdrslip_ros.nodes.plan_msgs import PlanMessageError, trajectory_crc32

    for p in traj.points:
        p.effort = [plan.tau_tripod]
    for kv in summary.values:  # a consistent pair, only the effort is wrong
        if kv.key == 'trajectory_crc32':
            kv.value = str(trajectory_crc32(traj))
    with pytest.raises(PlanMessageError, match='tau_rise_s'):
        parse_plan(traj, summary)


def test_robot_comparison_tool_runs_a_ramped_plan(atlases: dict[str, Path]) -> None:
    """compare_tau_rise: the same-branch plan is the tau_rise-0 fixed point continued (slower,
    same landing angle and torque), and the robot really runs it (one seed)."""
    from hexapod_sim_node.tools.compare_tau_rise import main, run_case

    flat = Atlas.load(atlases['flat'])
    probe = plan_running(RobotParams(), 100.0, '1M', atlas=flat)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    speed = round(0.5 * (lo + hi), 2)
    base = run_case(flat, speed, '1M', 0.0, 1, 'replanned')
    ramped = run_case(flat, speed, '1M', 0.02, 1, 'same branch')
    assert base['ok'] and ramped['ok'], (base.get('reason'), ramped.get('reason'))
    assert ramped['beta_deg'] == base['beta_deg'] and ramped['tau'] == base['tau']
    assert ramped['plan_speed_mps'] < base['plan_speed_mps'] == pytest.approx(speed, rel=1e-6)
    for row in (base, ramped):
        assert len(row['robot_speed_mps']) + len(row['faults']) == 1
        for v, f in zip(row['robot_speed_mps'], row['robot_flight'], strict=True):
            assert 0.3 * row['plan_speed_mps'] < v < 2.0 * row['plan_speed_mps'] and 0.0 <= f <= 1.0
    assert main(['--atlas', '/nonexistent.json']) == 2
