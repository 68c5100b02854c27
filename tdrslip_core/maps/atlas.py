"""The fixed-point atlas: every fixed point over damping x torque x landing angle (TDR-SLIP)
and over touchdown speed x landing angle (R-SLIP, c = tau = 0), with its stability.

A sweep is split into cells - one (c, tau) row of TDR-SLIP, or one R-SLIP touchdown speed,
each over all landing angles - computed independently by ``compute_cell`` (a pure,
picklable function), so local worker processes or a Dask cluster can share the work.
``run_sweep`` (in ``tdrslip_ros.orchestration.sweep``) does the scheduling, resuming and file writing.

File format (JSON, ``format: tdrslip-atlas``, ``version: 2``)::

    {"format": "tdrslip-atlas", "version": 2,
     "spec": {"l", "r", "phi0", "k", "tau_rise", "c_values", "tau_values", "beta_values",
              "rslip_v_values", "grid": {"v_min", "v_max", "n_v", "alpha_min",
              "alpha_max", "n_alpha"}},
     "points": [{"kind": "tdr" | "rslip", "c", "tau", "beta", "v", "alpha",
                 "eigenvalues": [[re, im], [re, im]], "stability", "residual",
                 "stance_time", "flight_time", "period", "duty_factor",
                 "flight_fraction", "average_speed", "stride_length",
                 "peak_friction", "reverse_rotation"}, ...],
     "meta": {...free-form: timing, versions...}}

All values are dimensionless (l0 = m = g = 1), angles in radians; floats are written with
Python's shortest round-trip repr, so a loaded atlas equals the computed one exactly.
Version 2 added ``spec.tau_rise`` (the torque's rise time, one per atlas); a version-1 file
has none and reads as ``tau_rise = 0``, the constant torque it was computed with.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tdrslip_core.maps.return_map import FixedPoint, SearchGrid, find_fixed_points
from tdrslip_core.model.params import ModelParams, RobotParams

ATLAS_FORMAT = 'tdrslip-atlas'
ATLAS_VERSION = 2
#: Versions this module reads: 1 (before tau_rise) loads as tau_rise = 0.
READABLE_VERSIONS = (1, 2)


class AtlasError(ValueError):
    """An atlas file that cannot be read, or an inconsistent request."""


def _default_k() -> float:
    return RobotParams().to_model().k


#: Coarser than SearchGrid's default: the atlas trades seeding density for coverage; the
#: test suite checks it finds the same fixed points as the default grid on sample cells.
ATLAS_GRID = SearchGrid(n_v=32, n_alpha=45)


@dataclass(frozen=True)
class AtlasSpec:
    """What a sweep covers. Geometry l, r, phi0, stiffness k and the torque's rise time
    tau_rise are common to all cells."""

    l: float = ModelParams().l
    r: float = ModelParams().r
    phi0: float = ModelParams().phi0
    k: float = field(default_factory=_default_k)
    c_values: tuple[float, ...] = (0.25, 0.5, 0.75, 1.0)
    tau_values: tuple[float, ...] = tuple(round(0.1 * i, 10) for i in range(1, 11))
    beta_values: tuple[float, ...] = tuple(math.radians(b) for b in range(60, 90))
    rslip_v_values: tuple[float, ...] = tuple(round(0.6 + 0.05 * i, 10) for i in range(49))
    grid: SearchGrid = ATLAS_GRID
    tau_rise: float = 0.0

    def __post_init__(self) -> None:
        try:
            ModelParams(l=self.l, r=self.r, phi0=self.phi0, k=self.k, c=0.0, tau=0.0,
                        tau_rise=self.tau_rise)  # validates
        except ValueError as exc:
            raise AtlasError(str(exc)) from None
        object.__setattr__(self, 'tau_rise', float(self.tau_rise))
        for name in ('c_values', 'tau_values', 'beta_values', 'rslip_v_values'):
            values = tuple(float(x) for x in getattr(self, name))
            object.__setattr__(self, name, values)
            if any(not math.isfinite(x) or x < 0.0 for x in values):
                msg = f'{name} must hold finite non-negative numbers, got {values!r}'
                raise AtlasError(msg)
        if not self.beta_values or any(not 0.0 < b < math.pi for b in self.beta_values):
            msg = 'beta_values must be landing angles in (0, pi) rad'
            raise AtlasError(msg)
        if any(v == 0.0 for v in self.rslip_v_values):
            msg = 'rslip_v_values must be > 0'
            raise AtlasError(msg)

    def model(self, c: float, tau: float) -> ModelParams:
        return ModelParams(l=self.l, r=self.r, phi0=self.phi0, k=self.k, c=c, tau=tau,
                           tau_rise=self.tau_rise)

    def cells(self) -> list[Cell]:
        """TDR-SLIP rows (c, tau) with c > 0 or tau > 0, then R-SLIP speeds."""
        out = [Cell('tdr', c, tau, None) for c in self.c_values for tau in self.tau_values
               if not (c == 0.0 and tau == 0.0)]
        out += [Cell('rslip', 0.0, 0.0, v) for v in self.rslip_v_values]
        return out

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d['grid'] = asdict(self.grid)
        for name in ('c_values', 'tau_values', 'beta_values', 'rslip_v_values'):
            d[name] = list(d[name])
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> AtlasSpec:
        try:
            return cls(l=float(d['l']), r=float(d['r']), phi0=float(d['phi0']), k=float(d['k']),
                       c_values=tuple(d['c_values']), tau_values=tuple(d['tau_values']),
                       beta_values=tuple(d['beta_values']),
                       rslip_v_values=tuple(d['rslip_v_values']),
                       grid=_grid_from_json(d['grid']), tau_rise=float(d.get('tau_rise', 0.0)))
        except (KeyError, TypeError) as exc:
            msg = f'atlas spec is missing or has a malformed field: {exc}'
            raise AtlasError(msg) from None


def _grid_from_json(g: Mapping[str, Any]) -> SearchGrid:
    return SearchGrid(v_min=float(g['v_min']), v_max=float(g['v_max']), n_v=int(g['n_v']),
                      alpha_min=float(g['alpha_min']), alpha_max=float(g['alpha_max']),
                      n_alpha=int(g['n_alpha']))


@dataclass(frozen=True)
class Cell:
    """One unit of work: all landing angles for one model (tdr: c, tau; rslip: speed v)."""

    kind: str
    c: float
    tau: float
    v: float | None

    @property
    def key(self) -> str:
        if self.kind == 'rslip':
            return f'rslip v={self.v!r}'
        return f'tdr c={self.c!r} tau={self.tau!r}'


@dataclass(frozen=True)
class AtlasPoint:
    """One fixed point of the atlas (flat and serializable)."""

    kind: str
    c: float
    tau: float
    beta: float
    v: float
    alpha: float
    eigenvalues: tuple[complex, complex]
    stability: str
    residual: float
    stance_time: float
    flight_time: float
    period: float
    duty_factor: float
    flight_fraction: float
    average_speed: float
    stride_length: float
    peak_friction: float
    reverse_rotation: bool

    @property
    def stability_margin(self) -> float:
        return 1.0 - max(abs(e) for e in self.eigenvalues)

    @property
    def is_stable(self) -> bool:
        """Asymptotically or marginally stable."""
        return self.stability != 'unstable'

    @classmethod
    def from_fixed_point(cls, fp: FixedPoint, kind: str) -> AtlasPoint:
        return cls(kind=kind, c=fp.params.c, tau=fp.params.tau, beta=fp.beta, v=fp.v,
                   alpha=fp.alpha, eigenvalues=fp.eigenvalues, stability=fp.stability,
                   residual=fp.residual, stance_time=fp.stride.stance_time,
                   flight_time=fp.stride.flight_time, period=fp.period,
                   duty_factor=fp.duty_factor, flight_fraction=fp.flight_fraction,
                   average_speed=fp.average_speed, stride_length=fp.stride_length,
                   peak_friction=fp.peak_friction, reverse_rotation=fp.reverse_rotation)

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d['eigenvalues'] = [[e.real, e.imag] for e in self.eigenvalues]
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> AtlasPoint:
        try:
            ev = d['eigenvalues']
            eig = (complex(ev[0][0], ev[0][1]), complex(ev[1][0], ev[1][1]))
            return cls(kind=str(d['kind']), c=float(d['c']), tau=float(d['tau']),
                       beta=float(d['beta']), v=float(d['v']), alpha=float(d['alpha']),
                       eigenvalues=eig, stability=str(d['stability']),
                       residual=float(d['residual']), stance_time=float(d['stance_time']),
                       flight_time=float(d['flight_time']), period=float(d['period']),
                       duty_factor=float(d['duty_factor']),
                       flight_fraction=float(d['flight_fraction']),
                       average_speed=float(d['average_speed']),
                       stride_length=float(d['stride_length']),
                       peak_friction=float(d['peak_friction']),
                       reverse_rotation=bool(d['reverse_rotation']))
        except (KeyError, TypeError, IndexError, ValueError) as exc:
            msg = f'atlas point is missing or has a malformed field: {exc!r}'
            raise AtlasError(msg) from None


def compute_cell(spec: AtlasSpec, cell: Cell) -> list[AtlasPoint]:
    """All fixed points of one cell, over the spec's landing angles (pure, deterministic)."""
    if cell.kind == 'rslip':
        model = spec.model(0.0, 0.0)
        fps = find_fixed_points(model, spec.beta_values, grid=spec.grid, v_values=[cell.v or 0.0])
    elif cell.kind == 'tdr':
        model = spec.model(cell.c, cell.tau)
        fps = find_fixed_points(model, spec.beta_values, grid=spec.grid)
    else:
        msg = f'cell kind {cell.kind!r} is not tdr or rslip'
        raise AtlasError(msg)
    return [AtlasPoint.from_fixed_point(fp, cell.kind) for fp in fps]


