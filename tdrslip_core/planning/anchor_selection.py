"""Planner criterion 'anchor': the feasible fixed point whose predicted robot run meets the issue's goals.

The identified anchor model (``tdrslip_core.planning.anchor``) predicts, from a plan's stance and flight
times (and, as its design needs, template speed, landing angle and torque), the robot's speed ratio
rho = v_robot / v_plan and its flight fraction. Issue 11's two goals
for a run are the speed within SPEED_TOLERANCE of the request and the flight fraction within
FLIGHT_TOLERANCE of the plan's. Each candidate is scored by the worse of the two, each as a share of
its tolerance:

    goal_ratio = max(|rho v_plan / v_request - 1| / SPEED_TOLERANCE, |flight_gap| / FLIGHT_TOLERANCE)

(<= 1: the model predicts both goals met; the planner's template-speed search goes on while the
predicted speed error is above SPEED_AIM of its tolerance, and anchor_similar_ics prefers "aimed"
points, whose speed error and flight gap are within SPEED_AIM and FLIGHT_AIM of their tolerances).
rho is ``AnchorPrediction.significant_ratio``: 1 where the identified ratio is within two standard
errors (of the fit, at that plan) of 1, as for the template-speed correction (a setting identified
on a few scattered runs would otherwise rank every candidate by a speed error it cannot resolve
and lose the flight goal).
v_plan is the plan's template speed: the request, or the request / rho of a template-corrected
candidate. The criterion picks the least goal ratio, ties to the more robust candidate. Pure
numbers: the candidates come from the planner.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

from tdrslip_core.planning.anchor import AnchorModel

#: Issue 11's goals: robot speed within 5 % of the request, flight fraction within 7 points of the plan's.
SPEED_TOLERANCE = 0.05
FLIGHT_TOLERANCE = 0.07
#: The share of SPEED_TOLERANCE a plan's predicted speed error may use when a template speed can
#: bring it closer: the mean of a few runs scatters around even an exact prediction by about half
#: the tolerance (seed-to-seed s.d. ~0.07 of the ratio), so a plan predicted at the tolerance's edge
#: meets the goal about half the time and one predicted on the request most often.
SPEED_AIM = 0.5
#: The same for the flight fraction, when another candidate can bring it closer: the flight
#: planes' residual s.d. is 0.02-0.06 a run, so a plan predicted 6 points off often lands over 7.
FLIGHT_AIM = 0.5

C = TypeVar('C')


@dataclass(frozen=True)
class AnchorScore:
    """What the anchor model predicts the robot does with one candidate plan."""

    robot_speed_mps: float  # rho x the plan's average speed
    request_mps: float
    robot_flight_fraction: float
    plan_flight_fraction: float
    inside: bool  # the plan's (T_s, T_f) lies in the model's identification box

    @property
    def speed_error(self) -> float:
        """Predicted robot speed relative to the request, minus 1."""
        return self.robot_speed_mps / self.request_mps - 1.0

    @property
    def flight_gap(self) -> float:
        return self.robot_flight_fraction - self.plan_flight_fraction

    @property
    def goal_ratio(self) -> float:
        return max(abs(self.speed_error) / SPEED_TOLERANCE, abs(self.flight_gap) / FLIGHT_TOLERANCE)

    @property
    def speed_aimed(self) -> bool:
        """The predicted speed error within SPEED_AIM of its tolerance."""
        return abs(self.speed_error) <= SPEED_AIM * SPEED_TOLERANCE

    @property
    def flight_aimed(self) -> bool:
        """The predicted flight gap within FLIGHT_AIM of its tolerance."""
        return abs(self.flight_gap) <= FLIGHT_AIM * FLIGHT_TOLERANCE

    @property
    def aimed(self) -> bool:
        """Both goals predicted met with SPEED_AIM's and FLIGHT_AIM's margins."""
        return self.goal_ratio <= 1.0 and self.speed_aimed and self.flight_aimed


def anchor_score(model: AnchorModel, stance_s: float, flight_s: float, plan_speed_mps: float,
                 request_mps: float, *, beta_deg: float = math.nan, tau: float = math.nan) -> AnchorScore:
    """The model's prediction for a plan of stance / flight time (s), average speed (m/s), landing
    angle (deg) and tau~, judged against ``request_mps`` (the plan's own speed unless it is a
    template-corrected one)."""
    pred = model.predict(stance_s, flight_s, plan_speed_mps, beta_deg=beta_deg, tau=tau)
    return AnchorScore(robot_speed_mps=pred.significant_ratio * plan_speed_mps, request_mps=request_mps,
                       robot_flight_fraction=pred.flight_fraction,
                       plan_flight_fraction=pred.template_flight_fraction, inside=pred.inside)


def choose_for_anchor(candidates: Sequence[C], score_of: Callable[[C], AnchorScore],
                      robustness_of: Callable[[C], float]) -> tuple[C, AnchorScore]:
    """The candidate with the least goal ratio; equal ratios: the larger robustness. Raises
    ValueError for no candidates."""
    if not candidates:
        msg = 'no candidates to choose from'
        raise ValueError(msg)
    scored = [(c, score_of(c)) for c in candidates]
    return min(scored, key=lambda cs: (cs[1].goal_ratio, -robustness_of(cs[0])))
