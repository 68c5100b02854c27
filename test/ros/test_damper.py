"""The leg damper (Section III): eq. (26), Table II, free-vibration identification, CSV, CLI."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from tdrslip_core.damper import (
    DAMPER_PRESETS,
    TABLE_II,
    TABLE_II_K_T,
    DamperError,
    OilRow,
    damped_oscillation,
    design_damping,
    dynamic_viscosity,
    identify_free_vibration,
    resolve_damper,
)
from tdrslip_ros.cli import main as cli_main
from tdrslip_ros.io.decay_csv import read_decay_csv

OILS = {row.name: row for row in TABLE_II}


def _truncate(x: float, digits: int) -> float:
    return math.floor(x * 10 ** digits) / 10 ** digits


def _c_over_k(row: OilRow) -> float:
    return 2.0 * row.decay_rate / row.natural_frequency ** 2


def _decay(oil: str, *, rate_hz: float, duration: float = 0.4, noise: float = 0.01, seed: int = 0,
           amplitude: float = 0.2, phase: float = 0.4, offset: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
    """A ring-down with Table II's w_n and c/2I, plus seeded Gaussian noise (fraction of amplitude)."""
    row = OILS[oil]
    wd = math.sqrt(row.natural_frequency ** 2 - row.decay_rate ** 2)
    t = np.arange(0.0, duration, 1.0 / rate_hz)
    rng = np.random.default_rng(seed)
    y = damped_oscillation(t, amplitude, row.decay_rate, wd, phase, offset)
    return t, y + rng.normal(0.0, noise * amplitude, t.size)


def _write_csv(path: Path, t: np.ndarray, y: np.ndarray) -> Path:
    np.savetxt(path, np.column_stack((t, y)), delimiter=',', header='time_s,angle_rad', comments='',
               fmt='%.9g')
    return path


# ---------------------------------------------------------------------------------------------
# Table II
# ---------------------------------------------------------------------------------------------

def test_table_ii_c_over_k_row_follows_from_w_and_decay_rate() -> None:
    # c/k = 2 (c/2I) / w^2. 500k and 1M round to the printed 4 decimals; 200k's 0.009978 is
    # printed truncated (0.0099), not rounded (0.0100).
    for name in ('500k', '1M'):
        assert round(_c_over_k(OILS[name]), 4) == OILS[name].c_over_k
    assert _truncate(_c_over_k(OILS['200k']), 4) == OILS['200k'].c_over_k
    for row in TABLE_II:
        assert abs(_c_over_k(row) - row.c_over_k) < 1e-4  # within one unit of the last digit


def test_table_ii_measured_c_t_row_is_c_over_k_times_k_t() -> None:
    assert TABLE_II_K_T == 7.0
    computed = {row.name: _c_over_k(row) * TABLE_II_K_T for row in TABLE_II}
    assert round(computed['500k'], 4) == OILS['500k'].measured_c_t == 0.1036
    assert round(computed['1M'], 4) == OILS['1M'].measured_c_t == 0.1674
    # 200k: 0.06984 printed truncated to 3 decimals as 0.069.
    assert _truncate(computed['200k'], 3) == OILS['200k'].measured_c_t == 0.069
    # The c_t row came from the unrounded c/k: the printed 0.0239 x 7 = 0.1673 would not give 0.1674.
    assert round(OILS['1M'].c_over_k * TABLE_II_K_T, 4) != OILS['1M'].measured_c_t


def test_table_ii_error_row_is_design_vs_measured() -> None:
    for name in ('500k', '1M'):
        row = OILS[name]
        err = abs(row.design_c_t - row.measured_c_t) / row.design_c_t
        # 15.1 % printed 15 %, 1.53 % printed 1.5 %: within half a unit of the printed last digit.
        assert abs(err - row.error) < 0.5 * 10 ** math.floor(math.log10(row.error))
    # 200k: the printed design 0.07 gives 1.4 %, not 0.5 %; 0.5 % needs an unrounded design of
    # 0.0693 or 0.0687, both of which print as 0.07.
    row = OILS['200k']
    for design in (row.measured_c_t / (1.0 - row.error), row.measured_c_t / (1.0 + row.error)):
        assert round(design, 2) == row.design_c_t


