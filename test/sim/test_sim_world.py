"""The pybullet world without ROS: model files, standing on the plates, free leg, plate readings."""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from scipy.optimize import curve_fit

from hexapod_sim_node.robot_model import (
    ConfigError,
    load_robot_config,
    read_params_section,
    rim_inertia_about_joint,
    rim_mesh_obj,
    robot_config_from_params,
)
from hexapod_sim_node.tools.open_loop import tripod_trajectory
from hexapod_sim_node.trajectory import HipCommander
from hexapod_sim_node.world import World, load_sim_config
from tdrslip_ros.graph import HIP_JOINTS
from tdrslip_ros.io.share import config_dir

G = 9.81


@pytest.fixture(scope='module')
def robot():
    return load_robot_config()


@pytest.fixture(scope='module')
def sim():
    return load_sim_config()


def test_config_and_urdf_carry_the_table_i_leg(robot, tmp_path):
    assert robot.l0 == pytest.approx(0.146, abs=5e-4)
    assert robot.c_t == pytest.approx(0.1674)
    world = World(robot, load_sim_config(), with_robot=False)
    try:
        root = ET.fromstring(world.urdf)
    finally:
        world.close()
    masses = [float(m.get('value')) for m in root.iter('mass')]
    assert sum(masses) == pytest.approx(robot.mass, rel=1e-9)
    assert {j.get('name') for j in root.iter('joint')} >= set(HIP_JOINTS)
    # Thin half ring: inertia about a point of its circle is 2 m r^2.
    assert rim_inertia_about_joint(robot) == pytest.approx(2 * robot.rim_mass * robot.leg_r**2, rel=1e-3)
    obj = rim_mesh_obj(robot)
    n_vertices = sum(line.startswith('v ') for line in obj.splitlines())
    faces = [int(i) for line in obj.splitlines() if line.startswith('f ') for i in line.split()[1:]]
    assert min(faces) == 1 and max(faces) == n_vertices


def test_bad_config_names_the_parameter(tmp_path):
    params = read_params_section(config_dir() / 'robot.yaml', 'robot')
    with pytest.raises(ConfigError, match=r'robot\.damper'):
        robot_config_from_params({**params, 'damper': '2M'})
    with pytest.raises(ConfigError, match=r'robot\.leg_r'):
        robot_config_from_params({**params, 'leg_r': -1.0})
    bad = tmp_path / 'bad.yaml'
    bad.write_text('/**:\n  ros__parameters:\n    other: 1\n')
    with pytest.raises(ConfigError, match=r'bad\.yaml'):
        load_robot_config(bad)


def test_standing_on_the_plates_they_carry_the_weight(robot, sim):
    # Body at x = 2.3: rear feet on plate 1 (x 1.7-2.3), middle and front feet on plate 2.
    cfg = dataclasses.replace(sim, initial_x=2.3)
    with World(robot, cfg) as world:
        for _ in range(1000):
            world.step()
        fz = []
        for _ in range(200):
            world.step()
            fz.append(world.plate_wrenches()[:, 2])
        fz_mean = np.mean(fz, axis=0)
        assert world.fault() is None
        ground_contacts = [c for c in world._contacts if world.ground in (c[1], c[2])]
    assert ground_contacts == []
    assert fz_mean.min() > 0.2 * robot.mass * G  # both plates loaded
    assert fz_mean.sum() == pytest.approx(robot.mass * G, rel=0.01)


@pytest.mark.parametrize('damper', ['none', '500k', '1M'])
def test_free_leg_rings_at_its_natural_frequency_and_decay(robot, sim, damper):
    cfg = robot.with_damper(damper)
    with World(cfg, dataclasses.replace(sim, gravity=0.0), fixed_base=True, base_height=0.5) as world:
        world.lock_hips()
        world.set_knee('L1', 0.3)
        t, q = [], []
        for _ in range(400):
            world.step()
            t.append(world.time)
            q.append(world.knee_position[0])
    inertia = 2 * cfg.rim_mass * cfg.leg_r**2  # thin half ring about a point of its circle
    sigma = cfg.c_t / (2 * inertia)
    omega_d = math.sqrt(cfg.k_t / inertia - sigma**2)

    def ring(t, a, s, w, ph):
        return a * np.exp(-s * t) * np.cos(w * t + ph)

    p0 = [0.3, sigma + 1.0, omega_d * 1.1, 0.0]
    (_, s_fit, w_fit, _), _ = curve_fit(ring, np.array(t), np.array(q), p0=p0)
    assert w_fit == pytest.approx(omega_d, rel=0.05)
    # Decay rate within 5 % of the natural frequency (sigma = 0 without oil).
    assert abs(s_fit - sigma) < 0.05 * max(sigma, 0.05 * omega_d)


