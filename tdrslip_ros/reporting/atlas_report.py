"""Figures in the spirit of the paper's Fig. 3-5 and a report.md with the findings table.

This module is about files: ``write_report`` renders PNGs with matplotlib's Agg canvas (no
pyplot, no global backend state) and writes ``report.md`` and ``findings.json`` into a
directory. The numbers come from ``tdrslip_core.experiments.findings``; the return-map panels
(Fig. 3) are recomputed with the compiled map ``evaluate_map`` for one parameter set,
following the two-step procedure of ``two_step_seeds``.

Figures: fig3_return_map.png (return-map construction), fig4_rslip.png (R-SLIP fixed
points in the (beta, alpha) plane by speed), fig5_tdrslip.png (TDR-SLIP fixed points, one
row per damping, by torque), fig_stable_counts.png (stable count per (c, tau)),
fig_speed.png (average forward speed of stable fixed points against landing angle).
Markers by stability as in the paper: o unstable, filled dot marginally stable,
x asymptotically stable.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.experiments.findings import (
    DEFAULT_TAU_RISES,
    TOUCHDOWN_PART,
    Finding,
    compute_findings,
    torque_profile_rows,
    torque_profile_study,
)
from tdrslip_core.maps.atlas import Atlas, AtlasPoint
from tdrslip_core.maps.return_map import ASYMPTOTICALLY_STABLE, MARGINALLY_STABLE, UNSTABLE, evaluate_map
from tdrslip_core.model.params import RobotParams

FloatArray = NDArray[np.float64]

FIGURES = ('fig3_return_map.png', 'fig4_rslip.png', 'fig5_tdrslip.png', 'fig_stable_counts.png',
           'fig_speed.png')
#: Map tolerances for the Fig. 3 curves (plots need no more; the atlas's fixed points are exact).
_MAP_RTOL = 1e-8
_MAP_ATOL = 1e-10
_DPI = 120


class ReportError(ValueError):
    """A report that cannot be written (output directory, bad options)."""


# ----------------------------------------------------------------------------- Fig. 3 data

@dataclass(frozen=True)
class SpeedMapCurve:
    """(b.1) v_{n+1} against v_n at one touchdown angle; NaN where the stride fails."""

    alpha: float
    v: FloatArray
    v_next: FloatArray
    fixed_v: list[float]


@dataclass(frozen=True)
class AngleMapCurve:
    """(b.2) alpha_{n+1} against alpha_n along the speed fixed-point curve v*(alpha), one
    landing angle; one array column per branch of v*(alpha) (NaN where absent)."""

    beta: float
    alpha: FloatArray
    v_star: FloatArray
    alpha_next: FloatArray
    fixed: list[tuple[float, float]]


@dataclass(frozen=True)
class ReturnMapData:
    c: float
    tau: float
    beta_b1: float
    speed_curves: list[SpeedMapCurve]
    angle_curves: list[AngleMapCurve]
    rslip_v: float
    rslip_curves: list[tuple[float, FloatArray, FloatArray]] = field(default_factory=list)


def _sign_roots(x: FloatArray, f: FloatArray) -> list[float]:
    """Linear-interpolated roots between neighbouring finite samples of opposite sign."""
    out: list[float] = []
    for j in range(x.size - 1):
        a, b = f[j], f[j + 1]
        if np.isfinite(a) and np.isfinite(b) and a * b <= 0.0 and a != b:
            out.append(float(x[j] - a * (x[j + 1] - x[j]) / (b - a)))
    return out


def choose_return_map_case(atlas: Atlas, c: float | None = None, tau: float | None = None
                           ) -> tuple[float, float, list[float]]:
    """(c, tau, landing angles) for Fig. 3: the given cell, else (1.0, 0.3) when swept, else the
    TDR-SLIP cell with the most stable fixed points; three landing angles that have fixed points."""
    cells = [(cell.c, cell.tau) for cell in atlas.spec.cells() if cell.kind == 'tdr']
    if c is not None or tau is not None:
        if c is None or tau is None:
            msg = 'the Fig. 3 case needs both c and tau'
            raise ReportError(msg)
        if c < 0 or tau < 0 or not (math.isfinite(c) and math.isfinite(tau)) or (c == 0 and tau == 0):
            msg = f'Fig. 3 case c = {c!r}, tau = {tau!r}: need finite c, tau >= 0, not both 0'
            raise ReportError(msg)
    elif (1.0, 0.3) in cells:
        c, tau = 1.0, 0.3
    elif cells:
        c, tau = max(cells, key=lambda ct: (len(atlas.select(kind='tdr', c=ct[0], tau=ct[1], stable=True)),
                                            len(atlas.select(kind='tdr', c=ct[0], tau=ct[1]))))
    else:
        c, tau = 1.0, 0.3
    pts = atlas.select(kind='tdr', c=c, tau=tau)
    pool = sorted({p.beta for p in pts if p.is_stable})
    if len(pool) < 3:  # fill up with the landing angles of unstable fixed points
        pool = sorted({p.beta for p in pts})
    if not pool:
        pool = sorted(atlas.spec.beta_values)[-len(atlas.spec.beta_values) // 3:]
    idx = sorted({0, len(pool) // 2, len(pool) - 1})
    return c, tau, [pool[i] for i in idx]


def return_map_data(atlas: Atlas, c: float, tau: float, betas: Sequence[float], *, n_v: int = 160,
                    n_alpha: int = 120, n_lines: int = 7) -> ReturnMapData:
    """The return-map construction of Fig. 3 for model (c, tau) of the atlas geometry."""
    spec = atlas.spec
    grid = spec.grid
    model = spec.model(c, tau)
    betas = sorted(betas)
    beta_b1 = betas[len(betas) // 2]
    vs = np.linspace(grid.v_min, grid.v_max, n_v)
    # (b.2) first: v*(alpha) per landing angle, then alpha' along it.
    als = np.linspace(grid.alpha_min, grid.alpha_max, n_alpha)
    bb, aa2, vv2 = np.meshgrid(np.asarray(betas), als, vs, indexing='ij')
    m2 = evaluate_map(model, bb, vv2, aa2, rtol=_MAP_RTOL, atol=_MAP_ATOL)
    f2 = np.where(m2.ok, m2.v - vv2, np.nan)
    angle_curves: list[AngleMapCurve] = []
    for ib, beta in enumerate(betas):
        roots = [_sign_roots(vs, f2[ib, ia]) for ia in range(als.size)]
        n_br = max((len(r) for r in roots), default=0)
        vstar = np.full((als.size, max(n_br, 1)), np.nan)
        for ia, r in enumerate(roots):
            vstar[ia, :len(r)] = r
        ok = np.isfinite(vstar)
        a_next = np.full(vstar.shape, np.nan)
        if ok.any():
            a_b = np.broadcast_to(als[:, None], vstar.shape)[ok]
            mm = evaluate_map(model, beta, vstar[ok], a_b, rtol=_MAP_RTOL, atol=_MAP_ATOL)
            a_next[ok] = np.where(mm.ok, mm.alpha, np.nan)
        fixed = [(p.v, p.alpha) for p in atlas.select(kind='tdr', c=c, tau=tau) if p.beta == beta]
        angle_curves.append(AngleMapCurve(beta=float(beta), alpha=als, v_star=vstar, alpha_next=a_next,
                                          fixed=fixed))
    # (b.1): at the middle landing angle, lines over the touchdown angles where v*(alpha) exists
    # (each crosses the diagonal: the orange points that form the curve of (b.2)), plus the
    # fixed points' own angles.
    mid = angle_curves[len(betas) // 2]
    has_root = mid.alpha[np.isfinite(mid.v_star).any(axis=1)]
    span = (has_root.min(), has_root.max()) if has_root.size else (grid.alpha_min, math.radians(30))
    lines = set(np.linspace(span[0], span[1], n_lines).tolist())
    lines |= {a for _, a in mid.fixed}
    la = np.asarray(sorted(lines), dtype=np.float64)
    vv, aa = np.meshgrid(vs, la)
    m = evaluate_map(model, beta_b1, vv, aa, rtol=_MAP_RTOL, atol=_MAP_ATOL)
    v_next = np.where(m.ok, m.v, np.nan)
    speed_curves = [SpeedMapCurve(alpha=float(la[i]), v=vs, v_next=v_next[i],
                                  fixed_v=_sign_roots(vs, v_next[i] - vs)) for i in range(la.size)]
    # (a): the 1-D map of R-SLIP at one speed: alpha' against alpha.
    rs = atlas.select(kind='rslip', stable=True) or atlas.select(kind='rslip')
    rslip_v = float(np.median([p.v for p in rs])) if rs else 2.0
    if rs:
        rslip_v = min((p.v for p in rs), key=lambda v: abs(v - rslip_v))
    rmodel = spec.model(0.0, 0.0)
    bb3, aa3 = np.meshgrid(np.asarray(betas), als, indexing='ij')
    m3 = evaluate_map(rmodel, bb3, rslip_v, aa3, rtol=_MAP_RTOL, atol=_MAP_ATOL)
    a3 = np.where(m3.ok, m3.alpha, np.nan)
    rslip_curves = [(float(b), als, a3[i]) for i, b in enumerate(betas)]
    return ReturnMapData(c=c, tau=tau, beta_b1=float(beta_b1), speed_curves=speed_curves,
                         angle_curves=angle_curves, rslip_v=rslip_v, rslip_curves=rslip_curves)


# ----------------------------------------------------------------------------- plotting

def _figure(w: float, h: float) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=(w, h), dpi=_DPI, layout='constrained')


def _cmap(name: str) -> Any:
    import matplotlib

    return matplotlib.colormaps[name]


_STYLE: dict[str, dict[str, Any]] = {
    UNSTABLE: {'marker': 'o', 'hollow': True, 's': 30, 'label': 'unstable'},
    MARGINALLY_STABLE: {'marker': 'o', 'hollow': False, 's': 22, 'label': 'marginally stable'},
    ASYMPTOTICALLY_STABLE: {'marker': 'x', 'hollow': False, 's': 34, 'label': 'asymptotically stable'},
}


def _scatter_by_stability(ax: Any, points: Sequence[AtlasPoint], values: Sequence[float], cmap: Any,
                          norm: Any) -> None:
    for stab, st in _STYLE.items():
        sel = [(p, v) for p, v in zip(points, values, strict=True) if p.stability == stab]
        if not sel:
            continue
        x = [math.degrees(p.beta) for p, _ in sel]
        y = [math.degrees(p.alpha) for p, _ in sel]
        colours = cmap(norm(np.asarray([v for _, v in sel])))
        if st['hollow']:
            ax.scatter(x, y, s=st['s'], marker=st['marker'], facecolors='none', edgecolors=colours,
                       linewidths=1.0, zorder=2)
        else:
            ax.scatter(x, y, s=st['s'], marker=st['marker'], c=colours, linewidths=1.4, zorder=3)


def _stability_legend(fig: Any) -> None:
    """The three stability symbols, above the axes (outside the data)."""
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], ls='', marker='o', mfc='none', mec='0.2', ms=6, label='unstable'),
               Line2D([], [], ls='', marker='o', mfc='0.2', mec='0.2', ms=5, label='marginally stable'),
               Line2D([], [], ls='', marker='x', mec='0.2', ms=6, mew=1.4, label='asymptotically stable')]
    fig.legend(handles=handles, loc='outside lower center', ncol=3, fontsize=8, frameon=False)


def _no_data(ax: Any, text: str) -> None:
    ax.text(0.5, 0.5, text, ha='center', va='center', transform=ax.transAxes, fontsize=10, color='0.3')


def _beta_limits(atlas: Atlas) -> tuple[float, float]:
    b = [math.degrees(x) for x in atlas.spec.beta_values]
    pad = max(0.5, 0.03 * (max(b) - min(b)))
    return min(b) - pad, max(b) + pad


def plot_rslip(atlas: Atlas, path: Path) -> None:
    """Fig. 4: R-SLIP fixed points in the (beta, alpha) plane, coloured by touchdown speed."""
    from matplotlib.colors import Normalize

    pts = atlas.select(kind='rslip')
    fig = _figure(7.0, 4.6)
    ax = fig.add_subplot()
    vals = list(atlas.spec.rslip_v_values) or [p.v for p in pts] or [1.0]
    norm = Normalize(vmin=min(vals), vmax=max(vals) if max(vals) > min(vals) else min(vals) + 1.0)
    cmap = _cmap('viridis')
    if pts:
        _scatter_by_stability(ax, pts, [p.v for p in pts], cmap, norm)
        _stability_legend(fig)
    else:
        _no_data(ax, 'no R-SLIP fixed points in this atlas')
    from matplotlib.cm import ScalarMappable

    fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, label='touchdown speed v (dimensionless)')
    ax.set_xlim(*_beta_limits(atlas))
    ax.set_xlabel('landing angle beta (deg)')
    ax.set_ylabel('touchdown angle alpha (deg)')
    n_st = sum(p.is_stable for p in pts)
    fig.suptitle(f'R-SLIP fixed points (c = tau = 0): {len(pts)} found, {n_st} marginally stable',
                 fontsize=11)
    ax.grid(alpha=0.3)
    fig.savefig(path)


def plot_tdrslip(atlas: Atlas, path: Path) -> None:
    """Fig. 5: TDR-SLIP fixed points in (beta, alpha), one row per damping, coloured by torque."""
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import BoundaryNorm

    cs = sorted({cell.c for cell in atlas.spec.cells() if cell.kind == 'tdr'})
    taus = sorted({cell.tau for cell in atlas.spec.cells() if cell.kind == 'tdr'}) or [0.0]
    nrow = max(1, len(cs))
    fig = _figure(7.4, 1.0 + 2.05 * nrow)
    axes = fig.subplots(nrow, 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    # One colour per swept torque (discrete bins centred on the values).
    t = np.asarray(taus, dtype=np.float64)
    if t.size > 1:
        mids = 0.5 * (t[1:] + t[:-1])
        edges = np.concatenate([[t[0] - (mids[0] - t[0])], mids, [t[-1] + (t[-1] - mids[-1])]])
    else:
        edges = np.array([t[0] - 0.05, t[0] + 0.05])
    from matplotlib.colors import ListedColormap

    # plasma without its palest yellows, which vanish on white.
    cmap = ListedColormap(_cmap('plasma')(np.linspace(0.0, 0.85, max(t.size, 2))))
    norm = BoundaryNorm(edges, cmap.N)
    all_pts = atlas.select(kind='tdr')
    alphas = [math.degrees(p.alpha) for p in all_pts]
    rows: list[float | None] = list(cs) or [None]
    for ax, c in zip(axes, rows, strict=True):
        pts = atlas.select(kind='tdr', c=c) if c is not None else []
        if pts:
            _scatter_by_stability(ax, pts, [p.tau for p in pts], cmap, norm)
        else:
            _no_data(ax, 'no fixed points')
        n_st = sum(p.is_stable for p in pts)
        label = f'c = {c:g}: {len(pts)} fixed points, {n_st} stable' if c is not None else 'no TDR-SLIP cells'
        ax.text(0.01, 0.95, label, transform=ax.transAxes, va='top', fontsize=9,
                bbox={'boxstyle': 'round', 'fc': 'white', 'ec': '0.8', 'alpha': 0.9})
        ax.set_ylabel('alpha (deg)')
        ax.grid(alpha=0.3)
    if alphas:
        axes[0].set_ylim(0.0, max(alphas) * 1.08 + 1.0)
    axes[0].set_xlim(*_beta_limits(atlas))
    axes[-1].set_xlabel('landing angle beta (deg)')
    _stability_legend(fig)
    fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=list(axes), ticks=t,
                 label='torque tau (dimensionless)', shrink=0.8)
    fig.suptitle('TDR-SLIP fixed points, one row per damping c', fontsize=11)
    fig.savefig(path)


def _panel_rslip(ax: Any, data: ReturnMapData) -> None:
    """Fig. 3 (a): R-SLIP's 1-D angle map at one speed, per landing angle."""
    deg = math.degrees
    cm = _cmap('cividis')
    nb = max(len(data.rslip_curves), 1)
    for i, (beta, als, a_next) in enumerate(data.rslip_curves):
        col = cm(0.15 + 0.7 * i / max(nb - 1, 1))
        ax.plot(np.degrees(als), np.degrees(a_next), color=col, lw=1.5, label=f'beta = {deg(beta):.0f} deg')
        for r in _sign_roots(als, a_next - als):
            ax.plot(deg(r), deg(r), 'o', color='tab:orange', mec='k', ms=6, zorder=4)
    lim = 90.0
    ax.plot([0, lim], [0, lim], 'k-', lw=1.0, label='diagonal')
    ax.set_xlim(0, lim)
    ax.set_ylim(0, lim)
    ax.set_xlabel('alpha_n (deg)')
    ax.set_ylabel('alpha_{n+1} (deg)')
    ax.set_title(f'(a) R-SLIP 1-D return map at v = {data.rslip_v:.2f}', fontsize=10)
    ax.legend(fontsize=8, loc='upper left')
    ax.grid(alpha=0.3)


