"""Request-to-plan latency of planner_node: from a warm atlas and from none (it searches).

Starts planner_node (its console script) as a separate process, once with an atlas and once
without, and from this process sends speed requests through /planner/set_parameters. Latency
is measured from the SetParameters call to the arrival of the new /plan/summary (plan_id
advanced). Prints p50 / p99 for both and the ratio no-atlas / atlas (same machine, same run).

Usage: .venv/bin/python benchmarks/planner_latency.py [--requests 20] [--cold-requests 3]
       [--atlas ATLAS.json]   (default: a small atlas swept here, c = 1, tau 0.6/0.8, beta 85-89 deg)

Without an atlas the node searches its default grid (10 torques x 30 landing angles) afresh
for every request; with one it continues the atlas row of the nearest damping. Measured on the
2-core shared machine (small atlas, 20 + 3 requests at 1M): atlas p50 0.031 s, p99 0.072 s;
no atlas p50 26.5 s, p99 29.8 s (start-up with its first plan 61 s); ratio ~870x (p50).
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


def _small_atlas(path: Path) -> float:
    from tdrslip_core.maps.atlas import AtlasSpec
    from tdrslip_ros.orchestration.sweep import run_sweep

    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.6, 0.8),
                     beta_values=tuple(math.radians(b) for b in range(85, 90)), rslip_v_values=(1.6,))
    t0 = time.perf_counter()
    run_sweep(spec, path, workers=1)
    return time.perf_counter() - t0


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
        from rcl_interfaces.srv import SetParameters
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

        def on_summary(msg: DiagnosticStatus) -> None:
            pid = int(summary_values(msg)['plan_id'])
            if pid > self.plan_id:
                self.plan_id, self.arrived = pid, time.perf_counter()

        self.node.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, on_summary, LATCHED_QOS)
        self.client = self.node.create_client(SetParameters, '/planner/set_parameters')
        self._until(lambda: self.client.service_is_ready() and self.plan_id > 0, START_TIMEOUT, 'start-up')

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


def run(context: Any, atlas: Path | None, speeds: list[float], tmp: Path) -> tuple[list[float], float]:
    lines = ['planner:', '  ros__parameters:', f'    speed: {speeds[0]!r}', "    damper: '1M'",
             f"    atlas: '{atlas or ''}'"]
    params = tmp / ('planner_atlas.yaml' if atlas else 'planner_none.yaml')
    params.write_text('\n'.join(lines) + '\n')
    log = tmp / (params.stem + '.log')
    with log.open('wb') as out:
        t0 = time.perf_counter()
        proc = subprocess.Popen([str(EXE), '--ros-args', '--params-file', str(ROBOT_YAML), '--params-file',
                                 str(params), '--log-level', 'warn'], stdout=out, stderr=subprocess.STDOUT)
        bench: Bench | None = None
        try:
            bench = Bench(context, proc)
            startup = time.perf_counter() - t0
            latencies = []
            for speed in speeds[1:]:
                lat, reason = bench.request(speed)
                if lat is None:
                    print(f'  refused {speed:.4f} m/s: {reason}')
                else:
                    latencies.append(lat)
            return latencies, startup
        except RuntimeError:
            print(log.read_text(), file=sys.stderr)
            raise
        finally:
            if bench is not None:
                bench.close()
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=120)
            except subprocess.TimeoutExpired:
                proc.kill()


def _stats(xs: list[float]) -> tuple[float, float]:
    a = np.asarray(xs)
    return float(np.percentile(a, 50)), float(np.percentile(a, 99))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--requests', type=int, default=20, help='requests with the atlas')
    ap.add_argument('--cold-requests', type=int, default=3, help='requests without an atlas')
    ap.add_argument('--atlas', type=Path, default=None)
    args = ap.parse_args()
    os.environ.setdefault('ROS_DOMAIN_ID', str(1 + os.getpid() % 101))
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    os.environ.setdefault('AMENT_PREFIX_PATH', sys.prefix)

    import rclpy
    from rclpy.context import Context

    with tempfile.TemporaryDirectory(prefix='planner_latency_') as d:
        tmp = Path(d)
        atlas = args.atlas
        if atlas is None:
            atlas = tmp / 'atlas.json'
            print(f'small atlas swept in {_small_atlas(atlas):.1f} s')
        speeds = _speeds(atlas, args.requests + 1)
        context = Context()
        rclpy.init(context=context, domain_id=int(os.environ['ROS_DOMAIN_ID']))
        try:
            warm, warm_start = run(context, atlas, speeds, tmp)
            cold_speeds = speeds[:args.cold_requests + 1]
            cold, cold_start = run(context, None, cold_speeds, tmp)
        finally:
            rclpy.try_shutdown(context=context)
    if not warm or not cold:
        print('no successful requests to compare', file=sys.stderr)
        return 1
    w50, w99 = _stats(warm)
    c50, c99 = _stats(cold)
    print(f'atlas    ({len(warm):2d} requests): p50 {w50:7.3f} s, p99 {w99:7.3f} s (start-up with first plan '
          f'{warm_start:.1f} s)')
    print(f'no atlas ({len(cold):2d} requests): p50 {c50:7.3f} s, p99 {c99:7.3f} s (start-up with first plan '
          f'{cold_start:.1f} s)')
    print(f'ratio no-atlas / atlas: p50 {c50 / w50:.1f}x  p99 {c99 / w99:.1f}x')
    return 0


if __name__ == '__main__':
    sys.exit(main())
