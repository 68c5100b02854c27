"""Model and robot parameters: validation, the paper's dimensionless groups, round trips."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tdrslip_core.model.params import G_EARTH, ModelParams, RobotParams
from tdrslip_core.model.stride import simulate_stride

MODEL_FIELDS = ('l', 'r', 'phi0', 'k', 'c', 'tau')
ROBOT_FIELDS = ('mass', 'l0', 'r', 'phi0', 'k_t', 'c_t', 'tau', 'legs_in_stance', 'g')


def _close(a: float, b: float, rel: float = 1e-12) -> bool:
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------

BAD_MODEL = [
    ('l', math.nan), ('l', math.inf), ('l', -0.5), ('l', 0.0),
    ('r', math.nan), ('r', -math.inf), ('r', -0.1), ('r', 0.0),
    ('phi0', 0.0), ('phi0', math.pi), ('phi0', -0.3), ('phi0', 4.0), ('phi0', math.nan),
    ('k', 0.0), ('k', -1.0), ('k', math.inf), ('k', math.nan),
    ('c', -1e-9), ('c', math.nan), ('c', math.inf),
    ('tau', -0.1), ('tau', math.nan), ('tau', -math.inf),
]


@pytest.mark.parametrize(('name', 'value'), BAD_MODEL)
def test_model_params_reject_bad_values_naming_the_parameter(name: str, value: float) -> None:
    with pytest.raises(ValueError, match=rf'^{name} = ') as info:
        ModelParams(**{name: value})
    # One line that names the allowed range.
    assert '\n' not in str(info.value)
    assert 'allowed range' in str(info.value)


def test_model_params_reject_non_numbers() -> None:
    with pytest.raises(ValueError, match=r'^k must be a number'):
        ModelParams(k='stiff')  # type: ignore[arg-type]


def test_model_params_accept_boundaries_and_r_slip() -> None:
    p = ModelParams(k=5.0, c=0.0, tau=0.0)
    assert p.is_conservative
    assert p.q_theta == 0.0
    q = ModelParams(c=0.5, tau=0.4)
    assert not q.is_conservative
    # Positive work on forward running (theta decreasing) means Q_theta = -tau, eq. (6).
    assert q.q_theta == -0.4
    # The default geometry is the Table-I reading: l0 = l + r (1 - cos phi0) = 1.
    assert abs(ModelParams().l0 - 1.0) < 1e-15
    assert p.replace(c=0.2).c == 0.2 and p.replace(c=0.2).k == p.k


BAD_ROBOT = [
    ('mass', 0.0), ('mass', -2.9), ('mass', math.nan), ('l0', 0.0), ('l0', math.inf),
    ('r', -0.07), ('r', 0.0), ('phi0', 0.0), ('phi0', 3.2), ('k_t', 0.0), ('k_t', math.nan),
    ('c_t', -0.1), ('c_t', math.inf), ('tau', -1.0), ('tau', math.nan), ('g', 0.0), ('g', -9.8),
]


@pytest.mark.parametrize(('name', 'value'), BAD_ROBOT)
def test_robot_params_reject_bad_values_naming_the_parameter(name: str, value: float) -> None:
    with pytest.raises(ValueError, match=rf'^{name} = '):
        RobotParams(**{name: value})


@pytest.mark.parametrize('legs', [0, -3, True, 2.5])
def test_robot_params_reject_bad_leg_count(legs: object) -> None:
    with pytest.raises(ValueError, match=r'^legs_in_stance = '):
        RobotParams(legs_in_stance=legs)  # type: ignore[arg-type]


@pytest.mark.parametrize(('r', 'phi0_deg', 'l0'), [
    (0.147, 90.0, 0.146),      # r (1 - cos 90 deg) = r > l0
    (0.300, 60.0, 0.146),      # 0.15 > 0.146
    (0.080, 150.0, 0.146),     # 0.149 > 0.146
])
def test_robot_params_reject_impossible_geometry(r: float, phi0_deg: float, l0: float) -> None:
    assert r * (1.0 - math.cos(math.radians(phi0_deg))) >= l0 - 1e-15
    with pytest.raises(ValueError, match=r'^r = .*geometrically impossible.*l0') as info:
        RobotParams(r=r, phi0=math.radians(phi0_deg), l0=l0)
    assert '\n' not in str(info.value)


def test_robot_params_just_possible_geometry_is_accepted() -> None:
    # r (1 - cos 90 deg) = r: l0 slightly above r leaves a short upper segment.
    robot = RobotParams(r=0.14, phi0=math.radians(90.0), l0=0.146)
    assert robot.l == pytest.approx(0.006, abs=1e-15)


def test_from_geometry_rejects_leg_without_upper_segment() -> None:
    with pytest.raises(ValueError, match=r'^r_over_l0 = .*no upper segment'):
        ModelParams.from_geometry(r_over_l0=0.8, phi0=math.radians(120.0), k=5, c=1, tau=0.3)
    p = ModelParams.from_geometry(r_over_l0=0.3, phi0=math.radians(75.0), k=5, c=1, tau=0.3)
    assert abs(p.l0 - 1.0) < 1e-15


# ---------------------------------------------------------------------------------------------
# The paper's groups and the conversions
# ---------------------------------------------------------------------------------------------

def test_table_one_robot_gives_the_notes_groups() -> None:
    """Table I leg (l0 = 146 mm, r = 70 mm, phi0 = 60 deg) on a 2.9 kg robot, tripod of k_t = 7."""
    robot = RobotParams(mass=2.9, l0=0.146, r=0.070, phi0=math.radians(60.0), k_t=7.0,
                        c_t=0.1674, tau=0.5)
    model = robot.to_model()
    m, g, l0 = 2.9, G_EARTH, 0.146
    # Independent arithmetic of Section II's groups, three legs' worth.
    assert _close(model.k, 3 * 7.0 / (m * g * l0))
    assert _close(model.c, 3 * 0.1674 / (m * l0 * math.sqrt(g * l0)))
    assert _close(model.tau, 3 * 0.5 / (m * g * l0))
    assert _close(model.l, 1.0 - (0.070 / 0.146) * 0.5)
    assert _close(model.l, 111.0 / 146.0)
    assert _close(model.r, 70.0 / 146.0)
    assert abs(model.l0 - 1.0) < 1e-14
    # The note's scale: k~ ~ 5 and c~ ~ 1 for the 1M oil.
    assert model.k == pytest.approx(5.06, abs=0.01)
    assert model.c == pytest.approx(0.99, abs=0.01)
    # Scales: the paper's speeds 1.5 and 2 m/s are v~ = 1.25 and 1.67.
    assert 1.5 / robot.speed_scale == pytest.approx(1.2534, abs=1e-3)
    assert 2.0 / robot.speed_scale == pytest.approx(1.6712, abs=1e-3)
    assert robot.time_scale * robot.speed_scale == pytest.approx(l0, rel=1e-14)
    assert robot.force_scale == pytest.approx(m * g, rel=1e-15)


def test_legs_in_stance_scales_the_model_linearly() -> None:
    one = RobotParams(legs_in_stance=1, c_t=0.1, tau=0.2).to_model()
    three = RobotParams(legs_in_stance=3, c_t=0.1, tau=0.2).to_model()
    for name in ('k', 'c', 'tau'):
        assert _close(getattr(three, name), 3 * getattr(one, name))
    for name in ('l', 'r', 'phi0'):
        assert getattr(three, name) == getattr(one, name)


def test_robot_to_model_to_robot_round_trip() -> None:
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(200):
        l0 = rng.uniform(0.05, 0.5)
        phi0 = rng.uniform(0.1, 3.0)
        r_max = 0.95 * l0 / (1.0 - math.cos(phi0))
        robot = RobotParams(mass=rng.uniform(0.2, 50), l0=l0, r=rng.uniform(0.01, 1.0) * min(r_max, 2 * l0),
                            phi0=phi0, k_t=rng.uniform(0.1, 100), c_t=rng.uniform(0, 5),
                            tau=rng.uniform(0, 10), legs_in_stance=int(rng.integers(1, 7)),
                            g=rng.uniform(1.0, 25.0))
        back = RobotParams.from_model(robot.to_model(), mass=robot.mass, l0=robot.l0,
                                      legs_in_stance=robot.legs_in_stance, g=robot.g)
        for name in ROBOT_FIELDS:
            a, b = float(getattr(robot, name)), float(getattr(back, name))
            err = abs(a - b) / max(abs(a), 1e-300) if a else abs(b)
            worst = max(worst, err)
            assert err <= 1e-12, (name, a, b)
    assert worst <= 1e-12


def test_model_to_robot_to_model_round_trip() -> None:
    rng = np.random.default_rng(8)
    for _ in range(200):
        model = ModelParams.from_geometry(r_over_l0=rng.uniform(0.05, 0.6),
                                          phi0=rng.uniform(0.2, 2.0), k=rng.uniform(0.5, 60),
                                          c=rng.uniform(0, 3), tau=rng.uniform(0, 2))
        robot = RobotParams.from_model(model, mass=rng.uniform(0.5, 20), l0=rng.uniform(0.05, 0.4),
                                       legs_in_stance=3)
        back = robot.to_model()
        for name in MODEL_FIELDS:
            a, b = getattr(model, name), getattr(back, name)
            assert abs(a - b) <= 1e-12 * max(abs(a), 1.0), (name, a, b)


def test_model_with_other_length_unit_is_the_same_physics() -> None:
    """A model whose l0 is not 1 (its own length unit) maps to the normalised model with the
    groups rescaled; one stride in both agrees once speeds are rescaled by sqrt(l0)."""
    model = ModelParams(l=1.3, r=0.5, phi0=math.radians(70.0), k=7.0, c=0.8, tau=0.4)
    s = model.l0
    assert abs(s - 1.0) > 0.2
    robot = RobotParams.from_model(model, mass=3.0, l0=0.2)
    norm = robot.to_model()
    assert _close(norm.l, model.l / s) and _close(norm.r, model.r / s)
    assert _close(norm.k, model.k / s) and _close(norm.tau, model.tau / s)
    assert _close(norm.c, model.c / s ** 1.5)
    beta, v, alpha = math.radians(90.0), 2.5, math.radians(12.0)
    a = simulate_stride(model, beta, v, alpha, samples=0)
    b = simulate_stride(norm, beta, v / math.sqrt(s), alpha, samples=0)
    assert a.ok and b.ok
    assert abs(a.next_v / math.sqrt(s) - b.next_v) < 1e-9
    assert abs(a.next_alpha - b.next_alpha) < 1e-9
    assert abs(a.stance_time / math.sqrt(s) - b.stance_time) < 1e-9


def test_params_are_frozen() -> None:
    p = ModelParams()
    with pytest.raises(AttributeError):
        p.k = 3.0  # type: ignore[misc]
