"""planner_node as a real process (its console script) over Fast DDS, planning from a small atlas."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from planner_process import EXE, ROBOT_YAML, planner_process
from service_calls import settle

from tdrslip_core.maps.atlas import Atlas
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import simulate_stride
from tdrslip_core.planning.planner import plan_running
from tdrslip_core.planning.planner_index import SPEED_STEP_MPS, lattice_index, lattice_speed
from tdrslip_ros.cli.plan import load_robot

pytestmark = [pytest.mark.ros, pytest.mark.slow]

START_TIMEOUT = 120.0
REQUEST_TIMEOUT = 120.0


@dataclass(frozen=True)
class Speeds:
    lo: float
    hi: float
    first: float
    second: float


@pytest.fixture(scope='module')
def atlas_file(small_1m_atlas_file: Path) -> Path:
    return small_1m_atlas_file


@pytest.fixture(scope='module')
def speeds(atlas_file: Path) -> Speeds:
    """Two feasible speeds inside the widest feasible interval of the 1M damper (the robot of robot.yaml)."""
    probe = plan_running(load_robot(ROBOT_YAML), 100.0, '1M', atlas=Atlas.load(atlas_file))
    assert not probe.ok and probe.reason == 'speed_out_of_range'
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    assert hi > lo
    return Speeds(lo, hi, lo + 0.5 * (hi - lo), lo + 0.7 * (hi - lo))


def _write_params(path: Path, **values: Any) -> Path:
    lines = ['planner:', '  ros__parameters:']
    for key, value in values.items():
        if isinstance(value, dict):
            lines.append(f'    {key}:')
            lines.extend(f'      {k}: {v!r}' for k, v in value.items())
        else:
            lines.append(f'    {key}: {value!r}')
    path.write_text('\n'.join(lines) + '\n')
    return path


def _run_to_exit(params: Path, tmp_path: Path) -> subprocess.CompletedProcess[str]:
    cmd = [str(EXE), '--ros-args', '--params-file', str(ROBOT_YAML), '--params-file', str(params)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=START_TIMEOUT, cwd=tmp_path)


@pytest.fixture(scope='module')
def planner_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp('planner_run') / 'planner.log'


@pytest.fixture(scope='module')
def planner(atlas_file: Path, speeds: Speeds, planner_log: Path) -> Iterator[subprocess.Popen[bytes]]:
    tmp = planner_log.parent
    # index_ahead: the lattice is made in the background while the tests below send requests.
    params = _write_params(tmp / 'planner.yaml', speed=speeds.first, damper='1M', atlas=str(atlas_file),
                           index_ahead=True)
    with planner_process(params, planner_log, cwd=tmp) as proc:
        yield proc


class Client:
    """A test-side node: parameter service clients of /planner and late-joining plan subscribers."""

    def __init__(self, context: Any, proc: subprocess.Popen[bytes]) -> None:
        from rcl_interfaces.srv import GetParameters, SetParameters
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node

        self.proc = proc
        self.node = Node('planner_test_client', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.set_client = self.node.create_client(SetParameters, '/planner/set_parameters')
        self.get_client = self.node.create_client(GetParameters, '/planner/get_parameters')
        deadline = time.monotonic() + START_TIMEOUT
        while not (self.set_client.service_is_ready() and self.get_client.service_is_ready()):
            assert proc.poll() is None, f'planner_node exited with {proc.returncode} at start-up'
            assert time.monotonic() < deadline, 'planner_node never offered its parameter services'
            self.executor.spin_once(timeout_sec=0.1)
        settle(self.executor)

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()

    def wait(self, future: Any, timeout: float = REQUEST_TIMEOUT) -> Any:
        deadline = time.monotonic() + timeout
        while not future.done():
            assert self.proc.poll() is None, f'planner_node died with {self.proc.returncode}'
            assert time.monotonic() < deadline, 'no answer from planner_node'
            self.executor.spin_once(timeout_sec=0.05)
        return future.result()

    def set_async(self, name: str, value: Any) -> Any:
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter

        request = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
        return self.set_client.call_async(request)

    def set(self, name: str, value: Any) -> Any:
        response = self.wait(self.set_async(name, value))
        assert len(response.results) == 1
        return response.results[0]

    def set_atomically(self, **values: Any) -> Any:
        from rcl_interfaces.srv import SetParametersAtomically
        from rclpy.parameter import Parameter

        client = self.node.create_client(SetParametersAtomically, '/planner/set_parameters_atomically')
        try:
            assert client.wait_for_service(timeout_sec=START_TIMEOUT)
            settle(self.executor)
            request = SetParametersAtomically.Request(
                parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
            return self.wait(client.call_async(request)).result
        finally:
            self.node.destroy_client(client)

    def get_async(self, *names: str) -> Any:
        from rcl_interfaces.srv import GetParameters

        return self.get_client.call_async(GetParameters.Request(names=list(names)))

    def latched(self, *, newer_than: int = 0) -> tuple[Any, Any, Any]:
        """A fresh subscriber's (trajectory, summary, prediction) of one plan, plan_id > newer_than."""
        from diagnostic_msgs.msg import DiagnosticStatus
        from std_msgs.msg import Float64MultiArray
        from trajectory_msgs.msg import JointTrajectory

        from tdrslip_ros.graph import LATCHED_QOS, PREDICTION_TOPIC, SUMMARY_TOPIC, TRAJECTORY_TOPIC
        from tdrslip_ros.nodes.plan_msgs import PlanMismatchError, parse_plan, summary_values

        got: dict[str, Any] = {}
        subs = [self.node.create_subscription(kind, topic, lambda m, k=key: got.__setitem__(k, m),
                                              LATCHED_QOS)
                for key, kind, topic in (('traj', JointTrajectory, TRAJECTORY_TOPIC),
                                         ('summary', DiagnosticStatus, SUMMARY_TOPIC),
                                         ('pred', Float64MultiArray, PREDICTION_TOPIC))]
        deadline = time.monotonic() + REQUEST_TIMEOUT
        try:
            while True:
                assert time.monotonic() < deadline, f'no plan newer than {newer_than}: got {sorted(got)}'
                self.executor.spin_once(timeout_sec=0.05)
                if len(got) < 3 or int(summary_values(got['summary'])['plan_id']) <= newer_than:
                    continue
                try:
                    parse_plan(got['traj'], got['summary'])
                except PlanMismatchError:
                    continue
                return got['traj'], got['summary'], got['pred']
        finally:
            for sub in subs:
                self.node.destroy_subscription(sub)


