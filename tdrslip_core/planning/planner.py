"""Planner support: the most robust stable fixed point for a requested forward speed.

Given the dimensional robot, a requested average forward speed (m/s) and a damper setting,
``plan_running`` returns the stable fixed point with the largest stability margin
1 - max|lambda| whose average forward speed matches the request to 1e-6 relative, or a
named reason and the feasible speed range for that damper.

How: the candidates are the fixed points of the robot's model (its k~ and c~, every torque
of the torque list) over landing angles. With an atlas they come from the atlas row of the
nearest damping, carried to the robot's damping by Newton continuation; without one they
are searched afresh. Along each branch of fixed points (consecutive landing angles) the
average speed is interpolated to bracket the request, and Newton's method on
(v, alpha, beta) solves P(v, alpha | beta) = (v, alpha) together with v_avg = v_request.

Anchor-aware (``limits``, a ``RobotLimits``): every stable candidate at the requested speed is
judged over the gait's whole leg cycle as ``tdrslip_core.planning.gait.leg_cycle`` commands it (model
stance, then the recirculation), for each recirculation shape of RECIRCULATION_SHAPES; the shape
with the largest smallest hard margin is kept (``assess_limits``). Hard limits: hip speed (peak
|qdot| <= no-load speed) and hip torque (stance torque per leg plus leg inertia x commanded
acceleration within the torque-speed line tau <= tau_stall (1 - |qdot| / w_noload) when driving,
|tau| <= tau_stall when braking). Soft, reported: the same torque with the load of the body's
acceleration on the recirculating leg's mass (``body_load_torque``, 'hip_torque_loaded'), and
friction demand (peak |Fx| / Fy of the stance against the rim's times the ground's coefficient),
preferred lower among near-equally robust candidates. Criteria: 'robust' (largest stability
margin) or 'similar_ics' (the paper's choice: across the leg settings of SIMILAR_ICS_DAMPERS at
one speed, the feasible set with the closest touchdown states, ``plan_similar_ics``) or 'anchor'
(the identified anchor model's best predicted robot run, ``tdrslip_core.planning.anchor_selection``) or
'anchor_similar_ics' (similar ICs among each setting's anchor-good points, goal ratio <= 1; a
setting with none at the request also searches the template speed request / rho).

R-SLIP (no oil: c = tau = 0) has one-parameter families of marginally stable fixed points;
there the touchdown speed is the free variable and robustness is judged on the eigenvalue
that is not the energy eigenvalue 1.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from tdrslip_core.damper import resolve_damper
from tdrslip_core.maps.atlas import Atlas, AtlasPoint
from tdrslip_core.maps.return_map import (
    ASYMPTOTICALLY_STABLE,
    MARGINALLY_STABLE,
    FixedPoint,
    evaluate_map,
    find_fixed_points,
    fixed_point_at,
    newton_refine,
)
from tdrslip_core.model.params import ModelParams, RobotParams
from tdrslip_core.planning.anchor import AnchorModel, AnchorSet
from tdrslip_core.planning.anchor_selection import (
    AnchorScore,
    anchor_score,
    choose_for_anchor,
)
from tdrslip_core.planning.gait import GaitError, leg_cycle, plan_from_fixed_point

SPEED_RTOL = 1e-6
DEFAULT_TAUS = tuple(round(0.1 * i, 10) for i in range(1, 11))
DEFAULT_BETAS = tuple(math.radians(b) for b in range(60, 90))
DEFAULT_RSLIP_V = tuple(round(0.6 + 0.05 * i, 10) for i in range(49))
#: Recirculation shapes p the planner tries (``tdrslip_core.planning.gait.recirculation``; 2 = cubic Hermite).
RECIRCULATION_SHAPES = (2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0)
#: Candidates whose robustness is within this of the best count as equally robust; among them
#: the lowest friction demand wins (friction is a soft limit).
ROBUSTNESS_TIE = 0.02
CRITERIA = ('robust', 'similar_ics', 'anchor', 'anchor_similar_ics')
#: The criteria that need an anchor model.
ANCHOR_CRITERIA = ('anchor', 'anchor_similar_ics')
#: Criterion 'anchor': template-corrected speeds (request / rho) it also searches when the best
#: point at the request predicts the speed goal missed (rho depends on the plan, so iterated).
ANCHOR_TEMPLATE_STEPS = 3
#: Stance samples of a plan's stride (gait.plan_from_fixed_point's default).
PLAN_SAMPLES = 201
#: The paper's three leg settings, planned together by the similar-ICs criterion.
SIMILAR_ICS_DAMPERS = ('none', '500k', '1M')
LIMIT_UNITS = {'hip_speed': 'rad/s', 'hip_torque': 'N m', 'hip_torque_loaded': 'N m', 'friction': ''}
LIMIT_TEXT = {'hip_speed': 'hip speed', 'hip_torque': 'hip stall torque (torque-speed line)',
              'hip_torque_loaded': 'hip stall torque with the body acceleration load',
              'friction': 'friction coefficient'}


@dataclass(frozen=True)
class RobotLimits:
    """What the robot can do (config/robot.yaml): hip no-load speed (rad/s) and stall torque (N m,
    one motor per leg, torque falling linearly to 0 at the no-load speed), one leg's inertia about
    the hip (kg m^2, hexapod_sim_node.robot_model.leg_inertia_about_hip) and the friction
    coefficient available at the rim (the rim's times the ground's)."""

    hip_speed: float
    hip_torque: float
    leg_inertia: float
    friction: float
    leg_mass: float = 0.0  # kg, one leg; 0: the body's acceleration puts no load on the legs
    leg_com: tuple[float, float] = (0.0, 0.0)  # m, (x, z) of the leg's centre of mass from the hip at q = 0

    def __post_init__(self) -> None:
        for name in ('hip_speed', 'hip_torque', 'leg_inertia', 'friction'):
            x = getattr(self, name)
            if not isinstance(x, (int, float)) or not math.isfinite(x) or x <= 0.0:
                msg = f'{name} = {x!r} must be a finite number > 0'
                raise ValueError(msg)
        if not math.isfinite(self.leg_mass) or self.leg_mass < 0.0:
            msg = f'leg_mass = {self.leg_mass!r} must be a finite number >= 0'
            raise ValueError(msg)
        if len(self.leg_com) != 2 or not all(math.isfinite(c) for c in self.leg_com):
            msg = f'leg_com = {self.leg_com!r} must be two finite numbers (x, z)'
            raise ValueError(msg)


@dataclass(frozen=True)
class LimitCheck:
    """One limit: the plan's demand against the available value (margin = available - demand)."""

    name: str
    demand: float
    available: float
    hard: bool

    @property
    def margin(self) -> float:
        return self.available - self.demand

    @property
    def relative_margin(self) -> float:
        return self.margin / self.available

    @property
    def unit(self) -> str:
        return LIMIT_UNITS[self.name]


