"""The paper's running campaign: every experiment's runs, resumable, then the analysis of the bags.

`run_campaign` runs the requested runs of each experiment file (tdrslip_ros.orchestration.experiment.run_once,
run 1 of every experiment first, then run 2, ...; on the fast path up to ``jobs`` at once after the
first, each its own graph in its own domain) into ``OUT/<experiment>/run_k/``
with one atlas for the planner (`ensure_atlas`: OUT/atlas.json, else a copy of results/atlas.json
if that is the default sweep, else the default sweep computed into OUT/atlas.json).

Resumable: a run whose run.json holds a final status ('ok', or 'failed' for any reason but an
interruption) and was made with the same settings (`fingerprint`: the experiment, robot and sim
files and the -p assignments) is kept and skipped; a run folder without run.json, with an
interrupted run or with other settings is removed and the run started again; ``force`` reruns
every requested run, ``retry_failed`` the failed ones. A failed run (the robot fell, a node
died, a timeout) stays recorded with its reason; if its bag was not closed (no metadata.yaml or
no MCAP footer) it is salvaged (tdrslip_ros.io.bags.salvage: the bag becomes the salvaged copy,
the raw file is kept as ``bag.partial/*.mcap.partial`` so the analysis does not read it twice).
The campaign goes on.

Fast path (default; ``fresh_graph`` for the old one): `WarmStart` forks every run's nodes from one
zygote (tdrslip_ros.orchestration.zygote: the node processes without their interpreter start and
imports) and gives the planners one private directory to share their atlas index (the first run's
planner makes it, the next ones load it). Each run is still its own graph of four fresh node
processes in a domain of its own, so its bag is what a fresh graph records (benchmarks/bag_identity.py:
EQUIVALENT; test/ros/test_campaign_warm.py).

Ctrl-C (KeyboardInterrupt) reaches `run_once`, which stops that run's nodes and records it as
interrupted (runs in worker threads through their stop event); it is re-raised here so the caller
stops with every finished run kept.

With ``scheduler`` (a Dask scheduler's address) the runs to make are made on the cluster's
workers, in parallel, and their folders come back into OUT (tdrslip_ros.orchestration.distributed);
skipping, run.json, salvage and the analysis are the same.

Detailed progress of every run goes to OUT/campaign.log; one line per run to ``progress``.
`analyse` runs the analysis (tdrslip_ros.reporting.experiment_report.write_report, else the ``tdrslip
analyze`` command) over every experiment folder of OUT that holds a bag.
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import json
import shutil
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tdrslip_ros.graph import NODE_NAMES
from tdrslip_ros.orchestration.experiment import (
    ExperimentConfig,
    ExperimentConfigError,
    RunResult,
    base_params_files,
    load_experiment,
    run_once,
    with_params,
)
from tdrslip_ros.orchestration.zygote import Zygote, ZygoteError

#: runs per experiment of the default campaign: 6 experiments x 3 runs took 207 s of wall time on 2
#: shared cores (9-19 s a run, 4.5 s of sim time each), the analysis ~4 s: under ~5 min with margin
#: for a loaded machine (4 runs would be ~4.6 min); --all runs each file's experiment.runs (5).
DEFAULT_RUNS = 3
#: Local runs made at once on the fast path. Each run's graph is CPU-bound only while it simulates;
#: its start (forks, rclpy, discovery) and end (acknowledgements, shutdown) mostly wait, and a
#: second run fills those waits (figures: docs/decisions.md, issue 16, "Two runs at once").
DEFAULT_JOBS = 2
SHARED_ATLAS = Path('results/atlas.json')  # where `make run` / `tdrslip atlas` put the default atlas
ANALYSIS = 'analysis'
NOT_FINAL = ('interrupted',)  # failure kinds that do not count as a finished run

Progress = Callable[[str], None]


def _stderr(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def default_configs() -> list[Path]:
    """The paper's six experiment files, config/experiments/*.yaml (source tree or share dir)."""
    from tdrslip_ros.io.share import config_dir

    files = sorted((config_dir() / 'experiments').glob('*.yaml'))
    if not files:
        msg = f'no experiment files in {config_dir() / "experiments"}'
        raise ExperimentConfigError(msg)
    return files


# ---------------------------------------------------------------------- atlas