def _panel_speed(ax: Any, ax_d: Any, data: ReturnMapData) -> None:
    """Fig. 3 (b.1): the speed map at one landing angle, and below it its distance from the diagonal."""
    deg = math.degrees
    cm = _cmap('viridis')
    n = max(len(data.speed_curves), 1)
    xs: list[float] = []
    for i, cur in enumerate(data.speed_curves):
        col = cm(i / max(n - 1, 1))
        ax.plot(cur.v, cur.v_next, color=col, lw=1.4, label=f'alpha = {deg(cur.alpha):.1f} deg')
        fin = np.isfinite(cur.v_next)
        xs += [*cur.v[fin].tolist(), *cur.v_next[fin].tolist()]
        for v in cur.fixed_v:
            ax.plot(v, v, 'o', color='tab:orange', mec='k', ms=6, zorder=4)
    lo, hi = (min(xs), max(xs)) if xs else (0.0, 5.0)
    pad = 0.05 * (hi - lo) + 1e-3
    lo, hi = max(0.0, lo - pad), hi + pad
    ax.plot([lo, hi], [lo, hi], 'k-', lw=1.0, label='diagonal')
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel('v_n')
    ax.set_ylabel('v_{n+1}')
    ax.set_title(f'(b.1) speed map at beta = {deg(data.beta_b1):.0f} deg', fontsize=10)
    ax.legend(fontsize=7, loc='upper left', ncol=2)
    ax.grid(alpha=0.3)
    # (b.1) detail: the distance from the diagonal, v_{n+1} - v_n, where the crossings show.
    for i, cur in enumerate(data.speed_curves):
        ax_d.plot(cur.v, cur.v_next - cur.v, color=cm(i / max(n - 1, 1)), lw=1.4)
        for v in cur.fixed_v:
            ax_d.plot(v, 0.0, 'o', color='tab:orange', mec='k', ms=6, zorder=4)
    ax_d.axhline(0.0, color='k', lw=1.0)
    ax_d.set_xlim(lo, hi)
    ax_d.set_xlabel('v_n')
    ax_d.set_ylabel('v_{n+1} - v_n')
    ax_d.set_title('(b.1) detail: distance from the diagonal (same lines)', fontsize=10)
    ax_d.grid(alpha=0.3)