def test_plate_reads_zero_empty_and_a_box_resting_on_it(robot, sim):
    with World(robot, sim, with_robot=False) as world:
        world.step()
        assert np.all(world.plate_wrenches() == 0.0)
        plate = world.plates[0]
        px, py = plate.origin[0] + 0.12, plate.origin[1] - 0.07
        box = world.add_box((0.1, 0.08, 0.06), 2.0, (px, py, 0.0305))
        for _ in range(300):
            world.step()
        w = world.plate_wrenches()
        f, m = w[0, :3], w[0, 3:]
        assert np.all(w[1] == 0.0)
        assert f[2] == pytest.approx(2.0 * G, rel=0.005)
        assert abs(f[0]) < 1e-3 and abs(f[1]) < 1e-3
        # Centre of pressure from the moment about the plate origin (on its surface).
        cop = np.array([-m[1] / f[2], m[0] / f[2]])
        assert cop == pytest.approx([0.12, -0.07], abs=2e-3)
        # Pushed sideways below the friction limit the box stays; the plate holds it back.
        import pybullet as pb

        fxs = []
        for _ in range(100):
            pos = pb.getBasePositionAndOrientation(box, physicsClientId=world.client)[0]
            pb.applyExternalForce(box, -1, [4.0, 0.0, 0.0], pos, pb.WORLD_FRAME, physicsClientId=world.client)
            world.step()
            fxs.append(world.plate_wrenches()[0, 0])
        assert np.mean(fxs[50:]) == pytest.approx(-4.0, rel=0.02)


def test_same_seed_same_run_different_seed_differs(robot, sim):
    noisy = dataclasses.replace(sim, initial_position_noise=0.01, initial_angle_noise_deg=1.0,
                                ground_height_noise=0.001, ground_friction_noise=0.1, plate_force_noise=0.5,
                                initial_x=2.3)

    def run(seed):
        with World(robot, dataclasses.replace(noisy, seed=seed)) as world:
            out = []
            for _ in range(300):
                world.step()
                out.append(np.concatenate([world.base_position, world.plate_wrenches().ravel()]))
            return np.array(out)

    a, b, c = run(1), run(1), run(2)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_tripods_rotating_forward_move_the_body_forward(robot, sim):
    t = np.arange(0.0, 4.01, 0.01)
    q, q0 = tripod_trajectory(t)
    commander = HipCommander(q0, timeout_s=0.5, hold_torque_limit=1.5)
    commander.trajectory.insert(t, q)
    with World(robot, dataclasses.replace(sim, initial_hip_positions=tuple(q0))) as world:
        x0 = world.base_position[0]
        for _ in range(3000):
            sp = commander.setpoint(world.time, world.hip_position)
            world.set_hip_targets(sp.position, sp.velocity, sp.effort, sp.torque_limit)
            world.step()
            assert world.fault() is None
        assert world.base_position[0] - x0 > 0.4
        assert abs(world.base_position[1]) < 0.2


def test_hip_motor_saturates_at_its_speed_limit(robot, sim):
    with World(robot, dataclasses.replace(sim, gravity=0.0), fixed_base=True, base_height=0.5) as world:
        target_speed = 3 * robot.hip_speed_limit
        for _ in range(1500):
            q = target_speed * world.time
            world.set_hip_targets(np.full(6, q), np.full(6, target_speed), np.zeros(6))
            world.step()
            assert np.all(np.abs(world.hip_effort) <= robot.hip_torque_limit + 1e-9)
        speed = world.hip_velocity
    assert np.all(speed < robot.hip_speed_limit)
    assert np.all(speed > 0.8 * robot.hip_speed_limit)


def test_faults_name_their_reason(robot, sim):
    import pybullet as pb

    with World(robot, sim) as world:
        world.step()
        assert world.fault() is None
        c = world.client
        pos = world.base_position
        pb.resetBasePositionAndOrientation(world.robot, pos, pb.getQuaternionFromEuler([1.2, 0.0, 0.0]),
                                           physicsClientId=c)
        world.step()
        assert world.fault().startswith('fell over: roll')
        pb.resetBasePositionAndOrientation(world.robot, [pos[0], 0.0, 0.02], [0, 0, 0, 1], physicsClientId=c)
        world.step()
        assert world.fault() == 'fell over: the body touched the ground'
        pb.resetBasePositionAndOrientation(world.robot, [sim.runway_start_x - 0.5, 0.0, 0.3], [0, 0, 0, 1],
                                           physicsClientId=c)
        world.step()
        assert world.fault().startswith('left the runway')
