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
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable, Sequence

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
        for d in dampers:
            self.branches(d)
            self._pinned.add(damper_label(d))

    def branches(self, damper: str | float) -> Branches:
        """The damper's speed-independent search part, made at its first use (raises ValueError
        for an unknown damper, as ``plan_running``)."""
        key = damper_label(damper)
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
        got = self._searches.get(key)
        if got is None:
            got = search_at_speed(self.branches(damper), speed_mps, limits=self.limits, shapes=self.shapes,
                                  robust_only=robust_only)
            self._searches[key] = got
            if len(self._searches) > MAX_SEARCHES:
                self._searches.popitem(last=False)
        self._searches.move_to_end(key)
        return got

    def plan(self, speed_mps: float, damper: str | float, criterion: str = 'robust',
             anchor: AnchorSet | None = None) -> Plan:
        """``plan_running``'s answer for this index's robot, atlas and limits (same errors)."""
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
