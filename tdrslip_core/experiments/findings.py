"""The paper's findings (Section II (i)-(iv)) and conclusions (Sections IV-V), tested on an atlas.

Each ``Finding`` carries the paper's statement, the numbers computed from the atlas, a
one-paragraph evidence text built from those numbers, how the verdict is decided, and the
verdict itself: 'reproduced', 'partly reproduced', 'not reproduced', or 'not testable'
(the atlas lacks the cells the finding needs). Nothing here is asserted: every verdict
follows from rules stated in ``method`` applied to the atlas.

Conventions: a fixed point is *stable* when asymptotically or marginally stable (eq. 13;
R-SLIP's energy eigenvalue is 1, so its best points are marginal). A *trend* over damping
(or torque) values is *increasing* when the sequence never decreases and its last value
exceeds its first. Angles are reported in degrees; speeds are dimensionless.
"""

from __future__ import annotations

import itertools
import math
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tdrslip_core.maps.atlas import Atlas, AtlasPoint

REPRODUCED = 'reproduced'
PARTLY = 'partly reproduced'
NOT_REPRODUCED = 'not reproduced'
NOT_TESTABLE = 'not testable'
VERDICTS = (REPRODUCED, PARTLY, NOT_REPRODUCED, NOT_TESTABLE)


@dataclass(frozen=True)
class Finding:
    """One claim of the paper checked against an atlas."""

    id: str
    statement: str
    evidence: str
    verdict: str
    numbers: dict[str, Any] = field(default_factory=dict)
    method: str = ''


# ----------------------------------------------------------------------------- helpers

def _deg(x: float) -> float:
    return math.degrees(x)


def _ranks(x: Sequence[float]) -> np.ndarray[Any, np.dtype[np.float64]]:
    """Ranks 1..n with ties averaged."""
    a = np.asarray(x, dtype=np.float64)
    order = np.argsort(a, kind='mergesort')
    ranks = np.empty(a.size, dtype=np.float64)
    i = 0
    while i < a.size:
        j = i
        while j + 1 < a.size and a[order[j + 1]] == a[order[i]]:
            j += 1
        ranks[order[i:j + 1]] = 0.5 * (i + j) + 1.0
        i = j + 1
    return ranks


def spearman(x: Sequence[float], y: Sequence[float]) -> float:
    """Spearman rank correlation; nan when either sequence is constant or shorter than 2."""
    if len(x) != len(y):
        msg = f'spearman: x has {len(x)} values, y has {len(y)}'
        raise ValueError(msg)
    if len(x) < 2:
        return math.nan
    rx, ry = _ranks(x), _ranks(y)
    sx, sy = float(np.std(rx)), float(np.std(ry))
    if sx == 0.0 or sy == 0.0:
        return math.nan
    return float(np.mean((rx - rx.mean()) * (ry - ry.mean())) / (sx * sy))


def trend(values: Sequence[float]) -> str:
    """'increasing' (never decreases, last > first), 'decreasing' (mirror), else 'mixed'."""
    if len(values) < 2:
        return 'mixed'
    d = np.diff(np.asarray(values, dtype=np.float64))
    if np.all(d >= 0) and values[-1] > values[0]:
        return 'increasing'
    if np.all(d <= 0) and values[-1] < values[0]:
        return 'decreasing'
    return 'mixed'


def _verdict(holds: Sequence[bool]) -> str:
    if all(holds):
        return REPRODUCED
    if any(holds):
        return PARTLY
    return NOT_REPRODUCED


def _fmt(x: float, nd: int = 2) -> str:
    if isinstance(x, float) and math.isnan(x):
        return 'n/a'
    return f'{x:.{nd}f}'


def _seq(values: Iterable[float], nd: int = 2) -> str:
    return ', '.join(_fmt(float(v), nd) for v in values)


def _beta_step_deg(atlas: Atlas) -> float:
    b = sorted(atlas.spec.beta_values)
    return _deg(min(np.diff(b))) if len(b) > 1 else 0.0


def _tdr_c_values(atlas: Atlas) -> list[float]:
    """Damping rows of the sweep that hold TDR-SLIP cells (c > 0 or tau > 0)."""
    return sorted({cell.c for cell in atlas.spec.cells() if cell.kind == 'tdr'})


def _tdr_tau_values(atlas: Atlas, c: float) -> list[float]:
    return sorted({cell.tau for cell in atlas.spec.cells() if cell.kind == 'tdr' and cell.c == c})


def _n_rslip_cells(atlas: Atlas) -> int:
    return sum(1 for cell in atlas.spec.cells() if cell.kind == 'rslip')


def _beta_set(points: Iterable[AtlasPoint]) -> list[float]:
    return sorted({p.beta for p in points})


def _range_text(betas: Sequence[float]) -> str:
    if not betas:
        return 'none'
    return f'{_deg(min(betas)):.0f}-{_deg(max(betas)):.0f} deg'


def _quantiles(x: Sequence[float]) -> list[float]:
    return [float(q) for q in np.percentile(np.asarray(x, dtype=np.float64), [25, 50, 75])]


def _prob_less(x: Sequence[float], y: Sequence[float]) -> float:
    """P(X < Y) for X from x, Y from y, ties counted half (common-language effect size)."""
    a = np.asarray(x, dtype=np.float64)[:, None]
    b = np.asarray(y, dtype=np.float64)[None, :]
    return float(np.mean((a < b) + 0.5 * (a == b)))


