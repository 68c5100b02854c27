"""``tdrslip analyze DIR...``: the running experiments analysed from their bags alone."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        'analyze', help='analyse experiment bags: summary.json, summary.md, Fig. 8 and 9',
        description='Reads every rosbag2/MCAP bag under the folders (EXP/run_k/bag), segments strides from '
                    'the force plates and writes summary.json, summary.md, fig8_strides.png and '
                    'fig9_pitch.png.')
    p.add_argument('dirs', nargs='+', type=Path, metavar='DIR', help='experiment or campaign folder')
    p.add_argument('--out', type=Path, default=None,
                   help='output folder (default: DIR/analysis of the first DIR)')
    p.add_argument('--plates', type=float, nargs=2, default=None, metavar=('X_MIN', 'X_MAX'),
                   help='span of the force plates along x in m (default: config/sim.yaml, 1.7 2.91)')
    p.add_argument('--no-plots', action='store_true', help='skip the PNG figures')
    p.set_defaults(func=cmd_analyze)


def cmd_analyze(args: argparse.Namespace) -> int:
    from tdrslip_core.analysis_report import AnalysisOptions, PlateLayout, write_report
    from tdrslip_core.bag_reader import BagReadError

    opts = AnalysisOptions() if args.plates is None else AnalysisOptions(plates=PlateLayout(*args.plates))
    out = args.out or args.dirs[0] / 'analysis'
    try:
        summary, warnings, rows = write_report(args.dirs, out, opts, plots=not args.no_plots)
    except BagReadError as exc:
        raise ValueError(str(exc)) from None
    for w in warnings:
        print(f'tdrslip analyze: warning: {w}', file=sys.stderr)
    print(f"{'experiment':<24} {'ok/fail':>7} {'strides':>7} {'req m/s':>8} {'avg m/s':>8} {'flight %':>9} "
          f"{'pitch deg':>9} {'Fz/mg':>6}")
    for name, v in summary.items():
        ff = v['flight_fraction']['mean']
        cells = [f"{v['runs_ok']}/{v['runs_failed']}", str(v['strides']),
                 _num(v['requested_speed_mps']), _num(v['average_speed_mps']),
                 '-' if ff is None else f'{100 * ff:.1f}', _num(v['pitch_amplitude_deg'], '.2f'),
                 _num(v['vertical_force_over_weight'])]
        print(f'{name:<24} {cells[0]:>7} {cells[1]:>7} {cells[2]:>8} {cells[3]:>8} {cells[4]:>9} '
              f'{cells[5]:>9} {cells[6]:>6}')
    for r in rows:
        print(f"{r['verdict']:>8}: {r['observation']}")
    figs = '' if args.no_plots else ', fig8_strides.png, fig9_pitch.png, course.png'
    print(f'wrote {out}/summary.json, summary.md{figs}')
    return 0


def _num(x: float | None, spec: str = '.3f') -> str:
    return '-' if x is None else format(x, spec)
