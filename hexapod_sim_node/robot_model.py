"""The hexapod's parameters (config/robot.yaml) and the URDF generated from them.

No ROS and no pybullet here: `load_robot_config` reads the ROS 2 params file into a frozen
`RobotConfig`, `write_robot_files` writes the URDF and the rim mesh that `world.World` loads
and the node publishes on /robot_description.

Geometry (paper Table I, Fig. 7; eq. (1)-(2)). Body frame: x forward, y left, z up, origin at
the body's centre of mass. Each leg: a hip joint (axis +y) at (hip_x[i], +-hip_y, 0) (middle legs:
+-hip_y_middle, see config/robot.yaml) -> the upper
beam, hanging along -z at hip angle 0, of length l -> the passive joint (axis +y) -> the rim, a
half circle of radius r through the passive joint. In the rim frame (origin at the passive
joint, z along the beam towards the hip when the spring is at rest) the rim centre is at
r (sin phi0, 0, cos phi0): the line joint->centre makes the angle phi0 with the beam
(joint->hip) and the centre lies forward of the joint. Standing with the beam vertical on flat
ground the centre is at height r, the joint at r (1 - cos phi0) and the hip at
l0 = l + r (1 - cos phi0) (eq. (2) with theta = 90 deg), 0.146 m for Table I.

Angles: hip angle q = 0 with the beam straight down, positive rotating about +y, i.e. the way
the leg turns when it rolls the robot forward (the rim's contact point moves backwards
relative to the hip). In the model's coordinates q = pi/2 - theta for a level body. Passive
joint angle psi = phi - phi0 (same axis): 0 at rest, negative when the leg is compressed.

Masses: body = mass - 6 leg_mass, a box of body_size (box inertia); the hip motors are part of
the body. Per leg: the rim (rim_mass) is a thin half ring of width leg_width, inertia about the
passive joint 2 rim_mass r^2 (1.76e-3 kg m^2 for 0.18 kg, so k_t / I = (63 rad/s)^2 as in the
free vibration of Table II); the beam (leg_mass - rim_mass) is a bar of leg_bar_width x 10 mm x l.
The rim's collision shape is the convex hull of a thin "D" mesh (a half disk with a 48-segment
arc), so its rolling surface is circular to within r (1 - cos(pi / 96)) ~ 37 um (pybullet's 1 mm
collision margin rounds the facet corners; the effective radius is r + 1 mm). More segments cost
contact time: 128 segments make a standing step ~35 % slower.
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tdrslip_ros.graph import BASE_FRAME, LEG_NAMES
from tdrslip_ros.io.params_files import parse_yaml
from tdrslip_ros.io.share import config_dir

BEAM_THICKNESS = 0.010  # m, beam size along y (not in the paper)
RIM_SEGMENTS = 48  # facets: circular to r (1 - cos(pi / 96)) ~ 37 um; contact cost grows with vertices


#: RobotConfig fields that must be finite and > 0, and >= 0 (also the simulator's parameter ranges).
ROBOT_POSITIVE = ('mass', 'hip_y', 'hip_y_middle', 'leg_l', 'leg_r', 'leg_width', 'leg_bar_width',
                  'leg_mass', 'rim_mass', 'k_t', 'hip_torque_limit', 'hip_speed_limit')
ROBOT_NON_NEGATIVE = ('hip_kp', 'hip_kd', 'friction', 'rolling_friction', 'rim_contact_stiffness',
                      'rim_contact_damping')


class ConfigError(ValueError):
    """A parameter file or parameter value is unusable; the message names it."""


class LegLike:
    """The robot.* values a leg's mass properties depend on and what follows from them; the base
    of RobotConfig and LegGeometry (the dataclasses declare the fields)."""

    leg_l: float
    leg_r: float
    leg_width: float
    leg_bar_width: float
    phi0_deg: float
    leg_mass: float
    rim_mass: float

    @property
    def phi0(self) -> float:
        return math.radians(self.phi0_deg)

    @property
    def beam_mass(self) -> float:
        return self.leg_mass - self.rim_mass

    @property
    def rim_center(self) -> tuple[float, float, float]:
        """Rim centre in the rim frame (origin at the passive joint)."""
        return (self.leg_r * math.sin(self.phi0), 0.0, self.leg_r * math.cos(self.phi0))


@dataclass(frozen=True)
class RobotConfig(LegLike):
    """The robot's parameters, as in config/robot.yaml (SI units, angles in degrees)."""

    mass: float
    body_size: tuple[float, float, float]
    hip_x: tuple[float, float, float]
    hip_y: float
    hip_y_middle: float
    leg_l: float
    leg_r: float
    leg_width: float
    leg_bar_width: float
    phi0_deg: float
    leg_mass: float
    rim_mass: float
    k_t: float
    damper: str
    damper_settings: tuple[str, ...]
    damper_c_t: tuple[float, ...]
    hip_kp: float
    hip_kd: float
    hip_torque_limit: float
    hip_speed_limit: float
    friction: float
    rolling_friction: float
    rim_contact_stiffness: float
    rim_contact_damping: float

    def __post_init__(self) -> None:
        for name in ROBOT_POSITIVE:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ConfigError(f'robot.{name} must be a finite number > 0, got {value!r}')
        for name in ROBOT_NON_NEGATIVE:
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ConfigError(f'robot.{name} must be a finite number >= 0, got {value!r}')
        if len(self.body_size) != 3 or min(self.body_size) <= 0.0:
            raise ConfigError(f'robot.body_size must be 3 positive lengths, got {self.body_size!r}')
        if len(self.hip_x) != 3:
            raise ConfigError(f'robot.hip_x must list 3 positions (front, middle, rear), got {self.hip_x!r}')
        if not 0.0 < self.phi0_deg < 180.0:
            raise ConfigError(f'robot.phi0_deg must be in (0, 180), got {self.phi0_deg!r}')
        if self.rim_mass >= self.leg_mass:
            msg = f'robot.rim_mass ({self.rim_mass}) must be below robot.leg_mass ({self.leg_mass})'
            raise ConfigError(msg)
        if self.body_mass <= 0.0:
            raise ConfigError(f'robot.mass ({self.mass}) must exceed 6 robot.leg_mass ({6 * self.leg_mass})')
        if len(self.damper_settings) != len(self.damper_c_t):
            raise ConfigError('robot.damper_settings and robot.damper_c_t must have the same length')
        if any(not (math.isfinite(c) and c >= 0.0) for c in self.damper_c_t):
            raise ConfigError(f'robot.damper_c_t must be finite and >= 0, got {self.damper_c_t!r}')
        if self.damper not in self.damper_settings:
            raise ConfigError(f'robot.damper {self.damper!r} is not one of {list(self.damper_settings)}')

    @property
    def body_mass(self) -> float:
        return self.mass - 6.0 * self.leg_mass

    @property
    def l0(self) -> float:
        """Hip height standing with the beam vertical and the spring at rest."""
        return self.leg_l + self.leg_r * (1.0 - math.cos(self.phi0))

    @property
    def c_t(self) -> float:
        """Damping of the selected `damper` setting, N m s/rad per leg."""
        return self.damper_c_t[self.damper_settings.index(self.damper)]

    @property
    def hip_positions(self) -> dict[str, tuple[float, float, float]]:
        out = {}
        for leg in LEG_NAMES:
            side = 1.0 if leg[0] == 'L' else -1.0
            y = self.hip_y_middle if leg[1] == '2' else self.hip_y
            out[leg] = (self.hip_x[int(leg[1]) - 1], side * y, 0.0)
        return out

    def with_damper(self, damper: str) -> RobotConfig:
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values['damper'] = damper
        return RobotConfig(**values)


