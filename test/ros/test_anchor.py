"""The template-to-anchor correction (tdrslip_core.planning.anchor) and `tdrslip anchor show`."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from tdrslip_core.planning.anchor import (
    POOLED,
    AnchorError,
    AnchorModel,
    AnchorSample,
    AnchorSet,
    fit_anchor_model,
    fit_anchor_set,
    plan_for_anchor,
    template_speed_for,
)
from tdrslip_ros.cli import main as cli_main

RATIO = (1.3, -1.0, -1.5)  # rho = 1.3 - 1.0 T_s - 1.5 T_f
FLIGHT = (0.2, 0.5, 0.8)


def _samples(noise: float = 0.0, seed: int = 0) -> list[AnchorSample]:
    rng = np.random.default_rng(seed)
    out = []
    for i, (ts, tf) in enumerate([(0.05, 0.06), (0.06, 0.1), (0.07, 0.15), (0.05, 0.2), (0.08, 0.08),
                                  (0.065, 0.12), (0.055, 0.25)]):
        v = 2.0 + 0.1 * i
        rho = RATIO[0] + RATIO[1] * ts + RATIO[2] * tf + noise * rng.standard_normal()
        ff = FLIGHT[0] + FLIGHT[1] * ts + FLIGHT[2] * tf + noise * rng.standard_normal()
        out.append(AnchorSample(f'p{i}', ts, tf, v, v * rho, ff))
    return out


def test_fit_recovers_the_planes_and_ignores_faulted_runs():
    samples = [*_samples(), AnchorSample('fell', 0.06, 0.1, 2.0, math.nan, math.nan, fault='fell over')]
    model = fit_anchor_model(samples)
    np.testing.assert_allclose(model.ratio_coef, RATIO, atol=1e-9)
    np.testing.assert_allclose(model.flight_coef, FLIGHT, atol=1e-9)
    assert model.ratio_sd < 1e-9
    p = model.predict(0.06, 0.1)
    assert p.speed_ratio == pytest.approx(1.3 - 0.06 - 0.15)
    assert p.flight_gap == pytest.approx(0.2 + 0.03 + 0.08 - 0.1 / 0.16)
    assert p.inside and not model.predict(0.06, 0.4).inside
    noisy = fit_anchor_model(_samples(noise=0.02))
    assert 0.005 < noisy.ratio_sd < 0.05


def test_round_trip_and_bad_input_name_the_problem():
    model = fit_anchor_model(_samples(noise=0.01))
    back = AnchorModel.from_dict(yaml.safe_load(yaml.safe_dump(model.to_dict())))
    assert back.ratio_coef == model.ratio_coef and back.samples == model.samples
    with pytest.raises(AnchorError, match='not an anchor model'):
        AnchorModel.from_dict({'format': 'other'})
    few = fit_anchor_model(_samples()[:4])  # too few for planes: the means
    assert few.ratio_features == () and few.flight_coef[1:] == (0.0, 0.0)
    assert few.ratio_coef == (pytest.approx(np.mean([s.speed_ratio for s in _samples()[:4]])),)
    with pytest.raises(AnchorError, match='usable identification runs'):
        fit_anchor_model(_samples()[:1])
    with pytest.raises(AnchorError, match='ratio_coef'):
        AnchorModel((1.0, math.nan, 0.0), FLIGHT, 0.0, 0.0, (0.0, 1.0), (0.0, 1.0))
    with pytest.raises(AnchorError, match='ratio_features'):
        AnchorModel((1.0, 0.0), FLIGHT, 0.0, 0.0, (0.0, 1.0), (0.0, 1.0), ratio_features=('slope',))
    # A file from before the feature designs (no 'features', no 'cov') is the plane it was.
    plane = fit_anchor_model(_samples(noise=0.01), designs=(('T_s', 'T_f'),))
    old = plane.to_dict()
    del old['speed_ratio']['features'], old['speed_ratio']['cov']
    legacy = AnchorModel.from_dict(old)
    assert legacy.ratio_features == ('T_s', 'T_f') and legacy.ratio_cov is None
    assert legacy.predict(0.06, 0.1).speed_ratio == pytest.approx(plane.predict(0.06, 0.1).speed_ratio)


def test_the_ratio_design_with_the_least_leave_one_out_error_is_chosen():
    # rho depends on the template speed as well: the plane in (T_s, T_f) cannot fit it, the design
    # with v can; the design with beta and tau needs them recorded (these runs have none).
    rng = np.random.default_rng(3)
    runs = []
    for i in range(12):
        ts, tf, v = 0.04 + 0.004 * i, 0.05 + 0.02 * ((i * 7) % 12), 1.3 + 0.1 * ((i * 5) % 11)
        rho = 1.1 - 2.0 * ts + 0.5 * tf - 0.1 * v + 0.002 * rng.standard_normal()
        runs.append(AnchorSample(f'p{i}', ts, tf, v, v * rho, 0.6))
    model = fit_anchor_model(runs)
    assert model.ratio_features == ('T_s', 'T_f', 'v')
    assert set(model.ratio_loo_sd) == {'', 'T_s+T_f', 'T_s+T_f+v'}
    assert model.ratio_loo_sd['T_s+T_f+v'] < 0.2 * model.ratio_loo_sd['T_s+T_f']
    np.testing.assert_allclose(model.ratio_coef, (1.1, -2.0, 0.5, -0.1), atol=0.05)
    with pytest.raises(AnchorError, match="needs the plan's v"):
        model.predict(0.05, 0.1)
    p = model.predict(0.05, 0.1, 1.6)
    assert p.speed_ratio == pytest.approx(1.1 - 0.1 + 0.05 - 0.16, abs=0.005)
    # The standard error grows away from the runs (covariance of the fit), and is small inside.
    far = model.predict(0.2, 0.6, 4.0)
    assert p.speed_ratio_se < 0.002 < far.speed_ratio_se
    with_angles = [dataclasses.replace(r, beta_deg=80.0 + (i * 3) % 7, tau=0.1 * (i % 5)) for i, r in
                   enumerate(runs)]
    assert 'T_s+T_f+v+beta+tau' in fit_anchor_model(with_angles).ratio_loo_sd


def test_template_speed_makes_the_predicted_anchor_speed_the_request():
    model = fit_anchor_model(_samples())

    def plan_times(v: float) -> tuple[float, float]:  # faster template plans: shorter flights
        return 0.06, 0.6 / v

    v_t, n = template_speed_for(2.0, plan_times, model)
    assert v_t * model.predict(*plan_times(v_t)).speed_ratio == pytest.approx(2.0, rel=2e-3)
    assert v_t > 2.0 and 1 < n < 20
    with pytest.raises(AnchorError, match='no plan at template speed'):
        template_speed_for(2.0, lambda v: None, model)


def test_a_ratio_within_two_standard_errors_of_one_is_not_applied():
    ratios = [0.93, 1.05, 0.97, 0.99]  # mean 0.985, sd 0.05: the identification cannot tell it from 1
    runs = [AnchorSample(f'p{i}', 0.06, 0.07 + 0.01 * i, 2.0, 2.0 * r, 0.5) for i, r in enumerate(ratios)]
    model = fit_anchor_model(runs)
    p = model.predict(0.06, 0.08)
    assert p.speed_ratio == pytest.approx(0.985) and p.speed_ratio_se == pytest.approx(p.speed_ratio_sd / 2)
    assert p.significant_ratio == 1.0
    assert template_speed_for(1.5, lambda v: (0.06, 0.08), model) == (1.5, 1)
    exact = fit_anchor_model(_samples())  # no noise: every deviation from 1 is resolved
    assert exact.predict(0.06, 0.1).significant_ratio == exact.predict(0.06, 0.1).speed_ratio


def test_plan_for_anchor_plans_the_corrected_template_speed():
    from dataclasses import dataclass

    @dataclass(frozen=True)
    class FakePlan:
        ok: bool
        speed: float
        stance_s: float = 0.06
        flight_s: float = 0.1

    model = fit_anchor_model(_samples())
    asked: list[float] = []

    def plan_at(v: float) -> FakePlan:
        asked.append(v)
        return FakePlan(True, v, flight_s=0.6 / v)

    plan, v_t = plan_for_anchor(plan_at, 2.0, model)
    assert plan.speed == v_t == asked[-1]
    assert v_t * model.predict(plan.stance_s, plan.flight_s).speed_ratio == pytest.approx(2.0, rel=2e-3)
    with pytest.raises(AnchorError, match='no plan'):
        plan_for_anchor(lambda v: FakePlan(False, v), 2.0, model)


def test_a_setting_with_enough_runs_gets_its_own_model_others_the_pooled_one():
    own = [dataclasses.replace(s, setting='1M') for s in _samples()]
    other = [dataclasses.replace(s, setting='none', anchor_speed=0.5 * s.anchor_speed)
             for s in _samples()[:3]]
    lone = [dataclasses.replace(_samples()[0], setting='500k')]
    models = fit_anchor_set(own + other + lone)
    assert set(models.models) == {POOLED, '1M', 'none'}
    assert models.for_setting('none').ratio_features == ()  # 3 runs: constants
    np.testing.assert_allclose(models.for_setting('1M').ratio_coef, RATIO, atol=1e-9)
    assert models.for_setting('500k') is models.models[POOLED]
    assert models.models[POOLED].ratio_sd > 0.01  # the 'none' runs disagree with the plane
    back = AnchorSet.from_dict(yaml.safe_load(yaml.safe_dump(models.to_dict())))
    assert back.for_setting('1M').ratio_coef == models.for_setting('1M').ratio_coef
    with pytest.raises(AnchorError, match='not an anchor model'):
        AnchorSet.from_dict(models.models[POOLED].to_dict())


def test_show_prints_the_prediction_and_rejects_a_bad_file(tmp_path, capsys):
    path = tmp_path / 'anchor.yaml'
    path.write_text(yaml.safe_dump(fit_anchor_set(_samples()).to_dict()))
    assert cli_main(['anchor', 'show', str(path), '--stance-s', '0.06', '--flight-s', '0.1']) == 0
    out = capsys.readouterr().out
    assert 'speed ratio 1.090' in out and 'gap' in out
    bad = tmp_path / 'bad.yaml'
    bad.write_text('format: nope\n')
    assert cli_main(['anchor', 'show', str(bad)]) == 2
    assert 'bad.yaml' in capsys.readouterr().err


@pytest.mark.slow
def test_identify_runs_the_robot_and_writes_a_loadable_model(tmp_path, capsys):
    out = tmp_path / 'anchor.yaml'
    args = ['anchor', 'identify', '--out', str(out), '--dampers', '1M', '--taus', '0.5,0.7,0.9',
            '--betas-deg', '84,86,88', '--duration', '3.5', '--window', '0.8']
    assert cli_main(args) == 0
    models = AnchorSet.from_dict(yaml.safe_load(out.read_text()))
    model = models.for_setting('1M')
    assert model is not models.models[POOLED]  # five 1M runs: its own model
    assert all(s.setting == '1M' for s in model.samples)
    usable = [s for s in model.samples if s.usable]
    assert len(usable) >= 5
    # Real runs: the robot moves forward at a speed of the plan's order, and lands and lifts off.
    for s in usable:
        assert 0.3 < s.speed_ratio < 2.0 and 0.0 < s.anchor_flight_fraction < 1.0
    assert model.stance_range_s[0] == pytest.approx(min(s.stance_s for s in usable))
    assert cli_main(['anchor', 'identify', '--out', str(out), '--dampers', '2M']) == 2
    assert '2M' in capsys.readouterr().err


@pytest.mark.slow
def test_identify_on_the_planners_candidates_as_the_experiment_measures(tmp_path, capsys,
                                                                        small_1m_atlas_file):
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.planner import damper_branches, search_at_speed
    from tdrslip_ros.cli.plan import load_limits, load_robot

    out = tmp_path / 'anchor.yaml'
    experiment = str(Path(__file__).resolve().parents[2] / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml')

    def args(exp: str) -> list[str]:
        return ['anchor', 'identify', '--out', str(out), '--dampers', '1M', '--atlas',
                str(small_1m_atlas_file), '--speeds', '2.0', '--experiment', exp, '--seeds', '5,6',
                '--max-plans', '2', '--duration', '4.5']

    assert cli_main(args(experiment)) == 0
    samples = AnchorSet.from_dict(yaml.safe_load(out.read_text())).models[POOLED].samples
    assert len(samples) == 4 and {s.label.rsplit(' ', 1)[1] for s in samples} == {'5', '6'}
    # Every run is one of the planner's candidates at the request: its template speed is 2 m/s,
    # its landing angle and torque recorded, and the plan the planner would publish for it.
    limits = load_limits(None, 1.0)
    search = search_at_speed(damper_branches(load_robot(None), '1M', atlas=Atlas.load(small_1m_atlas_file)),
                             2.0, limits=limits)
    feasible = [fp for fp, r in search.solutions if r is not None and r.feasible]
    for s in samples:
        assert any(abs(s.beta_deg - math.degrees(fp.beta)) < 1e-6 and abs(s.tau - fp.params.tau) < 1e-9
                   for fp in feasible)
    for s in samples:
        assert s.template_speed == pytest.approx(2.0, rel=1e-6) and 84.5 < s.beta_deg < 90.0
        assert 0.5 < s.tau < 0.9  # the small atlas' torques 0.6 and 0.8, continued to the speed
        assert s.usable and 0.6 < s.speed_ratio < 1.6 and 0.0 < s.anchor_flight_fraction < 1.0
    # Two seeds of one plan: the experiment's disturbances make them differ.
    by_plan: dict[str, list[float]] = {}
    for s in samples:
        by_plan.setdefault(s.label.rsplit(' seed', 1)[0], []).append(s.anchor_speed)
    assert len(by_plan) == 2 and all(v[0] != v[1] for v in by_plan.values())
    assert f'across x = 1.7-3.31 m as {experiment}' in out.read_text()
    bad = tmp_path / 'none.yaml'
    bad.write_text('hexapod_sim:\n  ros__parameters:\n    seed: 1\n')
    assert cli_main(args(str(bad))) == 2
    err = capsys.readouterr().err
    assert 'none.yaml' in err and 'plate_x' in err


@pytest.mark.slow
def test_plan_cli_plans_the_template_speed_the_anchor_needs(tmp_path, small_1m_atlas_file):
    import json
    import subprocess
    import sys
    from pathlib import Path

    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.planner import plan_running

    atlas_file = small_1m_atlas_file
    probe = plan_running(RobotParams(), 100.0, '1M', atlas=Atlas.load(atlas_file))
    lo, hi = max(probe.feasible_intervals_mps, key=lambda iv: iv[1] - iv[0])
    template = 0.5 * (lo + hi)
    rho = 0.9  # four identical 1M runs: sd 0, so the ratio is significant and applied
    runs = [AnchorSample(f'r{i}', 0.06, 0.07 + 0.01 * i, 2.0, 2.0 * rho, 0.5, setting='1M') for i in range(4)]
    path = tmp_path / 'anchor.yaml'
    path.write_text(yaml.safe_dump(fit_anchor_set(runs).to_dict()))
    r = subprocess.run([str(Path(sys.prefix) / 'bin' / 'tdrslip'), 'plan', '--speed', repr(rho * template),
                        '--damper', '1M', '--atlas', str(atlas_file), '--anchor', str(path), '--json'],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d['anchor_template_speed_mps'] == pytest.approx(template, rel=1e-3)
    assert d['average_speed_mps'] == pytest.approx(d['anchor_template_speed_mps'], rel=1e-6)


def test_plan_for_anchor_gives_a_planner_plans_landing_angle_and_torque_to_the_model():
    from types import SimpleNamespace

    rng = np.random.default_rng(1)
    runs = []
    for i in range(10):
        ts, tf, v, beta, tau = rng.uniform((0.04, 0.06, 1.4, 80.0, 0.0), (0.08, 0.2, 2.2, 90.0, 0.8))
        rho = 0.8 + 0.01 * beta - 0.5 * tau
        runs.append(AnchorSample(f'p{i}', ts, tf, v, v * rho, 0.6, beta_deg=beta, tau=tau))
    model = fit_anchor_model(runs, designs=(('T_s', 'T_f', 'v', 'beta', 'tau'),))
    fp = SimpleNamespace(beta=math.radians(85.0), params=SimpleNamespace(tau=0.2))
    plan = SimpleNamespace(ok=True, stance_s=0.06, flight_s=0.12, fixed_point=fp)
    _, v_t = plan_for_anchor(lambda v: plan, 2.0, model)
    rho = 0.8 + 0.85 - 0.1  # the runs' law at beta 85 deg, tau~ 0.2
    assert v_t == pytest.approx(2.0 / rho, rel=2e-3)
    with pytest.raises(AnchorError, match='beta, tau'):
        plan_for_anchor(lambda v: SimpleNamespace(ok=True, stance_s=0.06, flight_s=0.12), 2.0, model)