def _panel_angle(ax: Any, data: ReturnMapData) -> None:
    """Fig. 3 (b.2): the angle map along the speed's fixed-point curve."""
    deg = math.degrees
    cm = _cmap('cividis')
    nb = max(len(data.angle_curves), 1)
    amax = 5.0
    amin = 90.0
    for i, ac in enumerate(data.angle_curves):
        col = cm(0.15 + 0.7 * i / max(nb - 1, 1))
        for k in range(ac.alpha_next.shape[1]):
            y = ac.alpha_next[:, k]
            ok = np.isfinite(y)
            if not ok.any():
                continue
            ax.plot(np.degrees(ac.alpha), np.degrees(y), color=col, lw=1.5, marker='.', ms=2.5,
                       label=f'beta = {deg(ac.beta):.0f} deg' if k == 0 else None)
            amax = max(amax, float(np.degrees(ac.alpha[ok]).max()), float(np.degrees(y[ok]).max()))
            amin = min(amin, float(np.degrees(ac.alpha[ok]).min()), float(np.degrees(y[ok]).min()))
        for _v, a in ac.fixed:
            ax.plot(deg(a), deg(a), 'o', color='tab:orange', mec='k', ms=7, zorder=4)
    amax = min(90.0, amax * 1.05)
    amin = max(0.0, min(amin, amax) - 0.05 * amax)
    ax.plot([amin, amax], [amin, amax], 'k-', lw=1.0, label='diagonal')
    ax.set_xlim(amin, amax)
    ax.set_ylim(amin, amax)
    ax.set_xlabel('alpha_n (deg), along v = v*(alpha_n)')
    ax.set_ylabel('alpha_{n+1} (deg)')
    ax.set_title('(b.2) angle map along the v fixed-point curve', fontsize=10)
    ax.legend(fontsize=8, loc='upper left')
    ax.grid(alpha=0.3)


