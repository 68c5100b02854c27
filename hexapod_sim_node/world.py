"""The pybullet world: runway, force plates, the hexapod, its spring-damper legs and hip motors.

No ROS here; `World` is driven step by step (by the node, the tests or the benchmark).

- Runway: a static triangle mesh of flat tiles at z = 0 (each tile optionally raised by seeded
  ground-height noise) with the force plates set flush into it (flat meshes at z = 0, their own
  bodies, so their contacts can be summed separately). Meshes, not boxes: a rim rolling from one
  box onto the next catches the next box's side face and trips.
- Passive joints: torque -k_t psi - c_t psi' applied every step (pybullet's joint motors are
  disabled). pybullet integrates semi-implicitly (symplectic Euler); with explicit torques a free
  rim (inertia I about the joint) would decay per step by 1 - h c_t / I instead of exp(-h c_t / I),
  5 % too fast for the 1M damper at 1 kHz, and ring 5 % off in frequency. So for a rim not in
  contact the torque uses the stiffness and damping (`free_rim_gains`) whose discrete map has the
  continuous oscillator's eigenvalues exactly (matched determinant and trace). In contact the
  rim's effective inertia includes the body's, h c_t / I_eff is tiny and the plain k_t, c_t are
  used.
- Hip motors: tau = kp (q* - q) + kd (q*' - q') + tau_ff, clipped to a DC motor's envelope: the
  torque that drives the joint in its direction of motion falls linearly from hip_torque_limit at
  rest to 0 at hip_speed_limit; braking torque is limited to hip_torque_limit only.
- Force plates: the force the plate exerts on everything touching it (ground reaction force,
  +z up when something stands on it) and its moment about the plate origin (centre of the top
  surface), in the plate frame (axes parallel to the world's), summed over pybullet's contact
  points with the plate body; optional seeded Gaussian noise per component.
- Seeded disturbances (one seed, independent streams): initial x, y and roll, pitch, yaw
  offsets; a factor (1 + N(0, ground_friction_noise)) on the ground's friction; per-tile ground
  height offsets N(0, ground_height_noise); plate sensor noise.
- Set disturbances (issue 15, none by default; `SimConfig.disturbances` names them): a step down
  (the runway and the plates beyond step_down_x lie step_down_depth lower), a patch of the runway
  with its friction times friction_patch_factor, and a push (push_impulse_ns along world x on the
  body from push_time_s over push_duration_s).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as pb

from hexapod_sim_node.robot_model import (
    ConfigError,
    RobotConfig,
    config_from_params,
    read_params_section,
    rim_arc_points,
    rim_inertia_about_joint,
    write_robot_files,
)
from tdrslip_ros.graph import HIP_JOINTS, KNEE_JOINTS, LEG_NAMES, SIM_NODE
from tdrslip_ros.io.share import config_dir

#: SimConfig fields that must be finite and >= 0 (also the simulator's parameter ranges).
SIM_NON_NEGATIVE = ('ground_friction_noise', 'ground_height_noise', 'plate_force_noise', 'plate_moment_noise',
                    'initial_position_noise', 'initial_angle_noise_deg', 'duration_s', 'real_time_factor',
                    'ground_friction', 'command_timeout_s', 'hold_torque_limit', 'wait_for_first_command_s',
                    'command_wait_wall_s', 'step_down_depth', 'friction_patch_length',
                    'friction_patch_factor',
                    'push_time_s', 'push_duration_s')


@dataclass(frozen=True)
class SimConfig:
    """The simulator's parameters, as in config/sim.yaml (see the comments there)."""

    physics_step_s: float
    solver_iterations: int
    gravity: float
    seed: int
    duration_s: float
    real_time_factor: float
    runway_start_x: float
    runway_length: float
    runway_width: float
    tile_length: float
    ground_friction: float
    ground_friction_noise: float
    ground_height_noise: float
    plate_names: tuple[str, ...]
    plate_x: tuple[float, ...]
    plate_y: tuple[float, ...]
    plate_length: tuple[float, ...]
    plate_width: tuple[float, ...]
    plate_force_noise: float
    plate_moment_noise: float
    initial_x: float
    initial_y: float
    initial_yaw_deg: float
    initial_hip_positions: tuple[float, ...]
    initial_position_noise: float
    initial_angle_noise_deg: float
    clock_rate: float
    joint_state_rate: float
    odom_rate: float
    wrench_rate: float
    diagnostics_rate: float
    reliable_sensors: bool
    fall_tilt_deg: float
    command_timeout_s: float
    require_commands: bool
    hold_torque_limit: float
    wait_for_first_command_s: float
    wait_for_subscriber: str
    command_wait_wall_s: float
    command_horizon_s: float
    spin_period_steps: int
    step_down_x: float
    step_down_depth: float
    friction_patch_x: float
    friction_patch_length: float
    friction_patch_factor: float
    push_time_s: float
    push_impulse_ns: float
    push_duration_s: float

    def __post_init__(self) -> None:
        if not 0.0 < self.physics_step_s <= 0.01:
            raise ConfigError(f'physics_step_s must be in (0, 0.01], got {self.physics_step_s}')
        if self.solver_iterations < 1:
            raise ConfigError(f'solver_iterations must be >= 1, got {self.solver_iterations}')
        n = len(self.plate_names)
        for name in ('plate_x', 'plate_y', 'plate_length', 'plate_width'):
            if len(getattr(self, name)) != n:
                raise ConfigError(f'{name} must have one value per plate ({n}), got {getattr(self, name)!r}')
        if len(self.initial_hip_positions) != 6:
            raise ConfigError('initial_hip_positions must list 6 angles (L1, L2, L3, R1, R2, R3)')
        for name in ('runway_length', 'runway_width', 'tile_length'):
            if getattr(self, name) <= 0.0:
                raise ConfigError(f'{name} must be > 0, got {getattr(self, name)}')
        for name in SIM_NON_NEGATIVE:
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ConfigError(f'{name} must be a finite number >= 0, got {value!r}')
        for name in ('clock_rate', 'joint_state_rate', 'odom_rate', 'wrench_rate', 'diagnostics_rate'):
            self.decimation(name)
        if not (math.isfinite(self.command_horizon_s) and self.command_horizon_s > 0.0):
            msg = f'command_horizon_s must be a finite number > 0, got {self.command_horizon_s!r}'
            raise ConfigError(msg)
        if self.spin_period_steps < 1:
            raise ConfigError(f'spin_period_steps must be >= 1, got {self.spin_period_steps}')
        for name in ('step_down_x', 'friction_patch_x', 'push_impulse_ns'):
            if not math.isfinite(getattr(self, name)):
                raise ConfigError(f'{name} must be finite, got {getattr(self, name)!r}')
        if self.push_impulse_ns != 0.0 and self.push_duration_s <= 0.0:
            raise ConfigError(f'push_duration_s must be > 0 with a push, got {self.push_duration_s!r}')

    def disturbances(self) -> dict[str, str]:
        """The configured disturbances by name (empty when there are none): a sentence each, and
        the numbers an analysis needs (where, when, how much) under their own keys."""
        out = {}
        if self.step_down_depth > 0.0:
            out['disturbance_step_down'] = (f'{self.step_down_depth:.4f} m down at x = '
                                            f'{self.step_down_x:.3f} m (runway and plates beyond it)')
            out['disturbance_step_down_x_m'] = repr(self.step_down_x)
            out['disturbance_step_down_depth_m'] = repr(self.step_down_depth)
        if self.friction_patch_length > 0.0 and self.friction_patch_factor != 1.0:
            end = self.friction_patch_x + self.friction_patch_length
            out['disturbance_friction_patch'] = (
                f'friction x {self.friction_patch_factor:g} from x = {self.friction_patch_x:.3f} m to '
                f'{end:.3f} m (runway only)')
            out['disturbance_friction_patch_x_m'] = repr(self.friction_patch_x)
            out['disturbance_friction_patch_end_x_m'] = repr(end)
            out['disturbance_friction_patch_factor'] = repr(self.friction_patch_factor)
        if self.push_impulse_ns != 0.0:
            out['disturbance_push'] = (f'{self.push_impulse_ns:+.3f} N s along world x at t = '
                                       f'{self.push_time_s:.3f} s over {self.push_duration_s:.3f} s')
            out['disturbance_push_time_s'] = repr(self.push_time_s)
            out['disturbance_push_impulse_ns'] = repr(self.push_impulse_ns)
        return out

    def decimation(self, rate_name: str) -> int:
        """Physics steps per publication of the named rate; the rate must divide the physics rate."""
        rate = float(getattr(self, rate_name))
        physics_rate = 1.0 / self.physics_step_s
        if not rate > 0.0:
            raise ConfigError(f'{rate_name} must be > 0, got {rate}')
        n = round(physics_rate / rate)
        if n < 1 or abs(n * rate - physics_rate) > 1e-6 * physics_rate:
            raise ConfigError(f'{rate_name} ({rate} Hz) must divide the physics rate ({physics_rate:g} Hz)')
        return n


