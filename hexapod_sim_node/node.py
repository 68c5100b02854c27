"""hexapod_sim: the pybullet hexapod as a ROS 2 node that owns sim time.

Run: ``hexapod_sim_node --ros-args --params-file config/robot.yaml --params-file config/sim.yaml``
(both files are also the defaults: every parameter of config/robot.yaml (``robot.*``) and of
config/sim.yaml is declared read-only with its value there, its type, its comment there as the
description and its range; bad values stop the node at start-up with a one-line error naming the
parameter, exit code 2).

The node is a thin loop around `world.World` and `trajectory.HipCommander`: it steps the physics
as fast as it can (or at ``real_time_factor`` x wall time), publishes what is due at each step
straight from the loop (unpaced, the messages of every PUBLISH_BATCH_STEPS steps together, in order),
and processes incoming messages every ``spin_period_steps`` steps.

Command contract (for the tripod gait node)
-------------------------------------------
Subscribes ``/hip_trajectory`` (trajectory_msgs/JointTrajectory, `tdrslip_ros.graph.COMMAND_QOS`:
RELIABLE + TRANSIENT_LOCAL, KEEP_LAST 10, so windows sent before the simulator joined still arrive):
- ``joint_names``: the six hips 'L1_hip', 'L2_hip', 'L3_hip', 'R1_hip', 'R2_hip', 'R3_hip', any order.
- ``header.stamp``: the sim time at which ``time_from_start`` = 0; point times
  (stamp + time_from_start) must strictly increase.
- ``points[i].positions``: hip angles (rad), continuous (unwrapped, do not wrap to +-pi), of the
  beam relative to the body about the body's +y (left) axis: 0 = beam straight down, positive =
  turning the way that rolls the robot forward (the rim's contact point moves backwards). For a
  level body the TDR-SLIP angle is theta = pi/2 - q, so forward running (theta decreasing) is q
  increasing.
- ``velocities`` (rad/s): empty (then estimated from the positions) or 6 per point.
- ``effort``: feedforward torque (N m, positive along +q), empty (zero) or 6 per point.
The simulator samples the stored points at its own time every physics step (cubic Hermite for
position and velocity, linear for effort), so the motion does not depend on DDS delivery timing
as long as a window arrives before its first point's time. A newer window replaces the stored
points from its first point's time on. When the stored points end, the simulator waits up to
``command_wait_wall_s`` of wall time for a window covering the current time (lockstep with a
gait node that keeps one window ahead) and then continues without: the hips hold where they are
with at most ``hold_torque_limit``; after ``command_timeout_s`` of sim time without a covering
window the run ends with a 'command timeout' fault. At t = 0 the simulator waits up to
``wait_for_first_command_s`` (wall) for the first window, publishing /clock at 0; with
``wait_for_subscriber`` (a node name, e.g. 'recorder') it first waits, as long at most, until that
node has subscribed to /odom, /joint_states and the plates' wrenches (and this node's writers have
matched it), so a recorder started in any order records the run from t = 0.
With ``require_commands: false`` there is no waiting and no timeout (hips hold their initial
angles: a standing robot). Hips track with PD + feedforward within the motor's torque-speed
envelope (robot.hip_*). Refused, with the stored windows kept (`HipCommander.accept`): malformed
windows, windows starting more than ``command_horizon_s`` after the current sim time, windows
that would leave a gap after the stored ones, stale windows (ending before the current time) and
hip speeds or positions outside the motor envelope; each is logged with its reason and counted in
/diagnostics (``rejected_<reason>``). While it waits for a window the node logs "waiting for
/hip_trajectory (N publishers)" every few seconds (wall time).
SIGINT and SIGTERM end the run at once (any moment: start-up, waiting, running) with the final
status 'stopped by SIGINT' (level WARN) and exit code 0.

Publishes (stamps are sim time; rates in sim time, from config/sim.yaml)
- ``/clock`` rosgraph_msgs/Clock, ``clock_rate`` (RELIABLE, KEEP_LAST 10000 as the sensor topics).
- ``/joint_states`` sensor_msgs/JointState, ``joint_state_rate``: the 6 hips then the 6 passive
  joints 'L1_knee', ... (angle psi = phi - phi0, 0 at the spring's rest); position, velocity,
  effort (hips: motor torque; knees: spring-damper torque).
- ``/odom`` nav_msgs/Odometry, ``odom_rate`` (250 Hz, like the paper's cameras): frame 'odom',
  child 'base_link' (the body's centre of mass); twist in the child frame.
- ``/<plate name>/wrench`` geometry_msgs/WrenchStamped, ``wrench_rate`` (1 kHz), frame = plate
  name: force the plate exerts on what touches it (standing: +z = weight) and moment about the
  plate origin (centre of its top surface), plate frame parallel to the world's. Centre of
  pressure: x = -M_y / F_z, y = M_x / F_z. Seeded noise from ``plate_*_noise``.
- ``/robot_description`` std_msgs/String (RELIABLE + TRANSIENT_LOCAL, depth 1): the URDF; the
  rim mesh is package://tdrslip_hexapod/meshes/rim.obj (installed under share/) when the legs are
  config/robot.yaml's, else a file:// URI into $XDG_CACHE_HOME (~/.cache)/tdrslip_hexapod/rim-<hash>/.
- ``/force_plates`` std_msgs/String (latched, as /robot_description): JSON of the plates (frame
  name, centre of the top surface in odom, length, width; `tdrslip_ros.io.tf_frames.plates_json`), so
  a bag carries its plate geometry.
- ``/diagnostics`` diagnostic_msgs/DiagnosticArray (RELIABLE + TRANSIENT_LOCAL, depth 10), status
  'hexapod_sim': OK at ``diagnostics_rate`` while running; at the end one final status whose
  'end_reason' value says why the run ended: 'duration reached' (level OK) or a fault (level
  ERROR): 'fell over: ...', 'non-finite physics state', 'command timeout', 'left the runway ...'.
  Other values: sim_time_s, steps, real_time_factor, process_cpu_s, commands_received / _rejected,
  uncovered_s, command_waits and command_wait_wall_s (how often and how long, in wall time, the
  loop waited for the gait node's next window: time the real-time factor does not count against
  the simulator), seed, damper; with a set disturbance (config/sim.yaml, issue 15) also
  disturbance_step_down / _friction_patch / _push (what and where) and push_steps_applied. The
  final status also has distance_x_m and distance_y_m: the body's displacement from its spawn point.
Sensor topics are KEEP_LAST 10000 (10 s at 1 kHz), RELIABLE (``reliable_sensors``, default) or BEST_EFFORT.
No /tf over DDS (no tf2_msgs type support is installable); the recorder writes /tf and /tf_static
into its bags from /robot_description, /odom, /joint_states and /force_plates (tdrslip_ros.io.tf_frames).
Faults are checked every 10 physics steps. Exit code: 0 when the duration is reached, 3 after a
fault, 2 for bad parameters.
Deterministic: the same parameters (seed included) and commands give the same messages.
"""