@pytest.fixture
def client(rclpy_context: Any, planner: subprocess.Popen[bytes]) -> Iterator[Client]:
    c = Client(rclpy_context, planner)
    try:
        yield c
    finally:
        c.close()


def _values(summary: Any) -> dict[str, str]:
    from tdrslip_ros.nodes.plan_msgs import summary_values

    return summary_values(summary)


def _check_plan(traj: Any, summary: Any, pred: Any, speed: float) -> None:
    """The plan runs at ``speed``, is a stable fixed point, and its messages are its stride."""
    from tdrslip_ros.nodes.plan_msgs import parse_plan, parse_prediction

    v = _values(summary)
    for key in ('v_star', 'alpha_star_deg', 'beta_deg', 'tau', 'eigenvalues', 'stability', 'period_s',
                'duty_factor', 'flight_fraction', 'average_speed_mps', 'speed_mps', 'plan_id'):
        assert key in v, key
    assert float(v['speed_mps']) == speed
    # Answered at the request's speed lattice point (PlannerIndex), solved there to 1e-6.
    solved = float(v['solved_speed_mps'])
    assert abs(solved - speed) < SPEED_STEP_MPS and lattice_speed(lattice_index(solved)) == solved
    assert float(v['average_speed_mps']) == pytest.approx(solved, rel=1e-6)
    assert v['stability'] == 'asymptotically stable'
    eig = [complex(e) for e in v['eigenvalues'].split()]
    assert len(eig) == 2 and max(abs(e) for e in eig) < 1.0
    # The summary's fixed point reproduces the trajectory exactly and maps onto itself.
    model = ModelParams(l=float(v['model_l']), r=float(v['model_r']), phi0=float(v['model_phi0_rad']),
                        k=float(v['model_k']), c=float(v['model_c']), tau=float(v['tau']))
    beta, vs, alpha = float(v['beta_rad']), float(v['v_star']), float(v['alpha_star_rad'])
    assert math.degrees(beta) == pytest.approx(float(v['beta_deg']), abs=1e-12)
    stride = simulate_stride(model, beta, vs, alpha, samples=len(traj.points))
    assert stride.ok and stride.stance is not None
    assert abs(stride.next_v - vs) < 1e-8 and abs(stride.next_alpha - alpha) < 1e-8
    plan = parse_plan(traj, summary)
    np.testing.assert_array_equal(plan.theta, stride.stance.theta)
    np.testing.assert_array_equal(plan.phi, stride.stance.phi)
    robot = load_robot(ROBOT_YAML)
    time_scale = math.sqrt(robot.l0 / model.l0 / robot.g)
    np.testing.assert_allclose(plan.t, stride.stance.t * time_scale, rtol=0, atol=1e-9)
    np.testing.assert_allclose(plan.theta_dot, stride.stance.theta_dot / time_scale, rtol=1e-12)
    assert float(v['period_s']) == pytest.approx(stride.period * time_scale, rel=1e-12)
    # Prediction over one stride: mean forward velocity = the average speed, mean vertical
    # ground force = weight (periodic motion, vertical impulse balance).
    p = parse_prediction(pred)
    period = float(v['period_s'])
    assert p.t[0] == 0.0 and p.t[-1] == pytest.approx(period, rel=1e-9)
    assert np.trapezoid(p.vx, p.t) / period == pytest.approx(solved, rel=1e-4)
    assert np.trapezoid(p.fz, p.t) / period == pytest.approx(robot.mass * robot.g, rel=1e-3)


