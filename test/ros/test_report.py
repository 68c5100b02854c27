"""Findings verdicts on hand-built atlases, the report end to end on a small computed atlas,
and ``tdrslip report`` on bad input."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from tdrslip_core.experiments.findings import (
    NOT_REPRODUCED,
    NOT_TESTABLE,
    PARTLY,
    REPRODUCED,
    VERDICTS,
    compute_findings,
    conclusion_more_stable,
    conclusion_reverse_rotation,
    finding_i,
    finding_ii,
    finding_iii,
    finding_iv,
    spearman,
    trend,
)
from tdrslip_core.maps.atlas import Atlas, AtlasPoint, AtlasSpec, assemble, compute_cell
from tdrslip_ros.cli import main as cli_main
from tdrslip_ros.reporting.atlas_report import FIGURES, return_map_data, write_report

EIG = {'asymptotically stable': (0.5 + 0.2j, 0.5 - 0.2j), 'marginally stable': (1.0 + 0j, 0.4 + 0j),
       'unstable': (1.6 + 0j, 0.3 + 0j)}
A, M, U = 'asymptotically stable', 'marginally stable', 'unstable'


def pt(kind: str, c: float, tau: float, beta_deg: float, v: float, alpha_deg: float, stability: str = A,
       reverse: bool = False) -> AtlasPoint:
    return AtlasPoint(kind=kind, c=c, tau=tau, beta=math.radians(beta_deg), v=v,
                      alpha=math.radians(alpha_deg), eigenvalues=EIG[stability], stability=stability,
                      residual=1e-12, stance_time=0.3, flight_time=0.2, period=0.5, duty_factor=0.6,
                      flight_fraction=0.4, average_speed=v, stride_length=0.5 * v, peak_friction=0.5,
                      reverse_rotation=reverse)


def spec(c: tuple[float, ...] = (0.25, 1.0), tau: tuple[float, ...] = (0.3, 0.6),
         rslip_v: tuple[float, ...] = (1.5, 2.0)) -> AtlasSpec:
    return AtlasSpec(c_values=c, tau_values=tau, beta_values=tuple(math.radians(b) for b in range(80, 86)),
                     rslip_v_values=rslip_v)


def atlas(points: list[AtlasPoint], **kw: tuple[float, ...]) -> Atlas:
    return Atlas(spec=spec(**kw), points=tuple(points))


# ----------------------------------------------------------------------------- helpers

def test_spearman_and_trend() -> None:
    assert spearman([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert spearman([1, 2, 3, 4], [4, 3, 2, 1]) == pytest.approx(-1.0)
    assert spearman([1, 2, 3, 4], [1, 3, 2, 4]) == pytest.approx(0.8)
    assert spearman([1, 2, 3], [1, 2, 2]) == pytest.approx(math.sqrt(3) / 2)  # ties averaged
    assert math.isnan(spearman([1, 2, 3], [5, 5, 5]))
    assert trend([1, 1, 2]) == 'increasing'
    assert trend([3, 1]) == 'decreasing'
    assert trend([1, 3, 2]) == 'mixed'
    assert trend([2, 2]) == 'mixed'


# ----------------------------------------------------------------------------- verdict logic

def _rows_for_i(low_c: float, high_c: float) -> list[AtlasPoint]:
    """Row high_c: stable at five landing angles, both torques; row low_c: one stable, one unstable."""
    pts = [pt('tdr', low_c, 0.3, 84, 1.5, 10), pt('tdr', low_c, 0.6, 85, 1.6, 30, U)]
    pts += [pt('tdr', high_c, tau, b, 1.0 + tau + 0.1 * (b - 80), 5 + b - 80)
            for tau in (0.3, 0.6) for b in range(81, 86)]
    return pts


def test_finding_i_holds_and_fails() -> None:
    holds = finding_i(atlas(_rows_for_i(0.25, 1.0)))
    assert holds.verdict == REPRODUCED, holds.evidence
    assert holds.numbers['stable_count'] == [1, 10]
    assert holds.numbers['stable_landing_angles'] == [1, 5]
    # The same points with the damping labels swapped: less damping now has the stable points.
    fails = finding_i(atlas(_rows_for_i(1.0, 0.25)))
    assert fails.verdict == NOT_REPRODUCED, fails.evidence
    assert fails.numbers['stable_count'] == [10, 1]


def test_finding_i_partly_and_not_testable() -> None:
    # More stable points at high damping, but at fewer landing angles.
    pts = [pt('tdr', 0.25, 0.3, b, 1.5, 10) for b in (80, 82, 84)]
    pts += [pt('tdr', 1.0, tau, b, 1.0 + tau, 8) for tau in (0.3, 0.6) for b in (83, 84)]
    pts += [pt('tdr', 1.0, 0.3, 84, 2.5, 20)]
    f = finding_i(atlas(pts))
    assert f.verdict == PARTLY, f.evidence
    assert f.numbers['holds'] == {'stable_count': True, 'stable_range': False, 'any_range': False}
    one_row = finding_i(atlas([pt('tdr', 1.0, 0.3, 84, 1.5, 10)], c=(1.0,)))
    assert one_row.verdict == NOT_TESTABLE


def test_finding_ii_flips_with_the_angles() -> None:
    tdr_low = [pt('tdr', 1.0, 0.3, b, 1.5, 5 + 0.1 * b) for b in (80, 81, 82)]
    rs_high = [pt('rslip', 0.0, 0.0, b, 2.0, 40 + 0.1 * b, M) for b in (84, 85)]
    assert finding_ii(atlas(tdr_low + rs_high)).verdict == REPRODUCED
    tdr_high = [pt('tdr', 1.0, 0.3, b, 1.5, 40 + 0.1 * b) for b in (84, 85)]
    rs_low = [pt('rslip', 0.0, 0.0, b, 2.0, 5 + 0.1 * b, M) for b in (80, 81, 82)]
    assert finding_ii(atlas(tdr_high + rs_low)).verdict == NOT_REPRODUCED
    assert finding_ii(atlas(tdr_low)).verdict == NOT_TESTABLE  # no R-SLIP points


def test_finding_iii_compares_torque_and_landing_angle_spreads() -> None:
    close = [pt('tdr', 1.0, tau, b, 1.0 + 0.5 * (b - 80) + 0.03 * tau, 5 + 2 * (b - 80) + tau)
             for tau in (0.3, 0.6) for b in range(80, 85)]
    f = finding_iii(atlas(close, c=(1.0,)))
    assert f.verdict == REPRODUCED, f.evidence
    assert f.numbers['ratio'] < 0.1
    far = [pt('tdr', 1.0, tau, b, 1.0 + 0.01 * (b - 80) + 5 * tau, 5 + 0.1 * (b - 80) + 30 * tau)
           for tau in (0.3, 0.6) for b in range(80, 85)]
    f = finding_iii(atlas(far, c=(1.0,)))
    assert f.verdict == NOT_REPRODUCED, f.evidence
    assert f.numbers['ratio'] > 10


def test_finding_iv_trend_and_matching() -> None:
    # c = 0.25: stable only at the low torque; c = 1: the count grows with torque.
    match = [pt('tdr', 0.25, 0.3, b, 1.2, 10) for b in (82, 83)]
    match += [pt('tdr', 1.0, 0.3, 84, 1.5, 8)] + [pt('tdr', 1.0, 0.6, b, 2.0, 6) for b in (82, 83, 84)]
    f = finding_iv(atlas(match))
    assert f.verdict == REPRODUCED, f.evidence
    assert f.numbers['largest_stable_tau'] == [0.3, 0.6]
    mismatch = [pt('tdr', 0.25, 0.6, b, 1.2, 10) for b in (82, 83)]
    mismatch += [pt('tdr', 1.0, 0.3, b, 2.0, 6) for b in (82, 83, 84)] + [pt('tdr', 1.0, 0.6, 84, 1.5, 8, U)]
    f = finding_iv(atlas(mismatch))
    assert f.verdict == NOT_REPRODUCED, f.evidence


def test_conclusion_reverse_rotation_flips() -> None:
    base = [pt('tdr', 1.0, 0.3, 84, 1.5, 8), pt('tdr', 1.0, 0.6, 83, 1.7, 6, U)]
    rs = [pt('rslip', 0.0, 0.0, 84, 2.0, 10, M, reverse=True), pt('rslip', 0.0, 0.0, 70, 1.5, 60, U, True)]
    assert conclusion_reverse_rotation(atlas(base + rs)).verdict == REPRODUCED
    rs_unstable_only = [pt('rslip', 0.0, 0.0, 84, 2.0, 10, M), pt('rslip', 0.0, 0.0, 70, 1.5, 60, U, True)]
    f = conclusion_reverse_rotation(atlas(base + rs_unstable_only))
    assert f.verdict == PARTLY, f.evidence
    tdr_rev = [pt('tdr', 1.0, 0.3, 84, 1.5, 8, reverse=True)]
    assert conclusion_reverse_rotation(atlas(tdr_rev + rs)).verdict == NOT_REPRODUCED


def test_conclusion_more_stable_is_normalised_per_cell() -> None:
    # 2 R-SLIP speed cells with 3 stable points each (3 per cell, 3 landing angles).
    rs = [pt('rslip', 0.0, 0.0, b, v, 10, M) for v in (1.5, 2.0) for b in (81, 82, 83)]
    # TDR-SLIP: 2 torque cells per damping row; 4 per cell at c = 1 over 4 landing angles, 1 at c = 0.25.
    rich = [pt('tdr', 1.0, tau, b, 1.0 + tau, 8) for tau in (0.3, 0.6) for b in (80, 81, 82, 83)]
    poor = [pt('tdr', 0.25, tau, 84, 1.0 + tau, 8) for tau in (0.3, 0.6)]
    f = conclusion_more_stable(atlas(rs + rich + poor))
    assert f.numbers['rslip_stable_per_cell'] == pytest.approx(3.0)
    assert f.numbers['tdr_stable_per_cell'] == pytest.approx([1.0, 4.0])
    assert f.verdict == PARTLY, f.evidence  # only the high-damping row beats R-SLIP
    rich_low = [pt('tdr', 0.25, tau, b, 1.0 + tau, 8) for tau in (0.3, 0.6) for b in (80, 81, 82, 83)]
    assert conclusion_more_stable(atlas(rs + rich + rich_low)).verdict == REPRODUCED
    assert conclusion_more_stable(atlas(rs + poor)).verdict == NOT_REPRODUCED


def test_every_finding_has_a_valid_verdict_on_an_empty_atlas() -> None:
    found = compute_findings(atlas([]))
    assert [f.id for f in found] == ['i', 'ii', 'iii', 'iv', 'C1', 'C2', 'C3', 'C4']
    assert all(f.verdict in VERDICTS for f in found)
    assert {f.id for f in found if f.verdict == NOT_TESTABLE} >= {'ii', 'iii', 'C3'}


# ----------------------------------------------------------------------------- end to end

@pytest.fixture(scope='module')
def small_atlas() -> Atlas:
    """A real (computed) atlas: 2 damping rows x 2 torques and one R-SLIP speed, 3 landing angles."""
    s = AtlasSpec(c_values=(0.5, 1.0), tau_values=(0.3, 0.6),
                  beta_values=tuple(math.radians(b) for b in (78, 84, 88)), rslip_v_values=(2.0,))
    return assemble(s, {cell.key: compute_cell(s, cell) for cell in s.cells()})


def _assert_nontrivial_png(path: Path) -> None:
    import matplotlib.image as mpimg

    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 300, img.shape
    rgb = img[..., :3]
    assert float(rgb.std()) > 0.05, f'{path.name}: nearly uniform image'
    assert float(np.mean(rgb.min(axis=2) < 0.9)) > 0.01, f'{path.name}: almost no ink'


def test_report_end_to_end(small_atlas: Atlas, tmp_path: Path) -> None:
    assert small_atlas.select(kind='tdr', stable=True), 'the small sweep should find stable fixed points'
    out = tmp_path / 'report'
    files = write_report(small_atlas, out, source='small.json', map_resolution=(60, 40))
    assert [p.name for p in files.figures] == list(FIGURES)
    for p in files.figures:
        _assert_nontrivial_png(p)
    md = files.report.read_text()
    for f in files.findings:
        assert f'| {f.id} |' in md and f.verdict in VERDICTS
    assert md.count('![') == len(FIGURES)
    for name in FIGURES:
        assert f']({name})' in md
    back = json.loads(files.findings_json.read_text())
    assert [d['id'] for d in back] == [f.id for f in files.findings]
    assert [d['verdict'] for d in back] == [f.verdict for f in files.findings]


def test_return_map_curves_pass_through_the_atlas_fixed_point(small_atlas: Atlas) -> None:
    """Fig. 3: the (b.1) line at a fixed point's touchdown angle crosses the diagonal at its
    speed, and the (b.2) curve at its landing angle crosses the diagonal at its angle."""
    fp = next(p for p in small_atlas.select(kind='tdr', c=1.0, tau=0.6, stable=True)
              if math.isclose(math.degrees(p.beta), 84))
    betas = sorted({p.beta for p in small_atlas.select(kind='tdr', c=1.0, tau=0.6)})
    data = return_map_data(small_atlas, 1.0, 0.6, betas, n_v=120, n_alpha=90)
    assert data.beta_b1 == fp.beta
    line = next(cur for cur in data.speed_curves if cur.alpha == fp.alpha)
    assert min(abs(v - fp.v) for v in line.fixed_v) < 0.01 * fp.v
    curve = next(cur for cur in data.angle_curves if cur.beta == fp.beta)
    crossings = []
    for k in range(curve.alpha_next.shape[1]):
        g = curve.alpha_next[:, k] - curve.alpha
        for j in range(g.size - 1):
            if np.isfinite(g[j]) and np.isfinite(g[j + 1]) and g[j] * g[j + 1] <= 0 and g[j] != g[j + 1]:
                da = curve.alpha[j + 1] - curve.alpha[j]
                crossings.append(curve.alpha[j] - g[j] * da / (g[j + 1] - g[j]))
    assert crossings and min(abs(a - fp.alpha) for a in crossings) < math.radians(1.0)


def test_cli_report_writes_files(small_atlas: Atlas, tmp_path: Path,
                                 capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / 'atlas.json'
    small_atlas.save(path)
    out = tmp_path / 'out'
    assert cli_main(['report', '--atlas', str(path), '--out', str(out)]) == 0
    stdout = capsys.readouterr().out
    assert 'report:' in stdout and all(f'{i}  ' in stdout for i in ('i', 'ii', 'iii', 'iv', 'C1'))
    assert (out / 'report.md').is_file() and all((out / n).is_file() for n in FIGURES)


@pytest.mark.parametrize('content', [None, '{"format": "something-else", "version": 1}', 'not json at all',
                                     '{"format": "tdrslip-atlas", "version": 99}'])
def test_cli_report_bad_atlas_exits_2_naming_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                       content: str | None) -> None:
    path = tmp_path / 'given.json'
    if content is not None:
        path.write_text(content)
    out = tmp_path / 'out'
    assert cli_main(['report', '--atlas', str(path), '--out', str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err, err
    assert not (out / 'report.md').exists()


def test_cli_report_bad_options_exit_2(small_atlas: Atlas, tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / 'atlas.json'
    small_atlas.save(path)
    blocker = tmp_path / 'file'
    blocker.write_text('x')
    assert cli_main(['report', '--atlas', str(path), '--out', str(blocker / 'sub')]) == 2
    assert str(blocker / 'sub') in capsys.readouterr().err
    assert cli_main(['report', '--atlas', str(path), '--out', str(tmp_path / 'o'), '--fig3-c', '1.0']) == 2
    assert '--fig3-tau' in capsys.readouterr().err
    assert cli_main(['report', '--atlas', str(path), '--out', str(tmp_path / 'o'), '--fig3-c', '-1',
                     '--fig3-tau', '0.3']) == 2
    assert 'c = -1.0' in capsys.readouterr().err


def test_torque_profile_section_continues_the_stable_points(small_atlas: Atlas, tmp_path: Path) -> None:
    """The report's tau_rise study: continued points are fixed points of the ramped model (by
    the scipy reference), the base row is the atlas itself, and the ramp shows in the physics."""
    from tdrslip_core.experiments.findings import torque_profile_rows, torque_profile_study
    from tdrslip_core.model.stride import simulate_stride

    study = torque_profile_study(small_atlas, (0.1, 0.25))
    assert sorted(study) == [0.0, 0.1, 0.25]
    stable = small_atlas.select(kind='tdr', stable=True)
    assert all(len(v) == len(stable) for v in study.values())
    for p, q in zip(stable, study[0.0], strict=True):
        assert q is not None and (q.v, q.alpha, q.beta) == (p.v, p.alpha, p.beta)
    continued = [q for q in study[0.25] if q is not None]
    assert len(continued) >= len(stable) // 2
    for q in continued:
        model = small_atlas.spec.model(q.c, q.tau).replace(tau_rise=0.25)
        ref = simulate_stride(model, q.beta, q.v, q.alpha, samples=0, method='reference')
        assert abs(ref.next_v - q.v) < 1e-7 and abs(ref.next_alpha - q.alpha) < 1e-7
    rows = torque_profile_rows(study)
    assert [r['tau_rise'] for r in rows] == [0.0, 0.1, 0.25]
    assert rows[0]['continued'] == rows[0]['stable'] == len(stable)
    # Less torque work early in stance: the same branch runs slower.
    assert rows[2]['median_speed_change'] < rows[1]['median_speed_change'] < 0.0
    files = write_report(small_atlas, tmp_path / 'r', map_resolution=(40, 30), tau_rises=(0.1,))
    md = files.report.read_text()
    assert '## Torque profile (tau_rise)' in md and '| 0.1 | 12 |' in md
    back = json.loads((tmp_path / 'r' / 'torque_profile.json').read_text())
    assert [r['tau_rise'] for r in back['rows']] == [0.0, 0.1]
    none = write_report(small_atlas, tmp_path / 'n', map_resolution=(40, 30), tau_rises=())
    assert '## Torque profile' not in none.report.read_text()