@dataclass(frozen=True)
class Atlas:
    """A completed sweep: its spec and all its fixed points (cells in spec order)."""

    spec: AtlasSpec
    points: tuple[AtlasPoint, ...]
    meta: Mapping[str, Any] = field(default_factory=dict, compare=False)

    def select(self, *, kind: str | None = None, c: float | None = None, tau: float | None = None,
               stable: bool | None = None) -> list[AtlasPoint]:
        return [p for p in self.points
                if (kind is None or p.kind == kind) and (c is None or p.c == c)
                and (tau is None or p.tau == tau) and (stable is None or p.is_stable == stable)]

    def to_json(self) -> dict[str, Any]:
        return {'format': ATLAS_FORMAT, 'version': ATLAS_VERSION, 'spec': self.spec.to_json(),
                'points': [p.to_json() for p in self.points], 'meta': dict(self.meta)}

    @classmethod
    def from_json(cls, d: Mapping[str, Any], *, source: str = 'atlas') -> Atlas:
        if not isinstance(d, Mapping) or d.get('format') != ATLAS_FORMAT:
            msg = f'{source}: not a tdrslip atlas (format field is not {ATLAS_FORMAT!r})'
            raise AtlasError(msg)
        if d.get('version') not in READABLE_VERSIONS:
            msg = (f'{source}: atlas version {d.get("version")!r} is not supported (need one of '
                   f'{", ".join(map(str, READABLE_VERSIONS))})')
            raise AtlasError(msg)
        try:
            spec = AtlasSpec.from_json(d['spec'])
            points = tuple(AtlasPoint.from_json(p) for p in d['points'])
        except (AtlasError, KeyError, TypeError) as exc:
            msg = f'{source}: {exc}'
            raise AtlasError(msg) from None
        return cls(spec=spec, points=points, meta=d.get('meta', {}))

    def save(self, path: Path) -> None:
        """Write atomically (temporary file + rename)."""
        path = Path(path)
        tmp = path.with_name(path.name + '.tmp')
        tmp.write_text(json.dumps(self.to_json(), separators=(',', ':')) + '\n')
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path) -> Atlas:
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as exc:
            msg = f'{path}: cannot read atlas ({exc.strerror or exc})'
            raise AtlasError(msg) from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            msg = f'{path}: not valid JSON ({exc.msg} at line {exc.lineno})'
            raise AtlasError(msg) from None
        return cls.from_json(data, source=str(path))


def assemble(spec: AtlasSpec, results: Mapping[str, Sequence[AtlasPoint]],
             meta: Mapping[str, Any] | None = None) -> Atlas:
    """An Atlas from per-cell results keyed by Cell.key, in the spec's cell order."""
    pts: list[AtlasPoint] = []
    for cell in spec.cells():
        pts.extend(results[cell.key])
    return Atlas(spec=spec, points=tuple(pts), meta=dict(meta or {}))


def beta_range(points: Iterable[AtlasPoint]) -> tuple[float, float] | None:
    """(min, max) landing angle of the given points, or None."""
    betas = [p.beta for p in points]
    if not betas:
        return None
    return float(np.min(betas)), float(np.max(betas))