def test_serves_latched_plan(client: Client, speeds: Speeds) -> None:
    traj, summary, pred = client.latched()
    v = _values(summary)
    assert v['plan_id'] == '1' and v['damper'] == '1M'
    _check_plan(traj, summary, pred, speeds.first)
    got = client.wait(client.get_async('speed', 'damper', 'robot.mass')).values
    assert [got[0].double_value, got[1].string_value, got[2].double_value] == [speeds.first, '1M', 2.9]


def test_infeasible_request_refused_old_plan_stays(client: Client, speeds: Speeds) -> None:
    _, before, _ = client.latched()
    pid = _values(before)['plan_id']
    # Damper 200k has no stable running near this speed (its feasible ranges lie below and above);
    # carrying the atlas to its damping takes seconds, and the node answers a read meanwhile.
    pending = client.set_async('damper', '200k')
    read = client.get_async('damper')
    got = client.wait(read).values[0].string_value
    assert not pending.done(), 'get_parameters was not answered while a request was being planned'
    assert got == '1M'
    result = client.wait(pending).results[0]
    assert not result.successful
    assert 'damper 200k' in result.reason and 'feasible speed range' in result.reason, result.reason
    # A speed outside the range of the 1M damper: the reason names that range.
    result = client.set('speed', 100.0)
    assert not result.successful
    assert f'{speeds.lo:.3f}-{speeds.hi:.3f} m/s' in result.reason and 'speed' in result.reason
    got = client.wait(client.get_async('speed', 'damper')).values
    assert (got[0].double_value, got[1].string_value) == (speeds.first, '1M')
    traj, after, pred = client.latched()  # a new subscriber still gets the old plan
    assert _values(after)['plan_id'] == pid
    assert _values(after)['trajectory_crc32'] == _values(before)['trajectory_crc32']
    _check_plan(traj, after, pred, speeds.first)