def sim_config_from_params(params: dict[str, Any], source: str = 'parameters') -> SimConfig:
    """Build a SimConfig from flat parameter values (names as in config/sim.yaml)."""
    cfg: SimConfig = config_from_params(SimConfig, params, source)
    return cfg


def load_sim_config(path: Path | str | None = None) -> SimConfig:
    """Read the `hexapod_sim:` parameters of a ROS 2 params file (default: config/sim.yaml)."""
    path = Path(path) if path is not None else config_dir() / 'sim.yaml'
    params = read_params_section(path, '', (SIM_NODE, '/**'))
    return sim_config_from_params(params, str(path))


def free_rim_gains(k: float, c: float, inertia: float, h: float) -> tuple[float, float]:
    """Gains that make symplectic Euler with explicit torques exact for I q'' + c q' + k q = 0.

    One step of that scheme maps (q, q') by a matrix with determinant 1 - h c'/I and trace
    2 - h c'/I - h^2 k'/I; the exact flow over h has determinant exp(-h c/I) and trace
    2 exp(-sigma h) cos(omega_d h) (cosh when overdamped), sigma = c / 2I.
    """
    sigma = c / (2.0 * inertia)
    disc = k / inertia - sigma**2
    decay = math.exp(-sigma * h)
    if disc >= 0.0:
        trace = 2.0 * decay * math.cos(math.sqrt(disc) * h)
    else:
        trace = 2.0 * decay * math.cosh(math.sqrt(-disc) * h)
    det = decay**2
    c_eff = inertia * (1.0 - det) / h
    k_eff = inertia * (1.0 + det - trace) / h**2
    return k_eff, c_eff


