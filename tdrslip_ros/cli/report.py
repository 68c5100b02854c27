"""``tdrslip report``: the paper's figures (Fig. 3-5) and findings table from an atlas."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from tdrslip_ros.cli import CliError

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
    p.set_defaults(func=cmd_report)


def cmd_report(args: argparse.Namespace) -> int:
    from tdrslip_core.atlas import Atlas
    from tdrslip_core.report import write_report

    if (args.fig3_c is None) != (args.fig3_tau is None):
        msg = '--fig3-c and --fig3-tau go together'
        raise CliError(msg)
    atlas = Atlas.load(args.atlas)  # AtlasError (a ValueError) names the file
    files = write_report(atlas, args.out, source=str(args.atlas), fig3_c=args.fig3_c, fig3_tau=args.fig3_tau)
    for f in files.findings:
        print(f'{f.id:>4}  {f.verdict}')
    print(f'report: {files.report} ({len(files.figures)} figures, findings.json)')
    return 0
