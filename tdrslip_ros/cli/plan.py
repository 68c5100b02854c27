"""``tdrslip plan``: the stable fixed point for a speed and a damper setting that the robot can run."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from tdrslip_core.planning.planner import ANCHOR_CRITERIA, CRITERIA
from tdrslip_ros.cli import CliError
from tdrslip_ros.cli.model import _non_negative

DEFAULT_ROBOT = Path('config/robot.yaml')
#: The ground's friction factor when no simulator config says otherwise (config/sim.yaml's
#: hexapod_sim ground_friction); the rim's robot.friction multiplies it.
DEFAULT_GROUND_FRICTION = 1.0


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        'plan', help='plan running at a forward speed with a damper setting',
        description='Most robust stable fixed point (largest 1 - max|eig|) whose average forward '
                    'speed matches the request to 1e-6 relative.')
    p.add_argument('--speed', type=float, required=True, help='average forward speed, m/s')
    p.add_argument('--damper', default='1M', help="none | 200k | 500k | 1M | a c_t value in N m s/rad")
    p.add_argument('--atlas', type=Path, default=None, help='atlas file (default: search afresh)')
    p.add_argument('--tau-rise-s', type=_non_negative('--tau-rise-s'), default=0.0,
                   help='hip torque rise time after touchdown, s (C1 smoothstep from 0 to the '
                        "planned torque; default 0: full torque at touchdown). An atlas of another "
                        "tau_rise is continued to this one")
    p.add_argument('--robot', type=Path, default=None,
                   help=f'robot params file (default {DEFAULT_ROBOT} if present, else Table I defaults)')
    p.add_argument('--anchor', type=Path, default=None,
                   help='anchor correction (tdrslip anchor identify, e.g. config/anchor.yaml): plan the '
                        'template speed at which the robot is predicted to run at --speed; with '
                        '--criterion anchor only the model file of that criterion (default: the '
                        'installed anchor.yaml next to robot.yaml), no speed correction')
    p.add_argument('--criterion', default='robust', choices=CRITERIA,
                   help='robust: largest stability margin; similar_ics: the paper\'s choice, touchdown '
                        'states closest to those of the other leg settings (none, 500k, 1M) at the speed; '
                        'anchor: the plan whose robot run the anchor model predicts closest to the '
                        'request and to its own flight fraction; anchor_similar_ics: similar_ics among '
                        'the points the anchor model predicts meet both goals, the speed well inside '
                        'its tolerance (at a template speed if needed)')
    p.add_argument('--ground-friction', type=float, default=DEFAULT_GROUND_FRICTION,
                   help="the ground's friction factor (config/sim.yaml ground_friction); the available "
                        "friction coefficient is robot.friction times it")
    p.add_argument('--no-limits', action='store_true',
                   help='plan the template alone (most robust, robot limits not applied); the limits block '
                        'still reports its demands with the cubic Hermite recirculation it is commanded with')
    p.add_argument('--json', action='store_true')
    p.set_defaults(func=cmd_plan)


def load_robot(path: Path | None) -> Any:
    """RobotParams (mass, geometry, k_t) from config/robot.yaml or another params file with the
    same robot.* keys, read by the simulator's own reader so both see the same robot."""
    from tdrslip_core.model.params import RobotParams

    if path is None and not DEFAULT_ROBOT.exists():
        return RobotParams()
    return robot_params(_robot_config(path), c_t=0.0, tau=0.0)


def robot_params(cfg: Any, **changes: Any) -> Any:
    """The RobotParams of a RobotConfig (its mass, hip height l0, rim, rest angle and spring), with
    ``changes`` (e.g. c_t, tau) on top."""
    from tdrslip_core.model.params import RobotParams

    return RobotParams(mass=cfg.mass, l0=cfg.l0, r=cfg.leg_r, phi0=cfg.phi0, k_t=cfg.k_t, **changes)


def _robot_config(path: Path | None) -> Any:
    """The RobotConfig of ``path`` (default config/robot.yaml if present, else the shipped one);
    a bad file is a CliError naming --robot."""
    from hexapod_sim_node.robot_model import ConfigError, load_robot_config

    if path is None and DEFAULT_ROBOT.exists():
        path = DEFAULT_ROBOT
    try:
        return load_robot_config(path)
    except (ConfigError, OSError) as exc:
        msg = f'--robot: {exc}'
        raise CliError(msg) from None


