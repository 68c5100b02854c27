"""The planner's atlas indexed by damper: answers ``plan_running``'s requests without its search.

A request's search has two parts (``tdrslip_core.planning.planner``): what depends only on the damper
(the atlas row of the nearest damping carried to the damper's by Newton continuation, the branch
ends refined, the neighbouring pairs and the feasible speed intervals: ``Branches``) and what
depends on the speed (Newton on the bracketing pairs, stability and the limits assessment of each
solution). ``PlannerIndex`` makes the first part once per damper - for the presets at
construction, for any other damper at its first request - and keeps the per-speed searches of
recent requests, so the similar-ICs criterion's three leg settings at one speed are searched
once; for the robust criterion the limits are assessed only for the points that can be chosen
(``search_at_speed(robust_only=True)``). The answers equal ``plan_running``'s for the same
arguments: the index calls the same functions on the same inputs, only fewer times.

Speed lattice (criteria 'robust' and 'similar_ics'): a request is answered with ``plan_running``'s
answer at a speed of the lattice k * SPEED_STEP_MPS (k an integer): the nearest lattice speed, or the
other neighbour when only that one has a plan. Requests on the lattice (1.5, 2.0, 2.02 m/s) get
``plan_running``'s very answer; others a plan whose average speed is within SPEED_STEP_MPS of the
request (``Plan.solved_speed_mps`` says which, the message too). The lattice answers are made once
and kept, so ``precompute`` can make every lattice speed of a damper's feasible intervals ahead
(the node does it in a background thread) and a request then costs a dictionary look-up instead
of Newton on every bracketing pair and the limits of every candidate (docs/decisions.md, Issue 16).
The anchor criteria are answered at the requested speed (their anchor model can change).
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace

from tdrslip_core.damper import DAMPER_PRESETS
from tdrslip_core.maps.atlas import Atlas
from tdrslip_core.model.params import RobotParams
from tdrslip_core.planning.anchor import AnchorSet
from tdrslip_core.planning.planner import (
    RECIRCULATION_SHAPES,
    Branches,
    Plan,
    RobotLimits,
    _Search,
    check_anchor,
    check_criterion,
    check_speed,
    damper_branches,
    damper_label,
    plan_anchor,
    plan_robust,
    search_at_speed,
    similar_ics_dampers,
    similar_ics_plans,
)

#: Dampers other than the presets whose branches are kept (least recently used dropped first);
#: each is ~0.1 MB and ~0.1-0.3 s to make again.
MAX_EXTRA_DAMPERS = 32
#: Per-speed searches kept: enough for one similar-ICs request over all leg settings and the
#: next request's reuse of them.
MAX_SEARCHES = 16
#: The speed lattice (m/s) the index answers on: 1.5 and 2.0 m/s, the paper's speeds, lie on it, and
#: a request off it is answered within this of its speed; a lattice speed costs one search ahead.
SPEED_STEP_MPS = 0.02
#: The criteria answered on the lattice (the anchor criteria depend on a settable anchor model).
LATTICE_CRITERIA = ('robust', 'similar_ics')


def lattice_index(speed_mps: float) -> int:
    """The lattice point nearest ``speed_mps`` (k, for the speed k * SPEED_STEP_MPS)."""
    return round(speed_mps / SPEED_STEP_MPS)


def lattice_speed(k: int) -> float:
    """The speed of lattice point k (m/s); k / (1 / step) keeps 1.5 and 2.0 exact."""
    return k / round(1.0 / SPEED_STEP_MPS)


class PlannerIndex:
    """``plan_running(robot, speed, damper, atlas=atlas, limits=limits, criterion=...,
    shapes=shapes, tau_rise=tau_rise, taus=taus, betas=betas)`` as ``index.plan(speed, damper,
    criterion)``, with the damper-dependent part made once per damper (module docstring).
    ``dampers``: made at construction (default: the presets)."""

    def __init__(self, robot: RobotParams, atlas: Atlas | None, *, limits: RobotLimits | None = None,
                 shapes: Sequence[float] = RECIRCULATION_SHAPES, tau_rise: float = 0.0,
                 taus: Sequence[float] | None = None, betas: Sequence[float] | None = None,
                 dampers: Iterable[str | float] = tuple(DAMPER_PRESETS)) -> None:
        self.robot, self.atlas, self.limits = robot, atlas, limits
        self.shapes, self.tau_rise = tuple(shapes), tau_rise
        self._taus, self._betas = taus, betas
        self._branches: OrderedDict[str, Branches] = OrderedDict()
        self._pinned: set[str] = set()
        self._searches: OrderedDict[tuple[str, float, bool], _Search] = OrderedDict()
        # (damper label, criterion, k) -> plan_running's answer at lattice speed k; never dropped
        # (a few hundred plans per damper, each ~50 kB with its stride).
        self._lattice: dict[tuple[str, str, int], Plan] = {}
        # The caches are shared with ``precompute`` in another thread: held only to read and write
        # them, never while planning (a request must not wait for a precomputed point).
        self._cache_lock = threading.RLock()
        for d in dampers:
            self.branches(d)
            self._pinned.add(damper_label(d))

    def branches(self, damper: str | float) -> Branches:
        """The damper's speed-independent search part, made at its first use (raises ValueError
        for an unknown damper, as ``plan_running``)."""
        key = damper_label(damper)
        with self._cache_lock:
            got = self._branches.get(key)
            if got is None:
                got = damper_branches(self.robot, damper, atlas=self.atlas, taus=self._taus,
                                      betas=self._betas, tau_rise=self.tau_rise)
                self._branches[key] = got
                extra = [k for k in self._branches if k not in self._pinned]
                if len(extra) > MAX_EXTRA_DAMPERS:
                    del self._branches[extra[0]]
            self._branches.move_to_end(key)
            return got

    def _search(self, speed_mps: float, damper: str | float, robust_only: bool = False) -> _Search:
        key = (damper_label(damper), float(speed_mps), robust_only)
        branches = self.branches(damper)
        with self._cache_lock:
            got = self._searches.get(key)
        if got is None:
            got = search_at_speed(branches, speed_mps, limits=self.limits, shapes=self.shapes,
                                  robust_only=robust_only)
        with self._cache_lock:
            self._searches[key] = got
            self._searches.move_to_end(key)
            if len(self._searches) > MAX_SEARCHES:
                self._searches.popitem(last=False)
        return got

    def plan(self, speed_mps: float, damper: str | float, criterion: str = 'robust',
             anchor: AnchorSet | None = None) -> Plan:
        """``plan_running``'s answer for this index's robot, atlas and limits (same errors), at the
        request's lattice speed for LATTICE_CRITERIA (module docstring)."""
        check_criterion(criterion)
        check_anchor(criterion, anchor)
        check_speed(speed_mps)
        if criterion not in LATTICE_CRITERIA:
            return self.plan_exact(speed_mps, damper, criterion, anchor)
        k = max(1, lattice_index(speed_mps))
        if lattice_speed(k) == speed_mps:
            return self.lattice_plan(k, damper, criterion)
        # The nearest neighbour, else the other one when only it has a plan.
        other = k + 1 if speed_mps > lattice_speed(k) else max(1, k - 1)
        at, got = k, self.lattice_plan(k, damper, criterion)
        if not got.ok and other != k:
            alt = self.lattice_plan(other, damper, criterion)
            if alt.ok:
                at, got = other, alt
        solved = lattice_speed(at)
        return replace(got, speed_mps=speed_mps, solved_speed_mps=solved,
                       message=f'{got.message} (answered at the speed lattice point {solved:g} m/s for '
                               f'the request {speed_mps:g} m/s, step {SPEED_STEP_MPS:g} m/s)')

    def lattice_plan(self, k: int, damper: str | float, criterion: str) -> Plan:
        """``plan_running``'s answer at lattice speed k, made once."""
        key = (damper_label(damper), criterion, k)
        with self._cache_lock:
            got = self._lattice.get(key)
        if got is None:
            got = self.plan_exact(lattice_speed(k), damper, criterion)
            with self._cache_lock:
                got = self._lattice.setdefault(key, got)
        return got

    def lattice_plans(self, damper: str | float, criterion: str = 'robust') -> list[Plan]:
        """The lattice answers made so far for ``damper`` and ``criterion``, in speed order."""
        label = damper_label(damper)
        with self._cache_lock:
            return [p for (d, c, _), p in sorted(self._lattice.items(), key=lambda kv: kv[0][2])
                    if d == label and c == criterion]

    def lattice_points(self, damper: str | float) -> list[int]:
        """The lattice points of the damper's feasible intervals, one beyond each end."""
        out: set[int] = set()
        for lo, hi in self.branches(damper).intervals:
            out.update(range(max(1, math.floor(lo / SPEED_STEP_MPS)), math.ceil(hi / SPEED_STEP_MPS) + 1))
        return sorted(out)

    def precompute(self, damper: str | float, criterion: str = 'robust', *, near_mps: float | None = None,
                   stop: Callable[[], bool] = lambda: False) -> int:
        """Make every lattice answer of ``lattice_points`` (nearest ``near_mps`` first), until
        ``stop()``; returns how many were made here."""
        check_criterion(criterion)
        if criterion not in LATTICE_CRITERIA:
            return 0
        points = self.lattice_points(damper)
        if near_mps is not None:
            points.sort(key=lambda k: abs(lattice_speed(k) - near_mps))
        made = 0
        label = damper_label(damper)
        for k in points:
            if stop():
                break
            with self._cache_lock:
                if (label, criterion, k) in self._lattice:
                    continue
            self.lattice_plan(k, damper, criterion)
            made += 1
        return made

    def plan_exact(self, speed_mps: float, damper: str | float, criterion: str = 'robust',
                   anchor: AnchorSet | None = None) -> Plan:
        """``plan_running``'s answer at exactly ``speed_mps`` (the search at that speed)."""
        check_criterion(criterion)
        check_anchor(criterion, anchor)
        check_speed(speed_mps)
        if criterion in ('similar_ics', 'anchor_similar_ics'):
            searches = {}
            by_label = {damper_label(d): d for d in similar_ics_dampers(damper)}
            for d in by_label.values():
                srch = self._search(speed_mps, d)
                searches[srch.label] = srch
            return similar_ics_plans(searches, speed_mps,
                                     anchor=anchor if criterion == 'anchor_similar_ics' else None,
                                     again=lambda k, v: self._search(v, by_label[k]))[damper_label(damper)]
        if criterion == 'anchor':
            assert anchor is not None
            return plan_anchor(self._search(speed_mps, damper), speed_mps, anchor,
                               lambda v: self._search(v, damper))
        return plan_robust(self._search(speed_mps, damper, robust_only=True), speed_mps)

    def feasible_intervals_mps(self, damper: str | float) -> tuple[tuple[float, float], ...]:
        """The damper's feasible speed intervals (m/s), robot limits not applied."""
        return self.branches(damper).intervals