from __future__ import annotations

from tdrslip_ros.nodes import spinning

spinning.note_stop_signals()  # before the slow imports, so a stop signal during start-up exits cleanly

import dataclasses
import re
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import rclpy
import rclpy.duration
import rclpy.exceptions
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from trajectory_msgs.msg import JointTrajectory

from hexapod_sim_node.robot_model import (
    ROBOT_NON_NEGATIVE,
    ROBOT_POSITIVE,
    ConfigError,
    RobotConfig,
    rim_mesh_obj,
    robot_config_from_params,
)
from hexapod_sim_node.trajectory import HipCommander, TrajectoryError
from hexapod_sim_node.world import SIM_NON_NEGATIVE, SimConfig, World, sim_config_from_params
from tdrslip_ros.graph import (
    BASE_FRAME,
    CLOCK_TOPIC,
    COMMAND_QOS,
    COMMAND_TOPIC,
    DESCRIPTION_TOPIC,
    DIAGNOSTICS_QOS,
    DIAGNOSTICS_TOPIC,
    HIP_JOINTS,
    JOINT_STATES_TOPIC,
    KNEE_JOINTS,
    LATCHED_QOS,
    ODOM_FRAME,
    ODOM_TOPIC,
    PLATES_TOPIC,
    SIM_NODE,
    wrench_topic,
)
from tdrslip_ros.io import params_files
from tdrslip_ros.io.cdr import (
    TrajectoryArrays,
    clock_template,
    joint_state_template,
    odometry_template,
    read_joint_trajectory,
    wrench_stamped_template,
)
from tdrslip_ros.io.share import config_dir, share_dir
from tdrslip_ros.io.tf_frames import plates_json