def robot_limits(*, leg: Any, hip_speed_limit: float, hip_torque_limit: float, friction: float,
                 ground_friction: float) -> Any:
    """RobotLimits from robot.* values (``leg``: a RobotConfig or LegGeometry): the leg's mass,
    centre of mass and inertia about the hip as the simulator's URDF has them."""
    from hexapod_sim_node.robot_model import leg_com_about_hip, leg_inertia_about_hip
    from tdrslip_core.planning.planner import RobotLimits

    return RobotLimits(hip_speed=hip_speed_limit, hip_torque=hip_torque_limit,
                       leg_inertia=leg_inertia_about_hip(leg), friction=friction * ground_friction,
                       leg_mass=leg.leg_mass, leg_com=leg_com_about_hip(leg))


def load_limits(path: Path | None, ground_friction: float) -> Any:
    """RobotLimits of the robot params file (default config/robot.yaml, else the shipped one)."""
    if not math.isfinite(ground_friction) or ground_friction <= 0.0:
        msg = f'--ground-friction = {ground_friction!r} must be a finite number > 0'
        raise CliError(msg)
    cfg = _robot_config(path)
    return robot_limits(leg=cfg, hip_speed_limit=cfg.hip_speed_limit, hip_torque_limit=cfg.hip_torque_limit,
                        friction=cfg.friction, ground_friction=ground_friction)


def limits_json(report: Any) -> dict[str, Any] | None:
    """The limits block: per limit demand, available value, margin (and unit, hard), plus the
    binding limit and the recirculation shape and peak speed. An unbounded demand (a torque needed
    beyond the no-load speed) is null."""
    if report is None:
        return None

    def num(x: float) -> float | None:
        return x if math.isfinite(x) else None

    d: dict[str, Any] = {c.name: {'demand': num(c.demand), 'available': c.available, 'margin': num(c.margin),
                                  'unit': c.unit, 'hard': c.hard} for c in report.checks}
    d['binding'] = report.binding.name
    d['feasible'] = report.feasible
    d['recirculation_shape'] = report.recirculation_shape
    d['peak_recirculation_speed_radps'] = report.peak_recirculation_speed
    d['peak_recirculation_speed_hermite_radps'] = report.peak_recirculation_speed_hermite
    return d


def anchor_json(score: Any) -> dict[str, Any] | None:
    """Criterion 'anchor': the model's predicted robot speed and flight fraction for the plan."""
    if score is None:
        return None
    return {'robot_speed_mps': score.robot_speed_mps, 'speed_error': score.speed_error,
            'robot_flight_fraction': score.robot_flight_fraction,
            'plan_flight_fraction': score.plan_flight_fraction, 'flight_gap': score.flight_gap,
            'goal_ratio': score.goal_ratio, 'inside': score.inside}


def plan_json(plan: Any) -> dict[str, Any]:
    rb = plan.robot
    d: dict[str, Any] = {
        'ok': plan.ok, 'reason': plan.reason, 'message': plan.message,
        'speed_mps': plan.speed_mps, 'damper': plan.damper,
        'feasible_speed_mps': list(plan.feasible_speed_mps) if plan.feasible_speed_mps else None,
        'feasible_intervals_mps': [list(iv) for iv in plan.feasible_intervals_mps],
        'criterion': plan.criterion, 'limits': limits_json(plan.limits),
        'robot': {'mass': rb.mass, 'l0': rb.l0, 'r': rb.r, 'phi0_deg': math.degrees(rb.phi0),
                  'k_t': rb.k_t, 'c_t': rb.c_t, 'tau_per_leg': rb.tau, 'legs_in_stance': rb.legs_in_stance,
                  'g': rb.g, 'tau_rise_s': rb.tau_rise_s},
    }
    fp = plan.fixed_point if plan.ok else None
    if fp is not None:
        d.update({
            'beta_deg': math.degrees(fp.beta), 'v': fp.v, 'alpha_deg': math.degrees(fp.alpha),
            'v_mps': fp.v * rb.speed_scale,
            'tau': fp.params.tau, 'k': fp.params.k, 'c': fp.params.c,
            'tau_rise': fp.params.tau_rise, 'tau_rise_s': rb.tau_rise_s,
            'average_speed_mps': plan.average_speed_mps,
            'eigenvalues': [[e.real, e.imag] for e in fp.eigenvalues], 'stability': fp.stability,
            'stability_margin': fp.stability_margin, 'residual': fp.residual,
            'period_s': plan.period_s, 'stance_s': plan.stance_s, 'flight_s': plan.flight_s,
            'duty_factor': fp.duty_factor, 'flight_fraction': fp.flight_fraction,
            'peak_friction': fp.peak_friction, 'reverse_rotation': fp.reverse_rotation,
        })
    else:
        for key in ('beta_deg', 'v', 'alpha_deg', 'tau', 'average_speed_mps', 'eigenvalues', 'stability',
                    'period_s', 'flight_fraction'):
            d[key] = None
    return d


