"""Template to anchor: what the simulated hexapod does with a TDR-SLIP plan, identified from runs.

The robot (the anchor) runs a plan open loop: the stance tripod's hips follow theta(t), the other
tripod recirculates on the gait's schedule. It does not run exactly as the template: its flights
are shorter than the plan's (the next tripod touches down early), and the longer the planned
flight the larger the gap, so long-period plans underrun (docs/decisions.md, issue 11, has the
measurements and the candidates ruled out). The error is systematic in the plan's stance and
flight times, so it is identified rather than modelled:

    rho = v_anchor / v_template  ~  a0 + sum_k a_k x_k          (least squares)
    FF_anchor                   ~  b0 + b1 T_s + b2 T_f

over runs of the robot alone on a family of plans (``tdrslip anchor identify``, which writes the
coefficients next to the robot config, config/anchor.yaml). T_s, T_f: the plan's stance and
flight times (s). The ratio's features x_k are one of RATIO_DESIGNS (the plan's T_s, T_f, template
speed v, landing angle beta, torque tau~), chosen per setting as the one with the least
leave-one-out prediction error over the runs (``fit_anchor_model``). Both fits carry their
residual s.d. and the (T_s, T_f) box they were identified on; a prediction outside it says so.
The ratio's prediction carries its standard error at the plan, from the fit's covariance.

Use (``template_speed_for``): to have the anchor run at v, plan the template at v / rho(plan),
iterated because rho depends on the plan the planner picks at that speed. ``AnchorPrediction``
also gives the anchor's flight fraction, so a planner can prefer plans whose flight fraction the
anchor reproduces (``flight_gap``).

Pure numbers: no files, no ROS, no simulator (the identification runs live in tdrslip_ros).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, TypeVar

import numpy as np

#: Fewest usable runs for planes (three coefficients and a residual); fewer give constants.
MIN_SAMPLES = 5
FORMAT = 'tdrslip-anchor-1'
#: Plan features a ratio model may use: T_s, T_f (s), v (the plan's template speed, m/s), beta
#: (landing angle, deg), tau (tau~).
FEATURES = ('T_s', 'T_f', 'v', 'beta', 'tau')
#: The ratio designs ``fit_anchor_model`` chooses from (least leave-one-out error): a constant, the
#: plane in (T_s, T_f), and that plane with the speed, then with the landing angle and torque.
RATIO_DESIGNS: tuple[tuple[str, ...], ...] = ((), ('T_s', 'T_f'), ('T_s', 'T_f', 'v'),
                                              ('T_s', 'T_f', 'v', 'beta', 'tau'))
#: The design of a file that names none (format 1 before RATIO_DESIGNS): the plane.
PLANE = ('T_s', 'T_f')


class AnchorError(ValueError):
    """An anchor model or identification is unusable; the message names the value."""


@dataclass(frozen=True)
class AnchorSample:
    """One identification run: the plan (template) and what the robot did with it.

    stance_s, flight_s: the plan's T_s and T_f; template_speed: the plan's average speed (m/s);
    anchor_speed: the robot's whole-body CoM speed over the measurement window (m/s);
    anchor_flight_fraction: share of that window with no rim on the ground; fault: why the run
    ended before the window was complete (None: it was), such runs are not fitted.
    """

    label: str
    stance_s: float
    flight_s: float
    template_speed: float
    anchor_speed: float
    anchor_flight_fraction: float
    fault: str | None = None
    setting: str = ''  # the leg setting (damper) of the run: the anchor differs per setting
    beta_deg: float | None = None  # the plan's landing angle (deg; None: not recorded)
    tau: float | None = None  # the plan's dimensionless tripod torque tau~ (None: not recorded)

    @property
    def usable(self) -> bool:
        values = (self.stance_s, self.flight_s, self.template_speed, self.anchor_speed,
                  self.anchor_flight_fraction)
        return self.fault is None and all(math.isfinite(v) for v in values)

    @property
    def speed_ratio(self) -> float:
        return self.anchor_speed / self.template_speed

    def features(self) -> dict[str, float]:
        return plan_features(self.stance_s, self.flight_s, self.template_speed,
                             math.nan if self.beta_deg is None else self.beta_deg,
                             math.nan if self.tau is None else self.tau)

    @property
    def template_flight_fraction(self) -> float:
        return self.flight_s / (self.stance_s + self.flight_s)

    def to_dict(self) -> dict[str, Any]:
        return {'label': self.label, 'stance_s': self.stance_s, 'flight_s': self.flight_s,
                'template_speed_mps': self.template_speed, 'anchor_speed_mps': self.anchor_speed,
                'anchor_flight_fraction': self.anchor_flight_fraction, 'fault': self.fault,
                'setting': self.setting, 'beta_deg': self.beta_deg, 'tau': self.tau}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> AnchorSample:
        try:
            return cls(label=str(d['label']), stance_s=float(d['stance_s']), flight_s=float(d['flight_s']),
                       template_speed=float(d['template_speed_mps']),
                       anchor_speed=float(d['anchor_speed_mps']),
                       anchor_flight_fraction=float(d['anchor_flight_fraction']),
                       fault=None if d.get('fault') is None else str(d['fault']),
                       setting=str(d.get('setting', '')),
                       beta_deg=None if d.get('beta_deg') is None else float(d['beta_deg']),
                       tau=None if d.get('tau') is None else float(d['tau']))
        except (KeyError, TypeError, ValueError) as exc:
            msg = f'anchor sample {d!r}: {exc}'
            raise AnchorError(msg) from None


def plan_features(stance_s: float, flight_s: float, speed_mps: float = math.nan, beta_deg: float = math.nan,
                  tau: float = math.nan) -> dict[str, float]:
    """A plan's FEATURES by name (NaN: not known)."""
    return {'T_s': stance_s, 'T_f': flight_s, 'v': speed_mps, 'beta': beta_deg, 'tau': tau}


