"""Request-to-plan latency of planner_node over DDS from the full default atlas, against the search.

Starts planner_node (its console script) with the full default atlas (results/atlas.json, made
here with ``tdrslip atlas`` when missing, ~45 s on 2 cores), once per criterion, and from this
process sends speed requests through /planner/set_parameters. Latency is measured from the
SetParameters call to the arrival of the new /plan/summary (plan_id advanced), after the node has
made its start-up damper's speed lattice ahead (index_ahead; the log line 'speed lattice ... ready',
whose time is printed). The node answers from its index (tdrslip_core.planning.planner_index: the
search's answer at the request's lattice speed). Baseline, in this process: the same requests
through the per-request search (``plan_running``) at that lattice speed, timed without DDS, and the
index's own time, once making the lattice points (as without index_ahead) and once looking them up;
every answer of the index is checked to equal the search's (but for the requested speed and the
message's note). With ``--cold`` it also starts a node with an
empty atlas cache: time until its parameters answer and "planning" is on /plan/summary, until
its first plan (the atlas build), and a second start from the cache.

Usage: .venv/bin/python benchmarks/planner_latency.py [--requests 20] [--atlas results/atlas.json]
       [--criteria robust similar_ics] [--cold] [--dds-only] [--profile]
Figures: docs/decisions.md, "Issue 16: planning in milliseconds".
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parent.parent
EXE = Path(sys.executable).parent / 'planner_node'
ROBOT_YAML = REPO / 'config' / 'robot.yaml'
START_TIMEOUT = 600.0
REQUEST_TIMEOUT = 600.0
LATTICE_TIMEOUT = 3600.0  # the start-up damper's lattice: ~1 min on an idle machine, 6 min at load 13
LATTICE_READY = 'speed lattice of damper'  # planner_node's log line once index_ahead is done
DEFAULT_ATLAS = REPO / 'results' / 'atlas.json'


def _default_atlas(path: Path) -> None:
    subprocess.run([str(Path(sys.executable).parent / 'tdrslip'), 'atlas', '--out', str(path)], check=True)


def _speeds(atlas: Path, n: int) -> list[float]:
    """n speeds spread over the widest feasible interval of the 1M damper, consecutive ones far apart."""
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli.plan import load_robot

    probe = plan_running(load_robot(ROBOT_YAML), 100.0, '1M', atlas=Atlas.load(atlas))
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    grid = np.linspace(lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo), n)
    step = next(s for s in (7, 5, 3, 1) if math.gcd(s, n) == 1)
    return [float(grid[(i * step) % n]) for i in range(n)]


class Bench:
    def __init__(self, context: Any, proc: subprocess.Popen[bytes]) -> None:
        from diagnostic_msgs.msg import DiagnosticStatus
        from rcl_interfaces.srv import GetParameters, SetParameters
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node

        from tdrslip_ros.graph import LATCHED_QOS, SUMMARY_TOPIC
        from tdrslip_ros.nodes.plan_msgs import summary_values

        self.proc = proc
        self.node = Node('planner_latency_bench', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.plan_id = 0
        self.arrived = 0.0
        self.state = ''  # 'planning' while the node builds its atlas

        def on_summary(msg: DiagnosticStatus) -> None:
            values = summary_values(msg)
            self.state = values.get('state', 'plan')
            pid = int(values['plan_id'])
            if pid > self.plan_id:
                self.plan_id, self.arrived = pid, time.perf_counter()

        self.node.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, on_summary, LATCHED_QOS)
        self.client = self.node.create_client(SetParameters, '/planner/set_parameters')
        self.get = self.node.create_client(GetParameters, '/planner/get_parameters')

    def started(self) -> None:
        self._until(lambda: self.client.service_is_ready() and self.plan_id > 0, START_TIMEOUT, 'start-up')

    def lattice(self, log: Path) -> None:
        """Until the node logs that its start-up damper's lattice is made."""
        self._until(lambda: LATTICE_READY in log.read_text(errors='replace'), LATTICE_TIMEOUT, 'index_ahead')

    def serving(self) -> None:
        """Until the node answers get_parameters and says 'planning' (or has a plan)."""
        from rcl_interfaces.srv import GetParameters

        self._until(lambda: self.get.service_is_ready() and self.state != '', START_TIMEOUT, 'start-up')
        future = self.get.call_async(GetParameters.Request(names=['speed']))
        self._until(future.done, REQUEST_TIMEOUT, 'get_parameters')

    def _until(self, done: Any, timeout: float, what: str) -> None:
        deadline = time.monotonic() + timeout
        while not done():
            if self.proc.poll() is not None:
                raise RuntimeError(f'planner_node exited with {self.proc.returncode} during {what}')
            if time.monotonic() > deadline:
                raise RuntimeError(f'planner_node: no answer in {timeout:g} s during {what}')
            self.executor.spin_once(timeout_sec=0.01)

    def request(self, speed: float) -> tuple[float | None, str]:
        """Latency (s) from the call to the new summary, or None and the refusal reason."""
        from rcl_interfaces.srv import SetParameters
        from rclpy.parameter import Parameter

        before = self.plan_id
        req = SetParameters.Request(parameters=[Parameter('speed', value=speed).to_parameter_msg()])
        t0 = time.perf_counter()
        future = self.client.call_async(req)
        self._until(future.done, REQUEST_TIMEOUT, f'request {speed:g} m/s')
        result = future.result().results[0]
        if not result.successful:
            return None, result.reason
        self._until(lambda: self.plan_id > before, REQUEST_TIMEOUT, f'plan of {speed:g} m/s')
        return self.arrived - t0, ''

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()