def plot_return_map(data: ReturnMapData, path: Path) -> None:
    """Fig. 3: (a) R-SLIP's 1-D map; (b.1) speed map at one landing angle; (b.2) angle map."""
    fig = _figure(11.5, 8.8)
    (ax_a, ax_b1), (ax_d, ax_b2) = fig.subplots(2, 2)
    _panel_rslip(ax_a, data)
    _panel_speed(ax_b1, ax_d, data)
    _panel_angle(ax_b2, data)
    fig.suptitle(f'Return-map construction, TDR-SLIP c = {data.c:g}, tau = {data.tau:g}; '
                 f'orange: fixed points on the diagonal', fontsize=11)
    fig.savefig(path)


def plot_stable_counts(atlas: Atlas, path: Path) -> None:
    """Stable fixed points per (c, tau) cell, with R-SLIP's count per speed cell for reference."""
    cs = sorted({cell.c for cell in atlas.spec.cells() if cell.kind == 'tdr'})
    taus = sorted({cell.tau for cell in atlas.spec.cells() if cell.kind == 'tdr'})
    fig = _figure(7.4, 1.6 + 0.55 * max(len(cs), 1))
    ax = fig.add_subplot()
    if cs and taus:
        z = np.array([[len(atlas.select(kind='tdr', c=c, tau=t, stable=True)) for t in taus] for c in cs])
        im = ax.imshow(z, origin='lower', aspect='auto', cmap=_cmap('Greens'), vmin=0)
        for i in range(len(cs)):
            for j in range(len(taus)):
                ax.text(j, i, str(z[i, j]), ha='center', va='center', fontsize=8,
                        color='white' if z[i, j] > 0.6 * max(z.max(), 1) else 'black')
        ax.set_xticks(range(len(taus)), [f'{t:g}' for t in taus])
        ax.set_yticks(range(len(cs)), [f'{c:g}' for c in cs])
        fig.colorbar(im, ax=ax, label='stable fixed points')
    else:
        _no_data(ax, 'no TDR-SLIP cells')
    n_rs = sum(1 for cell in atlas.spec.cells() if cell.kind == 'rslip')
    rs = len(atlas.select(kind='rslip', stable=True))
    per = f'{rs / n_rs:.1f}' if n_rs else 'n/a'
    ax.set_xlabel('torque tau')
    ax.set_ylabel('damping c')
    ax.set_title(f'Stable TDR-SLIP fixed points per (c, tau) over {len(atlas.spec.beta_values)} landing '
                 f'angles\n(R-SLIP: {rs} marginally stable in {n_rs} speed cells, {per} per cell)',
                 fontsize=10)
    fig.savefig(path)