def _best_per_key(points: Iterable[AtlasPoint]) -> dict[tuple[float, float, float], AtlasPoint]:
    """The most robust (largest stability margin) point per (c, tau, beta)."""
    best: dict[tuple[float, float, float], AtlasPoint] = {}
    for p in points:
        key = (p.c, p.tau, p.beta)
        if key not in best or p.stability_margin > best[key].stability_margin:
            best[key] = p
    return best


# ----------------------------------------------------------------------------- findings

def finding_i(atlas: Atlas) -> Finding:
    statement = ('(i) As damping increases, the number of stable fixed points increases and fixed '
                 'points exist over a wider range of landing angles.')
    method = ('Per damping row c (summed over all torques): number of stable fixed points; number of '
              'grid landing angles with a stable fixed point; number with any fixed point. Each '
              'sub-claim holds when its sequence over c is increasing (never decreases, last > first). '
              'All three hold: reproduced; some: partly; none: not reproduced.')
    cs = _tdr_c_values(atlas)
    if len(cs) < 2:
        return Finding('i', statement, f'needs >= 2 damping rows, the atlas has {len(cs)}.',
                       NOT_TESTABLE, {'c': cs}, method)
    n_stable = [len(atlas.select(kind='tdr', c=c, stable=True)) for c in cs]
    b_stable = [_beta_set(atlas.select(kind='tdr', c=c, stable=True)) for c in cs]
    b_all = [_beta_set(atlas.select(kind='tdr', c=c)) for c in cs]
    cov_stable = [len(b) for b in b_stable]
    cov_all = [len(b) for b in b_all]
    holds = [trend(n_stable) == 'increasing', trend(cov_stable) == 'increasing',
             trend(cov_all) == 'increasing']
    step = _beta_step_deg(atlas)
    edge = _deg(max(atlas.spec.beta_values))
    at_edge = any(b and abs(_deg(max(b)) - edge) < 1e-9 for b in b_stable)
    ev = (f'c = {_seq(cs)}: stable fixed points {", ".join(map(str, n_stable))} '
          f'(Spearman {_fmt(spearman(cs, n_stable))}); landing angles with a stable point '
          f'{", ".join(map(str, cov_stable))} of {len(atlas.spec.beta_values)} '
          f'(step {step:.1f} deg; ranges {"; ".join(_range_text(b) for b in b_stable)}); '
          f'with any fixed point {", ".join(map(str, cov_all))} '
          f'(ranges {"; ".join(_range_text(b) for b in b_all)}).')
    if at_edge:
        ev += f' Ranges reach the grid edge {edge:.0f} deg, so their upper ends are truncated.'
    if not holds[2] and (holds[0] or holds[1]):
        i_max = int(np.argmax(cov_all[:-1]))
        row = atlas.select(kind='tdr', c=cs[i_max])
        n_unst = sum(not p.is_stable for p in row)
        ev += (f' The range of all fixed points does not grow steadily: at c = {cs[i_max]:g} fixed points '
               f'cover {cov_all[i_max]} landing angles, but {n_unst} of its {len(row)} fixed points are '
               f'unstable.')
    numbers = {'c': cs, 'stable_count': n_stable, 'stable_landing_angles': cov_stable,
               'any_landing_angles': cov_all,
               'stable_beta_range_deg': [[_deg(min(b)), _deg(max(b))] if b else None for b in b_stable],
               'spearman_stable_count': spearman(cs, n_stable),
               'holds': {'stable_count': holds[0], 'stable_range': holds[1], 'any_range': holds[2]}}
    return Finding('i', statement, ev, _verdict(holds), numbers, method)


