"""planner: serves the most robust stable TDR-SLIP plan for a requested speed and damper.

Run: ``planner_node --ros-args --params-file config/robot.yaml -p speed:=2.0 -p damper:=1M
[-p atlas:=atlas.json]``

A request is a parameter change of ``speed`` and/or ``damper`` (``ros2 param set /planner speed
2.0``, or /planner/set_parameters[_atomically] from any client). The on-set-parameters callback
plans it as `tdrslip_core.planning.planner.plan_running` would, from the atlas indexed by damper
(`tdrslip_core.planning.planner_index.PlannerIndex`: plan_running's answer at the request's speed
lattice point, multiples of SPEED_STEP_MPS = 0.02 m/s; a request on the lattice gets exactly
plan_running's, any other a plan running within 0.02 m/s of it; the anchor criteria at the requested
speed itself), and, if feasible, publishes
the new plan (new plan_id) before it accepts the change; otherwise it refuses with
SetParametersResult(successful=False, reason=...) naming the feasible speed range(s) for the damper,
and the plan in use stays published. The SetParameters service sets one parameter at a time (each
is a request of its own); to change speed and damper together use SetParametersAtomically.

Publishes (RELIABLE + TRANSIENT_LOCAL, depth 1, built by `tdrslip_ros.nodes.plan_msgs`)
- ``/plan/trajectory`` trajectory_msgs/JointTrajectory: one model stance (theta, phi).
- ``/plan/prediction`` std_msgs/Float64MultiArray: CoM velocity and ground force over a stride.
- ``/plan/summary`` diagnostic_msgs/DiagnosticStatus; besides the plan's own keys (plan_id,
  period_s, stance_s, flight_s, beta_deg, tau_per_leg_nm, duty_factor, flight_fraction, ...):
  speed_mps (requested), solved_speed_mps (the lattice speed the plan was solved for, PlannerIndex),
  average_speed_mps, stability, robustness (1 - max|lambda|, for R-SLIP
  of the non-energy eigenvalue), eigenvalues (Python complex reprs, space separated),
  eigenvalue_abs, v_star and alpha_star_deg / alpha_star_rad (touchdown state, v_star
  dimensionless, v_star_mps), beta_rad, tau (the model's dimensionless hip torque), model_l,
  model_r, model_phi0_rad, model_k, model_c, model_tau_rise (the dimensionless model: with
  beta_rad, v_star and alpha_star_rad they reproduce the stride exactly), residual, damper, c_t_per_leg_nms,
  feasible_speeds_mps, atlas, criterion, and the robot limits block (plan_msgs.limits_values:
  per limit demand, available, margin; the binding one; the recirculation shape's peak hip
  speed). Floats are repr() strings (exact round trip).
The trajectory's header stamp is the node clock's time when the plan was made: sim time (/clock)
with use_sim_time:=true, else wall time. The experiments do not give the planner use_sim_time
(nothing it does depends on time, and following /clock through its MultiThreadedExecutor cost
~1.4 ms of CPU a tick).

Parameters (declared with descriptors; validated by a callback registered before declaring, so a
bad params file stops the node at start-up with a one-line error naming the key, exit 2)
- robot.mass (kg), robot.leg_l, robot.leg_r (m), robot.phi0_deg (deg), robot.k_t (N m/rad per
  leg), robot.damper: read-only, the subset of config/robot.yaml the model needs (other keys are
  ignored).
- speed (m/s, a number > 0, integer or double: `ros2 param set /planner speed 2` sends an integer;
  default 1.5). Dynamically typed, no descriptor range: a bad value is refused by the callback,
  whose reason names the feasible range.
- damper (none | 200k | 500k | 1M | a c_t in N m s/rad per leg, as a string or a number; default
  robot.damper, the legs the simulator runs; a warning when a plan is made for another damper).
  c_t is bounded by `RobotParams.max_c_t` (c_t / k_t <= sqrt(l0 / g): a slower damper keeps the
  spring from compressing within a stance, see tdrslip_core.model.params.MAX_DAMPER_RELAXATION).
- atlas (path, read-only): loaded once at start-up; a bad file stops the node. '' (default): the
  robot's atlas from the per-robot cache (`tdrslip_ros.orchestration.atlas_cache`: $TDRSLIP_ATLAS_CACHE, else
  $XDG_CACHE_HOME/tdrslip_hexapod, else ~/.cache/tdrslip_hexapod; keyed by the model's l, r, phi0, k).
  Not cached yet: the node serves its parameters at once, publishes a summary with plan_id 0,
  state 'planning' (level WARN) and builds it in a child process (`python -m
  tdrslip_ros.orchestration.atlas_cache`, resumable, ended with the node); requests are refused meanwhile
  (reason: 'building the atlas ...'), not queued: a queued set request would hold an executor
  thread for a minute. Then the start-up request is planned and published (plan_id 1); if it or
  the build fails, the summary says so (state 'failed', level ERROR) and requests are refused
  naming why. The next start finds the atlas cached and plans at once.
- index_ahead (bool, read-only, default false): after the first plan, a background thread makes the
  start-up damper's lattice answers over its feasible speeds, nearest the start-up speed first
  (log: 'speed lattice of damper ... ready'); a request then is a look-up. A lattice point not made
  yet (another damper, before the thread is done, or without index_ahead) is made by the request
  itself, once (one search, as plan_running's). Worth it for a node that serves requests; an
  experiment's planner plans once (1.5 and 2.0 m/s lie on the lattice: plan_running's own plan).
- tau_rise (double, s, >= 0, read-only; default 0): the hip torque's rise time after touchdown
  (the model's torque profile); an atlas of another tau_rise is continued to it.
- robot.hip_speed_limit, robot.hip_torque_limit, robot.friction, robot.leg_mass, robot.rim_mass,
  robot.leg_width, robot.leg_bar_width (read-only, config/robot.yaml) and ground_friction
  (read-only, default 1.0 as config/sim.yaml): the robot's limits; a plan must keep the hip
  speed and torque over the whole leg cycle within them (refusal: 'exceeds_robot_limits', naming
  the binding limit); friction demand is reported.
- criterion (read-only): 'robust' (largest stability margin), 'similar_ics' (the touchdown
  state closest to the other leg settings' at the speed, the paper's choice) or 'anchor' (the plan
  whose robot run the anchor model predicts closest to the request and to its own flight
  fraction, tdrslip_core.planning.anchor_selection) or 'anchor_similar_ics' (similar ICs among the
  anchor-good points); /plan/summary then adds anchor_robot_speed_mps,
  anchor_robot_flight_fraction, anchor_goal_ratio, anchor_inside).
- anchor (path; default the installed config/anchor.yaml next to robot.yaml, `tdrslip anchor
  identify`): the anchor model of those criteria, loaded at start-up when that is the criterion
  (a bad file stops the node naming it). Settable: a new file is checked and used from the next
  request on; a bad one is refused naming it, and the model in use stays.
The initial speed and damper are planned at start-up; infeasible: exit 2 naming ``speed`` (after an
atlas build: the summary's state 'failed' with that reason).

Latency and responsiveness (figures: docs/decisions.md, Issue 16): planning runs inside the
set-parameters callback, so a change is atomic: the parameter takes its new value only once its
plan is published. One request is planned at a time (a lock held through the on-set callback); a request
that arrives meanwhile is refused at once with a reason ("busy planning ...") instead of waiting,
so no executor thread waits on the lock. The parameter services sit in a reentrant callback group
of a MultiThreadedExecutor, so get/list/describe_parameters answer while a plan is being computed,
and the latched plan topics are served by the middleware throughout. Any error while planning is
a refusal with its reason; the node keeps its plan and keeps serving. SIGINT and SIGTERM end the
node with exit 0 at any moment, also during a search (see `main`).
"""

