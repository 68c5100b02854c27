"""Analysis from bags: segmentation on synthetic force traces, statistics, the model overlay, bad
input, and one short real run (simulator + recorder subprocesses) from simulation to summary.json."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from tdrslip_core.experiments import strides as an
from tdrslip_ros.io.bag_reader import BagReadError, read_run
from tdrslip_ros.io.bags import BagWriter, ScanResult, TopicSpec, find_storage, parse_qos, scan
from tdrslip_ros.reporting.experiment_report import write_report

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent


# --- synthetic force traces ------------------------------------------------------------------------

def half_sine_trace(tds, stance, peak, t_end, rate=1000.0, noise=0.0, seed=0):
    t = np.arange(0.0, t_end, 1.0 / rate)
    fz = np.zeros_like(t)
    for td in tds:
        sel = (t >= td) & (t <= td + stance)
        fz[sel] = peak * np.sin(math.pi * (t[sel] - td) / stance)
    if noise:
        fz += np.random.default_rng(seed).normal(0.0, noise, t.size)
    return t, fz


def expected_crossings(tds, stance, peak, level):
    d = stance / math.pi * math.asin(level / peak)
    return np.asarray(tds) + d, np.asarray(tds) + stance - d


@pytest.mark.parametrize('noise', [0.0, 0.5])
def test_segmentation_recovers_known_strides(noise):
    period, stance, peak = 0.1, 0.062, 75.0
    tds = 0.0503 + period * np.arange(20) + np.random.default_rng(1).uniform(-0.004, 0.004, 20)
    t, fz = half_sine_trace(tds, stance, peak, 2.1, noise=noise)
    on, off = 0.2 * 28.4, 0.05 * 28.4
    # Hysteresis: a flight blip between off and on is no contact, a stance dip to between them no liftoff.
    blip = (t > tds[5] + 0.075) & (t < tds[5] + 0.08)
    fz[blip] = 0.5 * (on + off)
    dip = (t > tds[9] + 0.02) & (t < tds[9] + 0.025)
    fz[dip] = 0.5 * (on + off)
    c = an.segment_contacts(t, fz, on=on, off=off)
    td_exp, lo_exp = expected_crossings(tds, stance, peak, off)
    assert c.touchdown.size == tds.size
    # Exact to within one sample (1 ms): the force jumps from 0 between samples; noise adds ~0.2 ms.
    tol = 1e-3
    np.testing.assert_allclose(c.touchdown, td_exp, atol=tol, rtol=0)
    np.testing.assert_allclose(c.liftoff, lo_exp, atol=tol, rtol=0)
    st = an.strides_from_contacts(c)
    assert len(st) == tds.size - 1
    np.testing.assert_allclose(st.period, np.diff(td_exp), atol=2 * tol, rtol=0)
    ff = (td_exp[1:] - lo_exp[:-1]) / np.diff(td_exp)
    np.testing.assert_allclose(st.flight_fraction, ff, atol=2 * tol / period, rtol=0)


def test_segmentation_without_hysteresis_would_split_and_drops_cut_contacts():
    t, fz = half_sine_trace([0.1, 0.3], 0.06, 50.0, 0.34)  # the second contact runs past the end
    fz[(t > 0.12) & (t < 0.125)] = 2.0  # a dip below 'off' splits the first stance into two
    c = an.segment_contacts(t, fz, on=10.0, off=3.0)
    assert c.touchdown.size == 2 and c.touchdown[1] < 0.125 < c.liftoff[1] < 0.17
    c2 = an.segment_contacts(t, fz, on=10.0, off=1.0)  # below the dip: one contact, the cut one dropped
    assert c2.touchdown.size == 1
    with pytest.raises(ValueError, match='off'):
        an.segment_contacts(t, fz, on=1.0, off=2.0)


def test_bounces_merge_and_grazes_drop():
    tds = [0.1, 0.3, 0.5]
    t, fz = half_sine_trace(tds, 0.06, 50.0, 0.7)
    fz[(t > 0.305) & (t < 0.309)] = 0.0  # the rim bounces 4 ms after touchdown
    fz[(t > 0.2) & (t < 0.205)] = 30.0  # a 5 ms graze in flight, above 'on'
    raw = an.segment_contacts(t, fz, on=10.0, off=3.0)
    assert raw.touchdown.size == 5
    c = an.segment_contacts(t, fz, on=10.0, off=3.0, min_gap_s=0.01, min_contact_s=0.01)
    td_exp, lo_exp = expected_crossings(tds, 0.06, 50.0, 3.0)
    np.testing.assert_allclose(c.touchdown, td_exp, atol=1e-3)
    np.testing.assert_allclose(c.liftoff, lo_exp, atol=1e-3)


def test_contacts_on_plates_checks_every_touching_rim():
    t = np.linspace(0.0, 1.0, 501)
    st = an.Strides(np.array([0.1, 0.5]), np.array([0.2, 0.6]), np.array([0.3, 0.7]))
    zero = np.zeros_like(t)
    inside = an.RimKinematics(cx=np.full_like(t, 2.2), cy=zero, cz=zero, slip=zero,
                              contact=np.ones_like(t, dtype=bool))
    # A second rim touches the runway before the plates (x = 1.6) only during the second stride.
    contact = (t > 0.55) & (t < 0.6)
    outside = an.RimKinematics(cx=np.full_like(t, 1.6), cy=zero, cz=zero, slip=zero, contact=contact)
    mask = an.contacts_on_plates(st, t, [inside, outside], x_min=1.7, x_max=2.91)
    assert mask.tolist() == [True, False]
    # Beside the plates: x inside, y outside during the first stride.
    aside = an.RimKinematics(cx=np.full_like(t, 2.2), cy=np.where(t < 0.3, 0.3, 0.0), cz=zero, slip=zero,
                             contact=np.ones_like(t, dtype=bool))
    mask = an.contacts_on_plates(st, t, [aside], x_min=1.7, x_max=2.91, y_min=-0.25, y_max=0.25)
    assert mask.tolist() == [False, True]


def test_rim_kinematics_rolling_has_no_slip_sliding_has():
    t = np.linspace(0.0, 1.0, 501)
    n = t.size
    r, v = 0.07, 1.2
    pos = np.stack([v * t, np.zeros(n), np.full(n, r)], axis=1)  # a wheel centred on its hip
    eye = np.repeat(np.eye(3)[None], n, axis=0)
    zero = np.zeros(n)
    wheel = an.LegGeometry(hip_x=0.0, hip_z=0.0, knee_x=0.0, knee_z=0.0, rim_cx=0.0, rim_cz=0.0, r=r)
    still = np.zeros((n, 3))
    rolling = an.rim_kinematics(t, pos, eye, still, v / r * t, zero, np.full(n, v / r), zero, wheel)
    assert rolling.contact.all()
    np.testing.assert_allclose(rolling.slip, 0.0, atol=1e-9)
    sliding = an.rim_kinematics(t, pos, eye, np.zeros((n, 3)), zero, zero, zero, zero, wheel)
    np.testing.assert_allclose(sliding.slip, v, atol=1e-9)
    # Rolled 90 deg about x (the rim's axis vertical): its lowest point is its centre's height.
    flat = np.repeat(np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])[None], n, axis=0)
    lying = an.rim_kinematics(t, pos, flat, np.zeros((n, 3)), zero, zero, zero, zero, wheel)
    assert not lying.contact.any()
    # The robot's own leg: a body at rest, hip 0.2 m ahead, beam down, knee at rest: the rim centre
    # lies leg_l + r cos(phi0) below the hip and r sin(phi0) ahead of it.
    leg = an.LegGeometry(hip_x=0.2, hip_z=0.0, knee_x=0.0, knee_z=-0.111, rim_cx=0.07 * math.sin(math.pi / 3),
                         rim_cz=0.07 * math.cos(math.pi / 3), r=0.07, hip_y=0.125)
    k = an.rim_kinematics(t, np.zeros((n, 3)), eye, np.zeros((n, 3)), zero, zero, zero, zero, leg)
    np.testing.assert_allclose(k.cx, 0.2 + 0.07 * math.sin(math.pi / 3))
    np.testing.assert_allclose(k.cz, -0.111 + 0.07 * math.cos(math.pi / 3))
    np.testing.assert_allclose(k.cy, 0.125)


def test_mean_std_arithmetic():
    a = np.array([[1.0, 2.0, 3.0], [3.0, 2.0, 1.0], [2.0, 5.0, 2.0], [2.0, 3.0, 6.0]])
    ms = an.mean_std(a)
    np.testing.assert_allclose(ms.mean, [2.0, 3.0, 3.0])
    np.testing.assert_allclose(ms.std, [math.sqrt(0.5), math.sqrt(1.5), math.sqrt(3.5)])
    assert ms.n == 4
    empty = an.mean_std(np.empty((0, 3)))
    assert empty.n == 0 and np.all(np.isnan(empty.mean))
    assert an.rmse(np.array([1.0, 2.0]), np.array([2.0, 4.0])) == pytest.approx(math.sqrt(2.5))
    np.testing.assert_allclose(an.amplitude(np.array([[1.0, -3.0, 2.0]])), [2.5])
    # Whole-stride means: a constant and a ramp.
    t = np.linspace(0.0, 1.0, 1001)
    st = an.Strides(np.array([0.1, 0.5]), np.array([0.2, 0.6]), np.array([0.3, 0.9]))
    np.testing.assert_allclose(an.stride_mean(t, 2.0 * t, st), [0.4, 1.4], rtol=1e-9)
    np.testing.assert_allclose(an.stride_speed(t, 3.0 * t, st), [3.0, 3.0], rtol=1e-9)


def test_model_overlay_aligned_at_touchdown_and_scaled_by_period():
    period = 0.12
    tm = np.linspace(0.0, period, 157)
    shapes = [lambda s: 1.5 + 0.1 * np.cos(2 * np.pi * s), lambda s: 0.3 * np.sin(2 * np.pi * s),
              lambda s: 5 * np.sin(np.pi * np.clip(s / 0.6, 0, 1)) * (s < 0.6),
              lambda s: 60 * np.sin(np.pi * np.clip(s / 0.6, 0, 1)) * (s < 0.6)]
    pred = np.stack([tm] + [f(tm / period) for f in shapes])
    s = an.grid(101)
    model = an.model_on_grid(pred, s)
    for row, f in zip(model, shapes, strict=True):
        np.testing.assert_allclose(row, f(s), atol=2e-2 * np.max(np.abs(f(s))))
    # A sim stride 1.3 x longer, starting at t = 2.037 s: normalising it gives the same shape.
    t = np.arange(0.0, 4.0, 0.004)
    td = 2.037 + np.array([0.0, 1.3 * period])
    st = an.Strides(td[:1], td[:1] + 0.6 * 1.3 * period, td[1:])
    vz = np.where((t >= td[0]) & (t <= td[1]), shapes[1]((t - td[0]) / (1.3 * period)), 0.0)
    norm = an.normalise(t, vz, st, s)
    np.testing.assert_allclose(norm[0], model[1], atol=0.02)
    # The period from the summary wins over the last sample time.
    twice = an.model_on_grid(pred, s, period_s=2 * period)
    np.testing.assert_allclose(twice[1][:51], model[1][::2], atol=1e-2)


def test_strides_on_plates_uses_the_reach():
    t = np.linspace(0.0, 3.0, 751)
    x = 1.0 * t  # 1 m/s from x = 0
    st = an.Strides(np.array([1.0, 2.0, 2.45]), np.array([1.1, 2.1, 2.55]), np.array([1.2, 2.2, 2.65]))
    mask = an.strides_on_plates(st, t, x, x_min=1.7, x_max=2.91, reach=0.3)
    assert mask.tolist() == [False, True, False]


# --- bags ------------------------------------------------------------------------------------------

def _copy_bag(src: Path, dst: Path, drop: tuple[str, ...] = ()) -> None:
    """Rewrite a bag with the real writer, leaving out some topics."""
    storage = find_storage(src)
    result = ScanResult()
    ids: dict[int, int] = {}
    with BagWriter(dst) as writer:
        for m in scan(storage, result):
            ch = result.channels[m.channel_id]
            if ch.topic in drop:
                continue
            if m.channel_id not in ids:
                schema = result.schemas[ch.schema_id]
                ids[m.channel_id] = writer.add_topic(TopicSpec(
                    ch.topic, schema.name, schema.data.decode(), ch.metadata.get('topic_type_hash', ''),
                    parse_qos(ch.metadata.get('offered_qos_profiles'))))
            writer.write(ids[m.channel_id], m.log_time, m.data, m.publish_time)


def _record_real_run(out: Path, domain: int, duration: float = 4.0) -> Path:
    """Simulator + recorder subprocesses; this process publishes the plan (latched) and open-loop hip
    commands (the tripod gait of hexapod_sim_node.tools.open_loop: it moves the robot over the plates)."""
    import rclpy
    from builtin_interfaces.msg import Duration
    from diagnostic_msgs.msg import DiagnosticStatus
    from rclpy.context import Context
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64MultiArray
    from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

    from hexapod_sim_node.tools.open_loop import tripod_trajectory
    from tdrslip_core.maps.return_map import ASYMPTOTICALLY_STABLE, find_fixed_points
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.gait import plan_from_fixed_point
    from tdrslip_ros.graph import COMMAND_QOS, COMMAND_TOPIC, HIP_JOINTS, LATCHED_QOS
    from tdrslip_ros.nodes.plan_msgs import make_plan_messages

    base = RobotParams(c_t=0.1674)
    robot = RobotParams(c_t=0.1674, tau=0.3 * base.mass * base.g * base.l0 / 3)
    fp = next(f for f in find_fixed_points(robot.to_model(), [math.radians(80.0)])
              if f.stability == ASYMPTOTICALLY_STABLE)
    plan, pred = plan_from_fixed_point(fp, robot, plan_id=1)
    v = fp.average_speed * robot.speed_scale
    msgs = make_plan_messages(plan, pred, {'speed_mps': repr(v), 'average_speed_mps': repr(v),
                                           'stability': fp.stability})
    tt = np.arange(0.0, duration + 0.5, 0.005)
    qq, q0 = tripod_trajectory(tt, period=0.4, ramp=0.5, start=0.2)
    doc = yaml.safe_load((REPO / 'config' / 'sim.yaml').read_text())
    doc['hexapod_sim']['ros__parameters'].update(duration_s=duration, initial_x=1.2,
                                                 wait_for_first_command_s=60.0,
                                                 initial_hip_positions=[float(x) for x in q0],
                                                 # the open-loop gait drifts sideways: plates as wide as
                                                 # the runway (the analysis reads them via run.json)
                                                 plate_width=[0.9, 0.9])
    sim_params = out / 'sim.yaml'
    sim_params.write_text(yaml.safe_dump(doc))
    bag = out / 'run_1' / 'bag'
    bag.parent.mkdir(parents=True)
    context = Context()
    rclpy.init(context=context, domain_id=domain)
    node = rclpy.create_node('analysis_test_plan', context=context)
    procs: list[subprocess.Popen[bytes]] = []
    try:
        pubs = [node.create_publisher(t, n, LATCHED_QOS) for t, n in
                ((JointTrajectory, '/plan/trajectory'), (DiagnosticStatus, '/plan/summary'),
                 (Float64MultiArray, '/plan/prediction'))]
        for p, m in zip(pubs, msgs, strict=True):
            p.publish(m)
        hips = node.create_publisher(JointTrajectory, COMMAND_TOPIC, COMMAND_QOS)
        log = (out / 'nodes.log').open('wb')
        rec = subprocess.Popen([str(BIN / 'recorder_node'), '--ros-args', '-p', f'output:={bag}', '-p',
                                'use_sim_time:=true', '-p', 'discovery_period_s:=0.2'],
                               stdout=log, stderr=log)
        procs.append(rec)
        deadline = time.monotonic() + 60.0
        while pubs[1].get_subscription_count() == 0:  # the recorder has found the latched plan
            assert time.monotonic() < deadline and rec.poll() is None, 'the recorder never subscribed'
            time.sleep(0.05)
        sim = subprocess.Popen([str(BIN / 'hexapod_sim_node'), '--ros-args', '--params-file',
                                str(REPO / 'config' / 'robot.yaml'), '--params-file', str(sim_params)],
                               stdout=log, stderr=log)
        procs.append(sim)
        while hips.get_subscription_count() == 0:
            assert time.monotonic() < deadline and sim.poll() is None, 'the simulator never subscribed'
            time.sleep(0.05)
        # The run must not start before the recorder subscribed to the simulator's topics (it
        # subscribes once it sees their publishers; DDS discovery took ~4 s once on a busy machine).
        sensors = ('/joint_states', '/odom', '/force_plate_1/wrench', '/force_plate_2/wrench')
        while not all(node.count_subscribers(topic) for topic in sensors):
            assert time.monotonic() < deadline + 60.0 and rec.poll() is None, 'the recorder never subscribed'
            time.sleep(0.05)
        cmd = JointTrajectory(joint_names=list(HIP_JOINTS))
        for ti, qi in zip(tt, qq, strict=True):
            ns = round(ti * 1e9)
            stamp = Duration(sec=ns // 10**9, nanosec=ns % 10**9)
            cmd.points.append(JointTrajectoryPoint(positions=[float(x) for x in qi], time_from_start=stamp))
        from rclpy.executors import SingleThreadedExecutor

        clock: list[int] = []
        node.create_subscription(Clock, '/clock',
                                 lambda m: clock.append(m.clock.sec * 10**9 + m.clock.nanosec), 10)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        # The simulator holds t = 0 until the window arrives; a first publication right after
        # discovery is sometimes lost, so the (identical) window goes out again until time moves.
        while not any(clock) and sim.poll() is None:
            assert time.monotonic() < deadline + 60.0, 'the simulator never started running'
            hips.publish(cmd)
            end = time.monotonic() + 0.5
            while time.monotonic() < end and not any(clock):
                executor.spin_once(timeout_sec=0.05)
        executor.remove_node(node)
        sim.wait(timeout=180)
        time.sleep(1.0)
        rec.send_signal(signal.SIGINT)
        assert rec.wait(timeout=30) == 0
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    (out / 'run_1' / 'run.json').write_text(json.dumps({'status': 'ok', 'config': str(sim_params)}))
    return bag


@pytest.fixture(scope='module')
def real_run(tmp_path_factory, ros_domain):
    out = tmp_path_factory.mktemp('analysis') / 'openloop_1mps'
    out.mkdir()
    bag = _record_real_run(out, ros_domain)
    return out, bag


@pytest.mark.ros
@pytest.mark.slow
def test_real_run_from_simulation_to_summary(real_run, tmp_path):
    exp, bag = real_run
    run = read_run(bag)
    assert run.robot is not None and run.robot.mass_kg == pytest.approx(2.9, rel=1e-6)
    assert run.robot.rim_radius_m == pytest.approx(0.070, rel=1e-3)
    assert run.plate_names == ('force_plate_1', 'force_plate_2')
    # Rates from the stamps (sim time): odometry 250 Hz, plates 1 kHz, joints 500 Hz.
    assert np.median(np.diff(run.odom_t)) == pytest.approx(0.004, rel=1e-6)
    assert np.median(np.diff(run.plate_t)) == pytest.approx(0.001, rel=1e-6)
    assert np.median(np.diff(run.joint_t)) == pytest.approx(0.002, rel=1e-6)
    # World-frame velocity integrates to the odometry's displacement.
    x_int = run.position[0, 0] + np.concatenate([[0], np.cumsum(np.diff(run.odom_t) * 0.5 * (
        run.velocity[1:, 0] + run.velocity[:-1, 0]))])
    assert np.max(np.abs(x_int - run.position[:, 0])) < 0.02
    assert run.position[-1, 0] > 2.45, 'the robot did not reach the middle of the plates'
    summary, _, rows = write_report([exp], tmp_path / 'out')
    doc = json.loads((tmp_path / 'out' / 'summary.json').read_text())
    entry = doc['experiments']['openloop_1mps']
    assert summary['openloop_1mps'] == entry
    for key in ('requested_speed_mps', 'average_speed_mps', 'flight_fraction', 'pitch_amplitude_deg',
                'vertical_force_over_weight', 'strides', 'runs_ok', 'runs_failed'):
        assert key in entry, key
    assert entry['strides'] >= 2 and entry['strides_detected'] >= entry['strides']
    assert entry['tdr_slip'] is True  # the plan has a hip torque
    assert entry['runs_ok'] + entry['runs_failed'] == 1
    # Momentum balance over whole strides on the plates: mean vertical force ~ weight. Loose: the
    # open-loop gait's strides are not periodic, so the robot's vertical momentum differs between
    # a stride's two touchdowns (a 0.3 m/s change over 0.2 s is 15 % of m g).
    assert entry['vertical_force_over_weight'] == pytest.approx(1.0, abs=0.3)
    # The average speed over the strides equals the odometry displacement rate on the plates.
    sel = (run.position[:, 0] > 2.0) & (run.position[:, 0] < 2.6)
    ts, xs = run.odom_t[sel], run.position[sel, 0]
    assert entry['average_speed_mps'] == pytest.approx((xs[-1] - xs[0]) / (ts[-1] - ts[0]), rel=0.3)
    assert 0.0 <= entry['flight_fraction']['mean'] < 1.0
    # Whole-robot CoM traces (URDF masses + joint states) next to the body's, and the goals.
    assert entry['rmse']['com_vx'] is not None and entry['rmse']['com_vz'] is not None
    assert entry['rmse']['com_vx'] != entry['rmse']['vx']
    # Over a stride the CoM and the body advance together: their mean offsets from the model agree.
    assert entry['model_offset']['com_vx'] == pytest.approx(entry['model_offset']['vx'], abs=0.15)
    assert entry['rmse_over_weight']['fz'] == pytest.approx(entry['rmse']['fz'] / (entry['mass_kg'] * 9.81))
    assert set(entry['goals']) == {'speed_within_5_percent', 'flight_fraction_within_7_points',
                                   'com_vz_rmse_mps', 'fz_rmse_mg'}
    assert entry['goals']['fz_rmse_mg']['met'] == (entry['rmse_over_weight']['fz'] <= 1.0)
    assert entry['requested_speed_mps'] == pytest.approx(float(run.plan.values['speed_mps']))
    assert len(rows) == 5 and all(r['verdict'] in ('agrees', 'partly agrees', 'differs', 'n/a') for r in rows)
    for name in ('summary.md', 'fig8_strides.png', 'fig9_pitch.png'):
        assert (tmp_path / 'out' / name).stat().st_size > 1000


@pytest.mark.ros
@pytest.mark.slow
def test_bad_inputs_name_the_file(real_run, tmp_path):
    from tdrslip_ros.cli import main

    _, bag = real_run
    empty = tmp_path / 'empty'
    empty.mkdir()
    with pytest.raises(ValueError, match='empty: holds no bag'):
        write_report([empty], tmp_path / 'o1')
    no_plates = tmp_path / 'no_plates' / 'run_1' / 'bag'
    no_plates.parent.mkdir(parents=True)
    _copy_bag(bag, no_plates, drop=('/force_plate_1/wrench', '/force_plate_2/wrench'))
    with pytest.raises(BagReadError, match=f'{no_plates}.*no force plate'):
        read_run(no_plates)
    no_plan = tmp_path / 'no_plan' / 'run_1' / 'bag'
    no_plan.parent.mkdir(parents=True)
    _copy_bag(bag, no_plan, drop=('/plan/summary', '/plan/prediction', '/plan/trajectory'))
    with pytest.raises(BagReadError, match=f'{no_plan}.*no plan'):
        read_run(no_plan)
    assert main(['analyze', str(no_plan.parent.parent), '--no-plots']) == 2
    # The same bag of a run that run.json records as failed: counted as failed, with a warning.
    (no_plates.parent / 'run.json').write_text(json.dumps({'experiment': 'named', 'status': 'failed',
                                                           'reason': 'planner_node exited with code 2'}))
    summary, warnings, _ = write_report([no_plates.parent.parent], tmp_path / 'o3', plots=False)
    assert summary['named']['runs_failed'] == 1 and summary['named']['strides'] == 0
    assert any(str(no_plates) in w and 'planner_node exited' in w for w in warnings)
    # Truncated: a killed recorder leaves no metadata.yaml and no footer; what the complete chunks
    # hold is analysed, with a warning naming the file.
    cut = tmp_path / 'cut' / 'run_1' / 'bag'
    cut.parent.mkdir(parents=True)
    _copy_bag(bag, cut)
    storage = find_storage(cut)
    data = storage.read_bytes()
    storage.write_bytes(data[:int(len(data) * 0.8)])
    (cut / 'metadata.yaml').unlink()
    full, part = read_run(bag), read_run(cut)
    assert part.warnings and str(storage) in part.warnings[0]
    assert 0 < part.plate_t.size < full.plate_t.size
    np.testing.assert_array_equal(part.plate_force, full.plate_force[:part.plate_t.size])
    summary, warnings, _ = write_report([cut.parent.parent], tmp_path / 'o2', plots=False)
    assert any(str(storage) in w for w in warnings)
    assert 'cut' in summary


def test_fast_decode_equals_rosbags_deserialise():
    """The stacked-bytes decoder against rosbags' deserialiser on messages it serialises itself."""
    from rosbags.typesys import Stores, get_typestore

    from tdrslip_ros.io import bag_reader as br

    ts = get_typestore(Stores.ROS2_JAZZY)
    Header, Time = ts.types['std_msgs/msg/Header'], ts.types['builtin_interfaces/msg/Time']
    V3, Wr = ts.types['geometry_msgs/msg/Vector3'], ts.types['geometry_msgs/msg/Wrench']
    WS = ts.types['geometry_msgs/msg/WrenchStamped']
    JS = ts.types['sensor_msgs/msg/JointState']
    rng = np.random.default_rng(3)
    w_raw, j_raw, forces, qs = [], [], [], []
    for i in range(50):
        f = rng.normal(size=3)
        forces.append(f)
        w = WS(Header(Time(i, 7 * i), 'force_plate_1'), Wr(V3(*f), V3(0.0, 0.0, 0.0)))
        w_raw.append(bytes(ts.serialize_cdr(w, 'geometry_msgs/msg/WrenchStamped')))
        q = rng.normal(size=(3, 3))
        qs.append(q)
        j_raw.append(bytes(ts.serialize_cdr(JS(Header(Time(i, 0), 'b'), ['a', 'bb', 'ccc'], q[0], q[1], q[2]),
                                            'sensor_msgs/msg/JointState')))
    t, f = br._decode_wrench(w_raw, ts.deserialize_cdr)
    np.testing.assert_array_equal(f, np.array(forces))
    np.testing.assert_allclose(t, np.arange(50) + 7e-9 * np.arange(50))
    _, names, q, qd = br._decode_joints(j_raw, ts.deserialize_cdr)
    assert names == ('a', 'bb', 'ccc')
    np.testing.assert_array_equal(q, np.array([x[0] for x in qs]))
    np.testing.assert_array_equal(qd, np.array([x[1] for x in qs]))
    # Messages of different lengths go through the deserialiser: same result.
    last = JS(Header(Time(49, 0), 'longer_frame'), ['a', 'bb', 'ccc'], qs[-1][0], qs[-1][1], qs[-1][2])
    mixed = [*j_raw[:-1], bytes(ts.serialize_cdr(last, 'sensor_msgs/msg/JointState'))]
    _, _, q3, _ = br._decode_joints(mixed, ts.deserialize_cdr)
    np.testing.assert_array_equal(q3, q)


def test_verdicts_grade_partial_agreement() -> None:
    from tdrslip_ros.reporting.experiment_report import _verdict

    assert _verdict([True, True]) == 'agrees'
    assert _verdict([True, False, True]) == 'partly agrees'
    assert _verdict([False, False]) == 'differs'
    assert _verdict([]) == 'n/a'