def test_presets_are_the_measured_row() -> None:
    assert DAMPER_PRESETS == {'none': 0.0, '200k': 0.069, '500k': 0.1036, '1M': 0.1674}
    for row in TABLE_II:
        assert DAMPER_PRESETS[row.name] == row.measured_c_t


@pytest.mark.parametrize(('setting', 'expected'), [
    ('none', 0.0), ('NONE', 0.0), ('200k', 0.069), ('500K', 0.1036), ('500000', 0.1036),
    ('1M', 0.1674), ('1m', 0.1674), ('1000k', 0.1674), (' 1M ', 0.1674),
    (0.05, 0.05), (0, 0.0), ('0.12', 0.12), ('0', 0.0),
])
def test_resolve_damper_accepts_presets_and_numbers(setting: str | float, expected: float) -> None:
    assert resolve_damper(setting) == expected


@pytest.mark.parametrize('setting', ['2M', 'oil', '', '-0.1', 'nan', 'inf', -1.0, math.nan, True])
def test_resolve_damper_rejects_with_named_setting_and_presets(setting: object) -> None:
    with pytest.raises(ValueError, match='damper setting') as info:
        resolve_damper(setting)  # type: ignore[arg-type]
    text = str(info.value)
    assert repr(setting) in text
    assert all(name in text for name in DAMPER_PRESETS)
    assert '\n' not in text


# ---------------------------------------------------------------------------------------------
# Eq. (26) against Couette flow
# ---------------------------------------------------------------------------------------------

