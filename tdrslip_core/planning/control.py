"""Stride-to-stride control of the return map: linearisation, gains, closed-loop strides.

Step-to-step control in the sense of Carver, Cowan and Guckenheimer ("Lateral stability of
the spring-mass hopper suggests a two-step control strategy for running", Chaos 19, 2009):
the return map P(x, u) of eq. (13) is a discrete system with state x = (v, alpha) at
touchdown and per-stride inputs u (landing angle beta, torque tau, torque rise time
tau_rise). At a fixed point P(x*, u*) = x* the implicit function theorem gives the
linearisation x' - x* ~ A (x - x*) + B (u - u*), with A = dP/dx (the eq.-(13) Jacobian)
and B = dP/du. A stride-to-stride controller sets u = u* - K (x - x*), clamped to the
inputs the atlas covers:

- deadbeat: K = B^+ A (pseudo-inverse), so A - B K = 0 when B has full row rank 2 - one
  stride to return, to first order. With more than two inputs B^+ picks the smallest input
  change in the inputs' scaled units (``InputBounds`` spans);
- discrete LQR: K = (R + B' S B)^-1 B' S A with S from scipy.linalg.solve_discrete_are.

Finite-difference step (``DEFAULT_REL_STEP``): a central difference has truncation error
~ h^2 |P'''| / 6 and rounding/integration error ~ eps / h, where eps is the map's own
error at rtol 1e-11 (event location included), so the total is smallest near
h ~ eps^(1/3) ~ 1e-4 (docs/decisions.md, "Issue 15", measures the plateau).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.maps.return_map import evaluate_map
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import DEFAULT_ATOL, DEFAULT_RTOL, simulate_stride

FloatArray = NDArray[np.float64]

#: Per-stride inputs the map can be differentiated by (ModelParams / stride argument names).
INPUT_NAMES: tuple[str, ...] = ('beta', 'tau', 'tau_rise')
#: The default input set: square B (2 states, 2 inputs), so deadbeat is exact to first order.
DEFAULT_INPUTS: tuple[str, ...] = ('beta', 'tau')
#: Relative finite-difference step, ~eps^(1/3) for the map's error eps ~ 1e-11 (module doc).
DEFAULT_REL_STEP = 1e-4


class ControlError(ValueError):
    """A linearisation or controller that cannot be built as asked."""


def _spec_range(name: str) -> tuple[float, float]:
    from tdrslip_core.maps.atlas import AtlasSpec

    spec = AtlasSpec()
    if name == 'tau_rise':
        return spec.tau_rise, spec.tau_rise
    values = getattr(spec, f'{name}_values')
    return float(min(values)), float(max(values))


@dataclass(frozen=True)
class InputBounds:
    """The valid range of each per-stride input, lower <= upper; by default the default
    atlas grid's (``AtlasSpec``: one tau_rise per atlas, so that input is pinned to it)."""

    beta: tuple[float, float] = field(default_factory=lambda: _spec_range('beta'))
    tau: tuple[float, float] = field(default_factory=lambda: _spec_range('tau'))
    tau_rise: tuple[float, float] = field(default_factory=lambda: _spec_range('tau_rise'))

    def __post_init__(self) -> None:
        for name in INPUT_NAMES:
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                msg = f'{name} bounds ({lo!r}, {hi!r}) must be finite with lower <= upper'
                raise ControlError(msg)
        if self.tau[0] < 0.0 or self.tau_rise[0] < 0.0:
            msg = f'tau and tau_rise bounds must be >= 0, got {self.tau!r} and {self.tau_rise!r}'
            raise ControlError(msg)
        if not 0.0 < self.beta[0] <= self.beta[1] < math.pi:
            msg = f'beta bounds {self.beta!r} rad must lie in (0, pi)'
            raise ControlError(msg)

    @classmethod
    def from_atlas(cls, beta_values: Sequence[float], tau_values: Sequence[float],
                   tau_rise: float = 0.0) -> InputBounds:
        """Bounds from an atlas's grid (``AtlasSpec.beta_values`` / ``tau_values``); an atlas
        has one tau_rise, so that input is pinned to it."""
        if not beta_values or not tau_values:
            msg = 'beta_values and tau_values must not be empty'
            raise ControlError(msg)
        return cls(beta=(float(min(beta_values)), float(max(beta_values))),
                   tau=(float(min(tau_values)), float(max(tau_values))),
                   tau_rise=(float(tau_rise), float(tau_rise)))

    def lower(self, inputs: Sequence[str]) -> FloatArray:
        return np.array([getattr(self, n)[0] for n in inputs], dtype=np.float64)

    def upper(self, inputs: Sequence[str]) -> FloatArray:
        return np.array([getattr(self, n)[1] for n in inputs], dtype=np.float64)

    def span(self, inputs: Sequence[str]) -> FloatArray:
        """Range width of each input (a scale for least-norm deadbeat; 1 where the range is
        a single value)."""
        w = self.upper(inputs) - self.lower(inputs)
        return np.where(w > 0.0, w, 1.0)


