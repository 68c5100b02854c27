"""tdrslip bag play: the highest rate that keeps the recorded timing, against the bag's native rate.

A 4.5 s experiment bag (recorded here with `tdrslip experiment run`, or --bag) is played in this
process by tdrslip_ros.nodes.bag_play.BagPlayer, with a real consumer: recorder_node in a subprocess
records every topic (the re-recording case). Printed:
1. baseline, rate 1: wall time and how late messages went out against their due time (lag);
2. unthrottled (rate 1e6: no waits): messages/s, and its ratio to the bag's native rate;
3. a rate ramp (x2 until the timing breaks, then bisection): a rate keeps the timing when the
   median lag is <= 5 ms and the p90 <= 20 ms. Past the player's capacity the lag grows through
   the whole pass; below it, what is left is the scheduler's: on 2 shared, loaded cores a process
   waits for a core now and then, at 1x too (docs/decisions.md, Issue 17). Noise only ever
   adds lag, so each rate gets up to --tries passes and counts if one of them keeps the timing
   (the best of N, as timeit's minimum). The highest such rate is printed as a RATIO to the
   native rate, with the load average.
At the end the recorder's counts are compared with what was published (drops, all rates).

Run: .venv/bin/python benchmarks/bag_play.py [--bag DIR] [--max-rate 256] [--tries 3]
(1-2 minutes with the recording; the machine is shared and noisy: compare runs at a similar load).
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))
BIN = Path(sys.executable).parent
P50_OK_S = 0.005
P90_OK_S = 0.020


def record_experiment_bag(tmp: Path) -> Path:
    from sim_speed import small_atlas

    atlas = small_atlas(tmp / 'atlas.json')
    out = tmp / 'exp'
    r = subprocess.run([str(BIN / 'tdrslip'), 'experiment', 'run',
                        str(REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml'), '--runs', '1',
                        '--out', str(out), '-p', f'planner:atlas:={atlas}'],
                       capture_output=True, text=True, timeout=900, check=False)
    bag = out / 'run_1' / 'bag'
    if not (bag / 'metadata.yaml').is_file():
        sys.exit(f'bag_play benchmark: the experiment run wrote no bag:\n{r.stderr}')
    return bag


def lags(result) -> str:  # type: ignore[no-untyped-def]
    q = result.lag_quantile
    return (f'lag p50 {q(0.5) * 1e3:6.2f} ms, p90 {q(0.9) * 1e3:6.2f} ms, p99 {q(0.99) * 1e3:6.2f} ms, '
            f'max {result.lag_max_s * 1e3:6.2f} ms')


def play_once(source, rate: float):  # type: ignore[no-untyped-def]
    from tdrslip_ros.nodes.bag_play import BagPlayer, PlayOptions

    player = BagPlayer(source, PlayOptions(rate=rate, wait_for_subscribers_s=30.0))
    try:
        result = player.play()
    finally:
        player.close()
    if result.waited_for:
        sys.exit(f'bag_play benchmark: no subscriber for {", ".join(result.waited_for)}')
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--bag', type=Path, default=None,
                        help='bag to play (default: record a 4.5 s experiment)')
    parser.add_argument('--max-rate', type=float, default=256.0, help='end of the rate ramp')
    parser.add_argument('--tries', type=int, default=3, help='passes per rate at most (the best counts)')
    args = parser.parse_args()
    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 101))
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'

    import rclpy
    from rclpy.signals import SignalHandlerOptions

    from tdrslip_ros.io.bags import PlaySource

    tmp = Path(tempfile.mkdtemp(prefix='bag_play_bench_'))
    try:
        bag = args.bag if args.bag is not None else record_experiment_bag(tmp)
        source = PlaySource(bag)
        duration = source.duration_ns * 1e-9
        count = sum(t.count for t in source.topics.values())
        native = count / duration
        print(f'bag: {bag}: {count} messages on {len(source.topics)} topics over {duration:.3f} s '
              f'(native rate {native:.0f} msg/s)')
        rebag = tmp / 'rebag'
        topics = str(sorted(source.topics)).replace("'", '"')
        log = (tmp / 'recorder.log').open('wb')
        rec = subprocess.Popen([str(BIN / 'recorder_node'), '--ros-args', '-p', f'output:={rebag}',
                                '-p', f'topics:={topics}', '-p', 'discovery_period_s:=0.2'],
                               stdout=log, stderr=log)
        rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
        published: dict[str, int] = {}

        def run(rate: float):  # type: ignore[no-untyped-def]
            result = play_once(source, rate)
            for topic, n in result.counts.items():
                published[topic] = published.get(topic, 0) + n
            return result

        try:
            print(f'load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores')
            def keeps(rate: float) -> bool:
                for _ in range(args.tries):
                    r = run(rate)
                    ok = r.lag_quantile(0.5) <= P50_OK_S and r.lag_quantile(0.9) <= P90_OK_S
                    print(f'  rate {rate:7.2f}: {r.wall_s:.3f} s wall (due {duration / rate:.3f} s), '
                          f'{lags(r)}: {"keeps" if ok else "breaks"} the timing')
                    if ok:
                        return True
                return False

            print('baseline, rate 1:')
            base_ok = keeps(1.0)
            fast = run(1e6)
            ceiling = fast.message_count / fast.wall_s
            print(f'unthrottled: {fast.message_count} messages in {fast.wall_s:.3f} s = {ceiling:.0f} msg/s '
                  f'= RATIO {ceiling / native:.1f} x the native rate (the ceiling)')
            good, bad = (1.0, None) if base_ok else (0.0, 1.0)
            rate = 2.0
            while bad is None and rate <= args.max_rate:
                if not keeps(rate):
                    bad = rate
                    break
                good, rate = rate, rate * 2
            for _ in range(3 if bad else 0):
                mid = (good + bad) / 2  # type: ignore[operator]
                if keeps(mid):
                    good = mid
                else:
                    bad = mid
            print(f'highest rate that keeps the timing: {good:.2f} = RATIO {good:.2f} x the native rate '
                  f'({good * native:.0f} msg/s; lag p50 <= {P50_OK_S * 1e3:.0f} ms, p90 <= '
                  f'{P90_OK_S * 1e3:.0f} ms in the best of {args.tries}); '
                  f'load average {os.getloadavg()[0]:.1f}')
        finally:
            rclpy.try_shutdown()
            # Acknowledged is not yet taken: the recorder drops what is still queued when it stops.
            time.sleep(1.0)
            rec.send_signal(signal.SIGINT)
            rec.wait(timeout=60)
            log.close()
            source.close()
        with PlaySource(rebag) as again:
            got = {name: t.count for name, t in again.topics.items()}
        lost = {t: n - got.get(t, 0) for t, n in published.items() if n != got.get(t, 0)}
        print(f'recorder_node received {sum(got.values())} of {sum(published.values())} published'
              + (f'; lost {lost}' if lost else ' (none lost)'))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
