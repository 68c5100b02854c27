"""A warm process that forks the node executables, so a run's graph starts without their imports.

A run of `tdrslip_ros.orchestration.experiment.run_once` starts four Python processes; each pays for
the interpreter, the ROS wheels' re-exec and its imports (rclpy, numpy, scipy, numba, pybullet,
the node module: 0.8-2.2 s of wall time each on 2 cores) before it is a node. The zygote pays that
once: a process (``python -m tdrslip_ros.orchestration.zygote``) that imports every node module of
the package's console scripts and then, per request, forks a child that becomes one node: its own
session, the parent-death signal, stdout/stderr into the node's log, the run's environment
(ROS_DOMAIN_ID, the Fast DDS profile), ``sys.argv`` as the executable would have it, then the entry
point's ``main()``. The zygote itself never calls rclpy.init and starts no thread of its own, so
each child is a node process like a fresh one (rclpy initialised in the child, its own DDS
participant): the graph of a run is still a fresh graph, only without the start-up cost. It also
loads the model's compiled kernel once (`_warm_up`: numba's on-disk cache, ~4 s of a planner's first
plan on a loaded machine), the same machine code every fresh planner loads for itself.

Protocol (JSON lines): requests on the zygote's stdin ``{"exe", "argv", "env", "log", "cwd"}``, answers
on its stdout ``{"pid": N}`` or ``{"error": "..."}``, and ``{"exit": pid, "code": c}`` when a child ends
(c as Popen's returncode: negative for a signal). EOF on stdin ends the zygote.

Lifetime: the zygote gets the parent-death signal SIGTERM from the orchestrator's thread that
started it and every child gets it from the zygote, so a killed orchestrator (even SIGKILL) takes
the zygote and then every node with it (the recorder closes its bag on SIGTERM).
"""

from __future__ import annotations

import ctypes
import importlib
import inspect
import json
import os
import select
import signal
import subprocess
import sys
import threading
import time
import traceback
from collections.abc import Callable
from importlib.metadata import entry_points
from pathlib import Path
from typing import IO, Any

from tdrslip_ros.graph import NODE_NAMES

_PR_SET_PDEATHSIG = 1
POLL_S = 0.02  # how often the zygote reaps its children while no request comes


_prctl: Callable[..., int] | None
try:
    _prctl = ctypes.CDLL(None, use_errno=True).prctl  # resolved here: no dlopen after fork
except (OSError, AttributeError):  # not Linux
    _prctl = None


def term_on_parent_death() -> None:
    """SIGTERM this process when the thread that forked it dies (prctl PR_SET_PDEATHSIG, kept
    across exec; nothing where there is no prctl)."""
    if _prctl is not None:
        _prctl(_PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)


def die_with(parent: int) -> Callable[[], None]:
    """A preexec_fn: term_on_parent_death, and SIGTERM at once if the parent is already gone."""
    def preexec() -> None:
        term_on_parent_death()
        if os.getppid() != parent:
            os.kill(os.getpid(), signal.SIGTERM)
    return preexec


class ZygoteError(RuntimeError):
    """The zygote could not start a node (one line: the executable and why)."""


def entry_point(exe: str) -> tuple[str, str]:
    """(module, function) of the console script `exe` (setup.py's entry points, the one source)."""
    found = [ep for ep in entry_points(group='console_scripts', name=exe)
             if ep.module.split('.')[0] in ('tdrslip_ros', 'hexapod_sim_node')]
    if not found:
        msg = f'{exe}: no console script of this package (pip install -e . installs them)'
        raise ZygoteError(msg)
    return found[0].module, found[0].attr


# ---------------------------------------------------------------------- the zygote process


def _warm_up() -> None:
    """One stride through the compiled kernel (tdrslip_core.model.kernel), so that its numba dispatchers
    hold their machine code before the fork. Serial code only: numba's parallel threading layer would
    start threads, which a fork does not carry."""
    import math

    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.model.stride import simulate_stride

    simulate_stride(RobotParams().to_model(), math.radians(88.0), 1.0, math.radians(60.0), samples=11)
    # rclpy's logger finds its caller with inspect.getframeinfo, whose first call maps the file of
    # every loaded module (~60 ms of CPU in each node): mapped once here, inherited by every fork.
    inspect.getframeinfo(sys._getframe())