def plot_speed(atlas: Atlas, path: Path) -> None:
    """Average forward speed of the stable fixed points against landing angle."""
    fig = _figure(7.0, 4.2)
    ax = fig.add_subplot()
    cs = sorted({cell.c for cell in atlas.spec.cells() if cell.kind == 'tdr'})
    cm = _cmap('tab10')
    any_pts = False
    rs = atlas.select(kind='rslip', stable=True)
    if rs:
        any_pts = True
        ax.scatter([math.degrees(p.beta) for p in rs], [p.average_speed for p in rs], s=14, c='0.6',
                   marker='o', label='R-SLIP (marginally stable)')
    markers = 'xo^sDv<>'
    for i, c in enumerate(cs):
        pts = atlas.select(kind='tdr', c=c, stable=True)
        if not pts:
            continue
        any_pts = True
        ax.scatter([math.degrees(p.beta) for p in pts], [p.average_speed for p in pts], s=22,
                   marker=markers[i % len(markers)], color=cm(i % 10),
                   facecolors='none' if markers[i % len(markers)] != 'x' else None,
                   label=f'TDR-SLIP c = {c:g}')
    if any_pts:
        ax.legend(fontsize=8)
    else:
        _no_data(ax, 'no stable fixed points')
    ax.set_xlim(*_beta_limits(atlas))
    ax.set_xlabel('landing angle beta (deg)')
    ax.set_ylabel('average forward speed (dimensionless)')
    ax.set_title('Average forward speed of the stable fixed points', fontsize=10)
    ax.grid(alpha=0.3)
    fig.savefig(path)