@dataclass(frozen=True)
class LimitsReport:
    """A plan's limits over its leg cycle, with the recirculation shape chosen for it."""

    checks: tuple[LimitCheck, ...]
    recirculation_shape: float
    peak_recirculation_speed: float  # rad/s, with that shape
    peak_recirculation_speed_hermite: float  # rad/s, with the cubic Hermite (shape 2)

    @property
    def feasible(self) -> bool:
        return all(c.margin >= 0.0 for c in self.checks if c.hard)

    @property
    def binding(self) -> LimitCheck:
        """The hard limit with the smallest relative margin; the hip speed when it is exceeded
        (the torque need is then unbounded, a consequence)."""
        speed = self.check('hip_speed')
        if speed.margin < 0.0:
            return speed
        return min((c for c in self.checks if c.hard), key=lambda c: c.relative_margin)

    @property
    def score(self) -> float:
        """The binding limit's relative margin: >= 0 feasible, larger is better."""
        return self.binding.relative_margin

    def check(self, name: str) -> LimitCheck:
        return next(c for c in self.checks if c.name == name)


def body_load_torque(cycle: Any, prediction: Any, robot: RobotParams, limits: RobotLimits) -> np.ndarray:
    """Hip torque (N m) that holds a recirculating leg against the body's acceleration and gravity.

    In the hip's frame the leg (mass m, centre of mass r(q)) feels g - a_body = -F / M, F the ground
    force on the robot of mass M (the other tripod's stance, the model's force; 0 in flight, when
    the leg is weightless). The motor supplies (m / M) (r x F)_y, r = R_y(q) leg_com. In the leg's
    own stance the model's tau carries the load (its mass is in the model's point mass): 0 there.
    """
    x0, z0 = limits.leg_com
    if limits.leg_mass == 0.0 or (x0 == 0.0 and z0 == 0.0):
        return np.zeros_like(cycle.t)
    period = 0.5 * float(cycle.t[-1])  # the leg cycle is two model periods
    stance = float(cycle.t[cycle.stance][-1])
    # The other tripod touches down one period after this leg (the model's next stride).
    u = cycle.t - period
    other = (~cycle.stance) & (u >= 0.0) & (u <= stance)
    fx = np.where(other, np.interp(u, prediction.t, prediction.fx), 0.0)
    fz = np.where(other, np.interp(u, prediction.t, prediction.fz), 0.0)
    c, s = np.cos(cycle.q), np.sin(cycle.q)
    rx = x0 * c + z0 * s  # R_y(q) (x0, z0)
    rz = -x0 * s + z0 * c
    return np.asarray(limits.leg_mass / robot.mass * (rz * fx - rx * fz), dtype=np.float64)


def _stall_torque_needed(tau: np.ndarray, qdot: np.ndarray, limits: RobotLimits) -> float:
    """The stall torque for which tau(t) stays on the torque-speed line at the rates qdot(t)."""
    w = np.abs(qdot)
    driving = tau * qdot > 0.0
    room = 1.0 - w / limits.hip_speed  # fraction of the stall torque left at that speed
    with np.errstate(divide='ignore'):
        need = np.where(driving, np.where(room > 0.0, np.abs(tau) / np.maximum(room, 1e-300), math.inf),
                        np.abs(tau))
    return float(np.max(need))


def _torque_checks(cycle: Any, limits: RobotLimits, load: np.ndarray
                   ) -> tuple[LimitCheck, LimitCheck, LimitCheck]:
    """Hip speed, the stall torque the cycle needs (hard: stance torque + leg inertia x
    acceleration) and the same with the body's acceleration on the recirculating leg (soft)."""
    speed = LimitCheck('hip_speed', float(np.max(np.abs(cycle.qdot))), limits.hip_speed, True)
    tau = cycle.effort + limits.leg_inertia * cycle.qddot
    return (speed,
            LimitCheck('hip_torque', _stall_torque_needed(tau, cycle.qdot, limits), limits.hip_torque, True),
            LimitCheck('hip_torque_loaded', _stall_torque_needed(tau + load, cycle.qdot, limits),
                       limits.hip_torque, False))


def assess_limits(fp: FixedPoint, robot: RobotParams, limits: RobotLimits, *,
                  shapes: Sequence[float] = RECIRCULATION_SHAPES) -> LimitsReport:
    """The fixed point's demands over the gait's leg cycle against ``limits``, in the
    recirculation shape (of ``shapes``) with the largest smallest relative hard margin."""
    from tdrslip_core.model.stride import simulate_stride

    plan, prediction = plan_from_fixed_point(fp, robot, plan_id=0)
    # The sampled stride, as the plan reports its peak_friction (the kernel's figure depends on
    # the sampling near liftoff, where the demand grows without bound).
    demand = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=PLAN_SAMPLES).peak_friction
    friction = LimitCheck('friction', float(demand), limits.friction, False)
    hermite = leg_cycle(plan, shape=2.0).peak_recirculation_speed
    best: LimitsReport | None = None
    for p in shapes:
        cycle = leg_cycle(plan, shape=p)
        load = body_load_torque(cycle, prediction, robot, limits)
        report = LimitsReport((*_torque_checks(cycle, limits, load), friction), p,
                              cycle.peak_recirculation_speed, hermite)
        if best is None or report.score > best.score:
            best = report
    assert best is not None
    return best