def _child(request: dict[str, Any], proto: tuple[int, int], zygote_pid: int,
           mains: dict[str, Callable[[], Any]]) -> None:
    """In the forked child: become the node `request['exe']` and never return."""
    code: Any = 1
    try:
        os.setsid()  # own session, as start_new_session: a terminal's Ctrl-C reaches only the orchestrator
        term_on_parent_death()
        if os.getppid() != zygote_pid:
            os._exit(143)
        for fd in proto:
            os.close(fd)
        log = os.open(request['log'], os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.dup2(log, 1)
        os.dup2(log, 2)
        os.close(log)
        os.close(null)
        os.chdir(request['cwd'])
        os.environ.clear()
        os.environ.update(request['env'])
        sys.argv = list(request['argv'])
        from tdrslip_ros.nodes import spinning

        spinning._stop.clear()
        spinning.note_stop_signals()  # as the node module's import does in a fresh process
        code = mains[request['exe']]()
    except SystemExit as exc:
        code = exc.code
    except BaseException:  # the child must end here, whatever happened
        traceback.print_exc()
        code = 1
    if code is None:
        code = 0
    elif not isinstance(code, int):
        print(code, file=sys.stderr)
        code = 1
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(code)


def serve() -> int:
    """The zygote's main loop (see the module docstring)."""
    proto_in, proto_out = os.dup(0), os.dup(1)
    null = os.open(os.devnull, os.O_RDWR)
    os.dup2(null, 0)
    os.dup2(2, 1)  # stray prints of imported modules go to the zygote's stderr, not the protocol
    os.close(null)
    mains: dict[str, Callable[[], Any]] = {}
    for exe in NODE_NAMES:
        module, attr = entry_point(exe)
        mains[exe] = getattr(importlib.import_module(module), attr)
    try:
        _warm_up()
    except Exception:  # a slower first plan, nothing else: the children load the kernel themselves
        traceback.print_exc()
    if threading.active_count() != 1:
        msg = (f'the zygote has {threading.active_count()} Python threads after its imports; a fork would '
               'not carry them')
        raise ZygoteError(msg)
    # The node modules note SIGINT/SIGTERM for their nodes; the zygote itself ends on SIGTERM (its
    # parent's death) and ignores SIGINT (it has its own session).
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    me = os.getpid()

    def say(doc: dict[str, Any]) -> None:
        os.write(proto_out, (json.dumps(doc) + '\n').encode())

    say({'ready': me})
    buffer = b''
    while True:
        while True:  # reap every ended child
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                break
            if pid == 0:
                break
            say({'exit': pid, 'code': os.waitstatus_to_exitcode(status)})
        readable, _, _ = select.select([proto_in], [], [], POLL_S)
        if not readable:
            continue
        chunk = os.read(proto_in, 1 << 16)
        if not chunk:
            return 0
        buffer += chunk
        while b'\n' in buffer:
            line, buffer = buffer.split(b'\n', 1)
            request = json.loads(line)
            if request.get('exe') not in mains:
                say({'error': f'unknown executable {request.get("exe")!r}'})
                continue
            pid = os.fork()
            if pid == 0:
                _child(request, (proto_in, proto_out), me, mains)
            say({'pid': pid})


# ---------------------------------------------------------------------- the orchestrator's side


class ZygoteProcess:
    """A node forked by the zygote, with the part of subprocess.Popen's interface the orchestrator uses."""

    def __init__(self, zygote: Zygote, pid: int) -> None:
        self._zygote, self.pid = zygote, pid
        self.returncode: Any = None  # as Popen.returncode: None while running

    def poll(self) -> int | None:
        if self.returncode is None:
            self.returncode = self._zygote.exit_code(self.pid)
        code: int | None = self.returncode
        return code

    def wait(self, timeout: float | None = None) -> int:
        code = self._zygote.wait_exit(self.pid, timeout)
        if code is None:
            raise subprocess.TimeoutExpired(f'pid {self.pid}', timeout or 0.0)
        self.returncode = code
        return code

    def send_signal(self, sig: int) -> None:
        if self.poll() is None:  # not yet reaped, so the pid is still this child's
            os.kill(self.pid, sig)


class Zygote:
    """Starts and talks to the zygote process; `spawn` forks one node. A context manager."""

    def __init__(self, log: Path | None = None, start_timeout_s: float = 120.0) -> None:
        """log: the zygote's own stderr (import warnings, a crash); None: this process's stderr."""

        self._exits: dict[int, int] = {}
        self._answers: list[dict[str, Any]] = []
        self._cond = threading.Condition()
        self._lock = threading.Lock()  # one spawn request at a time
        self._closed = False
        # The parent-death signal comes from this thread's end: created by the thread that runs the campaign.
        err = log.open('ab') if log is not None else None
        try:
            self._proc = subprocess.Popen([sys.executable, '-m', 'tdrslip_ros.orchestration.zygote'],
                                          stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=err,
                                          start_new_session=True, preexec_fn=die_with(os.getpid()))
        finally:
            if err is not None:
                err.close()
        assert self._proc.stdout is not None and self._proc.stdin is not None
        self._stdin: IO[bytes] = self._proc.stdin
        self._reader = threading.Thread(target=self._read, args=(self._proc.stdout,), daemon=True,
                                        name='zygote-reader')
        self._reader.start()
        ready = self._answer(start_timeout_s)
        if 'ready' not in ready:
            self.close()
            msg = f'the zygote did not start: {ready.get("error", "no answer")}'
            raise ZygoteError(msg)

    def _read(self, stream: IO[bytes]) -> None:
        for line in stream:
            doc = json.loads(line)
            with self._cond:
                if 'exit' in doc:
                    self._exits[int(doc['exit'])] = int(doc['code'])
                else:
                    self._answers.append(doc)
                self._cond.notify_all()
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    def _answer(self, timeout: float) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        with self._cond:
            while not self._answers:
                left = deadline - time.monotonic()
                if self._closed or left <= 0:
                    return {'error': 'the zygote exited' if self._closed else f'no answer in {timeout:g} s'}
                self._cond.wait(left)
            return self._answers.pop(0)

    @property
    def alive(self) -> bool:
        return self._proc.poll() is None and not self._closed

    def spawn(self, exe: str, argv: list[str], log: Path, env: dict[str, str]) -> ZygoteProcess:
        """Fork the node `exe` with command line `argv` (argv[0] the executable's path); its output
        is appended to `log`. ZygoteError if the zygote is gone or refuses."""
        request = {'exe': exe, 'argv': argv, 'env': env, 'log': str(log), 'cwd': os.getcwd()}
        with self._lock:
            if not self.alive:
                msg = f'{exe}: the zygote has exited (code {self._proc.poll()})'
                raise ZygoteError(msg)
            try:
                self._stdin.write((json.dumps(request) + '\n').encode())
                self._stdin.flush()
            except (BrokenPipeError, OSError) as exc:
                msg = f'{exe}: the zygote has exited ({exc})'
                raise ZygoteError(msg) from None
            answer = self._answer(30.0)
        if 'pid' not in answer:
            msg = f'{exe}: {answer.get("error", "no answer from the zygote")}'
            raise ZygoteError(msg)
        return ZygoteProcess(self, int(answer['pid']))

    def exit_code(self, pid: int) -> int | None:
        with self._cond:
            code = self._exits.get(pid)
            if code is None and self._closed:
                return -int(signal.SIGKILL)  # the zygote is gone and never reported it: dead with it
            return code

    def wait_exit(self, pid: int, timeout: float | None) -> int | None:
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._cond:
            while pid not in self._exits and not self._closed:
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    return None
                self._cond.wait(left)
        return self.exit_code(pid)

    def close(self) -> None:
        """End the zygote (EOF on its stdin; SIGTERM if it does not go within 5 s)."""
        try:
            self._stdin.close()
        except OSError:
            pass
        try:
            self._proc.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            self._proc.terminate()
            self._proc.wait(timeout=5.0)
        self._reader.join(timeout=5.0)

    def __enter__(self) -> Zygote:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


if __name__ == '__main__':
    sys.exit(serve())
