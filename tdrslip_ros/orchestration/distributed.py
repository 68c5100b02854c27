"""A campaign's runs on a Dask cluster: ``tdrslip campaign run --scheduler tcp://host:8786``.

The campaign (tdrslip_ros.orchestration.campaign.run_campaign) decides which runs to make, as it
does locally (finished runs are skipped); this module makes them on the cluster's workers and
brings each run folder back. No filesystem is shared between the client and the workers:

- the client sends each run's experiment file (its bytes) and the -p assignments; the atlas file's
  bytes go to the workers once (`Client.scatter(..., broadcast=True)`: one copy per worker, a
  worker that joins later fetches it from a peer) and each worker writes it once into its own
  folder (`_worker_atlas`, keyed by its sha256);
- on the worker, `execute_run` checks that the worker's package is the client's (version and the
  config files every run reads: robot.yaml, sim.yaml, anchor.yaml), rebuilds the experiment from
  those bytes exactly as the campaign does (`load_experiment`, then `with_params` with the
  planner's atlas first) and calls `experiment.run_once` in a temporary folder of its own: the run
  leases its own ROS_DOMAIN_ID on that machine and its DDS stays on 127.0.0.1 (`confine_this_process`,
  `dds_env`), as every local run does;
- the whole run folder (bag, run.json, node logs) comes back as the task's result, a tar archive's
  bytes, and is unpacked into OUT/<experiment>/run_k on the client; the worker's folder is removed.

A run that fails as a run (the robot fell, a node died) is a result, recorded like a local one.
A worker that dies during a run: the scheduler gives its runs to another worker (Dask's
``distributed.scheduler.allowed-failures`` deaths per run, 3 by default); a task that raises
(e.g. a worker whose package differs) is retried `RETRIES` times, anywhere. A run that still has
no result is reported as failed with failure 'worker' and no folder, so the next campaign makes
it again.

Ctrl-C on the client cancels every run not yet finished: runs not started never start; a run
already running on a worker (Dask cannot interrupt a running task) ends there as a normal run,
its result is dropped and its worker folder removed.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import io
import logging
import os
import shutil
import socket
import tarfile
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tdrslip_ros.orchestration.experiment import ExperimentConfigError, RunResult

#: Seconds to wait for the scheduler: a reachable scheduler answers in well under a second, but a
#: loaded one, or one across a network, can take a few.
CONNECT_TIMEOUT_S = 10.0
#: A task that raises is resubmitted this many times (anywhere on the cluster).
RETRIES = 2
#: The config files a run reads from the package, besides the experiment file that is sent.
PACKAGE_FILES = ('robot.yaml', 'sim.yaml', 'anchor.yaml')
ATLAS_FOLDER = 'tdrslip_campaign_atlas'

Progress = Callable[[str], None]


@dataclass(frozen=True)
class RunRequest:
    """What a worker needs to make one run: sent with the task, so no shared files."""

    experiment: str  # the file's name without .yaml: the experiment's name
    experiment_yaml: bytes
    run: int
    params: tuple[str, ...]  # the campaign's -p assignments, after the planner's atlas
    atlas_sha256: str | None  # the planner's atlas (scattered separately), None without a planner
    package: tuple[tuple[str, str], ...]  # the client's `package_fingerprint`


@dataclass
class RemoteRun:
    """One run the campaign gives to the cluster, and where its folder goes on the client."""

    request: RunRequest
    run_dir: Path
    config_path: Path  # the experiment file on the client (for run.json)
    tag: Any = None  # the campaign's own bookkeeping, returned untouched


@dataclass
class RemoteOutcome:
    job: RemoteRun
    result: RunResult | None  # None: no result (the error says why)
    worker: dict[str, Any]
    error: str = ''


def package_fingerprint() -> tuple[tuple[str, str], ...]:
    """This install's version and the sha256 of the config files a run reads."""
    from tdrslip_core import __version__
    from tdrslip_ros.io.share import config_dir

    out = [('version', __version__)]
    for name in PACKAGE_FILES:
        path = config_dir() / name
        out.append((name, hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else 'missing'))
    return tuple(out)


# ---------------------------------------------------------------------- on the worker


def _worker_folder() -> Path:
    """The Dask worker's own folder (removed with the worker), else the temp dir."""
    worker = _this_worker()
    return Path(worker.local_directory) if worker is not None else Path(tempfile.gettempdir())


def _this_worker() -> Any:
    try:
        from distributed import get_worker

        return get_worker()
    except (ImportError, ValueError):  # ValueError: not in a worker
        return None


