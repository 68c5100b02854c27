"""``tdrslip bag``: inspect bags and salvage the bag of a killed recorder (logic in tdrslip_core.bags)."""

from __future__ import annotations

import argparse
from pathlib import Path

from tdrslip_ros.cli import CliError


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    bag = subparsers.add_parser('bag', help='inspect and salvage rosbag2 (MCAP) bags')
    sub = bag.add_subparsers(dest='bag_command', metavar='SUBCOMMAND', required=True)

    info = sub.add_parser('info', help='topics, types and message counts of a bag')
    info.add_argument('bag', type=Path, metavar='DIR', help='bag directory or its .mcap file')
    info.set_defaults(func=_info)

    salvage = sub.add_parser(
        'salvage',
        help='rewrite the bag of a killed recorder (no footer, no metadata.yaml) into a valid bag',
    )
    salvage.add_argument('bag', type=Path, metavar='DIR', help='bag directory or its .mcap file')
    salvage.add_argument('--out', type=Path, default=None, metavar='DIR2',
                         help='output bag directory (must not exist; default: DIR-salvaged)')
    salvage.set_defaults(func=_salvage)


def _info(args: argparse.Namespace) -> int:
    from tdrslip_core.bags import BagError, bag_info

    try:
        info = bag_info(args.bag)
    except BagError as exc:
        raise CliError(str(exc)) from None
    state = 'complete' if info.complete else 'NOT closed (no summary): counts are of complete chunks'
    duration = max(0, info.end_ns - info.start_ns) / 1e9
    print(f'bag:      {info.storage}  ({state})')
    print(f'messages: {info.message_count} in {info.chunks} chunks, {duration:.3f} s '
          f'from t = {info.start_ns / 1e9:.3f} s')
    width = max((len(t.name) for t in info.topics), default=5)
    for topic in info.topics:
        latched = '  latched' if topic.durability == 'transient_local' else ''
        print(f'  {topic.name:<{width}}  {topic.count:>9}  {topic.msgtype}{latched}')
    if not info.complete:
        print(f'run: tdrslip bag salvage {args.bag}')
    return 0


def _salvage(args: argparse.Namespace) -> int:
    from tdrslip_core.bags import BagError, salvage

    try:
        report = salvage(args.bag, args.out)
    except BagError as exc:
        raise CliError(str(exc)) from None
    if report.source_complete:
        print(f'{report.source} was complete (had its footer); copied every message')
    else:
        print(f'{report.source}: {report.complete_chunks} complete chunks recovered; '
              f'scan stopped at: {report.stopped_by or "end of file"}')
    width = max((len(t) for t in report.counts), default=5)
    for topic, count in sorted(report.counts.items()):
        print(f'  {topic:<{width}}  {count:>9}')
    print(f'recovered {report.message_count} messages on {len(report.counts)} topics into {report.output}')
    return 0