def finding_ii(atlas: Atlas) -> Finding:
    statement = ('(ii) TDR-SLIP fixed points lie at smaller touchdown angles alpha and landing angles '
                 'beta than R-SLIP fixed points (no jumping gait).')
    method = ('All fixed points of each model over the same landing-angle grid: medians and quartiles '
              'of alpha and beta, and P(TDR < R-SLIP) over all pairs. Sub-claims: median alpha smaller; '
              'median beta smaller. Both: reproduced; one: partly; none: not reproduced. Stable-only '
              'numbers are reported alongside.')
    tdr = atlas.select(kind='tdr')
    rs = atlas.select(kind='rslip')
    if not tdr or not rs:
        return Finding('ii', statement, f'needs fixed points of both models ({len(tdr)} TDR-SLIP, '
                       f'{len(rs)} R-SLIP).', NOT_TESTABLE, {}, method)
    numbers: dict[str, Any] = {}
    for name, sel in (('all', lambda p: True), ('stable', lambda p: p.is_stable)):
        t = [p for p in tdr if sel(p)]
        r = [p for p in rs if sel(p)]
        if not t or not r:
            continue
        d: dict[str, Any] = {'n_tdr': len(t), 'n_rslip': len(r)}
        for var in ('alpha', 'beta'):
            xt = [_deg(getattr(p, var)) for p in t]
            xr = [_deg(getattr(p, var)) for p in r]
            d[var] = {'tdr_quartiles_deg': _quantiles(xt), 'rslip_quartiles_deg': _quantiles(xr),
                      'p_tdr_less': _prob_less(xt, xr)}
        d['alpha_over_45_tdr'] = float(np.mean([p.alpha > math.radians(45) for p in t]))
        d['alpha_over_45_rslip'] = float(np.mean([p.alpha > math.radians(45) for p in r]))
        numbers[name] = d
    a = numbers['all']
    holds = [a['alpha']['tdr_quartiles_deg'][1] < a['alpha']['rslip_quartiles_deg'][1],
             a['beta']['tdr_quartiles_deg'][1] < a['beta']['rslip_quartiles_deg'][1]]

    def q(v: list[float]) -> str:
        return f'{v[1]:.1f} [{v[0]:.1f}, {v[2]:.1f}]'

    ev = (f'Median [quartiles], all fixed points ({a["n_tdr"]} TDR-SLIP vs {a["n_rslip"]} R-SLIP): '
          f'alpha {q(a["alpha"]["tdr_quartiles_deg"])} vs {q(a["alpha"]["rslip_quartiles_deg"])} deg '
          f'(P(TDR < R-SLIP) {a["alpha"]["p_tdr_less"]:.2f}); beta {q(a["beta"]["tdr_quartiles_deg"])} vs '
          f'{q(a["beta"]["rslip_quartiles_deg"])} deg (P {a["beta"]["p_tdr_less"]:.2f}); alpha > 45 deg '
          f'(hopping-like) {100 * a["alpha_over_45_tdr"]:.0f} % vs {100 * a["alpha_over_45_rslip"]:.0f} %.')
    if 'stable' in numbers:
        s = numbers['stable']
        ev += (f' Stable only: alpha {s["alpha"]["tdr_quartiles_deg"][1]:.1f} vs '
               f'{s["alpha"]["rslip_quartiles_deg"][1]:.1f}, beta {s["beta"]["tdr_quartiles_deg"][1]:.1f} vs '
               f'{s["beta"]["rslip_quartiles_deg"][1]:.1f} deg.')
    if holds[0] and not holds[1]:
        b_min = min(p.beta for p in tdr)
        low = [p for p in rs if p.beta < b_min]
        ev += (f' The touchdown-angle part holds, the landing-angle part does not: {len(low)} R-SLIP fixed '
               f'points lie below the smallest TDR-SLIP landing angle ({_deg(b_min):.0f} deg)')
        if low:
            ev += (f', with median alpha {float(np.median([_deg(p.alpha) for p in low])):.0f} deg '
                   f'(steep, hopping-like touchdowns)')
        ev += '.'
    numbers['holds'] = {'alpha_smaller': holds[0], 'beta_smaller': holds[1]}
    return Finding('ii', statement, ev, _verdict(holds), numbers, method)


def finding_iii(atlas: Atlas) -> Finding:
    statement = ('(iii) Fixed points for different torques lie close together, so the torque needs no '
                 'strict control.')
    method = ('Stable fixed points (the most robust one per (c, tau, beta)). Torque spread: at fixed '
              '(c, beta), the range of v and of alpha across the torques that have a stable point; '
              'landing-angle spread: at fixed (c, tau), the range across landing angles; medians over '
              'all groups with >= 2 members. r = max(torque/landing-angle spread ratio for v, for alpha): '
              'r <= 0.5 reproduced; 0.5 < r < 1 partly; r >= 1 not reproduced. The median change per '
              'neighbouring torque step is reported as well.')
    best = _best_per_key(atlas.select(kind='tdr', stable=True))
    by_cb: dict[tuple[float, float], list[AtlasPoint]] = defaultdict(list)
    by_ct: dict[tuple[float, float], list[AtlasPoint]] = defaultdict(list)
    for p in best.values():
        by_cb[(p.c, p.beta)].append(p)
        by_ct[(p.c, p.tau)].append(p)
    tau_groups = [g for g in by_cb.values() if len(g) >= 2]
    beta_groups = [g for g in by_ct.values() if len(g) >= 2]
    if not tau_groups or not beta_groups:
        return Finding('iii', statement, f'needs stable fixed points at >= 2 torques for one (c, beta) '
                       f'and >= 2 landing angles for one (c, tau); groups: {len(tau_groups)}, '
                       f'{len(beta_groups)}.', NOT_TESTABLE, {}, method)

    def spreads(groups: list[list[AtlasPoint]]) -> tuple[float, float]:
        sv = float(np.median([np.ptp([p.v for p in g]) for g in groups]))
        sa = float(np.median([_deg(float(np.ptp([p.alpha for p in g]))) for g in groups]))
        return sv, sa

    tv, ta = spreads(tau_groups)
    bv, ba = spreads(beta_groups)
    rv = tv / bv if bv > 0 else math.inf
    ra = ta / ba if ba > 0 else math.inf
    r = max(rv, ra)
    # Neighbouring torque steps at the same (c, beta).
    dv_step: list[float] = []
    da_step: list[float] = []
    dtau: list[float] = []
    for c in _tdr_c_values(atlas):
        taus = _tdr_tau_values(atlas, c)
        for t0, t1 in itertools.pairwise(taus):
            for beta in atlas.spec.beta_values:
                p0, p1 = best.get((c, t0, beta)), best.get((c, t1, beta))
                if p0 is not None and p1 is not None:
                    dv_step.append(abs(p1.v - p0.v))
                    da_step.append(_deg(abs(p1.alpha - p0.alpha)))
                    dtau.append(t1 - t0)
    verdict = REPRODUCED if r <= 0.5 else PARTLY if r < 1.0 else NOT_REPRODUCED
    ev = (f'Median spread across torques at fixed (c, beta) ({len(tau_groups)} groups): v {tv:.2f}, '
          f'alpha {ta:.1f} deg; across landing angles at fixed (c, tau) ({len(beta_groups)} groups): '
          f'v {bv:.2f}, alpha {ba:.1f} deg; ratios v {rv:.2f}, alpha {ra:.2f}.')
    if dv_step:
        ev += (f' One torque step (median dtau {float(np.median(dtau)):.2f}) moves the fixed point by '
               f'median |dv| {float(np.median(dv_step)):.2f}, |dalpha| {float(np.median(da_step)):.1f} deg '
               f'({len(dv_step)} pairs).')
    rho_v = [spearman([p.tau for p in g], [p.v for p in g]) for g in tau_groups if len(g) >= 3]
    rho_v = [x for x in rho_v if not math.isnan(x)]
    rho_v_med = float(np.median(rho_v)) if rho_v else math.nan
    if verdict != REPRODUCED:
        ev += ' Torque moves the fixed point about as much as the landing angle does'
        if rho_v and rho_v_med > 0.5:
            ev += (f': at fixed damping and landing angle the touchdown speed grows with torque (median '
                   f'Spearman {rho_v_med:.2f} over {len(rho_v)} groups), so torque sets the running speed '
                   f'rather than being a loosely controlled input')
        ev += '.'
    numbers = {'tau_spread_v': tv, 'tau_spread_alpha_deg': ta, 'beta_spread_v': bv,
               'beta_spread_alpha_deg': ba, 'ratio_v': rv, 'ratio_alpha': ra, 'ratio': r,
               'tau_groups': len(tau_groups), 'beta_groups': len(beta_groups), 'spearman_v_tau': rho_v_med,
               'step_dv_median': float(np.median(dv_step)) if dv_step else math.nan,
               'step_dalpha_deg_median': float(np.median(da_step)) if da_step else math.nan}
    return Finding('iii', statement, ev, verdict, numbers, method)


