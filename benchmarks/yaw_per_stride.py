"""How much the body's heading changes within one stride, from a bag's /odom (issue 15).

A stride-to-stride heading controller acts once per stride, one stride late, so the heading's own
change over one stride bounds the error it can hold. Prints the yaw every 0.1 s and the |change of
yaw| over every window of one stride period after the start-up ramp (t >= 2 s).

Run: .venv/bin/python benchmarks/yaw_per_stride.py BAG [--period S] [--after S]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from tdrslip_ros.graph import ODOM_TOPIC

ODOM_RATE_HZ = 250.0  # config/sim.yaml odom_rate


def read_yaw(bag: Path) -> tuple[np.ndarray, np.ndarray]:
    """Times (s) and yaw (deg) of the bag's /odom."""
    from rosbags.highlevel import AnyReader

    t: list[float] = []
    yaw: list[float] = []
    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic == ODOM_TOPIC]
        if not conns:
            raise SystemExit(f'yaw_per_stride: {bag} has no {ODOM_TOPIC}')
        for conn, _, raw in reader.messages(connections=conns):
            msg = reader.deserialize(raw, conn.msgtype)
            q = msg.pose.pose.orientation
            t.append(msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9)
            yaw.append(math.degrees(math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))))
    return np.array(t), np.unwrap(np.array(yaw), period=360.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('bag', type=Path)
    ap.add_argument('--period', type=float, default=0.125, help="the plan's stride period, s")
    ap.add_argument('--after', type=float, default=2.0, help='leave out the ramp before this, s')
    args = ap.parse_args()
    t, yaw = read_yaw(args.bag)
    for k in range(0, t.size, int(ODOM_RATE_HZ / 10)):
        print(f't {t[k]:5.2f} s  yaw {yaw[k]:7.2f} deg')
    n = max(1, round(args.period * ODOM_RATE_HZ))
    change = np.abs(yaw[n:] - yaw[:-n])[t[:-n] >= args.after]
    print(f'|yaw change| over one stride ({args.period * 1e3:.0f} ms), t >= {args.after:g} s: median '
          f'{np.median(change):.2f}, p90 {np.percentile(change, 90):.2f}, max {change.max():.2f} deg; '
          f'yaw range {yaw[t >= args.after].min():.1f} .. {yaw[t >= args.after].max():.1f} deg')


if __name__ == '__main__':
    main()