def _start(atlas: Path | None, speed: float, criterion: str, tmp: Path, name: str,
           env: dict[str, str] | None = None) -> tuple[subprocess.Popen[bytes], Path]:
    lines = ['planner:', '  ros__parameters:', f'    speed: {speed!r}', "    damper: '1M'",
             f"    atlas: '{atlas or ''}'", f"    criterion: '{criterion}'", '    index_ahead: true']
    params = tmp / f'{name}.yaml'
    params.write_text('\n'.join(lines) + '\n')
    log = tmp / f'{name}.log'
    with log.open('wb') as out:
        proc = subprocess.Popen([str(EXE), '--ros-args', '--params-file', str(ROBOT_YAML), '--params-file',
                                 str(params), '--log-level', 'info'], stdout=out, stderr=subprocess.STDOUT,
                                env=dict(env or os.environ, RCUTILS_LOGGING_BUFFERED_STREAM='0'))
    return proc, log


def _cpu_s(pid: int) -> float:
    """A process's user + system CPU time so far (s), from /proc (Linux)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _stop(proc: subprocess.Popen[bytes]) -> None:
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=120)
    except subprocess.TimeoutExpired:
        proc.kill()


def run(context: Any, atlas: Path, speeds: list[float], tmp: Path, criterion: str
        ) -> tuple[list[float], float, float]:
    """Latencies over DDS of speeds[1:] (speeds[0] is the start-up request), the start-up time
    (first plan) and the time from then until the start-up damper's lattice is made."""
    t0 = time.perf_counter()
    proc, log = _start(atlas, speeds[0], criterion, tmp, f'planner_{criterion}')
    bench: Bench | None = None
    try:
        bench = Bench(context, proc)
        bench.started()
        startup = time.perf_counter() - t0
        bench.lattice(log)
        ahead = time.perf_counter() - t0 - startup
        cpu0 = _cpu_s(proc.pid)
        latencies = []
        for speed in speeds[1:]:
            lat, reason = bench.request(speed)
            if lat is None:
                print(f'  refused {speed:.4f} m/s: {reason}')
            else:
                latencies.append(lat)
        print(f'  planner_node CPU per request (user + system, answered and refused): '
              f'{(_cpu_s(proc.pid) - cpu0) / max(1, len(speeds) - 1) * 1e3:.1f} ms')
        return latencies, startup, ahead
    except RuntimeError:
        print(log.read_text(), file=sys.stderr)
        raise
    finally:
        if bench is not None:
            bench.close()
        _stop(proc)


