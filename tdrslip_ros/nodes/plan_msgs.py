"""The planner's latched plan messages: build them (planner_node) and parse them (tripod_gait_node).

Three topics, all RELIABLE + TRANSIENT_LOCAL, depth 1 (``tdrslip_ros.graph.LATCHED_QOS``):

- ``/plan/trajectory`` trajectory_msgs/JointTrajectory, frame_id 'tdrslip_model', joint_names
  ['theta', 'phi']: one model stance from touchdown (time_from_start 0) to liftoff (= stance
  time), positions [theta, phi] (rad), velocities [theta_dot, phi_dot] (rad/s), effort
  [tau_tripod(t)] (N m, the model's hip torque, a whole tripod; > 0 does positive work; it
  rises over 'tau_rise_s' after touchdown, constant when that is 0).
- ``/plan/summary`` diagnostic_msgs/DiagnosticStatus name 'tdrslip_plan', KeyValue strings:
  from the plan 'plan_id', 'period_s', 'stance_s', 'flight_s', 'beta_deg', 'tau_per_leg_nm',
  'tau_tripod_nm' (full torque), 'tau_rise_s', 'duty_factor', 'flight_fraction', 'recirculation_shape',
  'trajectory_points',
  'trajectory_crc32';
  from the planner (``extra``, at least REQUIRED_EXTRA) 'speed_mps' (requested),
  'average_speed_mps', 'stability', and anything else it wants to report, e.g. the robot limits
  (``limits_values``: 'limits' = the names, then per name 'limit_<name>_demand', '_available',
  '_margin', '_unit', '_hard', and 'limits_binding', 'limits_feasible'). Floats are written with
  repr(), so they parse back exactly.
- ``/plan/prediction`` std_msgs/Float64MultiArray: dim[0] label PREDICTION_LABEL size 5, dim[1]
  label 'sample' size N, data row-major (5 x N) over one stride (stance then flight).

A trajectory and a summary belong together when the summary's 'trajectory_crc32' is the CRC-32
of the trajectory as received (times in ns, positions, velocities, effort); ``parse_plan``
raises PlanMismatchError otherwise (a consumer that sees one of a new pair first waits for
the other).
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
from builtin_interfaces.msg import Duration, Time
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from std_msgs.msg import Float64MultiArray, MultiArrayDimension
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from tdrslip_core.planning.gait import ModelPlan, StridePrediction
from tdrslip_core.planning.tripods import TRIPOD_LEGS
from tdrslip_ros.graph import (
    PLAN_FRAME,
    PLAN_JOINTS,
    PREDICTION_LABEL,
    PREDICTION_TOPIC,
    SUMMARY_NAME,
    SUMMARY_TOPIC,
    TRAJECTORY_TOPIC,
)

if TYPE_CHECKING:
    from tdrslip_core.planning.planner import LimitsReport

#: Keys the planner must pass in ``extra``.
REQUIRED_EXTRA = ('speed_mps', 'average_speed_mps', 'stability')


class PlanMessageError(ValueError):
    """A plan message is malformed; the message says which field."""


class PlanMismatchError(PlanMessageError):
    """The trajectory and the summary are not of the same plan."""


def _duration(seconds: float) -> Duration:
    ns = round(seconds * 1e9)
    return Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def _trajectory_arrays(traj: JointTrajectory) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """time_from_start (int64 ns), positions (n, 2), velocities (n, 2), effort (n,) of a trajectory."""
    n = len(traj.points)
    if n < 2:
        msg = f'{TRAJECTORY_TOPIC}: needs at least 2 points, got {n}'
        raise PlanMessageError(msg)
    ns = np.empty(n, dtype=np.int64)
    pos = np.empty((n, 2))
    vel = np.empty((n, 2))
    eff = np.empty(n)
    for i, p in enumerate(traj.points):
        if len(p.positions) != 2 or len(p.velocities) != 2 or len(p.effort) != 1:
            msg = (f'{TRAJECTORY_TOPIC}: point {i} needs 2 positions, 2 velocities and 1 effort, got '
                   f'{len(p.positions)}, {len(p.velocities)}, {len(p.effort)}')
            raise PlanMessageError(msg)
        ns[i] = p.time_from_start.sec * 1_000_000_000 + p.time_from_start.nanosec
        pos[i] = p.positions
        vel[i] = p.velocities
        eff[i] = p.effort[0]
    return ns, pos, vel, eff


def trajectory_crc32(traj: JointTrajectory) -> int:
    """CRC-32 of a trajectory's content (what pairs it with its summary)."""
    ns, pos, vel, eff = _trajectory_arrays(traj)
    return zlib.crc32(ns.tobytes() + pos.tobytes() + vel.tobytes() + eff.tobytes())