@pytest.mark.parametrize(('name', 'value', 'named'), [
    ('speed', float('nan'), 'speed'),
    ('speed', -1.0, 'speed'),
    ('damper', 'oil9', 'oil9'),
    ('speed', 'fast', 'speed'),  # dynamically typed: the node's own reason, not rclpy's type error
    ('robot.mass', 3.5, 'robot.mass'),  # read-only
])
def test_bad_requests_refused(client: Client, speeds: Speeds, name: str, value: Any, named: str) -> None:
    _, before, _ = client.latched()
    result = client.set(name, value)
    assert not result.successful and named in result.reason, result.reason
    if name == 'speed' and isinstance(value, float):
        assert f'{speeds.lo:.3f}-{speeds.hi:.3f} m/s' in result.reason
    _, after, _ = client.latched()
    assert _values(after)['plan_id'] == _values(before)['plan_id']


def test_feasible_request_publishes_new_plan(client: Client, speeds: Speeds) -> None:
    _, before, _ = client.latched()
    pid = int(_values(before)['plan_id'])
    result = client.set('speed', speeds.second)
    assert result.successful, result.reason
    traj, summary, pred = client.latched(newer_than=pid)
    assert int(_values(summary)['plan_id']) == pid + 1
    _check_plan(traj, summary, pred, speeds.second)
    assert client.wait(client.get_async('speed')).values[0].double_value == speeds.second
    # Speed and damper (as a c_t number, the 1M oil's) in one atomic request: one new plan.
    result = client.set_atomically(speed=speeds.first, damper=0.1674)
    assert result.successful, result.reason
    traj, summary, pred = client.latched(newer_than=pid + 1)
    v = _values(summary)
    assert int(v['plan_id']) == pid + 2 and v['damper'] == '0.1674'
    assert float(v['c_t_per_leg_nms']) == pytest.approx(0.1674, rel=1e-12)
    _check_plan(traj, summary, pred, speeds.first)
    got = client.wait(client.get_async('speed', 'damper')).values
    assert (got[0].double_value, got[1].double_value) == (speeds.first, 0.1674)


@pytest.mark.parametrize(('values', 'named'), [
    ({'speed': 'fast'}, "'speed'"),
    ({'speed': -1.0}, "'speed'"),
    ({'speed': 100.0, 'atlas': 'ATLAS'}, "'speed'"),  # infeasible initial request
    ({'damper': 'oil9'}, "'damper'"),
    ({'robot': {'mass': 'heavy'}}, "'robot.mass'"),
    ({'robot': {'k_t': 0.0}}, 'robot.k_t'),
    ({'atlas': '/nonexistent/atlas.json'}, '/nonexistent/atlas.json'),
    ({'tau_rise': -0.01}, 'tau_rise'),
    ({'tau_rise': 'slow'}, 'tau_rise'),
])
def test_bad_params_file_fails_at_startup(tmp_path: Path, atlas_file: Path, ros_domain: int,
                                          values: dict[str, Any], named: str) -> None:
    values = {k: (str(atlas_file) if v == 'ATLAS' else v) for k, v in values.items()}
    assert os.environ['ROS_DOMAIN_ID'] == str(ros_domain)
    r = _run_to_exit(_write_params(tmp_path / 'bad.yaml', **values), tmp_path)
    errors = [line for line in r.stderr.splitlines() if line.startswith('planner: error:')]
    assert r.returncode == 2, r.stderr
    assert len(errors) == 1 and named in errors[0], r.stderr


def test_integer_speeds_accepted(client: Client, speeds: Speeds) -> None:
    """`ros2 param set /planner speed 2` sends an INTEGER: planned like 2.0, or refused with the
    planner's own reason (not rclpy's 'Wrong parameter type')."""
    _, before, _ = client.latched()
    pid = int(_values(before)['plan_id'])
    whole = math.ceil(speeds.lo + 1e-6)
    assert whole < speeds.hi, 'the test atlas has no integer speed in its feasible range'
    result = client.set('speed', whole)
    assert result.successful, result.reason
    _, summary, _ = client.latched(newer_than=pid)
    assert float(_values(summary)['speed_mps']) == whole
    result = client.set('speed', 100)
    assert not result.successful
    assert 'Wrong parameter type' not in result.reason
    assert f'{speeds.lo:.3f}-{speeds.hi:.3f} m/s' in result.reason, result.reason


