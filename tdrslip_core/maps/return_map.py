"""The stride-to-stride return map P(v, alpha | beta), its fixed points and their stability.

Fixed points are seeded with the paper's two-step procedure (Section II, Fig. 3): for each
touchdown angle alpha, the fixed points of the speed map v -> v'(v, alpha) (b.1); along the
resulting curve v*(alpha), the fixed points of the angle map alpha -> alpha' (b.2). Seeds
are refined by Newton's method on P(x) - x = 0 to max|P(x*) - x*| < 1e-9, and duplicates are
merged. Stability follows eq. (13): the eigenvalues of the 2x2 Jacobian of P at x*,
by central differences (default) or the paper's 1 % forward difference.

R-SLIP (c = tau = 0) conserves energy, so v' = v for every state: its fixed points form
one-parameter families and are searched in alpha alone, for given touchdown speeds. Its
energy eigenvalue is 1, so its best fixed points are marginally stable.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.model.params import ModelParams, ParameterError
from tdrslip_core.model.stride import (
    DEFAULT_ATOL,
    DEFAULT_RTOL,
    DEFAULT_T_MAX,
    StrideResult,
    params_row,
    simulate_stride,
)

FloatArray = NDArray[np.float64]
ProgressCallback = Callable[[int, int], None]

ASYMPTOTICALLY_STABLE = 'asymptotically stable'
MARGINALLY_STABLE = 'marginally stable'
UNSTABLE = 'unstable'

#: |lambda| within this of 1 counts as 1 (marginal); the Jacobian is accurate to ~1e-8.
STABILITY_TOL = 1e-6
#: Required fixed-point residual max|P(x*) - x*|.
FIXED_POINT_TOL = 1e-9
#: Seeding only needs signs and rough roots: the grid is integrated at looser tolerances;
#: Newton refines at the default (tight) ones.
SEED_RTOL = 1e-8
SEED_ATOL = 1e-10


@dataclass(frozen=True)
class MapValues:
    """P at N states: next (v, alpha), ok flags and the raw kernel rows."""

    v: FloatArray
    alpha: FloatArray
    ok: NDArray[np.bool_]
    rows: FloatArray


def evaluate_map(params: ModelParams | Sequence[ModelParams], beta: FloatArray | float,
                 v: FloatArray | float, alpha: FloatArray | float, *, rtol: float = DEFAULT_RTOL,
                 atol: float = DEFAULT_ATOL, t_max: float = DEFAULT_T_MAX) -> MapValues:
    """The return map at many states at once (broadcast over beta, v, alpha), compiled.

    ``params`` is one model for all states or one per state.
    """
    from tdrslip_core.model import kernel as K

    b, vv, aa = np.broadcast_arrays(np.asarray(beta, dtype=np.float64),
                                    np.asarray(v, dtype=np.float64),
                                    np.asarray(alpha, dtype=np.float64))
    shape = b.shape
    b1 = b.ravel().copy()
    v1 = vv.ravel().copy()
    a1 = aa.ravel().copy()
    if isinstance(params, ModelParams):
        prow = np.tile(params_row(params), (b1.size, 1))
    else:
        prow = np.ascontiguousarray(np.stack([params_row(p) for p in params]))
        if prow.shape[0] != b1.size:
            msg = f'params has {prow.shape[0]} models for {b1.size} states'
            raise ParameterError(msg)
    rows = K.stride_batch(prow, b1, v1, a1, rtol, atol, t_max)
    ok = rows[:, K.O_STATUS] == K.OK
    return MapValues(v=rows[:, K.O_V].reshape(shape), alpha=rows[:, K.O_ALPHA].reshape(shape),
                     ok=ok.reshape(shape), rows=rows.reshape((*shape, K.NOUT)))


def classify(eigenvalues: Sequence[complex], tol: float = STABILITY_TOL) -> str:
    """Eq. (13) classes: all |lambda| < 1 asymptotically stable; one |lambda| = 1 (within
    ``tol``) and none above, marginally stable; any |lambda| > 1 + tol, unstable."""
    mags = [abs(e) for e in eigenvalues]
    if any(m > 1.0 + tol for m in mags):
        return UNSTABLE
    if any(m >= 1.0 - tol for m in mags):
        return MARGINALLY_STABLE
    return ASYMPTOTICALLY_STABLE


def map_jacobian(params: ModelParams, beta: float, v: float, alpha: float, *,
                 method: Literal['central', 'forward'] = 'central', rel_step: float | None = None,
                 rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL) -> FloatArray:
    """Jacobian of P = (v', alpha') with respect to (v, alpha), eq. (13).

    'central': central differences with relative step 1e-5 (error ~1e-8 at the default
    tolerances). 'forward': the paper's forward difference with a 1 % perturbation.
    """
    if method == 'central':
        h = 1e-5 if rel_step is None else rel_step
        hv, ha = h * max(v, 1e-3), h * max(alpha, 1e-2)
        vs = np.array([v + hv, v - hv, v, v])
        als = np.array([alpha, alpha, alpha + ha, alpha - ha])
        m = evaluate_map(params, beta, vs, als, rtol=rtol, atol=atol)
        if not m.ok.all():
            return np.full((2, 2), np.nan)
        jac = np.array([[(m.v[0] - m.v[1]) / (2 * hv), (m.v[2] - m.v[3]) / (2 * ha)],
                        [(m.alpha[0] - m.alpha[1]) / (2 * hv), (m.alpha[2] - m.alpha[3]) / (2 * ha)]])
        return jac
    if method == 'forward':
        h = 0.01 if rel_step is None else rel_step
        hv, ha = h * v, h * alpha
        vs = np.array([v, v + hv, v])
        als = np.array([alpha, alpha, alpha + ha])
        m = evaluate_map(params, beta, vs, als, rtol=rtol, atol=atol)
        if not m.ok.all():
            return np.full((2, 2), np.nan)
        return np.array([[(m.v[1] - m.v[0]) / hv, (m.v[2] - m.v[0]) / ha],
                         [(m.alpha[1] - m.alpha[0]) / hv, (m.alpha[2] - m.alpha[0]) / ha]])
    msg = f"method = {method!r} must be 'central' or 'forward'"
    raise ParameterError(msg)


@dataclass(frozen=True)
class FixedPoint:
    """A period-1 running motion: P(v, alpha | beta) = (v, alpha)."""

    params: ModelParams
    beta: float
    v: float
    alpha: float
    residual: float
    eigenvalues: tuple[complex, complex]
    stability: str
    stride: StrideResult = field(repr=False)

    @property
    def stability_margin(self) -> float:
        """1 - max|lambda| (positive for asymptotically stable)."""
        return 1.0 - max(abs(e) for e in self.eigenvalues)

    @property
    def period(self) -> float:
        return self.stride.period

    @property
    def duty_factor(self) -> float:
        return self.stride.duty_factor

    @property
    def flight_fraction(self) -> float:
        return self.stride.flight_fraction

    @property
    def average_speed(self) -> float:
        return self.stride.average_speed

    @property
    def stride_length(self) -> float:
        return self.stride.stride_length

    @property
    def peak_friction(self) -> float:
        return self.stride.peak_friction

    @property
    def reverse_rotation(self) -> bool:
        return self.stride.reverse_rotation


@dataclass(frozen=True)
class SearchGrid:
    """Seeding grid of the two-step procedure."""

    v_min: float = 0.2
    v_max: float = 5.0
    n_v: int = 48
    alpha_min: float = math.radians(0.5)
    alpha_max: float = math.radians(89.5)
    n_alpha: int = 72

    def __post_init__(self) -> None:
        if not 0.0 < self.v_min < self.v_max or not math.isfinite(self.v_max):
            msg = f'v range ({self.v_min!r}, {self.v_max!r}) must satisfy 0 < v_min < v_max'
            raise ParameterError(msg)
        if not 0.0 < self.alpha_min < self.alpha_max < math.pi / 2:
            msg = (f'alpha range ({self.alpha_min!r}, {self.alpha_max!r}) rad must lie in '
                   f'(0, pi/2) with alpha_min < alpha_max')
            raise ParameterError(msg)
        if self.n_v < 2 or self.n_alpha < 2:
            msg = f'n_v = {self.n_v!r} and n_alpha = {self.n_alpha!r} must be >= 2'
            raise ParameterError(msg)

    def v_values(self) -> FloatArray:
        return np.linspace(self.v_min, self.v_max, self.n_v)

    def alpha_values(self) -> FloatArray:
        return np.linspace(self.alpha_min, self.alpha_max, self.n_alpha)


def _sign_change_roots(x: FloatArray, f: FloatArray, ok: NDArray[np.bool_]) -> list[float]:
    """Linear-interpolated roots of f between neighbouring ok samples of opposite sign."""
    roots = []
    for j in range(x.size - 1):
        if ok[j] and ok[j + 1] and f[j] * f[j + 1] <= 0.0 and f[j] != f[j + 1]:
            roots.append(float(x[j] - f[j] * (x[j + 1] - x[j]) / (f[j + 1] - f[j])))
    return roots


def _feasibility_edges(params: ModelParams, beta: float, vs: FloatArray, als: FloatArray,
                       ok: NDArray[np.bool_], *, rtol: float, atol: float, iters: int = 10
                       ) -> list[list[tuple[float, float]]]:
    """Per alpha row, points (v, v' - v) just inside each edge of the feasible v interval.

    Fixed points often sit close to where strides start failing (e.g. the apex no longer
    reaches the touchdown height); a grid alone would miss a sign change between a failed
    and a feasible sample. Each edge is bisected (batched over all edges) to ~1e-9 of v.
    """
    lo_list: list[float] = []
    hi_list: list[float] = []
    row_of: list[int] = []
    for i in range(als.size):
        for j in range(vs.size - 1):
            if ok[i, j] != ok[i, j + 1]:
                lo_list.append(float(vs[j]))
                hi_list.append(float(vs[j + 1]))
                row_of.append(i)
    edges: list[list[tuple[float, float]]] = [[] for _ in range(als.size)]
    if not row_of:
        return edges
    lo = np.array(lo_list)
    hi = np.array(hi_list)
    a = als[np.array(row_of)]
    ok_lo = np.array([ok[i, int(np.searchsorted(vs, v))] for i, v in zip(row_of, lo, strict=True)])
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        m = evaluate_map(params, beta, mid, a, rtol=rtol, atol=atol)
        same_as_lo = m.ok == ok_lo
        lo = np.where(same_as_lo, mid, lo)
        hi = np.where(same_as_lo, hi, mid)
    inside = np.where(ok_lo, lo, hi)
    m = evaluate_map(params, beta, inside, a, rtol=rtol, atol=atol)
    for k, i in enumerate(row_of):
        if m.ok[k]:
            edges[i].append((float(inside[k]), float(m.v[k] - inside[k])))
    return edges


def two_step_seeds(params: ModelParams, beta: float, grid: SearchGrid, *,
                   rtol: float = SEED_RTOL, atol: float = SEED_ATOL) -> list[tuple[float, float]]:
    """Seeds (v, alpha) for one landing angle by the paper's two-step procedure (Fig. 3b)."""
    vs = grid.v_values()
    als = grid.alpha_values()
    aa, vv = np.meshgrid(als, vs, indexing='ij')
    m = evaluate_map(params, beta, vv, aa, rtol=rtol, atol=atol)
    fv = m.v - vv
    edges = _feasibility_edges(params, beta, vs, als, m.ok, rtol=rtol, atol=atol)
    # Step 1 (Fig. 3 b.1): the speed map's fixed points for each touchdown angle.
    curve: list[list[float]] = []
    for i in range(als.size):
        pts = [(float(vs[j]), float(fv[i, j])) for j in range(vs.size) if m.ok[i, j]] + edges[i]
        pts.sort()
        # Only neighbours that are both feasible with no failed grid point between them.
        xs = np.array([q[0] for q in pts])
        fs = np.array([q[1] for q in pts])
        okk = np.ones(xs.size, dtype=bool)
        roots = []
        for j in range(xs.size - 1):
            between = (vs > xs[j]) & (vs < xs[j + 1])
            if np.any(between):
                continue
            roots.extend(_sign_change_roots(xs[j:j + 2], fs[j:j + 2], okk[j:j + 2]))
        curve.append(roots)
    pts_a = [als[i] for i in range(als.size) for _ in curve[i]]
    pts_v = [vstar for i in range(als.size) for vstar in curve[i]]
    if not pts_v:
        return []
    # Step 2 (Fig. 3 b.2): the angle map along the curve v*(alpha).
    mc = evaluate_map(params, beta, np.array(pts_v), np.array(pts_a), rtol=rtol, atol=atol)
    ga = mc.alpha - np.array(pts_a)
    idx = 0
    branch_g: list[list[tuple[float, float, bool]]] = []
    for i in range(als.size):
        row = []
        for vstar in curve[i]:
            row.append((vstar, float(ga[idx]), bool(mc.ok[idx])))
            idx += 1
        branch_g.append(row)
    dv_link = 3.0 * (vs[1] - vs[0])
    seeds: list[tuple[float, float]] = []
    for i in range(als.size - 1):
        for v0, g0, ok0 in branch_g[i]:
            if not ok0 or not branch_g[i + 1]:
                continue
            v1, g1, ok1 = min(branch_g[i + 1], key=lambda e: abs(e[0] - v0))
            if not ok1 or abs(v1 - v0) > dv_link:
                continue
            if g0 * g1 <= 0.0 and g0 != g1:
                w = g0 / (g0 - g1)
                seeds.append((v0 + w * (v1 - v0), float(als[i] + w * (als[i + 1] - als[i]))))
    return seeds


def alpha_seeds(params: ModelParams, beta: float, v: float, grid: SearchGrid, *,
                rtol: float = SEED_RTOL, atol: float = SEED_ATOL) -> list[tuple[float, float]]:
    """Seeds for a conservative model at fixed touchdown speed v: roots of alpha' - alpha."""
    als = grid.alpha_values()
    m = evaluate_map(params, beta, v, als, rtol=rtol, atol=atol)
    return [(v, a) for a in _sign_change_roots(als, m.alpha - als, m.ok)]


def newton_refine(params: ModelParams, beta: float, v0: float, alpha0: float, *,
                  fix_v: bool = False, tol: float = FIXED_POINT_TOL, max_iter: int = 40,
                  rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL
                  ) -> tuple[float, float, float] | None:
    """Newton's method on P(x) - x = 0 from (v0, alpha0); None if it does not converge.

    With ``fix_v`` (conservative models) only alpha is solved; v' = v holds by energy.
    Returns (v*, alpha*, max|P(x*) - x*|).
    """
    v, a = v0, alpha0
    h = 1e-6
    for _ in range(max_iter):
        vs = np.array([v, v + h, v - h, v, v])
        als = np.array([a, a, a, a + h, a - h])
        m = evaluate_map(params, beta, vs, als, rtol=rtol, atol=atol)
        if not m.ok[0]:
            return None
        rv, ra = float(m.v[0] - v), float(m.alpha[0] - a)
        res = abs(ra) if fix_v else max(abs(rv), abs(ra))
        if res < tol:
            return v, a, max(abs(rv), abs(ra))
        if not m.ok.all():
            return None
        j11 = (m.v[1] - m.v[2]) / (2 * h) - 1.0
        j12 = (m.v[3] - m.v[4]) / (2 * h)
        j21 = (m.alpha[1] - m.alpha[2]) / (2 * h)
        j22 = (m.alpha[3] - m.alpha[4]) / (2 * h) - 1.0
        if fix_v:
            if j22 == 0.0:
                return None
            dv, da = 0.0, -ra / j22
        else:
            det = j11 * j22 - j12 * j21
            if det == 0.0 or not math.isfinite(det):
                return None
            dv = -(j22 * rv - j12 * ra) / det
            da = -(-j21 * rv + j11 * ra) / det
        # Damped step: keep inside a trust region and inside the map's domain.
        scale = min(1.0, 0.25 / max(abs(dv), 1e-300), 0.1 / max(abs(da), 1e-300))
        for _ in range(8):
            v_new, a_new = v + scale * dv, a + scale * da
            if v_new > 0.0 and 0.0 < a_new < math.pi / 2:
                mt = evaluate_map(params, beta, v_new, a_new, rtol=rtol, atol=atol)
                if bool(mt.ok):
                    break
            scale *= 0.5
        else:
            return None
        v, a = float(v_new), float(a_new)
    return None


def fixed_point_at(params: ModelParams, beta: float, v: float, alpha: float, *,
                   jacobian: Literal['central', 'forward'] = 'central',
                   stability_tol: float = STABILITY_TOL) -> FixedPoint:
    """Describe a (refined) fixed point: residual, eigenvalues, class and its stride."""
    stride = simulate_stride(params, beta, v, alpha, samples=0)
    residual = max(abs(stride.next_v - v), abs(stride.next_alpha - alpha))
    jac = map_jacobian(params, beta, v, alpha, method=jacobian)
    if np.all(np.isfinite(jac)):
        ev = np.linalg.eigvals(jac)
        eig = (complex(ev[0]), complex(ev[1]))
        eig = tuple(sorted(eig, key=lambda e: -abs(e)))  # type: ignore[assignment]
    else:
        eig = (complex(math.nan), complex(math.nan))
    stability = classify(eig, stability_tol) if all(math.isfinite(abs(e)) for e in eig) else UNSTABLE
    return FixedPoint(params=params, beta=beta, v=v, alpha=alpha, residual=residual,
                      eigenvalues=eig, stability=stability, stride=stride)


def find_fixed_points(params: ModelParams, betas: Sequence[float] | FloatArray, *,
                      grid: SearchGrid | None = None,
                      v_values: Sequence[float] | FloatArray | None = None,
                      jacobian: Literal['central', 'forward'] = 'central',
                      stability_tol: float = STABILITY_TOL, tol: float = FIXED_POINT_TOL,
                      progress: ProgressCallback | None = None) -> list[FixedPoint]:
    """All fixed points over landing angles ``betas`` (rad), sorted by (beta, v).

    For a conservative model (c = tau = 0) ``v_values`` gives the touchdown speeds to search
    (default: the grid's v values); otherwise it must be None.
    """
    g = SearchGrid() if grid is None else grid
    conservative = params.is_conservative
    if v_values is not None and not conservative:
        msg = 'v_values applies to R-SLIP only (c = tau = 0): a dissipative model selects v itself'
        raise ParameterError(msg)
    speeds = np.asarray(g.v_values() if v_values is None else v_values, dtype=np.float64)
    betas = np.asarray(betas, dtype=np.float64)
    if betas.ndim != 1 or not np.all(np.isfinite(betas)) or np.any(betas <= 0) or np.any(betas >= math.pi):
        msg = 'betas must be finite landing angles in (0, pi) rad'
        raise ParameterError(msg)
    found: list[FixedPoint] = []
    for ib, beta in enumerate(betas):
        b = float(beta)
        if conservative:
            seeds = [s for vv in speeds for s in alpha_seeds(params, b, float(vv), g)]
        else:
            seeds = two_step_seeds(params, b, g)
        refined: list[tuple[float, float, float]] = []
        for v0, a0 in seeds:
            res = newton_refine(params, b, v0, a0, fix_v=conservative, tol=tol)
            if res is None:
                continue
            if any(abs(res[0] - r[0]) < 1e-6 and abs(res[1] - r[1]) < 1e-6 for r in refined):
                continue
            refined.append(res)
        for v, a, _ in sorted(refined):
            found.append(fixed_point_at(params, b, v, a, jacobian=jacobian,
                                        stability_tol=stability_tol))
        if progress is not None:
            progress(ib + 1, betas.size)
    return found