def _stable_counts_by_tau(atlas: Atlas, c: float) -> tuple[list[float], list[int]]:
    taus = _tdr_tau_values(atlas, c)
    return taus, [len(atlas.select(kind='tdr', c=c, tau=t, stable=True)) for t in taus]


def finding_iv(atlas: Atlas) -> Finding:
    statement = ('(iv) Torque and damping must match: as damping increases, the number of stable fixed '
                 'points increases with torque.')
    method = ('Per damping row: stable count at each swept torque and its Spearman correlation rho with '
              'torque. Sub-claim A (the trend): rho > 0 at the highest damping and rho there exceeds rho '
              'at the lowest damping. Sub-claim B (matching): the largest torque with a stable fixed '
              'point increases with damping (never decreases, last > first). Both: reproduced; one: '
              'partly; none: not reproduced.')
    cs = [c for c in _tdr_c_values(atlas) if len(_tdr_tau_values(atlas, c)) >= 2]
    if len(cs) < 2:
        return Finding('iv', statement, f'needs >= 2 damping rows with >= 2 torques each; the atlas has '
                       f'{len(cs)}.', NOT_TESTABLE, {'c': cs}, method)
    rows = {c: _stable_counts_by_tau(atlas, c) for c in cs}
    rho = [spearman(rows[c][0], rows[c][1]) for c in cs]
    tau_max = [max((t for t, n in zip(*rows[c], strict=True) if n > 0), default=math.nan) for c in cs]
    mean_tau = [float(np.average(rows[c][0], weights=rows[c][1])) if sum(rows[c][1]) else math.nan
                for c in cs]
    peak_tau = [rows[c][0][int(np.argmax(rows[c][1]))] if sum(rows[c][1]) else math.nan for c in cs]
    rho_hi = rho[-1] if not math.isnan(rho[-1]) else 0.0
    rho_lo = rho[0] if not math.isnan(rho[0]) else 0.0
    a_holds = rho_hi > 0.0 and rho_hi > rho_lo
    tm = [t if not math.isnan(t) else -1.0 for t in tau_max]  # no stable point: below any torque
    b_holds = trend(tm) == 'increasing' and tm[-1] >= 0.0
    tau_edge = max(max(rows[c][0]) for c in cs)
    same_taus = all(rows[c][0] == rows[cs[0]][0] for c in cs)
    counts_txt = '; '.join(f'c {c:g}: {" ".join(map(str, rows[c][1]))}'
                           + ('' if same_taus else f' (tau {_seq(rows[c][0], 1)})') for c in cs)
    head = f' ({_seq(rows[cs[0]][0], 1)})' if same_taus else ''
    ev = (f'Stable count per torque{head}: {counts_txt}. Spearman rho(tau, count) '
          f'per c: {_seq(rho)}; torque with most stable points: {_seq(peak_tau, 1)}; count-weighted mean '
          f'torque: {_seq(mean_tau)}; largest torque with a stable point: {_seq(tau_max, 1)}.')
    if any(t == tau_edge for t in tau_max):
        ev += f' The largest torque swept is {tau_edge:g}, so that bound is truncated.'
    if b_holds and not a_holds:
        ev += ' The matching part holds (more damping tolerates more torque), but the trend part does not'
        taus_hi = rows[cs[-1]][0]
        if taus_hi[0] < peak_tau[-1] < taus_hi[-1]:
            ev += (f': at c = {cs[-1]:g} the stable count peaks at tau = {peak_tau[-1]:g} and falls for '
                   f'larger torques')
        ev += '.'
    numbers = {'c': cs, 'stable_counts': {str(c): rows[c][1] for c in cs},
               'tau': {str(c): rows[c][0] for c in cs}, 'spearman': rho, 'largest_stable_tau': tau_max,
               'peak_tau': peak_tau, 'mean_tau': mean_tau,
               'holds': {'trend_at_high_damping': a_holds, 'matching': b_holds}}
    return Finding('iv', statement, ev, _verdict([a_holds, b_holds]), numbers, method)