# ----------------------------------------------------------------------------- report.md

def _md_cell(text: str) -> str:
    return text.replace('|', '\\|').replace('\n', ' ')


def atlas_summary(atlas: Atlas) -> list[tuple[str, str]]:
    """(item, value) rows describing the atlas."""
    s = atlas.spec
    cells = s.cells()
    n_tdr = sum(c.kind == 'tdr' for c in cells)
    n_rs = len(cells) - n_tdr
    b = sorted(math.degrees(x) for x in s.beta_values)
    step = f', step {b[1] - b[0]:.3g}' if len(b) > 1 else ''

    def counts(kind: str) -> str:
        pts = atlas.select(kind=kind)
        by = {k: sum(p.stability == k for p in pts) for k in (ASYMPTOTICALLY_STABLE, MARGINALLY_STABLE,
                                                              UNSTABLE)}
        return (f'{len(pts)} ({by[ASYMPTOTICALLY_STABLE]} asymptotically stable, '
                f'{by[MARGINALLY_STABLE]} marginally stable, {by[UNSTABLE]} unstable)')

    g = s.grid
    rows = [
        ('geometry', f'l = {s.l:.4g}, r = {s.r:.4g}, phi0 = {math.degrees(s.phi0):.4g} deg, '
                     f'k = {s.k:.4g} (dimensionless, l0 = m = g = 1)'),
        ('TDR-SLIP cells', f'{n_tdr}: c in {{{", ".join(f"{c:g}" for c in s.c_values)}}} x tau in '
                           f'{{{", ".join(f"{t:g}" for t in s.tau_values)}}}'),
        ('R-SLIP cells', f'{n_rs}: v in {{{", ".join(f"{v:g}" for v in s.rslip_v_values)}}}'),
        ('landing angles', f'{len(b)}: {b[0]:.4g} to {b[-1]:.4g} deg{step}'),
        ('seeding grid', f'v {g.v_min:g}-{g.v_max:g} ({g.n_v}), alpha {math.degrees(g.alpha_min):.3g}-'
                         f'{math.degrees(g.alpha_max):.3g} deg ({g.n_alpha})'),
        ('TDR-SLIP fixed points', counts('tdr')),
        ('R-SLIP fixed points', counts('rslip')),
    ]
    meta = {k: v for k, v in atlas.meta.items() if isinstance(v, (str, int, float))}
    if meta:
        rows.append(('meta', ', '.join(f'{k} = {v:.4g}' if isinstance(v, float) else f'{k} = {v}'
                                       for k, v in meta.items())))
    return rows


