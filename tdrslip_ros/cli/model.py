"""``tdrslip stride`` and ``tdrslip fixed-points``: the model from the command line.

JSON output keys are part of the interface (scripts depend on them); all values are
dimensionless with angles in radians unless the key says ``_deg``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from tdrslip_ros.cli import CliError, writable_file


def _finite(name: str):  # type: ignore[no-untyped-def]
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            msg = f'{name}: {text!r} is not a number'
            raise argparse.ArgumentTypeError(msg) from None
        if not math.isfinite(value):
            msg = f'{name}: {text!r} must be finite'
            raise argparse.ArgumentTypeError(msg)
        return value
    return parse


#: Caps on the work a typo can order: a stride's samples (each ~180 bytes of JSON), the values of a
#: range, and the landing angles x speeds of `fixed-points` (a search each; `tdrslip atlas` sweeps
#: more, resumably, on several processes).
MAX_SAMPLES = 100_000
MAX_RANGE_VALUES = 100_000
MAX_FIXED_POINT_SEARCHES = 1_000


def _non_negative(name: str):  # type: ignore[no-untyped-def]
    finite = _finite(name)

    def parse(text: str) -> float:
        value: float = finite(text)
        if value < 0.0:
            msg = f'{name}: {text!r} must be >= 0'
            raise argparse.ArgumentTypeError(msg)
        return value
    return parse


def parse_range(text: str, name: str = '--beta-deg', limit: int = MAX_RANGE_VALUES) -> list[float]:
    """START:STOP:STEP (inclusive of STOP within STEP/1000) or a single value; at most `limit` values."""
    parts = text.split(':')
    try:
        nums = [float(p) for p in parts]
    except ValueError:
        msg = f'{name}: {text!r} is not START:STOP:STEP or a number'
        raise CliError(msg) from None
    if not all(math.isfinite(x) for x in nums):
        msg = f'{name}: {text!r} has a non-finite value'
        raise CliError(msg)
    if len(nums) == 1:
        return nums
    if len(nums) != 3:
        msg = f'{name}: {text!r} is not START:STOP:STEP'
        raise CliError(msg)
    start, stop, step = nums
    if step <= 0 or stop < start:
        msg = f'{name}: {text!r} needs STEP > 0 and STOP >= START'
        raise CliError(msg)
    n = math.floor((stop - start) / step + 1e-9) + 1
    if n > limit:
        msg = f'{name}: {text!r} has {n} values (at most {limit})'
        raise CliError(msg)
    return [start + i * step for i in range(n)]


def _add_model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument('--k', type=_finite('--k'), required=True, help='dimensionless stiffness k~')
    p.add_argument('--c', type=_finite('--c'), required=True, help='dimensionless damping c~')
    p.add_argument('--tau', type=_finite('--tau'), required=True,
                   help='dimensionless hip torque tau~ (> 0 does positive work)')
    p.add_argument('--tau-rise', type=_non_negative('--tau-rise'), default=0.0,
                   help='time (dimensionless, sqrt(l0/g)) over which the torque rises from 0 at '
                        'touchdown to tau~, a C1 smoothstep; 0 (default): full torque at touchdown')
    p.add_argument('--l', type=_finite('--l'), default=None, help='upper segment length (default 111/146)')
    p.add_argument('--r', type=_finite('--r'), default=None, help='rim radius (default 70/146)')
    p.add_argument('--phi0-deg', type=_finite('--phi0-deg'), default=60.0, help='spring rest angle')


def _model(args: argparse.Namespace) -> Any:
    from tdrslip_core.model.params import ModelParams

    d = ModelParams()
    return ModelParams(l=d.l if args.l is None else args.l, r=d.r if args.r is None else args.r,
                       phi0=math.radians(args.phi0_deg), k=args.k, c=args.c, tau=args.tau,
                       tau_rise=args.tau_rise)


def register(subparsers: Any) -> None:
    p = subparsers.add_parser('stride', help='simulate one stride from touchdown',
                              description='Simulate one TDR-SLIP stride from a touchdown state.')
    _add_model_args(p)
    p.add_argument('--beta-deg', type=_finite('--beta-deg'), required=True, help='landing angle')
    p.add_argument('--v', type=_finite('--v'), required=True, help='touchdown speed v~')
    p.add_argument('--alpha-deg', type=_finite('--alpha-deg'), required=True,
                   help='touchdown angle below the horizontal')
    p.add_argument('--samples', type=int, default=101,
                   help=f'stance samples (default 101, at most {MAX_SAMPLES})')
    p.add_argument('--method', choices=('compiled', 'reference'), default='compiled')
    p.add_argument('--json', action='store_true', help='print one JSON object')
    p.set_defaults(func=cmd_stride)

    f = subparsers.add_parser('fixed-points', help='find and classify fixed points over landing angles',
                              description='Fixed points of the return map P(v, alpha | beta), eq. (13) '
                                          'stability. For R-SLIP (c = tau = 0) give --v.')
    _add_model_args(f)
    f.add_argument('--beta-deg', required=True, help='START:STOP:STEP in degrees, or one value')
    f.add_argument('--v', default=None,
                   help='R-SLIP only: touchdown speeds, comma list or START:STOP:STEP')
    f.add_argument('--jacobian', choices=('central', 'forward'), default='central',
                   help="central differences (default) or the paper's 1%% forward difference")
    f.add_argument('--json', action='store_true', help='print JSON')
    f.add_argument('--out', type=Path, default=None, help='also write the JSON to this file')
    f.add_argument('--no-progress', action='store_true', help='no progress bar on stderr')
    f.set_defaults(func=cmd_fixed_points)


def stride_json(result: Any) -> dict[str, Any]:
    lo = result.liftoff
    d: dict[str, Any] = {
        'ok': result.ok,
        'reason': result.reason,
        'next': {'v': _num(result.next_v), 'alpha_deg': _num(math.degrees(result.next_alpha))},
        'liftoff': {k: _num(getattr(lo, k)) for k in
                    ('theta', 'phi', 'theta_dot', 'phi_dot', 'x', 'y', 'xdot', 'ydot')},
        'stance_time': _num(result.stance_time),
        'flight_time': _num(result.flight_time),
        'energy': {'touchdown': _num(result.energy_touchdown), 'liftoff': _num(result.energy_liftoff),
                   'work_tau': _num(result.work_tau), 'dissipated': _num(result.dissipated),
                   'dropped_at_reset': _num(result.dropped_at_reset)},
        'peak_friction': _num(result.peak_friction),
        'reverse_rotation': result.reverse_rotation,
    }
    if result.stance is not None:
        d['stance'] = {k: v for k, v in result.stance.as_dict().items()
                       if k in ('t', 'theta', 'phi', 'theta_dot', 'phi_dot', 'x', 'y', 'fx', 'fy')}
    return d


def _num(x: float) -> float | None:
    return x if math.isfinite(x) else None


def cmd_stride(args: argparse.Namespace) -> int:
    from tdrslip_core.model.stride import simulate_stride

    if args.samples < 0 or args.samples == 1 or args.samples > MAX_SAMPLES:
        msg = f'--samples: {args.samples} must be 0 or 2..{MAX_SAMPLES}'
        raise CliError(msg)
    res = simulate_stride(_model(args), math.radians(args.beta_deg), args.v,
                          math.radians(args.alpha_deg), samples=args.samples, method=args.method)
    if args.json:
        print(json.dumps(stride_json(res)))
        return 0
    rows = [('ok', res.ok), ('reason', res.reason),
            ('next v', f'{res.next_v:.10g}'), ('next alpha (deg)', f'{math.degrees(res.next_alpha):.10g}'),
            ('stance time', f'{res.stance_time:.6g}'), ('flight time', f'{res.flight_time:.6g}'),
            ('liftoff theta (deg)', f'{math.degrees(res.liftoff.theta):.6g}'),
            ('liftoff phi (deg)', f'{math.degrees(res.liftoff.phi):.6g}'),
            ('liftoff xdot, ydot', f'{res.liftoff.xdot:.6g}, {res.liftoff.ydot:.6g}'),
            ('E touchdown -> liftoff', f'{res.energy_touchdown:.8g} -> {res.energy_liftoff:.8g}'),
            ('work of tau', f'{res.work_tau:.8g}'), ('damper dissipation', f'{res.dissipated:.8g}'),
            ('dropped at leg reset', f'{res.dropped_at_reset:.8g}'),
            ('peak friction |Fx|/Fy', f'{res.peak_friction:.4g}'),
            ('reverse rotation', res.reverse_rotation)]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f'{k:<{width}}  {v}')
    return 0 if res.ok else 1


def fixed_point_json(fp: Any) -> dict[str, Any]:
    return {
        'beta_deg': math.degrees(fp.beta),
        'v': fp.v,
        'alpha_deg': math.degrees(fp.alpha),
        'eigenvalues': [[e.real, e.imag] for e in fp.eigenvalues],
        'stability': fp.stability,
        'stability_margin': fp.stability_margin,
        'residual': fp.residual,
        'period': fp.period,
        'duty_factor': fp.duty_factor,
        'flight_fraction': fp.flight_fraction,
        'average_speed': fp.average_speed,
        'stride_length': fp.stride_length,
        'peak_friction': fp.peak_friction,
        'reverse_rotation': fp.reverse_rotation,
    }


def cmd_fixed_points(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from tdrslip_core.maps.return_map import find_fixed_points

    model = _model(args)
    if args.out is not None:
        writable_file(args.out, '--out')  # before the search, not after it
    betas = parse_range(args.beta_deg, '--beta-deg', limit=MAX_FIXED_POINT_SEARCHES)
    if not all(0.0 < b < 180.0 for b in betas):
        msg = f'--beta-deg: {args.beta_deg!r} must lie in (0, 180) degrees'
        raise CliError(msg)
    v_values = None
    if args.v is not None:
        if not model.is_conservative:
            msg = '--v: applies to R-SLIP only (--c 0 --tau 0); a dissipative model selects v itself'
            raise CliError(msg)
        v_values = parse_range(args.v, '--v') if ':' in args.v else \
            [float(x) for x in _split_floats(args.v, '--v')]
        if not all(v > 0 for v in v_values):
            msg = f'--v: {args.v!r} speeds must be > 0'
            raise CliError(msg)
        if len(betas) * len(v_values) > MAX_FIXED_POINT_SEARCHES:
            msg = (f'--beta-deg x --v: {len(betas)} x {len(v_values)} searches (at most '
                   f'{MAX_FIXED_POINT_SEARCHES}; tdrslip atlas sweeps more)')
            raise CliError(msg)
    bar = tqdm(total=len(betas), unit='beta', desc='fixed points', file=sys.stderr,
               disable=args.no_progress or None, leave=False)

    def progress(done: int, _total: int) -> None:
        bar.update(done - bar.n)

    try:
        fps = find_fixed_points(model, [math.radians(b) for b in betas], v_values=v_values,
                                jacobian=args.jacobian, progress=progress)
    finally:
        bar.close()
    doc = {
        'model': {'l': model.l, 'r': model.r, 'phi0_deg': math.degrees(model.phi0), 'k': model.k,
                  'c': model.c, 'tau': model.tau, 'tau_rise': model.tau_rise},
        'fixed_points': [fixed_point_json(fp) for fp in fps],
    }
    if args.out is not None:
        try:
            args.out.write_text(json.dumps(doc, indent=1) + '\n')
        except OSError as exc:
            msg = f'--out {args.out}: cannot write: {exc.strerror or exc}'
            raise CliError(msg) from None
    if args.json:
        print(json.dumps(doc))
        return 0
    header = f'{"beta":>6} {"v":>9} {"alpha":>7} {"|eig1|":>8} {"|eig2|":>8} {"stability":<22} ' \
             f'{"period":>7} {"duty":>5} {"v_avg":>7} {"rev":>4}'
    print(header)
    for fp in fps:
        e1, e2 = (abs(e) for e in fp.eigenvalues)
        print(f'{math.degrees(fp.beta):6.2f} {fp.v:9.5f} {math.degrees(fp.alpha):7.3f} {e1:8.4f} {e2:8.4f} '
              f'{fp.stability:<22} {fp.period:7.4f} {fp.duty_factor:5.2f} {fp.average_speed:7.4f} '
              f'{"yes" if fp.reverse_rotation else "no":>4}')
    stable = sum(fp.stability != 'unstable' for fp in fps)
    print(f'{len(fps)} fixed points, {stable} stable (asymptotically or marginally)'
          + (f'; written to {args.out}' if args.out is not None else ''))
    return 0


def _split_floats(text: str, name: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(',') if x.strip()]
    except ValueError:
        msg = f'{name}: {text!r} is not a comma-separated list of numbers'
        raise CliError(msg) from None
    if not values or not all(math.isfinite(v) for v in values):
        msg = f'{name}: {text!r} needs finite numbers'
        raise CliError(msg)
    return values