def conclusion_more_stable(atlas: Atlas) -> Finding:
    statement = 'C1 (Sec. V (iii)) TDR-SLIP has more stable fixed points than R-SLIP.'
    method = ('Fair normalisation: each model has one free parameter besides the landing angle (TDR-SLIP '
              'at fixed damping: torque; R-SLIP: touchdown speed, i.e. energy), swept over the same '
              'landing-angle grid. Per damping row c, two measures: stable fixed points per swept cell '
              '(one parameter value x all landing angles) and landing angles with a stable fixed point for '
              'some parameter value; each compared with R-SLIP. Both measures larger at every c: '
              'reproduced; at some c or in one measure: partly; never: not reproduced.')
    rs_cells = _n_rslip_cells(atlas)
    cs = _tdr_c_values(atlas)
    if rs_cells == 0 or not cs:
        return Finding('C1', statement, f'needs R-SLIP cells ({rs_cells}) and TDR-SLIP cells ({len(cs)}).',
                       NOT_TESTABLE, {}, method)
    rs_stable = atlas.select(kind='rslip', stable=True)
    rs_per_cell = len(rs_stable) / rs_cells
    rs_cov = len(_beta_set(rs_stable))
    per_cell = [len(atlas.select(kind='tdr', c=c, stable=True)) / len(_tdr_tau_values(atlas, c)) for c in cs]
    cov = [len(_beta_set(atlas.select(kind='tdr', c=c, stable=True))) for c in cs]
    more_cell = [x > rs_per_cell for x in per_cell]
    more_cov = [x > rs_cov for x in cov]
    tdr_st = atlas.select(kind='tdr', stable=True)
    n_asym_tdr = sum(p.stability == 'asymptotically stable' for p in tdr_st)
    n_asym_rs = sum(p.stability == 'asymptotically stable' for p in rs_stable)
    if all(more_cell) and all(more_cov):
        verdict = REPRODUCED
    elif any(more_cell) or any(more_cov):
        verdict = PARTLY
    else:
        verdict = NOT_REPRODUCED
    ev = (f'Stable points per cell: TDR-SLIP c = {_seq(cs)}: {_seq(per_cell)} vs R-SLIP {rs_per_cell:.2f} '
          f'({len(rs_stable)} in {rs_cells} speed cells); landing angles with a stable point: '
          f'{", ".join(map(str, cov))} vs R-SLIP {rs_cov} (of {len(atlas.spec.beta_values)}). '
          f'Raw totals {len(tdr_st)} vs {len(rs_stable)} depend on how many cells were swept. '
          f'Asymptotically stable: {n_asym_tdr} vs {n_asym_rs} (R-SLIP conserves energy, so at best '
          f'marginally stable).')
    if verdict == PARTLY:
        lo = [c for c, a, b in zip(cs, more_cell, more_cov, strict=True) if not (a and b)]
        ev += (f' It holds at higher damping only; at c = {_seq(lo)} TDR-SLIP has no more stable points than '
               f'R-SLIP by at least one measure.')
    numbers = {'c': cs, 'tdr_stable_per_cell': per_cell, 'rslip_stable_per_cell': rs_per_cell,
               'tdr_stable_landing_angles': cov, 'rslip_stable_landing_angles': rs_cov,
               'tdr_asymptotic': n_asym_tdr, 'rslip_asymptotic': n_asym_rs,
               'tdr_stable_total': len(tdr_st), 'rslip_stable_total': len(rs_stable)}
    return Finding('C1', statement, ev, verdict, numbers, method)


def _longest_run(taus: Sequence[float], ok: Sequence[bool]) -> tuple[float, float] | None:
    """(lo, hi) of the longest run of consecutive swept torques that all have a stable point."""
    best: tuple[int, int] | None = None
    start: int | None = None
    for i, flag in enumerate([*ok, False]):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            if best is None or i - start > best[1] - best[0] + 1:
                best = (start, i - 1)
            start = None
    return None if best is None else (taus[best[0]], taus[best[1]])


def conclusion_torque_range(atlas: Atlas) -> Finding:
    statement = 'C2 (Sec. V (iv)) TDR-SLIP tolerates a wider range of torque variation.'
    method = ('R-SLIP has no torque input: its torque is 0 and its counterpart of a torque error, an energy '
              'error, is never corrected (eigenvalue 1). The fair content of the claim is that at fixed '
              'damping stable running persists over a torque interval. Per damping row: the longest run of '
              'consecutive swept torques that all have a stable fixed point, its width and relative '
              'tolerance (hi - lo)/(hi + lo). Baseline: rows with c = 0 if the atlas has them, else '
              "R-SLIP's single torque 0 (width 0). Wider than the baseline at every c: reproduced; at some "
              'c: partly; none: not reproduced.')
    cs = [c for c in _tdr_c_values(atlas) if c > 0.0]
    if not cs:
        return Finding('C2', statement, 'needs TDR-SLIP rows with damping c > 0.', NOT_TESTABLE, {}, method)

    def run_of(c: float) -> tuple[float, float] | None:
        taus, counts = _stable_counts_by_tau(atlas, c)
        return _longest_run(taus, [n > 0 for n in counts])

    runs = [run_of(c) for c in cs]
    widths = [r[1] - r[0] if r is not None else math.nan for r in runs]
    rel = [(r[1] - r[0]) / (r[1] + r[0]) if r is not None and r[1] + r[0] > 0 else math.nan for r in runs]
    has_c0 = 0.0 in _tdr_c_values(atlas)
    if has_c0:
        r0 = run_of(0.0)
        base = r0[1] - r0[0] if r0 is not None else -math.inf
        base_txt = f'c = 0 rows: {"none" if r0 is None else f"{r0[0]:g}-{r0[1]:g}"}'
    else:
        base = 0.0
        base_txt = 'R-SLIP: tau = 0 only (no torque input), width 0'
    wider = [not math.isnan(w) and w > base for w in widths]
    verdict = _verdict(wider)
    runs_txt = '; '.join(f'c {c:g}: ' + (f'{r[0]:g}-{r[1]:g} (width {r[1] - r[0]:.2f}, +/-{100 * q:.0f} %)'
                                         if r is not None else 'none')
                         for c, r, q in zip(cs, runs, rel, strict=True))
    ev = f'Torque interval with stable running per damping row: {runs_txt}. Baseline {base_txt}.'
    if not has_c0:
        ev += (' Against R-SLIP the comparison holds by construction; the measurable content is the width '
               'and that it ' + ('grows' if trend(widths) == 'increasing' else 'does not grow steadily')
               + ' with damping.')
    numbers = {'c': cs, 'runs': [list(r) if r is not None else None for r in runs], 'widths': widths,
               'relative_tolerance': rel, 'baseline_width': base, 'baseline_from_c0_rows': has_c0}
    return Finding('C2', statement, ev, verdict, numbers, method)