def render_torque_profile(rows: Sequence[dict[str, Any]]) -> list[str]:
    """The report's section on the torque profile: the atlas' stable points, continued in tau_rise."""
    if not rows:
        return []
    ms = 1e3 * RobotParams().time_scale
    lines = ['## Torque profile (tau_rise)', '',
             'The paper builds the torque instantly at touchdown, "yielding the nonzero forces during leg '
             'touchdown", and names modifying the torque profile as its next step. Here the torque rises '
             'from 0 to tau over tau_rise after touchdown (C1 smoothstep). Every stable TDR-SLIP fixed '
             'point of the atlas is continued by Newton in tau_rise (same branch, same c, tau, beta); '
             f'ms are for the Table-I robot (time unit sqrt(l0/g) = {ms:.0f} ms). "At touchdown": the '
             f'first {TOUCHDOWN_PART:.0%} of the stance, where Fy >= 0.1 m g.', '',
             '| tau_rise | ms | continued | stable | median max abs(eig) (stable) | median speed change | '
             'median abs(F) at touchdown (m g) | friction demand at touchdown, median (max) | '
             'lower than at the first row | median stance peak friction |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        lines.append(
            f"| {r['tau_rise']:g} | {r['tau_rise'] * ms:.0f} | {r['continued']} of {r['n_base']} | "
            f"{r['stable']} | {r['median_max_abs_eig']:.3f} | {100 * r['median_speed_change']:+.1f} % | "
            f"{r['median_touchdown_force']:.2f} | {r['median_touchdown_friction']:.3f} "
            f"({r['max_touchdown_friction']:.3f}) | {100 * r['share_touchdown_friction_lower']:.0f} % | "
            f"{r['median_peak_friction']:.2f} |")
    lines += ['', 'The numbers are in `torque_profile.json`; the robot run on ramped plans is in '
              'docs/decisions.md ("Issue 11: torque profile").', '']
    return lines


def render_markdown(atlas: Atlas, findings: Sequence[Finding], data: ReturnMapData | None, *,
                    source: str = '', torque_profile: Sequence[dict[str, Any]] = ()) -> str:
    lines = ['# TDR-SLIP fixed-point atlas: the paper\'s figures and findings', '']
    lines.append(f'Atlas: `{source}`.' if source else 'Atlas: (in memory).')
    lines += ['All quantities are dimensionless (l0 = m = g = 1); angles in degrees. A fixed point is '
              '*stable* when asymptotically or marginally stable (eq. 13). Every verdict below is computed '
              'from the atlas by the rule stated under "How each verdict is decided".', '']
    lines += ['## Atlas', '', '| item | value |', '|---|---|']
    lines += [f'| {k} | {_md_cell(v)} |' for k, v in atlas_summary(atlas)]
    lines += ['', '## Findings', '', '| id | the paper says | computed evidence | verdict |',
              '|---|---|---|---|']
    for f in findings:
        lines.append(f'| {f.id} | {_md_cell(f.statement)} | {_md_cell(f.evidence)} | **{f.verdict}** |')
    counts = {v: sum(f.verdict == v for f in findings) for v in dict.fromkeys(f.verdict for f in findings)}
    lines += ['', 'Summary: ' + ', '.join(f'{n} {v}' for v, n in counts.items()) + '.', '']
    lines += ['### How each verdict is decided', '']
    lines += [f'- **{f.id}**: {f.method}' for f in findings]
    lines += ['', 'Trends over damping or torque are *increasing* when the sequence never decreases and its '
              'last value exceeds its first. The numbers behind every row are in `findings.json`.', '']
    lines += render_torque_profile(torque_profile)
    lines += ['## Figures', '']
    if data is not None:
        lines += [f'### Fig. 3: return-map construction (c = {data.c:g}, tau = {data.tau:g})', '',
                  '![Fig. 3](fig3_return_map.png)', '',
                  f'(a) R-SLIP (energy-conserving) needs only the 1-D map alpha_n -> alpha_{{n+1}} at a '
                  f'given speed (v = {data.rslip_v:.2f}). (b.1) TDR-SLIP at landing angle '
                  f'{math.degrees(data.beta_b1):.0f} deg: v_{{n+1}} against v_n, one line per touchdown '
                  'angle; orange points are the speed fixed points v*(alpha) on the diagonal. (b.2) Along '
                  'that curve v*(alpha), alpha_{n+1} against alpha_n for several landing angles; orange '
                  'points are the atlas fixed points for those landing angles, where the curves cross the '
                  'diagonal. Gaps are states whose stride fails (e.g. the apex stays below touchdown '
                  'height).',
                  '']
    lines += ['### Fig. 4: R-SLIP fixed points', '', '![Fig. 4](fig4_rslip.png)', '',
              'Colour: touchdown speed v; o unstable, filled dot marginally stable, x asymptotically stable '
              '(R-SLIP cannot be asymptotically stable: its energy eigenvalue is 1).', '',
              '### Fig. 5: TDR-SLIP fixed points by damping', '', '![Fig. 5](fig5_tdrslip.png)', '',
              'One row per damping c, colour: torque tau, same symbols.', '',
              '### Stable fixed points per (c, tau)', '', '![stable counts](fig_stable_counts.png)', '',
              '### Average forward speed of the stable fixed points', '', '![speed](fig_speed.png)', '']
    lines += ['## Notes', '',
              '- Landing angle beta is the leg angle theta at touchdown with the spring at rest (eq. 1; '
              'measured from the horizontal to the upper segment), touchdown angle alpha the velocity '
              'angle below the horizontal (see the README, "Model conventions"). Finding (ii) depends on '
              'that reading of beta; the paper\'s figures are not available to check its axis.',
              '- Ranges and counts are limited by the swept grid: a range that ends at the last swept '
              'landing angle or torque is truncated there.',
              '- R-SLIP fixed points form one-parameter families in v; their count grows with the number '
              'of speeds swept, so comparisons with TDR-SLIP are normalised per swept cell or per landing '
              'angle (C1).', '']
    return '\n'.join(lines)