def cold(context: Any, speed: float, tmp: Path) -> tuple[float, float, float]:
    """No atlas, empty cache: (s until parameters answer with "planning" on /plan/summary, s until
    the first plan, s until the first plan of a second start from the cache)."""
    env = dict(os.environ, TDRSLIP_ATLAS_CACHE=str(tmp / 'cache'))
    out = []
    for k in range(2):
        t0 = time.perf_counter()
        proc, log = _start(None, speed, 'robust', tmp, f'planner_cold_{k}', env)
        bench: Bench | None = None
        try:
            bench = Bench(context, proc)
            if k == 0:
                bench.serving()
                out.append(time.perf_counter() - t0)
            bench.started()
            out.append(time.perf_counter() - t0)
        except RuntimeError:
            print(log.read_text(), file=sys.stderr)
            raise
        finally:
            if bench is not None:
                bench.close()
            _stop(proc)
    return out[0], out[1], out[2]


def in_process(atlas_path: Path, speeds: list[float], criterion: str
               ) -> tuple[list[float], list[float], list[float], int, float]:
    """For speeds[1:]: seconds per request by the search (at the request's lattice speed), by the
    index making its lattice points, by the index looking them up; answers that differ; the largest
    |average speed - request| of the answered plans (m/s)."""
    from dataclasses import replace

    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_core.planning.planner_index import PlannerIndex
    from tdrslip_ros.cli.plan import load_limits, load_robot

    atlas = Atlas.load(atlas_path)
    robot, limits = load_robot(ROBOT_YAML), load_limits(ROBOT_YAML, 1.0)
    index = PlannerIndex(robot, atlas, limits=limits)
    index.plan(speeds[0], '1M', criterion)
    search, making, looking, differ, off = [], [], [], 0, 0.0
    for speed in speeds[1:]:
        t0 = time.perf_counter()
        got = index.plan(speed, '1M', criterion)
        t1 = time.perf_counter()
        at = speed if got.solved_speed_mps is None else got.solved_speed_mps
        want = plan_running(robot, at, '1M', atlas=atlas, limits=limits, criterion=criterion)
        t2 = time.perf_counter()
        again = index.plan(speed, '1M', criterion)
        t3 = time.perf_counter()
        making.append(t1 - t0)
        search.append(t2 - t1)
        looking.append(t3 - t2)
        got = replace(got, speed_mps=at, message=got.message[:len(want.message)])
        same = (got.ok, got.message, got.limits, got.feasible_intervals_mps) == \
            (want.ok, want.message, want.limits, want.feasible_intervals_mps) and \
            (got.fixed_point is None) == (want.fixed_point is None) and \
            (got.fixed_point is None or want.fixed_point is None
             or (got.fixed_point.v, got.fixed_point.alpha, got.fixed_point.beta, got.fixed_point.params)
             == (want.fixed_point.v, want.fixed_point.alpha, want.fixed_point.beta, want.fixed_point.params))
        differ += not same or again.solved_speed_mps != got.solved_speed_mps
        if want.ok:
            off = max(off, abs(want.average_speed_mps - speed))
    return search, making, looking, differ, off


def profile(atlas_path: Path, requests: int, criteria: list[str]) -> int:
    """Where a request's time goes: cProfile of the search's and of the index's requests."""
    import cProfile
    import pstats

    speeds = _speeds(atlas_path, requests + 1)
    for criterion in criteria:
        prof = cProfile.Profile()
        prof.enable()
        search, making, _, differ, _ = in_process(atlas_path, speeds, criterion)
        prof.disable()
        print(f'{criterion}: search p50 {np.median(search) * 1e3:.1f} ms, index (making its lattice '
              f'points) p50 {np.median(making) * 1e3:.1f} ms, answers differing {differ}')
        pstats.Stats(prof).sort_stats('cumulative').print_stats(25)
    return 0