from __future__ import annotations

import gc
import hashlib
import math
import os
import pickle
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import rclpy
import rclpy.exceptions
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_service import ParameterService
from std_msgs.msg import Float64MultiArray
from trajectory_msgs.msg import JointTrajectory

from hexapod_sim_node.robot_model import LegGeometry
from tdrslip_core.damper import DAMPER_PRESETS, DamperError, resolve_damper
from tdrslip_core.maps.atlas import Atlas, AtlasError
from tdrslip_core.model.params import RobotParams
from tdrslip_core.planning.anchor import AnchorError, AnchorSet
from tdrslip_core.planning.gait import GaitError, plan_from_fixed_point
from tdrslip_core.planning.planner import (
    ANCHOR_CRITERIA,
    CRITERIA,
    Plan,
    RobotLimits,
    robustness,
    similar_ics_dampers,
)
from tdrslip_core.planning.planner_index import LATTICE_CRITERIA, PlannerIndex
from tdrslip_ros.cli import CliError
from tdrslip_ros.cli.anchor import default_path as default_anchor_path
from tdrslip_ros.cli.anchor import load_model as load_anchor_model
from tdrslip_ros.cli.plan import DEFAULT_GROUND_FRICTION, robot_limits
from tdrslip_ros.graph import (
    LATCHED_QOS,
    PLANNER_NODE,
    PREDICTION_TOPIC,
    SUMMARY_NAME,
    SUMMARY_TOPIC,
    TRAJECTORY_TOPIC,
)
from tdrslip_ros.io import params_files
from tdrslip_ros.nodes import spinning
from tdrslip_ros.nodes.plan_msgs import limits_values, make_plan_messages
from tdrslip_ros.orchestration import atlas_cache
from tdrslip_ros.orchestration.experiment import INDEX_CACHE_ENV
from tdrslip_ros.orchestration.zygote import die_with

NODE_NAME = PLANNER_NODE
EXIT_BAD_PARAMS = params_files.EXIT_BAD_PARAMS
DEFAULT_SPEED = 1.5
DEFAULT_DAMPER = '1M'
EXECUTOR_THREADS = 4
#: How often the node looks whether its atlas build has ended (s).
BUILD_POLL_S = 0.5

#: robot.<name>: (default, low, high, description); doubles, read-only, ranges closed.
ROBOT_PARAMETERS: dict[str, tuple[float, float, float, str]] = {
    'mass': (2.9, 0.01, 1000.0, 'whole robot mass [kg]'),
    'leg_l': (0.111, 1e-3, 10.0, 'hip to passive joint, the upper beam [m]'),
    'leg_r': (0.070, 1e-3, 10.0, 'rim radius [m]'),
    'phi0_deg': (60.0, 0.1, 179.9, 'rest angle of the passive joint [deg]'),
    'k_t': (7.0, 1e-3, 1e4, 'torsional spring per leg [N m/rad]'),
    # The robot's limits the plan must respect (tdrslip_core.planning.planner.RobotLimits).
    'hip_speed_limit': (40.0, 1e-3, 1e4, 'hip motor no-load speed [rad/s]'),
    'hip_torque_limit': (6.0, 1e-3, 1e4, 'hip motor stall torque [N m]'),
    'friction': (0.9, 1e-3, 100.0, "rim friction coefficient (times the ground's)"),
    'leg_mass': (0.26, 1e-4, 100.0, 'mass of one leg [kg]'),
    'rim_mass': (0.18, 1e-4, 100.0, 'mass of the rim of one leg [kg]'),
    'leg_width': (0.030, 1e-4, 10.0, 'rim width [m]'),
    'leg_bar_width': (0.018, 1e-4, 10.0, 'beam width [m]'),
}
REQUEST_PARAMETERS = ('speed', 'damper')
ROBOT_DAMPER = 'robot.damper'  # config/robot.yaml's leg setting, which the simulator uses


