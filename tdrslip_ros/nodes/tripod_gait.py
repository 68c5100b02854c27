"""tripod_gait: turns the planner's plan into hip command windows for the simulator.

Run: ``tripod_gait_node --ros-args -p use_sim_time:=true [-p command_dt_s:=0.002 ...]``

The gait itself (schedule, stance and recirculation trajectories, start-up ramp, plan switch)
is `tdrslip_core.planning.gait.TripodGait`, a pure function of the plans and time; this node only
samples it on a fixed sim-time grid and publishes the samples ahead of time, so the motion
does not depend on when messages are delivered.

Subscribes (RELIABLE + TRANSIENT_LOCAL, depth 1; see `tdrslip_ros.nodes.plan_msgs`)
- ``/plan/trajectory`` trajectory_msgs/JointTrajectory and ``/plan/summary``
  diagnostic_msgs/DiagnosticStatus: a plan is taken when both messages of one plan_id are
  there (their CRC matches). A new plan_id is switched to at the first liftoff of tripod A
  after the windows already published (`TripodGait.with_plan`); a malformed plan is logged
  and ignored (the old one stays in use). Without a plan the node publishes nothing.
- ``/clock`` (via use_sim_time, set by the launcher): every time below is sim time.

Publishes
- ``/hip_trajectory`` trajectory_msgs/JointTrajectory (`tdrslip_ros.graph.COMMAND_QOS`: RELIABLE +
  TRANSIENT_LOCAL, KEEP_LAST 10, so a simulator started later still gets the first windows): windows of
  ``window_s`` (rounded to whole ``command_dt_s`` steps) with joint_names 'L1_hip', 'L2_hip',
  'L3_hip', 'R1_hip', 'R2_hip', 'R3_hip'; header.stamp = sim time of point 0; points every
  ``command_dt_s`` at integer multiples of it (sim time 0 and the gait start are on the grid),
  each window's last point is the next window's first; positions (rad, unwrapped), velocities
  (rad/s), effort (feedforward N m). Window i covers [i W, (i + 1) W] and is published when
  sim time reaches i W - ``lead_s`` (a timer at min(lead_s, window_s) / 2 of sim time), i.e.
  one window per window_s of sim time: 4 Hz of sim time with the defaults (500 Hz points).
  When the first plan arrives the node at once publishes every window from the one holding
  the current time through the one holding the gait start (the simulator waits at t = 0
  for a window covering it), at most 9 (the /hip_trajectory history depth - 1) per timer call.
- ``/gait/status`` diagnostic_msgs/DiagnosticStatus (RELIABLE + TRANSIENT_LOCAL, depth 10),
  name 'tripod_gait': plan_id in use, phase (waiting for plan / standing / ramp / running),
  gait start, ramp end, switch times, published horizon, recirculation speed range; sent when
  any of them changes.

Parameters (read-only; a bad value stops the node at start-up naming the parameter, exit 2)
- command_dt_s (0.002): point spacing; window_s (0.25); lead_s (0.1): how far ahead of its
  start a window is sent; ramp_s (2.0): start-up ramp from standing (all q = 0) to running;
  start_duty (0.6 = tdrslip_core.planning.gait.WALK_START_DUTY): the ramp starts as a walk with this duty
  factor so one tripod is always down (with the plan's own timing the simulated robot dropped onto
  recirculating legs; 0.5 s ramps failed even as a walk: hexapod_sim_node/tools/run_offline.py); 0 = off;
  start_delay_s (0.5): sim time of the gait start (later if the first plan arrives later:
  then the first grid time >= arrival + lead_s).
- recirculation (string, RECIRCULATION_DEFAULT): 'phased' times each recirculation against the
  other tripod's stance (tdrslip_core.planning.recirc_phasing, within the robot.* limits below; plans where
  that lowers the recirculating legs' pull on the body); 'phased_ff' also feeds forward the legs'
  inertia and weight torque in recirculation; 'single': one recirculation from liftoff to
  touchdown with effort 0 (the gait before issue 11's anchor mapping).
- robot.* (read-only, config/robot.yaml; the planner node's ROBOT_PARAMETERS): the leg's mass,
  geometry and the hip motor's limits, for the phased recirculation.
Control (``control``, read-only string; issue 15): ``open_loop`` (default, the paper's method: the
plan's trajectories as they are; no /odom subscription, every message as before) or ``stride_feedback``:
the node also subscribes to ``/odom`` (reliable: the simulator's default sensors), measures each model
touchdown (stride speed, heading, lateral offset from the start line) and sets the next stances' landing
angle and torque from `tdrslip_core.planning.control.StrideController` (speed, after the ramp) and a per-side
landing-angle offset (heading, from the gait start): `tdrslip_core.planning.stride_feedback` and
`tdrslip_ros.nodes.stride_feedback` (its parameters: heading_gain, heading_limit_deg, lateral_gain_deg_per_m,
stride_gain, ...). A window is then published only once /odom has reached every touchdown at or before
its start - lead_s (so the run is deterministic); use short windows (e.g. window_s 0.02, lead_s 0.02) so
the decision reaches the next stride. The controller is the first plan's (a later plan switches the
trajectories, not the controller). /gait/status then also carries control, feedback_strides and the
last decision (feedback_beta_deg, feedback_tau, feedback_heading_offset_deg, ...), one message per stride.
While it waits (for a plan, or for sim time to move once it has published) it says so every few
seconds of wall time, with the publisher and subscriber counts. SIGINT and SIGTERM stop it with
exit code 0 at any moment (`tdrslip_ros.nodes.spinning`).
The gait node assumes the robot stands with all hips at q = 0 until the gait starts, and serves
one run per process (sim time is expected to start at 0 and only move forward).
"""