@dataclass(frozen=True)
class LegGeometry(LegLike):
    """The robot.* values a leg's mass properties need, for consumers without a whole RobotConfig
    (the planner node declares only these)."""

    leg_l: float
    leg_r: float
    leg_width: float
    leg_bar_width: float
    phi0_deg: float
    leg_mass: float
    rim_mass: float


def rim_arc_points(cfg: LegLike, n: int = RIM_SEGMENTS) -> np.ndarray:
    """Points (n + 1, 3) of the rim arc in the rim frame, from the passive joint round the bottom."""
    cx, _, cz = cfg.rim_center
    a_joint = math.atan2(-math.cos(cfg.phi0), -math.sin(cfg.phi0))
    a = a_joint + np.linspace(0.0, math.pi, n + 1)
    return np.stack([cx + cfg.leg_r * np.cos(a), np.zeros_like(a), cz + cfg.leg_r * np.sin(a)], axis=1)


def rim_inertia(cfg: LegLike) -> tuple[np.ndarray, np.ndarray]:
    """Centre of mass (3,) and inertia tensor about it (3, 3) of the thin half-ring rim."""
    n = 4096
    pts = rim_arc_points(cfg, n)
    mid = 0.5 * (pts[1:] + pts[:-1])
    m = cfg.rim_mass / n
    com = mid.mean(axis=0)
    d = mid - com
    inertia = m * (np.sum(d * d) * np.eye(3) - d.T @ d)
    # Spread across the width (uniform along y).
    w2 = cfg.rim_mass * cfg.leg_width**2 / 12.0
    inertia[0, 0] += w2
    inertia[2, 2] += w2
    return com, inertia