@dataclass(frozen=True)
class Plan:
    """The planner's answer. ``ok`` False: ``reason`` names why and nothing else is meaningful
    except ``feasible_speed_mps`` (overall span, None when no stable running exists for the
    damper) and ``feasible_intervals_mps`` (the speed intervals between neighbouring stable
    fixed points on the search grid, merged; the template's, robot limits not applied), and for
    reason 'exceeds_robot_limits' ``limits`` (the checks of the stable point closest to
    feasible)."""

    ok: bool
    reason: str
    message: str
    speed_mps: float
    damper: str
    robot: RobotParams
    feasible_speed_mps: tuple[float, float] | None
    fixed_point: FixedPoint | None = field(default=None, repr=False)
    feasible_intervals_mps: tuple[tuple[float, float], ...] = ()
    limits: LimitsReport | None = None  # None: planned without robot limits
    criterion: str = 'robust'
    anchor: AnchorScore | None = None  # criterion 'anchor': the model's prediction for the robot
    # The speed the fixed point was solved for, when not speed_mps (PlannerIndex's speed lattice).
    solved_speed_mps: float | None = None

    @property
    def recirculation_shape(self) -> float:
        return 2.0 if self.limits is None else self.limits.recirculation_shape

    @property
    def model(self) -> ModelParams | None:
        return None if self.fixed_point is None else self.fixed_point.params

    @property
    def average_speed_mps(self) -> float:
        return math.nan if self.fixed_point is None else \
            self.fixed_point.average_speed * self.robot.speed_scale

    @property
    def period_s(self) -> float:
        return math.nan if self.fixed_point is None else self.fixed_point.period * self.robot.time_scale

    @property
    def stance_s(self) -> float:
        return math.nan if self.fixed_point is None else \
            self.fixed_point.stride.stance_time * self.robot.time_scale

    @property
    def flight_s(self) -> float:
        return math.nan if self.fixed_point is None else \
            self.fixed_point.stride.flight_time * self.robot.time_scale


@dataclass(frozen=True)
class _Candidate:
    params: ModelParams
    beta: float
    v: float
    alpha: float
    speed: float  # dimensionless average forward speed
    stable: bool


def _avg_speed_rows(rows: np.ndarray) -> np.ndarray:
    from tdrslip_core.model import kernel as K

    length = rows[..., K.O_X] - rows[..., K.O_X_TD] + rows[..., K.O_XD] * rows[..., K.O_T_FLIGHT]
    return np.asarray(length / (rows[..., K.O_T_STANCE] + rows[..., K.O_T_FLIGHT]))


def _is_stable(stability: str, conservative: bool) -> bool:
    return stability == ASYMPTOTICALLY_STABLE or (conservative and stability == MARGINALLY_STABLE)


def robustness(fp: FixedPoint) -> float:
    """Stability margin 1 - max|lambda|; for a conservative model, of the non-energy eigenvalue."""
    mags = sorted((abs(e) for e in fp.eigenvalues), key=lambda m: abs(m - 1.0))
    if fp.params.is_conservative:
        return 1.0 - mags[-1]  # the eigenvalue farthest from the energy eigenvalue 1
    return 1.0 - max(mags)


def _continue_in_c(model: ModelParams, pt: AtlasPoint, c_target: float,
                   tau_rise_from: float) -> tuple[float, float] | None:
    """Newton continuation of an atlas fixed point from its c (and the atlas' tau_rise) to
    ``c_target`` (and ``model.tau_rise``) at fixed beta, tau."""
    tr0, tr1 = tau_rise_from, model.tau_rise
    steps = max(1, math.ceil(abs(c_target - pt.c) / 0.05), math.ceil(abs(tr1 - tr0) / 0.05))
    v, a = pt.v, pt.alpha
    for i in range(1, steps + 1):
        c = pt.c + (c_target - pt.c) * i / steps
        tr = tr1 if i == steps else tr0 + (tr1 - tr0) * i / steps
        res = newton_refine(model.replace(c=c, tau_rise=tr), pt.beta, v, a)
        if res is None:
            return None
        v, a = res[0], res[1]
    return v, a


def _candidates(model_c: ModelParams, taus: Sequence[float], betas: Sequence[float],
                atlas: Atlas | None, rslip_v: Sequence[float]) -> list[_Candidate]:
    """Fixed points of the robot's model over torques x landing angles (or R-SLIP speeds)."""
    conservative = model_c.c == 0.0 and all(t == 0.0 for t in taus)
    out: list[_Candidate] = []
    if conservative:
        model = model_c.replace(tau=0.0)
        pts: list[tuple[float, float, float]] = []
        usable = atlas is not None and math.isclose(atlas.spec.k, model.k, rel_tol=1e-9) \
            and atlas.select(kind='rslip')
        if usable and atlas is not None:
            pts = [(p.beta, p.v, p.alpha) for p in atlas.select(kind='rslip')]
        else:
            fps = find_fixed_points(model, betas, v_values=rslip_v)
            pts = [(fp.beta, fp.v, fp.alpha) for fp in fps]
        for beta, v, a in pts:
            out.append(_Candidate(model, beta, v, a, math.nan, False))
        return _with_speeds(_dedupe(out))
    for tau in taus:
        model = model_c.replace(tau=tau)
        seeds: list[tuple[float, float, float]] = []
        if atlas is not None and math.isclose(atlas.spec.k, model.k, rel_tol=1e-9):
            tdr = [p for p in atlas.select(kind='tdr') if p.tau == tau]
            if tdr:
                c_near = min({p.c for p in tdr}, key=lambda c: abs(c - model.c))
                for p in tdr:
                    if p.c != c_near:
                        continue
                    got = _continue_in_c(model, p, model.c, atlas.spec.tau_rise)
                    if got is not None:
                        seeds.append((p.beta, got[0], got[1]))
        else:
            fps = find_fixed_points(model, betas)
            seeds = [(fp.beta, fp.v, fp.alpha) for fp in fps]
        out.extend(_Candidate(model, b, v, a, math.nan, False) for b, v, a in seeds)
    return _with_speeds(_dedupe(out))