def _check_inputs(inputs: Sequence[str]) -> tuple[str, ...]:
    names = tuple(inputs)
    bad = [n for n in names if n not in INPUT_NAMES]
    if bad or not names or len(set(names)) != len(names):
        msg = f'inputs = {names!r} must be distinct names from {INPUT_NAMES!r}'
        raise ControlError(msg)
    return names


@dataclass(frozen=True)
class OperatingPoint:
    """A fixed point of the return map with its inputs: P(x*, u*) = x*."""

    params: ModelParams
    beta: float
    v: float
    alpha: float

    @property
    def x(self) -> FloatArray:
        return np.array([self.v, self.alpha])

    def input_values(self, inputs: Sequence[str]) -> FloatArray:
        return np.array([self.beta if n == 'beta' else float(getattr(self.params, n))
                         for n in inputs], dtype=np.float64)

    def with_inputs(self, inputs: Sequence[str], u: Sequence[float] | FloatArray
                    ) -> tuple[ModelParams, float]:
        """(params, beta) with the named inputs set to ``u``."""
        beta = self.beta
        changes: dict[str, float] = {}
        for n, val in zip(inputs, u, strict=True):
            if n == 'beta':
                beta = float(val)
            else:
                changes[n] = float(val)
        return (self.params.replace(**changes) if changes else self.params), beta


@dataclass(frozen=True)
class Linearization:
    """x' - x* ~ A (x - x*) + B (u - u*) at ``point``; state (v, alpha), inputs ``inputs``.

    ``steps``: the absolute difference step of each state then input variable.
    ``one_sided``: inputs differenced one-sided (second order) because u* is on the lower
    edge of the model's domain (tau_rise = 0 or tau = 0).
    """

    point: OperatingPoint
    inputs: tuple[str, ...]
    A: FloatArray
    B: FloatArray
    steps: FloatArray
    one_sided: tuple[str, ...] = ()

    @property
    def eigenvalues(self) -> FloatArray:
        """Open-loop eigenvalues of A, eq. (13) (complex array)."""
        return np.asarray(np.linalg.eigvals(self.A))

    @property
    def spectral_radius(self) -> float:
        return float(np.max(np.abs(self.eigenvalues)))


#: How a state or input is perturbed: (kind, name); kind 'x' is the state.
_Var = tuple[Literal['x', 'u'], str]


def _steps(point: OperatingPoint, inputs: Sequence[str], rel_step: float) -> FloatArray:
    """Absolute steps: relative to the value, with a floor of one unit of the variable's
    natural scale (speed ~1, angles ~1 rad, tau ~1, tau_rise ~1) so zero values work."""
    vals = [point.v, point.alpha, *point.input_values(inputs)]
    return np.array([rel_step * max(abs(x), 1.0) for x in vals], dtype=np.float64)


def _difference_plan(point: OperatingPoint, inputs: Sequence[str], steps: FloatArray
                     ) -> tuple[list[tuple[ModelParams, float, float, float]], list[str]]:
    """Evaluation states for every column: central (+h, -h) or, on a lower domain edge
    (tau_rise or tau at 0), one-sided (+h, +2h)."""
    base_u = point.input_values(inputs)
    states: list[tuple[ModelParams, float, float, float]] = []
    one_sided: list[str] = []
    variables: list[_Var] = [('x', 'v'), ('x', 'alpha'), *(('u', n) for n in inputs)]
    for j, (kind, name) in enumerate(variables):
        h = float(steps[j])
        edge = kind == 'u' and name in ('tau', 'tau_rise') and base_u[j - 2] - h < 0.0
        if edge:
            one_sided.append(name)
        offsets = (h, 2.0 * h) if edge else (h, -h)
        for d in offsets:
            v, a = point.v, point.alpha
            params, beta = point.params, point.beta
            if kind == 'x':
                if name == 'v':
                    v += d
                else:
                    a += d
            else:
                u = base_u.copy()
                u[j - 2] += d
                params, beta = point.with_inputs(inputs, u)
            states.append((params, beta, v, a))
    return states, one_sided