from __future__ import annotations

from tdrslip_ros.nodes import spinning

spinning.note_stop_signals()  # before the slow imports, so a stop signal during start-up exits cleanly

import math
import sys
from typing import Any

import rclpy
import rclpy.exceptions
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from trajectory_msgs.msg import JointTrajectory

from tdrslip_core.planning.gait import (
    WALK_START_DUTY,
    ModelPlan,
    TripodGait,
    recirculation_speed_range,
)
from tdrslip_core.planning.recirc_phasing import RecirculationTiming, describe
from tdrslip_core.planning.stride_feedback import CONTROL_MODES
from tdrslip_ros.graph import (
    COMMAND_QOS,
    COMMAND_TOPIC,
    FEEDBACK_ODOM_QOS,
    GAIT_NODE,
    GAIT_STATUS_TOPIC,
    HIP_JOINTS,
    LATCHED_QOS,
    ODOM_TOPIC,
    STATUS_QOS,
    SUMMARY_TOPIC,
    TRAJECTORY_TOPIC,
)
from tdrslip_ros.io.cdr import joint_trajectory_template
from tdrslip_ros.nodes import stride_feedback
from tdrslip_ros.nodes.plan_msgs import (
    PlanMessageError,
    PlanMismatchError,
    parse_plan,
)

NODE_NAME = GAIT_NODE
EXIT_BAD_PARAMS = 2
WAIT_LOG_PERIOD_S = 5.0  # wall seconds between "waiting for ..." log lines

#: name: (default, low, high, description); all doubles, ranges closed.
PARAMETERS: dict[str, tuple[float, float, float, str]] = {
    'command_dt_s': (0.002, 1e-4, 0.05, 'spacing of the command points [s of sim time]'),
    'window_s': (0.25, 0.01, 10.0, 'length of one /hip_trajectory window [s], rounded to whole steps'),
    'lead_s': (0.1, 0.001, 10.0, 'a window is published this long before its start [s of sim time]'),
    'ramp_s': (2.0, 0.01, 60.0, 'start-up ramp from standing to running [s]'),
    'start_duty': (WALK_START_DUTY, 0.0, 0.95,
                   'duty factor of the walk that starts the ramp (0: no walk, the plan timing throughout)'),
    'start_delay_s': (0.5, 0.0, 3600.0, 'sim time of the gait start [s]'),
}


#: Values of the 'recirculation' parameter.
RECIRCULATION_MODES = ('phased', 'phased_ff', 'single')
# 'single': the phased recirculation made the R-SLIP experiments slower and fall (docs/decisions.md,
# "Issue 11: anchor mapping (session 4)"); it stays available.
RECIRCULATION_DEFAULT = 'single'