def conclusion_reverse_rotation(atlas: Atlas) -> Finding:
    statement = ('C3 (Sec. IV) TDR-SLIP running has no reverse leg rotation, whereas R-SLIP running has it.')
    method = ('Reverse rotation: the leg angular velocity theta_dot changes sign during stance. Fraction of '
              'fixed points with it, per model, over all fixed points and over stable ones. Each set '
              'supports the claim when the TDR-SLIP fraction is 0 and the R-SLIP fraction is > 0. Both '
              'sets: reproduced; one: partly; none: not reproduced.')
    tdr = atlas.select(kind='tdr')
    rs = atlas.select(kind='rslip')
    if not tdr or not rs:
        return Finding('C3', statement, f'needs fixed points of both models ({len(tdr)}, {len(rs)}).',
                       NOT_TESTABLE, {}, method)

    def frac(ps: list[AtlasPoint]) -> tuple[int, int]:
        return sum(p.reverse_rotation for p in ps), len(ps)

    sets = {'all': (frac(tdr), frac(rs)),
            'stable': (frac([p for p in tdr if p.is_stable]), frac([p for p in rs if p.is_stable]))}
    holds = [t[0] == 0 and t[1] > 0 and r[0] > 0 for t, r in sets.values()]

    def pct(x: tuple[int, int]) -> str:
        return f'{x[0]}/{x[1]}' + (f' ({100 * x[0] / x[1]:.0f} %)' if x[1] else '')

    ev = (f'Fixed points with reverse rotation, TDR-SLIP vs R-SLIP: all {pct(sets["all"][0])} vs '
          f'{pct(sets["all"][1])}; stable {pct(sets["stable"][0])} vs {pct(sets["stable"][1])}.')
    if holds[0] and not holds[1]:
        ev += (' R-SLIP reverse rotation occurs only at unstable fixed points; its stable running has '
               'none either, so the advantage holds for the fixed-point set as a whole, not for stable '
               'running.')
    numbers = {k: {'tdr_reverse': t[0], 'tdr_n': t[1], 'rslip_reverse': r[0], 'rslip_n': r[1]}
               for k, (t, r) in sets.items()}
    return Finding('C3', statement, ev, _verdict(holds), numbers, method)


def conclusion_count_grows(atlas: Atlas) -> Finding:
    statement = 'C4 (Sec. V (i)) The number of fixed points increases with torque and damping.'
    method = ('All fixed points (any stability). Damping: count per damping row (all torques) increasing. '
              'Torque: Spearman rho > 0 between torque and the count per torque (all damping rows). Both: '
              'reproduced; one: partly; none: not reproduced.')
    cs = _tdr_c_values(atlas)
    taus = sorted({cell.tau for cell in atlas.spec.cells() if cell.kind == 'tdr'})
    if len(cs) < 2 or len(taus) < 2:
        return Finding('C4', statement, f'needs >= 2 damping rows and >= 2 torques ({len(cs)}, {len(taus)}).',
                       NOT_TESTABLE, {}, method)
    n_c = [len(atlas.select(kind='tdr', c=c)) for c in cs]
    n_t = [len(atlas.select(kind='tdr', tau=t)) for t in taus]
    rho_t = spearman(taus, n_t)
    holds = [trend(n_c) == 'increasing', not math.isnan(rho_t) and rho_t > 0.0]
    ev = (f'Fixed points per damping row c = {_seq(cs)}: {", ".join(map(str, n_c))} ({trend(n_c)}); per '
          f'torque {_seq(taus, 1)}: {", ".join(map(str, n_t))} (Spearman {_fmt(rho_t)}).')
    if not holds[1] and taus[0] < taus[int(np.argmax(n_t))] < taus[-1]:
        ev += f' The count peaks at tau = {taus[int(np.argmax(n_t))]:g} and falls for larger torques.'
    if not holds[0]:
        unst = [sum(not p.is_stable for p in atlas.select(kind='tdr', c=c)) for c in cs]
        ev += f' Unstable fixed points per damping row: {", ".join(map(str, unst))}.'
    numbers = {'c': cs, 'count_per_c': n_c, 'tau': taus, 'count_per_tau': n_t, 'spearman_tau': rho_t,
               'holds': {'damping': holds[0], 'torque': holds[1]}}
    return Finding('C4', statement, ev, _verdict(holds), numbers, method)


