"""Orchestration of one experiment: the node graph as separate processes, one run at a time.

An experiment is a params file in config/experiments/ (standard ROS 2 format; see those files
for every key). Its ``experiment:`` section says how long a run lasts in sim time, how many
runs there are, the simulator seed of each run and which executables to start. Per run,
`run_once`:

1. starts every executable of ``experiment.nodes`` at once, each as its own process (the
   file ``ros2 run tdrslip_hexapod <exe>`` resolves: ``<prefix>/lib/tdrslip_hexapod/<exe>`` of
   an ament prefix, else the console script next to this interpreter) with
   ``--ros-args --params-file config/robot.yaml --params-file config/sim.yaml --params-file
   CONFIG`` and per-run overrides scoped to their node (``-p hexapod_sim:seed:=S``: an
   unscoped ``-p`` loses against a node's own section of a params file, e.g. sim.yaml's
   ``hexapod_sim: seed: 0``); ``use_sim_time:=true`` for the gait node and the recorder
   (`SIM_TIME_NODES`), false for the simulator (it owns /clock) and the planner; with a recorder
   in the graph, ``hexapod_sim:wait_for_subscriber:=recorder``: the simulator holds sim time at 0
   until the recorder has subscribed to its streamed topics (and until the first window, up to its
   ``wait_for_first_command_s``), so the bag starts at t = 0 whichever node comes up first;
2. waits (with an rclpy node of its own) until every node is on the graph and the recorder
   has subscribed to each recorded topic that has a publisher;
3. runs until the simulator exits (0: duration reached, 3: fault such as falling over);
4. stops the other nodes with SIGINT (then SIGTERM, then SIGKILL, ``stop_timeout_s`` apart);
5. writes ``DIR/run_k/run.json`` (status, reason, exit codes, the simulator's final
   ``end_reason`` from /diagnostics, the plan summary, wall time, seed, pids); each node's
   stdout and stderr go to ``DIR/run_k/<exe>.log``, the bag to ``DIR/run_k/bag``.

Isolation (a run sees only its own nodes, and nothing outlives it):
- every run leases a ROS_DOMAIN_ID of its own (`DomainLease`: an flock'ed file per id under the
  temp dir, ids `DOMAIN_IDS`, apart from the 1..101 that the tests pick), so a rerun or a
  parallel run never sees another run's nodes;
- every node gets the parent-death signal SIGTERM (prctl PR_SET_PDEATHSIG): if the
  orchestrator is killed, even with SIGKILL, its nodes stop (the recorder closes its bag);
- every node's DDS traffic stays on 127.0.0.1 (config/fastdds_loopback.xml, `dds_env`; the
  environment variable TDRSLIP_DDS_PROFILE names another Fast DDS profile, '' for none: the
  middleware's defaults and the caller's ROS_AUTOMATIC_DISCOVERY_RANGE).
`check_params_files` type-checks the layered params files of every node before anything starts
(tdrslip_ros.io.params_files: a value whose type differs from an earlier file's is an error naming
the file and key; rcl would silently keep the earlier one).

Extra node-scoped parameters (``with_params(config, ['planner:atlas:=results/atlas.json'])``,
the CLI's ``-p``) are appended to that node's command line; ``experiment:duration_s:=2`` (and
the timeouts) change the experiment section. The campaign calls `run_once` per run.

A run is 'ok' when the simulator reached the duration and every node stopped cleanly on
SIGINT. Otherwise it is 'failed' with a one-line reason and a ``failure`` kind: 'sim_fault'
(the simulator ended the run, e.g. 'fell over: ...'), 'node_died' ('planner_node exited with
code 2: <its last log line>'), 'graph_timeout', 'run_timeout', 'stop' (a node needed more
than SIGINT or exited non-zero on it), 'interrupted'. Every process started is gone when
`run_once` returns or raises. Progress goes to the ``progress`` callable (stderr by default).
"""

from __future__ import annotations

import fcntl
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import IO, Any

from tdrslip_ros.graph import (
    CLOCK_SOURCE,
    DIAGNOSTICS_TOPIC,
    NODE_NAMES,
    PACKAGE,
    SIM_STATUS,
    SIM_TIME_NODES,
    SUMMARY_TOPIC,
)
from tdrslip_ros.io.params_files import load_yaml
from tdrslip_ros.orchestration.zygote import Zygote, ZygoteError, ZygoteProcess, die_with

