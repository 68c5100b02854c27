"""Planner criterion 'anchor' (tdrslip_core.planning.anchor_selection, plan_running's hook)."""

from __future__ import annotations

import math

import pytest

from tdrslip_core.planning.anchor import POOLED, AnchorModel, AnchorSample, AnchorSet, fit_anchor_set
from tdrslip_core.planning.anchor_selection import (
    FLIGHT_TOLERANCE,
    SPEED_TOLERANCE,
    anchor_score,
    choose_for_anchor,
)

# rho = 1.2 - 2 T_f (long flights underrun), FF_robot = 0.6 whatever the plan.
MODEL = AnchorModel(ratio_coef=(1.2, 0.0, -2.0), flight_coef=(0.6, 0.0, 0.0), ratio_sd=0.0, flight_sd=0.0,
                    stance_range_s=(0.04, 0.1), flight_range_s=(0.03, 0.3))


def test_goal_ratio_is_the_worse_goal_in_units_of_its_tolerance():
    s = anchor_score(MODEL, 0.06, 0.1, 2.0, 2.0)  # rho 1.0, plan flight 0.625 -> gap -0.025
    assert s.robot_speed_mps == pytest.approx(2.0)
    assert s.goal_ratio == pytest.approx(0.025 / FLIGHT_TOLERANCE)
    s = anchor_score(MODEL, 0.06, 0.05, 2.0, 2.0)  # rho 1.1, plan flight 0.4545
    assert s.goal_ratio == pytest.approx(max(0.1 / SPEED_TOLERANCE, (0.6 - 0.05 / 0.11) / FLIGHT_TOLERANCE))


def test_choose_picks_the_least_goal_ratio_ties_to_robustness():
    # (stance, flight, robustness): the most robust is the worst for the anchor.
    cands = [(0.06, 0.2, 0.9), (0.06, 0.1, 0.1), (0.06, 0.09, 0.3), (0.05, 0.3, 0.5)]
    ratios = [anchor_score(MODEL, ts, tf, 2.0, 2.0).goal_ratio for ts, tf, _ in cands]

    def score_of(c):
        return anchor_score(MODEL, c[0], c[1], 2.0, 2.0)

    best, score = choose_for_anchor(cands, score_of, lambda c: c[2])
    assert best == cands[ratios.index(min(ratios))] and score.goal_ratio == min(ratios)
    same = [(0.06, 0.1, 0.1), (0.06, 0.1, 0.4), (0.06, 0.1, 0.2)]
    best, _ = choose_for_anchor(same, score_of, lambda c: c[2])
    assert best[2] == 0.4
    with pytest.raises(ValueError, match='no candidates'):
        choose_for_anchor([], lambda c: anchor_score(MODEL, 0.06, 0.1, 2.0, 2.0), lambda c: 0.0)


@pytest.mark.slow
def test_planner_anchor_criterion_beats_every_independently_planned_candidate(small_1m_atlas_file):
    """Per torque and landing-angle interval of the atlas, the most robust plan (criterion robust,
    that torque and interval alone) is a feasible candidate the criterion could have chosen: the
    anchor plan's predicted goal ratio, recomputed from its own times, is no larger than any of
    theirs, and below the robust plan's."""
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.planner import plan_running

    atlas = Atlas.load(small_1m_atlas_file)
    robot = RobotParams()
    probe = plan_running(robot, 100.0, '1M', atlas=atlas)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    betas = atlas.spec.beta_values
    for w in (0.3, 0.5, 0.7, 0.15, 0.85):
        v = lo + w * (hi - lo)
        per_tau = [plan_running(robot, v, '1M', atlas=atlas, taus=(tau,), betas=betas[i:i + 2])
                   for tau in atlas.spec.tau_values for i in range(len(betas) - 1)]
        per_tau = [p for p in per_tau if p.ok]
        if len({round(p.flight_s, 6) for p in per_tau}) >= 2:
            break
    assert len({round(p.flight_s, 6) for p in per_tau}) >= 2
    # A model under which the robust plan is not the best for the anchor: the robot flies the
    # flight fraction of the independent candidate farthest from the robust plan's, at the plan's speed.
    robust = plan_running(robot, v, '1M', atlas=atlas)
    assert robust.ok

    def fraction(p):
        return p.flight_s / p.period_s

    ff = fraction(max(per_tau, key=lambda p: abs(fraction(p) - fraction(robust))))
    assert abs(ff - fraction(robust)) > 0.005
    model = AnchorModel(ratio_coef=(1.0, 0.0, 0.0), flight_coef=(ff, 0.0, 0.0), ratio_sd=0.0, flight_sd=0.0,
                        stance_range_s=(0.0, 1.0), flight_range_s=(0.0, 1.0))
    aset = AnchorSet({POOLED: model})

    def ratio(p):
        return anchor_score(model, p.stance_s, p.flight_s, p.average_speed_mps, v).goal_ratio

    plan = plan_running(robot, v, '1M', atlas=atlas, criterion='anchor', anchor=aset)
    assert plan.ok and plan.criterion == 'anchor' and plan.anchor is not None
    assert plan.average_speed_mps == pytest.approx(v, rel=1e-5)
    assert plan.anchor.goal_ratio == pytest.approx(ratio(plan), rel=1e-6)
    assert ratio(plan) <= min(ratio(p) for p in per_tau) + 1e-6
    assert ratio(plan) < ratio(robust)
    # The planner node's index gives the same answer.
    from tdrslip_core.planning.planner_index import PlannerIndex

    same = PlannerIndex(robot, atlas, dampers=('1M',)).plan(v, '1M', 'anchor', anchor=aset)
    assert same.fixed_point is not None and plan.fixed_point is not None
    assert same.fixed_point.beta == plan.fixed_point.beta
    assert same.fixed_point.params.tau == plan.fixed_point.params.tau
    with pytest.raises(ValueError, match='anchor model'):
        plan_running(robot, v, '1M', atlas=atlas, criterion='anchor')