def _with_speeds(cands: list[_Candidate]) -> list[_Candidate]:
    if not cands:
        return []
    m = evaluate_map([c.params for c in cands], np.array([c.beta for c in cands]),
                     np.array([c.v for c in cands]), np.array([c.alpha for c in cands]))
    speeds = _avg_speed_rows(m.rows)
    out = []
    for c, s, ok in zip(cands, speeds, m.ok, strict=True):
        if ok:
            fp = fixed_point_at(c.params, c.beta, c.v, c.alpha)
            out.append(_Candidate(c.params, c.beta, c.v, c.alpha, float(s),
                                  _is_stable(fp.stability, c.params.is_conservative)))
    return out


def _dedupe(cands: list[_Candidate]) -> list[_Candidate]:
    out: list[_Candidate] = []
    for c in cands:
        if not any(c.params == o.params and abs(c.beta - o.beta) < 1e-9 and abs(c.v - o.v) < 1e-6
                   and abs(c.alpha - o.alpha) < 1e-6 for o in out):
            out.append(c)
    return out


def feasible_intervals(cands: list[_Candidate], conservative: bool) -> list[tuple[float, float]]:
    """Speed intervals (dimensionless) spanned by neighbouring stable fixed points, merged."""
    spans = sorted((min(a.speed, b.speed), max(a.speed, b.speed))
                   for a, b, _ in _pairs_with_free(cands, conservative) if a.stable and b.stable)
    spans += [(c.speed, c.speed) for c in cands if c.stable]
    spans.sort()
    merged: list[tuple[float, float]] = []
    for lo, hi in spans:
        if merged and lo <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], hi))
        else:
            merged.append((lo, hi))
    return merged


def _solve_speed(params: ModelParams, beta: float, v: float, alpha: float, target: float, *,
                 free: str, max_iter: int = 30) -> tuple[ModelParams, float, float, float] | None:
    """Newton for a fixed point running at ``target`` average speed.

    Unknowns: (v, alpha) plus the free parameter ``free``: 'beta' or 'tau' (TDR-SLIP, three
    equations P - x = 0, v_avg = target), or for R-SLIP (v' = v identically) alpha plus 'v' or
    'beta' (two equations alpha' = alpha, v_avg = target). Returns (params, beta, v, alpha).
    """
    conservative = params.is_conservative
    names = {'beta': ['v', 'alpha', 'beta'], 'tau': ['v', 'alpha', 'tau']} if not conservative else \
        {'v': ['v', 'alpha'], 'beta': ['alpha', 'beta']}
    if free not in names:
        msg = f'free = {free!r} is not one of {sorted(names)}'
        raise ValueError(msg)
    unknowns = names[free]
    state = {'v': v, 'alpha': alpha, 'beta': beta, 'tau': params.tau}
    x = np.array([state[u] for u in unknowns])
    n = x.size
    h = 1e-6
    for _ in range(max_iter):
        cols = [x.copy()]
        for j in range(n):
            for sgn in (1.0, -1.0):
                y = x.copy()
                y[j] += sgn * h
                cols.append(y)
        st = [dict(state, **dict(zip(unknowns, c, strict=True))) for c in cols]
        if any(d['v'] <= 0 or not 0 < d['alpha'] < math.pi / 2 or not 0 < d['beta'] < math.pi
               or d['tau'] < 0 for d in st):
            return None
        models = [params.replace(tau=d['tau']) for d in st] if free == 'tau' else params
        m = evaluate_map(models, np.array([d['beta'] for d in st]), np.array([d['v'] for d in st]),
                         np.array([d['alpha'] for d in st]))
        if not m.ok.all():
            return None
        spd = _avg_speed_rows(m.rows)
        vv = np.array([d['v'] for d in st])
        aa = np.array([d['alpha'] for d in st])
        rows = ([m.alpha - aa] if conservative else [m.v - vv, m.alpha - aa]) + [spd - target]
        res = np.array(rows)
        r0 = res[:, 0]
        if np.max(np.abs(r0[:-1])) < 1e-10 and abs(r0[-1]) < 1e-9 * max(1.0, target):
            d = st[0]
            return (params.replace(tau=d['tau']) if free == 'tau' else params,
                    d['beta'], d['v'], d['alpha'])
        jac = np.empty((n, n))
        for j in range(n):
            jac[:, j] = (res[:, 1 + 2 * j] - res[:, 2 + 2 * j]) / (2 * h)
        try:
            dx = np.linalg.solve(jac, -r0)
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(dx)):
            return None
        x = x + min(1.0, 0.2 / max(float(np.max(np.abs(dx))), 1e-300)) * dx
    return None


def _refine_branch_ends(cands: list[_Candidate], conservative: bool, betas: Sequence[float],
                        speeds: Sequence[float], parts: int = 4) -> list[_Candidate]:
    """Add fixed points between grid levels where a branch ends.

    Near the end of a branch (the next landing angle, or R-SLIP speed, has no fixed point
    close by) the average speed can change fast: continue the branch by Newton in steps of
    1/``parts`` of the grid spacing, so speeds between the grid levels can be bracketed.
    """
    grid = sorted(speeds) if conservative else sorted(betas)
    if len(grid) < 2:
        return cands
    step = min(b - a for a, b in itertools.pairwise(grid)) / parts
    extra: list[_Candidate] = []
    for c in cands:
        here = c.v if conservative else c.beta
        for direction in (1.0, -1.0):
            nxt = here + direction * parts * step
            has_next = any(abs((o.v if conservative else o.beta) - nxt) < 1e-9 and o.params == c.params
                           and abs(o.alpha - c.alpha) < 0.2 and (conservative or o.beta == c.beta
                                                                  or abs(o.v - c.v) < 0.3)
                           for o in cands)
            if has_next:
                continue
            v, a = c.v, c.alpha
            for i in range(1, parts):
                pos = here + direction * i * step
                if conservative:
                    res = newton_refine(c.params, c.beta, pos, a, fix_v=True)
                    if res is None:
                        break
                    v, a = pos, res[1]
                    extra.append(_Candidate(c.params, c.beta, v, a, math.nan, False))
                else:
                    if not 0.0 < pos < math.pi:
                        break
                    res = newton_refine(c.params, pos, v, a)
                    if res is None:
                        break
                    v, a = res[0], res[1]
                    extra.append(_Candidate(c.params, pos, v, a, math.nan, False))
    return _dedupe(cands + _with_speeds(_dedupe(extra)))