SECTION = 'experiment'
SIM_EXIT_OK, SIM_EXIT_FAULT = 0, 3
#: ROS_DOMAIN_IDs leased to runs: the tests' conftest picks 1..101; 232 is the largest id whose
#: Fast DDS ports fit below 65536.
DOMAIN_IDS = range(102, 233)
DDS_PROFILE = 'fastdds_loopback.xml'  # in the config dir
#: s the recorder gets to take the last nodes' latched messages (transient local: delivered on
#: matching, within milliseconds) when the simulator ended before those nodes were discovered.
LATCHED_SETTLE_S = 0.5
#: s each stop signal gets once the user interrupts again while a run is being stopped: the
#: recorder closes its bag well within it (it needs < 1 s unless its subscriptions hold a backlog).
HURRY_S = 2.0
#: The planners' shared atlas index (a directory; tdrslip_ros.nodes.planner reads it).
INDEX_CACHE_ENV = 'TDRSLIP_PLANNER_INDEX_CACHE'

Progress = Callable[[str], None]


class ExperimentConfigError(ValueError):
    """A bad experiment file or request: one line naming the file and the key."""


@dataclass(frozen=True)
class ExperimentConfig:
    """The ``experiment:`` section of an experiment file, plus what the orchestrator needs from
    the node sections (recorded topics)."""

    path: Path
    name: str
    duration_s: float
    runs: int
    seeds: tuple[int, ...]
    nodes: tuple[str, ...]
    graph_timeout_s: float = 120.0
    run_timeout_s: float = 900.0
    stop_timeout_s: float = 20.0
    recorded_topics: tuple[str, ...] = ()
    #: extra (node name, parameter, value) assignments, passed as -p node:parameter:=value
    params: tuple[tuple[str, str, str], ...] = ()


@dataclass
class RunResult:
    """What happened in one run; `to_json` is the content of run.json."""

    experiment: str
    config: str
    run: int
    seed: int
    run_dir: str
    status: str = 'failed'
    reason: str = ''
    failure: str | None = None
    failed_node: str | None = None
    end_reason: str | None = None
    sim_time_s: float | None = None
    wall_time_s: float = 0.0
    exit_codes: dict[str, int | None] = field(default_factory=dict)
    stopped_by: dict[str, str] = field(default_factory=dict)
    pids: dict[str, int] = field(default_factory=dict)
    plan: dict[str, str] = field(default_factory=dict)
    bag: str | None = None
    duration_s: float = 0.0
    started_at: str = ''
    ros_domain_id: int | None = None

    @property
    def ok(self) -> bool:
        return self.status == 'ok'

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


# ---------------------------------------------------------------------- configuration


def _fail(path: Path, key: str, text: str) -> ExperimentConfigError:
    return ExperimentConfigError(f'{path}: {key}: {text}')


def _section(doc: dict[str, Any], node: str) -> dict[str, Any]:
    sec = doc.get(node)
    if not isinstance(sec, dict):
        return {}
    params = sec.get('ros__parameters')
    return params if isinstance(params, dict) else {}


def _number(path: Path, params: dict[str, Any], key: str, default: float | None, low: float) -> float:
    value = params.get(key, default)
    if value is None:
        raise _fail(path, f'{SECTION}.{key}', 'missing')
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value <= low:
        raise _fail(path, f'{SECTION}.{key}', f'must be a number > {low:g}, got {value!r}')
    return float(value)