def _fuzz_values(n: int, seed: int) -> list[tuple[str, Any]]:
    """(parameter, value) over types, magnitudes, NaN and inf; the damper cases of issue 12 first."""
    import random

    rng = random.Random(seed)
    special = [1e308, '1e308', 2e307, '2e307', 1e200, '1e200', 5.0, '5', 5]
    pool: list[Any] = [
        0.0, -0.0, 1e-300, -1e-300, 1e-10, 0.05, 0.1674, 0.3, 1.0, -1.0, 3.0, 40.0, 1e3, 1e200, -1e200,
        1e308, -1e308, 2e307, float('nan'), float('inf'), float('-inf'),
        0, 1, 2, -1, 10**18, -(2**63), 2**63 - 1,
        '', ' ', 'nan', 'inf', '-inf', '1e308', '2e307', '1e200', '5', '-1', 'oil9', '1M', '1m', ' none ',
        '200k', '500,000', 'x' * 500, '0x10', '1_000', '\u00e9',
        True, False, [1.0, 2.0], [1, 2], ['1M'], [True],
    ]
    out = [('damper', v) for v in special]
    out += [(rng.choice(('speed', 'damper', 'speed+damper')), rng.choice(pool)) for _ in range(n - len(out))]
    return out


IN_FLIGHT = 6


def test_fuzzed_requests_never_stall_reads(client: Client, speeds: Speeds) -> None:
    """Issue 12 items 2-3: a few hundred set requests (single and atomic, over types, magnitudes,
    NaN/inf, up to IN_FLIGHT at a time) leave the node alive, every get_parameters sent
    meanwhile answered within 1 s, and the plan in use consistent with the parameters."""
    from rcl_interfaces.srv import SetParametersAtomically
    from rclpy.parameter import Parameter

    atomic = client.node.create_client(SetParametersAtomically, '/planner/set_parameters_atomically')
    assert atomic.wait_for_service(timeout_sec=START_TIMEOUT)
    settle(client.executor)
    pending: list[tuple[str, Any, Any]] = []
    reads = 0
    for i, (name, value) in enumerate(_fuzz_values(300, seed=12)):
        # At most IN_FLIGHT unanswered: a service keeps the last 10 requests it has not taken yet
        # (default service QoS), so a larger burst would lose requests in DDS, not in the node.
        deadline = time.monotonic() + REQUEST_TIMEOUT
        while sum(not f.done() for _, _, f in pending) >= IN_FLIGHT:
            assert time.monotonic() < deadline, 'set requests never answered'
            client.wait(client.get_async('speed'), timeout=1.0)
            reads += 1
        if name == 'speed+damper':
            msgs = [Parameter('speed', value=speeds.first).to_parameter_msg(),
                    Parameter('damper', value=value).to_parameter_msg()]
            future = atomic.call_async(SetParametersAtomically.Request(parameters=msgs))
        else:
            future = client.set_async(name, value)
        pending.append((name, value, future))
        if i % 5 == 0:  # a read every few requests, whatever the queue holds
            got = client.wait(client.get_async('speed', 'damper'), timeout=1.0)
            assert len(got.values) == 2
            reads += 1
    deadline = time.monotonic() + REQUEST_TIMEOUT
    refused = []
    while any(not f.done() for _, _, f in pending):
        assert time.monotonic() < deadline, 'set requests never answered'
        client.wait(client.get_async('speed'), timeout=1.0)
        reads += 1
    for name, value, f in pending:
        res = f.result()
        results = [res.result] if name == 'speed+damper' else list(res.results)
        for r in results:
            if not r.successful:
                assert r.reason, (name, value)
                refused.append(r.reason)
    # The damper values of the report are refused at once by the c_t bound, whatever their form.
    assert sum('exceeds' in r and 'stance' in r for r in refused) >= 9, refused
    assert reads > 60 and client.proc.poll() is None
    got = client.wait(client.get_async('speed', 'damper'), timeout=1.0).values
    _, summary, _ = client.latched()
    v = _values(summary)
    speed = got[0].double_value if got[0].type == 3 else got[0].integer_value
    assert float(v['speed_mps']) == speed
    client.node.destroy_client(atomic)