def rim_inertia_about_joint(cfg: LegLike) -> float:
    """Moment of inertia of the rim about the passive joint's axis (kg m^2)."""
    com, inertia = rim_inertia(cfg)
    return float(inertia[1, 1] + cfg.rim_mass * (com[0] ** 2 + com[2] ** 2))


def _box_inertia(mass: float, sx: float, sy: float, sz: float) -> tuple[float, float, float]:
    return (mass * (sy**2 + sz**2) / 12.0, mass * (sx**2 + sz**2) / 12.0, mass * (sx**2 + sy**2) / 12.0)


def beam_inertia(cfg: LegLike) -> np.ndarray:
    """Inertia tensor (3, 3) of the beam about its centre (a bar, leg_bar_width x BEAM_THICKNESS x l)."""
    return np.diag(_box_inertia(cfg.beam_mass, cfg.leg_bar_width, BEAM_THICKNESS, cfg.leg_l))


def leg_com_about_hip(cfg: LegLike) -> tuple[float, float]:
    """Centre of mass (x, z) of one leg (beam + rim, spring at rest) from the hip, at hip angle 0
    (beam straight down), in m: the URDF's links. Its lever arm makes the body's acceleration a
    torque on a recirculating leg."""
    com, _ = rim_inertia(cfg)
    m = cfg.beam_mass + cfg.rim_mass
    x = cfg.rim_mass * float(com[0]) / m
    z = (cfg.beam_mass * (-cfg.leg_l / 2.0) + cfg.rim_mass * (float(com[2]) - cfg.leg_l)) / m
    return x, z


def leg_inertia_about_hip(cfg: LegLike) -> float:
    """Moment of inertia of one leg (beam + rim, spring at rest) about the hip axis (kg m^2): the
    URDF's links (``generate_urdf``) by the parallel-axis theorem. What the hip motor accelerates
    in recirculation."""
    beam = float(beam_inertia(cfg)[1, 1]) + cfg.beam_mass * (cfg.leg_l / 2.0) ** 2
    com, rim = rim_inertia(cfg)
    # The rim frame's origin (passive joint) is at z = -leg_l from the hip.
    return beam + float(rim[1, 1]) + cfg.rim_mass * (float(com[0]) ** 2 + (float(com[2]) - cfg.leg_l) ** 2)


def rim_mesh_obj(cfg: RobotConfig) -> str:
    """Wavefront OBJ of the thin D-shaped rim (half disk of radius r, width leg_width)."""
    pts = rim_arc_points(cfg)
    n = len(pts)
    half = cfg.leg_width / 2.0
    lines = ['# TDR-SLIP rim: half disk, rim frame (origin at the passive joint)']
    for y in (half, -half):
        lines += [f'v {x:.9f} {y:.9f} {z:.9f}' for x, _, z in pts]
    # OBJ indices are 1-based: left face 1..n, right face n+1..2n.
    for i in range(1, n - 1):
        lines.append(f'f 1 {i + 2} {i + 1}')
        lines.append(f'f {n + 1} {n + i + 1} {n + i + 2}')
    for i in range(1, n):
        lines.append(f'f {i} {i + 1} {n + i}')
        lines.append(f'f {i + 1} {n + i + 1} {n + i}')
    lines.append(f'f 1 {n + 1} {2 * n}')
    lines.append(f'f 1 {2 * n} {n}')
    return '\n'.join(lines) + '\n'