def cmd_plan(args: argparse.Namespace) -> int:
    from tdrslip_core.maps.atlas import Atlas, AtlasError
    from tdrslip_core.planning.planner import Plan, assess_limits, plan_running

    robot = load_robot(args.robot)
    atlas = None
    if args.atlas is not None:
        try:
            atlas = Atlas.load(args.atlas)
        except AtlasError as exc:
            raise CliError(f'--atlas: {exc}') from None
    limits = load_limits(args.robot, args.ground_friction)
    applied = None if args.no_limits else limits

    anchor_set = None
    if args.criterion in ANCHOR_CRITERIA:
        from tdrslip_ros.cli.anchor import default_path, load_model

        anchor_set = load_model(args.anchor if args.anchor is not None else default_path())

    def plan_at(v: float) -> Plan:
        return plan_running(robot, v, args.damper, atlas=atlas, limits=applied, criterion=args.criterion,
                            tau_rise=args.tau_rise_s, anchor=anchor_set)

    template_speed = None
    if args.anchor is not None and anchor_set is None:
        from tdrslip_core.planning.anchor import plan_for_anchor
        from tdrslip_ros.cli.anchor import load_model

        model = load_model(args.anchor).for_setting(str(args.damper))
        plan, template_speed = plan_for_anchor(plan_at, args.speed, model)
    else:
        plan = plan_at(args.speed)
    report = plan.limits
    if args.no_limits and plan.ok and plan.fixed_point is not None:
        report = assess_limits(plan.fixed_point, plan.robot, limits, shapes=(2.0,))
    if args.json:
        d = plan_json(plan)
        d['limits'] = limits_json(report)
        d['anchor_template_speed_mps'] = template_speed
        d['anchor_prediction'] = anchor_json(plan.anchor)
        print(json.dumps(d))
        return 0 if plan.ok else 1
    if not plan.ok:
        print(f'no plan: {plan.reason}: {plan.message}')
        return 1
    d = plan_json(plan)
    for key in ('damper', 'beta_deg', 'v', 'v_mps', 'alpha_deg', 'tau', 'tau_rise_s', 'average_speed_mps',
                'stability', 'stability_margin', 'period_s', 'stance_s', 'flight_s', 'duty_factor',
                'flight_fraction', 'peak_friction'):
        val = d[key]
        print(f'{key:<18} {val:.6g}' if isinstance(val, float) else f'{key:<18} {val}')
    print(f'{"tau per leg (N m)":<18} {plan.robot.tau:.4g}')
    print(f'{"c_t per leg":<18} {plan.robot.c_t:.4g} N m s/rad')
    if report is not None:
        for c in report.checks:
            print(f'{"limit " + c.name:<18} demand {c.demand:.4g} {c.unit}, available {c.available:.4g}, '
                  f'margin {c.margin:.4g}{"" if c.hard else " (soft)"}')
        print(f'{"recirculation":<18} shape p = {report.recirculation_shape:g}, peak '
              f'{report.peak_recirculation_speed:.4g} rad/s (cubic Hermite '
              f'{report.peak_recirculation_speed_hermite:.4g})')
    if plan.anchor is not None:
        a = plan.anchor
        print(f'{"anchor":<18} robot predicted {a.robot_speed_mps:.4g} m/s ({a.speed_error:+.1%}), flight '
              f'fraction {a.robot_flight_fraction:.3f} (plan {a.plan_flight_fraction:.3f}), goal ratio '
              f'{a.goal_ratio:.3g}{"" if a.inside else " (outside the identified range)"}')
    if template_speed is not None:
        print(f'{"anchor":<18} template planned at {template_speed:.4g} m/s for the robot to run at '
              f'{args.speed:g} m/s')
    return 0
