"""Analysis throughput: ``tdrslip analyze``'s reading + numerics against a plain rosbags loop.

Both over the same bags, in this process, best of ``--repeat``:
- baseline: rosbags AnyReader over every bag, ``deserialize`` of every message (all topics);
- analysis: tdrslip_ros.reporting.experiment_report.load_experiments + summarise (no figures).
Throughput counts every message in the bags (the analysis skips /clock without decoding it, so
it is credited with those too: both process the same bags). Printed: msg/s of each, the RATIO,
and the time the default campaign (6 experiments x 5 runs x ~5 s of sim time) would take at the
measured rate, from the bags' messages per simulated second.

Run: .venv/bin/python benchmarks/analysis.py DIR... [--repeat 3]   (DIR: experiment or campaign
folders with bags, e.g. from ``tdrslip experiment run`` or test/ros/test_analysis.py's recorder run)
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path


def baseline(bags: list[Path]) -> int:
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    n = 0
    for bag in bags:
        with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
            for conn, _, raw in reader.messages():
                reader.deserialize(raw, conn.msgtype)
                n += 1
    return n


def analysis(dirs: list[Path]) -> tuple[int, int]:
    from tdrslip_ros.reporting.experiment_report import load_experiments, summarise

    experiments, _ = load_experiments(dirs)
    for e in experiments:
        summarise(e)
    return len(experiments), sum(len(e.runs) for e in experiments)


def _duration(bag: Path) -> float:
    from tdrslip_ros.io.bags import bag_info

    info = bag_info(bag)
    return (info.end_ns - info.start_ns) * 1e-9


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('dirs', nargs='+', type=Path)
    parser.add_argument('--repeat', type=int, default=3)
    args = parser.parse_args()
    from tdrslip_ros.io.bags import bag_info
    from tdrslip_ros.reporting.experiment_report import find_runs

    bags = [bag for _, _, bag in find_runs(args.dirs)]
    total = sum(bag_info(b).message_count for b in bags)
    sim_s = sum(_duration(b) for b in bags)
    t_base = t_ana = float('inf')
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        n = baseline(bags)
        t_base = min(t_base, time.perf_counter() - t0)
        t0 = time.perf_counter()
        analysis(args.dirs)
        t_ana = min(t_ana, time.perf_counter() - t0)
    assert n == total, (n, total)
    rate_b, rate_a = total / t_base, total / t_ana
    print(f'{len(bags)} bags, {total} messages, {sim_s:.1f} s of sim time '
          f'({total / sim_s:.0f} msg per sim s)')
    print(f'baseline rosbags deserialize-every-message: {t_base:.3f} s, {rate_b:,.0f} msg/s')
    print(f'analysis (read + segment + statistics):     {t_ana:.3f} s, {rate_a:,.0f} msg/s')
    print(f'RATIO analysis / baseline throughput: {rate_a / rate_b:.2f}')
    campaign = 6 * 5 * 5.0 * total / sim_s
    print(f'default campaign (30 runs x 5 s, ~{campaign:,.0f} messages): ~{campaign / rate_a:.1f} s at this '
          f'rate (goal < 10 s); plain deserialise ~{campaign / rate_b:.1f} s')


if __name__ == '__main__':
    main()
