"""Anchor-aware planning (issue 11): robot limits over the gait's leg cycle, the recirculation
shape, the similar-ICs criterion, and refusals naming the binding limit from the CLI and over DDS."""

from __future__ import annotations

import itertools
import json
import math
import re
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from planner_process import planner_process
from service_calls import settle

from tdrslip_core.maps.atlas import Atlas, AtlasSpec
from tdrslip_core.planning.gait import TripodGait, _hermite, plan_from_fixed_point, recirculation
from tdrslip_core.planning.planner import (
    RobotLimits,
    ic_distance,
    plan_running,
    plan_similar_ics,
)
from tdrslip_ros.cli.plan import load_limits, load_robot
from tdrslip_ros.orchestration.sweep import run_sweep

REPO = Path(__file__).resolve().parents[2]
ROBOT_YAML = REPO / 'config' / 'robot.yaml'
BIN = Path(sys.executable).parent


@pytest.fixture(scope='module')
def atlas_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small atlas around the 500k (c~ 0.61) and 1M (c~ 1.0) dampings and R-SLIP."""
    spec = AtlasSpec(c_values=(0.6, 1.0), tau_values=(0.4, 0.6, 0.8),
                     beta_values=tuple(math.radians(b) for b in range(84, 90)),
                     rslip_v_values=(1.6, 1.7, 1.8))
    out = tmp_path_factory.mktemp('limits') / 'atlas.json'
    run_sweep(spec, out, workers=1)
    return out


@pytest.fixture(scope='module')
def atlas(atlas_file: Path) -> Atlas:
    return Atlas.load(atlas_file)


@pytest.fixture(scope='module')
def limits() -> RobotLimits:
    return load_limits(ROBOT_YAML, 1.0)


def test_recirculation_meets_its_ends_and_shape_2_is_the_cubic_hermite() -> None:
    s = np.linspace(0.0, 1.0, 4001)
    h, q0, v0, q1, v1 = 0.17, 1.3, 12.0, 1.3 + 5.6, 9.0
    qh, vh = _hermite(s, h, q0, v0, q1, v1)
    q, v, a = recirculation(s, h, q0, v0, q1, v1, 2.0)
    np.testing.assert_allclose(q, qh, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v, vh, rtol=0, atol=1e-9)
    peaks = []
    for p in (2.0, 3.0, 4.0, 8.0, 16.0):
        q, v, a = recirculation(s, h, q0, v0, q1, v1, p)
        assert (q[0], v[0]) == pytest.approx((q0, v0), abs=1e-12)
        assert (q[-1], v[-1]) == pytest.approx((q1, v1), abs=1e-9)
        # Rate and acceleration are the derivatives of the position (independent finite differences).
        np.testing.assert_allclose(np.gradient(q, s * h)[1:-1], v[1:-1], atol=2e-3 * np.max(v))
        np.testing.assert_allclose(np.gradient(v, s * h)[2:-2], a[2:-2], atol=2e-2 * np.max(np.abs(a)))
        peaks.append(float(np.max(v)))
    assert all(b < a for a, b in itertools.pairwise(peaks))  # flatter: lower peak
    assert peaks[-1] > (q1 - q0) / h  # never below the mean rate


def test_feasibility_matches_the_commanded_trajectory(atlas: Atlas, limits: RobotLimits) -> None:
    """The planner's hip speed and torque demand against an independent computation: finite
    differences of TripodGait.command positions over one steady leg cycle."""
    robot = load_robot(ROBOT_YAML)
    plan = plan_running(robot, 2.0, '1M', atlas=atlas, limits=limits)
    assert plan.ok and plan.limits is not None and plan.limits.feasible, plan.message
    assert plan.fixed_point is not None
    model_plan, pred = plan_from_fixed_point(plan.fixed_point, plan.robot, plan_id=1,
                                             recirculation_shape=plan.recirculation_shape)
    gait = TripodGait(model_plan, start_s=0.0, ramp_s=0.5)
    # One leg cycle of tripod A in steady running, from one of its touchdowns.
    start = gait.ramp_end_s + 4.0 * model_plan.period_s
    probe = np.arange(start, start + 3.0 * model_plan.period_s, 1e-5)
    down = gait.in_stance(probe, 0)
    t0 = float(probe[np.flatnonzero(down[1:] & ~down[:-1])[0] + 1])
    dt = 2e-6
    t = np.arange(t0, t0 + 2.0 * model_plan.period_s, dt)
    q = gait.command(t).q[:, 0]
    qdot = np.diff(q) / dt
    qddot = np.diff(q, 2) / dt**2
    speed = plan.limits.check('hip_speed')
    assert float(np.max(np.abs(qdot))) == pytest.approx(speed.demand, rel=2e-3)
    assert speed.available == 40.0 and speed.margin == pytest.approx(40.0 - speed.demand)
    # Torque: feedforward in stance plus leg inertia x acceleration, on the torque-speed line.
    effort = gait.command(t[1:-1]).effort[:, 0]
    w = 0.5 * (qdot[1:] + qdot[:-1])
    # The body's acceleration on the recirculating leg: tripod B's stance force, from B's touchdown
    # one period after A's, on the leg's mass at its centre of mass rotated by q about +y.
    tb = t[1:-1] - t0 - model_plan.period_s
    b_down = gait.in_stance(t[1:-1], 1) & ~gait.in_stance(t[1:-1], 0)
    fx = np.where(b_down, np.interp(tb, pred.t, pred.fx), 0.0)
    fz = np.where(b_down, np.interp(tb, pred.t, pred.fz), 0.0)
    qm = q[1:-1]
    x0, z0 = limits.leg_com
    com_x, com_z = x0 * np.cos(qm) + z0 * np.sin(qm), z0 * np.cos(qm) - x0 * np.sin(qm)
    load = limits.leg_mass / robot.mass * (com_z * fx - com_x * fz)
    assert np.max(np.abs(load)) > 0.1  # N m: comparable with the margins

    def stall_needed(tau: np.ndarray) -> float:
        driving = tau * w > 0
        return float(np.max(np.where(driving, np.abs(tau) / (1.0 - np.abs(w) / limits.hip_speed),
                                     np.abs(tau))))

    tau = effort + limits.leg_inertia * qddot
    torque = plan.limits.check('hip_torque')
    assert stall_needed(tau) == pytest.approx(torque.demand, rel=0.03)
    assert torque.margin > 0.0 and torque.hard
    loaded = plan.limits.check('hip_torque_loaded')
    assert stall_needed(tau + load) == pytest.approx(loaded.demand, rel=0.03)
    assert not loaded.hard and loaded.demand != pytest.approx(torque.demand, rel=0.03)
    # The chosen shape lowers the peak below the cubic Hermite's.
    assert plan.recirculation_shape > 2.0
    assert plan.limits.peak_recirculation_speed < plan.limits.peak_recirculation_speed_hermite


def test_limit_breaking_request_is_refused_naming_the_limit(atlas: Atlas, limits: RobotLimits) -> None:
    robot = load_robot(ROBOT_YAML)
    slow = RobotLimits(hip_speed=20.0, hip_torque=limits.hip_torque, leg_inertia=limits.leg_inertia,
                       friction=limits.friction)
    free = plan_running(robot, 2.0, '1M', atlas=atlas)
    assert free.ok
    plan = plan_running(robot, 2.0, '1M', atlas=atlas, limits=slow)
    assert not plan.ok and plan.reason == 'exceeds_robot_limits'
    m = re.fullmatch(r'every stable fixed point at 2 m/s with damper 1M needs >= ([0-9.]+) rad/s of '
                     r'hip speed \(limit 20 rad/s\)', plan.message)
    assert m, plan.message
    assert plan.limits is not None and plan.limits.binding.name == 'hip_speed'
    assert 20.0 < float(m.group(1)) <= plan.limits.check('hip_speed').demand * (1 + 1e-3)
    # The template-only plan would have needed more than the limit too.
    unlimited = plan_running(robot, 2.0, '1M', atlas=atlas, limits=limits)
    assert unlimited.limits is not None
    assert unlimited.limits.check('hip_speed').demand > 20.0


def test_similar_ics_picks_the_closest_touchdown_states(atlas: Atlas, limits: RobotLimits) -> None:
    robot = load_robot(ROBOT_YAML)
    speed = 2.0
    similar = plan_similar_ics(robot, speed, ('500k', '1M'), atlas=atlas, limits=limits)
    robust = {d: plan_running(robot, speed, d, atlas=atlas, limits=limits) for d in ('500k', '1M')}
    assert all(p.ok for p in [*similar.values(), *robust.values()])
    for p in similar.values():
        assert p.criterion == 'similar_ics' and p.limits is not None and p.limits.feasible
        assert p.average_speed_mps == pytest.approx(speed, rel=1e-6)
    fs, fr = ([p[d].fixed_point for d in ('500k', '1M')] for p in (similar, robust))
    assert ic_distance(fs[0], fs[1]) <= ic_distance(fr[0], fr[1])  # type: ignore[arg-type]
    # The member for one damper through plan_running is the same point.
    one = plan_running(robot, speed, '1M', atlas=atlas, limits=limits, criterion='similar_ics')
    assert one.fixed_point is not None and similar['1M'].fixed_point is not None
    assert one.fixed_point.beta == similar['1M'].fixed_point.beta
    with pytest.raises(ValueError, match='criterion'):
        plan_running(robot, speed, '1M', atlas=atlas, criterion='closest')


def _slow_robot_yaml(tmp_path: Path) -> Path:
    doc = yaml.safe_load(ROBOT_YAML.read_text())
    doc['/**']['ros__parameters']['robot']['hip_speed_limit'] = 20.0
    path = tmp_path / 'robot_slow.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def test_cli_plan_limits_block_and_refusal(tmp_path: Path, atlas_file: Path) -> None:
    ok = subprocess.run([str(BIN / 'tdrslip'), 'plan', '--speed', '2.0', '--damper', '1M', '--atlas',
                         str(atlas_file), '--robot', str(ROBOT_YAML), '--json'],
                        capture_output=True, text=True, timeout=300)
    assert ok.returncode == 0, ok.stderr
    d = json.loads(ok.stdout)
    for name in ('hip_speed', 'hip_torque', 'hip_torque_loaded', 'friction'):
        block = d['limits'][name]
        assert block['margin'] == pytest.approx(block['available'] - block['demand'])
    assert d['limits']['hip_speed']['available'] == 40.0 and d['limits']['feasible'] is True
    assert d['limits']['friction']['demand'] == pytest.approx(d['peak_friction'])
    bad = subprocess.run([str(BIN / 'tdrslip'), 'plan', '--speed', '2.0', '--damper', '1M', '--atlas',
                          str(atlas_file), '--robot', str(_slow_robot_yaml(tmp_path))],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 1, bad.stderr
    assert 'exceeds_robot_limits' in bad.stdout and 'rad/s of hip speed (limit 20 rad/s)' in bad.stdout
    err = subprocess.run([str(BIN / 'tdrslip'), 'plan', '--speed', '2.0', '--ground-friction', '-1'],
                         capture_output=True, text=True, timeout=300)
    assert err.returncode == 2 and '--ground-friction' in err.stderr


# ---------------------------------------------------------------- over DDS


@pytest.fixture
def slow_planner(tmp_path: Path, atlas_file: Path, ros_domain: int) -> Iterator[subprocess.Popen[bytes]]:
    """A real planner_node whose hips are slow (32 rad/s): it starts at 1M, 1.4 m/s, and must refuse
    faster requests."""
    params = tmp_path / 'planner.yaml'
    params.write_text(yaml.safe_dump({'planner': {'ros__parameters': {
        'speed': 1.4, 'damper': '1M', 'atlas': str(atlas_file), 'robot': {'hip_speed_limit': 32.0}}}}))
    with planner_process(params, tmp_path / 'planner.log') as proc:
        yield proc


@pytest.mark.ros
@pytest.mark.slow
def test_refusal_over_dds_names_the_binding_limit(rclpy_context: Any,
                                                  slow_planner: subprocess.Popen[bytes]) -> None:
    from diagnostic_msgs.msg import DiagnosticStatus
    from rcl_interfaces.srv import SetParameters
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.parameter import Parameter

    from tdrslip_ros.graph import LATCHED_QOS, SUMMARY_TOPIC
    from tdrslip_ros.nodes.plan_msgs import parse_limits, summary_values

    node = Node('limits_test_client', context=rclpy_context)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)
    try:
        got: list[Any] = []
        node.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, got.append, LATCHED_QOS)
        client = node.create_client(SetParameters, '/planner/set_parameters')
        deadline = time.monotonic() + 120.0
        while not (got and client.service_is_ready()):
            assert slow_planner.poll() is None, f'planner_node exited with {slow_planner.returncode}'
            assert time.monotonic() < deadline, 'no plan summary / parameter service from planner_node'
            executor.spin_once(timeout_sec=0.1)
        settle(executor)
        values = summary_values(got[-1])
        lim = parse_limits(values)
        assert set(lim) == {'hip_speed', 'hip_torque', 'hip_torque_loaded', 'friction'}
        assert lim['hip_speed']['available'] == 32.0
        assert 0.0 <= float(lim['hip_speed']['margin']) == pytest.approx(
            32.0 - float(lim['hip_speed']['demand']))
        assert values['limits_feasible'] == 'true' and float(values['recirculation_shape']) >= 2.0

        future = client.call_async(SetParameters.Request(
            parameters=[Parameter('speed', value=2.4).to_parameter_msg()]))
        while not future.done():
            assert time.monotonic() < deadline + 120.0, 'no answer from planner_node'
            executor.spin_once(timeout_sec=0.05)
        result = future.result().results[0]
        assert not result.successful
        assert re.search(r'every stable fixed point at 2\.4 m/s with damper 1M needs >= [0-9.]+ rad/s of '
                         r'hip speed \(limit 32 rad/s\)', result.reason), result.reason
        assert 'stays in use' in result.reason
    finally:
        executor.shutdown()
        node.destroy_node()


def test_analysis_states_the_planned_ics_side_by_side() -> None:
    from tdrslip_ros.reporting.experiment_report import ics_table, planned_ics

    summary = {}
    for name, beta in (('tdr_1m_2p0mps', 87.5), ('rslip_2p0mps', 86.25)):
        values = {'beta_deg': repr(beta), 'alpha_star_deg': '12.5', 'v_star_mps': '2.1', 'v_star': '1.75',
                  'tau': '0.6', 'period_s': '0.125', 'flight_fraction': '0.5', 'criterion': 'similar_ics',
                  'peak_recirculation_speed_radps': '33.0', 'limits': 'hip_speed friction',
                  'limit_hip_speed_margin': '7.0', 'limit_friction_margin': 'x'}
        summary[name] = {'planned_ics': planned_ics(values)}
    assert summary['rslip_2p0mps']['planned_ics']['beta_deg'] == 86.25
    assert summary['rslip_2p0mps']['planned_ics']['margins'] == {'hip_speed': 7.0}
    lines = ics_table(summary)
    row = next(line for line in lines if line.startswith('| rslip_2p0mps'))
    assert row.split(' | ')[1:4] == ['similar_ics', '86.25', '12.5'] and '125' in row and '| 7 |' in row
    assert ics_table({'old': {}})[-1].startswith('| old | - |')  # a summary without plan values


def test_plan_messages_carry_the_recirculation_shape_and_limits(atlas: Atlas, limits: RobotLimits) -> None:
    from tdrslip_ros.nodes.plan_msgs import (
        limits_values,
        make_plan_messages,
        parse_limits,
        parse_plan,
        summary_values,
    )

    robot = load_robot(ROBOT_YAML)
    plan = plan_running(robot, 2.0, '1M', atlas=atlas, limits=limits)
    assert plan.ok and plan.fixed_point is not None and plan.limits is not None
    model_plan, pred = plan_from_fixed_point(plan.fixed_point, plan.robot, plan_id=3,
                                             recirculation_shape=plan.recirculation_shape)
    extra = {'speed_mps': '2.0', 'average_speed_mps': '2.0', 'stability': 'x', **limits_values(plan.limits)}
    traj, summary, _ = make_plan_messages(model_plan, pred, extra)
    assert parse_plan(traj, summary).recirculation_shape == plan.recirculation_shape
    got = parse_limits(summary_values(summary))
    assert got['hip_torque']['demand'] == plan.limits.check('hip_torque').demand
    assert got['friction']['hard'] is False and got['hip_speed']['hard'] is True


def test_leg_mass_properties_are_those_pybullet_simulates(tmp_path: Path, limits: RobotLimits) -> None:
    """The planner's leg inertia, centre of mass and rotation convention against pybullet's own
    mass matrix and gravity torques of the generated URDF (fixed base)."""
    import pybullet as pb

    from hexapod_sim_node.robot_model import load_robot_config, write_robot_files

    cfg = load_robot_config(ROBOT_YAML)
    c = pb.connect(pb.DIRECT)
    try:
        rid = pb.loadURDF(str(write_robot_files(cfg, tmp_path)), useFixedBase=True, physicsClientId=c,
                          flags=pb.URDF_USE_INERTIA_FROM_FILE)
        n = pb.getNumJoints(rid, physicsClientId=c)
        hip = [pb.getJointInfo(rid, i, physicsClientId=c)[1].decode() for i in range(n)].index('L1_hip')
        mass_matrix = pb.calculateMassMatrix(rid, [0.0] * n, physicsClientId=c)
        assert mass_matrix[hip][hip] == pytest.approx(limits.leg_inertia, rel=1e-9)
        # Gravity as a body acceleration of -g: the load formula with F = M g up.
        pb.setGravity(0.0, 0.0, -9.81, physicsClientId=c)
        x0, z0 = limits.leg_com
        for q in (0.0, 0.7, math.pi / 2, 2.5):
            pos = [0.0] * n
            pos[hip] = q
            tau = pb.calculateInverseDynamics(rid, pos, [0.0] * n, [0.0] * n, physicsClientId=c)[hip]
            r_x = x0 * math.cos(q) + z0 * math.sin(q)
            assert tau == pytest.approx(-limits.leg_mass * 9.81 * r_x, rel=1e-6, abs=1e-9)
    finally:
        pb.disconnect(c)


def test_anchor_similar_ics_matches_only_anchor_good_points(atlas: Atlas, limits: RobotLimits) -> None:
    """criterion anchor_similar_ics with config/anchor.yaml: each setting's plan is anchor-good
    (goal ratio <= 1, recomputed from the plan's own times) when the plain anchor criterion finds
    one, and the pair's touchdown states are no farther apart than the anchor criterion's pair."""
    import yaml

    from tdrslip_core.planning.anchor import AnchorSet
    from tdrslip_core.planning.anchor_selection import anchor_score

    aset = AnchorSet.from_dict(yaml.safe_load((REPO / 'config' / 'anchor.yaml').read_text()))
    robot = load_robot(ROBOT_YAML)
    speed = 2.0
    both = plan_similar_ics(robot, speed, ('500k', '1M'), atlas=atlas, limits=limits, anchor=aset)
    best = {d: plan_running(robot, speed, d, atlas=atlas, limits=limits, criterion='anchor', anchor=aset)
            for d in ('500k', '1M')}
    assert all(p.ok for p in [*both.values(), *best.values()])
    for d, p in both.items():
        assert p.criterion == 'anchor_similar_ics' and p.anchor is not None
        model = aset.for_setting(d)
        assert p.fixed_point is not None
        fp = p.fixed_point
        ratio = anchor_score(model, p.stance_s, p.flight_s, p.average_speed_mps, speed,
                             beta_deg=math.degrees(fp.beta), tau=fp.params.tau).goal_ratio
        assert ratio == pytest.approx(p.anchor.goal_ratio, rel=1e-9)
        assert best[d].anchor is not None
        assert ratio <= 1.0 or ratio == pytest.approx(best[d].anchor.goal_ratio, rel=1e-9)
    if all(p.anchor is not None and p.anchor.goal_ratio <= 1.0 for p in best.values()):
        fb, fa = ([p[d].fixed_point for d in ('500k', '1M')] for p in (both, best))
        assert ic_distance(fb[0], fb[1]) <= ic_distance(fa[0], fa[1]) + 1e-12  # type: ignore[arg-type]