def load_experiment(path: str | Path) -> ExperimentConfig:
    """Read and check an experiment file; raises ExperimentConfigError naming the key."""
    path = Path(path)
    doc = load_yaml(path, ExperimentConfigError)
    if not isinstance(doc, dict) or SECTION not in doc:
        raise _fail(path, SECTION, f"missing: expected a '{SECTION}:' section with ros__parameters")
    params = _section(doc, SECTION)
    duration = _number(path, params, 'duration_s', None, 0.0)
    runs = params.get('runs')
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise _fail(path, f'{SECTION}.runs', f'must be an integer >= 1, got {runs!r}')
    seeds = params.get('seeds')
    if not isinstance(seeds, list) or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0
                                              for s in seeds):
        raise _fail(path, f'{SECTION}.seeds', f'must be a list of integers >= 0, got {seeds!r}')
    if len(seeds) < runs:
        raise _fail(path, f'{SECTION}.seeds', f'{len(seeds)} seeds for {runs} runs')
    nodes = params.get('nodes')
    if not isinstance(nodes, list) or not nodes or not all(isinstance(n, str) for n in nodes):
        raise _fail(path, f'{SECTION}.nodes', f'must be a list of executables, got {nodes!r}')
    for exe in nodes:
        if exe not in NODE_NAMES:
            known = ', '.join(NODE_NAMES)
            raise _fail(path, f'{SECTION}.nodes', f'unknown executable {exe!r} (known: {known})')
    if len(set(nodes)) != len(nodes):
        raise _fail(path, f'{SECTION}.nodes', f'duplicates in {nodes!r}')
    if CLOCK_SOURCE not in nodes:
        raise _fail(path, f'{SECTION}.nodes', f'must include {CLOCK_SOURCE} (it owns /clock, ends the run)')
    planner, common = _section(doc, 'planner'), _section(doc, '/**')
    robot = common.get('robot')
    robot_damper = robot.get('damper') if isinstance(robot, dict) else None
    planner_damper = planner.get('damper')
    if isinstance(planner_damper, str) and isinstance(robot_damper, str) and planner_damper != robot_damper:
        raise _fail(path, 'planner.damper',
                    f'{planner_damper!r} differs from /**.robot.damper {robot_damper!r}')
    topics = _section(doc, 'recorder').get('topics') or []
    check_params_files(path, [NODE_NAMES[exe] for exe in nodes])
    return ExperimentConfig(
        path=path.resolve(), name=path.name.removesuffix('.yaml'), duration_s=duration, runs=runs,
        seeds=tuple(seeds), nodes=tuple(nodes),
        graph_timeout_s=_number(path, params, 'graph_timeout_s', 120.0, 0.0),
        run_timeout_s=_number(path, params, 'run_timeout_s', 900.0, 0.0),
        stop_timeout_s=_number(path, params, 'stop_timeout_s', 20.0, 0.0),
        recorded_topics=tuple(str(t) for t in topics),
    )


_EXPERIMENT_OVERRIDABLE = ('duration_s', 'graph_timeout_s', 'run_timeout_s', 'stop_timeout_s')


def with_params(config: ExperimentConfig, assignments: Sequence[str]) -> ExperimentConfig:
    """The config with ROS-style assignments 'node:parameter:=value' added (as with ros2 run's
    -p, scoped to one node; the value is YAML, parsed by the node). 'experiment:duration_s:=2'
    (also graph_timeout_s, run_timeout_s, stop_timeout_s) changes the experiment section."""
    import dataclasses

    params = list(config.params)
    changes: dict[str, Any] = {}
    for text in assignments:
        head, sep, value = text.partition(':=')
        node, colon, key = head.partition(':')
        if not sep or not colon or not node or not key:
            msg = f'parameter assignment {text!r}: expected NODE:PARAMETER:=VALUE, e.g. planner:speed:=2.0'
            raise ExperimentConfigError(msg)
        if node == SECTION:
            if key not in _EXPERIMENT_OVERRIDABLE:
                msg = (f'parameter assignment {text!r}: experiment:{key} cannot be overridden '
                       f'(only {", ".join(_EXPERIMENT_OVERRIDABLE)}; runs: --runs)')
                raise ExperimentConfigError(msg)
            try:
                number = float(value)
            except ValueError:
                number = math.nan
            if not math.isfinite(number) or number <= 0:
                msg = f'parameter assignment {text!r}: {key} must be a number > 0'
                raise ExperimentConfigError(msg)
            changes[key] = number
            continue
        if node not in NODE_NAMES.values():
            known = ', '.join(NODE_NAMES.values())
            msg = f'parameter assignment {text!r}: unknown node {node!r} (nodes: {known})'
            raise ExperimentConfigError(msg)
        params.append((node, key, value))
    return dataclasses.replace(config, params=tuple(params), **changes)


def base_params_files() -> tuple[Path, Path]:
    """config/robot.yaml and config/sim.yaml (source tree, else the installed share dir)."""
    from tdrslip_ros.io.share import config_dir

    directory = config_dir()
    return directory / 'robot.yaml', directory / 'sim.yaml'


def check_params_files(path: Path, node_names: Sequence[str],
                       params_files: Sequence[Path] | None = None) -> None:
    """Layer robot.yaml, sim.yaml and the experiment file for each node as rcl will; a missing or
    malformed file or a value whose type differs from an earlier file's: ExperimentConfigError."""
    from tdrslip_ros.io.params_files import ParamsFileError, check_files

    files = [*(params_files if params_files is not None else base_params_files()), path]
    for name in node_names:
        try:
            check_files(files, name)
        except ParamsFileError as exc:
            raise ExperimentConfigError(str(exc)) from None


