"""Start-up and spinning for the single-threaded nodes, with stop signals handled in Python.

rclpy installs C-level handlers for SIGINT and SIGTERM that wake the executor from another thread.
On a loaded 2-core machine the gait node, blocked in rcl_wait, sometimes never woke after a
SIGTERM (once in CI and in 1 of 12 runs of its DDS test with both cores loaded: still waiting
30 s later, py-spy showed it in rcl_wait). Here rclpy installs no handlers: a Python handler notes SIGINT and
SIGTERM, the executor waits at most `period_s` at a time, and `spin` raises KeyboardInterrupt
between callbacks once a signal came (never in the middle of one, e.g. of a bag write).

    init(args)              # instead of rclpy.init(args=args)
    spin(node)              # instead of rclpy.spin(node); KeyboardInterrupt after a signal

`init` also checks the params files first (tdrslip_ros.params_files: a missing, malformed or
wrongly typed layered file is one line and exit 2) and `spin` compares them with the node's
declared parameters before its first callback. A node that does long work in executor threads
(the planner) passes its own executor to `spin`; `stopping()` tells it a stop signal came.
"""

from __future__ import annotations

import signal
from types import FrameType

from rclpy.executors import Executor, SingleThreadedExecutor
from rclpy.node import Node

from tdrslip_ros import params_files

SPIN_PERIOD_S = 0.1  # longest wait in rcl_wait before a pending stop signal is seen

_stop: list[str] = []  # names of the stop signals received


def _on_signal(signum: int, frame: FrameType | None) -> None:
    # Only note it: raising here could interrupt a callback half-way (e.g. a bag write).
    _stop.append(signal.Signals(signum).name)


def init(args: list[str] | None = None, node_name: str | None = None) -> None:
    """rclpy.init without rclpy's signal handlers, after checking the params files (SystemExit(2)
    with one line on a bad one); SIGINT and SIGTERM stop `spin`."""
    install_handlers()
    params_files.init(node_name or _program(), args, signals=False)


def install_handlers() -> None:
    """SIGINT and SIGTERM are noted (see `stopping`), not raised."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)


def stopping() -> str | None:
    """The first stop signal received, if any."""
    return _stop[0] if _stop else None


def _program() -> str:
    import os
    import sys

    return os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else 'node'


def spin(node: Node, period_s: float = SPIN_PERIOD_S, executor: Executor | None = None) -> None:
    """Spin `node` until a stop signal (then KeyboardInterrupt, between callbacks) or the
    context shuts down. The params files are checked against the node's declarations first
    (a wrongly typed value: one line and SystemExit(2); an unknown key: a logged warning)."""
    params_files.check_declared_or_exit(node)
    if executor is None:
        executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        while node.context.ok() and not _stop:
            executor.spin_once(timeout_sec=period_s)
    finally:
        executor.remove_node(node)
        executor.shutdown(timeout_sec=0.0)
    if _stop:
        raise KeyboardInterrupt(_stop[0])