@dataclass(frozen=True)
class AnchorPrediction:
    """The anchor's predicted speed ratio and flight fraction for a plan (see the module doc)."""

    speed_ratio: float
    flight_fraction: float
    template_flight_fraction: float
    speed_ratio_sd: float
    flight_fraction_sd: float
    inside: bool  # the plan's (T_s, T_f) lies in the box the model was identified on
    speed_ratio_se: float = 0.0  # standard error of the fitted ratio: sd sqrt(coefficients / runs)

    @property
    def significant_ratio(self) -> float:
        """The ratio where it differs from 1 by more than twice its standard error, else 1: a
        correction smaller than the identification can resolve is not applied."""
        return self.speed_ratio if abs(self.speed_ratio - 1.0) > 2.0 * self.speed_ratio_se else 1.0

    @property
    def flight_gap(self) -> float:
        """Predicted anchor flight fraction minus the plan's (the issue's goal: |gap| <= 0.07)."""
        return self.flight_fraction - self.template_flight_fraction


@dataclass(frozen=True)
class AnchorModel:
    """rho over ``ratio_features`` (coefficients: const, then one per feature in that order) and
    FF_anchor as a plane in (T_s, T_f) (const, per s of T_s, per s of T_f).

    ``ratio_cov``: (A^T A)^-1 of the ratio's fit (A: the design matrix of its runs), so that the
    prediction's standard error at x is ratio_sd sqrt(x^T ratio_cov x); None (an older file): the
    mean standard error ratio_sd sqrt(coefficients / runs). ``ratio_loo_sd``: leave-one-out RMS
    prediction error of each design tried, by its features joined with '+' ('' = constant)."""

    ratio_coef: tuple[float, ...]
    flight_coef: tuple[float, float, float]
    ratio_sd: float
    flight_sd: float
    stance_range_s: tuple[float, float]
    flight_range_s: tuple[float, float]
    samples: tuple[AnchorSample, ...] = ()
    ratio_features: tuple[str, ...] = PLANE
    ratio_cov: tuple[tuple[float, ...], ...] | None = None
    ratio_loo_sd: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        feats = tuple(str(f) for f in self.ratio_features)
        if any(f not in FEATURES for f in feats) or len(set(feats)) != len(feats):
            msg = f'anchor model ratio_features = {self.ratio_features!r} must be distinct names of ' \
                  f'{FEATURES}'
            raise AnchorError(msg)
        object.__setattr__(self, 'ratio_features', feats)
        sizes = {'ratio_coef': 1 + len(feats), 'flight_coef': 3, 'stance_range_s': 2, 'flight_range_s': 2}
        for name, size in sizes.items():
            value = tuple(float(v) for v in getattr(self, name))
            if len(value) != size or not all(math.isfinite(v) for v in value):
                msg = f'anchor model {name} = {getattr(self, name)!r} must be {size} finite numbers'
                raise AnchorError(msg)
            object.__setattr__(self, name, value)
        for name in ('ratio_sd', 'flight_sd'):
            v = float(getattr(self, name))
            if not (math.isfinite(v) and v >= 0.0):
                msg = f'anchor model {name} = {getattr(self, name)!r} must be finite and >= 0'
                raise AnchorError(msg)
            object.__setattr__(self, name, v)
        if self.ratio_cov is not None:
            cov = tuple(tuple(float(v) for v in row) for row in self.ratio_cov)
            n = 1 + len(feats)
            finite = all(math.isfinite(v) for r in cov for v in r)
            if len(cov) != n or any(len(r) != n for r in cov) or not finite:
                msg = f'anchor model ratio_cov must be {n} x {n} finite numbers'
                raise AnchorError(msg)
            object.__setattr__(self, 'ratio_cov', cov)
        loo = {str(k): float(v) for k, v in dict(self.ratio_loo_sd).items()}
        object.__setattr__(self, 'ratio_loo_sd', loo)

    def predict(self, stance_s: float, flight_s: float, speed_mps: float = math.nan, *,
                beta_deg: float = math.nan, tau: float = math.nan) -> AnchorPrediction:
        """The prediction for a plan of stance / flight time (s), template speed (m/s), landing angle
        (deg) and tau~; the ones the ratio's features do not use may be left out."""
        if not (stance_s > 0.0 and flight_s >= 0.0 and math.isfinite(stance_s + flight_s)):
            msg = f'plan times stance {stance_s!r} s, flight {flight_s!r} s must be finite, stance > 0'
            raise AnchorError(msg)
        feats = plan_features(stance_s, flight_s, speed_mps, beta_deg, tau)
        missing = [f for f in self.ratio_features if not math.isfinite(feats[f])]
        if missing:
            msg = f"anchor model's speed ratio needs the plan's {', '.join(missing)} (got {feats})"
            raise AnchorError(msg)
        x = np.array([1.0, *(feats[f] for f in self.ratio_features)])
        ratio = float(np.dot(self.ratio_coef, x))
        ff = sum(c * v for c, v in zip(self.flight_coef, (1.0, stance_s, flight_s), strict=True))
        if self.ratio_cov is not None:
            se = self.ratio_sd * math.sqrt(max(float(x @ np.array(self.ratio_cov) @ x), 0.0))
        else:
            se = self.ratio_sd * math.sqrt(self.coefficients / max(self.runs, 1))
        (s0, s1), (f0, f1) = self.stance_range_s, self.flight_range_s
        return AnchorPrediction(speed_ratio=ratio, flight_fraction=ff,
                                template_flight_fraction=flight_s / (stance_s + flight_s),
                                speed_ratio_sd=self.ratio_sd, flight_fraction_sd=self.flight_sd,
                                inside=s0 <= stance_s <= s1 and f0 <= flight_s <= f1, speed_ratio_se=se)

    @property
    def runs(self) -> int:
        return sum(s.usable for s in self.samples)

    @property
    def coefficients(self) -> int:
        """Fitted coefficients of the ratio (1 for a constant; an older file's constant is a
        plane with zero slopes)."""
        if self.ratio_features == PLANE and self.ratio_coef[1:] == (0.0, 0.0):
            return 1
        return len(self.ratio_coef)

    def ratio_text(self) -> str:
        """The ratio model as a formula, e.g. '0.98 +1.2 T_s -0.5 T_f'."""
        pairs = zip(self.ratio_coef[1:], self.ratio_features, strict=True)
        terms = ' '.join(f'{c:+.4g} {f}' for c, f in pairs)
        return f'{self.ratio_coef[0]:.4g}' + (f' {terms}' if terms else '')

    def to_dict(self) -> dict[str, Any]:
        ratio: dict[str, Any] = {'features': list(self.ratio_features), 'coef': list(self.ratio_coef),
                                 'residual_sd': self.ratio_sd}
        if self.ratio_cov is not None:
            ratio['cov'] = [list(r) for r in self.ratio_cov]
        if self.ratio_loo_sd:
            ratio['loo_sd'] = dict(self.ratio_loo_sd)
        return {'format': FORMAT, 'speed_ratio': ratio,
                'flight_fraction': {'coef': list(self.flight_coef), 'residual_sd': self.flight_sd},
                'stance_range_s': list(self.stance_range_s), 'flight_range_s': list(self.flight_range_s),
                'samples': [s.to_dict() for s in self.samples]}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, source: str = 'anchor model') -> AnchorModel:
        if not isinstance(d, Mapping) or d.get('format') != FORMAT:
            msg = f"{source}: not an anchor model (expected format: {FORMAT})"
            raise AnchorError(msg)
        try:
            ratio, flight = d['speed_ratio'], d['flight_fraction']
            return cls(ratio_coef=tuple(ratio['coef']), flight_coef=tuple(flight['coef']),
                       ratio_sd=ratio['residual_sd'], flight_sd=flight['residual_sd'],
                       stance_range_s=tuple(d['stance_range_s']), flight_range_s=tuple(d['flight_range_s']),
                       samples=tuple(AnchorSample.from_dict(s) for s in d.get('samples', ())),
                       ratio_features=tuple(ratio.get('features', PLANE)),
                       ratio_cov=None if ratio.get('cov') is None else tuple(tuple(r) for r in ratio['cov']),
                       ratio_loo_sd=dict(ratio.get('loo_sd', {})))
        except (KeyError, TypeError, ValueError) as exc:
            msg = f'{source}: missing or malformed {exc}'
            raise AnchorError(msg) from None


