"""`tdrslip stride` and `tdrslip fixed-points`: JSON keys scripts rely on, tables, bad arguments."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import simulate_stride

TDRSLIP = str(Path(sys.prefix) / 'bin' / 'tdrslip')


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([TDRSLIP, *args], capture_output=True, text=True, timeout=300)


def test_stride_json_matches_the_library() -> None:
    r = run('stride', '--k', '5', '--c', '1', '--tau', '0.3', '--beta-deg', '80', '--v', '1.45',
            '--alpha-deg', '10', '--samples', '11', '--json')
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert set(d) >= {'ok', 'reason', 'next', 'liftoff', 'flight_time', 'energy', 'stance'}
    assert set(d['next']) == {'v', 'alpha_deg'}
    assert set(d['energy']) >= {'work_tau', 'dissipated', 'dropped_at_reset'}
    stance = d['stance']
    assert set(stance) == {'t', 'theta', 'phi', 'theta_dot', 'phi_dot', 'x', 'y', 'fx', 'fy'}
    assert len({len(v) for v in stance.values()}) == 1 and len(stance['t']) == 11
    lib = simulate_stride(ModelParams(k=5, c=1, tau=0.3), math.radians(80), 1.45, math.radians(10))
    assert d['ok'] and d['reason'] == 'ok'
    assert d['next']['v'] == lib.next_v
    assert d['next']['alpha_deg'] == math.degrees(lib.next_alpha)
    assert d['energy']['work_tau'] == lib.work_tau


def test_fixed_points_json_and_table(tmp_path: Path) -> None:
    out = tmp_path / 'fp.json'
    r = run('fixed-points', '--k', '5', '--c', '1', '--tau', '0.3', '--beta-deg', '79:81:1', '--json',
            '--out', str(out), '--no-progress')
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert json.loads(out.read_text()) == d
    fps = d['fixed_points']
    assert [round(f['beta_deg']) for f in fps] == [79, 80, 81]
    for f in fps:
        assert set(f) >= {'beta_deg', 'v', 'alpha_deg', 'eigenvalues', 'stability', 'residual', 'period',
                          'duty_factor'}
        assert f['residual'] < 1e-9 and f['stability'] == 'asymptotically stable'
        assert all(len(e) == 2 for e in f['eigenvalues'])
    table = run('fixed-points', '--k', '5', '--c', '0', '--tau', '0', '--beta-deg', '80', '--v', '1.67',
                '--no-progress')
    assert table.returncode == 0, table.stderr
    assert 'marginally stable' in table.stdout


def test_bad_arguments_exit_2_naming_the_argument() -> None:
    for args, name in ((('stride', '--k', '-1', '--c', '1', '--tau', '0.3', '--beta-deg', '80', '--v', '1',
                         '--alpha-deg', '10'), 'k'),
                       (('stride', '--k', '5', '--c', '1', '--tau', 'nan', '--beta-deg', '80', '--v', '1',
                         '--alpha-deg', '10'), '--tau'),
                       (('fixed-points', '--k', '5', '--c', '1', '--tau', '0.3', '--beta-deg', '80:70:1'),
                        '--beta-deg'),
                       (('fixed-points', '--k', '5', '--c', '1', '--tau', '0.3', '--beta-deg', '80',
                         '--v', '1.2'), '--v')):
        r = run(*args)
        assert r.returncode == 2, (args, r.stderr)
        assert name in r.stderr.strip().splitlines()[-1], (args, r.stderr)
        assert 'Traceback' not in r.stderr