@pytest.mark.slow
def test_plan_cli_criterion_anchor_reports_the_prediction(tmp_path, small_1m_atlas_file, capsys):
    import json

    import yaml

    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli import main as cli_main

    probe = plan_running(RobotParams(), 100.0, '1M', atlas=Atlas.load(small_1m_atlas_file))
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    v = 0.5 * (lo + hi)
    runs = [AnchorSample(f'r{i}', 0.06, 0.06 + 0.01 * i, v, v, 0.6 + 0.01 * i, setting='1M')
            for i in range(5)]
    aset = fit_anchor_set(runs)
    path = tmp_path / 'anchor.yaml'
    path.write_text(yaml.safe_dump(aset.to_dict()))
    args = ['plan', '--speed', repr(v), '--damper', '1M', '--atlas', str(small_1m_atlas_file),
            '--criterion', 'anchor', '--anchor', str(path), '--json']
    assert cli_main(args) == 0
    d = json.loads(capsys.readouterr().out)
    assert d['criterion'] == 'anchor' and d['anchor_template_speed_mps'] is None
    expect = anchor_score(aset.for_setting('1M'), d['stance_s'], d['flight_s'], d['average_speed_mps'], v)
    assert d['anchor_prediction']['robot_flight_fraction'] == pytest.approx(expect.robot_flight_fraction)
    assert d['anchor_prediction']['goal_ratio'] == pytest.approx(expect.goal_ratio)
    (tmp_path / 'bad.yaml').write_text('format: other\n')
    assert cli_main([*args[:-2], str(tmp_path / 'bad.yaml'), '--json']) != 0
    assert 'bad.yaml' in capsys.readouterr().err


def test_anchor_similar_ics_plans_the_template_speed_a_slow_robot_needs(small_1m_atlas_file):
    """A 1M robot predicted (significantly) 10 % slower than every plan: no point at the request is
    anchor-good, so anchor_similar_ics plans the template at request / 0.9, whose predicted robot
    speed is the request; the plan keeps the request as its speed, and the index agrees."""
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_core.planning.planner_index import PlannerIndex

    atlas = Atlas.load(small_1m_atlas_file)
    robot = RobotParams()
    probe = plan_running(robot, 100.0, '1M', atlas=atlas)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    v = lo + 0.3 * (hi - lo)
    assert v / 0.9 < hi
    at_template = plan_running(robot, v / 0.9, '1M', atlas=atlas)
    ff = at_template.flight_s / at_template.period_s  # the robot flies as the template's plan there
    slow = AnchorSet({POOLED: AnchorModel(ratio_coef=(0.9,), ratio_features=(), flight_coef=(ff, 0.0, 0.0),
                                          ratio_sd=0.0, flight_sd=0.0, stance_range_s=(0.0, 1.0),
                                          flight_range_s=(0.0, 1.0))})
    plan = plan_running(robot, v, '1M', atlas=atlas, criterion='anchor_similar_ics', anchor=slow)
    assert plan.ok and plan.criterion == 'anchor_similar_ics' and plan.anchor is not None
    assert plan.speed_mps == v
    assert plan.average_speed_mps == pytest.approx(v / 0.9, rel=2e-3)
    assert abs(plan.anchor.speed_error) <= SPEED_TOLERANCE and 'template' in plan.message
    same = PlannerIndex(robot, atlas).plan(v, '1M', 'anchor_similar_ics', anchor=slow)
    assert same.fixed_point is not None and plan.fixed_point is not None
    assert same.fixed_point.beta == plan.fixed_point.beta and same.average_speed_mps == plan.average_speed_mps
    # Predicted 3 % slow: the goal is met at the request already, but the criterion aims inside
    # it (SPEED_AIM): the template at request / 0.97.
    ff_near = (lambda p: p.flight_s / p.period_s)(plan_running(robot, v / 0.97, '1M', atlas=atlas))
    near = AnchorSet({POOLED: AnchorModel(ratio_coef=(0.97,), ratio_features=(),
                                          flight_coef=(ff_near, 0.0, 0.0), ratio_sd=0.0, flight_sd=0.0,
                                          stance_range_s=(0.0, 1.0), flight_range_s=(0.0, 1.0))})
    robust = plan_running(robot, v, '1M', atlas=atlas)
    at_request = anchor_score(near.for_setting('1M'), robust.stance_s, robust.flight_s, v, v)
    assert at_request.goal_ratio <= 1.0 and not at_request.speed_aimed
    aimed = plan_running(robot, v, '1M', atlas=atlas, criterion='anchor_similar_ics', anchor=near)
    assert aimed.anchor is not None and aimed.anchor.aimed, aimed.anchor
    assert aimed.average_speed_mps == pytest.approx(v / 0.97, rel=2e-3)
    # A robot that runs as planned: the request itself, as before.
    exact = AnchorSet({POOLED: AnchorModel(ratio_coef=(1.0,), ratio_features=(), flight_coef=(ff, 0.0, 0.0),
                                           ratio_sd=0.0, flight_sd=0.0, stance_range_s=(0.0, 1.0),
                                           flight_range_s=(0.0, 1.0))})
    plain = plan_running(robot, v, '1M', atlas=atlas, criterion='anchor_similar_ics', anchor=exact)
    assert plain.average_speed_mps == pytest.approx(v, rel=1e-5)