def _loo_sd(a: np.ndarray, y: np.ndarray) -> float:
    """Leave-one-out RMS prediction error of the least-squares fit y ~ a (PRESS: e_i / (1 - h_ii))."""
    pinv = np.linalg.pinv(a)
    h = np.einsum('ij,ji->i', a, pinv)
    e = y - a @ (pinv @ y)
    with np.errstate(divide='ignore', invalid='ignore'):
        loo = e / (1.0 - h)
    return float(np.sqrt(np.mean(loo**2))) if np.all(h < 1.0 - 1e-9) else math.inf


def fit_anchor_model(samples: Sequence[AnchorSample],
                     designs: Sequence[tuple[str, ...]] = RATIO_DESIGNS) -> AnchorModel:
    """Least squares over the usable samples: the ratio on the design of ``designs`` with the least
    leave-one-out error (ties: the fewer features) among those the runs can fit (every feature
    recorded, at least 2 more runs than coefficients, full rank), FF_anchor as a plane in (T_s,
    T_f) from MIN_SAMPLES runs on; fewer runs or times that do not vary both: constants, their means."""
    use = [s for s in samples if s.usable]
    if len(use) < 2:
        msg = f'{len(use)} usable identification runs of {len(samples)}; need >= 2'
        raise AnchorError(msg)
    ts = np.array([s.stance_s for s in use])
    tf = np.array([s.flight_s for s in use])
    feats = [s.features() for s in use]
    rho = np.array([s.speed_ratio for s in use])

    def design(names: tuple[str, ...]) -> np.ndarray:
        return np.column_stack([np.ones(len(use)), *(np.array([f[n] for f in feats]) for n in names)])

    loo: dict[str, float] = {}
    for names in designs:
        a = design(names)
        if len(use) >= a.shape[1] + 2 and np.all(np.isfinite(a)) and np.linalg.matrix_rank(a) == a.shape[1]:
            loo['+'.join(names)] = _loo_sd(a, rho)
    fits = [names for names in designs if '+'.join(names) in loo]
    best = min(loo.values()) if loo else math.inf
    chosen = next((n for n in fits if loo['+'.join(n)] <= best * (1.0 + 1e-9) + 1e-12), ())
    a = design(chosen)
    coef, *_ = np.linalg.lstsq(a, rho, rcond=None)
    dof = len(use) - a.shape[1]
    rsd = float(np.sqrt(np.sum((rho - a @ coef) ** 2) / dof))
    cov = np.linalg.inv(a.T @ a)

    af = np.column_stack([np.ones_like(ts), ts, tf])
    if not (len(use) >= MIN_SAMPLES and np.linalg.matrix_rank(af) == 3):
        af = af[:, :1]
    ff = np.array([s.anchor_flight_fraction for s in use])
    fcoef, *_ = np.linalg.lstsq(af, ff, rcond=None)
    fsd = float(np.sqrt(np.sum((ff - af @ fcoef) ** 2) / (len(use) - af.shape[1])))
    return AnchorModel(ratio_coef=tuple(float(c) for c in coef),
                       flight_coef=tuple([float(c) for c in fcoef] + [0.0] * (3 - fcoef.size)),  # type: ignore[arg-type]
                       ratio_sd=rsd, flight_sd=fsd,
                       stance_range_s=(float(ts.min()), float(ts.max())),
                       flight_range_s=(float(tf.min()), float(tf.max())), samples=tuple(samples),
                       ratio_features=chosen, ratio_cov=tuple(tuple(float(v) for v in r) for r in cov),
                       ratio_loo_sd=loo)