def compute_findings(atlas: Atlas) -> list[Finding]:
    """All findings, in the paper's order: Section II (i)-(iv), then the conclusions C1-C4."""
    return [finding_i(atlas), finding_ii(atlas), finding_iii(atlas), finding_iv(atlas),
            conclusion_more_stable(atlas), conclusion_torque_range(atlas),
            conclusion_reverse_rotation(atlas), conclusion_count_grows(atlas)]


# ----------------------------------------------------------------------------- torque profile

#: Extra torque rise times (dimensionless, sqrt(l0/g)) the report continues the atlas to: about
#: a fifth and a half of a typical stance (0.5), i.e. ~12 and ~30 ms on the robot.
DEFAULT_TAU_RISES = (0.1, 0.25)
#: Continuation step in tau_rise (as the planner's continuation in damping).
_TAU_RISE_STEP = 0.05
#: "At touchdown": the first quarter of the stance (before the mid-stance force peak of a
#: landing without damper, and well before the friction blow-up near liftoff).
TOUCHDOWN_PART = 0.25


@dataclass(frozen=True)
class ProfilePoint:
    """One stable atlas fixed point at one tau_rise (None fields: continuation lost it)."""

    c: float
    tau: float
    beta: float
    tau_rise: float
    v: float
    alpha: float
    max_abs_eig: float
    stable: bool
    average_speed: float
    touchdown_force: float      # |F| at the touchdown instant (m g)
    touchdown_friction: float   # max |Fx|/Fy over the first TOUCHDOWN_PART of stance, Fy >= 0.1
    peak_friction: float        # the same over the whole stance (sampled)