def _loadable(path: Path, *, default_only: bool) -> bool:
    from tdrslip_core.maps.atlas import Atlas, AtlasError, AtlasSpec
    from tdrslip_ros.orchestration.sweep import journal_path

    if not path.is_file() or journal_path(path).exists():  # a journal: the sweep is unfinished
        return False
    try:
        atlas = Atlas.load(path)
    except (AtlasError, OSError, ValueError, KeyError, TypeError):
        return False
    return not default_only or atlas.spec == AtlasSpec()


def ensure_atlas(out: Path, atlas: Path | None = None, progress: Progress = _stderr) -> Path:
    """The atlas the planner gets: ``atlas`` if given (must load), else OUT/atlas.json if it loads,
    else a copy of results/atlas.json if that holds the default sweep, else the default sweep
    computed into OUT/atlas.json (resumable through its journal)."""
    from tdrslip_core.maps.atlas import Atlas, AtlasError, AtlasSpec
    from tdrslip_ros.orchestration.sweep import run_sweep

    if atlas is not None:
        try:
            Atlas.load(atlas)
        except (AtlasError, OSError, ValueError) as exc:
            msg = f'--atlas {atlas}: not a usable atlas ({str(exc).splitlines()[0] if str(exc) else exc})'
            raise ExperimentConfigError(msg) from None
        return atlas
    target = out / 'atlas.json'
    if _loadable(target, default_only=False):
        return target
    out.mkdir(parents=True, exist_ok=True)
    if target.resolve() != SHARED_ATLAS.resolve() and _loadable(SHARED_ATLAS, default_only=True):
        shutil.copyfile(SHARED_ATLAS, target)
        progress(f'campaign: atlas: using a copy of {SHARED_ATLAS} -> {target}')
        return target
    progress(f'campaign: atlas: computing the default atlas into {target} (~20-60 s)')
    t0 = time.monotonic()
    run_sweep(AtlasSpec(), target)
    progress(f'campaign: atlas: done in {time.monotonic() - t0:.0f} s')
    return target


# ---------------------------------------------------------------------- runs


class WarmStart:
    """The campaign's fast path (module docstring): one zygote for every run's nodes, restarted if it
    dies, and a private directory for the planners' shared atlas index, removed by `close`."""

    def __init__(self, log: Path, progress: Progress = _stderr) -> None:
        self._log, self._progress = log, progress
        self.index_cache = Path(tempfile.mkdtemp(prefix='tdrslip_planner_index_'))
        self._zygote: Zygote | None = None

    def zygote(self) -> Zygote | None:
        """The live zygote (started or restarted here); None if it cannot start (then runs start
        their executables as with fresh_graph, and the reason is reported)."""
        if self._zygote is not None and self._zygote.alive:
            return self._zygote
        if self._zygote is not None:
            self._progress('campaign: the zygote exited; starting another')
            self._zygote.close()
        try:
            self._zygote = Zygote(log=self._log)
        except (ZygoteError, OSError) as exc:
            self._progress(f'campaign: no zygote ({exc}): this run starts its executables')
            self._zygote = None
        return self._zygote

    def close(self) -> None:
        if self._zygote is not None:
            self._zygote.close()
        shutil.rmtree(self.index_cache, ignore_errors=True)


@contextlib.contextmanager
def _warm_start(fresh_graph: bool, out: Path, progress: Progress) -> Iterator[WarmStart | None]:
    warm = None if fresh_graph else WarmStart(out / 'zygote.log', progress)
    try:
        yield warm
    finally:
        if warm is not None:
            warm.close()