#: Key of the model fitted on every setting's runs together.
POOLED = '*'


@dataclass(frozen=True)
class AnchorSet:
    """One AnchorModel per leg setting with enough runs, and POOLED over all runs."""

    models: Mapping[str, AnchorModel]

    def __post_init__(self) -> None:
        if POOLED not in self.models:
            msg = f'anchor set without the pooled model {POOLED!r}'
            raise AnchorError(msg)

    def for_setting(self, setting: str) -> AnchorModel:
        """The setting's own model, else the pooled one."""
        return self.models.get(setting, self.models[POOLED])

    def to_dict(self) -> dict[str, Any]:
        return {'format': FORMAT, 'models': {k: m.to_dict() for k, m in self.models.items()}}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, source: str = 'anchor model') -> AnchorSet:
        models = d.get('models') if isinstance(d, Mapping) and d.get('format') == FORMAT else None
        if not isinstance(models, Mapping):
            msg = f'{source}: not an anchor model (expected format: {FORMAT} with models)'
            raise AnchorError(msg)
        return cls({str(k): AnchorModel.from_dict(v, source=f'{source} [{k}]') for k, v in models.items()})


def fit_anchor_set(samples: Sequence[AnchorSample]) -> AnchorSet:
    """POOLED over every usable run, plus one model per setting with at least 2 usable runs (a
    plane from MIN_SAMPLES on, else constants; fewer runs: that setting uses the pooled model)."""
    models = {POOLED: fit_anchor_model(samples)}
    for setting in sorted({s.setting for s in samples if s.setting}):
        try:
            models[setting] = fit_anchor_model([s for s in samples if s.setting == setting])
        except AnchorError:
            continue
    return AnchorSet(models)