def test_stops_cleanly_on_signals_at_any_moment(rclpy_context: Any, atlas_file: Path, speeds: Speeds,
                                                tmp_path: Path) -> None:
    """Issue 13 item 3: SIGINT and SIGTERM during the start-up search (no atlas), while idle and while
    a request is being planned (damper 0.85: ~20 s of continuation from the test atlas) each end the
    node with exit 0 and no traceback (six planners at once, each its own name). The one of SIGINT
    while planning runs on sim time: its plans are stamped with /clock's time. The damper defaults
    to robot.damper; the idle SIGTERM one has robot.damper 500k and plans for 1M: a warning."""
    from builtin_interfaces.msg import Time
    from rcl_interfaces.srv import SetParameters
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from rosgraph_msgs.msg import Clock
    from trajectory_msgs.msg import JointTrajectory

    from tdrslip_ros.graph import LATCHED_QOS

    def start(name: str, *extra: str, atlas: bool) -> tuple[subprocess.Popen[bytes], Path]:
        lines = ['/**:', '  ros__parameters:', f'    speed: {speeds.first!r}']  # /**: renamed nodes too
        if atlas:
            lines.append(f'    atlas: {str(atlas_file)!r}')
        if name == 'planner_idle_sigterm':
            lines += ["    damper: '1M'", '    robot:', "      damper: '500k'"]
        params = tmp_path / f'{name}.yaml'
        params.write_text('\n'.join(lines) + '\n')
        log = tmp_path / f'{name}.log'
        cmd = [str(EXE), '--ros-args', '--params-file', str(ROBOT_YAML), '--params-file', str(params),
               '-r', f'__node:={name}', '-r', f'/plan/trajectory:=/{name}/trajectory', *extra]
        with log.open('wb') as f:
            return subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=tmp_path), log

    cases = [(sig, moment) for sig in (signal.SIGINT, signal.SIGTERM)
             for moment in ('startup', 'idle', 'planning')]
    names = {c: f'planner_{c[1]}_{c[0].name.lower()}' for c in cases}
    sim_case = (signal.SIGINT, 'planning')
    procs = {c: start(names[c], *(['-p', 'use_sim_time:=true'] if c == sim_case else []),
                      atlas=c[1] != 'startup') for c in cases}
    node = Node('planner_signal_test', context=rclpy_context)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)
    clock = node.create_publisher(Clock, '/clock', 10)
    stamps: list[Any] = []
    node.create_subscription(JointTrajectory, f'/{names[sim_case]}/trajectory',
                             lambda m: stamps.append(m.header.stamp), LATCHED_QOS)

    signalled: set[tuple[signal.Signals, str]] = set()

    def spin_until(cond: Any, what: str, timeout: float = START_TIMEOUT) -> None:
        deadline = time.monotonic() + timeout
        while not cond():
            assert time.monotonic() < deadline, what
            for c, (proc, log) in procs.items():
                assert c in signalled or proc.poll() is None, \
                    f'{names[c]} exited early ({proc.returncode}): {log.read_text()}'
            clock.publish(Clock(clock=Time(sec=1234, nanosec=5)))
            executor.spin_once(timeout_sec=0.05)

    try:
        for c in cases:  # start-up: on the graph means searching (no atlas: tens of seconds)
            spin_until(lambda n=names[c]: n in node.get_node_names(), f'{names[c]} never on the graph')
        setters = {c: node.create_client(SetParameters, f'/{names[c]}/set_parameters')
                   for c in cases if c[1] != 'startup'}
        for c, cli in setters.items():
            spin_until(cli.service_is_ready, f'{names[c]} never served')
        settle(executor)
        # Sim time: once /clock is heard, a new plan carries its stamp.
        spin_until(lambda: len(stamps) >= 1, 'no plan from the sim-time planner')
        faster = Parameter('speed', value=speeds.second).to_parameter_msg()
        done = setters[sim_case].call_async(SetParameters.Request(parameters=[faster]))
        spin_until(done.done, 'the sim-time planner never answered')
        assert done.result().results[0].successful, done.result().results[0].reason
        spin_until(lambda: len(stamps) >= 2, 'no second plan from the sim-time planner')
        assert (stamps[-1].sec, stamps[-1].nanosec) == (1234, 5)
        # Planning: a slow request (seconds of continuation far from the atlas's damping) in flight,
        # confirmed by a second request refused as busy; then the signal.
        def planning(c: tuple[signal.Signals, str]) -> None:
            for damper in (0.85, 0.84, 0.83, 0.82, 0.81):
                heavy = Parameter('damper', value=damper).to_parameter_msg()
                slow = setters[c].call_async(SetParameters.Request(parameters=[heavy]))
                t_probe = time.monotonic() + 0.3
                spin_until(lambda t=t_probe: time.monotonic() > t, '')
                probe = Parameter('speed', value=speeds.first).to_parameter_msg()
                answer = setters[c].call_async(SetParameters.Request(parameters=[probe]))
                spin_until(answer.done, f'{names[c]}: no answer to the probe')
                if 'busy planning' in answer.result().results[0].reason:
                    procs[c][0].send_signal(c[0])
                    signalled.add(c)
                    return
                spin_until(slow.done, f'{names[c]}: no answer to damper {damper}')
            raise AssertionError(f'{names[c]}: never caught planning')

        for c in cases:
            if c[1] == 'planning':
                planning(c)
        for c in cases:
            if c[1] == 'startup':  # still in its first search
                assert 'plan 1:' not in procs[c][1].read_text(), procs[c][1].read_text()
            if c[1] != 'planning':
                procs[c][0].send_signal(c[0])
        for c in cases:
            proc, log = procs[c]
            try:
                code = proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                raise AssertionError(f'{names[c]}: still running 30 s after {c[0].name}') from None
            text = log.read_text()
            assert code == 0 and 'Traceback' not in text, f'{names[c]}: exit {code}\n{text}'
            differs = 'damper 1M differs from robot.damper 500k' in text
            assert differs == (c == (signal.SIGTERM, 'idle')), text
            if c[1] != 'startup':
                assert 'with damper 1M' in text, text
    finally:
        for proc, _ in procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        executor.shutdown()
        node.destroy_node()