def _couette_torque(r1: float, r2: float, length: float, mu: float, omega: float) -> tuple[float, float]:
    """Torque on the inner and on the outer cylinder from a numerical solution of Couette flow.

    Azimuthal Stokes flow between cylinders: u'' + u'/r - u/r^2 = 0 with u(r1) = omega r1
    (inner turning), u(r2) = 0; shear stress tau_r_theta = mu r d(u/r)/dr = mu (u' - u/r).
    """
    def rhs(r: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.vstack((y[1], -y[1] / r + y[0] / r ** 2))

    def bc(ya: np.ndarray, yb: np.ndarray) -> np.ndarray:
        return np.array([ya[0] - omega * r1, yb[0]])

    r = np.linspace(r1, r2, 50)
    guess = np.vstack((omega * r1 * (r2 - r) / (r2 - r1), np.full_like(r, -omega * r1 / (r2 - r1))))
    sol = solve_bvp(rhs, bc, r, guess, tol=1e-10)
    assert sol.success
    torques = []
    for radius in (r1, r2):
        u, du = sol.sol(radius)
        stress = mu * (du - u / radius)
        torques.append(abs(stress) * 2.0 * math.pi * radius * length * radius)
    return torques[0], torques[1]


@pytest.mark.parametrize(('r1', 'r2', 'length', 'mu', 'omega'), [
    (0.010, 0.011, 0.012, 194.0, 3.0),
    (0.006, 0.009, 0.020, 970.0, 0.7),
    (0.020, 0.0205, 0.005, 485.0, 12.0),
])
def test_eq26_matches_couette_flow(r1: float, r2: float, length: float, mu: float, omega: float) -> None:
    c_t = design_damping(r1, r2, length, mu)
    inner, outer = _couette_torque(r1, r2, length, mu, omega)
    assert inner == pytest.approx(outer, rel=1e-6)  # steady flow: the same torque at every radius
    assert c_t * omega == pytest.approx(inner, rel=1e-6)
    closed = 4.0 * math.pi * mu * length * omega * r1 ** 2 * r2 ** 2 / (r2 ** 2 - r1 ** 2)
    assert c_t * omega == pytest.approx(closed, rel=1e-12)
    # The printed eq. (26) has the denominator reversed: same magnitude, wrong sign.
    printed = 4.0 * math.pi * length * mu / (1.0 / r2 ** 2 - 1.0 / r1 ** 2)
    assert printed < 0.0 < c_t
    assert c_t == pytest.approx(-printed, rel=1e-12)


def test_eq26_scaling_laws() -> None:
    base = design_damping(0.01, 0.012, 0.01, 200.0)
    assert design_damping(0.01, 0.012, 0.01, 600.0) == pytest.approx(3.0 * base, rel=1e-12)
    assert design_damping(0.01, 0.012, 0.025, 200.0) == pytest.approx(2.5 * base, rel=1e-12)
    # Narrow gap h: plane Couette flow, c_t -> 2 pi mu L r^3 / h.
    r, h = 0.01, 1e-6
    assert design_damping(r, r + h, 0.01, 200.0) == pytest.approx(
        2.0 * math.pi * 200.0 * 0.01 * r ** 3 / h, rel=1e-3)
    # A wider gap damps less.
    assert design_damping(0.01, 0.015, 0.01, 200.0) < design_damping(0.01, 0.012, 0.01, 200.0)


def test_dynamic_viscosity_from_cst() -> None:
    assert dynamic_viscosity(1_000_000.0, 970.0) == pytest.approx(970.0)
    assert dynamic_viscosity(1.0, 1000.0) == pytest.approx(1e-3)  # water-like: 1 cSt, 1 mPa s
    with pytest.raises(ValueError, match='density'):
        dynamic_viscosity(1000.0, 0.0)
    with pytest.raises(ValueError, match='kinematic_viscosity_cst'):
        dynamic_viscosity(math.nan, 970.0)


@pytest.mark.parametrize(('kwargs', 'name'), [
    ({'inner_radius': 0.0}, 'inner_radius'),
    ({'inner_radius': -0.01}, 'inner_radius'),
    ({'outer_radius': math.inf}, 'outer_radius'),
    ({'length': math.nan}, 'length'),
    ({'viscosity': -1.0}, 'viscosity'),
    ({'viscosity': 'thick'}, 'viscosity'),
    ({'inner_radius': 0.012}, 'inner_radius'),  # inner == outer
    ({'inner_radius': 0.02}, 'inner_radius'),  # inner > outer
])
def test_design_rejects_bad_input_naming_the_parameter(kwargs: dict[str, object], name: str) -> None:
    args: dict[str, object] = {'inner_radius': 0.01, 'outer_radius': 0.012, 'length': 0.01,
                               'viscosity': 200.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        design_damping(**args)  # type: ignore[arg-type]


# ---------------------------------------------------------------------------------------------
# Free-vibration identification
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize('oil', ['200k', '500k', '1M'])
def test_identify_recovers_table_ii_oils(oil: str) -> None:
    # 1 % noise: the 1M oil (damping ratio 0.75) rings down within ~0.15 s, so c_t's
    # statistical error at 20 kHz is ~0.6 % (~0.9 % at 10 kHz, ~3 % at 1 kHz).
    row = OILS[oil]
    t, y = _decay(oil, rate_hz=20_000.0, seed=11)
    fit = identify_free_vibration(t, y, TABLE_II_K_T)
    c_t_true = _c_over_k(row) * TABLE_II_K_T
    err = (fit.c_t - c_t_true) / c_t_true
    print(f'{oil}: c_t {fit.c_t:.5f} +/- {fit.c_t_std:.5f} vs {c_t_true:.5f} ({100 * err:+.2f} %), '
          f'w_n {fit.natural_frequency:.3f}, c/2I {fit.decay_rate:.3f}, R^2 {fit.r_squared:.4f}')
    assert abs(err) < 0.02
    assert abs(fit.c_t - c_t_true) < 4.0 * fit.c_t_std  # the reported 1-sigma is honest
    assert fit.c_t_std < 0.01 * c_t_true
    assert fit.natural_frequency == pytest.approx(row.natural_frequency, rel=0.01)
    assert fit.decay_rate == pytest.approx(row.decay_rate, rel=0.02)
    assert fit.c_over_k == pytest.approx(fit.c_t / TABLE_II_K_T, rel=1e-12)
    assert fit.r_squared > 0.98
    assert fit.residual_rms == pytest.approx(0.01 * 0.2, rel=0.05)  # the injected noise level
    assert fit.offset == pytest.approx(0.01, abs=5e-4)


def test_identify_uncertainty_matches_scatter_over_seeds() -> None:
    row = OILS['500k']
    c_t_true = _c_over_k(row) * TABLE_II_K_T
    errors, stds = [], []
    for seed in range(40):
        t, y = _decay('500k', rate_hz=1000.0, seed=100 + seed)
        fit = identify_free_vibration(t, y, TABLE_II_K_T)
        errors.append(fit.c_t - c_t_true)
        stds.append(fit.c_t_std)
    scatter = float(np.std(errors, ddof=1))
    reported = float(np.mean(stds))
    assert 0.7 < scatter / reported < 1.4
    assert abs(float(np.mean(errors))) < 3.0 * scatter / math.sqrt(len(errors))  # no bias beyond noise


def test_identify_handles_uneven_sampling_and_time_offset() -> None:
    rng = np.random.default_rng(5)
    row = OILS['200k']
    wd = math.sqrt(row.natural_frequency ** 2 - row.decay_rate ** 2)
    t = np.sort(rng.uniform(0.0, 0.5, 3000))
    y = damped_oscillation(t, -0.3, row.decay_rate, wd, 2.0, -0.05) + rng.normal(0.0, 0.001, t.size)
    fit = identify_free_vibration(t + 42.0, y, 3.5)
    assert fit.c_t == pytest.approx(_c_over_k(row) * 3.5, rel=0.01)
    assert fit.offset == pytest.approx(-0.05, abs=1e-3)


def test_identify_lightly_damped_long_record() -> None:
    t = np.arange(0.0, 10.0, 2e-3)
    wn, s = 20.0, 0.3
    y = damped_oscillation(t, 0.1, s, math.sqrt(wn ** 2 - s ** 2), 1.0) + np.random.default_rng(2).normal(
        0.0, 0.001, t.size)
    fit = identify_free_vibration(t, y, 7.0)
    assert fit.c_over_k == pytest.approx(2.0 * s / wn ** 2, rel=0.02)
    assert fit.cycles == pytest.approx(wn * 10.0 / (2.0 * math.pi), rel=0.01)


def _rejection_cases() -> dict[str, tuple[np.ndarray, np.ndarray, str]]:
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 0.4, 1e-3)
    short = t[:100]
    t_back = t.copy()
    t_back[50] = t_back[49]
    nan = damped_oscillation(t, 0.2, 20.0, 50.0)
    nan[7] = math.nan
    return {
        'pure sine': (t, 0.2 * np.sin(50.0 * t), 'does not decay'),
        'noisy sine': (t, 0.2 * np.sin(50.0 * t + 1.0) + rng.normal(0, 0.002, t.size), 'does not decay'),
        'noise': (t, rng.normal(0.0, 0.1, t.size), 'poor damped-oscillator fit'),
        'growing': (t, damped_oscillation(t, 0.2, -5.0, 50.0) + rng.normal(0, 0.002, t.size), 'grows'),
        'under 1.5 cycles': (short, damped_oscillation(short, 0.2, 5.0, 50.0), 'fewer than 1.5'),
        'overdamped': (t, 0.2 * np.exp(-30.0 * t) - 0.1 * np.exp(-80.0 * t), 'fewer than 1.5'),
        'constant': (t, np.full(t.size, 0.3), 'constant'),
        'non-finite': (t, nan, 'non-finite'),
        'too few samples': (t[:10], damped_oscillation(t[:10], 0.2, 5.0, 50.0), 'too few samples'),
        'time not increasing': (t_back, damped_oscillation(t, 0.2, 20.0, 50.0), 'strictly increasing'),
        'length mismatch': (t, damped_oscillation(t[:-1], 0.2, 20.0, 50.0), 'same length'),
    }


@pytest.mark.parametrize('case', list(_rejection_cases()))
def test_identify_rejects_non_decays(case: str) -> None:
    t, y, reason = _rejection_cases()[case]
    with pytest.raises(DamperError, match=reason) as info:
        identify_free_vibration(t, y, 7.0)
    assert isinstance(info.value, ValueError)
    assert '\n' not in str(info.value)


def test_identify_rejects_bad_k_t() -> None:
    t, y = _decay('500k', rate_hz=1000.0)
    for k_t in (0.0, -7.0, math.inf):
        with pytest.raises(ValueError, match='k_t'):
            identify_free_vibration(t, y, k_t)


# ---------------------------------------------------------------------------------------------
# CSV reader
# ---------------------------------------------------------------------------------------------

def test_read_decay_csv_round_trip(tmp_path: Path) -> None:
    t, y = _decay('1M', rate_hz=1000.0)
    path = _write_csv(tmp_path / 'decay.csv', t, y)
    t2, y2 = read_decay_csv(path)
    np.testing.assert_allclose(t2, t, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(y2, y, rtol=1e-8, atol=1e-12)
    # No header and blank lines: still read.
    bare = tmp_path / 'bare.csv'
    bare.write_text('0.0,0.1\n\n0.001,0.09\n0.002,0.08\n')
    t3, y3 = read_decay_csv(str(bare))
    assert t3.tolist() == [0.0, 0.001, 0.002]
    assert y3.tolist() == [0.1, 0.09, 0.08]


@pytest.mark.parametrize(('content', 'reason'), [
    (None, 'no such file'),
    ('', 'empty file'),
    ('\n\n', 'empty file'),
    ('time_s,angle_rad\n', 'no data rows'),
    ('time_s,angle_rad,extra\n0,1,2\n', 'line 1: expected 2 columns'),
    ('time_s,angle_rad\n0,0.1\n0.001,0.2,3\n', 'line 3: expected 2 columns'),
    ('time_s,angle_rad\n0,0.1\n0.001\n', 'line 3: expected 2 columns'),
    ('time_s,angle_rad\n0,0.1\n0.001,0.2\n0.002,abc\n', 'line 4: non-numeric'),
])
def test_read_decay_csv_errors_name_the_file(tmp_path: Path, content: str | None, reason: str) -> None:
    path = tmp_path / 'bad.csv'
    if content is not None:
        path.write_text(content)
    with pytest.raises(ValueError, match=reason) as info:
        read_decay_csv(path)
    assert str(path) in str(info.value)
    assert '\n' not in str(info.value)


def test_read_decay_csv_directory(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match='directory'):
        read_decay_csv(tmp_path)


# ---------------------------------------------------------------------------------------------
# CLI
# ---------------------------------------------------------------------------------------------

def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = cli_main(argv)
    except SystemExit as exc:  # argparse errors
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_design_json_and_table(capsys: pytest.CaptureFixture[str]) -> None:
    geometry = ['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '0.012']
    code, out, _ = _run(['damper', 'design', *geometry, '--viscosity', '194', '--json'], capsys)
    assert code == 0
    data = json.loads(out)
    assert data['c_t'] == pytest.approx(design_damping(0.01, 0.011, 0.012, 194.0), rel=1e-12)
    assert (data['inner_radius'], data['outer_radius'], data['length'], data['viscosity']) == (
        0.01, 0.011, 0.012, 194.0)
    code, out, _ = _run(['damper', 'design', *geometry, '--viscosity-cst', '200000', '--density', '970',
                         '--json'], capsys)
    assert code == 0
    # 200,000 cSt x 970 kg/m^3 = 194 Pa s
    assert json.loads(out)['c_t'] == pytest.approx(data['c_t'], rel=1e-12)
    code, out, _ = _run(['damper', 'design', *geometry, '--viscosity', '194'], capsys)
    assert code == 0
    assert 'c_t (eq. 26)' in out
    assert f"{data['c_t']:.6g}" in out


@pytest.mark.parametrize(('extra', 'named'), [
    (['--inner-radius', '0.02', '--outer-radius', '0.011', '--length', '0.01', '--viscosity', '1'],
     '--inner-radius'),
    (['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '0.01', '--viscosity-cst', '1'],
     '--density'),
    (['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '0.01', '--viscosity', '1',
      '--density', '970'], '--density'),
    (['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '-3', '--viscosity', '1'], '--length'),
    (['--inner-radius', 'big', '--outer-radius', '0.011', '--length', '0.01', '--viscosity', '1'],
     '--inner-radius'),
    (['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '0.01'], '--viscosity'),
    (['--inner-radius', '0.01', '--outer-radius', '0.011', '--length', '0.01', '--viscosity', '1',
      '--viscosity-cst', '1'], '--viscosity'),
])
def test_cli_design_bad_arguments_exit_2(extra: list[str], named: str,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(['damper', 'design', *extra], capsys)
    assert code == 2
    assert out == ''
    last = err.strip().splitlines()[-1]
    assert 'error' in last
    assert named in last


def test_cli_identify_json_and_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    t, y = _decay('1M', rate_hz=20_000.0, seed=4)
    path = _write_csv(tmp_path / 'ring_down.csv', t, y)
    code, out, _ = _run(['damper', 'identify', str(path), '--k-t', '7.0', '--json'], capsys)
    assert code == 0
    data = json.loads(out)
    for key in ('natural_frequency', 'decay_rate', 'c_over_k', 'c_t'):
        assert isinstance(data[key], float)
        assert isinstance(data[f'{key}_std'], float)
        assert data[f'{key}_std'] > 0.0
    assert 0.98 < data['r_squared'] <= 1.0
    assert data['c_t'] == pytest.approx(DAMPER_PRESETS['1M'], rel=0.02)
    # --k-t scales c_t and leaves c/k alone; the default is Table II's 7.0.
    code, out, _ = _run(['damper', 'identify', str(path), '--k-t', '3.5', '--json'], capsys)
    half = json.loads(out)
    assert half['c_over_k'] == pytest.approx(data['c_over_k'], rel=1e-9)
    assert half['c_t'] == pytest.approx(data['c_t'] / 2.0, rel=1e-9)
    code, out, _ = _run(['damper', 'identify', str(path)], capsys)
    assert code == 0
    assert 'c_t' in out and 'N m s/rad' in out and 'R^2' in out
    assert f"{data['c_t']:.5g}" in out


def test_cli_table(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(['damper', 'table', '--json'], capsys)
    assert code == 0
    data = json.loads(out)
    assert data['presets'] == DAMPER_PRESETS
    assert [round(oil['c_t_recomputed'], 3) for oil in data['oils']] == [0.070, 0.104, 0.167]
    code, out, _ = _run(['damper', 'table'], capsys)
    assert code == 0 and '0.1674' in out


@pytest.mark.parametrize('kind', ['sine', 'noise'])
def test_cli_identify_rejects_non_decay_file(kind: str, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    t = np.arange(0.0, 0.5, 1e-3)
    y = 0.2 * np.sin(45.0 * t) if kind == 'sine' else np.random.default_rng(9).normal(0, 0.1, t.size)
    path = _write_csv(tmp_path / f'{kind}.csv', t, y)
    code, out, err = _run(['damper', 'identify', str(path), '--json'], capsys)
    assert code == 2
    assert out == ''
    lines = err.strip().splitlines()
    assert len(lines) == 1
    assert str(path) in lines[0] and 'not a free-vibration decay' in lines[0]


def test_cli_identify_missing_file_and_bad_k_t(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / 'missing.csv'
    code, _, err = _run(['damper', 'identify', str(missing)], capsys)
    assert code == 2
    assert err.strip().splitlines() == [f'tdrslip damper: error: {missing}: no such file']
    code, _, err = _run(['damper', 'identify', str(missing), '--k-t', '0'], capsys)
    assert code == 2
    assert '--k-t' in err.strip().splitlines()[-1]


def test_installed_entry_point_rejects_pure_sine(tmp_path: Path) -> None:
    """The real ``tdrslip`` console script: exit 2, one line on stderr naming the file."""
    exe = Path(sys.executable).parent / 'tdrslip'
    if not exe.exists():
        pytest.skip(f'{exe} not installed (pip install -e .)')
    t = np.arange(0.0, 0.5, 1e-3)
    path = _write_csv(tmp_path / 'sine.csv', t, 0.2 * np.sin(45.0 * t))
    proc = subprocess.run([str(exe), 'damper', 'identify', str(path)], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 2
    assert proc.stdout == ''
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith('tdrslip damper: error: ') and str(path) in lines[0]
    good = _write_csv(tmp_path / 'decay.csv', *_decay('500k', rate_hz=5000.0, seed=8))
    proc = subprocess.run([str(exe), 'damper', 'identify', str(good), '--json'], capture_output=True,
                          text=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)['c_t'] == pytest.approx(DAMPER_PRESETS['500k'], rel=0.02)
