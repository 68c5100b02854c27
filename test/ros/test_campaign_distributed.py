"""tdrslip campaign run --scheduler: a small campaign on a real Dask LocalCluster of two worker
processes on 127.0.0.1 (real node processes, real simulator, small real atlas), against the same
campaign run locally.

One campaign, two runs (tdr_1m_2p0mps seeds 1 and 2, 1.5 s of sim time); the local campaign runs at
the same time as the distributed one (the runs' domain leases keep the three graphs apart, and a
run's bag does not depend on its pacing). One worker is SIGKILLed as its run starts its nodes: the
scheduler gives that run to a worker again, and the worker's node processes die with it
(parent-death signal).

Bags are never byte-identical between two runs (receive times, /tf order, wall stamps, the atlas's
path in /plan/summary): benchmarks/bag_identity.py classifies them, and EQUIVALENT is what two
local runs of the same seed give.
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.prefix) / 'bin'
EXP = 'tdr_1m_2p0mps'
CONFIG = REPO / 'config' / 'experiments' / f'{EXP}.yaml'


def bag_identity() -> Any:
    spec = importlib.util.spec_from_file_location('bag_identity', REPO / 'benchmarks' / 'bag_identity.py')
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope='module')
def atlas_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small atlas at the experiment's damper (1M ~ c 1.0) in which 2.0 m/s is plannable."""
    from tdrslip_core.maps.atlas import AtlasSpec
    from tdrslip_ros.orchestration.sweep import run_sweep

    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.8, 0.9),
                     beta_values=tuple(math.radians(b) for b in range(86, 90)), rslip_v_values=(1.6,))
    out = tmp_path_factory.mktemp('distributed_atlas') / 'atlas.json'
    run_sweep(spec, out, workers=1)
    return out


def campaign(out: Path, atlas: Path, *extra: str) -> list[str]:
    return [str(BIN / 'tdrslip'), 'campaign', 'run', str(CONFIG), '--runs', '2', '--out', str(out),
            '--atlas', str(atlas), '-p', 'experiment:duration_s:=1.5', '--no-analysis', *extra]


def children(pid: int) -> list[int]:
    """The processes whose parent is pid (/proc: no psutil needed)."""
    out = []
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / 'stat').read_text()
            except OSError:
                continue
            if int(stat.rsplit(')', 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def alive(pid: int) -> bool:
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except OSError:
        return False
    return state != 'Z'


def kill_a_worker_mid_run(client: Any, timeout_s: float = 120.0) -> tuple[int, list[int]]:
    """SIGKILL the worker process of the first run that has started a node process (as early as
    that: what the killed worker did is CPU the test pays again); its pid and its child processes."""
    pids: dict[str, int] = client.run(os.getpid)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for address, keys in client.processing().items():
            if any('tdrslip-run' in str(k) for k in keys):
                nodes = children(pids[address])
                if nodes:
                    os.kill(pids[address], signal.SIGKILL)
                    return pids[address], nodes
        time.sleep(0.05)
    raise AssertionError('no worker started a run')


@pytest.mark.ros
@pytest.mark.slow
def test_distributed_campaign_equals_local(tmp_path: Path, atlas_file: Path) -> None:
    from distributed import Client, LocalCluster

    local_out, dist_out = tmp_path / 'local', tmp_path / 'dist'
    local = subprocess.Popen(campaign(local_out, atlas_file), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    try:
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host='127.0.0.1',
                          dashboard_address=None) as cluster, Client(cluster) as client:
            dist = subprocess.Popen(campaign(dist_out, atlas_file, '--scheduler', cluster.scheduler_address),
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            try:
                killed, orphans = kill_a_worker_mid_run(client)
                _, dist_err = dist.communicate(timeout=300)
            finally:
                dist.kill()
            assert dist.returncode == 0, dist_err
            # Resumed: both runs are finished, nothing is sent to the cluster.
            again = subprocess.run(campaign(dist_out, atlas_file, '--scheduler', cluster.scheduler_address),
                                   capture_output=True, text=True, timeout=120)
        _, local_err = local.communicate(timeout=300)
    finally:
        local.kill()
    assert local.returncode == 0, local_err
    assert again.returncode == 0 and again.stderr.count('skipped (ok, finished before') == 2, again.stderr
    assert 'on the Dask cluster' not in again.stderr
    deadline = time.monotonic() + 30  # SIGTERM from the parent-death signal; the recorder closes its bag
    while any(alive(p) for p in orphans) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not any(alive(p) for p in orphans), 'a killed worker left node processes'

    tool = bag_identity()
    for k in (1, 2):
        mine, theirs = json.loads((dist_out / EXP / f'run_{k}' / 'run.json').read_text()), \
            json.loads((local_out / EXP / f'run_{k}' / 'run.json').read_text())
        for key in ('status', 'failure', 'reason', 'end_reason', 'sim_time_s', 'seed'):
            assert mine[key] == theirs[key], (k, key, mine[key], theirs[key])
        assert mine['worker']['pid'] != killed and mine['run_dir'] == str(dist_out / EXP / f'run_{k}')
        assert mine['bag'] == str(dist_out / EXP / f'run_{k}' / 'bag')
        for key in ('fingerprint', 'params'):  # the same settings, so a resumed local campaign keeps them
            assert mine['campaign'][key] == theirs['campaign'][key], (k, key)
        assert {p.name for p in (dist_out / EXP / f'run_{k}').iterdir()} == \
            {p.name for p in (local_out / EXP / f'run_{k}').iterdir()}
        verdict, notes = tool.compare_bag_dirs(local_out / EXP / f'run_{k}' / 'bag',
                                               dist_out / EXP / f'run_{k}' / 'bag')
        assert verdict == 'EQUIVALENT', (k, notes)  # never IDENTICAL: see the module docstring
    assert not list((dist_out / EXP).glob('.*')), 'an unpacking folder was left behind'


def test_bad_scheduler_address(tmp_path: Path) -> None:
    from tdrslip_ros.orchestration.distributed import connect
    from tdrslip_ros.orchestration.experiment import ExperimentConfigError

    address = 'tcp://127.0.0.1:1'  # refused at once, before the atlas is even looked at
    r = subprocess.run(campaign(tmp_path / 'out', tmp_path / 'no_atlas.json', '--scheduler', address),
                       capture_output=True, text=True, timeout=120)
    last = r.stderr.strip().splitlines()[-1]
    assert r.returncode == 2 and f'--scheduler {address}: cannot reach' in last, r.stderr
    assert not (tmp_path / 'out').exists()
    with pytest.raises(ExperimentConfigError, match=r"--scheduler: 'localhost' is not an address"):
        connect('localhost')


def test_worker_refuses_another_package(tmp_path: Path) -> None:
    """A worker whose install differs from the client's refuses the run, naming what differs."""
    from tdrslip_ros.orchestration.distributed import RunRequest, execute_run, package_fingerprint
    from tdrslip_ros.orchestration.experiment import ExperimentConfigError

    theirs = tuple((k, 'other' if k in ('version', 'sim.yaml') else v) for k, v in package_fingerprint())
    request = RunRequest(experiment=EXP, experiment_yaml=CONFIG.read_bytes(), run=1, params=(),
                         atlas_sha256=None, package=theirs)
    with pytest.raises(ExperimentConfigError, match=r'version .* \(client other\), config/sim\.yaml'):
        execute_run(request, None)
