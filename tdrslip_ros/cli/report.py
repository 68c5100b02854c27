"""``tdrslip report``: the paper's figures (Fig. 3-5) and findings table from an atlas."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from tdrslip_ros.cli import CliError
from tdrslip_ros.cli.model import _split_floats

DEFAULT_OUT = Path('results/report')


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        'report', help="the paper's figures and findings table from a fixed-point atlas",
        description='Write fig3_return_map.png, fig4_rslip.png, fig5_tdrslip.png, fig_stable_counts.png, '
                    'fig_speed.png, report.md (atlas summary, findings with computed evidence and verdicts) '
                    'and findings.json into DIR.')
    p.add_argument('--atlas', type=Path, required=True, help='atlas file written by tdrslip atlas')
    p.add_argument('--out', type=Path, default=DEFAULT_OUT, help=f'output directory (default {DEFAULT_OUT})')
    p.add_argument('--fig3-c', type=float, default=None,
                   help='damping c of the Fig. 3 return-map case (default 1.0 if swept)')
    p.add_argument('--fig3-tau', type=float, default=None,
                   help='torque tau of the Fig. 3 return-map case (default 0.3 if swept)')
    p.add_argument('--tau-rise', default=None,
                   help='torque rise times (dimensionless, comma list) to continue the stable fixed points '
                        "to for the torque-profile section (default 0.1,0.25; 'none': no section)")
    p.add_argument('--no-progress', action='store_true', help='no progress bar on stderr')
    p.set_defaults(func=cmd_report)


def cmd_report(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from tdrslip_core.experiments.findings import DEFAULT_TAU_RISES
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_ros.reporting.atlas_report import write_report

    if (args.fig3_c is None) != (args.fig3_tau is None):
        msg = '--fig3-c and --fig3-tau go together'
        raise CliError(msg)
    atlas = Atlas.load(args.atlas)  # AtlasError (a ValueError) names the file
    if args.tau_rise is None:
        tau_rises: tuple[float, ...] = DEFAULT_TAU_RISES
    elif args.tau_rise.strip().lower() == 'none':
        tau_rises = ()
    else:
        tau_rises = tuple(_split_floats(args.tau_rise, '--tau-rise'))
        if any(t < 0.0 for t in tau_rises):
            msg = f'--tau-rise: {args.tau_rise!r} values must be >= 0'
            raise CliError(msg)
    bar = tqdm(unit='fixed point', desc='torque profile', file=sys.stderr,
               disable=args.no_progress or not tau_rises or None, leave=False)

    def progress(done: int, total: int) -> None:
        bar.total = total
        bar.update(done - bar.n)

    try:
        files = write_report(atlas, args.out, source=str(args.atlas), fig3_c=args.fig3_c,
                             fig3_tau=args.fig3_tau, tau_rises=tau_rises, progress=progress)
    finally:
        bar.close()
    for f in files.findings:
        print(f'{f.id:>4}  {f.verdict}')
    print(f'report: {files.report} ({len(files.figures)} figures, findings.json)')
    return 0