def dds_env(env: dict[str, str], domain_id: int) -> dict[str, str]:
    """`env` with the run's domain id and the loopback-only Fast DDS profile (see the docstring)."""
    from tdrslip_ros.io.share import config_dir

    profile = os.environ.get('TDRSLIP_DDS_PROFILE', str(config_dir() / DDS_PROFILE))
    if not profile:
        return {**env, 'ROS_DOMAIN_ID': str(domain_id)}
    return {**env, 'ROS_DOMAIN_ID': str(domain_id), 'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT',
            'FASTRTPS_DEFAULT_PROFILES_FILE': profile, 'FASTDDS_DEFAULT_PROFILES_FILE': profile}


def confine_this_process() -> None:
    """The loopback-only Fast DDS profile for the orchestrator's own observer node as well (call
    before the process creates any DDS participant: Fast DDS reads the profile once)."""
    env = dds_env({}, 0)
    del env['ROS_DOMAIN_ID']  # the observer gets the run's id explicitly
    os.environ.update(env)


class DomainLease:
    """A ROS_DOMAIN_ID that no other run on this machine holds: an exclusive flock on
    <tmp>/tdrslip_ros_domains/<id>.lock, held until `release` (or the process's end, even by SIGKILL)."""

    def __init__(self, ids: Sequence[int] = DOMAIN_IDS, directory: Path | None = None) -> None:
        folder = Path(directory or tempfile.gettempdir()) / 'tdrslip_ros_domains'
        folder.mkdir(parents=True, exist_ok=True)
        ids = list(ids)
        start = (os.getpid() * 7919 + time.monotonic_ns()) % len(ids)  # spread parallel starts
        for k in range(len(ids)):
            domain = ids[(start + k) % len(ids)]
            fd = os.open(folder / f'{domain}.lock', os.O_RDWR | os.O_CREAT, 0o666)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                continue
            self.domain_id, self._fd = domain, fd
            return
        msg = f'no free ROS domain id in {ids[0]}..{ids[-1]} (each held by a run: {folder})'
        raise ExperimentConfigError(msg)

    def release(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


def resolve_executable(exe: str) -> Path:
    """The file `ros2 run tdrslip_hexapod <exe>` runs: <prefix>/lib/<pkg>/<exe> of the first ament
    prefix that has the package, else the console script next to this interpreter (venv installs)."""
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if not prefix:
            continue
        marker = Path(prefix, 'share', 'ament_index', 'resource_index', 'packages', PACKAGE)
        candidate = Path(prefix, 'lib', PACKAGE, exe)
        if marker.is_file() and os.access(candidate, os.X_OK):
            return candidate
    for directory in (Path(sys.prefix) / 'bin', Path(sys.executable).parent):
        candidate = directory / exe
        if os.access(candidate, os.X_OK):
            return candidate
    msg = (f'executable {exe!r} not found (no lib/{PACKAGE}/{exe} under AMENT_PREFIX_PATH, '
           f'none in {sys.prefix}/bin)')
    raise ExperimentConfigError(msg)


def node_command(config: ExperimentConfig, exe: str, *, seed: int, bag: Path,
                 params_files: Sequence[Path] | None = None) -> list[str]:
    """The command line of one node for one run."""
    node = NODE_NAMES[exe]
    files = [*(params_files if params_files is not None else base_params_files()), config.path]
    cmd = [str(resolve_executable(exe)), '--ros-args']
    for f in files:
        cmd += ['--params-file', str(f)]
    overrides: dict[str, str] = {}
    if exe == CLOCK_SOURCE:
        overrides = {'use_sim_time': 'false', 'seed': str(seed), 'duration_s': repr(config.duration_s)}
        if 'recorder_node' in config.nodes:
            overrides['wait_for_subscriber'] = NODE_NAMES['recorder_node']
    else:
        overrides = {'use_sim_time': 'true' if exe in SIM_TIME_NODES else 'false'}
    if exe == 'recorder_node':
        overrides['output'] = str(bag)
    for key, value in overrides.items():
        cmd += ['-p', f'{node}:{key}:={value}']
    for name, key, value in config.params:
        if name == node:
            cmd += ['-p', f'{name}:{key}:={value}']
    return cmd


# ---------------------------------------------------------------------- processes


def _last_line(log: Path) -> str:
    try:
        with log.open('rb') as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 8192))
            lines = [ln.strip() for ln in f.read().decode('utf-8', 'replace').splitlines()]
    except OSError:
        return ''
    lines = [ln for ln in lines if ln]
    return lines[-1] if lines else '(no output)'