def read_run_json(run_dir: Path) -> dict[str, Any] | None:
    try:
        data = json.loads((run_dir / 'run.json').read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def finished(record: dict[str, Any] | None) -> bool:
    """A final status: 'ok', or 'failed' for another reason than an interruption."""
    if record is None:
        return False
    status = record.get('status')
    return status == 'ok' or (status == 'failed' and record.get('failure') not in NOT_FINAL)


def salvage_bag(run_dir: Path) -> dict[str, Any] | None:
    """Salvage run_dir/bag if it was not closed (no metadata.yaml or no MCAP footer); None if the bag
    is complete or absent, else what was recovered (or why nothing could be)."""
    from tdrslip_ros.io.bags import BagError, bag_info, find_storage, salvage

    bag = run_dir / 'bag'
    if not bag.is_dir():
        return None
    try:
        storage = find_storage(bag)
        if (bag / 'metadata.yaml').is_file() and bag_info(bag).complete:
            return None
        tmp = run_dir / 'bag.salvaged'
        if tmp.exists():
            shutil.rmtree(tmp)
        report = salvage(bag, tmp)
    except BagError as exc:
        return {'salvaged': False, 'error': str(exc)}
    partial = run_dir / 'bag.partial'
    if partial.exists():
        shutil.rmtree(partial)
    bag.rename(partial)
    raw = partial / storage.name
    raw.rename(raw.with_name(raw.name + '.partial'))  # not *.mcap: the analysis reads the salvaged bag only
    tmp.rename(bag)
    return {'salvaged': True, 'messages': report.message_count, 'complete_chunks': report.complete_chunks,
            'stopped_by': report.stopped_by, 'raw': str(partial)}


#: What a run (and its salvage) writes into its folder; anything else there is the user's.
RUN_OUTPUTS = frozenset({'run.json', 'bag', 'bag.partial', 'bag.salvaged',
                         *(f'{exe}.log' for exe in NODE_NAMES)})


def check_run_dir(run_dir: Path) -> None:
    """ExperimentConfigError unless run_dir is absent or a real folder holding only what runs
    write: the campaign removes a run folder before it reruns it, and must never follow a link
    or delete someone's files."""
    if run_dir.is_symlink():
        msg = f'{run_dir} is a symbolic link; a campaign writes only real folders under --out: remove it'
        raise ExperimentConfigError(msg)
    if not run_dir.exists():
        return
    if not run_dir.is_dir():
        msg = f'{run_dir} is not a folder; a campaign needs that name for a run: move it away'
        raise ExperimentConfigError(msg)
    foreign = sorted(p.name for p in run_dir.iterdir() if p.name not in RUN_OUTPUTS or p.is_symlink())
    if foreign:
        shown = ', '.join(foreign[:5]) + (f' and {len(foreign) - 5} more' if len(foreign) > 5 else '')
        msg = (f'{run_dir} holds files no run wrote ({shown}); a rerun would delete them: move them '
               'away or choose another --out')
        raise ExperimentConfigError(msg)


def fingerprint(config: ExperimentConfig, params: Sequence[str]) -> str:
    """What a finished run must have been made with to be kept: the experiment file, robot.yaml and
    sim.yaml (contents) and the extra -p assignments (the atlas path is left out)."""
    import hashlib

    h = hashlib.sha256()
    for f in (*base_params_files(), config.path):
        h.update(Path(f).read_bytes())
        h.update(b'\0')
    h.update('\n'.join(params).encode())
    return h.hexdigest()[:16]


@dataclass
class RunOutcome:
    experiment: str
    run: int
    runs: int
    run_dir: Path
    status: str
    reason: str
    wall_time_s: float
    skipped: bool = False
    salvage: dict[str, Any] | None = None

    @property
    def ok(self) -> bool:
        return self.status == 'ok'


@dataclass
class CampaignResult:
    out: Path
    atlas: Path | None
    experiments: list[str] = field(default_factory=list)
    outcomes: list[RunOutcome] = field(default_factory=list)
    wall_time_s: float = 0.0

    @property
    def failed(self) -> list[RunOutcome]:
        return [o for o in self.outcomes if not o.ok]


def plan_runs(configs: Sequence[ExperimentConfig], runs: int | None, *, all_runs: bool = False
              ) -> list[tuple[ExperimentConfig, int, int]]:
    """(config, run k, runs of that experiment), run 1 of every experiment first. runs None: each
    file's experiment.runs, capped at DEFAULT_RUNS unless all_runs; < 1 or more than the seeds: error."""
    if runs is not None and runs < 1:
        msg = f'--runs must be >= 1, got {runs}'
        raise ExperimentConfigError(msg)
    names = [c.name for c in configs]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        msg = f'experiment given twice: {", ".join(dupes)}'
        raise ExperimentConfigError(msg)
    counts = []
    for c in configs:
        n = runs if runs is not None else (c.runs if all_runs else min(c.runs, DEFAULT_RUNS))
        if n > len(c.seeds):
            msg = f'{c.path}: experiment.seeds: {len(c.seeds)} seeds for {n} runs'
            raise ExperimentConfigError(msg)
        counts.append(n)
    last = max(counts, default=0)
    return [(c, k, n) for k in range(1, last + 1) for c, n in zip(configs, counts, strict=True) if k <= n]


def run_campaign(config_files: Sequence[Path], out: Path, *, runs: int | None = None, all_runs: bool = False,
                 force: bool = False, retry_failed: bool = False, atlas: Path | None = None,
                 params: Sequence[str] = (), progress: Progress = _stderr,
                 scheduler: str | None = None, fresh_graph: bool = False,
                 jobs: int = DEFAULT_JOBS) -> CampaignResult:
    """Run the campaign (see the module docstring). runs: per experiment (None: DEFAULT_RUNS, or each
    file's experiment.runs with all_runs). params: NODE:PARAM:=VALUE for every experiment, after the
    planner's atlas. scheduler: a Dask scheduler's address; the runs to make are then made on its
    workers, in parallel (tdrslip_ros.orchestration.distributed). fresh_graph: local runs start every
    node from its executable and every planner indexes its atlas (no `WarmStart`). jobs: local
    runs on the fast path made at once (`_run_local`; fresh graphs are made one at a time). Raises
    ExperimentConfigError for a bad request, KeyboardInterrupt on Ctrl-C."""
    t0 = time.monotonic()
    loaded = [load_experiment(p) for p in config_files]
    schedule = plan_runs(loaded, runs, all_runs=all_runs)
    out = Path(out)
    for cfg, k, _ in schedule:  # before the atlas and any run: a refusal leaves everything as it was
        check_run_dir(out / cfg.name / f'run_{k}')
    if scheduler is None:
        return _run_campaign(loaded, schedule, out, None, force=force, retry_failed=retry_failed,
                             atlas=atlas, params=params, progress=progress, t0=t0, fresh_graph=fresh_graph,
                             jobs=jobs)
    from tdrslip_ros.orchestration import distributed

    with distributed.scheduler_client(scheduler) as client:  # before the atlas: a bad address fails at once
        return _run_campaign(loaded, schedule, out, client, force=force, retry_failed=retry_failed,
                             atlas=atlas, params=params, progress=progress, t0=t0, fresh_graph=fresh_graph,
                             jobs=jobs)


def _run_campaign(loaded: Sequence[ExperimentConfig], schedule: Sequence[tuple[ExperimentConfig, int, int]],
                  out: Path, client: Any, *, force: bool, retry_failed: bool, atlas: Path | None,
                  params: Sequence[str], progress: Progress, t0: float, fresh_graph: bool,
                  jobs: int = 1) -> CampaignResult:
    if client is not None:
        from tdrslip_ros.orchestration import distributed
    needs_planner = any('planner_node' in c.nodes for c in loaded)
    atlas_path = ensure_atlas(out, atlas, progress) if needs_planner else None
    extra = ([f'planner:atlas:={atlas_path.resolve()}'] if atlas_path else []) + list(params)
    configs = {c.name: with_params(c, extra) for c in loaded}
    prints = {c.name: fingerprint(c, params) for c in loaded}
    result = CampaignResult(out=out, atlas=atlas_path, experiments=[c.name for c in loaded])
    out.mkdir(parents=True, exist_ok=True)
    # The runs on a Dask cluster start their executables on the workers: no local zygote for them.
    with (out / 'campaign.log').open('a') as log, \
            _warm_start(fresh_graph or client is not None, out, progress) as warm:
        log_lock = threading.Lock()

        def detail(line: str) -> None:
            with log_lock:  # runs in parallel threads log here too
                log.write(f'{time.strftime("%H:%M:%S")} {line}\n')
                log.flush()

        def finish(head: str, name: str, k: int, n: int, fp: str, run_dir: Path, r: RunResult,
                   more: dict[str, Any] | None = None) -> None:
            """Salvage a failed run's bag, write its run.json, count and report it."""
            salvaged = salvage_bag(run_dir) if not r.ok else None
            doc = r.to_json()
            doc['campaign'] = {'fingerprint': fp, 'params': list(params),
                               'graph': 'fresh' if warm is None else 'warm'}
            doc.update(more or {})
            if salvaged is not None:
                doc['bag_salvage'] = salvaged
            (run_dir / 'run.json').write_text(json.dumps(doc, indent=2) + '\n')
            reason = r.reason if r.ok else f'{r.failure}: {r.reason}'
            o = RunOutcome(name, k, n, run_dir, r.status, reason, r.wall_time_s, salvage=salvaged)
            result.outcomes.append(o)
            extra_note = ''
            if salvaged:
                extra_note = (f'; bag salvaged ({salvaged["messages"]} messages)' if salvaged.get('salvaged')
                              else f'; bag not salvageable: {salvaged.get("error")}')
            where = f' on {more["worker"]["host"]}' if more and 'worker' in more else ''
            progress(f'{head}: {o.status} ({o.reason}){extra_note} in {o.wall_time_s:.1f} s wall{where}')

        detail(f'campaign: {len(schedule)} runs of {", ".join(configs)} (force={force})')
        remote: list[Any] = []
        local: list[_LocalRun] = []
        for i, (cfg, k, n) in enumerate(schedule, 1):
            config = configs[cfg.name]
            exp_dir = out / config.name
            run_dir = exp_dir / f'run_{k}'
            head = f'[{i}/{len(schedule)}] {config.name} run {k}/{n}'
            record = read_run_json(run_dir)
            fp = prints[config.name]
            stale = record is not None and (record.get('campaign') or {}).get('fingerprint') != fp
            again = force or stale or (retry_failed and record is not None and record.get('status') != 'ok')
            if finished(record) and not again:
                assert record is not None
                why = str(record.get('reason', ''))
                if record.get('status') != 'ok':
                    why = f"{record.get('failure')}: {why}"
                o = RunOutcome(config.name, k, n, run_dir, str(record.get('status')), why,
                               float(record.get('wall_time_s') or 0.0), skipped=True)
                result.outcomes.append(o)
                progress(f'{head}: skipped ({o.status}, finished before: {o.reason})')
                continue
            if stale and finished(record) and not force:
                progress(f'{head}: recorded with other settings (experiment, robot or sim file, -p): rerun')
            if run_dir.exists():  # a rerun, a stale or interrupted run or one without run.json
                shutil.rmtree(run_dir)
            if client is not None:
                needs = atlas_path if 'planner_node' in cfg.nodes else None
                tag = (head, config.name, k, n, fp)
                remote.append(distributed.job(cfg.path, k, run_dir, params, needs, tag))
                continue
            local.append(_LocalRun(head, config, k, n, fp, run_dir))
        _run_local(local, warm, 1 if warm is None else jobs, detail, progress, finish)
        if remote:
            progress(f'campaign: {len(remote)} runs on the Dask cluster at {client.scheduler.address} '
                     f'({distributed.workers_line(client)})')
            try:
                for done in distributed.run_remote(client, remote, atlas_path, detail=detail):
                    head, name, k, n, fp = done.job.tag
                    if done.result is None:
                        o = RunOutcome(name, k, n, done.job.run_dir, 'failed', f'worker: {done.error}', 0.0)
                        result.outcomes.append(o)
                        progress(f'{head}: failed on the cluster, no result ({done.error}); the next '
                                 'campaign makes it again')
                        continue
                    finish(head, name, k, n, fp, done.job.run_dir, done.result, {'worker': done.worker})
            except KeyboardInterrupt:
                progress('campaign: interrupted: the runs not finished on the cluster are cancelled')
                raise
    result.wall_time_s = time.monotonic() - t0
    return result


@dataclass(frozen=True)
class _LocalRun:
    head: str
    config: ExperimentConfig
    run: int
    runs: int
    fingerprint: str
    run_dir: Path


def _run_local(todo: Sequence[_LocalRun], warm: WarmStart | None, jobs: int, detail: Progress,
               progress: Progress, finish: Callable[..., None]) -> None:
    """Make the local runs, up to `jobs` at once (each in a thread of its own, its own graph and
    domain) after the first one alone (whose planner makes the index the others load). Results
    are recorded here, in this thread, as the runs end. Ctrl-C: the running runs are stopped
    (recorded 'interrupted'), no other starts, and KeyboardInterrupt is raised again."""
    stop = threading.Event()

    def one(job: _LocalRun, zygote: Zygote | None) -> RunResult:
        exp_dir = job.run_dir.parent
        if warm is None:
            return run_once(job.config, job.run, exp_dir, progress=detail)
        return run_once(job.config, job.run, exp_dir, progress=detail, zygote=zygote,
                        index_cache=warm.index_cache, stop=stop)

    def done(job: _LocalRun, r: RunResult) -> None:
        finish(job.head, job.config.name, job.run, job.runs, job.fingerprint, job.run_dir, r)

    queue = list(todo)
    if jobs <= 1 or len(queue) <= 1:
        for job in queue:
            try:
                done(job, one(job, warm.zygote() if warm is not None else None))
            except KeyboardInterrupt:  # run_once stopped the nodes and recorded 'interrupted'
                progress(f'{job.head}: interrupted')
                raise
        return
    _run_local([queue.pop(0)], warm, 1, detail, progress, finish)
    running: dict[concurrent.futures.Future[RunResult], _LocalRun] = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs, thread_name_prefix='run') as pool:
        try:
            while queue or running:
                while queue and len(running) < jobs:
                    job = queue.pop(0)  # the zygote (re)started here, in the main thread
                    running[pool.submit(one, job, warm.zygote() if warm is not None else None)] = job
                ended, _ = concurrent.futures.wait(running, return_when=concurrent.futures.FIRST_COMPLETED)
                for fut in sorted(ended, key=lambda f: todo.index(running[f])):
                    done(running.pop(fut), fut.result())
        except KeyboardInterrupt:
            stop.set()
            for fut, job in running.items():
                with contextlib.suppress(KeyboardInterrupt):
                    fut.result()
                progress(f'{job.head}: interrupted')
            raise