EXIT_OK, EXIT_BAD_PARAMS, EXIT_FAULT = 0, 2, 3
FAULT_CHECK_STEPS = 10  # physics steps between fall-over / non-finite checks
SENSOR_HISTORY_DEPTH = 10000  # KEEP_LAST depth of the sensor topics: 10 s at 1 kHz (see __init__)
PACKAGE_MESH_URI = 'package://tdrslip_hexapod/meshes/rim.obj'
WAIT_LOG_PERIOD_S = 5.0  # wall seconds between "waiting for ..." log lines
# Unpaced, the messages of this many physics steps are published together, in their order: in
# bursts the simulator and the recorder spend less CPU a message (docs/decisions.md, Issue 16, item 5).
PUBLISH_BATCH_STEPS = 10
_BIG = 1.7976931348623157e308  # open upper end of an advertised range (a range needs two numbers)
_KEY_LINE = re.compile(r'^(\s*)([A-Za-z_][\w.]*):\s*(.*?)\s*(?:#\s?(.*))?$')
_COMMENT_LINE = re.compile(r'^(\s*)#\s?(.*)$')


def _yaml_comments(path: Path) -> dict[str, str]:
    """Parameter descriptions from a params file's comments (the files are the one place that
    explains each value): a key's own comment with its continuation lines, else the block of
    comment lines above it (e.g. the one over a group of keys)."""
    out: dict[str, str] = {}
    block: list[str] = []
    key, key_indent, after_comment = '', -1, False
    for line in path.read_text().splitlines():
        comment = _COMMENT_LINE.match(line)
        if comment:
            text = comment.group(2).strip()
            if key and len(comment.group(1)) > key_indent:  # continues the key's own comment
                out[key] += ' ' + text
            else:
                block = [*block, text] if after_comment else [text]
                key, after_comment = '', True
            continue
        after_comment = False
        match = _KEY_LINE.match(line)
        if not match or not match.group(3):  # not a key, or a section (robot:, ros__parameters:)
            key, block = '', []
            continue
        name, text = match.group(2), (match.group(4) or '').strip()
        if text:
            out[name], key, key_indent = text, name, len(match.group(1))
        else:
            out[name], key = ' '.join(block) or f'see {path.name}', ''
    return out


def _descriptor(name: str, ftype: str, description: str, sign: str) -> ParameterDescriptor:
    """Read-only descriptor with the field's type; floats take integers too (`-p duration_s:=2`).
    `sign` ('> 0', '>= 0' or '') is the config classes' check, advertised as a range."""
    numeric_float = ftype == 'float' or ftype.startswith('tuple[float')
    d = ParameterDescriptor(description=description, read_only=True, dynamic_typing=numeric_float,
                            additional_constraints=f'{sign}, finite' if sign else '')
    if ftype == 'float' and sign:
        d.floating_point_range = [FloatingPointRange(from_value=0.0, to_value=_BIG)]
    if ftype == 'int':
        low = 1 if name in ('solver_iterations', 'spin_period_steps') else 0
        d.integer_range = [IntegerRange(from_value=low, to_value=2**31 - 1)]
    return d


def _default_params() -> tuple[dict[str, Any], dict[str, Any]]:
    """Defaults: the `robot:` section of config/robot.yaml and the parameters of config/sim.yaml."""
    directory = config_dir()
    robot_doc = params_files.parse_yaml((directory / 'robot.yaml').read_text())
    sim_doc = params_files.parse_yaml((directory / 'sim.yaml').read_text())
    return robot_doc['/**']['ros__parameters']['robot'], sim_doc[SIM_NODE]['ros__parameters']


def _stamp(ns: int) -> Time:
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