@dataclass
class _Proc:
    exe: str
    popen: subprocess.Popen[bytes] | ZygoteProcess
    log: Path
    stream: IO[bytes]

    def death(self) -> str:
        code = self.popen.returncode
        how = f'was killed by signal {-code}' if code < 0 else f'exited with code {code}'
        return f'{self.exe} {how}: {_last_line(self.log)}'




def _start(exe: str, cmd: list[str], run_dir: Path, env: dict[str, str] | None = None,
           zygote: Zygote | None = None) -> _Proc:
    log = run_dir / f'{exe}.log'
    stream = log.open('wb')
    stream.write(('$ ' + ' '.join(cmd) + '\n').encode())
    stream.flush()
    if zygote is not None:  # forked from the warm zygote: the same node, without its start-up
        try:
            return _Proc(exe, zygote.spawn(exe, cmd, log, dict(env if env is not None else os.environ)),
                         log, stream)
        except ZygoteError as exc:
            stream.close()
            raise _RunFailed('start', str(exc), exe) from None
    # Own session: a Ctrl-C in the terminal reaches only the orchestrator, which stops the
    # nodes itself (in finally), so the recorder is never interrupted before the simulator ends.
    # The parent-death signal covers an orchestrator that cannot: killed, or crashed. It fires
    # when the forking *thread* ends, so run_once must run in a thread that outlives the run.
    popen = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=stream, stderr=subprocess.STDOUT,
                             start_new_session=True, env=env, preexec_fn=die_with(os.getpid()))
    return _Proc(exe, popen, log, stream)


def stop_processes(procs: Sequence[_Proc], timeout_s: float,
                   hurry: Callable[[], bool] | None = None) -> dict[str, str]:
    """SIGINT every live process, then SIGTERM, then SIGKILL, timeout_s apart; waits for all.
    Once `hurry()` is true (the user asked again) each signal gets at most HURRY_S.
    Returns how each one ended: 'exited' (before we asked), 'SIGINT', 'SIGTERM' or 'SIGKILL'."""
    how = {p.exe: 'exited' for p in procs if p.popen.poll() is not None}
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        live = [p for p in procs if p.popen.poll() is None]
        if not live:
            break
        for p in live:
            try:
                p.popen.send_signal(sig)
            except ProcessLookupError:
                pass
            how[p.exe] = sig.name
        deadline = time.monotonic() + (timeout_s if sig != signal.SIGKILL else 30.0)
        for p in live:
            while p.popen.poll() is None:
                if hurry is not None and hurry():
                    deadline = min(deadline, time.monotonic() + HURRY_S)
                left = deadline - time.monotonic()
                if left <= 0.0:
                    break
                try:
                    p.popen.wait(timeout=min(left, 0.1))
                except subprocess.TimeoutExpired:
                    pass
    for p in procs:
        p.stream.close()
    return how


# ---------------------------------------------------------------------- the observer