# ---------------------------------------------------------------------- analysis


def experiment_folders(out: Path) -> list[Path]:
    """Every OUT/<experiment> that holds a bag (the analysis refuses a folder without one)."""
    return [d for d in sorted(Path(out).iterdir())
            if d.is_dir() and d.name != ANALYSIS and any(d.rglob('*.mcap'))]


def run_counts(out: Path) -> dict[str, tuple[int, int]]:
    """Experiment -> (runs ok, runs failed) from every OUT/<experiment>/run_*/run.json with a final status."""
    counts: dict[str, tuple[int, int]] = {}
    for d in sorted(p for p in Path(out).iterdir() if p.is_dir() and p.name != ANALYSIS):
        records = [read_run_json(r) for r in sorted(d.glob('run_*'))]
        done = [r for r in records if finished(r)]
        if done:
            ok = sum(r is not None and r.get('status') == 'ok' for r in done)
            counts[d.name] = (ok, len(done) - ok)
    return counts


@dataclass
class Analysis:
    summary: dict[str, dict[str, Any]]  # summary.json 'experiments'
    comparison: list[dict[str, str]]  # the paper's observations with verdicts
    warnings: list[str]
    out: Path


def analyse(out: Path, analysis_out: Path | None = None) -> Analysis:
    """Analyse every experiment folder of OUT that holds a bag into OUT/analysis."""
    folders = experiment_folders(out)
    target = analysis_out or Path(out) / ANALYSIS
    if not folders:
        msg = f'{out}: no experiment folder holds a bag; nothing to analyse'
        raise ExperimentConfigError(msg)
    from tdrslip_ros.reporting.experiment_report import write_report

    summary, warnings, rows = write_report(folders, target)
    return Analysis(summary, rows, list(warnings), target)


