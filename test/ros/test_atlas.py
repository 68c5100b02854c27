"""Atlas: file round trip, resumable sweeps (kill and Ctrl-C), Dask equals local, coverage."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tdrslip_core.maps.atlas import (
    ATLAS_GRID,
    Atlas,
    AtlasError,
    AtlasPoint,
    AtlasSpec,
    Cell,
    compute_cell,
)
from tdrslip_core.maps.return_map import SearchGrid, find_fixed_points
from tdrslip_ros.orchestration.sweep import journal_path, run_sweep

BIN = Path(sys.prefix) / 'bin'

SMALL = AtlasSpec(c_values=(1.0,), tau_values=(0.3,),
                  beta_values=tuple(math.radians(b) for b in (78, 80, 82)), rslip_v_values=(1.6,))


@pytest.fixture(scope='module')
def small_atlas(tmp_path_factory: pytest.TempPathFactory) -> Atlas:
    return run_sweep(SMALL, tmp_path_factory.mktemp('atlas') / 'small.json', workers=1)


def test_small_atlas_contents(small_atlas: Atlas) -> None:
    tdr = small_atlas.select(kind='tdr')
    rs = small_atlas.select(kind='rslip')
    assert len(tdr) >= 3  # one fixed point per landing angle at c = 1, tau = 0.3
    assert {round(math.degrees(p.beta)) for p in tdr} == {78, 80, 82}
    for p in tdr:
        assert p.residual < 1e-9
        assert p.stability == 'asymptotically stable'
        assert 0.0 < p.duty_factor < 1.0
        assert math.isclose(p.duty_factor + p.flight_fraction, 1.0, rel_tol=1e-12)
        assert math.isclose(p.average_speed, p.stride_length / p.period, rel_tol=1e-12)
    assert rs and all(p.v == 1.6 and p.c == 0.0 and p.tau == 0.0 for p in rs)
    # R-SLIP conserves energy: one eigenvalue is 1.
    assert all(min(abs(abs(e) - 1.0) for e in p.eigenvalues) < 1e-6 for p in rs)


def test_file_round_trip_is_exact(small_atlas: Atlas, tmp_path: Path) -> None:
    path = tmp_path / 'a.json'
    small_atlas.save(path)
    loaded = Atlas.load(path)
    assert loaded == small_atlas  # same spec, same points to the last bit
    assert all(isinstance(p, AtlasPoint) for p in loaded.points)
    doc = json.loads(path.read_text())
    assert doc['format'] == 'tdrslip-atlas' and doc['version'] == 2
    assert doc['spec']['tau_rise'] == 0.0


def test_version_1_atlas_reads_as_tau_rise_zero(small_atlas: Atlas, tmp_path: Path) -> None:
    """An atlas written before the torque profile (version 1, no spec.tau_rise) still loads,
    as the constant torque it was computed with; a tau_rise atlas keeps its value."""
    doc = small_atlas.to_json()
    doc['version'] = 1
    del doc['spec']['tau_rise']
    old = tmp_path / 'v1.json'
    old.write_text(json.dumps(doc))
    loaded = Atlas.load(old)
    assert loaded.spec.tau_rise == 0.0 and loaded == small_atlas
    ramped = Atlas(spec=AtlasSpec(**{**vars(SMALL), 'tau_rise': 0.1}), points=small_atlas.points)
    ramped.save(tmp_path / 'v2.json')
    assert Atlas.load(tmp_path / 'v2.json').spec.tau_rise == 0.1
    assert ramped.spec.model(1.0, 0.3).tau_rise == 0.1
    with pytest.raises(AtlasError, match='tau_rise'):
        AtlasSpec(tau_rise=-1.0)


def test_bad_atlas_files(tmp_path: Path) -> None:
    bad = tmp_path / 'bad.json'
    bad.write_text('{"format": "something else"}')
    with pytest.raises(AtlasError, match=r'bad\.json'):
        Atlas.load(bad)
    bad.write_text('not json')
    with pytest.raises(AtlasError, match='not valid JSON'):
        Atlas.load(bad)
    with pytest.raises(AtlasError, match=r'missing\.json'):
        Atlas.load(tmp_path / 'missing.json')
    bad.write_text(json.dumps({'format': 'tdrslip-atlas', 'version': 99}))
    with pytest.raises(AtlasError, match='version 99'):
        Atlas.load(bad)


def test_spec_validation() -> None:
    with pytest.raises(AtlasError, match='beta_values'):
        AtlasSpec(beta_values=(4.0,))
    with pytest.raises(AtlasError, match='c_values'):
        AtlasSpec(c_values=(float('nan'),))


@pytest.mark.slow
def test_dask_cluster_equals_local(small_atlas: Atlas, tmp_path: Path) -> None:
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host='127.0.0.1',
                      dashboard_address=None) as cluster:
        dask_atlas = run_sweep(SMALL, tmp_path / 'dask.json', scheduler=cluster.scheduler_address)
    assert dask_atlas == small_atlas


def test_atlas_grid_finds_the_default_grids_fixed_points() -> None:
    """The atlas' coarser seeding grid finds what the default grid finds (sample cells)."""
    spec = AtlasSpec()
    betas = [math.radians(b) for b in (76, 81, 86)]
    for c, tau in ((1.0, 0.3), (0.5, 0.5)):
        model = spec.model(c, tau)
        fine = find_fixed_points(model, betas, grid=SearchGrid())
        coarse = find_fixed_points(model, betas, grid=ATLAS_GRID)
        for fp in fine:
            assert any(abs(fp.beta - q.beta) < 1e-12 and abs(fp.v - q.v) < 1e-6
                       and abs(fp.alpha - q.alpha) < 1e-6 for q in coarse), (c, tau, fp)