def _inertial(mass: float, xyz: tuple[float, float, float], inertia: np.ndarray) -> str:
    i = inertia
    return (f'    <inertial>\n      <origin xyz="{xyz[0]:.9g} {xyz[1]:.9g} {xyz[2]:.9g}" rpy="0 0 0"/>\n'
            f'      <mass value="{mass:.9g}"/>\n'
            f'      <inertia ixx="{i[0, 0]:.9g}" ixy="{i[0, 1]:.9g}" ixz="{i[0, 2]:.9g}" '
            f'iyy="{i[1, 1]:.9g}" iyz="{i[1, 2]:.9g}" izz="{i[2, 2]:.9g}"/>\n    </inertial>\n')


def generate_urdf(cfg: RobotConfig, rim_mesh_uri: str) -> str:
    """URDF of the hexapod; `rim_mesh_uri` is how the URDF refers to the rim OBJ."""
    sx, sy, sz = cfg.body_size
    parts = ['<?xml version="1.0"?>\n',
             f'<!-- generated by hexapod_sim_node.robot_model: damper {cfg.damper!r}, '
             f'k_t {cfg.k_t} N m/rad, c_t {cfg.c_t} N m s/rad per leg (applied by the simulator) -->\n',
             '<robot name="tdrslip_hexapod">\n',
             f'  <link name="{BASE_FRAME}">\n',
             _inertial(cfg.body_mass, (0.0, 0.0, 0.0), np.diag(_box_inertia(cfg.body_mass, sx, sy, sz))),
             f'    <visual><geometry><box size="{sx} {sy} {sz}"/></geometry></visual>\n',
             f'    <collision><geometry><box size="{sx} {sy} {sz}"/></geometry></collision>\n',
             '  </link>\n']
    beam_i = beam_inertia(cfg)
    rim_com, rim_i = rim_inertia(cfg)
    for leg, (hx, hy, hz) in cfg.hip_positions.items():
        parts += [
            f'  <joint name="{leg}_hip" type="continuous">\n',
            f'    <parent link="{BASE_FRAME}"/>\n    <child link="{leg}_beam"/>\n',
            f'    <origin xyz="{hx:.9g} {hy:.9g} {hz:.9g}" rpy="0 0 0"/>\n',
            '    <axis xyz="0 1 0"/>\n',
            '  </joint>\n',
            f'  <link name="{leg}_beam">\n',
            _inertial(cfg.beam_mass, (0.0, 0.0, -cfg.leg_l / 2.0), beam_i),
            f'    <visual><origin xyz="0 0 {-cfg.leg_l / 2.0:.9g}"/><geometry>'
            f'<box size="{cfg.leg_bar_width} {BEAM_THICKNESS} {cfg.leg_l}"/></geometry></visual>\n',
            '  </link>\n',
            f'  <joint name="{leg}_knee" type="continuous">\n',
            f'    <parent link="{leg}_beam"/>\n    <child link="{leg}_rim"/>\n',
            f'    <origin xyz="0 0 {-cfg.leg_l:.9g}" rpy="0 0 0"/>\n',
            '    <axis xyz="0 1 0"/>\n',
            '    <dynamics damping="0" friction="0"/>\n',
            '  </joint>\n',
            f'  <link name="{leg}_rim">\n',
            _inertial(cfg.rim_mass, (float(rim_com[0]), float(rim_com[1]), float(rim_com[2])), rim_i),
            f'    <visual><geometry><mesh filename="{rim_mesh_uri}"/></geometry></visual>\n',
            f'    <collision><geometry><mesh filename="{rim_mesh_uri}"/></geometry></collision>\n',
            '  </link>\n',
        ]
    parts.append('</robot>\n')
    return ''.join(parts)


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    tmp.write_text(text)
    os.replace(tmp, path)