def _worker_atlas(data: bytes, sha: str) -> Path:
    """The atlas written once per worker, named by its content (an atomic rename: two runs on one
    worker may race to write it)."""
    if hashlib.sha256(data).hexdigest() != sha:
        msg = f'atlas bytes arrived with sha256 {hashlib.sha256(data).hexdigest()[:16]}, expected {sha[:16]}'
        raise ExperimentConfigError(msg)
    folder = _worker_folder() / ATLAS_FOLDER
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f'{sha[:16]}.json'
    if not path.is_file():
        tmp = folder / f'.{sha[:16]}.{os.getpid()}.{time.monotonic_ns()}'
        tmp.write_bytes(data)
        os.replace(tmp, path)
    return path


def _tar(folder: Path) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode='w') as tar:  # the MCAP chunks are compressed already
        for path in sorted(folder.rglob('*')):
            tar.add(path, arcname=str(path.relative_to(folder)), recursive=False)
    return buf.getvalue()


def execute_run(request: RunRequest, atlas: bytes | None) -> dict[str, Any]:
    """On a worker: make one run (module docstring); its run.json content, its folder as tar bytes,
    its progress lines and where it ran. Raises ExperimentConfigError if this worker cannot make it."""
    from tdrslip_ros.orchestration.experiment import (
        confine_this_process,
        load_experiment,
        run_once,
        with_params,
    )

    mine = dict(package_fingerprint())
    theirs = dict(request.package)
    differ = [k for k in theirs if mine.get(k) != theirs[k]]
    host = socket.gethostname()
    if differ:
        what = ', '.join(f'version {mine.get(k)} (client {theirs[k]})' if k == 'version' else f'config/{k}'
                         for k in differ)
        msg = f'worker on {host}: its tdrslip_hexapod differs from the client\'s: {what}; install the same'
        raise ExperimentConfigError(msg)
    if os.environ.get('TDRSLIP_DDS_PROFILE') == '':  # no loopback profile: at least localhost discovery
        os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    confine_this_process()
    work = Path(tempfile.mkdtemp(prefix='tdrslip_run_', dir=_worker_folder()))
    try:
        extra: list[str] = []
        if request.atlas_sha256 is not None:
            if atlas is None:
                msg = 'the run needs the atlas but none was sent'
                raise ExperimentConfigError(msg)
            extra.append(f'planner:atlas:={_worker_atlas(atlas, request.atlas_sha256)}')
        config_file = work / f'{request.experiment}.yaml'
        config_file.write_bytes(request.experiment_yaml)
        config = with_params(load_experiment(config_file), [*extra, *request.params])
        lines: list[str] = []
        t0 = time.monotonic()
        result = run_once(config, request.run, work / 'out',
                          progress=lambda m: lines.append(f'{time.strftime("%H:%M:%S")} {m}'))
        run_dir = work / 'out' / f'run_{request.run}'
        return {'result': result.to_json(), 'files': _tar(run_dir), 'log': lines,
                'worker': {'host': host, 'pid': os.getpid(), 'run_dir': str(run_dir),
                           'address': getattr(_this_worker(), 'address', None),
                           'task_wall_time_s': round(time.monotonic() - t0, 3)}}
    finally:
        shutil.rmtree(work, ignore_errors=True)


# ---------------------------------------------------------------------- on the client


@functools.lru_cache(maxsize=8)
def _sha256(path: Path, mtime_ns: int, size: int) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def job(config_path: Path, run: int, run_dir: Path, params: Sequence[str], atlas: Path | None,
        tag: Any = None) -> RemoteRun:
    """Run `run` of the experiment file config_path (as loaded, before the campaign's -p), into
    run_dir on the client; atlas: the planner's (None if the experiment has no planner)."""
    sha = None
    if atlas is not None:
        st = atlas.stat()
        sha = _sha256(atlas.resolve(), st.st_mtime_ns, st.st_size)
    request = RunRequest(experiment=config_path.name.removesuffix('.yaml'),
                         experiment_yaml=config_path.read_bytes(), run=run, params=tuple(params),
                         atlas_sha256=sha, package=_package_fingerprint_cached())
    return RemoteRun(request, run_dir, config_path, tag)


@functools.lru_cache(maxsize=1)
def _package_fingerprint_cached() -> tuple[tuple[str, str], ...]:
    return package_fingerprint()


@contextlib.contextmanager
def scheduler_client(address: str) -> Iterator[Any]:
    """`connect`, closed at the end. The client's own log is off meanwhile (retries, tracebacks when
    the scheduler goes away): what matters of it reaches the campaign as an exception or a
    cancelled run, reported in one line."""
    log = logging.getLogger('distributed.client')
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        client = connect(address)
        try:
            yield client
        finally:
            client.close()
    finally:
        log.setLevel(level)