def _batched_newton(models: list[Any], beta: np.ndarray, v: np.ndarray, a: np.ndarray,
                    max_iter: int = 30) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Newton on P(v, alpha | beta) = (v, alpha) for many fixed points at once (one batched map
    call per iteration; central differences, step clipped as in ``newton_refine``).
    Returns (v, alpha, converged)."""
    from tdrslip_core.maps.return_map import FIXED_POINT_TOL, evaluate_map

    n = v.size
    v, a = v.copy(), a.copy()
    done = np.zeros(n, dtype=bool)
    alive = np.ones(n, dtype=bool)
    h = 1e-6
    for _ in range(max_iter):
        idx = np.flatnonzero(alive & ~done)
        if idx.size == 0:
            break
        dv = np.array([0.0, h, -h, 0.0, 0.0])
        da = np.array([0.0, 0.0, 0.0, h, -h])
        vs = (v[idx, None] + dv).ravel()
        als = (a[idx, None] + da).ravel()
        m = evaluate_map([models[i] for i in idx for _ in range(5)], np.repeat(beta[idx], 5), vs, als)
        pv, pa, ok = m.v.reshape(-1, 5), m.alpha.reshape(-1, 5), m.ok.reshape(-1, 5)
        rv, ra = pv[:, 0] - v[idx], pa[:, 0] - a[idx]
        conv = ok[:, 0] & (np.maximum(np.abs(rv), np.abs(ra)) < FIXED_POINT_TOL)
        done[idx[conv]] = True
        bad = ~ok.all(axis=1) & ~conv
        alive[idx[bad]] = False
        go = ~conv & ~bad
        j11 = (pv[:, 1] - pv[:, 2]) / (2 * h) - 1.0
        j12 = (pv[:, 3] - pv[:, 4]) / (2 * h)
        j21 = (pa[:, 1] - pa[:, 2]) / (2 * h)
        j22 = (pa[:, 3] - pa[:, 4]) / (2 * h) - 1.0
        det = j11 * j22 - j12 * j21
        with np.errstate(divide='ignore', invalid='ignore'):
            sv = -(j22 * rv - j12 * ra) / det
            sa = -(-j21 * rv + j11 * ra) / det
            scale = np.minimum(1.0, np.minimum(0.25 / np.abs(sv), 0.1 / np.abs(sa)))
        finite = np.isfinite(sv) & np.isfinite(sa) & (det != 0.0)
        alive[idx[go & ~finite]] = False
        step = go & finite
        v[idx[step]] += scale[step] * sv[step]
        a[idx[step]] += scale[step] * sa[step]
        outside = (v[idx] <= 0.0) | (a[idx] <= 0.0) | (a[idx] >= math.pi / 2)
        alive[idx[outside]] = False
    return v, a, done & alive


def _batched_stability(models: list[Any], beta: np.ndarray, v: np.ndarray, a: np.ndarray
                       ) -> list[tuple[complex, complex] | None]:
    """Eigenvalues of eq. (13) by central differences (as ``map_jacobian``), batched."""
    from tdrslip_core.maps.return_map import evaluate_map

    if v.size == 0:
        return []
    hv, ha = 1e-5 * np.maximum(v, 1e-3), 1e-5 * np.maximum(a, 1e-2)
    vs = np.stack([v + hv, v - hv, v, v], axis=1).ravel()
    als = np.stack([a, a, a + ha, a - ha], axis=1).ravel()
    m = evaluate_map([q for q in models for _ in range(4)], np.repeat(beta, 4), vs, als)
    pv, pa, ok = m.v.reshape(-1, 4), m.alpha.reshape(-1, 4), m.ok.reshape(-1, 4)
    out: list[tuple[complex, complex] | None] = []
    for i in range(v.size):
        if not ok[i].all():
            out.append(None)
            continue
        jac = np.array([[(pv[i, 0] - pv[i, 1]) / (2 * hv[i]), (pv[i, 2] - pv[i, 3]) / (2 * ha[i])],
                        [(pa[i, 0] - pa[i, 1]) / (2 * hv[i]), (pa[i, 2] - pa[i, 3]) / (2 * ha[i])]])
        ev = np.linalg.eigvals(jac)
        out.append((complex(ev[0]), complex(ev[1])))
    return out


def _profile_point(model: Any, beta: float, v: float, alpha: float,
                   eig: tuple[complex, complex]) -> ProfilePoint | None:
    """A fixed point with its eigenvalues, and its stance sampled for the friction demand."""
    from tdrslip_core.maps.return_map import classify
    from tdrslip_core.model import kernel as K
    from tdrslip_core.model.stride import simulate_stride

    st = simulate_stride(model, beta, v, alpha, samples=101)
    if not st.ok or st.stance is None:
        return None
    s = st.stance
    loaded = s.fy >= K.FRICTION_MIN_FY
    early = loaded & (s.t <= TOUCHDOWN_PART * s.t[-1])
    demand = np.abs(s.fx) / np.maximum(s.fy, K.FRICTION_MIN_FY)
    return ProfilePoint(c=model.c, tau=model.tau, beta=beta, tau_rise=model.tau_rise, v=v, alpha=alpha,
                        max_abs_eig=max(abs(e) for e in eig), stable=classify(eig) != 'unstable',
                        average_speed=st.average_speed,
                        touchdown_force=float(math.hypot(s.fx[0], s.fy[0])),
                        touchdown_friction=float(demand[early].max()) if early.any() else math.nan,
                        peak_friction=float(demand[loaded].max()) if loaded.any() else math.nan)


def torque_profile_study(atlas: Atlas, tau_rises: Sequence[float] = DEFAULT_TAU_RISES,
                         progress: Any = None) -> dict[float, list[ProfilePoint | None]]:
    """Every stable TDR-SLIP fixed point of the atlas, continued (Newton, steps of 0.05, all
    points in one batch) from the atlas' tau_rise to each of ``tau_rises`` in increasing order:
    the same branch of running, with the torque ramped. Keyed by tau_rise (the atlas' own
    first); entry i of every list is the same atlas point (None once the continuation lost it).
    ``progress(done, total)`` is called per continuation step."""
    base = atlas.spec.tau_rise
    levels = sorted({float(t) for t in tau_rises if t > base})
    pts = [p for p in atlas.select(kind='tdr') if p.is_stable]
    models = [atlas.spec.model(p.c, p.tau) for p in pts]
    beta = np.array([p.beta for p in pts])
    v = np.array([p.v for p in pts])
    a = np.array([p.alpha for p in pts])
    alive = np.ones(len(pts), dtype=bool)
    out: dict[float, list[ProfilePoint | None]] = {
        base: [_profile_point(q, p.beta, p.v, p.alpha, p.eigenvalues)
               for q, p in zip(models, pts, strict=True)]}
    grid: list[float] = []
    tr = base
    for level in levels:
        steps = max(1, math.ceil((level - tr) / _TAU_RISE_STEP))
        grid += [level if i == steps else tr + (level - tr) * i / steps for i in range(1, steps + 1)]
        tr = level
    for n, x in enumerate(grid):
        idx = np.flatnonzero(alive)
        ms = [models[i].replace(tau_rise=x) for i in idx]
        nv, na, conv = _batched_newton(ms, beta[idx], v[idx], a[idx])
        v[idx], a[idx] = nv, na
        alive[idx[~conv]] = False
        if x in levels:
            idx = np.flatnonzero(alive)
            ms = [models[i].replace(tau_rise=x) for i in idx]
            eigs = _batched_stability(ms, beta[idx], v[idx], a[idx])
            row: list[ProfilePoint | None] = [None] * len(pts)
            for j, i in enumerate(idx):
                e = eigs[j]
                row[i] = None if e is None else _profile_point(ms[j], float(beta[i]), float(v[i]),
                                                               float(a[i]), e)
            out[x] = row
        if progress is not None:
            progress(n + 1, len(grid))
    return out


def torque_profile_rows(study: dict[float, list[ProfilePoint | None]]) -> list[dict[str, Any]]:
    """One summary row per tau_rise: counts, stability, speed and friction, paired with the
    first level's points (the same fixed points before the ramp)."""
    levels = sorted(study)
    base = study[levels[0]]
    rows = []
    for level in levels:
        pts = study[level]
        kept = [(b, q) for b, q in zip(base, pts, strict=True) if b is not None and q is not None]
        stable = [q for _, q in kept if q.stable]

        def med(xs: list[float]) -> float:
            xs = [x for x in xs if math.isfinite(x)]
            return float(np.median(xs)) if xs else math.nan

        rows.append({
            'tau_rise': level,
            'n_base': sum(b is not None for b in base),
            'continued': len(kept),
            'stable': len(stable),
            'median_max_abs_eig': med([q.max_abs_eig for q in stable]),
            'median_speed_change': med([q.average_speed / b.average_speed - 1.0 for b, q in kept]),
            'median_touchdown_force': med([q.touchdown_force for _, q in kept]),
            'median_touchdown_friction': med([q.touchdown_friction for _, q in kept]),
            'max_touchdown_friction': max((q.touchdown_friction for _, q in kept
                                           if math.isfinite(q.touchdown_friction)), default=math.nan),
            'share_touchdown_friction_lower': float(np.mean([q.touchdown_friction < b.touchdown_friction
                                                             for b, q in kept])) if kept else math.nan,
            'median_peak_friction': med([q.peak_friction for _, q in kept]),
        })
    return rows