def _pairs_with_free(cands: list[_Candidate], conservative: bool
                     ) -> list[tuple[_Candidate, _Candidate, str]]:
    """Neighbouring fixed points and the parameter that varies between them."""
    def neighbours(group_key: Any, coord: Any, free: str) -> list[tuple[_Candidate, _Candidate, str]]:
        groups: dict[float, list[_Candidate]] = {}
        for c in cands:
            groups.setdefault(round(group_key(c), 9), []).append(c)
        out: list[tuple[_Candidate, _Candidate, str]] = []
        for members in groups.values():
            by_level: dict[float, list[_Candidate]] = {}
            for c in members:
                by_level.setdefault(round(coord(c), 9), []).append(c)
            levels = sorted(by_level)
            for lo, hi in itertools.pairwise(levels):
                out.extend((a, b, free) for a in by_level[lo] for b in by_level[hi]
                           if abs(a.alpha - b.alpha) < 0.2)
        return out

    if conservative:
        return (neighbours(lambda c: c.beta, lambda c: c.v, 'v')
                + neighbours(lambda c: c.v, lambda c: c.beta, 'beta'))
    return (neighbours(lambda c: c.params.tau, lambda c: c.beta, 'beta')
            + neighbours(lambda c: c.beta, lambda c: c.params.tau, 'tau'))


@dataclass
class _Search:
    """The stable fixed points running at one requested speed with one damper (or the refusal)."""

    label: str
    base: RobotParams
    intervals: list[tuple[float, float]]
    solutions: list[tuple[FixedPoint, LimitsReport | None]]
    refusal: Plan | None = None


@dataclass(frozen=True)
class Branches:
    """What a search needs that depends on the damper but not on the requested speed: the
    candidate fixed points of the damper's model (with the branch ends refined), their
    neighbouring pairs and the feasible speed intervals (m/s). ``plan_running`` makes them per
    request; ``tdrslip_core.planning.planner_index.PlannerIndex`` keeps them per damper."""

    label: str
    base: RobotParams
    model_c: ModelParams
    cands: tuple[_Candidate, ...]
    pairs: tuple[tuple[_Candidate, _Candidate, str], ...]
    intervals: tuple[tuple[float, float], ...]

    @property
    def conservative(self) -> bool:
        return self.model_c.c == 0.0


def damper_branches(robot: RobotParams, damper: str | float, *, atlas: Atlas | None,
                    taus: Sequence[float] | None = None, betas: Sequence[float] | None = None,
                    tau_rise: float = 0.0) -> Branches:
    """The speed-independent part of a search for ``damper`` (``Branches``)."""
    c_t = resolve_damper(damper)
    label = damper_label(damper)
    base = RobotParams(mass=robot.mass, l0=robot.l0, r=robot.r, phi0=robot.phi0, k_t=robot.k_t,
                       c_t=c_t, tau=0.0, legs_in_stance=robot.legs_in_stance, g=robot.g,
                       tau_rise_s=tau_rise)
    model_c = base.to_model()
    conservative = model_c.c == 0.0
    if atlas is not None:
        tau_list: Sequence[float] = taus or atlas.spec.tau_values
        beta_list: Sequence[float] = betas or atlas.spec.beta_values
        v_list: Sequence[float] = atlas.spec.rslip_v_values
    else:
        tau_list = taus or DEFAULT_TAUS
        beta_list = betas or DEFAULT_BETAS
        v_list = DEFAULT_RSLIP_V
    if conservative:
        tau_list = (0.0,)
    cands = _candidates(model_c, tau_list, beta_list, atlas, v_list)
    cands = _refine_branch_ends(cands, conservative, beta_list, v_list)
    intervals = tuple((lo * base.speed_scale, hi * base.speed_scale)
                      for lo, hi in feasible_intervals(cands, conservative))
    return Branches(label, base, model_c, tuple(cands), tuple(_pairs_with_free(cands, conservative)),
                    intervals)


def check_speed(speed_mps: float) -> None:
    if not isinstance(speed_mps, (int, float)) or not math.isfinite(speed_mps) or speed_mps <= 0.0:
        msg = f'speed = {speed_mps!r} m/s must be a finite number > 0'
        raise ValueError(msg)


def _search(robot: RobotParams, speed_mps: float, damper: str | float, *, atlas: Atlas | None,
            taus: Sequence[float] | None, betas: Sequence[float] | None,
            limits: RobotLimits | None, shapes: Sequence[float] = RECIRCULATION_SHAPES,
            tau_rise: float = 0.0) -> _Search:
    check_speed(speed_mps)
    branches = damper_branches(robot, damper, atlas=atlas, taus=taus, betas=betas, tau_rise=tau_rise)
    return search_at_speed(branches, speed_mps, limits=limits, shapes=shapes)


