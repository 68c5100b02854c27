"""Run one node executable with its hot functions timed (main-thread CPU per call, by activity).

Used by benchmarks/graph_cpu.py --timing DIR: each node of the run is started as
`python benchmarks/node_timing.py DIR <exe> <args>`; this wraps the functions below with
time.thread_time() counters (inclusive: a wrapped call inside another counts in both), runs the
executable's entry point, and writes DIR/<exe>.json with {activity: [calls, cpu_s]} at exit. The
rclpy publish calls are split by topic. The counters cost ~1 us a call.
"""

from __future__ import annotations

import atexit
import functools
import importlib
import json
import sys
import time
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

#: exe -> (module, attribute path, activity) of the functions to time.
HOT: dict[str, list[tuple[str, str, str]]] = {
    'hexapod_sim_node': [
        ('hexapod_sim_node.node', 'HexapodSimNode.run', 'run loop (all)'),
        ('hexapod_sim_node.node', 'HexapodSimNode._wait_for_window', 'waiting for windows (in run loop)'),
        ('hexapod_sim_node.world', 'World.step', 'physics: World.step'),
        ('hexapod_sim_node.world', 'World.plate_wrenches', 'physics: plate_wrenches'),
        ('hexapod_sim_node.world', 'World.set_hip_targets', 'physics: set_hip_targets'),
        ('hexapod_sim_node.trajectory', 'HipCommander.setpoint', 'commands: setpoint'),
        ('hexapod_sim_node.node', 'HexapodSimNode._publish', 'publishing: _publish (all)'),
        ('hexapod_sim_node.node', 'HexapodSimNode._take_commands', 'commands: take /hip_trajectory'),
        ('hexapod_sim_node.node', 'HexapodSimNode._publish_diagnostics', 'publishing: diagnostics'),
        ('rclpy.executors', 'SingleThreadedExecutor.spin_once', 'executor: spin_once'),
        ('hexapod_sim_node.world', 'World.rotation_matrix', 'publishing: odom rotation_matrix'),
        ('hexapod_sim_node.world', 'World.fault', 'faults: World.fault'),
    ],
    'tripod_gait_node': [
        ('rclpy.executors', 'SingleThreadedExecutor.spin_once', 'executor: spin_once (all)'),
        ('rclpy.executors', 'Executor._wait_for_ready_callbacks', 'executor: wait + wait-set'),
        ('rclpy.time_source', 'TimeSource.clock_callback', '/clock: TimeSource.clock_callback'),
        ('tdrslip_ros.nodes.tripod_gait', 'TripodGaitNode._on_timer', 'timer: _on_timer (all)'),
        ('tdrslip_ros.nodes.tripod_gait', 'TripodGaitNode._window', 'windows: build'),
        ('tdrslip_ros.nodes.tripod_gait', 'TripodGaitNode._publish_status', 'status: _publish_status'),
        ('tdrslip_core.planning.gait', 'TripodGait.command', 'windows: TripodGait.command'),
    ],
    'recorder_node': [
        ('rclpy.executors', 'SingleThreadedExecutor.spin_once', 'executor: spin_once (all)'),
        ('rclpy.executors', 'Executor._wait_for_ready_callbacks', 'executor: wait + wait-set'),
        ('rclpy.time_source', 'TimeSource.clock_callback', '/clock: TimeSource.clock_callback'),
        ('tdrslip_ros.nodes.recorder', 'RecorderNode._drain', 'drain (all)'),
        ('tdrslip_ros.io.bags', 'BagWriter.write', 'bag: BagWriter.write'),
    ],
    'planner_node': [],
}

_counts: dict[str, list[float]] = {}


def _wrap(owner: Any, attr: str, activity: str) -> None:
    fn = getattr(owner, attr)
    slot = _counts.setdefault(activity, [0, 0.0])
    clock = time.thread_time

    @functools.wraps(fn)
    def timed(*args: Any, **kwargs: Any) -> Any:
        t0 = clock()
        try:
            return fn(*args, **kwargs)
        finally:
            slot[0] += 1
            slot[1] += clock() - t0
    setattr(owner, attr, timed)


def _wrap_publish() -> None:
    from rclpy.publisher import Publisher

    fn = Publisher.publish
    clock = time.thread_time

    def timed(self: Any, msg: Any) -> None:
        t0 = clock()
        try:
            fn(self, msg)
        finally:
            slot = _counts.setdefault(f'publish {self.topic_name}', [0, 0.0])
            slot[0] += 1
            slot[1] += clock() - t0
    Publisher.publish = timed  # type: ignore[method-assign]


def main() -> None:
    out, exe, *args = sys.argv[1:]
    sys.argv = [exe, *args]
    for module, path, activity in HOT.get(exe, []):
        owner: Any = importlib.import_module(module)
        *parents, attr = path.split('.')
        for p in parents:
            owner = getattr(owner, p)
        _wrap(owner, attr, activity)
    _wrap_publish()

    def dump() -> None:
        total = time.thread_time()
        data = {'main thread CPU s (process life)': [1, total], **_counts}
        Path(out, f'{exe}.json').write_text(json.dumps(data, indent=1))
    atexit.register(dump)
    (ep,) = [e for e in entry_points(group='console_scripts') if e.name == exe]
    code = ep.load()()
    dump()
    sys.exit(code)


if __name__ == '__main__':
    main()