@dataclass(frozen=True)
class ReportFiles:
    report: Path
    findings_json: Path
    figures: tuple[Path, ...]
    findings: tuple[Finding, ...]


def _json_safe(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {str(k): _json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_safe(v) for v in x]
    if isinstance(x, (np.floating, np.integer)):
        return _json_safe(x.item())
    if isinstance(x, np.bool_):
        return bool(x)
    return x


def write_report(atlas: Atlas, out_dir: Path, *, source: str = '', fig3_c: float | None = None,
                 fig3_tau: float | None = None, map_resolution: tuple[int, int] = (160, 120),
                 tau_rises: Sequence[float] = DEFAULT_TAU_RISES, progress: Any = None) -> ReportFiles:
    """Write report.md, findings.json, torque_profile.json and the figures into ``out_dir``
    (created if missing). ``tau_rises``: torque rise times to continue the atlas' stable points
    to (empty: no torque-profile section)."""
    out_dir = Path(out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        msg = f'{out_dir}: cannot create the output directory ({exc.strerror or exc})'
        raise ReportError(msg) from None
    if not out_dir.is_dir():
        msg = f'{out_dir}: is not a directory'
        raise ReportError(msg)
    findings = compute_findings(atlas)
    study = torque_profile_study(atlas, tau_rises, progress=progress) if tau_rises else {}
    profile_rows = torque_profile_rows(study) if study else []
    c, tau, betas = choose_return_map_case(atlas, fig3_c, fig3_tau)
    data = return_map_data(atlas, c, tau, betas, n_v=map_resolution[0], n_alpha=map_resolution[1])
    paths = tuple(out_dir / name for name in FIGURES)
    try:
        plot_return_map(data, paths[0])
        plot_rslip(atlas, paths[1])
        plot_tdrslip(atlas, paths[2])
        plot_stable_counts(atlas, paths[3])
        plot_speed(atlas, paths[4])
        report = out_dir / 'report.md'
        report.write_text(render_markdown(atlas, findings, data, source=source,
                                          torque_profile=profile_rows) + '\n')
        (out_dir / 'torque_profile.json').write_text(json.dumps(_json_safe({
            'rows': profile_rows,
            'points': {repr(k): [None if q is None else vars(q) for q in v] for k, v in study.items()},
        }), indent=1) + '\n')
        fj = out_dir / 'findings.json'
        fj.write_text(json.dumps(_json_safe([{'id': f.id, 'statement': f.statement, 'verdict': f.verdict,
                                              'evidence': f.evidence, 'method': f.method,
                                              'numbers': f.numbers} for f in findings]), indent=1) + '\n')
    except OSError as exc:
        msg = f'{out_dir}: cannot write the report ({exc.strerror or exc})'
        raise ReportError(msg) from None
    return ReportFiles(report=report, findings_json=fj, figures=paths, findings=tuple(findings))
