"""Start-up and spinning for the nodes, with stop signals handled in Python.

rclpy installs C-level handlers for SIGINT and SIGTERM that wake the executor from another thread.
On a loaded 2-core machine the gait node, blocked in rcl_wait, sometimes never woke after a
SIGTERM (once in CI and in 1 of 12 runs of its DDS test with both cores loaded: still waiting
30 s later, py-spy showed it in rcl_wait). rclpy's handler also shuts the context down at once, so
a node busy in its own loop (the simulator) then fails in its next publish ("publisher's context is
invalid"). Here rclpy installs no handlers: a Python handler notes SIGINT and SIGTERM, the executor
waits at most `period_s` at a time, and `spin` raises KeyboardInterrupt between callbacks once a
signal came (never in the middle of one, e.g. of a bag write); a node with its own loop polls
`stop_requested()`.

    note_stop_signals()     # first thing in a node module, before its slow imports (start-up)
    init(args)              # instead of rclpy.init(args=args)
    spin(node)              # instead of rclpy.spin(node); KeyboardInterrupt after a signal

This module imports rclpy only inside its functions, so noting signals costs nothing at import.
Importing a node module therefore turns Ctrl-C into a noted signal for the whole process: node
modules are entry points, not libraries (nothing imports them; tests run them as processes).
"""

from __future__ import annotations

import signal
from types import FrameType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rclpy.node import Node

SPIN_PERIOD_S = 0.1  # longest wait in rcl_wait before a pending stop signal is seen

_stop: list[str] = []  # names of the stop signals received


def _on_signal(signum: int, frame: FrameType | None) -> None:
    # Only note it: raising here could interrupt a callback half-way (e.g. a bag write).
    _stop.append(signal.Signals(signum).name)


def note_stop_signals() -> None:
    """From now on SIGINT and SIGTERM are only noted (see `stop_requested`)."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)


def stop_requested() -> str:
    """The name of the first stop signal received ('' if none)."""
    return _stop[0] if _stop else ''


def init(args: list[str] | None = None) -> None:
    """rclpy.init without rclpy's signal handlers; SIGINT and SIGTERM stop `spin`."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    note_stop_signals()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    note_stop_signals()  # again, whatever rclpy.init did to the handlers


def spin(node: Node, period_s: float = SPIN_PERIOD_S) -> None:
    """Spin `node` until a stop signal (then KeyboardInterrupt, between callbacks) or the
    context shuts down."""
    from rclpy.executors import SingleThreadedExecutor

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