def _assemble(values: FloatArray, base: FloatArray, steps: FloatArray, n_inputs: int,
              one_sided_cols: Sequence[int]) -> tuple[FloatArray, FloatArray]:
    """Columns from the evaluations: central (f+ - f-) / 2h, one-sided
    (-3 f0 + 4 f(h) - f(2h)) / 2h (both second order)."""
    cols = []
    for j in range(2 + n_inputs):
        f1, f2 = values[2 * j], values[2 * j + 1]
        if j in one_sided_cols:
            cols.append((-3.0 * base + 4.0 * f1 - f2) / (2.0 * steps[j]))
        else:
            cols.append((f1 - f2) / (2.0 * steps[j]))
    jac = np.stack(cols, axis=1)
    return jac[:, :2], jac[:, 2:]


def linearize(point: OperatingPoint, inputs: Sequence[str] = DEFAULT_INPUTS, *,
              rel_step: float = DEFAULT_REL_STEP, rtol: float = DEFAULT_RTOL,
              atol: float = DEFAULT_ATOL,
              method: Literal['compiled', 'reference'] = 'compiled') -> Linearization:
    """A = dP/dx and B = dP/du at ``point`` by second-order finite differences.

    'compiled' evaluates all 2 (2 + m) + 1 strides in one batched kernel call
    (``return_map.evaluate_map``); 'reference' runs each with scipy's solve_ivp stride, an
    independent check of the same quantities.
    """
    names = _check_inputs(inputs)
    if not 0.0 < rel_step < 0.1:
        msg = f'rel_step = {rel_step!r} must lie in (0, 0.1)'
        raise ControlError(msg)
    steps = _steps(point, names, rel_step)
    states, one_sided = _difference_plan(point, names, steps)
    if method == 'compiled':
        batch = [*states, (point.params, point.beta, point.v, point.alpha)]
        m = evaluate_map([s[0] for s in batch], np.array([s[1] for s in batch]),
                         np.array([s[2] for s in batch]), np.array([s[3] for s in batch]),
                         rtol=rtol, atol=atol)
        ok = bool(np.all(m.ok))
        values = np.stack([m.v[:-1], m.alpha[:-1]], axis=1)
        base = np.array([float(m.v[-1]), float(m.alpha[-1])])
    elif method == 'reference':
        rs = [simulate_stride(p, b, v, a, samples=0, rtol=rtol, atol=atol, method='reference')
              for p, b, v, a in states]
        r0 = simulate_stride(point.params, point.beta, point.v, point.alpha, samples=0,
                             rtol=rtol, atol=atol, method='reference')
        ok = r0.ok and all(r.ok for r in rs)
        values = np.array([[r.next_v, r.next_alpha] for r in rs])
        base = np.array([r0.next_v, r0.next_alpha])
    else:
        msg = f"method = {method!r} must be 'compiled' or 'reference'"
        raise ControlError(msg)
    if not ok:
        msg = (f'a perturbed stride failed at beta = {point.beta!r}, v = {point.v!r}, '
               f'alpha = {point.alpha!r} (rel_step {rel_step!r}): the point is on the map\'s '
               f'feasibility edge')
        raise ControlError(msg)
    cols = [2 + names.index(n) for n in one_sided]
    a_mat, b_mat = _assemble(values, base, steps, len(names), cols)
    return Linearization(point=point, inputs=names, A=a_mat, B=b_mat, steps=steps,
                         one_sided=tuple(one_sided))


def deadbeat_gain(lin: Linearization, bounds: InputBounds | None = None) -> FloatArray:
    """K = B^+ A: A - B K = 0 when rank B = 2 (one-stride return to first order).

    The pseudo-inverse is taken in inputs scaled by their ``bounds`` spans, so with more
    than two inputs the least-norm change is spread over the inputs' ranges, not their units.
    """
    if np.linalg.matrix_rank(lin.B) < 2:
        msg = (f'B for inputs {lin.inputs!r} has rank {np.linalg.matrix_rank(lin.B)} < 2: '
               f'no one-stride deadbeat; use lqr_gain')
        raise ControlError(msg)
    s = np.diag((bounds or InputBounds()).span(lin.inputs))
    return np.asarray(s @ np.linalg.pinv(lin.B @ s) @ lin.A)