def robot_files_dir(cfg: RobotConfig) -> Path:
    """A cache directory named by the content of the rim mesh (so recorded URDFs keep working)."""
    base = Path(os.environ.get('XDG_CACHE_HOME') or Path.home() / '.cache') / 'tdrslip_hexapod'
    digest = hashlib.sha1(rim_mesh_obj(cfg).encode()).hexdigest()[:12]
    return base / f'rim-{digest}'


def write_robot_files(cfg: RobotConfig, directory: Path | None = None) -> Path:
    """Write rim.obj and hexapod.urdf (mesh as a file:// URI) into `directory` (default: the cache)."""
    directory = robot_files_dir(cfg) if directory is None else directory
    directory.mkdir(parents=True, exist_ok=True)
    mesh = directory / 'rim.obj'
    _write_atomic(mesh, rim_mesh_obj(cfg))
    urdf = directory / f'hexapod-{cfg.damper}.urdf'
    _write_atomic(urdf, generate_urdf(cfg, 'file://' + str(mesh.resolve())))
    return urdf


# --------------------------------------------------------------------------- parameter files

def read_params_section(path: Path, section: str, node_names: tuple[str, ...] = ('/**',)) -> dict[str, Any]:
    """The `section` dict under `<node>: ros__parameters:` of a ROS 2 params file, flattened."""
    try:
        doc = parse_yaml(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f'{path}: cannot read parameter file: {exc}') from exc
    if not isinstance(doc, dict):
        raise ConfigError(f'{path}: not a ROS 2 parameter file (top level is not a mapping)')
    for node in (*node_names, *doc.keys()):
        block = doc.get(node)
        if isinstance(block, dict) and isinstance(block.get('ros__parameters'), dict):
            params = block['ros__parameters']
            if section == '':
                return _flatten(params)
            if isinstance(params.get(section), dict):
                return _flatten(params[section])
    raise ConfigError(f'{path}: no `{section}:` section under any `<node>: ros__parameters:`')


def _flatten(d: Mapping[str, Any], prefix: str = '') -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in d.items():
        name = f'{prefix}{key}'
        if isinstance(value, dict):
            out.update(_flatten(value, name + '.'))
        else:
            out[name] = value
    return out


def _convert(ftype: str, raw: Any) -> Any:
    """A parameter value as the dataclass field type (given as its annotation string)."""
    if ftype == 'str':
        return str(raw)
    if ftype == 'int':
        return int(raw)
    if ftype == 'bool':
        if not isinstance(raw, bool):
            raise TypeError
        return raw
    if ftype.startswith('tuple['):
        item = str if 'str' in ftype else float
        return tuple(item(v) for v in raw)
    return float(raw)


def config_from_params(cls: Any, params: Mapping[str, Any], source: str, prefix: str = '') -> Any:
    """Build the config dataclass ``cls`` from flat parameter values; every field required,
    unknown names rejected, errors as one-line ConfigErrors naming ``prefix + field``."""
    values: dict[str, Any] = {}
    for f in fields(cls):
        if f.name not in params:
            raise ConfigError(f'{source}: missing parameter {prefix}{f.name}')
        raw = params[f.name]
        try:
            values[f.name] = _convert(str(f.type), raw)
        except (TypeError, ValueError) as exc:
            raise ConfigError(f'{source}: parameter {prefix}{f.name} has a bad value {raw!r}') from exc
    unknown = sorted(set(params) - {f.name for f in fields(cls)})
    if unknown:
        raise ConfigError(f'{source}: unknown parameter {prefix}{unknown[0]}')
    try:
        return cls(**values)
    except ConfigError as exc:
        raise ConfigError(f'{source}: {exc}') from exc


def robot_config_from_params(params: Mapping[str, Any], source: str = 'parameters') -> RobotConfig:
    """Build a RobotConfig from flat `robot.*` parameter values (names without the prefix)."""
    cfg: RobotConfig = config_from_params(RobotConfig, params, source, 'robot.')
    return cfg


def load_robot_config(path: Path | str | None = None) -> RobotConfig:
    """Read the `robot:` section of a ROS 2 params file (default: config/robot.yaml)."""
    path = Path(path) if path is not None else config_dir() / 'robot.yaml'
    return robot_config_from_params(read_params_section(path, 'robot'), str(path))