def test_anchor_similar_ics_aims_inside_the_flight_tolerance(small_1m_atlas_file):
    """A robot that runs at the plan's speed and flies FF0 whatever the plan: FF0 is set 6 points
    from the most robust candidate's flight fraction (goal met, but at the tolerance's edge) and
    within FLIGHT_AIM of another candidate's; anchor_similar_ics plans the latter."""
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.anchor_selection import FLIGHT_AIM
    from tdrslip_core.planning.planner import _feasible, _search, plan_running, robustness

    atlas = Atlas.load(small_1m_atlas_file)
    robot = RobotParams()
    probe = plan_running(robot, 100.0, '1M', atlas=atlas)
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    edge = 0.06
    assert FLIGHT_AIM * FLIGHT_TOLERANCE < edge - 0.02 and edge < FLIGHT_TOLERANCE
    for share in (0.3, 0.5, 0.7, 0.2, 0.8):
        v = lo + share * (hi - lo)
        search = _search(robot, v, '1M', atlas=atlas, taus=None, betas=None, limits=None)
        cands = [fp for fp, _ in _feasible(search)]
        ff = {id(fp): fp.stride.flight_time / (fp.stride.flight_time + fp.stride.stance_time) for fp in cands}
        top = max(cands, key=robustness)
        others = [fp for fp in cands if 0.03 <= abs(ff[id(fp)] - ff[id(top)]) <= 0.09]
        if others:
            break
    else:
        pytest.skip('no speed of the small atlas has two candidates 3-9 flight points apart')
    other = others[0]
    ff0 = ff[id(top)] + edge * math.copysign(1.0, ff[id(other)] - ff[id(top)])
    model = AnchorSet({POOLED: AnchorModel(ratio_coef=(1.0,), ratio_features=(), flight_coef=(ff0, 0.0, 0.0),
                                           ratio_sd=0.0, flight_sd=0.0, stance_range_s=(0.0, 1.0),
                                           flight_range_s=(0.0, 1.0))})
    robust = plan_running(robot, v, '1M', atlas=atlas)
    at_robust = anchor_score(model.for_setting('1M'), robust.stance_s, robust.flight_s, v, v)
    assert at_robust.goal_ratio <= 1.0 and not at_robust.flight_aimed  # acceptable, not aimed
    plan = plan_running(robot, v, '1M', atlas=atlas, criterion='anchor_similar_ics', anchor=model)
    assert plan.ok and plan.anchor is not None and plan.anchor.aimed, plan.anchor
    assert abs(plan.anchor.flight_gap) <= FLIGHT_AIM * FLIGHT_TOLERANCE
    assert plan.fixed_point is not None and robust.fixed_point is not None
    chosen, most_robust = plan.fixed_point, robust.fixed_point
    assert (chosen.beta, chosen.params.tau) != (most_robust.beta, most_robust.params.tau)
    assert plan.average_speed_mps == pytest.approx(v, rel=1e-5)
    from tdrslip_core.planning.planner_index import PlannerIndex

    same = PlannerIndex(robot, atlas).plan(v, '1M', 'anchor_similar_ics', anchor=model)
    assert same.fixed_point is not None
    assert (same.fixed_point.beta, same.fixed_point.params.tau) == (chosen.beta, chosen.params.tau)