def lqr_gain(lin: Linearization, q: FloatArray | Sequence[float] | None = None,
             r: FloatArray | Sequence[float] | None = None) -> FloatArray:
    """Discrete LQR: min sum x' Q x + u' R u; K = (R + B' S B)^-1 B' S A, S from the DARE.

    ``q``, ``r``: diagonals (or full matrices); default identity on the state and on the
    inputs (v, alpha and beta, tau are all of order 1 in the dimensionless model).
    """
    from scipy.linalg import solve_discrete_are

    m = len(lin.inputs)
    qm = np.eye(2) if q is None else np.asarray(q, dtype=np.float64)
    rm = np.eye(m) if r is None else np.asarray(r, dtype=np.float64)
    qm = np.diag(qm) if qm.ndim == 1 else qm
    rm = np.diag(rm) if rm.ndim == 1 else rm
    if qm.shape != (2, 2) or rm.shape != (m, m):
        msg = f'q must be 2x2 (or 2 diagonal values) and r {m}x{m}, got {qm.shape} and {rm.shape}'
        raise ControlError(msg)
    s = solve_discrete_are(lin.A, lin.B, qm, rm)
    return np.asarray(np.linalg.solve(rm + lin.B.T @ s @ lin.B, lin.B.T @ s @ lin.A))


@dataclass(frozen=True)
class StrideController:
    """u = clamp(u* - K (x - x*)) for the next stride, from the touchdown state x."""

    lin: Linearization
    K: FloatArray
    bounds: InputBounds = field(default_factory=InputBounds)

    def __post_init__(self) -> None:
        if self.K.shape != (len(self.lin.inputs), 2):
            msg = f'K has shape {self.K.shape}, expected ({len(self.lin.inputs)}, 2)'
            raise ControlError(msg)

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.lin.inputs

    @property
    def closed_loop_matrix(self) -> FloatArray:
        """A - B K, the linearised stride-to-stride map with the controller."""
        return np.asarray(self.lin.A - self.lin.B @ self.K)

    @property
    def closed_loop_radius(self) -> float:
        return float(np.max(np.abs(np.linalg.eigvals(self.closed_loop_matrix))))

    def command(self, v: float, alpha: float) -> FloatArray:
        """The next stride's inputs (in ``inputs`` order), clamped to ``bounds``."""
        p = self.lin.point
        u = p.input_values(self.inputs) - self.K @ (np.array([v, alpha]) - p.x)
        return np.clip(u, self.bounds.lower(self.inputs), self.bounds.upper(self.inputs))

    def command_dict(self, v: float, alpha: float) -> Mapping[str, float]:
        return dict(zip(self.inputs, (float(x) for x in self.command(v, alpha)), strict=True))


@dataclass(frozen=True)
class StrideRun:
    """Touchdown states of N strides of the nonlinear map (index 0: the initial state),
    the inputs used for each stride and why it stopped early (``failure``; '' if not)."""

    v: FloatArray
    alpha: FloatArray
    inputs: tuple[str, ...]
    u: FloatArray
    failure: str = ''

    @property
    def strides(self) -> int:
        return int(self.u.shape[0])

    def speed_error(self, v_star: float) -> FloatArray:
        """|v_k - v*| / v* for every touchdown k."""
        return np.asarray(np.abs(self.v - v_star) / v_star)

    def strides_to_within(self, v_star: float, fraction: float) -> int | None:
        """First stride index k from which |v - v*| / v* <= fraction stays true, or None."""
        err = self.speed_error(v_star)
        inside = err <= fraction
        for k in range(err.size):
            if bool(np.all(inside[k:])):
                return k
        return None


def simulate_strides(point: OperatingPoint, v0: float, alpha0: float, n: int, *,
                     controller: StrideController | None = None,
                     rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL) -> StrideRun:
    """Iterate the nonlinear return map for ``n`` strides from (v0, alpha0).

    With ``controller`` each stride's inputs come from its touchdown state; without one the
    inputs stay at the fixed point's (open loop, the paper's method).
    """
    if n < 0:
        msg = f'n = {n!r} must be >= 0'
        raise ControlError(msg)
    inputs = controller.inputs if controller is not None else DEFAULT_INPUTS
    u_star = point.input_values(inputs)
    vs, als, us = [float(v0)], [float(alpha0)], []
    failure = ''
    for _ in range(n):
        u = controller.command(vs[-1], als[-1]) if controller is not None else u_star
        params, beta = point.with_inputs(inputs, u)
        m = evaluate_map(params, beta, vs[-1], als[-1], rtol=rtol, atol=atol)
        us.append(np.asarray(u, dtype=np.float64))
        if not bool(m.ok):
            from tdrslip_core.model import kernel as K
            from tdrslip_core.model.failures import Failure

            failure = Failure(int(np.asarray(m.rows).reshape(-1)[K.O_STATUS])).reason
            break
        vs.append(float(m.v))
        als.append(float(m.alpha))
    u_arr = np.array(us, dtype=np.float64).reshape(len(us), len(inputs))
    return StrideRun(v=np.array(vs), alpha=np.array(als), inputs=inputs, u=u_arr, failure=failure)