def make_plan_messages(plan: ModelPlan, prediction: StridePrediction, extra: Mapping[str, str], *,
                       stamp: Time | None = None, message: str = ''
                       ) -> tuple[JointTrajectory, DiagnosticStatus, Float64MultiArray]:
    """The three plan messages of ``plan`` (see the module docstring).

    plan, prediction: e.g. from ``tdrslip_core.planning.gait.plan_from_fixed_point``.
    extra: further summary key-values (strings), at least REQUIRED_EXTRA; a key the plan already
    provides is an error. stamp: header stamp of the trajectory (default zero); message: the
    status message (default: a one-line description of the plan).
    """
    missing = [k for k in REQUIRED_EXTRA if k not in extra]
    if missing:
        msg = f'extra summary values lack {", ".join(missing)}'
        raise ValueError(msg)
    traj = JointTrajectory(joint_names=list(PLAN_JOINTS))
    traj.header.frame_id = PLAN_FRAME
    if stamp is not None:
        traj.header.stamp = stamp
    tau = plan.tau_tripod
    effort = TRIPOD_LEGS * plan.effort_at(plan.t)
    for i in range(plan.t.size):
        traj.points.append(JointTrajectoryPoint(
            positions=[float(plan.theta[i]), float(plan.phi[i])],
            velocities=[float(plan.theta_dot[i]), float(plan.phi_dot[i])],
            effort=[float(effort[i])], time_from_start=_duration(float(plan.t[i]))))
    values = {
        'plan_id': str(plan.plan_id),
        'period_s': repr(plan.period_s),
        'stance_s': repr(plan.stance_s),
        'flight_s': repr(plan.flight_s),
        'beta_deg': repr(math.degrees(plan.beta)),
        'tau_per_leg_nm': repr(plan.tau_per_leg),
        'tau_tripod_nm': repr(tau),
        'tau_rise_s': repr(plan.tau_rise_s),
        'duty_factor': repr(plan.duty_factor),
        'flight_fraction': repr(plan.flight_fraction),
        'recirculation_shape': repr(plan.recirculation_shape),
        'trajectory_points': str(plan.t.size),
        'trajectory_crc32': str(trajectory_crc32(traj)),
    }
    clash = sorted(set(values) & set(extra))
    if clash:
        msg = f'extra summary values must not redefine {", ".join(clash)}'
        raise ValueError(msg)
    values.update({str(k): str(v) for k, v in extra.items()})
    text = message or (f'plan {plan.plan_id}: beta {math.degrees(plan.beta):.2f} deg, period '
                       f'{plan.period_s * 1e3:.1f} ms, duty factor {plan.duty_factor:.3f}')
    summary = DiagnosticStatus(level=DiagnosticStatus.OK, name=SUMMARY_NAME, message=text,
                               hardware_id=PLAN_FRAME,
                               values=[KeyValue(key=k, value=v) for k, v in values.items()])
    data = prediction.as_array()
    pred = Float64MultiArray()
    pred.layout.dim = [MultiArrayDimension(label=PREDICTION_LABEL, size=data.shape[0],
                                           stride=data.size),
                       MultiArrayDimension(label='sample', size=data.shape[1], stride=data.shape[1])]
    pred.data = data.ravel().tolist()
    return traj, summary, pred


def limits_values(report: LimitsReport) -> dict[str, str]:
    """Summary key-values of a plan's robot limits (module docstring)."""
    out = {'limits': ' '.join(c.name for c in report.checks)}
    for c in report.checks:
        out.update({f'limit_{c.name}_demand': repr(c.demand), f'limit_{c.name}_available': repr(c.available),
                    f'limit_{c.name}_margin': repr(c.margin), f'limit_{c.name}_unit': c.unit,
                    f'limit_{c.name}_hard': str(c.hard).lower()})
    out['limits_binding'] = report.binding.name
    out['limits_feasible'] = str(report.feasible).lower()
    out['peak_recirculation_speed_radps'] = repr(report.peak_recirculation_speed)
    out['peak_recirculation_speed_hermite_radps'] = repr(report.peak_recirculation_speed_hermite)
    return out


def parse_limits(values: Mapping[str, str]) -> dict[str, dict[str, float | str | bool]]:
    """The limits block of summary key-values: {name: {demand, available, margin, unit, hard}}
    ({} for a plan made without limits)."""
    out: dict[str, dict[str, float | str | bool]] = {}
    for name in values.get('limits', '').split():
        out[name] = {'demand': _number(values, f'limit_{name}_demand'),
                     'available': _number(values, f'limit_{name}_available'),
                     'margin': _number(values, f'limit_{name}_margin'),
                     'unit': values.get(f'limit_{name}_unit', ''),
                     'hard': values.get(f'limit_{name}_hard') == 'true'}
    return out