def search_at_speed(branches: Branches, speed_mps: float, *, limits: RobotLimits | None,
                    shapes: Sequence[float] = RECIRCULATION_SHAPES, robust_only: bool = False) -> _Search:
    """The stable fixed points of ``branches`` running at ``speed_mps`` (or the refusal).

    ``robust_only``: only what ``plan_robust`` needs - the limits are assessed in decreasing
    robustness, and no more once below the most robust feasible point minus ROBUSTNESS_TIE (those
    cannot be chosen); the solutions are then a subset, not for the similar-ICs criterion."""
    label, base, model_c = branches.label, branches.base, branches.model_c
    conservative = branches.conservative
    target = speed_mps / base.speed_scale
    intervals = list(branches.intervals)
    feasible = (intervals[0][0], intervals[-1][1]) if intervals else None
    out = _Search(label, base, intervals, [])
    if not any(c.stable for c in branches.cands):
        out.refusal = Plan(False, 'no_stable_fixed_point',
                           f'no stable fixed point for damper {label} (c~ = {model_c.c:.4g}) over the '
                           f'searched torques and landing angles', speed_mps, label, base, None)
        return out
    found: list[FixedPoint] = []
    for a, b, free in branches.pairs:
        if not (a.stable or b.stable):
            continue
        if (a.speed - target) * (b.speed - target) > 0.0:
            continue
        w = 0.0 if b.speed == a.speed else (target - a.speed) / (b.speed - a.speed)
        seed_params = a.params.replace(tau=a.params.tau + w * (b.params.tau - a.params.tau))
        sol = _solve_speed(seed_params, a.beta + w * (b.beta - a.beta), a.v + w * (b.v - a.v),
                           a.alpha + w * (b.alpha - a.alpha), target, free=free)
        if sol is None:
            continue
        fp = fixed_point_at(sol[0], sol[1], sol[2], sol[3])
        if not _is_stable(fp.stability, conservative):
            continue
        if abs(fp.average_speed - target) > SPEED_RTOL * target:
            continue
        found.append(fp)
    out.solutions = _assessed(found, base, limits, shapes, robust_only)
    if not out.solutions:
        assert feasible is not None
        spans = ', '.join(f'{lo:.3f}-{hi:.3f}' for lo, hi in intervals)
        out.refusal = Plan(False, 'speed_out_of_range',
                           f'no stable fixed point runs at {speed_mps:g} m/s with damper {label}; stable '
                           f'running found at {spans} m/s', speed_mps, label, base, feasible,
                           feasible_intervals_mps=tuple(intervals))
        return out
    if limits is not None and not any(r is not None and r.feasible for _, r in out.solutions):
        out.refusal = _limits_refusal(out, speed_mps, feasible)
    return out


def _assessed(found: list[FixedPoint], base: RobotParams, limits: RobotLimits | None,
              shapes: Sequence[float], robust_only: bool) -> list[tuple[FixedPoint, LimitsReport | None]]:
    """The solutions with their limits reports, in the order found; a point with no stance to
    command is dropped. ``robust_only``: see ``search_at_speed``."""
    if limits is None:
        return [(fp, None) for fp in found]
    reports: dict[int, LimitsReport] = {}
    order = sorted(range(len(found)), key=lambda i: -robustness(found[i])) if robust_only \
        else range(len(found))
    best: float | None = None  # robustness of the most robust feasible point so far
    for i in order:
        fp = found[i]
        if best is not None and robustness(fp) < best - ROBUSTNESS_TIE:
            break  # sorted: no later point can be chosen
        try:
            reports[i] = assess_limits(fp, _robot_of(fp, base), limits, shapes=shapes)
        except GaitError:
            continue  # no stance to command
        if robust_only and best is None and reports[i].feasible:
            best = robustness(fp)
    return [(found[i], reports[i]) for i in range(len(found)) if i in reports]


def _robot_of(fp: FixedPoint, base: RobotParams) -> RobotParams:
    return RobotParams.from_model(fp.params, mass=base.mass, l0=base.l0,
                                  legs_in_stance=base.legs_in_stance, g=base.g)


def _fmt(x: float) -> str:
    return f'{x:.3g}' if math.isfinite(x) else 'unbounded'


def _limits_refusal(search: _Search, speed_mps: float, feasible: tuple[float, float] | None) -> Plan:
    """Every stable point breaks a hard limit: name the one the closest-to-feasible point breaks,
    with the least demand of it over the points that break it."""
    reports = [r for _, r in search.solutions if r is not None]
    closest = max(reports, key=lambda r: r.score)
    name = closest.binding.name
    least = min(r.check(name).demand for r in reports if r.check(name).margin < 0.0)
    unit = LIMIT_UNITS[name]
    fp = next(f for f, r in search.solutions if r is closest)
    msg = (f'every stable fixed point at {speed_mps:g} m/s with damper {search.label} needs >= '
           f'{_fmt(least)} {unit} of {LIMIT_TEXT[name]} (limit {closest.binding.available:.3g} {unit})')
    return Plan(False, 'exceeds_robot_limits', msg, speed_mps, search.label, search.base, feasible,
                fp, feasible_intervals_mps=tuple(search.intervals), limits=closest)


def _feasible(search: _Search) -> list[tuple[FixedPoint, LimitsReport | None]]:
    return [(fp, r) for fp, r in search.solutions if r is None or r.feasible]


def _most_robust(options: list[tuple[FixedPoint, LimitsReport | None]]
                 ) -> tuple[FixedPoint, LimitsReport | None]:
    """Largest stability margin; among those within ROBUSTNESS_TIE of it, the lowest friction
    demand (friction is soft) when limits were applied."""
    best_r = max(robustness(fp) for fp, _ in options)
    close = [(fp, r) for fp, r in options if robustness(fp) >= best_r - ROBUSTNESS_TIE]
    if all(r is not None for _, r in close):
        return min(close, key=lambda o: (o[1].check('friction').demand if o[1] else 0.0,
                                         -robustness(o[0])))
    return max(options, key=lambda o: robustness(o[0]))


def _finish(search: _Search, speed_mps: float, fp: FixedPoint, report: LimitsReport | None,
            criterion: str, note: str = '', anchor: AnchorScore | None = None) -> Plan:
    robot_used = _robot_of(fp, search.base)
    full = fixed_point_at(fp.params, fp.beta, fp.v, fp.alpha)
    from tdrslip_core.model.stride import simulate_stride

    stride = simulate_stride(fp.params, fp.beta, fp.v, fp.alpha, samples=PLAN_SAMPLES)
    full = FixedPoint(params=full.params, beta=full.beta, v=full.v, alpha=full.alpha,
                      residual=full.residual, eigenvalues=full.eigenvalues,
                      stability=full.stability, stride=stride)
    iv = search.intervals
    feasible = (iv[0][0], iv[-1][1]) if iv else None
    return Plan(True, 'ok', f'{full.stability} fixed point at {speed_mps:g} m/s{note}', speed_mps,
                search.label, robot_used, feasible, full, feasible_intervals_mps=tuple(iv),
                limits=report, criterion=criterion, anchor=anchor)