@dataclass(frozen=True)
class Plate:
    name: str
    body: int
    origin: np.ndarray  # world position of the top-surface centre


class World:
    """One pybullet simulation (its own DIRECT client) of the hexapod on the runway."""

    def __init__(self, robot: RobotConfig, sim: SimConfig, *, fixed_base: bool = False,
                 base_height: float | None = None, with_robot: bool = True) -> None:
        self.robot_cfg = robot
        self.sim_cfg = sim
        self.h = sim.physics_step_s
        self.time = 0.0
        self.steps = 0
        self.client = pb.connect(pb.DIRECT)
        seeds = np.random.SeedSequence(sim.seed).spawn(4)
        self._rng_init, self._rng_ground, self._rng_sensor, self._rng_friction = (
            np.random.default_rng(s) for s in seeds)
        c = self.client
        pb.setPhysicsEngineParameter(fixedTimeStep=self.h, numSolverIterations=sim.solver_iterations,
                                     numSubSteps=0, deterministicOverlappingPairs=1, physicsClientId=c)
        pb.setGravity(0.0, 0.0, -sim.gravity, physicsClientId=c)
        self.ground_friction = sim.ground_friction * max(
            0.0, 1.0 + sim.ground_friction_noise * float(self._rng_friction.standard_normal()))
        self._build_runway()
        self.urdf_path = write_robot_files(robot)
        self.urdf = self.urdf_path.read_text()
        self.robot = -1
        self.rim_inertia = rim_inertia_about_joint(robot)
        self._k_free, self._c_free = free_rim_gains(robot.k_t, robot.c_t, self.rim_inertia, self.h)
        self.hip_position = np.zeros(6)
        self.hip_velocity = np.zeros(6)
        self.hip_effort = np.zeros(6)
        self.knee_position = np.zeros(6)
        self.knee_velocity = np.zeros(6)
        self.knee_effort = np.zeros(6)
        self.rim_in_contact = np.zeros(6, dtype=bool)
        self._pos, self._vel, self._in_contact = [0.0] * 12, [0.0] * 12, [False] * 6
        self.body_in_contact = False
        self._contacts: list[Any] = []
        self._hip_target = (np.array(sim.initial_hip_positions, dtype=float), np.zeros(6), np.zeros(6))
        self._hip_torque_limit: float | None = None
        self._locked_hips = False
        self.push_steps = 0  # physics steps the push has acted so far
        if with_robot:
            self._load_robot(fixed_base, base_height)

    # ------------------------------------------------------------------ construction

    def _build_runway(self) -> None:
        # Flat static triangle meshes rather than boxes: a rim crossing from one box to the next
        # catches the next box's side face (a "ghost" contact that trips the robot); triangles
        # have no side faces. Tiles at different heights still form real (small) steps.
        s = self.sim_cfg
        x0, x1 = s.runway_start_x, s.runway_start_x + s.runway_length
        y0, y1 = -s.runway_width / 2.0, s.runway_width / 2.0
        n_tiles = max(1, math.ceil(s.runway_length / s.tile_length - 1e-9))
        tile_dz = s.ground_height_noise * self._rng_ground.standard_normal(n_tiles)
        rects = [(px - pl / 2, px + pl / 2, py - pw / 2, py + pw / 2)
                 for px, py, pl, pw in zip(s.plate_x, s.plate_y, s.plate_length, s.plate_width, strict=True)]
        drop = s.step_down_depth
        patch = ((s.friction_patch_x, s.friction_patch_x + s.friction_patch_length)
                 if s.friction_patch_length > 0.0 and s.friction_patch_factor != 1.0 else None)
        # The disturbances' edges split cells only when they are configured (else the mesh is unchanged).
        edges = [*([s.step_down_x] if drop > 0.0 else []), *(patch or ())]
        xs = sorted({x0, x1, *(x0 + i * s.tile_length for i in range(1, n_tiles)),
                     *(v for r in rects for v in r[:2] if x0 < v < x1), *(v for v in edges if x0 < v < x1)})
        ys = sorted({y0, y1, *(v for r in rects for v in r[2:] if y0 < v < y1)})
        cells: list[tuple[float, float, float, float, float]] = []
        slippery: list[tuple[float, float, float, float, float]] = []
        for xa, xb in itertools.pairwise(xs):
            tile = min(int(((xa + xb) / 2 - x0) // s.tile_length), n_tiles - 1)
            for ya, yb in itertools.pairwise(ys):
                xm, ym = (xa + xb) / 2, (ya + yb) / 2
                if not any(r[0] <= xm <= r[1] and r[2] <= ym <= r[3] for r in rects):
                    z = float(tile_dz[tile]) - (drop if drop > 0.0 and xm > s.step_down_x else 0.0)
                    on_patch = patch is not None and patch[0] <= xm <= patch[1]
                    (slippery if on_patch else cells).append((xa, xb, ya, yb, z))
        self.ground = self._static_mesh(cells)
        if slippery:
            self.friction_patch = self._static_mesh(slippery,
                                                    friction=self.ground_friction * s.friction_patch_factor)
        self.plates: list[Plate] = []
        for name, (xa, xb, ya, yb) in zip(s.plate_names, rects, strict=True):
            z = -drop if drop > 0.0 and (xa + xb) / 2 > s.step_down_x else 0.0
            body = self._static_mesh([(xa, xb, ya, yb, z)])
            self.plates.append(Plate(name, body, np.array([(xa + xb) / 2, (ya + yb) / 2, z])))
        self._plate_index = {p.body: i for i, p in enumerate(self.plates)}

    def _static_mesh(self, cells: list[tuple[float, float, float, float, float]],
                     friction: float | None = None) -> int:
        """A static body of flat rectangles (x0, x1, y0, y1, z), two upward-facing triangles each,
        with the ground's friction unless ``friction`` is given."""
        vertices: list[list[float]] = []
        indices: list[int] = []
        for xa, xb, ya, yb, z in cells:
            k = len(vertices)
            vertices += [[xa, ya, z], [xb, ya, z], [xb, yb, z], [xa, yb, z]]
            indices += [k, k + 1, k + 2, k, k + 2, k + 3]
        shape = pb.createCollisionShape(pb.GEOM_MESH, vertices=vertices, indices=indices,
                                        physicsClientId=self.client)
        body = pb.createMultiBody(0.0, shape, physicsClientId=self.client)
        pb.changeDynamics(body, -1, lateralFriction=self.ground_friction if friction is None else friction,
                          restitution=0.0, physicsClientId=self.client)
        return int(body)

    def _load_robot(self, fixed_base: bool, base_height: float | None) -> None:
        s, r, c = self.sim_cfg, self.robot_cfg, self.client
        noise = self._rng_init.standard_normal(5)
        x = s.initial_x + s.initial_position_noise * noise[0]
        y = s.initial_y + s.initial_position_noise * noise[1]
        a = math.radians(s.initial_angle_noise_deg)
        rpy = (a * noise[2], a * noise[3], math.radians(s.initial_yaw_deg) + a * noise[4])
        orn = pb.getQuaternionFromEuler(rpy)
        self.spawn_xy = (x, y)
        self.robot = pb.loadURDF(str(self.urdf_path), [x, y, 1.0], orn, useFixedBase=fixed_base,
                                 flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        names = {pb.getJointInfo(self.robot, j, physicsClientId=c)[1].decode(): j
                 for j in range(pb.getNumJoints(self.robot, physicsClientId=c))}
        self.hip_ids = [names[n] for n in HIP_JOINTS]
        self.knee_ids = [names[n] for n in KNEE_JOINTS]
        self.joint_ids = self.hip_ids + self.knee_ids
        self._rim_leg = {k: i for i, k in enumerate(self.knee_ids)}
        for link in range(-1, pb.getNumJoints(self.robot, physicsClientId=c)):
            pb.changeDynamics(self.robot, link, linearDamping=0.0, angularDamping=0.0, jointDamping=0.0,
                              physicsClientId=c)
        for k in self.knee_ids:
            pb.changeDynamics(self.robot, k, lateralFriction=r.friction, rollingFriction=r.rolling_friction,
                              spinningFriction=0.0, restitution=0.0, physicsClientId=c)
            if r.rim_contact_stiffness > 0.0:  # the rubber tread (config/robot.yaml); 0: rigid contact
                pb.changeDynamics(self.robot, k, contactStiffness=r.rim_contact_stiffness,
                                  contactDamping=r.rim_contact_damping, physicsClientId=c)
        pb.setJointMotorControlArray(self.robot, self.joint_ids, pb.VELOCITY_CONTROL, forces=[0.0] * 12,
                                     physicsClientId=c)
        for j, q in zip(self.hip_ids, s.initial_hip_positions, strict=True):
            pb.resetJointState(self.robot, j, q, 0.0, physicsClientId=c)
        if base_height is None:
            # Drop from 3 mm above the ground: place the lowest rim point there.
            arc = rim_arc_points(r)
            low = math.inf
            for k in self.knee_ids:
                st = pb.getLinkState(self.robot, k, computeForwardKinematics=True, physicsClientId=c)
                rot = np.array(pb.getMatrixFromQuaternion(st[5])).reshape(3, 3)
                low = min(low, float(np.min((arc @ rot.T)[:, 2])) + st[4][2])
            base_height = 1.0 - low + 0.003
        pb.resetBasePositionAndOrientation(self.robot, [x, y, base_height], orn, physicsClientId=c)
        self._links = list(range(pb.getNumJoints(self.robot, physicsClientId=c)))
        self._link_mass = np.array([pb.getDynamicsInfo(self.robot, j, physicsClientId=c)[0]
                                    for j in [-1, *self._links]])
        self._read_state()

    def add_box(self, size: tuple[float, float, float], mass: float, position: tuple[float, float, float],
                friction: float = 1.0) -> int:
        """A free box (for tests), its centre at `position`."""
        c = self.client
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[v / 2 for v in size], physicsClientId=c)
        body = pb.createMultiBody(mass, shape, basePosition=list(position), physicsClientId=c)
        pb.changeDynamics(body, -1, lateralFriction=friction, restitution=0.0, physicsClientId=c)
        return int(body)

    def close(self) -> None:
        if self.client >= 0:
            pb.disconnect(self.client)
            self.client = -1

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ control

    def set_hip_targets(self, position: np.ndarray, velocity: np.ndarray, effort: np.ndarray,
                        torque_limit: float | None = None) -> None:
        """Set points for the hip PD (order of HIP_JOINTS); `torque_limit` lowers the motors' limit."""
        self._hip_target = (np.asarray(position, dtype=float), np.asarray(velocity, dtype=float),
                            np.asarray(effort, dtype=float))
        self._hip_torque_limit = torque_limit

    def lock_hips(self) -> None:
        """Hold every hip rigidly where it is (a test rig: pybullet's constraint motor, no PD)."""
        self._locked_hips = True
        pb.setJointMotorControlArray(self.robot, self.hip_ids, pb.POSITION_CONTROL,
                                     targetPositions=list(self.hip_position), forces=[1e4] * 6,
                                     physicsClientId=self.client)

    def set_knee(self, leg: str, angle: float, velocity: float = 0.0) -> None:
        """Reset one passive joint (test rigs)."""
        pb.resetJointState(self.robot, self.knee_ids[LEG_NAMES.index(leg)], angle, velocity,
                           physicsClientId=self.client)
        self._read_state()

    def _hip_torques(self) -> list[float]:
        # Python floats, not numpy: on 6 numbers numpy's per-call overhead is most of the cost
        # (this and _knee_torques ran ~3x slower with arrays). Same operations, same results.
        r = self.robot_cfg
        q_ref, v_ref, ff = self._hip_target
        kp, kd, t_max = r.hip_kp, r.hip_kd, r.hip_torque_limit
        inv_speed = 1.0 / r.hip_speed_limit
        lim = self._hip_torque_limit
        out = []
        for qr, vr, f, q, w in zip(q_ref.tolist(), v_ref.tolist(), ff.tolist(), self._pos[:6], self._vel[:6],
                                   strict=True):
            tau = kp * (qr - q) + kd * (vr - w) + f
            u = w * inv_speed
            hi = t_max * min(max(1.0 - u, 0.0), 1.0)  # the motor's torque-speed envelope
            lo = -t_max * min(max(1.0 + u, 0.0), 1.0)
            if lim is not None:
                hi = min(hi, lim)
                lo = max(lo, -lim)
            out.append(min(max(tau, lo), hi))
        return out

    def _knee_torques(self) -> list[float]:
        r = self.robot_cfg
        k_c, c_c, k_f, c_f = r.k_t, r.c_t, self._k_free, self._c_free
        return [-(k_c if touching else k_f) * q - (c_c if touching else c_f) * w
                for touching, q, w in zip(self._in_contact, self._pos[6:], self._vel[6:], strict=True)]

    # ------------------------------------------------------------------ stepping

    def step(self) -> None:
        """Advance one physics step: torques from the current state, step, read the new state."""
        c = self.client
        if self.robot >= 0:
            knee = self._knee_torques()
            if self._locked_hips:
                hip = [0.0] * 6
                pb.setJointMotorControlArray(self.robot, self.knee_ids, pb.TORQUE_CONTROL,
                                             forces=knee, physicsClientId=c)
            else:
                hip = self._hip_torques()
                pb.setJointMotorControlArray(self.robot, self.joint_ids, pb.TORQUE_CONTROL,
                                             forces=hip + knee, physicsClientId=c)
            self.hip_effort = np.array(hip)
            self.knee_effort = np.array(knee)
            self._push()
        pb.stepSimulation(physicsClientId=c)
        self.steps += 1
        self.time = self.steps * self.h
        self._contacts = pb.getContactPoints(physicsClientId=c)
        if self.robot >= 0:
            self._read_state()

    def _push(self) -> None:
        """The configured push: a constant world-x force on the body's CoM (its origin) for the
        physics steps that start in [push_time_s, push_time_s + push_duration_s), impulse / duration
        each, so the impulse is exact when the duration is whole steps (pybullet clears external
        forces after every step)."""
        s = self.sim_cfg
        if s.push_impulse_ns == 0.0:
            return
        n = max(1, round(s.push_duration_s / self.h))
        first = round(s.push_time_s / self.h)
        if first <= self.steps < first + n:
            self.push_steps += 1
            pb.applyExternalForce(self.robot, -1, [s.push_impulse_ns / (n * self.h), 0.0, 0.0],
                                  list(self.base_position), pb.WORLD_FRAME, physicsClientId=self.client)

    def _read_state(self) -> None:
        c = self.client
        rob = self.robot
        states = pb.getJointStates(rob, self.joint_ids, physicsClientId=c)
        self._pos = [s[0] for s in states]
        self._vel = [s[1] for s in states]
        pv = np.array((self._pos, self._vel))
        self.hip_position, self.knee_position = pv[0, :6], pv[0, 6:]
        self.hip_velocity, self.knee_velocity = pv[1, :6], pv[1, 6:]
        self.base_position, self.base_orientation = pb.getBasePositionAndOrientation(rob, physicsClientId=c)
        self.base_linear_velocity, self.base_angular_velocity = pb.getBaseVelocity(rob, physicsClientId=c)
        in_contact = [False] * 6
        body = False
        rim_leg = self._rim_leg
        for cp in self._contacts:
            if cp[1] == rob:
                link = cp[3]
            elif cp[2] == rob:
                link = cp[4]
            else:
                continue
            if link == -1:
                body = True
            else:
                leg = rim_leg.get(link)
                if leg is not None:
                    in_contact[leg] = True
        self._in_contact = in_contact
        self.rim_in_contact = np.array(in_contact)
        self.body_in_contact = body

    # ------------------------------------------------------------------ measurement

    def plate_wrenches(self, noise: bool = True) -> np.ndarray:
        """(n_plates, 6): force (N) and moment about the plate origin (N m) the plate exerts, plate frame."""
        out = np.zeros((len(self.plates), 6))
        index = self._plate_index
        for cp in self._contacts:
            a, b = cp[1], cp[2]
            if a in index:
                i, sign, point = index[a], -1.0, cp[5]
            elif b in index:
                i, sign, point = index[b], 1.0, cp[6]
            else:
                continue
            # Force on body A from B; on the plate's other body that is the plate's reaction.
            n, f1, d1, f2, d2 = cp[9], cp[10], cp[11], cp[12], cp[13]
            nb = cp[7]
            fx = sign * (n * nb[0] + f1 * d1[0] + f2 * d2[0])
            fy = sign * (n * nb[1] + f1 * d1[1] + f2 * d2[1])
            fz = sign * (n * nb[2] + f1 * d1[2] + f2 * d2[2])
            o = self.plates[i].origin
            rx, ry, rz = point[0] - o[0], point[1] - o[1], point[2] - o[2]
            row = out[i]
            row[0] += fx
            row[1] += fy
            row[2] += fz
            row[3] += ry * fz - rz * fy
            row[4] += rz * fx - rx * fz
            row[5] += rx * fy - ry * fx
        s = self.sim_cfg
        if noise and (s.plate_force_noise > 0.0 or s.plate_moment_noise > 0.0):
            z = self._rng_sensor.standard_normal(out.shape)
            out[:, :3] += s.plate_force_noise * z[:, :3]
            out[:, 3:] += s.plate_moment_noise * z[:, 3:]
        return out

    def ground_force(self) -> np.ndarray:
        """Total contact force (3,) on the robot from everything it touches (N, world frame): what
        plates under every foot would measure."""
        out = np.zeros(3)
        rob = self.robot
        for cp in self._contacts:
            if cp[1] == rob:
                sign = 1.0  # contact normal points from B to A: the force on A
            elif cp[2] == rob:
                sign = -1.0
            else:
                continue
            nb, d1, d2 = cp[7], cp[11], cp[13]
            for i in range(3):
                out[i] += sign * (cp[9] * nb[i] + cp[10] * d1[i] + cp[12] * d2[i])
        return out

    def center_of_mass(self) -> tuple[np.ndarray, np.ndarray]:
        """Whole-robot centre of mass and its velocity (world, m and m/s): pybullet's link
        states (each link's CoM) weighted by the link masses; the body origin is the body's CoM."""
        c = self.client
        states = pb.getLinkStates(self.robot, self._links, computeLinkVelocity=1, computeForwardKinematics=1,
                                  physicsClientId=c)
        pos = np.array([self.base_position, *(s[0] for s in states)])
        vel = np.array([self.base_linear_velocity, *(s[6] for s in states)])
        m = self._link_mass
        return m @ pos / m.sum(), m @ vel / m.sum()

    def rotation_matrix(self) -> np.ndarray:
        """Body-to-world rotation (3, 3)."""
        return np.array(pb.getMatrixFromQuaternion(self.base_orientation)).reshape(3, 3)

    def roll_pitch(self) -> tuple[float, float]:
        roll, pitch, _ = pb.getEulerFromQuaternion(self.base_orientation)
        return roll, pitch

    def fault(self) -> str | None:
        """A reason to end the run (fell over, body on the ground, non-finite state, off the runway)."""
        state = (*self.base_position, *self.base_orientation, *self.base_linear_velocity,
                 *self.base_angular_velocity)
        if not (all(math.isfinite(v) for v in state) and np.all(np.isfinite(self.hip_position))
                and np.all(np.isfinite(self.knee_position)) and np.all(np.isfinite(self.knee_velocity))):
            return 'non-finite physics state'
        roll, pitch = self.roll_pitch()
        limit = math.radians(self.sim_cfg.fall_tilt_deg)
        if abs(roll) > limit or abs(pitch) > limit:
            return (f'fell over: roll {math.degrees(roll):.1f} deg, pitch {math.degrees(pitch):.1f} deg '
                    f'(limit {self.sim_cfg.fall_tilt_deg:g})')
        if self.body_in_contact:
            return 'fell over: the body touched the ground'
        s = self.sim_cfg
        x, y = self.base_position[0], self.base_position[1]
        if not (s.runway_start_x <= x <= s.runway_start_x + s.runway_length and abs(y) <= s.runway_width / 2):
            return f'left the runway at x = {x:.3f} m, y = {y:.3f} m'
        return None