def _stats(xs: list[float]) -> tuple[float, float]:
    a = np.asarray(xs)
    return float(np.percentile(a, 50)), float(np.percentile(a, 99))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--requests', type=int, default=20, help='requests per criterion')
    ap.add_argument('--atlas', type=Path, default=DEFAULT_ATLAS,
                    help='the full default atlas (made with tdrslip atlas when missing)')
    ap.add_argument('--criteria', nargs='+', default=['robust', 'similar_ics'])
    ap.add_argument('--cold', action='store_true', help='also start without an atlas (builds one, ~1 min)')
    ap.add_argument('--dds-only', action='store_true',
                    help='only the requests over DDS (no in-process search to compare with, minutes)')
    ap.add_argument('--profile', action='store_true',
                    help='only profile (cProfile) the search and the index in process, no DDS')
    args = ap.parse_args()
    if args.profile:
        return profile(args.atlas, args.requests, args.criteria)
    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 101))
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    os.environ.setdefault('AMENT_PREFIX_PATH', sys.prefix)

    import rclpy
    from rclpy.context import Context

    if not args.atlas.exists():
        _default_atlas(args.atlas)
    speeds = _speeds(args.atlas, args.requests + 1)
    failed = False
    with tempfile.TemporaryDirectory(prefix='planner_latency_') as d:
        tmp = Path(d)
        context = Context()
        rclpy.init(context=context, domain_id=int(os.environ['ROS_DOMAIN_ID']))
        try:
            for criterion in args.criteria:
                dds, start, ahead = run(context, args.atlas, speeds, tmp, criterion)
                if args.dds_only:
                    d50, d99 = _stats(dds) if dds else (math.nan, math.nan)
                    print(f'load average {" ".join(f"{x:.1f}" for x in os.getloadavg())}')
                    print(f'{criterion:11s} over DDS ({len(dds):2d} requests, 1M): p50 {d50 * 1e3:7.1f} ms, '
                          f'p99 {d99 * 1e3:7.1f} ms (start-up with first plan {start:.1f} s, then the '
                          f'lattice ahead {ahead:.1f} s); slowest '
                          f'{" ".join(f"{x * 1e3:.1f}" for x in sorted(dds)[-4:])} ms')
                    failed |= not dds
                    continue
                search, making, looking, differ, off = in_process(args.atlas, speeds, criterion)
                if not dds:
                    print(f'{criterion}: no successful requests', file=sys.stderr)
                    failed = True
                    continue
                d50, d99 = _stats(dds)
                s50, s99 = _stats(search)
                m50, m99 = _stats(making)
                i50, i99 = _stats(looking)
                print(f'load average {" ".join(f"{x:.1f}" for x in os.getloadavg())}')
                print(f'{criterion:11s} over DDS ({len(dds):2d} requests, 1M): p50 {d50 * 1e3:7.1f} ms, '
                      f'p99 {d99 * 1e3:7.1f} ms (start-up with first plan {start:.1f} s, then the '
                      f'lattice ahead {ahead:.1f} s)')
                print(f'{"":11s} in process: search p50 {s50 * 1e3:7.1f} ms, p99 {s99 * 1e3:7.1f} ms; index '
                      f'making its lattice points p50 {m50 * 1e3:6.1f} ms, p99 {m99 * 1e3:6.1f} ms; looking '
                      f'them up p50 {i50 * 1e3:6.3f} ms, p99 {i99 * 1e3:6.3f} ms; ratio search / DDS p99 '
                      f'{s99 / d99:.1f}x; answers differing {differ} of {len(search)}; largest |average '
                      f'speed - request| {off * 1e3:.1f} mm/s')
                failed |= differ > 0
            if args.cold:
                serve, first, second = cold(context, speeds[0], tmp)
                print(f'no atlas, empty cache: parameters and "planning" after {serve:.2f} s, first plan '
                      f'(atlas built) after {first:.1f} s; second start (cached) first plan after '
                      f'{second:.2f} s')
        finally:
            rclpy.try_shutdown(context=context)
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