def _for_anchor(search: _Search, speed_mps: float, anchor: AnchorSet, again: Any
                ) -> tuple[_Search, tuple[FixedPoint, LimitsReport | None], AnchorScore]:
    """The least predicted goal ratio among the feasible points at the request and, while the
    best's predicted speed error is above SPEED_AIM of the tolerance, at the template speed
    request / rho(best) (``again(v)``: the search at v), up to ANCHOR_TEMPLATE_STEPS such speeds."""
    model = anchor.for_setting(search.label)
    ts = search.base.time_scale

    def score(o: tuple[_Search, tuple[FixedPoint, LimitsReport | None]]) -> AnchorScore:
        fp = o[1][0]
        st = fp.stride
        assert st is not None
        return anchor_score(model, st.stance_time * ts, st.flight_time * ts,
                            fp.average_speed * search.base.speed_scale, speed_mps,
                            beta_deg=math.degrees(fp.beta), tau=fp.params.tau)

    pool = [(search, o) for o in _feasible(search)]
    best, sc = choose_for_anchor(pool, score, lambda o: robustness(o[1][0]))
    tried = [speed_mps]
    for _ in range(ANCHOR_TEMPLATE_STEPS):
        if sc.speed_aimed:
            break
        v_t = sc.request_mps / (sc.robot_speed_mps / (best[1][0].average_speed * search.base.speed_scale))
        if any(abs(v_t - v) <= 1e-3 * speed_mps for v in tried):
            break
        tried.append(v_t)
        more: _Search = again(v_t)
        if more.refusal is None:
            pool += [(more, o) for o in _feasible(more)]
            best, sc = choose_for_anchor(pool, score, lambda o: robustness(o[1][0]))
    return best[0], best[1], sc


def damper_label(damper: str | float) -> str:
    """A damper's name in plans and messages: the preset, or c_t as %g."""
    return damper if isinstance(damper, str) else f'{float(damper):g}'


def similar_ics_dampers(damper: str | float) -> tuple[str | float, ...]:
    """The leg settings the similar-ICs criterion plans together for a request with ``damper``."""
    if damper_label(damper) in SIMILAR_ICS_DAMPERS:
        return tuple(SIMILAR_ICS_DAMPERS)
    return (*SIMILAR_ICS_DAMPERS, damper)


def check_criterion(criterion: str) -> None:
    if criterion not in CRITERIA:
        msg = f'criterion = {criterion!r} is not one of {", ".join(CRITERIA)}'
        raise ValueError(msg)


def plan_running(robot: RobotParams, speed_mps: float, damper: str | float, *,
                 atlas: Atlas | None = None, taus: Sequence[float] | None = None,
                 betas: Sequence[float] | None = None, limits: RobotLimits | None = None,
                 criterion: str = 'robust', shapes: Sequence[float] = RECIRCULATION_SHAPES,
                 tau_rise: float = 0.0, anchor: AnchorSet | None = None) -> Plan:
    """The stable fixed point running at ``speed_mps`` with ``damper`` that ``criterion`` picks.

    ``robot`` gives mass, geometry and k_t; its c_t and tau are replaced by the damper's
    c_t and the planned torque, which rises over ``tau_rise`` seconds after touchdown
    (``RobotParams.tau_rise_s``; 0: full torque at touchdown). With ``limits`` only points the
    robot can execute qualify (module docstring), each with the best of the recirculation
    ``shapes``. criterion 'robust': the largest stability margin; 'similar_ics': this damper's
    member of ``plan_similar_ics`` over SIMILAR_ICS_DAMPERS (and ``damper``); 'anchor': the least
    predicted goal ratio of ``anchor``'s model for the damper (required then). Raises
    ValueError only for malformed input (NaN, negative speed, unknown damper or criterion); an
    infeasible request returns ``ok=False`` with a reason.
    """
    check_criterion(criterion)
    check_anchor(criterion, anchor)
    if criterion in ('similar_ics', 'anchor_similar_ics'):
        return plan_similar_ics(robot, speed_mps, similar_ics_dampers(damper), atlas=atlas, taus=taus,
                                betas=betas, limits=limits, shapes=shapes, tau_rise=tau_rise,
                                anchor=anchor if criterion == 'anchor_similar_ics' else None
                                )[damper_label(damper)]

    def at(v: float) -> _Search:
        return _search(robot, v, damper, atlas=atlas, taus=taus, betas=betas, limits=limits,
                       shapes=shapes, tau_rise=tau_rise)

    if criterion == 'anchor':
        assert anchor is not None
        return plan_anchor(at(speed_mps), speed_mps, anchor, at)
    return plan_robust(at(speed_mps), speed_mps)
def plan_robust(search: _Search, speed_mps: float) -> Plan:
    """The 'robust' criterion's answer from a search: its refusal or its most robust point."""
    if search.refusal is not None:
        return search.refusal
    fp, report = _most_robust(_feasible(search))
    return _finish(search, speed_mps, fp, report, 'robust')


def check_anchor(criterion: str, anchor: AnchorSet | None) -> None:
    if criterion in ANCHOR_CRITERIA and anchor is None:
        msg = f'criterion = {criterion!r} needs an anchor model (anchor=)'
        raise ValueError(msg)


def plan_anchor(search: _Search, speed_mps: float, anchor: AnchorSet,
                again: Callable[[float], _Search]) -> Plan:
    """The 'anchor' criterion's answer from the search at the request (``again(v)``: the
    search at template speed v): its refusal or the least predicted goal ratio."""
    if search.refusal is not None:
        return replace(search.refusal, criterion='anchor')
    chosen, (fp, report), score = _for_anchor(search, speed_mps, anchor, again)
    template = fp.average_speed * chosen.base.speed_scale
    note = (f' (anchor: template {template:.4g} m/s, robot predicted {score.robot_speed_mps:.3g} m/s, '
            f'flight {score.robot_flight_fraction:.2f}, the plan\'s {score.plan_flight_fraction:.2f})')
    return _finish(chosen, speed_mps, fp, report, 'anchor', note, anchor=score)


