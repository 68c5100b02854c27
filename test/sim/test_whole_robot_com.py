"""Whole-robot centre of mass: forward kinematics from the URDF (what the analysis computes from
/odom and /joint_states) against pybullet's own link states (an independent computation)."""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest

from hexapod_sim_node.robot_model import load_robot_config
from hexapod_sim_node.tools.open_loop import tripod_trajectory
from hexapod_sim_node.world import World, load_sim_config
from tdrslip_core.experiments.strides import whole_robot_com, whole_robot_com_offset
from tdrslip_ros.graph import BASE_FRAME, HIP_JOINTS, LEG_NAMES
from tdrslip_ros.io.bag_reader import parse_urdf


@pytest.fixture(scope='module')
def robot():
    return load_robot_config()


def _pybullet_com(world: World) -> tuple[np.ndarray, np.ndarray]:
    """Link CoMs from pybullet's own kinematics (not via World.center_of_mass), weighted by the
    URDF's link masses (a fixed base reports mass 0 to getDynamicsInfo)."""
    c, body = world.client, world.robot
    links = range(pb.getNumJoints(body, physicsClientId=c))
    urdf = {link.get('name'): float(link.find('inertial/mass').get('value'))
            for link in ET.fromstring(world.urdf).iter('link')}
    names = [BASE_FRAME, *(pb.getJointInfo(body, j, physicsClientId=c)[12].decode() for j in links)]
    masses = np.array([urdf[n] for n in names])
    states = pb.getLinkStates(body, list(links), computeLinkVelocity=1, computeForwardKinematics=1,
                             physicsClientId=c)
    base_p, _ = pb.getBasePositionAndOrientation(body, physicsClientId=c)
    base_v, _ = pb.getBaseVelocity(body, physicsClientId=c)
    pos = np.array([base_p, *(s[0] for s in states)])
    vel = np.array([base_v, *(s[6] for s in states)])
    return masses @ pos / masses.sum(), masses @ vel / masses.sum()


def _fk_inputs(world: World) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rotation (1, 3, 3), hip and knee angles (1, 6) in the URDF's leg order."""
    masses = parse_urdf(world.urdf).masses
    assert masses is not None
    order = [LEG_NAMES.index(leg) for leg in parse_urdf(world.urdf).hip_xyz]
    return (world.rotation_matrix()[None], world.hip_position[order][None], world.knee_position[order][None])


def test_standing_robot_com_is_the_urdf_mass_weighted_link_positions(robot):
    sim = load_sim_config()
    with World(robot, sim) as world:
        for _ in range(800):
            world.step()
        assert world.fault() is None
        expected, _ = _pybullet_com(world)
        masses = parse_urdf(world.urdf).masses
        assert masses is not None
        assert masses.total_mass == pytest.approx(robot.mass, rel=1e-9)
        rot, q, psi = _fk_inputs(world)
        com = np.asarray(world.base_position) + whole_robot_com_offset(rot, q, psi, masses)[0]
        sim_com, _ = world.center_of_mass()
    np.testing.assert_allclose(com, expected, atol=1e-6)
    np.testing.assert_allclose(sim_com, expected, atol=1e-9)
    # Standing, the legs hang below the hips: the robot's CoM is well below the body's.
    assert expected[2] < world.base_position[2] - 0.02


def test_posed_and_tilted_robot_com_and_its_velocity(robot):
    # A fixed, tilted body with every leg at its own hip and knee angle, then the legs swinging:
    # every term of the kinematics (rotation, q, psi, the middle hips' offset) has to be right.
    sim = dataclasses.replace(load_sim_config(), initial_yaw_deg=35.0, initial_angle_noise_deg=12.0, seed=3)
    q_pose = np.array([0.4, -1.1, 2.0, -0.3, 0.9, 2.8])
    with World(robot, sim, fixed_base=True, base_height=0.6) as world:
        for i, leg in enumerate(LEG_NAMES):
            pb.resetJointState(world.robot, world.hip_ids[i], q_pose[i], 0.0, physicsClientId=world.client)
            world.set_knee(leg, -0.2 + 0.07 * i)
        expected, _ = _pybullet_com(world)
        masses = parse_urdf(world.urdf).masses
        assert masses is not None
        rot, q, psi = _fk_inputs(world)
        com = np.asarray(world.base_position) + whole_robot_com_offset(rot, q, psi, masses)[0]
        np.testing.assert_allclose(com, expected, atol=1e-6)
        assert np.linalg.norm(expected - np.asarray(world.base_position)) > 0.005
        # Swinging legs: CoM velocity from the joint trajectory (finite differences) vs pybullet's.
        h = sim.physics_step_s
        t = (np.arange(400) + 1) * h
        q_ref, _ = tripod_trajectory(t, period=0.3, ramp=0.1, start=0.0)
        ts, rots, qs, psis, ref_v = [], [], [], [], []
        for i in range(t.size):
            world.set_hip_targets(q_ref[i] + q_pose, np.zeros(6), np.zeros(6))
            world.step()
            r, qq, pp = _fk_inputs(world)
            ts.append(world.time)
            rots.append(r[0])
            qs.append(qq[0])
            psis.append(pp[0])
            ref_v.append(_pybullet_com(world)[1])
    n = len(ts)
    pos = np.tile(np.asarray(world.base_position), (n, 1))
    _, vel = whole_robot_com(np.array(ts), pos, np.zeros((n, 3)), np.array(rots), np.array(qs),
                             np.array(psis), masses)
    ref = np.array(ref_v)
    assert np.max(np.abs(ref)) > 0.1  # the legs really swing the CoM
    np.testing.assert_allclose(vel[5:-5], ref[5:-5], atol=0.02 * np.max(np.abs(ref)))
    assert len(HIP_JOINTS) == q_pose.size


def test_ground_force_of_a_standing_robot_is_its_weight(robot):
    with World(robot, load_sim_config()) as world:
        for _ in range(800):
            world.step()
        forces = []
        for _ in range(200):
            world.step()
            forces.append(world.ground_force())
        f = np.mean(forces, axis=0)
    assert f[2] == pytest.approx(robot.mass * 9.81, rel=0.01)
    assert abs(f[0]) < 0.01 * robot.mass * 9.81