def test_index_ahead_makes_the_lattice(client: Client, speeds: Speeds, planner_log: Path) -> None:
    """The background thread ends with the start-up damper's lattice made (log), the node served
    throughout (the tests above), and a request inside the feasible interval is then answered."""
    deadline = time.monotonic() + START_TIMEOUT
    while 'speed lattice of damper 1M ready' not in planner_log.read_text(errors='replace'):
        assert time.monotonic() < deadline, planner_log.read_text(errors='replace')
        client.executor.spin_once(timeout_sec=0.1)
    speed = speeds.lo + 0.3 * (speeds.hi - speeds.lo)
    result = client.set_atomically(speed=speed, damper='1M')
    assert result.successful, result.reason
    traj, summary, pred = client.latched()
    _check_plan(traj, summary, pred, speed)
    # Another request at the same lattice point: the messages built for it before, a new plan_id.
    again = speed + 1e-4 * (1.0 if lattice_speed(lattice_index(speed)) > speed else -1.0)
    assert client.set('speed', again).successful
    traj2, summary2, pred2 = client.latched(newer_than=int(_values(summary)['plan_id']))
    _check_plan(traj2, summary2, pred2, again)
    assert _values(summary2)['solved_speed_mps'] == _values(summary)['solved_speed_mps']
    assert [p.positions for p in traj2.points] == [p.positions for p in traj.points]
