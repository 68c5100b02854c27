"""``tdrslip damper``: design a coaxial-cylinder damper (eq. (26)), identify one from a ring-down, Table II.

    tdrslip damper design --inner-radius M --outer-radius M --length M
                          (--viscosity PA_S | --viscosity-cst CST --density KG_M3) [--json]
    tdrslip damper identify FILE.csv [--k-t 7.0] [--json]
    tdrslip damper table [--json]
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from tdrslip_ros.cli import CliError


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        msg = f'must be a positive number, got {text!r}'
        raise argparse.ArgumentTypeError(msg) from None
    if not math.isfinite(value) or value <= 0.0:
        msg = f'must be a positive finite number, got {text!r}'
        raise argparse.ArgumentTypeError(msg)
    return value


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        'damper', help='leg damper: design (eq. (26)), free-vibration identification, Table II',
        description='The leg damper of Section III: coaxial-cylinder design rule, free-vibration '
                    'identification of c_t, and the measured oils of Table II.')
    sub = parser.add_subparsers(dest='damper_command', metavar='SUBCOMMAND', required=True)

    design = sub.add_parser(
        'design', help='c_t of a coaxial-cylinder damper from its geometry and oil (eq. (26))',
        description='Rotational damping c_t = 4 pi L eta r1^2 r2^2 / (r2^2 - r1^2) in N m s/rad.')
    design.add_argument('--inner-radius', type=_positive_float, required=True, metavar='M',
                        help='inner cylinder radius r1 in m')
    design.add_argument('--outer-radius', type=_positive_float, required=True, metavar='M',
                        help='outer cylinder radius r2 in m (> r1)')
    design.add_argument('--length', type=_positive_float, required=True, metavar='M',
                        help='wetted cylinder length in m')
    oil = design.add_mutually_exclusive_group(required=True)
    oil.add_argument('--viscosity', type=_positive_float, metavar='PA_S', help='dynamic viscosity in Pa s')
    oil.add_argument('--viscosity-cst', type=_positive_float, metavar='CST',
                     help='kinematic viscosity in cSt (mm^2/s); needs --density')
    design.add_argument('--density', type=_positive_float, metavar='KG_M3',
                        help='oil density in kg/m^3 (with --viscosity-cst; silicone oil is about 970)')
    design.add_argument('--json', action='store_true', help='print one JSON object')
    design.set_defaults(func=_design)

    identify = sub.add_parser(
        'identify', help='fit a free-vibration ring-down and report w_n, c/2I, c/k and c_t',
        description='Fit theta(t) = A exp(-s t) cos(w_d t + psi) + offset to a CSV record '
                    '(header row, columns time in s, angle in rad); c/k = 2 s / w_n^2, c_t = (c/k) k_t.')
    identify.add_argument('file', metavar='FILE.csv', help='free-vibration record')
    identify.add_argument('--k-t', type=_positive_float, default=None, metavar='N_M_PER_RAD',
                          help='torsional spring constant k_t in N m/rad (default: Table II, 7.0)')
    identify.add_argument('--json', action='store_true', help='print one JSON object')
    identify.set_defaults(func=_identify)

    table = sub.add_parser('table', help="Table II (the silicone oils) and the project's damper presets",
                           description='Table II as printed, with c/k and c_t recomputed from w and c/2I.')
    table.add_argument('--json', action='store_true', help='print one JSON object')
    table.set_defaults(func=_table)


def _print_rows(rows: list[tuple[str, str, str]]) -> None:
    width = max(len(name) for name, _, _ in rows)
    vwidth = max(len(value) for _, value, _ in rows)
    for name, value, unit in rows:
        print(f'{name:<{width}}  {value:>{vwidth}}  {unit}'.rstrip())


def _design(args: argparse.Namespace) -> int:
    from tdrslip_core.damper import design_damping, dynamic_viscosity

    if args.inner_radius >= args.outer_radius:
        msg = (f'--inner-radius ({args.inner_radius:g} m) must be smaller than '
               f'--outer-radius ({args.outer_radius:g} m)')
        raise CliError(msg)
    if args.viscosity_cst is not None:
        if args.density is None:
            msg = '--density is required with --viscosity-cst'
            raise CliError(msg)
        viscosity = dynamic_viscosity(args.viscosity_cst, args.density)
    else:
        if args.density is not None:
            msg = '--density only applies with --viscosity-cst (--viscosity is already in Pa s)'
            raise CliError(msg)
        viscosity = args.viscosity
    c_t = design_damping(args.inner_radius, args.outer_radius, args.length, viscosity)
    if args.json:
        out: dict[str, Any] = {
            'c_t': c_t,
            'inner_radius': args.inner_radius,
            'outer_radius': args.outer_radius,
            'length': args.length,
            'viscosity': viscosity,
            'viscosity_cst': args.viscosity_cst,
            'density': args.density,
        }
        print(json.dumps(out))
        return 0
    rows = [
        ('inner radius r1', f'{args.inner_radius:g}', 'm'),
        ('outer radius r2', f'{args.outer_radius:g}', 'm'),
        ('length', f'{args.length:g}', 'm'),
    ]
    if args.viscosity_cst is not None:
        rows += [('kinematic viscosity', f'{args.viscosity_cst:g}', 'mm^2/s'),
                 ('density', f'{args.density:g}', 'kg/m^3')]
    rows += [('dynamic viscosity', f'{viscosity:.6g}', 'Pa s'),
             ('c_t (eq. 26)', f'{c_t:.6g}', 'N m s/rad')]
    _print_rows(rows)
    return 0


def _identify(args: argparse.Namespace) -> int:
    from tdrslip_core.damper import TABLE_II_K_T, identify_free_vibration
    from tdrslip_ros.io.decay_csv import read_decay_csv

    k_t = TABLE_II_K_T if args.k_t is None else args.k_t
    t, angle = read_decay_csv(args.file)  # its errors already name the file
    try:
        fit = identify_free_vibration(t, angle, k_t)
    except ValueError as exc:
        msg = f'{args.file}: {exc}'
        raise CliError(msg) from None
    if args.json:
        out: dict[str, Any] = {'file': str(args.file), 'k_t': k_t}
        for key in ('natural_frequency', 'decay_rate', 'c_over_k', 'c_t', 'damped_frequency'):
            out[key] = getattr(fit, key)
            out[f'{key}_std'] = getattr(fit, f'{key}_std')
        out.update(damping_ratio=fit.damping_ratio, r_squared=fit.r_squared,
                   residual_rms=fit.residual_rms, n_samples=fit.n_samples, cycles=fit.cycles)
        print(json.dumps(out))
        return 0

    def pm(value: float, std: float) -> str:
        return f'{value:.5g} +/- {std:.2g}'

    _print_rows([
        ('file', str(args.file), ''),
        ('samples', f'{fit.n_samples} ({fit.cycles:.1f} cycles)', ''),
        ('natural frequency w_n', pm(fit.natural_frequency, fit.natural_frequency_std), 'rad/s'),
        ('damped frequency w_d', pm(fit.damped_frequency, fit.damped_frequency_std), 'rad/s'),
        ('decay rate c/2I', pm(fit.decay_rate, fit.decay_rate_std), '1/s'),
        ('damping ratio', f'{fit.damping_ratio:.4g}', ''),
        ('c/k', pm(fit.c_over_k, fit.c_over_k_std), 's'),
        ('k_t', f'{k_t:g}', 'N m/rad'),
        ('c_t', pm(fit.c_t, fit.c_t_std), 'N m s/rad'),
        ('residual RMS', f'{fit.residual_rms:.3g}', 'rad'),
        ('R^2', f'{fit.r_squared:.5f}', ''),
    ])
    return 0


def _table(args: argparse.Namespace) -> int:
    from tdrslip_core.damper import DAMPER_PRESETS, TABLE_II, TABLE_II_K_T

    rows: list[dict[str, Any]] = []
    for oil in TABLE_II:
        c_over_k = 2.0 * oil.decay_rate / oil.natural_frequency ** 2
        rows.append({
            'name': oil.name, 'kinematic_viscosity_cst': oil.kinematic_viscosity_cst,
            'natural_frequency': oil.natural_frequency, 'decay_rate': oil.decay_rate,
            'c_over_k': oil.c_over_k, 'design_c_t': oil.design_c_t, 'measured_c_t': oil.measured_c_t,
            'error': oil.error, 'c_over_k_recomputed': c_over_k, 'c_t_recomputed': c_over_k * TABLE_II_K_T,
        })
    if args.json:
        print(json.dumps({'k_t': TABLE_II_K_T, 'oils': rows, 'presets': DAMPER_PRESETS}))
        return 0
    print(f'Table II (per leg, k_t = {TABLE_II_K_T:g} N m/rad); "recomputed" = 2 (c/2I) / w^2 (x k_t)')
    header = ('oil', 'nu mm^2/s', 'w rad/s', 'c/2I 1/s', 'c/k s', 'c/k recomp.', 'design c_t', 'c_t',
              'c_t recomp.', 'error')
    lines = [header] + [(
        r['name'], f"{r['kinematic_viscosity_cst']:,.0f}", f"{r['natural_frequency']:g}",
        f"{r['decay_rate']:g}", f"{r['c_over_k']:g}", f"{r['c_over_k_recomputed']:.5f}",
        f"{r['design_c_t']:g}", f"{r['measured_c_t']:g}", f"{r['c_t_recomputed']:.5f}",
        f"{100.0 * r['error']:g} %") for r in rows]
    widths = [max(len(str(line[i])) for line in lines) for i in range(len(header))]
    for line in lines:
        print('  '.join(f'{cell:>{w}}' for cell, w in zip(line, widths, strict=True)))
    print('presets (c_t per leg, N m s/rad): ' + ', '.join(f'{k} = {v:g}' for k, v in DAMPER_PRESETS.items()))
    return 0