def template_speed_for(request_mps: float, plan_times: Callable[[float], tuple[float, ...] | None],
                       model: AnchorModel, *, iterations: int = 20, rtol: float = 1e-3) -> tuple[float, int]:
    """The template speed v_t with v_t rho(plan(v_t)) = request, and the iterations used; rho is
    ``AnchorPrediction.significant_ratio`` (1 where the identified ratio is within two standard
    errors of 1).

    ``plan_times(v)``: the (T_s, T_f), or (T_s, T_f, beta in deg, tau~), of the plan the planner
    picks at template speed v, or None when it has none. Fixed-point iteration v_t <- request / rho
    from v_t = request; raises AnchorError when the planner has no plan on the way or rho is not positive.
    """
    if not (math.isfinite(request_mps) and request_mps > 0.0):
        msg = f'speed = {request_mps!r} m/s must be a finite number > 0'
        raise AnchorError(msg)
    v = request_mps
    for i in range(1, iterations + 1):
        times = plan_times(v)
        if times is None:
            msg = f'no plan at template speed {v:.3f} m/s (anchor-corrected from {request_mps:g} m/s)'
            raise AnchorError(msg)
        beta, tau = (times[2], times[3]) if len(times) >= 4 else (math.nan, math.nan)
        rho = model.predict(times[0], times[1], v, beta_deg=beta, tau=tau).significant_ratio
        if not rho > 0.0:
            msg = f'anchor model predicts speed ratio {rho:.3g} at template speed {v:.3f} m/s'
            raise AnchorError(msg)
        nxt = request_mps / rho
        if abs(nxt - v) <= rtol * request_mps:
            return nxt, i
        v = nxt
    return v, iterations


class TimedPlan(Protocol):
    """What ``plan_for_anchor`` needs of a plan (tdrslip_core.planning.planner.Plan has it)."""

    @property
    def ok(self) -> bool: ...

    @property
    def stance_s(self) -> float: ...

    @property
    def flight_s(self) -> float: ...


PlanT = TypeVar('PlanT', bound=TimedPlan)


def plan_for_anchor(plan_at: Callable[[float], PlanT], request_mps: float, model: AnchorModel, *,
                    iterations: int = 20, rtol: float = 1e-3) -> tuple[PlanT, float]:
    """The planner's plan at the anchor-corrected template speed, and that speed (m/s).

    The hook into a planner: ``plan_at(v)`` plans the template at v (e.g. ``lambda v:
    plan_running(robot, v, damper, atlas=atlas)``); raises AnchorError as ``template_speed_for``.
    """
    def times(v: float) -> tuple[float, ...] | None:
        p = plan_at(v)
        if not p.ok:
            return None
        fp = getattr(p, 'fixed_point', None)  # a planner Plan: its landing angle and torque too
        if fp is None:
            return (p.stance_s, p.flight_s)
        return (p.stance_s, p.flight_s, math.degrees(fp.beta), fp.params.tau)

    v_t, _ = template_speed_for(request_mps, times, model, iterations=iterations, rtol=rtol)
    return plan_at(v_t), v_t
