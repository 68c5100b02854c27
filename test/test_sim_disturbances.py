"""The simulator's set disturbances (issue 15): step down, low-friction patch, push; real pybullet."""

from __future__ import annotations

import dataclasses

import numpy as np
import pybullet as pb
import pytest

from hexapod_sim_node.robot_model import ConfigError, load_robot_config
from hexapod_sim_node.world import World, load_sim_config

G = 9.81


@pytest.fixture(scope='module')
def robot():
    return load_robot_config()


@pytest.fixture(scope='module')
def sim():
    return load_sim_config()


def _settle(world: World, box: int, steps: int = 300) -> tuple[float, ...]:
    for _ in range(steps):
        world.step()
    return pb.getBasePositionAndOrientation(box, physicsClientId=world.client)[0]


def test_defaults_have_no_disturbance(sim):
    assert sim.disturbances() == {}


def test_step_down_lowers_runway_and_plates_beyond_it(robot, sim):
    cfg = dataclasses.replace(sim, step_down_x=1.0, step_down_depth=0.02)
    assert 'disturbance_step_down' in cfg.disturbances()
    with World(robot, cfg, with_robot=False) as world:
        before = world.add_box((0.1, 0.1, 0.06), 1.0, (0.5, 0.0, 0.0305))
        after = world.add_box((0.1, 0.1, 0.06), 1.0, (1.5, 0.0, 0.0305))
        on_plate = world.add_box((0.1, 0.1, 0.06), 1.0, (cfg.plate_x[0], 0.0, 0.0305))
        z0 = _settle(world, before)[2]
        z1 = pb.getBasePositionAndOrientation(after, physicsClientId=world.client)[0][2]
        z2 = pb.getBasePositionAndOrientation(on_plate, physicsClientId=world.client)[0][2]
        assert z0 == pytest.approx(0.03, abs=2e-3)
        assert z0 - z1 == pytest.approx(0.02, abs=1e-3)
        assert z0 - z2 == pytest.approx(0.02, abs=1e-3)
        # The plate still carries the box, and its origin (top surface) moved down with it.
        assert world.plates[0].origin[2] == pytest.approx(-0.02)
        assert world.plate_wrenches()[0, 2] == pytest.approx(G, rel=0.01)


def test_friction_patch_lets_a_pushed_box_slide(robot, sim):
    """A box pushed at 0.7 of its weight holds on the ground (mu = 1) and slides on the patch (mu 0.5)."""
    cfg = dataclasses.replace(sim, friction_patch_x=1.0, friction_patch_length=0.5, friction_patch_factor=0.5)
    assert 'disturbance_friction_patch' in cfg.disturbances()
    with World(robot, cfg, with_robot=False) as world:
        grip = world.add_box((0.1, 0.1, 0.06), 1.0, (0.5, 0.0, 0.0305), friction=1.0)
        slip = world.add_box((0.1, 0.1, 0.06), 1.0, (1.25, 0.0, 0.0305), friction=1.0)
        start = [_settle(world, grip, 50),
                 pb.getBasePositionAndOrientation(slip, physicsClientId=world.client)[0]]
        for _ in range(200):
            for box in (grip, slip):
                pos = pb.getBasePositionAndOrientation(box, physicsClientId=world.client)[0]
                pb.applyExternalForce(box, -1, [0.7 * G, 0.0, 0.0], pos, pb.WORLD_FRAME,
                                      physicsClientId=world.client)
            world.step()
        moved = [pb.getBasePositionAndOrientation(b, physicsClientId=world.client)[0][0] - s[0]
                 for b, s in zip((grip, slip), start, strict=True)]
        assert abs(moved[0]) < 1e-3
        # (0.7 - 0.5) g over 0.2 s: 0.5 a t^2 = 0.039 m
        assert moved[1] == pytest.approx(0.5 * 0.2 * G * 0.2**2, rel=0.15)


def test_push_changes_the_robots_momentum_by_the_impulse(robot, sim):
    cfg = dataclasses.replace(sim, push_time_s=0.05, push_impulse_ns=-1.45, push_duration_s=0.02,
                              require_commands=False)
    assert 'disturbance_push' in cfg.disturbances()
    with World(robot, cfg, fixed_base=False, base_height=1.0) as world:  # in the air, no gravity: push only
        pb.setGravity(0.0, 0.0, 0.0, physicsClientId=world.client)
        world.lock_hips()
        for _ in range(40):
            world.step()
        _, v0 = world.center_of_mass()
        for _ in range(40):
            world.step()
        _, v1 = world.center_of_mass()
        assert world.push_steps == 20
        assert robot.mass * (v1[0] - v0[0]) == pytest.approx(-1.45, rel=0.01)
        assert abs(v1[1] - v0[1]) < 1e-3


def test_push_without_duration_is_refused(sim):
    with pytest.raises(ConfigError, match='push_duration_s'):
        dataclasses.replace(sim, push_impulse_ns=1.0, push_duration_s=0.0)


def test_disturbed_runs_are_deterministic(robot, sim):
    cfg = dataclasses.replace(sim, step_down_x=0.1, step_down_depth=0.01, friction_patch_x=-0.2,
                              friction_patch_length=0.3, friction_patch_factor=0.5, push_time_s=0.1,
                              push_impulse_ns=0.5)

    def run():
        with World(robot, cfg) as world:
            out = []
            for _ in range(200):
                world.step()
                out.append(np.array(world.base_position))
            return np.array(out)

    assert np.array_equal(run(), run())