def _atlas_cmd(out: Path) -> list[str]:
    return [str(BIN / 'tdrslip'), 'atlas', '--out', str(out), '--c', '0.5,1.0', '--tau', '0.3,0.5',
            '--beta-deg', '80:84:2', '--rslip-v', '1.4,1.6', '--workers', '1', '--no-progress']


def _wait_for_journal(path: Path, records: int, timeout: float = 120.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if path.exists() and len(path.read_text().splitlines()) >= 1 + records:
            return
        time.sleep(0.05)
    raise AssertionError(f'journal {path} did not reach {records} records')


@pytest.mark.slow
@pytest.mark.parametrize('sig', [signal.SIGKILL, signal.SIGINT])
def test_interrupted_sweep_resumes(tmp_path: Path, sig: signal.Signals) -> None:
    out = tmp_path / 'atlas.json'
    proc = subprocess.Popen(_atlas_cmd(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    jpath = journal_path(out)
    try:
        _wait_for_journal(jpath, 2)
    finally:
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
    if sig == signal.SIGINT:
        assert proc.returncode == 130
        assert 'run the same command again' in err
    else:
        assert proc.returncode == -signal.SIGKILL
    assert not out.exists()
    kept = [json.loads(line)['cell'] for line in jpath.read_text().splitlines()[1:] if line.strip()]
    assert len(kept) >= 2
    # Continue in-process: the first progress report counts the kept cells as done.
    from tdrslip_ros.cli import build_parser
    from tdrslip_ros.cli.atlas import spec_from_args

    spec = spec_from_args(build_parser().parse_args(_atlas_cmd(out)[1:]))
    reports: list[tuple[int, int]] = []
    atlas = run_sweep(spec, out, workers=1, progress=lambda d, t: reports.append((d, t)))
    assert reports[0][0] >= len(set(kept))
    assert not jpath.exists() and out.exists()
    # Nothing lost, nothing different: equal to computing every cell afresh.
    fresh = {cell.key: compute_cell(spec, cell) for cell in spec.cells()}
    assert [p for c in spec.cells() for p in fresh[c.key]] == list(atlas.points)


def test_cli_bad_arguments(tmp_path: Path) -> None:
    r = subprocess.run([str(BIN / 'tdrslip'), 'atlas', '--out', str(tmp_path / 'x.json'),
                        '--beta-deg', '80:70:1'], capture_output=True, text=True, timeout=60,
                       env=dict(os.environ))
    assert r.returncode == 2
    assert '--beta-deg' in r.stderr and len(r.stderr.strip().splitlines()) == 1
    r = subprocess.run([str(BIN / 'tdrslip'), 'atlas', '--out', str(tmp_path / 'x.json'), '--workers', '0'],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and '--workers' in r.stderr


def test_cell_keys_unique() -> None:
    keys = [c.key for c in AtlasSpec().cells()]
    assert len(keys) == len(set(keys))
    assert Cell('tdr', 0.5, 0.3, None).key != Cell('rslip', 0.0, 0.0, 0.5).key
