"""``tdrslip bag``: inspect bags and salvage the bag of a killed recorder (logic in tdrslip_ros.io.bags)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from tdrslip_ros.cli import CliError

_DEFAULT = object()  # --clock without HZ (argparse would convert a str const)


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

    play = sub.add_parser('play', help='replay a bag into the ROS graph (raw CDR, recorded QoS and timing)')
    play.add_argument('bag', type=Path, metavar='DIR',
                      help='bag directory or its .mcap file (a salvaged one too)')
    play.add_argument('--rate', type=float, default=1.0, metavar='R', help='x the recorded speed (default 1)')
    play.add_argument('--clock', type=float, nargs='?', const=_DEFAULT, default=None, metavar='HZ',
                      help="publish /clock from the bag's time at HZ of wall time (without HZ: ros2 bag "
                           "play's 40), for nodes with use_sim_time")
    play.add_argument('--topics', nargs='+', default=[], metavar='TOPIC', help='play only these topics')
    play.add_argument('--exclude', nargs='+', default=[], metavar='TOPIC', help='do not play these topics')
    play.add_argument('--loop', action='store_true', help='start again at the end, until stopped')
    play.add_argument('--start-offset', type=float, default=0.0, metavar='S',
                      help='start S seconds into the bag (latched topics still get their last message)')
    play.add_argument('--wait-for-subscribers', type=float, default=0.0, metavar='S',
                      help='before playing, wait up to S s of wall time until every topic (and /clock with '
                           '--clock) has a subscriber')
    play.set_defaults(func=_play)


def _info(args: argparse.Namespace) -> int:
    from tdrslip_ros.io.bags import BagError, bag_info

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
    from tdrslip_ros.io.bags import BagError, salvage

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


def _play(args: argparse.Namespace) -> int:
    import sys

    from tdrslip_ros.io.bags import BagError, PlaySource
    from tdrslip_ros.nodes.bag_play import DEFAULT_CLOCK_HZ, PlayError, PlayOptions

    clock = DEFAULT_CLOCK_HZ if args.clock is _DEFAULT else args.clock
    options = PlayOptions(rate=args.rate, clock_hz=clock, topics=args.topics, exclude=args.exclude,
                          loop=args.loop, start_offset_s=args.start_offset,
                          wait_for_subscribers_s=args.wait_for_subscribers, progress=sys.stderr.isatty())
    try:
        options.check()
        source = PlaySource(args.bag)
    except (BagError, PlayError) as exc:
        raise CliError(str(exc)) from None
    with source:
        try:
            return _play_source(source, options)
        except KeyboardInterrupt:  # before playback began (rclpy start-up, discovery)
            print('tdrslip bag play: stopped before playing', file=sys.stderr)
            return 0


def _play_source(source: Any, options: Any) -> int:
    import sys

    import rclpy
    from rclpy.signals import SignalHandlerOptions

    from tdrslip_ros.io.bags import BagError
    from tdrslip_ros.nodes.bag_play import BagPlayer, PlayError

    # No rclpy signal handlers: the player stops itself on SIGINT / SIGTERM between two messages.
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    bar = None
    try:
        try:
            player = BagPlayer(source, options)
        except (BagError, PlayError) as exc:
            raise CliError(str(exc)) from None
        for topic, why in player.result.skipped.items():
            print(f'tdrslip bag play: not playing {topic}: {why}', file=sys.stderr)
        total_s = max(0.0, source.duration_ns * 1e-9 - options.start_offset_s)
        progress = None
        if options.progress:
            from tqdm import tqdm

            bar = tqdm(total=round(total_s, 3), unit='s', file=sys.stderr, leave=False,
                       bar_format='{desc}{n:.2f} / {total:.2f} s bag time |{bar}| {elapsed} wall')

            def progress(pass_index: int, played_s: float) -> None:
                assert bar is not None
                bar.set_description_str(f'pass {pass_index + 1}: ' if options.loop else '', refresh=False)
                bar.n = round(min(played_s, total_s), 3)
                bar.refresh()

        try:
            result = player.play(progress)
        finally:
            player.close()
    finally:
        if bar is not None:
            bar.close()
        rclpy.try_shutdown()
    if result.waited_for:
        print(f'tdrslip bag play: no subscriber after {options.wait_for_subscribers_s:g} s for '
              f'{", ".join(result.waited_for)}; played anyway', file=sys.stderr)
    how = f'stopped by {result.interrupted}' if result.interrupted else 'done'
    passes = f' in {result.passes} passes' if options.loop else ''
    print(f'tdrslip bag play: {how}: {result.message_count} messages on {len(result.counts)} topics, '
          f'{result.played_s:.3f} s of bag time{passes} in {result.wall_s:.3f} s wall '
          f'(rate {options.rate:g}; lag p99 {result.lag_quantile(0.99) * 1e3:.1f} ms)', file=sys.stderr)
    return 0
