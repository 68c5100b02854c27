"""Experiments from their bags: per-run analysis, per-experiment statistics, summary.json/.md, Fig. 8 and 9.

Layout read (``find_runs``): each bag is a directory with one ``.mcap`` (or a bare ``.mcap``);
a bag named ``bag`` belongs to the run directory above it (``EXP/run_k/bag``, with the runner's
``run.json`` next to it); the experiment is the run directory's parent when the run directory is
called ``run_<k>``, else the run directory itself. Several experiments may sit in one folder.

Runs: a run is ok when the simulator's final status says 'duration reached' (and run.json, if
present, does not say it failed); otherwise failed. Strides fully on the plates of failed runs
still count: they were measured before the fault.

Statistics across runs pool every stride of every run of the experiment (mean, ddof = 0 std).
Mass: from the URDF in /robot_description (sum of link masses), else the plan's 'mass_kg'.
Plate layout: config/sim.yaml's plates with the experiment file named by run.json's 'config' on top
(as the simulator layers them); without a run.json, ``AnalysisOptions.plates`` (default: sim.yaml's).
Experiment name: run.json's 'experiment' when present, else from the folders as above.
R-SLIP or TDR-SLIP: the plan's 'c_t_per_leg_nms' (> 0: TDR-SLIP), else its hip torque (!= 0).
Velocities: the body's (/odom, what the paper's cameras saw) and the whole robot's CoM (URDF link
masses, /odom, /joint_states: tdrslip_core.experiments.strides.whole_robot_com), the model's point mass; both
are compared with the model, the verdicts use the CoM when the bag has the URDF.
Course keeping (issue 15, ``analyse_course``, summary.json 'course', course.png): heading error and
lateral drift from the gait start (/gait/status), the model strides' speeds after the ramp, the
disturbance the simulator reports (/diagnostics disturbance_*) and the strides to recover within 5 % of
the requested speed (tdrslip_core.experiments.course). A run whose /gait/status says control
'stride_feedback' is the experiment 'NAME [stride_feedback]', so open and closed loop of one file stay
apart.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tdrslip_core.experiments import course as co
from tdrslip_core.experiments import strides as an
from tdrslip_ros.io.bag_reader import BagReadError, RunData, read_run, rotation_matrices

FloatArray = an.FloatArray
CHANNELS = ('vx', 'vz', 'fx', 'fz')
#: The whole robot's CoM velocity (URDF link masses, /odom and /joint_states), against the same model
#: rows as the body's vx, vz: the model's point mass is the whole robot.
COM_CHANNELS = ('com_vx', 'com_vz')
TRACES = CHANNELS + COM_CHANNELS
MODEL_ROW = {'vx': 0, 'vz': 1, 'fx': 2, 'fz': 3, 'com_vx': 0, 'com_vz': 1}
#: Issue 11's goals for the model-vs-robot RMSE over a stride.
GOAL_COM_VZ_RMSE_MPS = 0.15
GOAL_FZ_RMSE_MG = 1.0
RIM_HALF_WIDTH_M = 0.015  # half of Table I's 30 mm rim width: the rim's edge, not its centre, must be on
CHANNEL_LABELS = {'vx': 'Vx (m/s)', 'vz': 'Vz (m/s)', 'fx': 'Fx (N)', 'fz': 'Fz (N)'}


@dataclass(frozen=True)
class PlateLayout:
    """Span of the force plates on the runway (world x and y, m)."""

    x_min: float
    x_max: float
    y_min: float
    y_max: float

    @classmethod
    def from_sim_params(cls, params: dict[str, Any]) -> PlateLayout:
        """The span of the plates of a hexapod_sim parameter set (plate_x, plate_y, plate_length,
        plate_width: one entry per plate)."""
        xs, ys = params['plate_x'], params['plate_y']
        ls, ws = params['plate_length'], params['plate_width']
        return cls(min(x - le / 2 for x, le in zip(xs, ls, strict=True)),
                   max(x + le / 2 for x, le in zip(xs, ls, strict=True)),
                   max(y - w / 2 for y, w in zip(ys, ws, strict=True)),
                   min(y + w / 2 for y, w in zip(ys, ws, strict=True)))


#: The simulator parameters the analysis needs: the plates and gravity.
_SIM_KEYS = ('plate_x', 'plate_y', 'plate_length', 'plate_width', 'gravity')


def _sim_defaults() -> dict[str, Any]:
    """Those parameters as config/sim.yaml sets them (the simulator's defaults)."""
    from tdrslip_ros.graph import SIM_NODE
    from tdrslip_ros.io.params_files import ParamsFileError, load_yaml
    from tdrslip_ros.io.share import config_dir

    params = load_yaml(config_dir() / 'sim.yaml', ParamsFileError)[SIM_NODE]['ros__parameters']
    return {k: params[k] for k in _SIM_KEYS}


def default_plates() -> PlateLayout:
    """The plates of config/sim.yaml."""
    return PlateLayout.from_sim_params(_sim_defaults())


def run_sim_params(info: dict[str, Any]) -> dict[str, Any] | None:
    """The run's plate and gravity parameters: config/sim.yaml's with the run's experiment file
    (run.json 'config', section hexapod_sim) on top; None without a readable experiment file."""
    import yaml

    config = info.get('config')
    if not isinstance(config, str) or not Path(config).is_file():
        return None
    try:
        params = yaml.safe_load(Path(config).read_text())['hexapod_sim']['ros__parameters']
        return {**_sim_defaults(), **{k: params[k] for k in _SIM_KEYS if k in params}}
    except (OSError, yaml.YAMLError, KeyError, TypeError):
        return None


@dataclass(frozen=True)
class AnalysisOptions:
    plates: PlateLayout = field(default_factory=default_plates)
    on_fraction: float = 0.2  # contact once the force exceeds this share of m g
    off_fraction: float = 0.05  # contact ends below this share of m g
    min_gap_s: float = 0.01  # shorter flights are bounces within one stance
    min_contact_s: float = 0.01  # shorter contacts are grazes, not stances
    samples: int = 101


@dataclass
class RunResult:
    path: Path
    ok: bool
    reason: str
    strides: an.Strides
    detected: int  # strides found on the plates' force, before the plate-span selection
    traces: dict[str, FloatArray]  # channel -> (strides, samples) on the normalised grid
    pitch_deg: FloatArray
    speed: FloatArray
    force_over_weight: FloatArray
    slip: FloatArray  # |slip velocity| samples of stance legs in the valid strides
    plan: Any
    mass: float
    gravity: float  # m/s^2, the simulator's
    messages: int
    warnings: list[str]
    course: dict[str, Any] = field(default_factory=dict)  # issue 15: heading, drift, stride speeds, recovery


def control_mode(run: RunData) -> str:
    """The gait node's control mode from /gait/status ('open_loop' when it does not say)."""
    for values in run.gait_status:
        if 'control' in values:
            return values['control']
    return 'open_loop'


def analyse_course(run: RunData) -> dict[str, Any]:
    """Heading error and lateral drift from the gait start, model-stride speeds from the ramp end, and
    strides to recover after the run's disturbance (tdrslip_core.experiments.course)."""
    start = end = math.nan
    for values in run.gait_status:
        try:
            start, end = float(values['gait_start_s']), float(values['ramp_end_s'])
        except (KeyError, ValueError):
            continue
    period = run.plan.number('period_s')
    target = run.plan.number('speed_mps')
    out: dict[str, Any] = {'control': control_mode(run), 'heading_error_deg': None, 'lateral_drift_m': None,
                           'stride_t_s': [], 'stride_speed_mps': [], 'disturbance_t_s': None,
                           'strides_to_recover': None, 'target_speed_mps': _f(target),
                           'disturbances': {k: v for k, v in run.sim_values.items()
                                            if k.startswith('disturbance_')}}
    if not (math.isfinite(start) and math.isfinite(period)) or run.odom_t.size < 2:
        return out
    t, x, y = run.odom_t, run.position[:, 0], run.position[:, 1]
    heading, drift = co.heading_and_drift(t, x, y, run.yaw, t_start=start)
    strides = co.stride_speeds(t, x, y, t0=end, period_s=period)
    td = co.disturbance_time(t, x, run.sim_values)
    out.update(heading_error_deg=_f(math.degrees(heading)), lateral_drift_m=_f(drift),
               stride_t_s=[float(v) for v in strides.t], stride_speed_mps=[float(v) for v in strides.speed],
               disturbance_t_s=td, _t=t, _yaw_deg=np.degrees(run.yaw))
    if td is not None and math.isfinite(target):
        out['strides_to_recover'] = co.strides_to_recover(strides, t_disturbance=td, target_mps=target)
    return out


@dataclass
class Experiment:
    name: str
    runs: list[RunResult] = field(default_factory=list)
    failed_unreadable: list[str] = field(default_factory=list)


def find_runs(folders: Sequence[Path | str]) -> list[tuple[str, Path, Path]]:
    """(experiment name, run dir, bag path) for every bag under the folders; ValueError if none."""
    out: list[tuple[str, Path, Path]] = []
    for folder in map(Path, folders):
        if not folder.exists():
            msg = f'{folder}: no such file or directory'
            raise ValueError(msg)
        files = [folder] if folder.is_file() else sorted(folder.rglob('*.mcap'))
        if not files:
            msg = f'{folder}: holds no bag (no .mcap file)'
            raise ValueError(msg)
        for mcap in files:
            bag = mcap if folder.is_file() else mcap.parent  # a bare .mcap passed is its own bag
            run_dir = bag.parent if bag.name == 'bag' else bag
            named = _run_json(run_dir).get('experiment')
            if isinstance(named, str) and named:
                exp = named
            elif re.fullmatch(r'run_?\d+', run_dir.name):
                exp = run_dir.parent.name
            else:
                exp = run_dir.name
            out.append((exp, run_dir, bag))
    return out


def _run_json(run_dir: Path) -> dict[str, Any]:
    path = run_dir / 'run.json'
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return {}
    return data if isinstance(data, dict) else {}


def _json_failed(info: dict[str, Any]) -> str:
    status = str(info.get('status', info.get('result', ''))).lower()
    if info.get('ok') is False or status in ('failed', 'fail', 'error', 'timeout', 'interrupted'):
        return str(info.get('reason', status or 'failed'))
    return ''


def plate_layout(info: dict[str, Any], default: PlateLayout) -> PlateLayout:
    """The plates of the run (run_sim_params); `default` without a readable experiment file."""
    params = run_sim_params(info)
    try:
        return default if params is None else PlateLayout.from_sim_params(params)
    except (KeyError, TypeError, ValueError):
        return default


def run_gravity(info: dict[str, Any]) -> float:
    """The gravity the run was simulated with (m/s^2): its experiment file's, else config/sim.yaml's."""
    params = run_sim_params(info)
    return float((params or _sim_defaults())['gravity'])


def analyse_run(run: RunData, info: dict[str, Any], opts: AnalysisOptions) -> RunResult:
    """One run: strides on the plates, normalised traces, per-stride numbers, slip."""
    warnings = list(run.warnings)
    plates = plate_layout(info, opts.plates)
    mass = run.robot.mass_kg if run.robot else run.plan.number('mass_kg')
    if not math.isfinite(mass) or mass <= 0.0:
        msg = f'{run.path}: no robot mass (neither /robot_description nor mass_kg in the plan)'
        raise BagReadError(msg)
    gravity = run_gravity(info)
    weight = mass * gravity
    fz = run.plate_force[:, 2]
    contacts = an.segment_contacts(run.plate_t, fz, on=opts.on_fraction * weight,
                                   off=opts.off_fraction * weight, min_gap_s=opts.min_gap_s,
                                   min_contact_s=opts.min_contact_s)
    strides = an.strides_from_contacts(contacts)
    x = run.position[:, 0]
    rims = _rims(run)
    if rims is not None:
        wide = _rims(run, contact_tol=0.01)
        assert wide is not None
        edge = RIM_HALF_WIDTH_M
        mask = an.contacts_on_plates(strides, run.joint_t, wide, x_min=plates.x_min, x_max=plates.x_max,
                                     y_min=plates.y_min + edge, y_max=plates.y_max - edge)
    else:
        reach = run.robot.reach_m if run.robot else 0.35
        mask = an.strides_on_plates(strides, run.odom_t, x, x_min=plates.x_min, x_max=plates.x_max,
                                    reach=reach)
    # The plates must have measured the whole stride: recorded from before to after it, and no
    # wrench lost during it (an overloaded recorder drops messages).
    mask &= (strides.start >= run.plate_t[0]) & (strides.end <= run.plate_t[-1])
    dt = float(np.median(np.diff(run.plate_t))) if run.plate_t.size > 1 else 0.0
    lost = round(float(run.plate_t[-1] - run.plate_t[0]) / dt) + 1 - run.plate_t.size if dt > 0 else 0
    if lost > 0:
        gap_free = an.without_gaps(strides, run.plate_t, max_dt=1.5 * dt)
        warnings.append(f'{run.path}: {lost} plate wrench samples missing '
                        f'({100 * lost / (lost + run.plate_t.size):.1f} %); {int(np.sum(mask & ~gap_free))} '
                        'strides with gaps left out')
        mask &= gap_free
    valid = strides.select(mask)
    s = an.grid(opts.samples)
    traces = {
        'vx': an.normalise(run.odom_t, run.velocity[:, 0], valid, s),
        'vz': an.normalise(run.odom_t, run.velocity[:, 2], valid, s),
        'fx': an.normalise(run.plate_t, run.plate_force[:, 0], valid, s),
        'fz': an.normalise(run.plate_t, fz, valid, s),
    }
    com = _com_velocity(run)
    for c, i in zip(COM_CHANNELS, (0, 2), strict=True):
        traces[c] = an.normalise(run.joint_t, com[:, i], valid, s) if com is not None else \
            np.empty((0, s.size))
    pitch = an.normalise(run.odom_t, np.degrees(run.pitch), valid, s)
    speed = an.stride_speed(run.odom_t, x, valid)
    fow = an.stride_mean(run.plate_t, fz, valid) / weight  # per stride; pooled weighted by period below
    slip = _slip(run.joint_t, rims or [], valid)
    end = run.end_reason or 'no final status'
    failed = _json_failed(info) or ('' if run.end_reason == 'duration reached' else end)
    return RunResult(path=run.path, ok=not failed, reason=failed or end, strides=valid, detected=len(strides),
                     traces=traces,
                     pitch_deg=pitch, speed=speed, force_over_weight=fow, slip=slip, plan=run.plan, mass=mass,
                     gravity=gravity, messages=run.message_count, warnings=warnings,
                     course=analyse_course(run))


def _body_at_joint_times(run: RunData) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Odometry position, rotation (body to world) and world velocity at the joint-state times."""
    t = run.joint_t
    position = np.stack([np.interp(t, run.odom_t, run.position[:, i]) for i in range(3)], axis=1)
    quat = np.stack([np.interp(t, run.odom_t, run.quaternion[:, i]) for i in range(4)], axis=1)
    quat /= np.linalg.norm(quat, axis=1)[:, None]
    velocity = np.stack([np.interp(t, run.odom_t, run.velocity[:, i]) for i in range(3)], axis=1)
    return position, rotation_matrices(quat), velocity


def _com_velocity(run: RunData) -> FloatArray | None:
    """Whole-robot CoM velocity (world, (n, 3)) at the joint-state times; None without link masses."""
    rb = run.robot
    if rb is None or rb.masses is None or run.joint_t.size < 2:
        return None
    names = list(run.joint_names)
    legs = list(rb.hip_xyz)
    if not all(f'{leg}_hip' in names and f'{leg}_knee' in names for leg in legs):
        return None
    q = np.stack([run.joint_position[:, names.index(f'{leg}_hip')] for leg in legs], axis=1)
    psi = np.stack([run.joint_position[:, names.index(f'{leg}_knee')] for leg in legs], axis=1)
    position, rotation, velocity = _body_at_joint_times(run)
    _, v = an.whole_robot_com(run.joint_t, position, velocity, rotation, q, psi, rb.masses)
    return v


def _rims(run: RunData, contact_tol: float = 0.005) -> list[an.RimKinematics] | None:
    """Every leg's rim kinematics at the joint-state times (None without a URDF)."""
    if run.robot is None:
        return None
    t = run.joint_t
    position = np.stack([np.interp(t, run.odom_t, run.position[:, i]) for i in range(3)], axis=1)
    quat = np.stack([np.interp(t, run.odom_t, run.quaternion[:, i]) for i in range(4)], axis=1)
    quat /= np.linalg.norm(quat, axis=1)[:, None]
    rotation = rotation_matrices(quat)
    omega = np.stack([np.interp(t, run.odom_t, run.angular_velocity[:, i]) for i in range(3)], axis=1)
    names = list(run.joint_names)
    rb = run.robot
    out = []
    for leg, (hx, hy, hz) in rb.hip_xyz.items():
        if f'{leg}_hip' not in names or f'{leg}_knee' not in names:
            return None
        i, k = names.index(f'{leg}_hip'), names.index(f'{leg}_knee')
        geom = an.LegGeometry(hip_x=hx, hip_z=hz, knee_x=rb.knee_offset[0], knee_z=rb.knee_offset[2],
                              rim_cx=rb.rim_center[0], rim_cz=rb.rim_center[1], r=rb.rim_radius_m, hip_y=hy)
        out.append(an.rim_kinematics(t, position, rotation, omega, run.joint_position[:, i],
                                     run.joint_position[:, k], run.joint_velocity[:, i],
                                     run.joint_velocity[:, k], geom, contact_tol=contact_tol))
    return out


def _slip(t: FloatArray, rims: Sequence[an.RimKinematics], strides: an.Strides) -> FloatArray:
    """|slip velocity| of every rim sample in contact during the strides."""
    sel = np.zeros(t.size, dtype=bool)
    for a, b in zip(strides.start, strides.end, strict=True):
        sel |= (t >= a) & (t <= b)
    parts = [np.abs(r.slip[r.contact & sel]) for r in rims]
    return np.concatenate(parts) if parts else np.empty(0)


def load_experiments(folders: Sequence[Path | str], opts: AnalysisOptions | None = None
                     ) -> tuple[list[Experiment], list[str]]:
    """Read and analyse every run; (experiments in order of appearance, warnings)."""
    opts = opts or AnalysisOptions()
    experiments: dict[str, Experiment] = {}
    warnings: list[str] = []
    for name, run_dir, bag in find_runs(folders):
        info = _run_json(run_dir)
        exp = None
        try:
            data = read_run(bag)
            mode = control_mode(data)
            if mode != 'open_loop':  # the same experiment file run closed loop is another experiment
                name = f'{name} [{mode}]'
            exp = experiments.setdefault(name, Experiment(name))
            result = analyse_run(data, info, opts)
        except BagReadError as exc:
            exp = exp or experiments.setdefault(name, Experiment(name))
            reason = _json_failed(info)
            if not reason:
                raise
            exp.failed_unreadable.append(f'{bag}: {reason}')
            warnings.append(f'{exc} (run recorded as failed: {reason})')
            continue
        warnings.extend(result.warnings)
        exp.runs.append(result)
    return list(experiments.values()), warnings


def _f(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def summarise(exp: Experiment, opts: AnalysisOptions | None = None) -> dict[str, Any]:
    """The summary.json entry of one experiment (plus traces for the figures under '_traces')."""
    opts = opts or AnalysisOptions()
    s = an.grid(opts.samples)
    runs = exp.runs
    plan = runs[0].plan if runs else None
    empty = np.empty((0, s.size))
    cat = {c: np.concatenate([r.traces[c] for r in runs]) if runs else empty for c in TRACES}
    pitch = np.concatenate([r.pitch_deg for r in runs]) if runs else np.empty((0, s.size))
    stride_list = [r.strides for r in runs]
    ff = np.concatenate([st.flight_fraction for st in stride_list]) if runs else np.empty(0)
    speed = np.concatenate([r.speed for r in runs]) if runs else np.empty(0)
    fow = np.concatenate([r.force_over_weight for r in runs]) if runs else np.empty(0)
    slip = np.concatenate([r.slip for r in runs]) if runs else np.empty(0)
    periods = np.concatenate([st.period for st in stride_list]) if runs else np.empty(0)
    stats = {c: an.mean_std(cat[c]) for c in TRACES}
    model = an.model_on_grid(plan.prediction, s, plan.number('period_s')) if plan else np.full((4, s.size),
                                                                                            np.nan)
    n = int(ff.size)

    def has(c: str) -> bool:
        return n > 0 and stats[c].n > 0

    rmse = {c: _f(an.rmse(stats[c].mean, model[MODEL_ROW[c]])) if has(c) else None for c in TRACES}
    offset = {c: _f(float(np.mean(stats[c].mean - model[MODEL_ROW[c]]))) if has(c) else None for c in TRACES}
    avg_speed = float(np.mean(speed)) if n else math.nan
    weight = runs[0].mass * runs[0].gravity if runs else math.nan
    std_norm = {c: float(np.mean(stats[c].std)) if n else math.nan for c in CHANNELS}
    repeat = (std_norm['vx'] + std_norm['vz']) / 2.0 + (std_norm['fx'] + std_norm['fz']) / (2.0 * weight) \
        if n else math.nan
    c_t = plan.number('c_t_per_leg_nms') if plan else math.nan
    tau = plan.number('tau_tripod_nm') if plan else math.nan
    tdr = c_t > 0.0 if math.isfinite(c_t) else (math.isfinite(tau) and tau != 0.0)
    requested = plan.number('speed_mps') if plan else math.nan
    ff_model = plan.number('flight_fraction') if plan else math.nan
    fz_mg = rmse['fz'] / weight if rmse['fz'] is not None else None
    goals = {
        'speed_within_5_percent': _goal(abs(avg_speed / requested - 1.0) if n else math.nan, 0.05),
        'flight_fraction_within_7_points': _goal(abs(float(np.mean(ff)) - ff_model) if n else math.nan, 0.07),
        'com_vz_rmse_mps': _goal(rmse['com_vz'] if rmse['com_vz'] is not None else math.nan,
                                 GOAL_COM_VZ_RMSE_MPS),
        'fz_rmse_mg': _goal(fz_mg if fz_mg is not None else math.nan, GOAL_FZ_RMSE_MG),
    }
    return {
        'requested_speed_mps': _f(plan.number('speed_mps')) if plan else None,
        'model_average_speed_mps': _f(plan.number('average_speed_mps')) if plan else None,
        'average_speed_mps': _f(avg_speed),
        'speed_std_mps': _f(float(np.std(speed))) if n else None,
        'flight_fraction': {'mean': _f(float(np.mean(ff))) if n else None,
                            'std': _f(float(np.std(ff))) if n else None,
                            'model': _f(plan.number('flight_fraction')) if plan else None},
        'period_s': {'mean': _f(float(np.mean(periods))) if n else None,
                     'model': _f(plan.number('period_s')) if plan else None},
        'pitch_amplitude_deg': _f(float(np.mean(an.amplitude(pitch)))) if n else None,
        # Momentum balance: the plates' vertical impulse over all whole strides / (m g total time).
        'vertical_force_over_weight': _f(float(np.sum(fow * periods) / np.sum(periods))) if n else None,
        'slip_speed_mps': {'mean': _f(float(np.mean(slip))) if slip.size else None,
                           'p90': _f(float(np.percentile(slip, 90))) if slip.size else None},
        # Stride-normalised RMSE against the model (/plan/prediction): body (/odom, the paper's cameras)
        # vx, vz; whole-robot CoM com_vx, com_vz (m/s); plate fx, fz (N) and over m g.
        'rmse': rmse,
        'rmse_over_weight': {c: _f(x / weight) if (x := rmse[c]) is not None else None for c in ('fx', 'fz')},
        'model_offset': offset,
        'goals': goals,
        'trace_std': {c: _f(v) for c, v in std_norm.items()},
        'repeatability': _f(repeat),
        'tdr_slip': bool(tdr),
        'damper': plan.values.get('damper') if plan else None,
        'mass_kg': _f(runs[0].mass) if runs else None,
        'strides': n,
        'strides_detected': sum(r.detected for r in runs),
        'runs_ok': sum(r.ok for r in runs),
        'runs_failed': sum(not r.ok for r in runs) + len(exp.failed_unreadable),
        'failures': [f'{r.path}: {r.reason}' for r in runs if not r.ok] + exp.failed_unreadable,
        'messages': sum(r.messages for r in runs),
        'planned_ics': planned_ics(plan.values if plan else {}),
        'course': _course_summary(runs),
        '_traces': {'s': s, 'stats': stats, 'model': model, 'pitch': pitch},
    }


def _course_summary(runs: Sequence[RunResult]) -> dict[str, Any]:
    """Issue 15's figures over an experiment's runs: the worst heading error and drift, and per run the
    strides to recover (within co.RECOVERY_BAND of the requested speed) and its stride speeds."""
    def worst(key: str) -> float | None:
        vals = [r.course[key] for r in runs if r.course.get(key) is not None]
        return max(vals) if vals else None

    return {
        'control': runs[0].course.get('control', 'open_loop') if runs else None,
        'heading_error_deg': worst('heading_error_deg'),
        'lateral_drift_m': worst('lateral_drift_m'),
        'recovery_band': co.RECOVERY_BAND,
        'runs': [{k: v for k, v in r.course.items() if not k.startswith('_')} for r in runs],
        '_series': [(r.course.get('_t'), r.course.get('_yaw_deg'), r.course.get('stride_t_s', []),
                     r.course.get('stride_speed_mps', []), r.course.get('disturbance_t_s')) for r in runs],
    }


def _goal(value: float, limit: float) -> dict[str, Any]:
    """A goal's measured value, its limit and whether it is met (None: not measured)."""
    ok = bool(value <= limit) if math.isfinite(value) else None
    return {'value': _f(value), 'limit': limit, 'met': ok}


#: Plan summary keys of the chosen fixed point and its robot limits (tdrslip_ros.nodes.plan_msgs), as
#: (label, key); the limits block lists its names under 'limits'.
_ICS_KEYS = (('beta deg', 'beta_deg'), ('alpha deg', 'alpha_star_deg'), ('v m/s', 'v_star_mps'),
             ('v~', 'v_star'), ('tau~', 'tau'), ('period ms', 'period_s'), ('flight %', 'flight_fraction'),
             ('recirculation rad/s', 'peak_recirculation_speed_radps'))


def planned_ics(values: dict[str, str]) -> dict[str, Any]:
    """The plan's touchdown state (the ICs), timing, criterion and limit margins, from the
    /plan/summary key-values recorded in the bag (numbers as floats, absent keys left out)."""
    out: dict[str, Any] = {}
    for _, key in _ICS_KEYS:
        try:
            out[key] = float(values[key])
        except (KeyError, ValueError):
            continue
    out['criterion'] = values.get('criterion')
    out['margins'] = {}
    for name in values.get('limits', '').split():
        try:
            out['margins'][name] = float(values[f'limit_{name}_margin'])
        except (KeyError, ValueError):
            continue
    return out


def ics_table(summary: dict[str, dict[str, Any]]) -> list[str]:
    """Markdown lines: the planned ICs of the experiments side by side (the paper compares leg
    settings at similar ICs), with the margins of the robot limits."""
    names = sorted({n for v in summary.values() for n in v.get('planned_ics', {}).get('margins', {})})
    lines = ['', '## Planned fixed points (from /plan/summary)', '',
             '| experiment | criterion | ' + ' | '.join(label for label, _ in _ICS_KEYS)
             + ''.join(f' | margin {n}' for n in names) + ' |',
             '|---|---|' + '---|' * (len(_ICS_KEYS) + len(names))]
    scale = {'period_s': 1e3, 'flight_fraction': 100.0}
    for k, v in summary.items():
        ics = v.get('planned_ics', {})
        cells = [_fmt(ics[key] * scale.get(key, 1.0), '.4g') if key in ics else '-' for _, key in _ICS_KEYS]
        cells += [_fmt(ics['margins'].get(n), '.3g') for n in names]
        lines.append(f"| {k} | {ics.get('criterion') or '-'} | " + ' | '.join(cells) + ' |')
    return lines


def _verdict(oks: Sequence[bool]) -> str:
    """'agrees' when every comparison holds, 'partly agrees' when some do, 'differs' when none do."""
    if not oks:
        return 'n/a'
    if all(oks):
        return 'agrees'
    return 'partly agrees' if any(oks) else 'differs'


def comparison(summary: dict[str, dict[str, Any]]) -> list[dict[str, str]]:
    """The paper's observations (Sec. IV), each with the computed values and a verdict."""
    rows: list[dict[str, str]] = []
    ffs = {k: v['flight_fraction']['mean'] for k, v in summary.items()
           if v['flight_fraction']['mean'] is not None}
    inside = [k for k, f in ffs.items() if 0.35 <= f <= 0.40]
    rows.append({'observation': 'flight for 35-40 % of the period',
                 'computed': ', '.join(f'{k} {100 * f:.1f} %' for k, f in ffs.items()) or 'no strides',
                 'verdict': _verdict([k in inside for k in ffs])})
    pairs = []
    for k, v in summary.items():
        if not v['tdr_slip'] or not v['strides']:
            continue
        for k2, v2 in summary.items():
            if not v2['tdr_slip'] and v2['strides'] and v2['requested_speed_mps'] is not None and \
                    v['requested_speed_mps'] is not None and \
                    abs(v2['requested_speed_mps'] - v['requested_speed_mps']) < 0.05:
                pairs.append((k, k2))

    def paired(title: str, key: str, better: str) -> None:
        vals = []
        oks = []
        for tdr, rs in pairs:
            a, b = _get(summary[tdr], key), _get(summary[rs], key)
            if a is None or b is None:
                continue
            vals.append(f'{tdr} {a:.3g} vs {rs} {b:.3g}')
            oks.append(a < b if better == 'lower' else a > b)
        rows.append({'observation': title, 'computed': '; '.join(vals) or 'needs R-SLIP and TDR-SLIP runs at '
                     'the same speed', 'verdict': _verdict(oks)})

    paired('TDR-SLIP runs repeat better (smaller std across runs)', 'repeatability', 'lower')
    paired('TDR-SLIP suppresses body pitch vibration', 'pitch_amplitude_deg', 'lower')
    paired('TDR-SLIP slips more', 'slip_speed_mps.mean', 'higher')
    follows = []
    oks = []
    for k, v in summary.items():
        if not v['strides']:
            continue
        # The model's point mass is the whole robot: its CoM when the bag has the URDF's masses.
        cx, cz = ('com_vx', 'com_vz') if v['rmse'].get('com_vx') is not None else ('vx', 'vz')
        off, rx, rz = v['model_offset'][cx], v['rmse'][cx], v['rmse'][cz]
        if off is None or rx is None or rz is None:
            continue
        resid = math.sqrt(max(rx * rx - off * off, 0.0))  # RMSE left once the mean offset is removed
        what = 'CoM' if cx == 'com_vx' else 'body'
        follows.append(f'{k}: {what} Vx offset {off:+.3f} m/s (rest {resid:.3f}), Vz RMSE {rz:.3f} m/s')
        oks.append(resid < abs(off) and rz < 0.1)
    rows.append({'observation': 'forward speed follows the model with an offset, vertical velocity closely',
                 'computed': '; '.join(follows) or 'no strides',
                 'verdict': _verdict(oks)})
    return rows


def _get(entry: dict[str, Any], key: str) -> float | None:
    value: Any = entry
    for part in key.split('.'):
        value = value.get(part) if isinstance(value, dict) else None
    return float(value) if isinstance(value, (int, float)) else None


def _fmt(x: Any, spec: str = '.3f') -> str:
    return '-' if x is None else format(x, spec)


def markdown(summary: dict[str, dict[str, Any]], rows: list[dict[str, str]], warnings: Sequence[str]) -> str:
    lines = ['# Running experiments: analysis from the bags', '',
             '| experiment | runs ok/failed | strides | requested m/s | average m/s | flight % (model) '
             '| pitch amp. deg | Fz / mg | slip m/s | RMSE CoM Vx / Vz m/s | RMSE body Vx / Vz m/s '
             '| RMSE Fx / Fz N | RMSE Fz / mg |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for k, v in summary.items():
        ff = v['flight_fraction']
        flight = '-' if ff['mean'] is None else f"{100 * ff['mean']:.1f} +- {100 * ff['std']:.1f}"
        if ff['model'] is not None:
            flight += f" ({100 * ff['model']:.1f})"
        r = v['rmse']
        lines.append(
            f"| {k} | {v['runs_ok']}/{v['runs_failed']} | {v['strides']} | {_fmt(v['requested_speed_mps'])} "
            f"| {_fmt(v['average_speed_mps'])} | {flight} | {_fmt(v['pitch_amplitude_deg'], '.2f')} "
            f"| {_fmt(v['vertical_force_over_weight'])} | {_fmt(v['slip_speed_mps']['mean'])} "
            f"| {_fmt(r['com_vx'])} / {_fmt(r['com_vz'])} | {_fmt(r['vx'])} / {_fmt(r['vz'])} "
            f"| {_fmt(r['fx'], '.2f')} / {_fmt(r['fz'], '.2f')} "
            f"| {_fmt(v['rmse_over_weight']['fz'], '.2f')} |")
    lines += ['', '## Goals (issue 11)', '', '| experiment | speed within 5 % | flight within 7 points '
              f'| CoM Vz RMSE <= {GOAL_COM_VZ_RMSE_MPS:g} m/s | Fz RMSE <= {GOAL_FZ_RMSE_MG:g} m g |',
              '|---|---|---|---|---|']
    def cell(g: dict[str, Any], name: str, spec: str) -> str:
        met = {True: 'yes', False: 'NO', None: '-'}[g[name]['met']]
        return f"{met} ({_fmt(g[name]['value'], spec)})"

    for k, v in summary.items():
        g = v['goals']
        lines.append(f"| {k} | {cell(g, 'speed_within_5_percent', '.3f')} | "
                     f"{cell(g, 'flight_fraction_within_7_points', '.3f')} | "
                     f"{cell(g, 'com_vz_rmse_mps', '.3f')} | {cell(g, 'fz_rmse_mg', '.2f')} |")
    lines += ics_table(summary)
    lines += ['', '## The paper\'s observations', '', '| observation | computed | verdict |', '|---|---|---|']
    lines += [f"| {r['observation']} | {r['computed']} | {r['verdict']} |" for r in rows]
    failures = [f for v in summary.values() for f in v['failures']]
    if failures:
        lines += ['', '## Failed runs', ''] + [f'- {f}' for f in failures]
    if warnings:
        lines += ['', '## Warnings', ''] + [f'- {w}' for w in warnings]
    lines += ['', 'Strides: touchdown to touchdown from the plates\' summed vertical force (hysteresis '
              '0.2 / 0.05 m g, bounces < 10 ms merged, contacts < 10 ms dropped), only strides in which '
              'every rim touching the ground is over the plates; time normalised by each stride\'s period, '
              'the model by its own period, aligned at touchdown. Slip: rim contact-point velocity from '
              'planar kinematics (odometry + joint states). Fz / mg: mean plate force over whole strides '
              'against the weight (momentum balance). CoM Vx, Vz: the whole robot\'s centre of mass (URDF '
              'link masses, /odom and /joint_states), the model\'s point mass; body Vx, Vz: /odom, the body '
              'box alone, as the paper\'s cameras saw it. The plate Fz RMSE is dominated by the touchdown '
              'spike of the legs\' mass meeting the ground, which the massless-leg model cannot have.', '']
    return '\n'.join(lines)


def figures(summary: dict[str, dict[str, Any]], out: Path) -> list[Path]:
    """Fig. 8 (rows: experiments, columns Vx, Vz, Fx, Fz; mean +- std of the body and of the whole-robot
    CoM, model dashed, RMSE against the model: of the CoM where measured) and Fig. 9 (pitch)."""
    from matplotlib.figure import Figure  # the Figure API: no pyplot, no global backend

    names = list(summary)
    rows = max(len(names), 1)
    fig = Figure(figsize=(14, 2.4 * rows + 0.6))
    axes = fig.subplots(rows, 4, squeeze=False, sharex=True)
    for i, name in enumerate(names):
        tr = summary[name]['_traces']
        s = tr['s']
        for j, c in enumerate(CHANNELS):
            ax = axes[i][j]
            st = tr['stats'][c]
            com = tr['stats'].get(f'com_{c}')
            body = 'body (/odom)' if com is not None and com.n else 'sim'
            if st.n:
                ax.plot(s, st.mean, 'C0-', lw=1.2, label=f'{body} (n = {st.n})')
                ax.fill_between(s, st.mean - st.std, st.mean + st.std, color='C0', alpha=0.2, lw=0)
            if com is not None and com.n:
                ax.plot(s, com.mean, 'C1-', lw=1.5, label='whole-robot CoM')
                ax.fill_between(s, com.mean - com.std, com.mean + com.std, color='C1', alpha=0.2, lw=0)
            ax.plot(s, tr['model'][j], 'k--', lw=1.2, label='model')
            rm = summary[name]['rmse']
            key = f'com_{c}' if rm.get(f'com_{c}') is not None else c
            if rm.get(key) is not None:
                ax.text(0.98, 0.95, f"RMSE {rm[key]:.3g}", transform=ax.transAxes, ha='right', va='top',
                        fontsize=7)
            if i == 0:
                ax.set_title(CHANNEL_LABELS[c])
            if j == 0:
                ax.set_ylabel(name, fontsize=8)
            if i == rows - 1:
                ax.set_xlabel('stride time / period')
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    p8 = out / 'fig8_strides.png'
    fig.savefig(p8, dpi=100)
    fig = Figure(figsize=(6, 1.8 * rows + 0.6))
    axes = fig.subplots(rows, 1, squeeze=False, sharex=True)
    for i, name in enumerate(names):
        ax = axes[i][0]
        tr = summary[name]['_traces']
        pitch = tr['pitch']
        for row in pitch:
            ax.plot(tr['s'], row, color='0.6', lw=0.6)
        if len(pitch):
            ax.plot(tr['s'], pitch.mean(axis=0), 'C3-', lw=1.5)
        amp = summary[name]['pitch_amplitude_deg']
        ax.set_ylabel('pitch (deg)', fontsize=8)
        ax.set_title(f'{name}: amplitude {_fmt(amp, ".2f")} deg', fontsize=9)
    axes[-1][0].set_xlabel('stride time / period')
    fig.tight_layout()
    p9 = out / 'fig9_pitch.png'
    fig.savefig(p9, dpi=100)
    return [p8, p9, course_figure(summary, out)]


def course_figure(summary: dict[str, dict[str, Any]], out: Path) -> Path:
    """Issue 15: stride speed against stride number and heading against time, every experiment (open
    and closed loop of one file are separate experiments) in one pair of axes, the disturbance marked."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 4))
    ax_v, ax_h = fig.subplots(1, 2)
    for i, (name, entry) in enumerate(summary.items()):
        c = entry.get('course') or {}
        style = '-' if c.get('control') == 'stride_feedback' else '--'
        for j, (t, yaw, st, sv, td) in enumerate(c.get('_series', [])):
            label = name if j == 0 else None
            if st:
                k = np.arange(len(st))
                ax_v.plot(k, sv, style, color=f'C{i}', marker='.', lw=1, label=label)
                if td is not None:
                    ax_v.axvline(float(np.searchsorted(np.asarray(st), td)) - 0.5, color=f'C{i}', lw=0.5,
                                 ls=':')
            if t is not None:
                ax_h.plot(t, yaw - yaw[0], style, color=f'C{i}', lw=1, label=label)
                if td is not None:
                    ax_h.axvline(td, color=f'C{i}', lw=0.5, ls=':')
        req = entry.get('requested_speed_mps')
        if req:
            ax_v.axhspan(req * (1 - co.RECOVERY_BAND), req * (1 + co.RECOVERY_BAND), color='0.9', zorder=0)
    ax_v.set_xlabel('model stride since the ramp end')
    ax_v.set_ylabel('stride speed (m/s); band: requested +- 5 %')
    ax_h.set_xlabel('sim time (s)')
    ax_h.set_ylabel('heading - heading at t = 0 (deg)')
    if ax_h.get_legend_handles_labels()[1]:  # no legend without a heading trace to name
        ax_h.legend(fontsize=7)
    fig.tight_layout()
    path = out / 'course.png'
    fig.savefig(path, dpi=100)
    return path


def write_report(folders: Sequence[Path | str], out: Path | str, opts: AnalysisOptions | None = None,
                 *, plots: bool = True) -> tuple[dict[str, dict[str, Any]], list[str], list[dict[str, str]]]:
    """Analyse the folders and write summary.json, summary.md and the figures into ``out``."""
    opts = opts or AnalysisOptions()
    experiments, warnings = load_experiments(folders, opts)
    summary = {e.name: summarise(e, opts) for e in experiments}
    rows = comparison(summary)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if plots:
        figures(summary, out)
    public = {k: {kk: ({c: cv for c, cv in vv.items() if not c.startswith('_')} if kk == 'course' else vv)
                  for kk, vv in v.items() if not kk.startswith('_')} for k, v in summary.items()}
    doc = {'experiments': public, 'comparison': rows, 'warnings': list(warnings)}
    (out / 'summary.json').write_text(json.dumps(doc, indent=2) + '\n')
    (out / 'summary.md').write_text(markdown(summary, rows, warnings))
    return public, warnings, rows