class _IndexPickler(pickle.Pickler):
    """Pickles a PlannerIndex with its locks as new, unlocked ones: a lock's state means nothing in
    another process, and the index is stored before any other thread uses it."""

    _LOCKS = (type(threading.Lock()), type(threading.RLock()))

    def reducer_override(self, obj: Any) -> Any:
        if isinstance(obj, self._LOCKS[1]):
            return threading.RLock, ()
        if isinstance(obj, self._LOCKS[0]):
            return threading.Lock, ()
        return NotImplemented


class StartupError(Exception):
    """The node cannot start: the message is one line naming the parameter or file."""


def _ranges(intervals: Sequence[tuple[float, float]]) -> str:
    return ', '.join(f'{lo:.3f}-{hi:.3f}' for lo, hi in intervals) + ' m/s'


def _num(x: float) -> str:
    """Shortest round-trip text of a number (numpy scalars too)."""
    return repr(float(x))


def _damper_label(value: Any) -> str:
    return value if isinstance(value, str) else f'{float(value):g}'


class PlannerNode(Node):
    """Plans on every accepted speed/damper change and keeps the newest plan latched."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, start_parameter_services=False, **kwargs)
        self._lock = threading.Lock()  # one set request planned at a time
        self._serving = False
        self._plan_id = 0
        self._planning: str | None = None  # the request being planned, for a busy refusal
        self._plan: Plan | None = None
        self._damper: Any = None  # the damper parameter value of the plan in use
        self._feasible: dict[float, tuple[tuple[float, float], ...]] = {}  # c_t -> intervals (m/s)

        self.add_on_set_parameters_callback(self._on_set)
        for name, (default, low, high, text) in ROBOT_PARAMETERS.items():
            self.declare_parameter(f'robot.{name}', default, ParameterDescriptor(
                description=text, read_only=True,
                floating_point_range=[FloatingPointRange(from_value=low, to_value=high)]))
        self.declare_parameter(ROBOT_DAMPER, DEFAULT_DAMPER, ParameterDescriptor(
            dynamic_typing=True, read_only=True,
            description='the legs\' damper setting in the simulator (config/robot.yaml); the default '
                        'of damper'))
        # Dynamic typing: `ros2 param set /planner speed 2` sends an integer; the callback checks it.
        self.declare_parameter('speed', DEFAULT_SPEED, ParameterDescriptor(
            dynamic_typing=True,
            description='requested average forward speed [m/s], a number > 0; a request outside the '
                        'feasible range of the damper is refused with that range'))
        self._robot_damper = self.get_parameter(ROBOT_DAMPER).value
        self.declare_parameter('damper', self._robot_damper, ParameterDescriptor(
            dynamic_typing=True,
            description=f'leg damper: one of {", ".join(DAMPER_PRESETS)} or a c_t >= 0 [N m s/rad per '
                        f'leg] (string or number); default {ROBOT_DAMPER}'))
        self.declare_parameter('ground_friction', DEFAULT_GROUND_FRICTION, ParameterDescriptor(
            description="the ground's friction factor (config/sim.yaml), times robot.friction",
            read_only=True, floating_point_range=[FloatingPointRange(from_value=1e-3, to_value=100.0)]))
        self.declare_parameter('criterion', 'robust', ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING, read_only=True,
            description=f'which feasible stable fixed point: {" | ".join(CRITERIA)}'))
        self.declare_parameter('atlas', '', ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING, read_only=True,
            description="fixed-point atlas file (tdrslip atlas); '' = this robot's cached atlas, built on "
                        'first use (about a minute)'))
        # Off by default: an experiment's planner gets no requests, and the thread (it holds the GIL
        # in the compiled kernel, so it cannot be niced without stalling the parameter services)
        # would take a core from the simulator for a minute.
        self.declare_parameter('index_ahead', False, ParameterDescriptor(
            type=ParameterType.PARAMETER_BOOL, read_only=True,
            description="after the first plan, make the start-up damper's answers on the speed lattice "
                        '(PlannerIndex.precompute) in a background thread, so requests are look-ups'))
        self.declare_parameter('tau_rise', 0.0, ParameterDescriptor(
            type=ParameterType.PARAMETER_DOUBLE, read_only=True,
            description='hip torque rise time after touchdown [s], C1 smoothstep from 0 to the planned '
                        'torque; 0 = full torque at touchdown',
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=1.0)]))
        self._tau_rise = float(self.get_parameter('tau_rise').value)
        self.declare_parameter('anchor', str(default_anchor_path()), ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING,
            description="anchor model file (tdrslip anchor identify) of criterion 'anchor'; a new "
                        'file is used from the next request on'))
        self._anchor: AnchorSet | None = None

        self._robot = self._robot_params()
        self._limits = self._robot_limits()
        self._criterion = str(self.get_parameter('criterion').value)
        if self._criterion not in CRITERIA:
            msg = f"parameter 'criterion' = {self._criterion!r} must be one of {', '.join(CRITERIA)}"
            raise StartupError(msg)
        if self._criterion in ANCHOR_CRITERIA:
            anchor_path = str(self.get_parameter('anchor').value)
            try:
                self._anchor = self._load_anchor(anchor_path)
            except (AnchorError, CliError) as exc:
                raise StartupError(f"parameter 'anchor': {exc}") from None
        path = str(self.get_parameter('atlas').value)
        self._atlas_path = path
        self._index: PlannerIndex | None = None
        self._index_file: Path | None = None
        self._ahead: threading.Thread | None = None
        # id(fixed point) -> (the fixed point, its ModelPlan and prediction): a lattice answer's
        # stride sampled once (plan_from_fixed_point, ~5 ms), not per request. The fixed point is
        # kept with it, so its id is not reused.
        self._strides: dict[int, tuple[Any, Any, Any]] = {}
        self._built: dict[int, tuple[Any, Any, Any, Any]] = {}  # id(fixed point) -> it and its messages
        self._stopping = threading.Event()
        self._builder: subprocess.Popen[bytes] | None = None
        self._build_error = ''
        if path:
            atlas: Atlas | None = self._load_atlas(path)
        else:
            atlas = self._cached_atlas()

        self._speed = float(self.get_parameter('speed').value)
        damper = self.get_parameter('damper').value
        bound = self._bound(damper)
        if bound:
            raise StartupError(f"parameter 'damper': {bound}")
        self._warn_damper(damper)
        self._pub_traj = self.create_publisher(JointTrajectory, TRAJECTORY_TOPIC, LATCHED_QOS)
        self._pub_summary = self.create_publisher(DiagnosticStatus, SUMMARY_TOPIC, LATCHED_QOS)
        self._pub_pred = self.create_publisher(Float64MultiArray, PREDICTION_TOPIC, LATCHED_QOS)
        if atlas is not None:
            self._serve_first(atlas, damper)
        else:
            self._start_build()

        # The parameter services in a reentrant group, so reads answer during a long plan.
        group = ReentrantCallbackGroup()
        default_group = self._default_callback_group
        # rclpy annotates the default group as mutually exclusive; any CallbackGroup serves.
        self._default_callback_group = group  # type: ignore[assignment]
        try:
            self._parameter_service = ParameterService(self)
        finally:
            self._default_callback_group = default_group
        self._serving = True

    def _serve_first(self, atlas: Atlas, damper: Any) -> None:
        """Index the atlas, plan the start-up request and publish it; StartupError naming the
        parameter when there is no plan."""
        t0 = time.perf_counter()
        self._index = self._make_index(atlas)
        speed = self._speed
        try:
            plan = self._plan_for(speed, damper)
        except (ValueError, ArithmeticError) as exc:
            msg = f"parameters 'speed' = {speed!r}, 'damper' = {damper!r}: planning failed: {exc}"
            raise StartupError(msg) from None
        self._remember(plan, damper)
        self._store_index()
        if not plan.ok:
            msg = f"parameter 'speed' = {speed!r} m/s: {self._refusal(plan)}"
            raise StartupError(msg)
        try:
            self._publish(plan, damper, time.perf_counter() - t0)
        except GaitError as exc:
            msg = f"parameter 'speed' = {speed!r} m/s: {exc}"
            raise StartupError(msg) from None
        if self.get_parameter('index_ahead').value:
            self._ahead = threading.Thread(target=self._precompute, args=(damper, speed),
                                           name='planner_index_ahead', daemon=True)
            self._ahead.start()

    def _precompute(self, damper: Any, speed: float) -> None:
        """The start-up damper's speed lattice, nearest the start-up speed first (a request meanwhile
        makes its own lattice points: never waits for this thread)."""
        assert self._index is not None
        t0 = time.perf_counter()
        try:
            made = self._index.precompute(damper, self._criterion, near_mps=speed,
                                          stop=self._stopping.is_set)
            for plan in self._index.lattice_plans(damper, self._criterion):
                if self._stopping.is_set():
                    break
                if plan.ok:
                    self._stride_of(plan)
        except Exception as exc:  # requests still make their lattice points themselves
            self.get_logger().error(f'speed lattice of damper {_damper_label(damper)} failed: '
                                    f'{type(exc).__name__}: {exc}')
            return
        # The lattice's objects (~200k: plans, strides, messages) stay: keep them out of the
        # garbage collector's full passes, which otherwise stall a request by tens of ms.
        gc.freeze()
        if not self._stopping.is_set():
            self.get_logger().info(f'speed lattice of damper {_damper_label(damper)} ready: {made} '
                                   f'speeds made ahead in {time.perf_counter() - t0:.1f} s')

    @property
    def precomputing(self) -> bool:
        """The background thread of index_ahead is still making lattice points."""
        return self._ahead is not None and self._ahead.is_alive()

    # ------------------------------------------------------------------ no atlas: build one

    def _cached_atlas(self) -> Atlas | None:
        """This robot's atlas from the cache (tdrslip_ros.orchestration.atlas_cache), or None to build it."""
        try:
            atlas, cache = atlas_cache.load_cached(self._robot.to_model())
        except AtlasError as exc:
            msg = f"parameter 'atlas' = '': {exc}"
            raise StartupError(msg) from None
        self._atlas_path = str(cache)
        if atlas is not None:
            self.get_logger().info(f'atlas {cache} (cached for this robot): {len(atlas.points)} fixed points')
        return atlas

    def _start_build(self) -> None:
        """Serve at once and build this robot's atlas in a child process (resumable; it ends with
        the node: parent-death signal); requests are refused until the first plan is published."""
        model = self._robot.to_model()
        cmd = [sys.executable, '-m', 'tdrslip_ros.orchestration.atlas_cache', self._atlas_path,
               *(repr(float(getattr(model, k))) for k in atlas_cache.MODEL_KEYS)]
        self._build_t0 = time.monotonic()
        # A session of its own: ending it ends its worker processes (orchestration.atlas_cache.main).
        self._builder = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, start_new_session=True,
                                         preexec_fn=die_with(os.getpid()))
        self.get_logger().warning(
            f'no atlas for this robot yet: building {self._atlas_path} (about a minute on 2 cores); '
            'requests are refused until the first plan is published on ' + SUMMARY_TOPIC)
        self._publish_status(DiagnosticStatus.WARN, f'planning: building the atlas {self._atlas_path}')
        # Steady time: with use_sim_time nothing may publish /clock before there is a plan.
        self._build_timer = self.create_timer(BUILD_POLL_S, self._poll_build,
                                              clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _publish_status(self, level: bytes, message: str) -> None:
        """A summary without a plan (plan_id 0): what the planner is doing instead."""
        values = {'plan_id': '0', 'state': 'planning' if level == DiagnosticStatus.WARN else 'failed',
                  'atlas': self._atlas_path}
        self._pub_summary.publish(DiagnosticStatus(
            level=level, name=SUMMARY_NAME, message=message,
            values=[KeyValue(key=k, value=v) for k, v in values.items()]))

    def _poll_build(self) -> None:
        assert self._builder is not None
        code = self._builder.poll()
        if code is None or not self._lock.acquire(blocking=False):
            return
        try:
            self._build_timer.cancel()
            self._planning = 'the first plan from the new atlas'
            self._finish_build(code)
        finally:
            self._planning = None
            self._lock.release()

    def _finish_build(self, code: int) -> None:
        took = time.monotonic() - self._build_t0
        if code != 0:
            self._build_error = f'building the atlas {self._atlas_path} failed (exit {code}, see the log)'
            self.get_logger().error(self._build_error)
            self._publish_status(DiagnosticStatus.ERROR, self._build_error)
            return
        try:
            atlas = self._cached_atlas()
            if atlas is None:
                raise AtlasError(f'{self._atlas_path}: not written by the build')
            self._serve_first(atlas, self.get_parameter('damper').value)
        except (StartupError, AtlasError) as exc:
            self._build_error = f'after building the atlas: {exc}'
            self.get_logger().error(self._build_error)
            self._publish_status(DiagnosticStatus.ERROR, self._build_error)
            return
        self.get_logger().info(f'atlas {self._atlas_path} built in {took:.1f} s')

    def _waiting(self) -> str:
        """Why there is no plan to serve yet ('' when there is one)."""
        if self._plan is not None:
            return ''
        if self._build_error:
            return f'the planner has no plan: {self._build_error}'
        return (f'the planner is building the atlas for this robot ({self._atlas_path}, '
                f'{time.monotonic() - self._build_t0:.0f} s so far); send it again once {SUMMARY_TOPIC} '
                'shows plan_id 1')

    # ------------------------------------------------------------------ start-up

    def _robot_params(self) -> RobotParams:
        p = {name: float(self.get_parameter(f'robot.{name}').value) for name in ROBOT_PARAMETERS}
        phi0 = math.radians(p['phi0_deg'])
        try:
            return RobotParams(mass=p['mass'], l0=p['leg_l'] + p['leg_r'] * (1.0 - math.cos(phi0)),
                               r=p['leg_r'], phi0=phi0, k_t=p['k_t'], c_t=0.0, tau=0.0)
        except ValueError as exc:
            msg = f'parameters robot.leg_l, robot.leg_r, robot.phi0_deg: {exc}'
            raise StartupError(msg) from None

    def _robot_limits(self) -> RobotLimits:
        p = {name: float(self.get_parameter(f'robot.{name}').value) for name in ROBOT_PARAMETERS}
        leg = LegGeometry(leg_l=p['leg_l'], leg_r=p['leg_r'], leg_width=p['leg_width'],
                          leg_bar_width=p['leg_bar_width'], phi0_deg=p['phi0_deg'], leg_mass=p['leg_mass'],
                          rim_mass=p['rim_mass'])
        if leg.rim_mass >= leg.leg_mass:
            msg = f"parameter 'robot.rim_mass' = {leg.rim_mass!r} kg must be below robot.leg_mass"
            raise StartupError(msg)
        limits: RobotLimits = robot_limits(
            leg=leg, hip_speed_limit=p['hip_speed_limit'], hip_torque_limit=p['hip_torque_limit'],
            friction=p['friction'], ground_friction=float(self.get_parameter('ground_friction').value))
        return limits

    def _make_index(self, atlas: Atlas) -> PlannerIndex:
        """The atlas indexed by damper for this robot, limits and tau_rise (the presets at once)."""
        t0 = time.perf_counter()
        # Ahead: the start-up damper (and the similar-ICs leg settings); any other damper at its first
        # request, so start-up costs one damper's part (each is seconds on a loaded machine). An
        # atlas of another robot is not used (each damper is searched afresh): nothing ahead.
        damper = self.get_parameter('damper').value
        similar = self._criterion in ('similar_ics', 'anchor_similar_ics')
        ahead = similar_ics_dampers(damper) if similar else (damper,)
        if atlas_cache.matches(atlas, self._robot.to_model()):
            ahead = ()
        self._index_file = self._index_cache_file(ahead)
        if self._index_file is not None and self._index_file.is_file():
            try:
                with self._index_file.open('rb') as f:
                    cached = pickle.load(f)
                if isinstance(cached, PlannerIndex):
                    self.get_logger().info(f'atlas index from {self._index_file} in '
                                           f'{time.perf_counter() - t0:.2f} s')
                    return cached
            except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
                self.get_logger().warning(f'atlas index {self._index_file} unreadable ({exc}): '
                                          'indexing afresh')
        index = PlannerIndex(self._robot, atlas, limits=self._limits, tau_rise=self._tau_rise,
                             dampers=ahead)
        self.get_logger().info(f'atlas indexed by damper in {time.perf_counter() - t0:.2f} s')
        return index

    def _index_cache_file(self, ahead: Sequence[Any]) -> Path | None:
        """Where this start's index is shared ($TDRSLIP_PLANNER_INDEX_CACHE: a private directory the
        campaign makes for its own runs; unset: every start indexes afresh), keyed by everything the
        index depends on: the atlas file's bytes, the robot, its limits, tau_rise, the dampers indexed
        ahead and the model code (tdrslip_core's sources), so a file found there is this very index."""
        directory = os.environ.get(INDEX_CACHE_ENV, '')
        if not directory or not self._atlas_path:
            return None
        import tdrslip_core

        h = hashlib.sha256()
        try:
            h.update(Path(self._atlas_path).read_bytes())
            for source in sorted(Path(tdrslip_core.__file__).parent.rglob('*.py')):
                h.update(source.read_bytes())
        except OSError:
            return None
        h.update(repr((self._robot, self._limits, self._tau_rise, tuple(map(repr, ahead)))).encode())
        return Path(directory) / f'planner-index-{h.hexdigest()[:24]}.pickle'

    def _store_index(self) -> None:
        """Share the index, with its searches for the start-up request, for the next start with the
        same inputs (`_index_cache_file`); written whole or not at all."""
        target = self._index_file
        if target is None or self._index is None:
            return
        tmp = target.with_name(f'{target.name}.{os.getpid()}.tmp')
        try:
            with tmp.open('wb') as f:
                _IndexPickler(f, protocol=pickle.HIGHEST_PROTOCOL).dump(self._index)
            os.replace(tmp, target)
        except (OSError, pickle.PicklingError, TypeError, AttributeError) as exc:  # e.g. a lock inside
            self.get_logger().warning(f'atlas index not shared ({exc})')
            tmp.unlink(missing_ok=True)

    def _plan_for(self, speed: float, damper: Any) -> Plan:
        assert self._index is not None
        return self._index.plan(speed, damper, self._criterion, anchor=self._anchor)

    @staticmethod
    def _load_anchor(path: str) -> AnchorSet:
        """The anchor model file; AnchorError / CliError name the file."""
        if not path:
            msg = "'' is not an anchor model file"
            raise AnchorError(msg)
        model: AnchorSet = load_anchor_model(Path(path))
        return model

    def _load_atlas(self, path: str) -> Atlas:
        try:
            atlas = Atlas.load(Path(path))
        except AtlasError as exc:
            msg = f"parameter 'atlas': {exc}"
            raise StartupError(msg) from None
        mismatch = atlas_cache.matches(atlas, self._robot.to_model())
        if mismatch:
            self.get_logger().warning(
                f'atlas {path} was made for another robot ({", ".join(mismatch)} differ from robot.*): '
                'the planner may not use it and then searches afresh')
        self.get_logger().info(f'atlas {path}: {len(atlas.points)} fixed points')
        return atlas

    # ------------------------------------------------------------------ requests

    def _on_set(self, params: list[Parameter]) -> SetParametersResult:
        """Validate every parameter; once serving, plan a speed/damper request (atomically). Any
        error becomes a refusal with its reason: an exception here would leave the client unanswered."""
        try:
            return self._on_set_checked(params)
        except Exception as exc:
            if not self._serving:
                raise
            reason = f'request refused: {type(exc).__name__}: {exc}'
            self.get_logger().error(reason)
            return SetParametersResult(successful=False, reason=reason)

    def _on_set_checked(self, params: list[Parameter]) -> SetParametersResult:
        values = {p.name: p.value for p in params}  # robot.*: type and range checked by rclpy
        for name in ('damper', ROBOT_DAMPER):
            damper = values.get(name, '')
            if isinstance(damper, bool) or not isinstance(damper, (str, int, float)):
                return SetParametersResult(successful=False, reason=(
                    f"parameter '{name}' = {damper!r} must be one of {', '.join(DAMPER_PRESETS)} or a "
                    'c_t >= 0 N m s/rad'))
        if not self._serving:
            return self._check_request(values)
        if 'anchor' in values:
            try:
                anchor = self._load_anchor(str(values['anchor']))
            except (AnchorError, CliError) as exc:
                reason = f"parameter 'anchor': {exc}; the anchor model in use stays"
                self.get_logger().warning(f'refused: {reason}')
                return SetParametersResult(successful=False, reason=reason)
            if any(name in values for name in REQUEST_PARAMETERS):
                return SetParametersResult(successful=False, reason=(
                    "parameter 'anchor': set it on its own, not with speed or damper"))
            self._anchor = anchor
            return SetParametersResult(successful=True)
        if not any(name in values for name in REQUEST_PARAMETERS):
            return SetParametersResult(successful=True)
        check = self._check_request(values)  # cheap checks first, whether busy or not
        if not check.successful:
            reason = f'{check.reason}{self._known_ranges(values.get("damper", self._damper))}; {self._keep()}'
            self.get_logger().warning(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        waiting = self._waiting()
        if waiting:
            asked = ', '.join(f'{k!r} = {values[k]!r}' for k in REQUEST_PARAMETERS if k in values)
            reason = f'parameter {asked}: refused, {waiting}'
            self.get_logger().warning(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        # Never wait for another request: a waiting set request would hold an executor thread,
        # and enough of them would leave none for get_parameters.
        if not self._lock.acquire(blocking=False):
            asked = ', '.join(f'{k!r} = {values[k]!r}' for k in REQUEST_PARAMETERS if k in values)
            reason = (f'parameter {asked}: refused, the planner is busy planning {self._planning}; '
                      f'send it again once that is answered')
            self.get_logger().warning(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        # Released here, not in a post-set callback: rclpy skips those when it refuses the set
        # after the callbacks, and a lock held forever would refuse every later request as busy.
        try:
            self._planning = ', '.join(f'{k} {values[k]!r}' for k in REQUEST_PARAMETERS if k in values)
            return self._request(values)
        finally:
            self._planning = None
            self._lock.release()

    def destroy_node(self) -> None:
        """Also end an atlas build still running (its journal keeps the finished cells) and the
        index_ahead thread (after its current lattice point)."""
        self._stopping.set()
        if self._builder is not None and self._builder.poll() is None:
            self._builder.terminate()
            try:
                self._builder.wait(timeout=10.0)
            except subprocess.TimeoutExpired:
                self._builder.kill()
        super().destroy_node()

    @property
    def busy(self) -> bool:
        """A request is being planned."""
        return self._planning is not None

    def _check_request(self, values: dict[str, Any]) -> SetParametersResult:
        """Syntax of speed and damper (start-up: the plan itself comes after declaring)."""
        if 'speed' in values:
            speed = values['speed']
            if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not math.isfinite(speed) \
                    or speed <= 0.0:
                return SetParametersResult(successful=False, reason=(
                    f"parameter 'speed' = {speed!r} m/s must be a finite number > 0"))
        for name in ('damper', ROBOT_DAMPER):
            if name in values:
                try:
                    resolve_damper(values[name])
                except DamperError as exc:
                    return SetParametersResult(successful=False, reason=f"parameter '{name}': {exc}")
        if self._serving and 'damper' in values:
            bound = self._bound(values['damper'])
            if bound:
                return SetParametersResult(successful=False, reason=f"parameter 'damper': {bound}")
        return SetParametersResult(successful=True)

    def _bound(self, damper: Any) -> str:
        """Why a (valid) damper lies beyond the model's meaningful range, or ''."""
        c_t = resolve_damper(damper)
        if c_t <= self._robot.max_c_t:
            return ''
        return (f'c_t = {c_t:g} N m s/rad per leg exceeds {self._robot.max_c_t:.4g}, the largest for '
                f'which the spring can compress within a stance (c_t / k_t up to sqrt(l0 / g); '
                f'tdrslip_core.model.params.MAX_DAMPER_RELAXATION)')

    def _warn_damper(self, damper: Any) -> None:
        """The planner plans for `damper`, the simulator runs robot.damper: say so when they differ."""
        try:
            same = resolve_damper(damper) == resolve_damper(self._robot_damper)
        except DamperError:
            same = False
        if not same:
            self.get_logger().warning(
                f'damper {_damper_label(damper)} differs from {ROBOT_DAMPER} '
                f'{_damper_label(self._robot_damper)} that the simulator uses: plans are made for legs '
                'the robot does not have')

    def _request(self, values: dict[str, Any]) -> SetParametersResult:
        assert self._plan is not None
        damper = values.get('damper', self._damper)
        keep = self._keep()
        speed = float(values.get('speed', self._plan.speed_mps))
        t0 = time.perf_counter()
        try:
            plan = self._plan_for(speed, damper)
        except Exception as exc:  # any failure of the search is a refusal, never the node's end
            reason = (f'speed {speed!r} m/s with damper {_damper_label(damper)}: planning failed '
                      f'({type(exc).__name__}: {exc}); {keep}')
            self.get_logger().error(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        self._remember(plan, damper)
        if not plan.ok:
            asked = ', '.join(f'{k!r} = {values[k]!r}' for k in REQUEST_PARAMETERS if k in values)
            reason = f'parameter {asked}: {self._refusal(plan)}; {keep}'
            self.get_logger().warning(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        try:
            self._publish(plan, damper, time.perf_counter() - t0)
        except (GaitError, ValueError, ArithmeticError) as exc:
            reason = f'speed {speed!r} m/s with damper {_damper_label(damper)}: {exc}; {keep}'
            self.get_logger().error(f'refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        if 'damper' in values:
            self._warn_damper(damper)
        return SetParametersResult(successful=True)

    def _keep(self) -> str:
        if self._plan is None:
            return 'no plan is in use yet'
        return f'plan {self._plan_id} ({self._plan.speed_mps:g} m/s, damper {self._plan.damper}) stays in use'

    def _remember(self, plan: Plan, damper: Any) -> None:
        self._feasible[resolve_damper(damper)] = plan.feasible_intervals_mps

    def _known_ranges(self, damper: Any) -> str:
        if damper is None:
            return ''
        try:
            intervals = self._feasible.get(resolve_damper(damper))
        except DamperError:
            return ''
        if intervals is None:
            return ''
        if not intervals:
            return f'; no stable running with damper {_damper_label(damper)}'
        return f'; feasible speed range with damper {_damper_label(damper)}: {_ranges(intervals)}'

    @staticmethod
    def _refusal(plan: Plan) -> str:
        if plan.reason == 'exceeds_robot_limits':
            return f'{plan.message} ({plan.reason})'
        if plan.feasible_intervals_mps:
            return (f'no stable fixed point runs at {plan.speed_mps:g} m/s with damper {plan.damper} '
                    f'({plan.reason}); feasible speed range with damper {plan.damper}: '
                    f'{_ranges(plan.feasible_intervals_mps)}')
        return f'{plan.message} ({plan.reason}): no feasible speed range with damper {plan.damper}'

    # ------------------------------------------------------------------ publishing

    def _stride_of(self, plan: Plan) -> tuple[Any, Any]:
        """The plan's ModelPlan (plan_id 0) and prediction, made once per fixed point."""
        fp = plan.fixed_point
        assert fp is not None
        got = self._strides.get(id(fp))
        if got is None or got[0] is not fp:
            model_plan, prediction = plan_from_fixed_point(fp, plan.robot, plan_id=0,
                                                           recirculation_shape=plan.recirculation_shape)
            if self._criterion not in LATTICE_CRITERIA:  # a new fixed point every request
                return model_plan, prediction
            got = self._strides.setdefault(id(fp), (fp, model_plan, prediction))
        return got[1], got[2]

    def _messages(self, plan: Plan, model_plan: Any, prediction: Any, extra: dict[str, str]
                  ) -> tuple[JointTrajectory, DiagnosticStatus, Float64MultiArray]:
        """make_plan_messages, with a lattice answer's trajectory and prediction built once (~2 ms
        of Python for 201 points): a later request for it gets them and a summary with its own
        plan_id and extra values (the stamp is set by the caller)."""
        fp = plan.fixed_point
        got = self._built.get(id(fp))
        if got is None or got[0] is not fp:
            traj, summary, pred = make_plan_messages(model_plan, prediction, extra)
            if self._criterion in LATTICE_CRITERIA:
                self._built[id(fp)] = (fp, traj, summary, pred)
            return traj, summary, pred
        _, traj, old, pred = got
        values = {kv.key: kv.value for kv in old.values}
        values.update(extra)
        old_id = values['plan_id']
        values['plan_id'] = str(model_plan.plan_id)
        text = old.message.replace(f'plan {old_id}:', f'plan {model_plan.plan_id}:', 1)
        summary = DiagnosticStatus(level=old.level, name=old.name, message=text, hardware_id=old.hardware_id,
                                   values=[KeyValue(key=k, value=v) for k, v in values.items()])
        return traj, summary, pred

    def _publish(self, plan: Plan, damper: Any, seconds: float) -> None:
        fp = plan.fixed_point
        assert fp is not None
        model_plan, prediction = self._stride_of(plan)
        model_plan = replace(model_plan, plan_id=self._plan_id + 1)
        self._plan_id += 1
        m = fp.params
        extra = {
            'speed_mps': _num(plan.speed_mps),
            'average_speed_mps': _num(plan.average_speed_mps),
            'solved_speed_mps': _num(plan.solved_speed_mps or plan.speed_mps),
            'stability': fp.stability,
            'robustness': _num(robustness(fp)),
            'eigenvalues': ' '.join(repr(complex(e)) for e in fp.eigenvalues),
            'eigenvalue_abs': ' '.join(_num(abs(e)) for e in fp.eigenvalues),
            'v_star': _num(fp.v),
            'v_star_mps': _num(fp.v * plan.robot.speed_scale),
            'alpha_star_deg': _num(math.degrees(fp.alpha)),
            'alpha_star_rad': _num(fp.alpha),
            'beta_rad': _num(fp.beta),
            'tau': _num(m.tau),
            'model_tau_rise': _num(m.tau_rise),
            'model_l': _num(m.l),
            'model_r': _num(m.r),
            'model_phi0_rad': _num(m.phi0),
            'model_k': _num(m.k),
            'model_c': _num(m.c),
            'residual': _num(fp.residual),
            'damper': plan.damper,
            'c_t_per_leg_nms': _num(plan.robot.c_t),
            'feasible_speeds_mps': _ranges(plan.feasible_intervals_mps),
            'atlas': self._atlas_path,
            'criterion': plan.criterion,
            **(limits_values(plan.limits) if plan.limits is not None else {}),
            **(_anchor_values(plan) if plan.anchor is not None else {}),
        }
        traj, summary, pred = self._messages(plan, model_plan, prediction, extra)
        traj.header.stamp = self.get_clock().now().to_msg()
        self._pub_traj.publish(traj)
        self._pub_pred.publish(pred)
        self._pub_summary.publish(summary)
        self._plan, self._damper = plan, damper
        self.get_logger().info(
            f'plan {self._plan_id}: {plan.speed_mps:g} m/s with damper {plan.damper}, beta '
            f'{math.degrees(fp.beta):.2f} deg, tau~ {m.tau:.4g}, {fp.stability}, max|lambda| '
            f'{max(abs(e) for e in fp.eigenvalues):.3f}, period {plan.period_s * 1e3:.1f} ms '
            f'(planned in {seconds:.2f} s)')


def _anchor_values(plan: Plan) -> dict[str, str]:
    """Criterion 'anchor': what the model predicts the robot does with the plan."""
    a = plan.anchor
    assert a is not None
    return {'anchor_robot_speed_mps': _num(a.robot_speed_mps),
            'anchor_robot_flight_fraction': _num(a.robot_flight_fraction),
            'anchor_plan_flight_fraction': _num(a.plan_flight_fraction),
            'anchor_goal_ratio': _num(a.goal_ratio), 'anchor_inside': str(a.inside).lower()}


def _raise_interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt(signal.Signals(signum).name)


def main(args: list[str] | None = None) -> int:
    """Exit 0 on SIGINT or SIGTERM at any moment: during start-up (the first plan, in this thread)
    the signal raises at once; once serving it is noted and the spin loop ends within
    spinning.SPIN_PERIOD_S. A search in an executor thread cannot be interrupted (numba code) and
    would hold the interpreter's exit until it ends, so the process then leaves with os._exit(0):
    the planner has no file or message that needs a flush."""
    # Python handlers, not rclpy's: rclpy's wake the executor from a C handler and lose SIGINTs
    # while the main thread is blocked in rcl_wait (docs/decisions.md, "Planner signals").
    signal.signal(signal.SIGINT, _raise_interrupt)
    signal.signal(signal.SIGTERM, _raise_interrupt)
    node: PlannerNode | None = None
    busy = False
    try:
        params_files.init(NODE_NAME, args, signals=False)
        try:
            node = PlannerNode()
        except (rclpy.exceptions.ParameterException, StartupError) as exc:
            print(f'{NODE_NAME}: error: {exc}', file=sys.stderr)
            return EXIT_BAD_PARAMS
        spinning.note_stop_signals()
        executor = MultiThreadedExecutor(num_threads=EXECUTOR_THREADS, context=node.context)
        try:
            spinning.spin(node, executor=executor)
        finally:
            busy = node.busy or node.precomputing
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second signal must not interrupt the clean-up
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        if node is not None:
            node._stopping.set()
        if node is not None and not busy:
            node.destroy_node()
        rclpy.try_shutdown()
    if busy:
        if node is not None:
            node.get_logger().info('stopped during a search; leaving without waiting for it')
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)
    return 0


if __name__ == '__main__':
    sys.exit(main())
