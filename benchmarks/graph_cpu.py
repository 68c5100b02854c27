"""Where the CPU of an experiment run goes: per node process and per thread, while the simulator runs.

One unpaced `tdrslip experiment run` of an experiment (the whole graph: simulator, gait node,
recorder, planner, the orchestrator's observer) with a small atlas (as benchmarks/sim_speed.py).
A sampler thread reads every descendant's per-thread CPU time (/proc/PID/task/TID/schedstat, ns)
every 50 ms; the window is the simulator's own, from its log lines 'running from t = ...' to
'run ended at t = ...' (wall time stamps of rclpy's logger). Printed: each process's CPU seconds
in that window, per simulated second and as a share of the window's wall time (2 cores = 200 %),
split into its main (Python) thread and the middleware's threads (Fast DDS names them dds.*).

--cprofile DIR: also runs every node under cProfile (a private ament prefix whose
lib/tdrslip_hexapod/<exe> wrappers start `python -m cProfile -o DIR/<exe>.prof <exe>`); the
profiler slows the Python threads, so the CPU table of that run is not comparable. Read a
profile with `python -m pstats DIR/hexapod_sim_node.prof`.

    .venv/bin/python benchmarks/graph_cpu.py [--experiment config/experiments/tdr_1m_2p0mps.yaml]
        [--repeat 1] [-p NODE:PARAM:=VALUE ...] [--timing DIR | --cprofile DIR]
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from tdrslip_ros.graph import NODE_EXECUTABLES, PACKAGE  # noqa: E402

SAMPLE_S = 0.05
_LOG_TIME = re.compile(r'\[(\d+\.\d+)\] \[[^\]]*\]: (running from t|run ended at t)')


def _small_atlas(path: Path) -> Path:
    spec = importlib.util.spec_from_file_location('sim_speed', REPO / 'benchmarks' / 'sim_speed.py')
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.small_atlas(path)  # type: ignore[no-any-return]


def _children() -> dict[int, int]:
    """pid -> ppid of every process."""
    out = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            text = Path('/proc', entry, 'stat').read_text()
        except OSError:
            continue
        out[int(entry)] = int(text.rsplit(')', 1)[1].split()[1])
    return out


def _name(pid: int) -> str:
    try:
        argv = Path('/proc', str(pid), 'cmdline').read_bytes().split(b'\0')
    except OSError:
        return '?'
    for arg in argv:
        base = os.path.basename(arg.decode(errors='replace'))
        if base in NODE_EXECUTABLES:
            return base
    return 'orchestrator' if any(a.endswith(b'tdrslip') for a in argv) else os.path.basename(
        argv[0].decode(errors='replace'))


class Sampler(threading.Thread):
    """Per-thread CPU ns of every descendant of `root`, sampled every SAMPLE_S."""

    def __init__(self, root: int) -> None:
        super().__init__(daemon=True)
        self.root = root
        self.samples: list[tuple[float, dict[tuple[int, str], dict[str, int]]]] = []
        self.names: dict[int, str] = {}
        self.done = threading.Event()

    def run(self) -> None:
        pids: set[int] = set()
        last_scan = 0.0
        while not self.done.is_set():
            now = time.time()
            if now - last_scan > 0.25:
                last_scan = now
                parents = _children()
                pids = {self.root}
                grew = True
                while grew:
                    more = {p for p, pp in parents.items() if pp in pids} - pids
                    grew = bool(more)
                    pids |= more
                for pid in pids:
                    if pid not in self.names or self.names[pid] in ('?', 'python', 'python3'):
                        self.names[pid] = _name(pid)
            snap: dict[tuple[int, str], dict[str, int]] = {}
            for pid in pids:
                threads: dict[str, int] = {}
                try:
                    for tid in os.listdir(f'/proc/{pid}/task'):
                        try:
                            comm = Path(f'/proc/{pid}/task/{tid}/comm').read_text().strip()
                            ns = int(Path(f'/proc/{pid}/task/{tid}/schedstat').read_text().split()[0])
                        except OSError:
                            continue
                        key = 'main' if tid == str(pid) else comm
                        threads[f'{key}#{tid}'] = ns
                except OSError:
                    continue
                snap[(pid, self.names.get(pid, '?'))] = threads
            self.samples.append((now, snap))
            time.sleep(SAMPLE_S)


def _at(samples: list[tuple[float, dict[tuple[int, str], dict[str, int]]]], t: float
        ) -> dict[tuple[int, str], dict[str, int]]:
    """The last sample at or before t (the first one if none)."""
    best = samples[0][1]
    for when, snap in samples:
        if when > t:
            break
        best = snap
    return best


def _group(thread: str) -> str:
    name = thread.split('#', 1)[0]
    if name == 'main':
        return 'main'
    if name.startswith('dds.'):
        return 'dds'
    return 'other'


def _profile_prefix(directory: Path, out: Path, timing: bool) -> Path:
    """An ament prefix whose executables run the real ones under cProfile (or node_timing.py)."""
    prefix = directory / 'prefix'
    (prefix / 'share' / 'ament_index' / 'resource_index' / 'packages').mkdir(parents=True)
    (prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / PACKAGE).write_text('')
    from tdrslip_ros.io.share import share_dir

    (prefix / 'share' / PACKAGE).symlink_to(share_dir())
    lib = prefix / 'lib' / PACKAGE
    lib.mkdir(parents=True)
    for exe in NODE_EXECUTABLES:
        real = Path(sys.executable).parent / exe
        script = lib / exe
        run = (f'{REPO / "benchmarks" / "node_timing.py"} {out} {exe}' if timing
               else f'-m cProfile -o {out / (exe + ".prof")} {real}')
        script.write_text(f'#!/bin/sh\nexec {sys.executable} {run} "$@"\n')
        script.chmod(0o755)
    return prefix


def one_run(config: Path, atlas: Path, env: dict[str, str], params: list[str]) -> dict[str, object]:
    tmp = Path(tempfile.mkdtemp(prefix='graph_cpu_'))
    try:
        out = tmp / 'out'
        tdrslip = str(Path(sys.executable).parent / 'tdrslip')
        proc = subprocess.Popen([tdrslip, 'experiment', 'run', str(config), '--runs', '1', '--out', str(out),
                                 '-p', f'planner:atlas:={atlas}', '-p', 'hexapod_sim:real_time_factor:=0.0',
                                 *(x for a in params for x in ('-p', a))],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
        sampler = Sampler(proc.pid)
        sampler.start()
        _, err = proc.communicate(timeout=900)
        sampler.done.set()
        sampler.join()
        if not (out / 'run_1' / 'hexapod_sim_node.log').is_file():
            raise SystemExit(f'the run did not start: {err[-2000:]}')
        log = (out / 'run_1' / 'hexapod_sim_node.log').read_text()
        marks = {m.group(2): float(m.group(1)) for m in _LOG_TIME.finditer(log)}
        if len(marks) < 2:
            raise SystemExit(f'no running window in the simulator log: {err[-2000:]}')
        t0, t1 = marks['running from t'], marks['run ended at t']
        sim_t = float(re.findall(r'run ended at t = ([0-9.]+) s', log)[-1])
        rtf = float(re.findall(r'real-time factor ([0-9.]+)', log)[-1])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    a, b = _at(sampler.samples, t0), _at(sampler.samples, t1)
    rows: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    for key, threads in b.items():
        before = a.get(key, {})
        for thread, ns in threads.items():
            rows[key[1]][_group(thread)] += (ns - before.get(thread, 0)) * 1e-9
    return {'window_s': t1 - t0, 'sim_s': sim_t, 'rtf': rtf, 'rows': rows}


def _print_timing(directory: Path) -> None:
    """The node_timing.py counters of the last run, per node: calls, main-thread CPU s, us a call."""
    import json

    for exe in NODE_EXECUTABLES:
        path = directory / f'{exe}.json'
        if not path.is_file():
            continue
        print(f'{exe}: main-thread CPU by activity (inclusive; whole process life)')
        for name, (calls, cpu) in json.loads(path.read_text()).items():
            if cpu < 0.005:
                continue
            print(f'  {name:42s} {int(calls):7d} calls {cpu:7.3f} s {1e6 * cpu / max(1, calls):9.1f} us/call')


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--experiment', type=Path,
                        default=REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml')
    parser.add_argument('--repeat', type=int, default=1)
    parser.add_argument('-p', '--param', action='append', default=[], metavar='NODE:PARAM:=VALUE',
                        help='extra parameter of the run (tdrslip experiment run -p); repeatable')
    parser.add_argument('--cprofile', type=Path, default=None,
                        help='also write a cProfile of every node into this directory')
    parser.add_argument('--timing', type=Path, default=None,
                        help='time the hot functions of every node (benchmarks/node_timing.py) into this '
                             'directory and print them')
    args = parser.parse_args()
    env = dict(os.environ)
    work = Path(tempfile.mkdtemp(prefix='graph_cpu_work_'))
    try:
        atlas = _small_atlas(work / 'atlas.json')
        wrapped = args.cprofile if args.cprofile is not None else args.timing
        if wrapped is not None:
            wrapped.mkdir(parents=True, exist_ok=True)
            prefix = _profile_prefix(work, wrapped.resolve(), timing=args.cprofile is None)
            env['AMENT_PREFIX_PATH'] = os.pathsep.join([str(prefix), env.get('AMENT_PREFIX_PATH', '')])
        for k in range(max(1, args.repeat)):
            r = one_run(args.experiment, atlas, env, args.param)
            window, sim_s = float(r['window_s']), float(r['sim_s'])  # type: ignore[arg-type]
            print(f'run {k + 1}: {sim_s:g} s of sim time in {window:.2f} s wall (log), real-time factor '
                  f'{r["rtf"]}; CPU in that window:')
            print(f'  {"process":18s} {"main s":>7s} {"dds s":>7s} {"other s":>7s} {"total s":>7s} '
                  f'{"s/sim s":>8s} {"% core":>7s}')
            total = 0.0
            rows: dict[str, dict[str, float]] = r['rows']  # type: ignore[assignment]
            for name, g in sorted(rows.items(), key=lambda kv: -sum(kv[1].values())):
                s = sum(g.values())
                total += s
                if s < 0.005:
                    continue
                print(f'  {name:18s} {g["main"]:7.3f} {g["dds"]:7.3f} {g["other"]:7.3f} {s:7.3f} '
                      f'{s / sim_s:8.3f} {100 * s / window:6.0f}%')
            print(f'  {"all":18s} {"":7s} {"":7s} {"":7s} {total:7.3f} {total / sim_s:8.3f} '
                  f'{100 * total / window:6.0f}%')
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if args.timing is not None:
        _print_timing(args.timing)
    if args.cprofile is not None:
        print(f'profiles in {args.cprofile}: python -m pstats {args.cprofile}/hexapod_sim_node.prof')
    return 0


if __name__ == '__main__':
    sys.exit(main())