class TripodGaitNode(Node):
    """Publishes /hip_trajectory windows of the tripod gait of the newest plan."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        self.add_on_set_parameters_callback(self._validate)
        for name, (default, low, high, text) in PARAMETERS.items():
            self.declare_parameter(name, default, ParameterDescriptor(
                description=text, read_only=True,
                floating_point_range=[FloatingPointRange(from_value=low, to_value=high)]))
        p = {name: float(self.get_parameter(name).value) for name in PARAMETERS}
        self._timing = self._recirculation_timing()
        self._dt_ns = round(p['command_dt_s'] * 1e9)
        self._steps = round(p['window_s'] / p['command_dt_s'])
        if self._steps < 2:
            msg = (f"parameter 'window_s' = {p['window_s']!r}: must be at least 2 x command_dt_s "
                   f"({p['command_dt_s']!r})")
            raise ValueError(msg)
        self._window_ns = self._steps * self._dt_ns
        self._lead_ns = round(p['lead_s'] * 1e9)
        self._ramp_s = p['ramp_s']
        self._start_duty = p['start_duty'] if p['start_duty'] > 0.0 else None
        self._start_delay_ns = self._ceil_grid(round(p['start_delay_s'] * 1e9))
        # -- control mode (issue 15): open_loop is the paper's and leaves every message as before.
        self.declare_parameter('control', 'open_loop', ParameterDescriptor(
            type=ParameterType.PARAMETER_STRING, read_only=True,
            description='open_loop (the paper: the plan as it is) or stride_feedback (heading and speed '
                        'held stride to stride from /odom; tdrslip_ros.nodes.stride_feedback)',
            additional_constraints=' | '.join(CONTROL_MODES)))
        for name, (default, low, high, text) in stride_feedback.FEEDBACK_PARAMETERS.items():
            self.declare_parameter(name, default, ParameterDescriptor(
                description=text, read_only=True,
                floating_point_range=[FloatingPointRange(from_value=low, to_value=high)]))
        self._control = str(self.get_parameter('control').value)
        if self._control not in CONTROL_MODES:
            msg = f"parameter 'control' = {self._control!r}: must be one of {', '.join(CONTROL_MODES)}"
            raise ValueError(msg)
        self._feedback_settings = stride_feedback.settings_from(
            {name: float(self.get_parameter(name).value) for name in stride_feedback.FEEDBACK_PARAMETERS})
        self._feedback: stride_feedback.FeedbackRuntime | None = None
        if self._control == 'stride_feedback':
            from nav_msgs.msg import Odometry

            self.create_subscription(Odometry, ODOM_TOPIC, self._on_odom, FEEDBACK_ODOM_QOS)
        # -- end of the control mode block

        self._traj: JointTrajectory | None = None
        self._summary: DiagnosticStatus | None = None
        self._plan: ModelPlan | None = None
        self._gait: TripodGait | None = None
        self._next_window = 0
        self._windows = 0
        self._owed_ns = 0  # windows through this time are due but not yet sent (see _publish_due)
        self._status_key: tuple[Any, ...] = ()
        self._rejected: tuple[int, str] | None = None

        # Every window has the same points relative to its start: one pre-serialized message, filled
        # per window instead of a Python message of 126 points converted by rclpy.
        self._window_cdr = joint_trajectory_template(
            list(HIP_JOINTS), [j * self._dt_ns for j in range(self._steps + 1)])
        self._pub = self.create_publisher(JointTrajectory, COMMAND_TOPIC, COMMAND_QOS)
        self._pub_status = self.create_publisher(DiagnosticStatus, GAIT_STATUS_TOPIC, STATUS_QOS)
        self.create_subscription(JointTrajectory, TRAJECTORY_TOPIC, self._on_trajectory, LATCHED_QOS)
        self.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, self._on_summary, LATCHED_QOS)
        period = min(p['lead_s'], p['window_s']) / 2.0
        self._timer_ns = round(period * 1e9)
        self.create_timer(period, self._on_timer)
        # Wall time: what the node waits for (a plan, or /clock) may be exactly what stops sim time.
        self._waited_at_ns: int | None = None
        self.create_timer(WAIT_LOG_PERIOD_S, self._log_wait, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(
            f'no plan yet: waiting for {TRAJECTORY_TOPIC} and {SUMMARY_TOPIC}; publishing nothing until then '
            f'(windows of {self._window_ns * 1e-9:g} s, points every {self._dt_ns * 1e-9:g} s, '
            f'{p["lead_s"]:g} s ahead)')
        self._publish_status()

    def _log_wait(self) -> None:
        """Say what the node waits for, every WAIT_LOG_PERIOD_S of wall time while it waits."""
        if self._gait is None:
            self.get_logger().info(
                f'waiting for a plan: {TRAJECTORY_TOPIC} ({self.count_publishers(TRAJECTORY_TOPIC)} '
                f'publishers), {SUMMARY_TOPIC} ({self.count_publishers(SUMMARY_TOPIC)} publishers)')
            return
        now = self._now_ns()
        fb = self._feedback
        if fb is not None and fb.waiting_for_ns is not None:
            got = fb.odom_until_ns
            self.get_logger().info(
                f'stride_feedback: holding the next window until /odom reaches t = '
                f'{fb.waiting_for_ns * 1e-9:.3f} s '
                f'(received until {"nothing" if got is None else f"{got * 1e-9:.3f} s"}; '
                f'{self.count_publishers(ODOM_TOPIC)} publishers: the simulator must offer it reliable)')
        if now == self._waited_at_ns:
            self.get_logger().info(
                f'waiting for sim time to move: /clock ({self.count_publishers("/clock")} publishers) at '
                f't = {now * 1e-9:.3f} s; windows published until '
                f'{self._next_window * self._window_ns * 1e-9:.3f} s to '
                f'{self.count_subscribers(COMMAND_TOPIC)} subscribers of {COMMAND_TOPIC}')
        self._waited_at_ns = now

    # ------------------------------------------------------------------ parameters

    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        for param in params:
            if param.name not in PARAMETERS and param.name not in stride_feedback.FEEDBACK_PARAMETERS:
                continue
            _, low, high, _ = PARAMETERS.get(param.name) or stride_feedback.FEEDBACK_PARAMETERS[param.name]
            value = param.value
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                return SetParametersResult(successful=False,
                                           reason=f'parameter {param.name!r} must be a number, got {value!r}')
            if not math.isfinite(value) or not low <= value <= high:
                return SetParametersResult(
                    successful=False,
                    reason=f'parameter {param.name!r} = {value!r} is outside [{low:g}, {high:g}]')
        return SetParametersResult(successful=True)

    # ------------------------------------------------------------------ time grid

    def _ceil_grid(self, ns: int) -> int:
        return -(-ns // self._dt_ns) * self._dt_ns

    def _now_ns(self) -> int:
        return int(self.get_clock().now().nanoseconds)

    # ------------------------------------------------------------------ plan

    def _on_trajectory(self, msg: JointTrajectory) -> None:
        self._traj = msg
        self._take_plan()

    def _on_summary(self, msg: DiagnosticStatus) -> None:
        self._summary = msg
        self._take_plan()

    def _recirculation_timing(self) -> RecirculationTiming | None:
        """The 'recirculation' parameter and the robot.* limits it uses (None: 'single')."""
        from hexapod_sim_node.robot_model import LegGeometry
        from tdrslip_ros.cli.plan import DEFAULT_GROUND_FRICTION, robot_limits
        from tdrslip_ros.nodes.planner import ROBOT_PARAMETERS

        self.declare_parameter('recirculation', RECIRCULATION_DEFAULT, ParameterDescriptor(
            read_only=True, description=f'recirculation timing, one of {", ".join(RECIRCULATION_MODES)}'))
        for name, (default, low, high, text) in ROBOT_PARAMETERS.items():
            self.declare_parameter(f'robot.{name}', default, ParameterDescriptor(
                description=text, read_only=True,
                floating_point_range=[FloatingPointRange(from_value=low, to_value=high)]))
        mode = self.get_parameter('recirculation').value
        if mode not in RECIRCULATION_MODES:
            msg = f"parameter 'recirculation' = {mode!r} is not one of {', '.join(RECIRCULATION_MODES)}"
            raise ValueError(msg)
        r = {name: float(self.get_parameter(f'robot.{name}').value) for name in ROBOT_PARAMETERS}
        if r['rim_mass'] >= r['leg_mass']:
            msg = f"parameter 'robot.rim_mass' = {r['rim_mass']!r} kg must be below robot.leg_mass"
            raise ValueError(msg)
        if mode == 'single':
            return None
        leg = LegGeometry(leg_l=r['leg_l'], leg_r=r['leg_r'], leg_width=r['leg_width'],
                          leg_bar_width=r['leg_bar_width'], phi0_deg=r['phi0_deg'], leg_mass=r['leg_mass'],
                          rim_mass=r['rim_mass'])
        # Friction plays no part in the recirculation; the planner's default ground factor.
        limits = robot_limits(leg=leg, hip_speed_limit=r['hip_speed_limit'],
                              hip_torque_limit=r['hip_torque_limit'], friction=r['friction'],
                              ground_friction=DEFAULT_GROUND_FRICTION)
        return RecirculationTiming(limits, feedforward=mode == 'phased_ff')

    def _take_plan(self) -> None:
        if self._traj is None or self._summary is None:
            return
        try:
            plan = parse_plan(self._traj, self._summary)
        except PlanMismatchError:
            return  # the other message of the new plan is on its way
        except PlanMessageError as exc:
            key = (id(self._summary), str(exc))
            if self._rejected != key:
                self.get_logger().error(f'ignoring the plan: {exc}')
                self._rejected = key
            return
        if self._plan is not None and plan.plan_id == self._plan.plan_id:
            return
        now = self._now_ns()
        lo, hi = recirculation_speed_range(plan)
        if lo < 0.0:
            self.get_logger().warning(f'plan {plan.plan_id}: the recirculation turns backwards '
                                      f'(lowest rate {lo:.2f} rad/s)')
        if self._gait is None:
            if self._control == 'stride_feedback':
                try:
                    self._feedback = stride_feedback.FeedbackRuntime(
                        {kv.key: kv.value for kv in self._summary.values}, self._feedback_settings,
                        heading_stride_mean=float(self.get_parameter('heading_stride_mean').value) > 0.5)
                except ValueError as exc:
                    self.get_logger().error(f'ignoring the plan: {exc}')
                    return
                if self._feedback.controller_error:
                    self.get_logger().warning(f'stride_feedback: heading only, no speed loop: '
                                              f'{self._feedback.controller_error}')
            start = max(self._start_delay_ns, self._ceil_grid(now + self._lead_ns))
            self._gait = TripodGait(plan, start_s=start * 1e-9, ramp_s=self._ramp_s,
                                    start_duty=self._start_duty, timing=self._timing)
            self._next_window = now // self._window_ns
            self.get_logger().info(f'plan {plan.plan_id}: gait starts at t = {start * 1e-9:.3f} s, '
                                   f'running from {self._gait.ramp_end_s:.3f} s; recirculation '
                                   f'{lo:.1f} to {hi:.1f} rad/s')
        else:
            published = self._next_window * self._window_ns
            self._gait = self._gait.with_plan(plan, not_before_s=max(published, now) * 1e-9)
            switches = self._gait.switch_times
            when = f'switch at t = {switches[-1]:.4f} s' if len(self._gait.plans) > 1 and switches \
                else f'gait restarts at t = {self._gait.start_s:.3f} s'
            self.get_logger().info(f'plan {plan.plan_id}: {when}; recirculation {lo:.1f} to {hi:.1f} rad/s')
        if self._timing is not None:
            self.get_logger().info(f'plan {plan.plan_id}: {describe(self._timing.phasing(plan))}')
        self._plan = plan
        self._publish_due(max(now + self._lead_ns, round(self._gait.start_s * 1e9)))
        self._publish_status()

    # ------------------------------------------------------------------ commands

    def _on_timer(self) -> None:
        # The timer's own grid time (its period from sim time 0), not the clock's latest value: the
        # event-driven executor may fire it after the next /clock message, and the windows and
        # statuses sent must not depend on that.
        now = self._now_ns()
        self._on_time(now - now % self._timer_ns)

    def _on_time(self, now: int) -> None:
        if self._gait is None:
            return
        self._publish_due(now + self._lead_ns)
        self._publish_status(now)

    def _publish_due(self, horizon_ns: int) -> None:
        """Publish every window that starts at or before horizon_ns, at most COMMAND_QOS.depth - 1 in
        one call (the rest at the next timer call): the windows through the gait start, sent at once
        when the first plan arrives, are 26 with 0.02 s windows, and a burst deeper than the
        KEEP_LAST history loses its first windows when they are made in microseconds."""
        horizon_ns = self._owed_ns = max(horizon_ns, self._owed_ns)
        for _ in range(COMMAND_QOS.depth - 1):
            if self._next_window * self._window_ns > horizon_ns:
                return
            if self._feedback is not None and self._gait is not None and not self._feedback.ready(
                    self._next_window * self._window_ns - self._lead_ns, self._gait):
                return  # /odom has not reached a touchdown this window depends on; the timer retries
            self._pub.publish(self._window(self._next_window))
            self._next_window += 1
            self._windows += 1

    def _window(self, i: int) -> bytes:
        """Window i as the CDR bytes of its JointTrajectory (`_window_cdr`: header.stamp = its start,
        points every command_dt_s from there, each with positions, velocities and effort)."""
        assert self._gait is not None
        n0 = i * self._steps
        ns = [(n0 + j) * self._dt_ns for j in range(self._steps + 1)]
        cmd = self._gait.command([t * 1e-9 for t in ns])
        if self._feedback is not None:
            cmd = self._feedback.shape(cmd, self._gait)
        template, q, qdot, effort = self._window_cdr
        template.set_stamp(ns[0])
        q[:], qdot[:], effort[:] = cmd.q, cmd.qdot, cmd.effort
        return template.data()

    def _on_odom(self, msg: Any) -> None:
        if self._feedback is not None:
            self._feedback.on_odom(msg)
            self._on_time(self._now_ns())  # a window may have waited for this sample

    # ------------------------------------------------------------------ status

    def _publish_status(self, now_ns: int | None = None) -> None:
        gait = self._gait
        if gait is None:
            key: tuple[Any, ...] = ('waiting for plan',)
            values = {'phase': 'waiting for plan', 'plan_id': ''}
            text = 'waiting for a plan'
        else:
            now = (self._now_ns() if now_ns is None else now_ns) * 1e-9
            phase = gait.phase(now)
            in_use = gait.plan_at(now)
            switches = gait.switch_times
            lo, hi = recirculation_speed_range(in_use)
            key = (phase, in_use.plan_id, len(gait.plans), gait.start_s)
            values = {
                'phase': phase,
                'plan_id': str(in_use.plan_id),
                'newest_plan_id': str(gait.plans[-1].plan_id),
                'gait_start_s': repr(gait.start_s),
                'ramp_end_s': repr(gait.ramp_end_s),
                'switch_times_s': ','.join(repr(s) for s in switches),
                'published_until_s': repr(self._next_window * self._window_ns * 1e-9),
                'windows_published': str(self._windows),
                'recirculation_min_rate_rad_s': repr(lo),
                'recirculation_max_rate_rad_s': repr(hi),
            }
            text = f'{phase}, plan {in_use.plan_id}'
            if self._feedback is not None:
                values.update(self._feedback.status_values())
                key = (*key, len(self._feedback.feedback.decisions))
        if key == self._status_key:
            return
        self._status_key = key
        self._pub_status.publish(DiagnosticStatus(
            level=DiagnosticStatus.OK, name=NODE_NAME, message=text, hardware_id=NODE_NAME,
            values=[KeyValue(key=k, value=v) for k, v in values.items()]))


def main(args: list[str] | None = None) -> int:
    spinning.init(args, NODE_NAME)
    node: TripodGaitNode | None = None
    code = 0
    try:
        try:
            node = TripodGaitNode()
        except (rclpy.exceptions.ParameterException, ValueError) as exc:
            print(f'{NODE_NAME}: error: {exc}', file=sys.stderr)
            return EXIT_BAD_PARAMS
        # The event-driven executor: the default one rebuilds its wait set in Python at every /clock
        # wake-up, most of this node's load (docs/decisions.md, Issue 16, item 5); sim-time and
        # steady timers fire with it in this rclpy.
        spinning.spin(node, executor=EventsExecutor(context=node.context))
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    sys.exit(main())
