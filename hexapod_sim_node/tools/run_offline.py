"""Run the simulated hexapod on a TDR-SLIP plan without ROS: World + TripodGait, stepped directly.

For fast iteration and tests: the gait's commands are evaluated on the physics time grid and
fed to the hip controllers every step (what the sim node does with /hip_trajectory, minus DDS),
and the body trajectory, plate forces, rim contacts and the fault that ended the run come back.
`initial_vx` gives the body a forward velocity at t = 0 (a rolling start, for diagnosis only).

What this module showed about running the planner's plans on the robot (the start-up walk,
the middle hips, the hip PD, the legs' momentum) is in docs/decisions.md, "Issue 14: figures
moved from comments".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from hexapod_sim_node.robot_model import RobotConfig, load_robot_config
from hexapod_sim_node.world import SimConfig, World, load_sim_config
from tdrslip_core.planning.gait import TripodGait


@dataclass(frozen=True)
class OfflineRun:
    """Samples every `record_every` physics steps: t (s); body x, z (m), vx (m/s, world),
    roll, pitch (rad); plate_fz (N, per plate); rim contact (6 bools, order of LEG_NAMES);
    hip q, q* (rad); fault: why the run ended early (None: the duration was reached)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    vx: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    yaw: np.ndarray
    plate_fz: np.ndarray
    rim_contact: np.ndarray
    hip_q: np.ndarray
    hip_q_ref: np.ndarray
    hip_torque: np.ndarray
    fault: str | None
    com: np.ndarray | None = None  # (n, 3) whole-robot CoM (world, m), with `whole_robot_com=True`
    com_velocity: np.ndarray | None = None  # (n, 3) its velocity (m/s)
    ground_fz: np.ndarray | None = None  # (n,) vertical contact force on the robot (N), with the CoM

    def window(self, t0: float, t1: float) -> np.ndarray:
        return (self.t >= t0) & (self.t <= t1)

    def average_speed(self, t0: float, t1: float) -> float:
        """Mean forward speed (m/s) between t0 and t1 from the body's displacement."""
        sel = np.flatnonzero(self.window(t0, t1))
        if sel.size < 2:
            return math.nan
        i, j = sel[0], sel[-1]
        return float((self.x[j] - self.x[i]) / (self.t[j] - self.t[i]))

    def flight_fraction(self, t0: float, t1: float) -> float:
        """Fraction of the samples in [t0, t1] with no rim touching anything."""
        sel = self.window(t0, t1)
        return float(np.mean(~np.any(self.rim_contact[sel], axis=1)))


def run_gait(gait: TripodGait, duration_s: float, *, robot: RobotConfig | None = None,
             sim: SimConfig | None = None, record_every: int = 1,
             initial_vx: float = 0.0, whole_robot_com: bool = False) -> OfflineRun:
    """Step a World (config/robot.yaml and config/sim.yaml unless given) for `duration_s` of sim
    time with the hips tracking `gait`; stops at the first fault (checked every 10 steps).
    `whole_robot_com` also records the whole robot's CoM (World.center_of_mass, ~10 % slower)."""
    robot = robot if robot is not None else load_robot_config()
    sim = sim if sim is not None else load_sim_config()
    n = round(duration_s / sim.physics_step_s)
    h = sim.physics_step_s
    t_grid = (np.arange(n) + 1) * h  # the command applied in step i is for the state after it
    cmd = gait.command(t_grid)
    names = ('t', 'x', 'y', 'z', 'vx', 'roll', 'pitch', 'yaw', 'fz', 'rim', 'q', 'qref', 'tau', 'com', 'vcom',
             'gfz')
    rec: dict[str, list[object]] = {k: [] for k in names}
    fault = None
    with World(robot, sim) as world:
        if initial_vx:
            pb.resetBaseVelocity(world.robot, [initial_vx, 0.0, 0.0], [0.0, 0.0, 0.0],
                                 physicsClientId=world.client)
        for i in range(n):
            world.set_hip_targets(cmd.q[i], cmd.qdot[i], cmd.effort[i])
            world.step()
            if i % record_every == 0:
                roll, pitch = world.roll_pitch()
                rec['t'].append(world.time)
                rec['x'].append(world.base_position[0])
                rec['y'].append(world.base_position[1])
                rec['z'].append(world.base_position[2])
                rec['vx'].append(world.base_linear_velocity[0])
                rec['roll'].append(roll)
                rec['pitch'].append(pitch)
                rec['yaw'].append(pb.getEulerFromQuaternion(world.base_orientation)[2])
                rec['fz'].append(world.plate_wrenches(noise=False)[:, 2])
                rec['rim'].append(world.rim_in_contact.copy())
                rec['q'].append(world.hip_position.copy())
                rec['qref'].append(cmd.q[i])
                rec['tau'].append(world.hip_effort.copy())
                if whole_robot_com:
                    com, vcom = world.center_of_mass()
                    rec['com'].append(com)
                    rec['vcom'].append(vcom)
                    rec['gfz'].append(world.ground_force()[2])
            if i % 10 == 9:
                fault = world.fault()
                if fault is not None:
                    fault = f'{fault} at t = {world.time:.3f} s'
                    break
    a = {k: np.array(v) for k, v in rec.items()}
    return OfflineRun(t=a['t'], x=a['x'], y=a['y'], z=a['z'], vx=a['vx'], roll=a['roll'], pitch=a['pitch'],
                      yaw=a['yaw'], plate_fz=a['fz'], rim_contact=a['rim'], hip_q=a['q'], hip_q_ref=a['qref'],
                      hip_torque=a['tau'], fault=fault, com=a['com'] if whole_robot_com else None,
                      com_velocity=a['vcom'] if whole_robot_com else None,
                      ground_fz=a['gfz'] if whole_robot_com else None)