def connect(address: str) -> Any:
    """A distributed.Client of the scheduler at `address`; ExperimentConfigError (one line naming
    --scheduler) if it is no address or cannot be reached within CONNECT_TIMEOUT_S."""
    if '://' not in address:
        msg = f'--scheduler: {address!r} is not an address like tcp://host:8786'
        raise ExperimentConfigError(msg)
    from urllib.parse import urlsplit

    from distributed import Client

    parts = urlsplit(address)
    if parts.scheme == 'tcp' and parts.hostname and parts.port:  # refused: say so now, not after the timeout
        try:
            socket.create_connection((parts.hostname, parts.port), timeout=CONNECT_TIMEOUT_S).close()
        except OSError as exc:
            msg = f'--scheduler {address}: cannot reach the Dask scheduler ({exc.strerror or exc})'
            raise ExperimentConfigError(msg) from None

    quiet = logging.getLogger('distributed')  # its retry messages would bury the one-line error
    level = quiet.level
    quiet.setLevel(logging.CRITICAL)
    try:
        return Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
    except (OSError, ValueError, TypeError) as exc:  # TimeoutError is an OSError
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        msg = f'--scheduler {address}: cannot reach the Dask scheduler ({text})'
        raise ExperimentConfigError(msg) from None
    finally:
        quiet.setLevel(level)


def _unpack(data: bytes, run_dir: Path) -> None:
    """The worker's run folder into run_dir (absent), through a sibling folder and a rename."""
    incoming = run_dir.with_name(f'.{run_dir.name}.incoming')
    if incoming.exists():
        shutil.rmtree(incoming)
    incoming.mkdir(parents=True)
    try:
        with tarfile.open(fileobj=io.BytesIO(data), mode='r') as tar:
            tar.extractall(incoming, filter='data')  # no absolute paths, links or devices
        incoming.rename(run_dir)
    except BaseException:  # Ctrl-C too: a half folder would hold an .mcap the analysis reads
        shutil.rmtree(incoming, ignore_errors=True)
        raise


def _client_result(payload: dict[str, Any], job: RemoteRun) -> RunResult:
    """The worker's RunResult with the client's paths (the worker's are in run.json's 'worker')."""
    known = {f.name for f in dataclasses.fields(RunResult)}
    result = RunResult(**{k: v for k, v in payload['result'].items() if k in known})
    result.run_dir = str(job.run_dir)
    result.config = str(job.config_path)
    if result.bag is not None:
        result.bag = str(job.run_dir / 'bag')
    return result


def workers_line(client: Any) -> str:
    info = client.scheduler_info()
    workers = info.get('workers', {})
    threads = sum(int(w.get('nthreads', 0)) for w in workers.values())
    hosts = sorted({str(w.get('host', '?')) for w in workers.values()})
    if not workers:
        return 'no workers yet: the runs wait until one joins (dask worker ADDRESS)'
    return f'{len(workers)} workers, {threads} threads, on {", ".join(hosts)}'


def run_remote(client: Any, jobs: Sequence[RemoteRun], atlas: Path | None, *,
               detail: Progress) -> Iterator[RemoteOutcome]:
    """Submit every job, yield each outcome as it arrives (its folder already in job.run_dir).
    KeyboardInterrupt cancels the runs not yet finished (module docstring) and is re-raised."""
    from distributed import as_completed
    from distributed.utils import CancelledError  # a BaseException: e.g. the cluster was restarted

    atlas_future = None
    if atlas is not None and any(j.request.atlas_sha256 for j in jobs):
        atlas_future = client.scatter(atlas.read_bytes(), broadcast=True, hash=False)
    token = os.urandom(4).hex()
    futures = {client.submit(execute_run, job.request, atlas_future, pure=False, retries=RETRIES,
                             key=f'tdrslip-run-{job.request.experiment}-{job.request.run}-{token}'): job
               for job in jobs}
    try:
        for fut in as_completed(list(futures), loop=client.loop):
            job = futures.pop(fut)
            try:
                payload = fut.result()
            except (Exception, CancelledError) as exc:  # retries used up: reported, not raised
                text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                yield RemoteOutcome(job, None, {}, f'{type(exc).__name__}: {text}')
                continue
            worker = dict(payload['worker'])
            for line in payload['log']:  # each with the worker's clock time
                detail(f'[{worker["host"]} pid {worker["pid"]}] {line}')
            _unpack(payload['files'], job.run_dir)
            yield RemoteOutcome(job, _client_result(payload, job), worker)
    finally:  # Ctrl-C, or the caller stopped early: nothing left queued on the cluster
        if futures:
            client.cancel(list(futures), force=True)
        if atlas_future is not None:
            atlas_future.release()