def _num(x: Any, spec: str = '.2f') -> str:
    return '-' if x is None else format(float(x), spec)


def summary_table(summary: dict[str, dict[str, Any]], counts: dict[str, tuple[int, int]]) -> str:
    """The terminal table: one line per experiment (runs from run.json, numbers from the analysis)."""
    head = (f"{'experiment':<18} {'ok/failed':>9} {'req m/s':>7} {'avg m/s':>7} {'flight % (mean+-std)':>21} "
            f"{'pitch deg':>9} {'Fz/mg':>6}")
    lines = [head, '-' * len(head)]
    for name in sorted(set(summary) | set(counts)):
        v = summary.get(name, {})
        ok, failed = counts.get(name, (v.get('runs_ok', 0), v.get('runs_failed', 0)))
        ff = v.get('flight_fraction') or {}
        flight = '-' if ff.get('mean') is None else (
            f"{100 * ff['mean']:.1f} +- {100 * ff['std']:.1f}" if ff.get('std') is not None
            else f"{100 * ff['mean']:.1f}")
        lines.append(f"{name:<18} {f'{ok}/{failed}':>9} {_num(v.get('requested_speed_mps')):>7} "
                     f"{_num(v.get('average_speed_mps')):>7} {flight:>21} "
                     f"{_num(v.get('pitch_amplitude_deg')):>9} "
                     f"{_num(v.get('vertical_force_over_weight')):>6}")
    return '\n'.join(lines)
