"""``tdrslip experiment run CONFIG``: the node graph of one experiment, run by run
(tdrslip_ros.orchestration.experiment).

Exit status: 0 every run ok; 3 every run completed but some ended in a simulator fault (e.g.
the robot fell over: recorded as failed with its reason); 1 a run failed otherwise (a node
died, a timeout, a node that did not stop on SIGINT), named on stderr, and no further runs
were started; 2 a bad request (file, key, --runs, existing run directory); 130 interrupted
(SIGINT or SIGTERM: the run's nodes are stopped and its run.json says 'interrupted').
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path
from typing import Any

EXIT_OK, EXIT_RUN_ERROR, EXIT_SIM_FAULT = 0, 1, 3


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        'experiment', help='run an experiment: the node graph as processes, run by run',
        description='Experiments of config/experiments/*.yaml (ROS 2 params files, experiment: section).')
    sub = p.add_subparsers(dest='experiment_command', metavar='SUBCOMMAND')
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])
    r = sub.add_parser(
        'run', help='start the nodes per run, wait for the graph, run until the simulator ends, stop',
        description='Per run: start every node of experiment.nodes as its own process (robot.yaml, '
                    'sim.yaml and CONFIG as params files; use_sim_time for all but the simulator), wait '
                    'until the graph is up, run until the simulator exits, stop the rest with SIGINT; '
                    'DIR/run_k/ gets run.json, one log per node and the bag. Exit 0: all runs ok; '
                    '3: some runs ended in a simulator fault; 1: a node died or timed out (named).')
    r.add_argument('config', type=Path, metavar='CONFIG', help='experiment file, e.g. '
                   'config/experiments/tdr_1m_2p0mps.yaml')
    r.add_argument('--runs', type=int, default=None, help='number of runs (default: experiment.runs); '
                   'run k uses experiment.seeds[k-1]')
    r.add_argument('--out', type=Path, default=None,
                   help='output folder (default results/experiments/<name>-<UTC time>)')
    r.add_argument('-p', '--param', action='append', default=[], metavar='NODE:PARAM:=VALUE',
                   help='extra parameter for one node (wins over the files), e.g. '
                        'planner:atlas:=results/atlas.json; experiment:duration_s:=2 sets the run length; '
                        'repeatable')
    r.set_defaults(func=cmd_run)


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


def cmd_run(args: argparse.Namespace) -> int:
    from tdrslip_ros.orchestration.experiment import (
        confine_this_process,
        load_experiment,
        run_experiment,
        with_params,
    )

    config = with_params(load_experiment(args.config), args.param)
    stamp = time.strftime('%Y%m%d-%H%M%S', time.gmtime())
    out = args.out or Path('results') / 'experiments' / f'{config.name}-{stamp}'
    print(f'tdrslip experiment: {config.name} -> {out}', file=sys.stderr, flush=True)
    confine_this_process()
    previous = signal.signal(signal.SIGTERM, _interrupt)  # SIGTERM stops the nodes as Ctrl-C does
    try:
        results = run_experiment(config, out, runs=args.runs)
    finally:
        signal.signal(signal.SIGTERM, previous)
    ok = sum(r.ok for r in results)
    faults = [r for r in results if r.failure == 'sim_fault']
    print(f'tdrslip experiment: {config.name}: {ok} of {len(results)} runs ok, {len(faults)} simulator '
          f'faults; results in {out}', file=sys.stderr)
    errors = [r for r in results if not r.ok and r.failure != 'sim_fault']
    if errors:
        r = errors[0]
        print(f'tdrslip experiment: error: run {r.run}: {r.reason}', file=sys.stderr)
        return EXIT_RUN_ERROR
    return EXIT_SIM_FAULT if faults else EXIT_OK