class _Observer:
    """An rclpy node in its own context: sees the graph, the simulator's final status and the plan."""

    def __init__(self, domain_id: int, stop: threading.Event | None = None) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions

        from tdrslip_ros.graph import DIAGNOSTICS_QOS, LATCHED_QOS  # rclpy's: only with an observer

        self._rclpy = rclpy
        self._stop = stop
        self.context = Context()
        # No rclpy signal handlers: Ctrl-C raises KeyboardInterrupt here and the run cleans up.
        rclpy.init(args=['tdrslip_experiment'], context=self.context, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node('tdrslip_experiment', context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.final: dict[str, str] = {}
        self.plan: dict[str, str] = {}
        self.node.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, self._on_diagnostics,
                                      DIAGNOSTICS_QOS)
        self.node.create_subscription(DiagnosticStatus, SUMMARY_TOPIC, self._on_plan, LATCHED_QOS)

    def _on_diagnostics(self, msg: Any) -> None:
        for status in msg.status:
            values = {kv.key: kv.value for kv in status.values}
            if status.name == SIM_STATUS and 'end_reason' in values:
                self.final = values

    def _on_plan(self, msg: Any) -> None:
        self.plan = {kv.key: kv.value for kv in msg.values}

    def spin(self, seconds: float) -> None:
        """Take what arrived within `seconds`; KeyboardInterrupt once the run's stop event is set
        (a run in a campaign's worker thread, which Ctrl-C does not reach)."""
        if self._stop is not None and self._stop.is_set():
            raise KeyboardInterrupt
        self.executor.spin_once(timeout_sec=seconds)

    def missing(self, node_names: Sequence[str], recorded_topics: Sequence[str]) -> list[str]:
        """What the graph still lacks: node names, or 'recorder on <topic>' subscriptions."""
        present = set(self.node.get_node_names())
        out = [n for n in node_names if n not in present]
        if not out and 'recorder' in node_names:
            for topic in recorded_topics:
                if self.node.count_publishers(topic) == 0:
                    continue
                subs = self.node.get_subscriptions_info_by_topic(topic)
                if not any(s.node_name == 'recorder' for s in subs):
                    out.append(f'recorder on {topic}')
        return out

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self._rclpy.try_shutdown(context=self.context)


# ---------------------------------------------------------------------- one run


def _stderr_progress(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


class _RunFailed(Exception):
    def __init__(self, failure: str, reason: str, node: str | None = None) -> None:
        super().__init__(reason)
        self.failure, self.reason, self.node = failure, reason, node


def run_once(config: ExperimentConfig, run: int, out_dir: str | Path, *, seed: int | None = None,
             progress: Progress = _stderr_progress, zygote: Zygote | None = None,
             index_cache: Path | None = None, stop: threading.Event | None = None) -> RunResult:
    """Run number `run` (1-based) of the experiment into out_dir/run_<run>; writes run.json.
    The seed defaults to config.seeds[run - 1]. Raises ExperimentConfigError if the run
    directory already exists or an executable is missing; every other problem is a failed run.
    zygote: fork the nodes from it instead of starting their executables (the same graph without
    the imports; tdrslip_ros.orchestration.zygote); index_cache: a private directory where the
    planners of successive runs share their atlas index (the same index without re-making it);
    stop: set by another thread, the run stops as on Ctrl-C (recorded 'interrupted', then
    KeyboardInterrupt). Call `confine_this_process` first, as the CLIs do: without it the
    observer uses Fast DDS's defaults and sees the nodes and their last messages seconds later."""
    if seed is None:
        if not 1 <= run <= len(config.seeds):
            msg = f'{config.path}: {SECTION}.seeds: no seed for run {run} ({len(config.seeds)} seeds)'
            raise ExperimentConfigError(msg)
        seed = config.seeds[run - 1]
    run_dir = Path(out_dir) / f'run_{run}'
    if run_dir.exists():
        msg = f'{run_dir} exists (choose another --out or remove it)'
        raise ExperimentConfigError(msg)
    bag = run_dir / 'bag'
    commands = {exe: node_command(config, exe, seed=seed, bag=bag.resolve()) for exe in config.nodes}
    run_dir.mkdir(parents=True)
    result = RunResult(experiment=config.name, config=str(config.path), run=run, seed=seed,
                       run_dir=str(run_dir), duration_s=config.duration_s,
                       bag=str(bag) if 'recorder_node' in config.nodes else None,
                       started_at=time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime()))
    tag = f'{config.name} run {run} (seed {seed})'
    wall0 = time.monotonic()
    procs: list[_Proc] = []
    observer: _Observer | None = None
    interrupted = False
    lease = DomainLease()
    env = dds_env(dict(os.environ), lease.domain_id)
    if index_cache is not None:
        env[INDEX_CACHE_ENV] = str(index_cache)
    result.ros_domain_id = lease.domain_id
    signals = _RunSignals()
    with signals:
        try:
            observer = _Observer(lease.domain_id, stop)
            say: Progress = lambda m: progress(f'{tag}: {m}')  # noqa: E731
            _start_graph(config, commands, run_dir, env, observer, procs, say, wall0, zygote)
            result.pids = {p.exe: p.popen.pid for p in procs}
            progress(f'{tag}: all {len(procs)} nodes up after {time.monotonic() - wall0:.1f} s; running '
                     f'{config.duration_s:g} s of sim time')
            sim = next(p for p in procs if p.exe == CLOCK_SOURCE)
            code = _wait_for_sim(config, sim, procs, observer, say, wall0)
            _end_of_run(result, sim, code, procs, observer)
        except _RunFailed as exc:
            result.status, result.reason = 'failed', exc.reason
            result.failure, result.failed_node = exc.failure, exc.node
        except KeyboardInterrupt:
            interrupted = True
            result.status, result.reason, result.failure = 'failed', 'interrupted', 'interrupted'
        finally:
            signals.stopping = True  # from here a signal is noted, so run.json is always written
            stop_timeout = config.stop_timeout_s if not interrupted else min(config.stop_timeout_s, 5.0)
            _stop_and_record(result, procs, observer, stop_timeout, hurry=signals.asked_again)
            lease.release()
            result.wall_time_s = round(time.monotonic() - wall0, 3)
            if result.ok:
                _check_stopped(result, procs)
            (run_dir / 'run.json').write_text(json.dumps(result.to_json(), indent=2) + '\n')
    interrupted = interrupted or signals.count > 0
    if interrupted:
        raise KeyboardInterrupt
    detail = result.reason if result.ok else f'{result.failure}: {result.reason}'
    progress(f'{tag}: {result.status} ({detail}) in {result.wall_time_s:.1f} s wall')
    return result


class _RunSignals:
    """SIGINT and SIGTERM while a run is made in the main thread (other threads get no signals):
    the first one raises KeyboardInterrupt (the run stops), later ones, and any once the run is
    being stopped, are only counted, so the stop is never cut short before run.json is written;
    `asked_again` then hurries the stop. The previous handlers come back on exit."""

    def __init__(self) -> None:
        self.count = 0
        self.raised = False
        self.stopping = False
        self._previous: dict[int, Any] = {}

    def _on_signal(self, signum: int, frame: Any) -> None:
        self.count += 1
        if not self.raised and not self.stopping:
            self.raised = True
            raise KeyboardInterrupt

    def asked_again(self) -> bool:
        """A signal beyond the one that stopped the run."""
        return self.count > int(self.raised)

    def __enter__(self) -> _RunSignals:
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._on_signal)
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


