"""``tdrslip campaign run [CONFIG...]``: the paper's running experiments, resumable, then the analysis.

Exit status: 0 every run ok and the analysis written; 3 the campaign ran to the end but some runs
failed (each recorded in its run.json with its reason, listed on stderr and counted in the table:
a fall is a result, not an error); 1 the analysis failed (named); 2 a bad request (file, key,
--runs, atlas); 130 interrupted (Ctrl-C or SIGTERM: the running run's nodes are stopped, the
finished runs are kept - the same command continues).
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path
from typing import Any

EXIT_OK, EXIT_ANALYSIS, EXIT_RUNS_FAILED, EXIT_INTERRUPTED = 0, 1, 3, 130
DEFAULT_OUT = Path('results/campaign')


def register(subparsers: Any) -> None:
    from tdrslip_ros.orchestration.campaign import DEFAULT_JOBS, DEFAULT_RUNS

    p = subparsers.add_parser(
        'campaign', help="the paper's running experiments: every run, resumable, then the analysis",
        description="Section IV of the paper: the six experiments' runs in simulation, then tdrslip analyze.")
    sub = p.add_subparsers(dest='campaign_command', metavar='SUBCOMMAND')
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])
    r = sub.add_parser(
        'run', help='run the experiments into OUT/<experiment>/run_k/, skip finished runs, analyse',
        description='Runs each experiment (tdrslip experiment run; --jobs runs at once, run 1 of every '
                    'experiment first) with one atlas for the planner (OUT/atlas.json; a copy of '
                    'results/atlas.json or computed if missing). Finished runs (run.json with status ok '
                    'or failed) are skipped unless --force; a failed run keeps its reason and its bag is '
                    'salvaged if unclosed. Then analyses OUT/<experiment> into OUT/analysis and prints a '
                    'summary table. With --scheduler the runs are made on the workers of a Dask '
                    'cluster, in parallel, and their folders brought back to OUT. Exit 0: all runs ok; '
                    '3: some runs failed (recorded); 1: the analysis '
                    'failed; 2: bad request; 130: interrupted (finished runs kept).')
    r.add_argument('configs', nargs='*', type=Path, metavar='CONFIG',
                   help='experiment files (default: all of config/experiments/*.yaml)')
    g = r.add_mutually_exclusive_group()
    g.add_argument('--runs', type=int, default=None,
                   help=f'runs per experiment (default {DEFAULT_RUNS}: keeps the default campaign under '
                        '~5 min on 2 cores); run k uses experiment.seeds[k-1]')
    g.add_argument('--all', action='store_true', help="every experiment's full experiment.runs (5)")
    r.add_argument('--out', type=Path, default=DEFAULT_OUT, help=f'output folder (default {DEFAULT_OUT})')
    r.add_argument('--force', action='store_true', help='rerun finished runs too')
    r.add_argument('--retry-failed', action='store_true', help='rerun the runs recorded as failed')
    r.add_argument('--atlas', type=Path, default=None,
                   help='atlas file for the planner (default: OUT/atlas.json, made if missing)')
    r.add_argument('-p', '--param', action='append', default=[], metavar='NODE:PARAM:=VALUE',
                   help='extra parameter for one node of every experiment, e.g. experiment:duration_s:=2; '
                        'repeatable')
    r.add_argument('--scheduler', default=None, metavar='ADDRESS',
                   help='make the runs on the workers of a Dask cluster (e.g. tcp://host:8786; each worker '
                        'needs this package installed), in parallel; their folders come back to OUT')
    r.add_argument('--no-analysis', action='store_true', help='skip the analysis and the table')
    r.add_argument('--fresh-graph', action='store_true',
                   help='start every node from its executable and let every planner index its atlas (by '
                        'default the nodes are forked from one warm process and the planners share their '
                        'index: the same bags, without the start-up cost)')
    r.add_argument('--jobs', type=_positive_int, default=DEFAULT_JOBS, metavar='N',
                   help=f'local runs made at once, each its own graph in its own ROS domain (default '
                        f'{DEFAULT_JOBS}: one run simulates while the next starts; 1: one at a time, as '
                        '--fresh-graph always does)')
    r.set_defaults(func=cmd_run)


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        msg = f'--jobs {text!r}: must be a whole number >= 1'
        raise argparse.ArgumentTypeError(msg)
    return value


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


def cmd_run(args: argparse.Namespace) -> int:
    from tdrslip_ros.orchestration.campaign import (
        analyse,
        default_configs,
        run_campaign,
        run_counts,
        summary_table,
    )
    from tdrslip_ros.orchestration.experiment import confine_this_process

    configs = args.configs or default_configs()
    out: Path = args.out
    print(f'tdrslip campaign: {len(configs)} experiments -> {out}', file=sys.stderr, flush=True)
    confine_this_process()
    previous = signal.signal(signal.SIGTERM, _interrupt)  # SIGTERM stops the running run as Ctrl-C does
    try:
        result = run_campaign(configs, out, runs=args.runs, all_runs=args.all, force=args.force,
                              retry_failed=args.retry_failed, atlas=args.atlas, params=args.param,
                              scheduler=args.scheduler, fresh_graph=args.fresh_graph, jobs=args.jobs)
    except KeyboardInterrupt:
        print(f'tdrslip campaign: interrupted; finished runs are kept in {out} - run the same command '
              f'again to continue', file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        signal.signal(signal.SIGTERM, previous)
    ran = [o for o in result.outcomes if not o.skipped]
    print(f'tdrslip campaign: {len(ran)} runs in {result.wall_time_s:.0f} s wall, '
          f'{len(result.outcomes) - len(ran)} skipped (finished before), {len(result.failed)} failed',
          file=sys.stderr)
    for o in result.failed:
        where = f'{o.run_dir}/run.json' if (o.run_dir / 'run.json').is_file() else 'no result: made next time'
        print(f'tdrslip campaign: failed: {o.experiment} run {o.run}: {o.reason} ({where})', file=sys.stderr)
    code = EXIT_RUNS_FAILED if result.failed else EXIT_OK
    if args.no_analysis:
        print(f'results: {out}/<experiment>/run_k/ (run.json, bag, node logs), log {out}/campaign.log')
        return code
    try:
        analysis = analyse(out)
    except KeyboardInterrupt:
        print('tdrslip campaign: interrupted during the analysis', file=sys.stderr)
        return EXIT_INTERRUPTED
    except (ValueError, OSError) as exc:
        print(f'tdrslip campaign: error: analysis: {exc}', file=sys.stderr)
        return EXIT_ANALYSIS
    if analysis.warnings:
        print(f'tdrslip campaign: analysis: {len(analysis.warnings)} warnings (in {analysis.out}/summary.md),'
              f' first: {analysis.warnings[0]}', file=sys.stderr)
    print(summary_table(analysis.summary, run_counts(out)))
    for row in analysis.comparison:
        print(f"{row.get('verdict', '?'):>8}: {row.get('observation', '')}")
    print(f'results: {out}/<experiment>/run_k/ (run.json, bag, node logs); analysis: {analysis.out}/ '
          f'(summary.json, summary.md, fig8_strides.png, fig9_pitch.png); atlas: {result.atlas}; '
          f'log: {out}/campaign.log')
    return code