def summary_values(summary: DiagnosticStatus) -> dict[str, str]:
    """The key-values of a plan summary as a dict."""
    return {kv.key: kv.value for kv in summary.values}


def _number(values: Mapping[str, str], key: str) -> float:
    if key not in values:
        msg = f"{SUMMARY_TOPIC}: missing value '{key}'"
        raise PlanMessageError(msg)
    try:
        return float(values[key])
    except ValueError:
        msg = f"{SUMMARY_TOPIC}: value '{key}' = {values[key]!r} is not a number"
        raise PlanMessageError(msg) from None


def parse_plan(traj: JointTrajectory, summary: DiagnosticStatus) -> ModelPlan:
    """The ModelPlan of a trajectory and its summary; PlanMessageError names what is wrong."""
    if summary.name != SUMMARY_NAME:
        msg = f"{SUMMARY_TOPIC}: status name {summary.name!r} is not '{SUMMARY_NAME}'"
        raise PlanMessageError(msg)
    if tuple(traj.joint_names) != PLAN_JOINTS:
        msg = f'{TRAJECTORY_TOPIC}: joint_names {list(traj.joint_names)} are not {list(PLAN_JOINTS)}'
        raise PlanMessageError(msg)
    if traj.header.frame_id != PLAN_FRAME:
        msg = f"{TRAJECTORY_TOPIC}: frame_id {traj.header.frame_id!r} is not '{PLAN_FRAME}'"
        raise PlanMessageError(msg)
    values = summary_values(summary)
    crc = trajectory_crc32(traj)
    if values.get('trajectory_crc32') != str(crc):
        msg = (f"{SUMMARY_TOPIC}: trajectory_crc32 {values.get('trajectory_crc32')!r} does not match "
               f'the trajectory ({crc}): not the same plan')
        raise PlanMismatchError(msg)
    ns, pos, vel, eff = _trajectory_arrays(traj)
    try:
        plan_id = int(values.get('plan_id', ''))
    except ValueError:
        msg = f"{SUMMARY_TOPIC}: value 'plan_id' = {values.get('plan_id')!r} is not an integer"
        raise PlanMessageError(msg) from None
    tau_leg = _number(values, 'tau_per_leg_nm')
    # A summary from before the torque profile has no tau_rise_s: full torque at touchdown.
    tau_rise = _number(values, 'tau_rise_s') if 'tau_rise_s' in values else 0.0
    # Absent in bags recorded before the shape existed: the cubic Hermite they used.
    shape = _number(values, 'recirculation_shape') if 'recirculation_shape' in values else 2.0
    try:
        plan = ModelPlan(plan_id=plan_id, t=ns * 1e-9, theta=pos[:, 0], theta_dot=vel[:, 0], phi=pos[:, 1],
                         phi_dot=vel[:, 1], stance_s=_number(values, 'stance_s'),
                         flight_s=_number(values, 'flight_s'),
                         beta=math.radians(_number(values, 'beta_deg')), tau_per_leg=tau_leg,
                         tau_rise_s=tau_rise, recirculation_shape=shape)
    except ValueError as exc:
        msg = f'plan {plan_id}: {exc}'
        raise PlanMessageError(msg) from None
    # Times came through as whole ns: allow the ramp's slope times half a ns.
    expected = TRIPOD_LEGS * plan.effort_at(plan.t)
    if not np.allclose(eff, expected, rtol=0.0, atol=1e-12 + 1e-5 * abs(TRIPOD_LEGS * tau_leg)):
        what = 'the constant' if tau_rise == 0.0 else f'the profile (tau_rise_s = {tau_rise!r}) of'
        msg = (f'{TRAJECTORY_TOPIC}: effort is not {what} {TRIPOD_LEGS} x tau_per_leg_nm = '
               f'{TRIPOD_LEGS * tau_leg!r} N m')
        raise PlanMessageError(msg)
    return plan


def parse_prediction(msg: Float64MultiArray) -> StridePrediction:
    """The StridePrediction of a /plan/prediction message."""
    dims = msg.layout.dim
    if len(dims) != 2 or dims[0].label != PREDICTION_LABEL or dims[0].size != 5:
        text = f"{PREDICTION_TOPIC}: layout must be dim[0] '{PREDICTION_LABEL}' (5) and dim[1] 'sample'"
        raise PlanMessageError(text)
    n = dims[1].size
    data = np.asarray(msg.data, dtype=np.float64)
    if data.size != 5 * n:
        text = f'{PREDICTION_TOPIC}: {data.size} values for 5 x {n}'
        raise PlanMessageError(text)
    rows = data.reshape(5, n)
    return StridePrediction(t=rows[0], vx=rows[1], vz=rows[2], fx=rows[3], fz=rows[4])