def _start_graph(config: ExperimentConfig, commands: dict[str, list[str]], run_dir: Path,
                 env: dict[str, str], observer: _Observer, procs: list[_Proc], progress: Progress,
                 wall0: float, zygote: Zygote | None = None) -> None:
    """Start the nodes (into `procs`) at once and wait until they are on the graph (the
    simulator waits for the recorder itself: `node_command`)."""
    progress(f'starting {", ".join(config.nodes)}')
    for exe in config.nodes:
        procs.append(_start(exe, commands[exe], run_dir, env, zygote))
    _wait_for_graph(observer, procs, [NODE_NAMES[e] for e in config.nodes], config, wall0,
                    sim_may_end=True)


def _wait_for_sim(config: ExperimentConfig, sim: _Proc, procs: Sequence[_Proc], observer: _Observer,
                  progress: Progress, wall0: float) -> int:
    """Spin the observer until the simulator exits (the others must stay up); its exit code."""
    deadline = time.monotonic() + config.run_timeout_s
    plan_reported = False
    while sim.popen.poll() is None:
        _check_alive(procs, exclude=CLOCK_SOURCE)
        if time.monotonic() > deadline:
            raise _RunFailed('run_timeout', f'the simulator did not finish within run_timeout_s = '
                             f'{config.run_timeout_s:g} s of wall time')
        observer.spin(0.1)
        if observer.plan and not plan_reported:
            plan_reported = True
            p = observer.plan
            progress(f'plan {p.get("plan_id", "?")} after {time.monotonic() - wall0:.1f} s: '
                     f'{p.get("average_speed_mps", "?")} m/s average, {p.get("stability", "?")}')
    return int(sim.popen.returncode)


def _end_of_run(result: RunResult, sim: _Proc, code: int, procs: Sequence[_Proc],
                observer: _Observer) -> None:
    """The run's status from the simulator's exit code and final /diagnostics status."""
    if code not in (SIM_EXIT_OK, SIM_EXIT_FAULT):
        raise _RunFailed('node_died', sim.death(), sim.exe)
    end = time.monotonic() + 2.0  # the final status is latched; normally here already
    while not observer.final and time.monotonic() < end:
        observer.spin(0.05)
    _check_alive(procs, exclude=CLOCK_SOURCE)
    result.end_reason = observer.final.get('end_reason') or _end_from_log(sim.log)[0]
    if code == SIM_EXIT_FAULT:
        reason = result.end_reason or f'{sim.exe} exited with code 3 (fault)'
        raise _RunFailed('sim_fault', reason, sim.exe)
    result.status, result.reason = 'ok', result.end_reason or 'duration reached'


def _stop_and_record(result: RunResult, procs: Sequence[_Proc], observer: _Observer | None,
                     stop_timeout: float, hurry: Callable[[], bool] | None = None) -> None:
    """Stop every node; record how each stopped, the sim time reached and the plan."""
    result.stopped_by = stop_processes(procs, stop_timeout, hurry=hurry)
    result.exit_codes = {p.exe: p.popen.returncode for p in procs}
    result.pids = {p.exe: p.popen.pid for p in procs}
    if observer is None:
        return
    if observer.final:
        try:
            result.sim_time_s = float(observer.final.get('sim_time_s', 'nan'))
        except ValueError:
            pass
    else:
        clock = next((p for p in procs if p.exe == CLOCK_SOURCE), None)
        if clock is not None and clock.popen.poll() is not None:
            result.sim_time_s = _end_from_log(clock.log)[1]
    result.plan = dict(observer.plan)
    observer.close()