class HexapodSimNode(Node):
    """The simulator node; `run()` steps the world until the duration or a fault ends the run."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(SIM_NODE, **kwargs)
        self._started = False
        self.add_on_set_parameters_callback(self._on_set_parameters)
        robot_defaults, sim_defaults = _default_params()
        directory = config_dir()
        robot_text = _yaml_comments(directory / 'robot.yaml')
        sim_text = _yaml_comments(directory / 'sim.yaml')
        robot_types = {f.name: str(f.type) for f in dataclasses.fields(RobotConfig)}
        sim_types = {f.name: str(f.type) for f in dataclasses.fields(SimConfig)}
        # One descriptor per parameter: rclpy mutates the one it is given (name, type).
        robot_params = {k: self.declare_parameter(f'robot.{k}', v, _descriptor(
            k, robot_types.get(k, ''), robot_text.get(k, ''),
            '> 0' if k in ROBOT_POSITIVE else '>= 0' if k in ROBOT_NON_NEGATIVE else '')).value
            for k, v in robot_defaults.items()}
        sim_params = {k: self.declare_parameter(k, v, _descriptor(
            k, sim_types.get(k, ''), sim_text.get(k, ''),
            '> 0' if k == 'command_horizon_s' else '>= 0' if k in SIM_NON_NEGATIVE else '')).value
            for k, v in sim_defaults.items()}
        self.robot_cfg: RobotConfig = robot_config_from_params(robot_params, 'parameter')
        self.sim_cfg: SimConfig = sim_config_from_params(sim_params, 'parameter')
        self._started = True
        s = self.sim_cfg
        self.world = World(self.robot_cfg, s)
        self.commander = HipCommander(np.array(s.initial_hip_positions), timeout_s=s.command_timeout_s,
                                      hold_torque_limit=s.hold_torque_limit,
                                      require_commands=s.require_commands)
        self._step_ns = round(s.physics_step_s * 1e9)
        self._div = {name: s.decimation(name) for name in
                     ('clock_rate', 'joint_state_rate', 'odom_rate', 'wrench_rate', 'diagnostics_rate')}
        self.received_commands = 0
        self.rejected_commands = 0
        self.rejected_by_reason: dict[str, int] = {}
        self._last_wait_log = -1e9
        self.end_reason = ''
        self.wall_elapsed = 0.0
        self.command_waits = 0  # times the loop waited for the gait node's next window, and how long
        self.command_wait_s = 0.0
        self._cpu0 = time.process_time()

        # Deep history: a reliable KEEP_LAST writer overwrites samples a lagging reader has not
        # acknowledged yet, and a sample lost in transport (e.g. a full shared-memory port of a busy
        # reader) is repaired only after the next heartbeat, so the history must outlast such a
        # loss (docs/decisions.md, Issue 14, has the run that needed it).
        sensor_qos = QoSProfile(depth=SENSOR_HISTORY_DEPTH, history=HistoryPolicy.KEEP_LAST,
                                reliability=ReliabilityPolicy.RELIABLE if s.reliable_sensors
                                else ReliabilityPolicy.BEST_EFFORT)
        # /clock with the same reliable deep history: with KEEP_LAST 10 a reader lagging by 10
        # messages (10 ms of sim time at 1 kHz) loses the overwritten ones.
        clock_qos = QoSProfile(depth=SENSOR_HISTORY_DEPTH, history=HistoryPolicy.KEEP_LAST,
                               reliability=ReliabilityPolicy.RELIABLE)
        self.pub_clock = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos)
        self.pub_joints = self.create_publisher(JointState, JOINT_STATES_TOPIC, sensor_qos)
        self.pub_odom = self.create_publisher(Odometry, ODOM_TOPIC, sensor_qos)
        self.pub_plates = [self.create_publisher(WrenchStamped, wrench_topic(p.name), sensor_qos)
                           for p in self.world.plates]
        self.pub_description = self.create_publisher(String, DESCRIPTION_TOPIC, LATCHED_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, DIAGNOSTICS_TOPIC, DIAGNOSTICS_QOS)
        self.pub_plates_info = self.create_publisher(String, PLATES_TOPIC, LATCHED_QOS)
        self.pub_description.publish(String(data=self._portable_urdf()))
        self.pub_plates_info.publish(String(data=plates_json(s.plate_names, s.plate_x, s.plate_y,
                                                              s.plate_length, s.plate_width)))

        # Pre-serialized messages, updated in place and published as CDR bytes (see cdr.py).
        self._cdr_clock = clock_template()
        joints = joint_state_template([*HIP_JOINTS, *KNEE_JOINTS])
        self._cdr_joints, self._v_pos, self._v_vel, self._v_eff = joints
        self._cdr_odom, self._v_pose, self._v_twist = odometry_template(ODOM_FRAME, BASE_FRAME)
        self._cdr_wrench = [wrench_stamped_template(p.name) for p in self.world.plates]
        self._batch_steps = PUBLISH_BATCH_STEPS if s.real_time_factor == 0.0 else 1
        self._outbox: list[tuple[Any, bytes]] = []  # (publisher, CDR) not yet published, in order
        self._command_sub = self.create_subscription(JointTrajectory, COMMAND_TOPIC, self._on_trajectory,
                                                     COMMAND_QOS, raw=True)
        self._hip_order = {name: i for i, name in enumerate(HIP_JOINTS)}

    def _portable_urdf(self) -> str:
        """The URDF with the rim mesh as a package:// URI when the installed mesh is this robot's
        (config/robot.yaml's legs), so viewers on other machines find it; else the local file."""
        mesh = self.world.urdf_path.parent / 'rim.obj'
        installed = share_dir() / 'meshes' / 'rim.obj'
        if installed.is_file() and installed.read_text() == rim_mesh_obj(self.robot_cfg):
            return self.world.urdf.replace('file://' + str(mesh.resolve()), PACKAGE_MESH_URI)
        self.get_logger().warning(f'the rim mesh differs from the installed {installed}: /robot_description '
                                  f'refers to the local file {mesh} (readable on this machine only)')
        return self.world.urdf

    # ------------------------------------------------------------------ parameters and commands

    def _on_set_parameters(self, params: list[Parameter]) -> SetParametersResult:
        if self._started:
            return SetParametersResult(successful=False, reason='hexapod_sim parameters are read-only')
        return SetParametersResult(successful=True)

    def _on_trajectory(self, data: bytes) -> None:
        try:
            window = read_joint_trajectory(data)  # in place: rclpy's deserializer builds every point
            if window is None:  # not the gait node's layout: the message says what is wrong with it
                window = self._arrays(deserialize_message(data, JointTrajectory))
            self._insert(window)
            self.received_commands += 1
        except TrajectoryError as exc:
            self.rejected_commands += 1
            self.rejected_by_reason[exc.reason] = self.rejected_by_reason.get(exc.reason, 0) + 1
            self.get_logger().warning(f'{COMMAND_TOPIC} rejected ({exc.reason}): {exc}')

    @staticmethod
    def _check_names(names: list[str]) -> None:
        if sorted(names) != sorted(HIP_JOINTS):
            raise TrajectoryError(f'joint_names must be the six hips {list(HIP_JOINTS)}, got {names}',
                                  'joint names')

    @staticmethod
    def _arrays(msg: JointTrajectory) -> TrajectoryArrays:
        """A window's arrays (message joint order), or TrajectoryError naming what is malformed
        (the joint names first, then the points)."""
        HexapodSimNode._check_names(list(msg.joint_names))
        points = msg.points
        if len(points) == 0:
            raise TrajectoryError('the window has no points', 'no points')
        for i, p in enumerate(points):
            if len(p.positions) != 6:
                raise TrajectoryError(f'point {i} has {len(p.positions)} positions, expected 6', 'malformed')
        arrays = []
        for name in ('velocities', 'effort'):
            rows = [getattr(p, name) for p in points]
            given = len(rows[0]) > 0
            for i, row in enumerate(rows):
                if not given and len(row):
                    raise TrajectoryError(f'point {i}: {name} must be empty in all points or 6 in all')
                if given and len(row) != 6:
                    raise TrajectoryError(f'point {i} has {len(row)} {name}, expected 6 (as point 0)')
            arrays.append(np.array(rows) if given else None)
        t_rel = np.array([p.time_from_start.sec * 1_000_000_000 + p.time_from_start.nanosec for p in points],
                         dtype=np.int64)
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        return TrajectoryArrays(stamp, list(msg.joint_names), t_rel, np.array([p.positions for p in points]),
                                arrays[0], arrays[1])

    def _insert(self, window: TrajectoryArrays) -> None:
        """Check one window and store it (per field one array of all points, not a loop per point)."""
        names = window.joint_names
        self._check_names(names)
        cols = [self._hip_order[name] for name in names]
        t = (window.stamp_ns + window.time_from_start_ns) * 1e-9
        q = self._columns(window.positions, cols)
        v = None if window.velocities is None else self._columns(window.velocities, cols)
        e = None if window.effort is None else self._columns(window.effort, cols)
        self.commander.accept(t, q, v, e, now=self.world.time, horizon_s=self.sim_cfg.command_horizon_s,
                              speed_limit=self.robot_cfg.hip_speed_limit)

    @staticmethod
    def _columns(rows: np.ndarray, cols: list[int]) -> np.ndarray:
        """(n, 6) in HIP_JOINTS order from (n, 6) in the message's joint order."""
        out = np.empty((len(rows), 6))
        out[:, cols] = rows
        return out

    # ------------------------------------------------------------------ publishing

    def _flush(self) -> None:
        """Publish what `_publish` queued, in its order."""
        for pub, data in self._outbox:
            pub.publish(data)
        self._outbox.clear()

    def _publish(self, steps: int) -> None:
        """Queue what is due after `steps` physics steps; published every PUBLISH_BATCH_STEPS steps,
        before /diagnostics and before any wait (the gait node follows /clock)."""
        out = self._outbox
        ns = steps * self._step_ns
        div = self._div
        w = self.world
        if steps % div['clock_rate'] == 0:
            self._cdr_clock.set_stamp(ns)
            out.append((self.pub_clock, self._cdr_clock.data()))
        if steps % div['wrench_rate'] == 0:
            wrenches = w.plate_wrenches()
            for pub, (cdr, view), row in zip(self.pub_plates, self._cdr_wrench, wrenches, strict=True):
                cdr.set_stamp(ns)
                view[:] = row
                out.append((pub, cdr.data()))
        if steps % div['joint_state_rate'] == 0:
            cdr = self._cdr_joints
            cdr.set_stamp(ns)
            self._v_pos[:6], self._v_pos[6:] = w.hip_position, w.knee_position
            self._v_vel[:6], self._v_vel[6:] = w.hip_velocity, w.knee_velocity
            self._v_eff[:6], self._v_eff[6:] = w.hip_effort, w.knee_effort
            out.append((self.pub_joints, cdr.data()))
        if steps % div['odom_rate'] == 0:
            cdr = self._cdr_odom
            cdr.set_stamp(ns)
            self._v_pose[:3], self._v_pose[3:] = w.base_position, w.base_orientation
            # pybullet gives world-frame velocities; Odometry's twist is in the child (body) frame.
            rot = w.rotation_matrix()
            self._v_twist[:3] = rot.T @ np.asarray(w.base_linear_velocity)
            self._v_twist[3:] = rot.T @ np.asarray(w.base_angular_velocity)
            out.append((self.pub_odom, cdr.data()))
        if steps % div['diagnostics_rate'] == 0:
            self._publish_diagnostics(DiagnosticStatus.OK, 'running', steps)
        elif steps % self._batch_steps == 0:
            self._flush()

    def _take_commands(self) -> None:
        """Take queued /hip_trajectory messages directly (an executor's wait costs ~0.1-0.5 ms)."""
        sub = self._command_sub
        while True:
            with sub.handle:
                taken = sub.handle.take_message(sub.msg_type, sub.raw)
            if taken is None:
                return
            self._on_trajectory(taken[0])

    def _publish_diagnostics(self, level: bytes, message: str, steps: int, end_reason: str = '') -> None:
        self._flush()  # after every sensor message of the steps before
        wall = self.wall_elapsed
        sim_t = steps * self._step_ns * 1e-9
        status = DiagnosticStatus(level=level, name='hexapod_sim', message=message, hardware_id='hexapod_sim')
        values = {'sim_time_s': f'{sim_t:.6f}', 'steps': str(steps),
                  'real_time_factor': f'{sim_t / wall:.3f}' if wall > 0 else 'nan',
                  'process_cpu_s': f'{time.process_time() - self._cpu0:.3f}',
                  'commands_received': str(self.received_commands),
                  'commands_rejected': str(self.rejected_commands),
                  **{f'rejected_{reason.replace(" ", "_")}': str(n)
                     for reason, n in sorted(self.rejected_by_reason.items())},
                  'uncovered_s': f'{self.commander.uncovered_for(self.world.time):.6f}',
                  'command_waits': str(self.command_waits),
                  'command_wait_wall_s': f'{self.command_wait_s:.3f}',
                  'seed': str(self.sim_cfg.seed), 'damper': self.robot_cfg.damper}
        disturbances = self.sim_cfg.disturbances()  # keys only when set: undisturbed runs stay as before
        values.update(disturbances)
        if 'disturbance_push' in disturbances:
            values['push_steps_applied'] = str(self.world.push_steps)
        if end_reason:
            values['end_reason'] = end_reason
            # Where the body ended, from where it was spawned: a run's distance even for a
            # subscriber that joined too late for /odom.
            values['distance_x_m'] = f'{self.world.base_position[0] - self.world.spawn_xy[0]:.6f}'
            values['distance_y_m'] = f'{self.world.base_position[1] - self.world.spawn_xy[1]:.6f}'
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = _stamp(steps * self._step_ns)
        self.pub_diag.publish(msg)

    # ------------------------------------------------------------------ the loop

    def _wait_for_window(self, executor: SingleThreadedExecutor, timeout: float) -> None:
        """Spin until a window covers the current sim time or `timeout` s of wall time pass."""
        self._flush()  # the gait node sends the next window when /clock reaches its lead
        start = time.monotonic()
        deadline = start + timeout
        last_clock = 0.0
        t = self.world.time
        while not self.commander.trajectory.covers(t) and time.monotonic() < deadline:
            if spinning.stop_requested():
                break
            # At t = 0 at once; in a run only a wait longer than the gait node's usual lag.
            waited = time.monotonic() - start
            if (t == 0.0 or waited > 0.5) and time.monotonic() - self._last_wait_log > WAIT_LOG_PERIOD_S:
                self._last_wait_log = time.monotonic()
                self.get_logger().info(
                    f'waiting for {COMMAND_TOPIC} ({self.count_publishers(COMMAND_TOPIC)} publishers) to '
                    f'cover t = {t:.3f} s; {self.received_commands} windows taken, '
                    f'{self.rejected_commands} refused')
            if time.monotonic() - last_clock > 0.1:
                self._cdr_clock.set_stamp(self.world.steps * self._step_ns)
                self.pub_clock.publish(self._cdr_clock.data())
                last_clock = time.monotonic()
            executor.spin_once(timeout_sec=0.02)
        self.command_waits += 1
        self.command_wait_s += time.monotonic() - start

    def _wait_for_subscriber(self, executor: SingleThreadedExecutor, name: str, timeout: float) -> None:
        """Spin (publishing /clock at 0) until node `name` subscribes to every streamed topic
        (parameter wait_for_subscriber) or `timeout` s of wall time pass."""
        pubs = [self.pub_odom, self.pub_joints, *self.pub_plates]
        deadline = time.monotonic() + timeout
        logged = False
        last_clock = 0.0

        def ready(pub: Any) -> bool:  # on the graph and matched by this writer (else its first samples go)
            infos = self.get_subscriptions_info_by_topic(pub.topic_name)
            return any(i.node_name == name for i in infos) and pub.get_subscription_count() >= len(infos)

        while not spinning.stop_requested():
            missing = [pub.topic_name for pub in pubs if not ready(pub)]
            if not missing:
                return
            if time.monotonic() > deadline:
                self.get_logger().warning(f'{name} did not subscribe to {", ".join(missing)} within '
                                          f'wait_for_first_command_s = {timeout:g} s: running without it')
                return
            if not logged:
                self.get_logger().info(f'waiting for {name} to subscribe to {", ".join(missing)}')
                logged = True
            if time.monotonic() - last_clock > 0.1:
                self._cdr_clock.set_stamp(0)
                self.pub_clock.publish(self._cdr_clock.data())
                last_clock = time.monotonic()
            executor.spin_once(timeout_sec=0.01)

    def run(self, executor: SingleThreadedExecutor) -> int:
        s, w, cmd = self.sim_cfg, self.world, self.commander
        spin_every = s.spin_period_steps
        end_steps = round(s.duration_s / s.physics_step_s) if s.duration_s > 0 else -1
        if s.wait_for_subscriber:
            self._wait_for_subscriber(executor, s.wait_for_subscriber, s.wait_for_first_command_s)
        if s.require_commands and s.wait_for_first_command_s > 0:
            self._wait_for_window(executor, s.wait_for_first_command_s)
        self.command_waits, self.command_wait_s = 0, 0.0  # count waits inside the run only
        self.get_logger().info(f'running from t = {w.time:.3f} s ({self.received_commands} windows taken, '
                               f'{self.rejected_commands} refused)')
        self._publish(0)  # the initial state, after the wait so that waiting subscribers get it
        wall0 = time.monotonic()
        self._cpu0 = time.process_time()
        reason = ''
        while True:
            steps = w.steps
            if steps % spin_every == 0:
                self._take_commands()
            if steps % 100 == 0:
                executor.spin_once(timeout_sec=0.0)  # parameter services and anything else
                stop = spinning.stop_requested()
                if stop:
                    reason = f'stopped by {stop}'
                    break
            t = w.time
            if (s.require_commands and s.command_wait_wall_s > 0 and self.received_commands
                    and not cmd.trajectory.covers(t) and cmd.uncovered_for(t) == 0.0):
                self._wait_for_window(executor, s.command_wait_wall_s)
            sp = cmd.setpoint(t, w.hip_position)
            w.set_hip_targets(sp.position, sp.velocity, sp.effort, sp.torque_limit)
            w.step()
            steps = w.steps
            self.wall_elapsed = time.monotonic() - wall0
            self._publish(steps)
            reason = (w.fault() or '') if steps % FAULT_CHECK_STEPS == 0 or steps == end_steps else ''
            if not reason and cmd.timed_out(w.time):
                reason = f'command timeout: no command covered the last {s.command_timeout_s:g} s'
            if reason or steps == end_steps:
                break
            if s.real_time_factor > 0.0:
                ahead = w.time / s.real_time_factor - (time.monotonic() - wall0)
                if ahead > 0.002:
                    time.sleep(ahead)
        self.wall_elapsed = time.monotonic() - wall0
        self.end_reason = reason or 'duration reached'
        stopped = reason.startswith('stopped by')
        level = (DiagnosticStatus.WARN if stopped else DiagnosticStatus.ERROR if reason
                 else DiagnosticStatus.OK)
        self._publish_diagnostics(level, f'run ended: {self.end_reason}', w.steps, self.end_reason)
        rtf = w.time / self.wall_elapsed if self.wall_elapsed > 0 else float('nan')
        self.get_logger().info(f'run ended at t = {w.time:.3f} s: {self.end_reason} '
                               f'(real-time factor {rtf:.2f}; waited {self.command_wait_s:.3f} s wall '
                               f'for commands {self.command_waits} times)')
        wait = rclpy.duration.Duration(seconds=0.5 if stopped else 2.0)
        for pub in (self.pub_diag, self.pub_clock, self.pub_joints, self.pub_odom, *self.pub_plates):
            pub.wait_for_all_acked(wait)
        return EXIT_OK if stopped or not reason else EXIT_FAULT

    def destroy_node(self) -> None:
        self.world.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    spinning.init(args, SIM_NODE)  # a bad params file: one line, exit 2
    node = None
    code = EXIT_OK
    try:
        try:
            node = HexapodSimNode()
        except ConfigError as exc:
            print(f'hexapod_sim: {exc}', file=sys.stderr)
            return EXIT_BAD_PARAMS
        except rclpy.exceptions.InvalidParameterTypeException as exc:
            print(f'hexapod_sim: {exc}', file=sys.stderr)
            return EXIT_BAD_PARAMS
        if spinning.stop_requested():
            return EXIT_OK  # stopped during start-up
        params_files.check_declared_or_exit(node)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        code = node.run(executor)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    sys.exit(main())
