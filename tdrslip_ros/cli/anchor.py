"""``tdrslip anchor``: identify the template-to-anchor correction from simulated runs (issue 11).

    tdrslip anchor identify [--out config/anchor.yaml] [--dampers none,500k,1M] [--taus ...]
                            [--betas-deg 74:90:2] [--duration 5] [--window 1.5] [--max-plans N]
    tdrslip anchor show [FILE] [--stance-s S --flight-s S]

identify: fixed points of the robot's model (config/robot.yaml) for every damper x torque x
landing angle, kept when stable (marginally for R-SLIP) and executable (the gait's recirculation
within robot.hip_speed_limit); the robot alone runs each (hexapod_sim_node.tools.run_offline, 2 s ramp,
on a runway long and wide enough that no run leaves it); the whole-robot CoM speed and the flight
fraction over the last `--window` s are fitted by tdrslip_core.planning.anchor.fit_anchor_model and
written, with every run, as YAML.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
from pathlib import Path
from typing import Any

from tdrslip_ros.cli.damper import _positive_float as _positive


def _floats(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(v) for v in text.split(','))
    except ValueError:
        raise argparse.ArgumentTypeError(f'must be comma-separated numbers, got {text!r}') from None


def _ints(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(v) for v in text.split(','))
    except ValueError:
        raise argparse.ArgumentTypeError(f'must be comma-separated integers, got {text!r}') from None


def _range_deg(text: str) -> tuple[float, ...]:
    """'a:b:s' (b excluded) or a comma list, in degrees."""
    if ':' not in text:
        return _floats(text)
    try:
        a, b, s = (float(v) for v in text.split(':'))
    except ValueError:
        raise argparse.ArgumentTypeError(f'must be START:STOP:STEP in degrees, got {text!r}') from None
    if s <= 0.0 or b <= a:
        raise argparse.ArgumentTypeError(f'{text!r}: need STOP > START and STEP > 0')
    return tuple(a + s * i for i in range(math.ceil((b - a) / s - 1e-9)))


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        'anchor', help='template-to-anchor correction identified from simulated runs',
        description='How the simulated robot runs a TDR-SLIP plan: speed ratio and flight fraction, '
                    'identified from runs of the robot alone (tdrslip_core.planning.anchor).')
    sub = parser.add_subparsers(dest='anchor_command', metavar='SUBCOMMAND', required=True)
    ident = sub.add_parser('identify', help='run the robot on a family of plans and fit the correction',
                           description=__doc__.split('\n\n')[2] if __doc__ else None)
    ident.add_argument('--out', type=Path, default=None,
                       help='YAML to write (default: anchor.yaml next to config/robot.yaml)')
    ident.add_argument('--dampers', default='none,500k,1M', help='damper settings (comma-separated)')
    ident.add_argument('--taus', type=_floats, default=(0.3, 0.5, 0.7, 0.9),
                       help='dimensionless tripod torques of the TDR-SLIP settings (R-SLIP: 0)')
    ident.add_argument('--betas-deg', type=_range_deg, default=_range_deg('74:90:2'),
                       help='landing angles, START:STOP:STEP or a list (deg)')
    ident.add_argument('--min-period-s', type=_positive, default=0.1)
    ident.add_argument('--max-period-s', type=_positive, default=0.4)
    ident.add_argument('--duration', type=_positive, default=5.0, help='sim seconds per run')
    ident.add_argument('--window', type=_positive, default=1.5, help='measured over the last this many s')
    ident.add_argument('--max-plans', type=int, default=0, help='at most this many plans, spread over the '
                       'periods (0: all)')
    ident.add_argument('--atlas', type=Path, default=None,
                       help="with --speeds: the planner's atlas (tdrslip plan --atlas)")
    ident.add_argument('--speeds', type=_floats, default=None,
                       help='requested speeds (m/s, comma-separated): run every feasible stable fixed point '
                            'the planner chooses from at each (robot limits of config/robot.yaml, landing '
                            'angles within --betas-deg), instead of the torque x landing-angle grid')
    ident.add_argument('--experiment', type=Path, default=None,
                       help="run as this experiment file's simulator does (its hexapod_sim disturbances: "
                            "friction, ground, initial-pose noise) and measure where its force plates are "
                            "(the whole-robot CoM's speed across the plates' x span) instead of --window")
    ident.add_argument('--seeds', type=_ints, default=(0,),
                       help='simulator seeds: each plan runs once per seed (comma-separated)')
    ident.add_argument('--workers', type=int, default=1, help='runs in parallel processes')
    ident.set_defaults(func=_identify)
    show = sub.add_parser('show', help='print an anchor model and, for a plan, its prediction')
    show.add_argument('file', nargs='?', type=Path, default=None, help='default: config/anchor.yaml')
    show.add_argument('--stance-s', type=_positive, default=None)
    show.add_argument('--flight-s', type=_positive, default=None)
    show.add_argument('--speed', type=_positive, default=math.nan, help="the plan's template speed (m/s)")
    show.add_argument('--beta-deg', type=float, default=math.nan, help="the plan's landing angle (deg)")
    show.add_argument('--tau', type=float, default=math.nan, help="the plan's tau~")
    show.add_argument('--setting', default='', help="leg setting (damper) of the plan; '' = pooled model")
    show.set_defaults(func=_show)


def default_path() -> Path:
    from tdrslip_ros.io.share import config_dir

    return config_dir() / 'anchor.yaml'


def load_model(path: Path) -> Any:
    """The AnchorSet in a YAML file (one-line errors naming the file)."""
    import yaml

    from tdrslip_core.planning.anchor import AnchorSet
    from tdrslip_ros.cli import CliError
    from tdrslip_ros.io.params_files import parse_yaml

    try:
        # libyaml's parser: the identified file is large (every planner loads it).
        doc = parse_yaml(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise CliError(f'{path}: cannot read the anchor model: {exc}') from None
    return AnchorSet.from_dict(doc, source=str(path))


def _family(args: argparse.Namespace, robot: Any) -> list[tuple[str, str, Any, float, float]]:
    """(label, damper, plan, average speed in m/s, tau~) of every executable stable fixed point."""
    from tdrslip_core.damper import resolve_damper
    from tdrslip_core.maps.return_map import ASYMPTOTICALLY_STABLE, MARGINALLY_STABLE, find_fixed_points
    from tdrslip_core.planning.gait import plan_from_fixed_point, recirculation_speed_range
    from tdrslip_ros.cli import CliError
    from tdrslip_ros.cli.plan import robot_params

    out = []
    betas = [math.radians(b) for b in args.betas_deg]
    for damper in args.dampers.split(','):
        if damper not in robot.damper_settings:
            known = list(robot.damper_settings)
            raise CliError(f'--dampers: {damper!r} is not one of robot.damper_settings {known}')
        c_t = resolve_damper(damper)
        base = robot_params(robot, c_t=c_t)
        for tau in (0.0,) if c_t == 0.0 else args.taus:
            rp = dataclasses.replace(base, tau=tau * base.weight * base.l0 / base.legs_in_stance)
            for fp in find_fixed_points(rp.to_model(), betas):
                good = fp.stability == ASYMPTOTICALLY_STABLE or (
                    c_t == 0.0 and fp.stability == MARGINALLY_STABLE)  # R-SLIP: the energy eigenvalue is 1
                if not good or not fp.stride.ok:
                    continue
                plan, _ = plan_from_fixed_point(fp, rp, plan_id=1)
                if not args.min_period_s <= plan.period_s <= args.max_period_s:
                    continue
                if recirculation_speed_range(plan)[1] > robot.hip_speed_limit:
                    continue
                label = (f'{damper} tau~{tau:g} beta {math.degrees(fp.beta):.1f} deg '
                         f'v~ {fp.v:.3f} T {plan.period_s * 1e3:.0f} ms')
                out.append((label, damper, plan, fp.average_speed * rp.speed_scale, tau))
    return out


def _thinned(family: list[Any], max_plans: int) -> list[Any]:
    """At most ``max_plans`` of the family, spread over the periods (0: all)."""
    if not max_plans or len(family) <= max_plans:
        return family
    family = sorted(family, key=lambda x: x[2].period_s)
    if max_plans == 1:
        return family[:1]
    idx = sorted({round(i * (len(family) - 1) / (max_plans - 1)) for i in range(max_plans)})
    return [family[i] for i in idx]


def _planner_family(args: argparse.Namespace, robot: Any) -> list[tuple[str, str, Any, float, float]]:
    """(label, damper, plan, average speed in m/s, tau~) of every candidate the planner chooses from at
    each of ``args.speeds``: the feasible stable fixed points of its search with the robot limits,
    each with the recirculation shape the planner's limits check keeps (as the planner node
    publishes it), landing angles within the range of --betas-deg."""
    from tdrslip_core.maps.atlas import Atlas, AtlasError
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.gait import GaitError, plan_from_fixed_point
    from tdrslip_core.planning.planner import search_at_speed
    from tdrslip_core.planning.planner_index import PlannerIndex
    from tdrslip_ros.cli import CliError
    from tdrslip_ros.cli.plan import DEFAULT_GROUND_FRICTION, robot_limits, robot_params

    try:
        atlas = Atlas.load(args.atlas) if args.atlas is not None else None
    except AtlasError as exc:
        raise CliError(f'--atlas: {exc}') from None
    limits = robot_limits(leg=robot, hip_speed_limit=robot.hip_speed_limit,
                          hip_torque_limit=robot.hip_torque_limit, friction=robot.friction,
                          ground_friction=DEFAULT_GROUND_FRICTION)
    dampers = args.dampers.split(',')
    for damper in dampers:
        if damper not in robot.damper_settings:
            known = list(robot.damper_settings)
            raise CliError(f'--dampers: {damper!r} is not one of robot.damper_settings {known}')
    index = PlannerIndex(robot_params(robot, c_t=0.0, tau=0.0), atlas, limits=limits, dampers=dampers)
    lo, hi = math.radians(min(args.betas_deg)) - 1e-9, math.radians(max(args.betas_deg)) + 1e-9
    out, seen = [], set()
    for damper in dampers:
        branches = index.branches(damper)
        base = branches.base
        for v in args.speeds:
            search = search_at_speed(branches, v, limits=limits)
            for fp, report in search.solutions:
                key = (damper, v, round(math.degrees(fp.beta), 1), round(fp.params.tau, 2))
                if (report is not None and not report.feasible) or not lo <= fp.beta <= hi or key in seen:
                    continue  # infeasible, outside the angles, or one point found from two branches
                seen.add(key)
                rb = RobotParams.from_model(fp.params, mass=base.mass, l0=base.l0,
                                            legs_in_stance=base.legs_in_stance, g=base.g)
                shape = 2.0 if report is None else report.recirculation_shape
                try:
                    plan, _ = plan_from_fixed_point(fp, rb, plan_id=1, recirculation_shape=shape)
                except GaitError:
                    continue
                label = (f'{damper} v {v:g} tau~{fp.params.tau:.3f} beta {math.degrees(fp.beta):.2f} deg '
                         f'v~ {fp.v:.3f} T {plan.period_s * 1e3:.0f} ms p {shape:g}')
                out.append((label, damper, plan, fp.average_speed * base.speed_scale, fp.params.tau))
    return out


def _measure_job(job: tuple[Any, ...]) -> Any:
    return measure(*job)


def measure(plan: Any, template_speed: float, robot: Any, sim: Any, duration: float, window: float,
            label: str, x_window: tuple[float, float] | None = None, tau: float | None = None) -> Any:
    """One identification run of the robot alone on ``plan`` (average speed ``template_speed``,
    dimensionless torque ``tau``): an AnchorSample. Measured over the last ``window`` s, or with
    ``x_window`` (m) from the whole-robot CoM's first crossing of its start to that of its end
    (where an experiment's force plates measure its strides)."""
    import numpy as np

    from hexapod_sim_node.tools.run_offline import run_gait
    from tdrslip_core.planning.anchor import AnchorSample
    from tdrslip_core.planning.gait import WALK_START_DUTY, TripodGait

    gait = TripodGait(plan, start_s=0.5, ramp_s=2.0, start_duty=WALK_START_DUTY)
    run = run_gait(gait, duration, robot=robot, sim=sim, record_every=2, whole_robot_com=True)
    complete = run.t.size > 0 and run.t[-1] >= duration - 2 * sim.physics_step_s
    fault = None if complete else (run.fault or 'run ended early')
    speed = ff = math.nan
    if fault is None and run.com is not None and run.ground_fz is not None:
        if x_window is None:
            t0, t1 = duration - window, duration
        else:
            past = [np.flatnonzero(run.com[:, 0] >= x) for x in x_window]
            if past[1].size == 0:
                fault = f'the CoM did not reach x = {x_window[1]:g} m in {duration:g} s'
            t0, t1 = (float(run.t[p[0]]) if p.size else math.nan for p in past)
        sel = run.window(t0, t1)
        if fault is None and sel.sum() > 2:
            i, j = int(sel.nonzero()[0][0]), int(sel.nonzero()[0][-1])
            speed = float((run.com[j, 0] - run.com[i, 0]) / (run.t[j] - run.t[i]))
            ff = flight_fraction(run.t, run.ground_fz, t0, t1, robot.mass * sim.gravity)
    return AnchorSample(label=label, stance_s=plan.stance_s, flight_s=plan.flight_s,
                        template_speed=template_speed, anchor_speed=speed, anchor_flight_fraction=ff,
                        fault=fault, setting=robot.damper, beta_deg=math.degrees(plan.beta), tau=tau)


def flight_fraction(t: Any, fz: Any, t0: float, t1: float, weight: float) -> float:
    """Mean flight fraction of the strides within [t0, t1], strides found as the analysis finds
    them on the plates (tdrslip_ros.reporting.experiment_report.AnalysisOptions: hysteresis 0.2 / 0.05 m g,
    bounces and grazes under 10 ms ignored), here on the robot's whole vertical ground force."""
    import numpy as np

    from tdrslip_core.experiments.strides import segment_contacts, strides_from_contacts
    from tdrslip_ros.reporting.experiment_report import AnalysisOptions

    o = AnalysisOptions()
    c = segment_contacts(t, fz, on=o.on_fraction * weight, off=o.off_fraction * weight, min_gap_s=o.min_gap_s,
                         min_contact_s=o.min_contact_s)
    st = strides_from_contacts(c)
    inside = (st.start >= t0) & (st.end <= t1)
    return float(np.mean(st.flight_fraction[inside])) if np.any(inside) else math.nan


def _experiment_sims(path: Path, sim: Any) -> tuple[list[Any], tuple[float, float]]:
    """``sim`` with the experiment file's hexapod_sim disturbances, and its force plates' x span."""
    from hexapod_sim_node.robot_model import ConfigError, read_params_section
    from tdrslip_ros.cli import CliError
    from tdrslip_ros.graph import SIM_NODE

    try:
        params = read_params_section(path, '', (SIM_NODE,))
    except ConfigError as exc:
        raise CliError(f'--experiment {path}: {exc}') from None
    noise = ('ground_friction_noise', 'ground_height_noise', 'initial_position_noise',
             'initial_angle_noise_deg')
    changes = {k: float(params[k]) for k in noise if k in params}
    try:
        xs, ls = [float(v) for v in params['plate_x']], [float(v) for v in params['plate_length']]
    except (KeyError, TypeError, ValueError):
        raise CliError(f'--experiment {path}: no hexapod_sim plate_x / plate_length to measure on') from None
    ends = [(x - ln / 2, x + ln / 2) for x, ln in zip(xs, ls, strict=True)]
    span = (min(a for a, _ in ends), max(b for _, b in ends))
    return [dataclasses.replace(sim, **changes)], span


def _read_journal(path: Path) -> dict[str, Any]:
    """The runs of an interrupted identification's journal, by label (none: {})."""
    from tdrslip_core.planning.anchor import AnchorSample

    if not path.exists():
        return {}
    out = {}
    for line in path.read_text().splitlines():
        try:
            sample = AnchorSample.from_dict(json.loads(line))
        except ValueError:  # AnchorError too
            continue  # the line being written when it stopped
        out[sample.label] = sample
    return out


def _identify(args: argparse.Namespace) -> int:
    import yaml
    from tqdm import tqdm

    from hexapod_sim_node.robot_model import load_robot_config
    from hexapod_sim_node.world import load_sim_config
    from tdrslip_core.planning.anchor import fit_anchor_set
    from tdrslip_ros.cli import CliError

    if args.window >= args.duration - 2.5:
        raise CliError(f'--window {args.window:g} s must start after the 2.5 s start-up '
                       f'(--duration {args.duration:g})')
    robot = load_robot_config()
    # Long and wide runway: a fast plan or a drifting heading must not end a run early.
    sim = dataclasses.replace(load_sim_config(), runway_length=40.0, runway_width=40.0)
    if args.speeds is not None:
        family = _planner_family(args, robot)
    elif args.atlas is not None:
        raise CliError('--atlas goes with --speeds (the planner family)')
    else:
        family = _family(args, robot)
    family = _thinned(family, args.max_plans)
    if not family:
        raise CliError('no executable stable fixed point in the requested family')
    sims, x_window = [sim], None
    if args.experiment is not None:
        sims, x_window = _experiment_sims(args.experiment, sim)
    jobs = [(plan, speed, robot.with_damper(damper), dataclasses.replace(s, seed=seed), args.duration,
             args.window, label if len(args.seeds) == 1 else f'{label} seed {seed}', x_window, tau)
            for label, damper, plan, speed, tau in family for s in sims for seed in args.seeds]
    out = args.out or default_path()
    # Every finished run goes to a journal next to the output at once, and a run already in it is
    # not run again: an interrupted identification resumes where it stopped.
    journal = out.with_name(out.name + '.runs.jsonl')
    done = _read_journal(journal)
    todo = [j for j in jobs if j[6] not in done]
    with journal.open('a') as fh:
        def record(sample: Any) -> None:
            done[sample.label] = sample
            fh.write(json.dumps(sample.to_dict()) + '\n')
            fh.flush()

        if args.workers > 1:
            from concurrent.futures import ProcessPoolExecutor

            with ProcessPoolExecutor(args.workers) as pool:
                for sample in tqdm(pool.map(_measure_job, todo), total=len(todo), desc='anchor identify',
                                   unit='run'):
                    record(sample)
        else:
            for j in tqdm(todo, desc='anchor identify', unit='run'):
                record(_measure_job(j))
    samples = [done[j[6]] for j in jobs]
    models = fit_anchor_set(samples)
    where = f'over the last {args.window:g} s' if x_window is None else \
        f'across x = {x_window[0]:g}-{x_window[1]:g} m as {args.experiment}'
    header = ('# Template-to-anchor correction (tdrslip_core.planning.anchor), identified by\n'
              f'# `tdrslip anchor identify` ({len(family)} plans x {len(args.seeds)} seeds, '
              f'{args.duration:g} s runs,\n'
              f'# measured {where});\n'
              '# regenerate after changing config/robot.yaml, config/sim.yaml or the experiment file.\n'
              '# Not hand-edited.\n')
    out.write_text(header + yaml.safe_dump(models.to_dict(), sort_keys=False))
    journal.unlink()
    print(f'{out}: {sum(s.usable for s in samples)} of {len(samples)} runs usable')
    _print_models(models)
    return 0


def _print_models(models: Any) -> None:
    for key, m in models.models.items():
        n = sum(s.usable for s in m.samples if key == '*' or s.setting == key)
        tried = ', '.join(f'{k or "const"} {v:.3f}' for k, v in m.ratio_loo_sd.items())
        print(f'  {key}: {n} runs; speed ratio = {m.ratio_text()} (T_s, T_f in s, v in m/s, beta in deg; '
              f'residual sd {m.ratio_sd:.3f}{f"; leave-one-out sd: {tried}" if tried else ""}); '
              f'flight fraction = {m.flight_coef[0]:.3f} {m.flight_coef[1]:+.3f}/s T_s '
              f'{m.flight_coef[2]:+.3f}/s T_f (sd {m.flight_sd:.3f}); '
              f'T_s {m.stance_range_s[0]:.3f}-{m.stance_range_s[1]:.3f} s, '
              f'T_f {m.flight_range_s[0]:.3f}-{m.flight_range_s[1]:.3f} s')


def _show(args: argparse.Namespace) -> int:
    from tdrslip_ros.cli import CliError

    path = args.file or default_path()
    models = load_model(path)
    print(f'{path}:')
    _print_models(models)
    if (args.stance_s is None) != (args.flight_s is None):
        raise CliError('--stance-s and --flight-s go together')
    if args.stance_s is not None:
        model = models.for_setting(args.setting)
        from tdrslip_core.planning.anchor import AnchorError

        try:
            p = model.predict(args.stance_s, args.flight_s, args.speed, beta_deg=args.beta_deg, tau=args.tau)
        except AnchorError as exc:
            raise CliError(f'{exc}; give them with --speed, --beta-deg, --tau') from None
        print(f'plan T_s {args.stance_s:g} s, T_f {args.flight_s:g} s ({args.setting or "pooled"}): '
              f'speed ratio {p.speed_ratio:.3f} +- {p.speed_ratio_se:.3f} (s.e.; applied as '
              f'{p.significant_ratio:.3f}), anchor flight fraction {p.flight_fraction:.3f} (plan '
              f'{p.template_flight_fraction:.3f}, gap {p.flight_gap:+.3f})'
              f'{"" if p.inside else " - outside the identified range"}')
    return 0