def _check_alive(procs: Sequence[_Proc], exclude: str = '') -> None:
    for p in procs:
        if p.exe != exclude and p.popen.poll() is not None:
            raise _RunFailed('node_died', p.death(), p.exe)


def _wait_for_graph(observer: _Observer, procs: Sequence[_Proc], names: Sequence[str],
                    config: ExperimentConfig, t0: float, sim_may_end: bool = False) -> None:
    """Until every node of `names` is on the graph and the recorder subscribed to what is published.
    sim_may_end: a simulator that already ended its run (exit 0 or 3; a run of 1.5 s on a fast
    path can end before the observer has discovered every node) is not a death: the
    wait goes on for the others, then gives the recorder LATCHED_SETTLE_S to take their latched
    messages before anything is stopped."""
    deadline = t0 + config.graph_timeout_s
    sim_name = NODE_NAMES[CLOCK_SOURCE]
    while True:
        sim = next((p for p in procs if p.exe == CLOCK_SOURCE), None) if sim_may_end else None
        sim_done = sim is not None and sim.popen.poll() is not None
        if sim is not None and sim_done and sim.popen.returncode not in (SIM_EXIT_OK, SIM_EXIT_FAULT):
            raise _RunFailed('node_died', sim.death(), sim.exe)
        _check_alive(procs, exclude=CLOCK_SOURCE if sim_done else '')
        missing = observer.missing([n for n in names if not (sim_done and n == sim_name)],
                                   config.recorded_topics)
        if not missing:
            if sim_done:
                end = time.monotonic() + LATCHED_SETTLE_S
                while time.monotonic() < end:
                    observer.spin(0.05)
            return
        if time.monotonic() > deadline:
            raise _RunFailed('graph_timeout', f'not on the graph after graph_timeout_s = '
                             f'{config.graph_timeout_s:g} s: {", ".join(missing)}')
        observer.spin(0.1)


def _check_stopped(result: RunResult, procs: Sequence[_Proc]) -> None:
    """An ok run needs every node but the simulator to have exited 0 on SIGINT."""
    for p in procs:
        if p.exe == CLOCK_SOURCE:
            continue
        how, code = result.stopped_by.get(p.exe), p.popen.returncode
        if how != 'SIGINT' or code != 0:
            result.status, result.failure, result.failed_node = 'failed', 'stop', p.exe
            result.reason = (f'{p.exe} did not stop on SIGINT (needed {how})' if how != 'SIGINT'
                             else f'{p.exe} exited with code {code} on SIGINT: {_last_line(p.log)}')
            return


def _end_from_log(log: Path) -> tuple[str | None, float | None]:
    """Fallback when the final /diagnostics status was missed: the simulator logs
    'run ended at t = <sim time> s: <reason> (real-time factor ...)'. (reason, sim time) or Nones."""
    try:
        text = log.read_text(errors='replace')
    except OSError:
        return None, None
    for line in reversed(text.splitlines()):
        if 'run ended at t = ' in line and ': ' in line.split('run ended at t = ', 1)[1]:
            when, tail = line.split('run ended at t = ', 1)[1].split(': ', 1)
            try:
                sim_time: float | None = float(when.removesuffix(' s'))
            except ValueError:
                sim_time = None
            return tail.rsplit(' (real-time factor', 1)[0], sim_time
    return None, None


# ---------------------------------------------------------------------- a whole experiment


def run_experiment(config: ExperimentConfig, out_dir: str | Path, *, runs: int | None = None,
                   progress: Progress = _stderr_progress) -> list[RunResult]:
    """Runs 1..runs (default config.runs) one after another. Stops after a run that failed for
    another reason than a simulator fault (a node died, a timeout, a bad stop): the next run
    would most likely fail the same way. The results so far are returned either way."""
    n = config.runs if runs is None else runs
    if n < 1:
        msg = f'--runs must be >= 1, got {n}'
        raise ExperimentConfigError(msg)
    if n > len(config.seeds):
        msg = f'{config.path}: {SECTION}.seeds: {len(config.seeds)} seeds for {n} runs'
        raise ExperimentConfigError(msg)
    results: list[RunResult] = []
    for k in range(1, n + 1):
        progress(f'{config.name}: run {k}/{n}')
        result = run_once(config, k, out_dir, progress=progress)
        results.append(result)
        if not result.ok and result.failure != 'sim_fault':
            break
    return results
