"""``tdrslip atlas``: the fixed-point atlas sweep (local processes or a Dask cluster)."""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Any

from tdrslip_ros.cli import CliError, writable_file
from tdrslip_ros.cli.model import _non_negative, _split_floats, parse_range

DEFAULT_ATLAS = Path('results/atlas.json')


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        'atlas', help='sweep fixed points over damping x torque x landing angle (and R-SLIP)',
        description='Fixed-point atlas: TDR-SLIP over c x tau x beta, R-SLIP (c = tau = 0) over '
                    'beta x v. Resumable: an interrupted sweep continues from its journal.')
    p.add_argument('--out', type=Path, default=DEFAULT_ATLAS, help=f'atlas file (default {DEFAULT_ATLAS})')
    p.add_argument('--c', default=None, help='damping values c~, comma list (default 0.25,0.5,0.75,1.0)')
    p.add_argument('--tau', default=None, help='torque values tau~, comma list (default 0.1,...,1.0)')
    p.add_argument('--k', type=float, default=None,
                   help='stiffness k~ (default: the robot of config/robot.yaml, 3 legs of 7 N m/rad)')
    p.add_argument('--tau-rise', type=_non_negative('--tau-rise'), default=None,
                   help='torque rise time after touchdown, dimensionless (default 0: full torque at '
                        'touchdown); one value per atlas, stored in it')
    p.add_argument('--beta-deg', default=None, help='START:STOP:STEP in degrees (default 60:89:1)')
    p.add_argument('--rslip-v', default=None, help='R-SLIP touchdown speeds (default 0.6:3.0:0.05)')
    p.add_argument('--workers', type=int, default=None, help='local worker processes (default: cores)')
    p.add_argument('--scheduler', default=None, help='Dask scheduler address, e.g. tcp://host:8786')
    p.add_argument('--no-progress', action='store_true')
    p.set_defaults(func=cmd_atlas)


def spec_from_args(args: argparse.Namespace) -> Any:
    from tdrslip_core.maps.atlas import AtlasSpec

    d = AtlasSpec()
    kw: dict[str, Any] = {}
    if args.c is not None:
        kw['c_values'] = tuple(_split_floats(args.c, '--c'))
    if args.tau is not None:
        kw['tau_values'] = tuple(_split_floats(args.tau, '--tau'))
    if args.beta_deg is not None:
        kw['beta_values'] = tuple(math.radians(b) for b in parse_range(args.beta_deg, '--beta-deg'))
    if args.rslip_v is not None:
        kw['rslip_v_values'] = tuple(parse_range(args.rslip_v, '--rslip-v') if ':' in args.rslip_v
                                     else _split_floats(args.rslip_v, '--rslip-v'))
    if args.k is not None:
        kw['k'] = args.k
    if args.tau_rise is not None:
        kw['tau_rise'] = args.tau_rise
    return AtlasSpec(l=d.l, r=d.r, phi0=d.phi0, **kw)


def cmd_atlas(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from tdrslip_ros.orchestration.sweep import journal_path, run_sweep

    if args.workers is not None and args.workers < 1:
        msg = f'--workers: {args.workers} must be >= 1'
        raise CliError(msg)
    if args.scheduler is not None and '://' not in args.scheduler:
        msg = f'--scheduler: {args.scheduler!r} is not an address like tcp://host:8786'
        raise CliError(msg)
    spec = spec_from_args(args)
    writable_file(args.out, '--out')
    bar = tqdm(total=len(spec.cells()), unit='cell', desc='atlas', file=sys.stderr,
               disable=args.no_progress or None)

    def progress(done: int, total: int) -> None:
        bar.total = total
        bar.update(done - bar.n)

    t0 = time.perf_counter()
    try:
        atlas = run_sweep(spec, args.out, workers=args.workers, scheduler=args.scheduler,
                          progress=progress)
    except OSError as exc:
        if args.scheduler is None:
            raise
        msg = f'--scheduler {args.scheduler}: cannot reach the Dask scheduler ({exc})'
        raise CliError(msg) from None
    except KeyboardInterrupt:
        bar.close()
        print(f'tdrslip atlas: interrupted; finished cells are kept in {journal_path(args.out)} - '
              f'run the same command again to continue', file=sys.stderr)
        return 130
    finally:
        bar.close()
    tdr = atlas.select(kind='tdr')
    rs = atlas.select(kind='rslip')
    print(f'atlas: {len(tdr)} TDR-SLIP fixed points ({sum(p.is_stable for p in tdr)} stable), '
          f'{len(rs)} R-SLIP ({sum(p.is_stable for p in rs)} stable) -> {args.out} '
          f'({time.perf_counter() - t0:.0f} s)')
    return 0