def ic_distance(a: FixedPoint, b: FixedPoint) -> float:
    """Distance of two touchdown states for the similar-ICs criterion: sqrt((dv / v_mean)^2 +
    dalpha^2 + dbeta^2), speed relative to the pair's mean, angles in radians (so 0.1 of relative
    speed weighs as 0.1 rad = 5.7 deg). Dimensionless v: independent of the robot's scale."""
    dv = (a.v - b.v) / (0.5 * (a.v + b.v))
    return math.sqrt(dv * dv + (a.alpha - b.alpha) ** 2 + (a.beta - b.beta) ** 2)


def plan_similar_ics(robot: RobotParams, speed_mps: float,
                     dampers: Sequence[str | float] = SIMILAR_ICS_DAMPERS,
                     *, atlas: Atlas | None = None, taus: Sequence[float] | None = None,
                     betas: Sequence[float] | None = None, limits: RobotLimits | None = None,
                     shapes: Sequence[float] = RECIRCULATION_SHAPES,
                     tau_rise: float = 0.0, anchor: AnchorSet | None = None) -> dict[str, Plan]:
    """The paper's choice (Section IV): one feasible stable fixed point per leg setting at
    ``speed_mps``, the set whose touchdown states (v, alpha, beta) are closest - the smallest sum
    of pairwise ``ic_distance``; ties go to the larger summed robustness. A setting with no
    feasible point gets its refusal and the others are matched among themselves. With ``anchor``
    (criterion 'anchor_similar_ics') only each setting's anchor-good points (predicted goal ratio
    <= 1) take part, or its least goal ratio one when it has none. Keys: the damper labels."""
    searches = {}
    by_label = {damper_label(d): d for d in dampers}

    def again(label: str, v: float) -> _Search:
        return _search(robot, v, by_label[label], atlas=atlas, taus=taus, betas=betas, limits=limits,
                       shapes=shapes, tau_rise=tau_rise)

    for d in dampers:
        srch = again(damper_label(d), speed_mps)
        searches[srch.label] = srch
    return similar_ics_plans(searches, speed_mps, anchor=anchor, again=again)


def similar_ics_plans(searches: Mapping[str, _Search], speed_mps: float,
                      anchor: AnchorSet | None = None,
                      again: Callable[[str, float], _Search] | None = None) -> dict[str, Plan]:
    """``plan_similar_ics``'s choice from one search per leg setting at ``speed_mps`` (keys: labels).

    With ``anchor`` and ``again(label, v)`` (that setting's search at template speed v): a setting
    with no aimed point at the request (``AnchorScore.aimed``: both goals predicted met with
    SPEED_AIM's and FLIGHT_AIM's margins) also takes the points at the template speed request / rho of its
    least-goal-ratio point, as the 'anchor' criterion does (up to ANCHOR_TEMPLATE_STEPS speeds,
    until one is aimed). The similar-ICs choice is then among the aimed points, else the
    anchor-good ones (goal ratio <= 1), else the least goal ratio; the plan's ``speed_mps`` stays
    the request."""
    options: dict[str, list[tuple[FixedPoint, LimitsReport | None, _Search]]] = {
        k: [(fp, r, srch) for fp, r in _feasible(srch)]
        for k, srch in searches.items() if srch.refusal is None}
    criterion = 'similar_ics' if anchor is None else 'anchor_similar_ics'
    scores: dict[int, AnchorScore] = {}
    if anchor is not None:
        for k, opts in options.items():
            model = anchor.for_setting(k)

            def score_of(o: tuple[FixedPoint, LimitsReport | None, _Search],
                         model: AnchorModel = model) -> AnchorScore:
                fp, srch = o[0], o[2]
                st = fp.stride
                assert st is not None
                ts = srch.base.time_scale
                return anchor_score(model, st.stance_time * ts, st.flight_time * ts,
                                    fp.average_speed * srch.base.speed_scale, speed_mps,
                                    beta_deg=math.degrees(fp.beta), tau=fp.params.tau)

            for o in opts:
                scores[id(o[0])] = score_of(o)
            tried = [speed_mps]
            for _ in range(ANCHOR_TEMPLATE_STEPS if again is not None else 0):
                if any(scores[id(o[0])].aimed for o in opts):
                    break
                least = min(opts, key=lambda o: (scores[id(o[0])].goal_ratio, -robustness(o[0])))
                sc = scores[id(least[0])]
                if sc.speed_aimed:
                    break  # the flight goal is what it misses: another speed does not help
                plan_speed = least[0].average_speed * least[2].base.speed_scale
                v_t = sc.request_mps * plan_speed / sc.robot_speed_mps
                if any(abs(v_t - v) <= 1e-3 * speed_mps for v in tried):
                    break
                tried.append(v_t)
                assert again is not None
                more = again(k, v_t)
                if more.refusal is None:
                    for fp, r in _feasible(more):
                        opts.append((fp, r, more))
                        scores[id(fp)] = score_of(opts[-1])
            aimed = [o for o in opts if scores[id(o[0])].aimed]
            good = aimed or [o for o in opts if scores[id(o[0])].goal_ratio <= 1.0]
            options[k] = good or [min(opts, key=lambda o: (scores[id(o[0])].goal_ratio, -robustness(o[0])))]
    out: dict[str, Plan] = {k: replace(srch.refusal, criterion=criterion)
                            for k, srch in searches.items() if srch.refusal is not None}
    if not options:
        return out
    keys = list(options)
    best: tuple[float, float, tuple[int, ...]] | None = None
    for combo in itertools.product(*(range(len(options[k])) for k in keys)):
        fps = [options[k][i][0] for k, i in zip(keys, combo, strict=True)]
        spread = sum(ic_distance(a, b) for a, b in itertools.combinations(fps, 2))
        score = (spread, -sum(robustness(fp) for fp in fps), combo)
        if best is None or score[:2] < best[:2]:
            best = score
    assert best is not None
    spread = best[0]
    for k, i in zip(keys, best[2], strict=True):
        fp, report, srch = options[k][i]
        note = f' (similar ICs across {", ".join(keys)}: summed distance {spread:.3g})'
        if srch is not searches[k]:
            note += f' (anchor: template {fp.average_speed * srch.base.speed_scale:.4g} m/s)'
        out[k] = _finish(srch, speed_mps, fp, report, criterion, note, anchor=scores.get(id(fp)))
    return out
