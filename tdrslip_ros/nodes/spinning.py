"""Start-up and spinning for the nodes, with stop signals handled in Python.

rclpy installs C-level handlers for SIGINT and SIGTERM that wake the executor from another thread.
On a loaded 2-core machine the gait node, blocked in rcl_wait, sometimes never woke after a
SIGTERM (py-spy showed it in rcl_wait). rclpy's handler also shuts the context down at once, so
a node busy in its own loop (the simulator) then fails in its next publish ("publisher's context is
invalid"). Here rclpy installs no handlers: a Python handler notes SIGINT and SIGTERM, the executor
waits at most `period_s` at a time, and `spin` raises KeyboardInterrupt between callbacks once a
signal came (never in the middle of one, e.g. of a bag write); a node with its own loop polls
`stop_requested()`.

    note_stop_signals()     # first thing in a node module, before its slow imports (start-up)
    init(args, node_name)   # instead of rclpy.init(args=args)
    spin(node)              # instead of rclpy.spin(node); KeyboardInterrupt after a signal

`init` also checks the params files first (tdrslip_ros.io.params_files: a missing, malformed or
wrongly typed layered file is one line and exit 2) and `spin` compares them with the node's
declared parameters before its first callback. A node that does long work in executor threads
(the planner) passes its own executor to `spin`.

This module imports rclpy only inside its functions, so noting signals costs nothing at import.
Importing a node module therefore turns Ctrl-C into a noted signal for the whole process: node
modules are entry points, not libraries (nothing imports them; tests run them as processes).
"""

from __future__ import annotations

import signal
from types import FrameType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rclpy.executors import Executor
    from rclpy.node import Node

SPIN_PERIOD_S = 0.1  # longest wait in rcl_wait before a pending stop signal is seen
TEARDOWN_S = 10.0  # destroy_node + rclpy shutdown normally take well under a second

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


def _program() -> str:
    import os
    import sys

    return os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else 'node'


def init(args: list[str] | None = None, node_name: str | None = None) -> None:
    """rclpy.init without rclpy's signal handlers, after checking the params files (SystemExit(2)
    with one line on a bad one); SIGINT and SIGTERM stop `spin`."""
    from tdrslip_ros.io import params_files

    note_stop_signals()
    params_files.init(node_name or _program(), args, signals=False)
    note_stop_signals()  # again, whatever rclpy.init did to the handlers


def exit_if_teardown_hangs(status: int, program: str, seconds: float = TEARDOWN_S) -> None:
    """Call once the node's own work is safe (the recorder: its bag closed), before destroying the
    node and shutting rclpy down: if those have not returned within `seconds`, say so on stderr and
    end the process with `status`. (Once, in a CI run, a recorder stopped while its one matched
    writer's process was stopping too never returned from that teardown.)"""
    import os
    import sys
    import threading

    def give_up() -> None:
        print(f'{program}: the DDS teardown did not finish within {seconds:g} s; exiting', file=sys.stderr,
              flush=True)
        os._exit(status)

    timer = threading.Timer(seconds, give_up)
    timer.daemon = True
    timer.start()


def spin(node: Node, period_s: float = SPIN_PERIOD_S, executor: Executor | None = None) -> None:
    """Spin `node` until a stop signal (then KeyboardInterrupt, between callbacks) or the
    context shuts down. The params files are checked against the node's declarations first
    (a wrongly typed value: one line and SystemExit(2); an unknown key: a logged warning)."""
    from rclpy.executors import SingleThreadedExecutor

    from tdrslip_ros.io import params_files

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
