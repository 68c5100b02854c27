"""Per-robot atlas cache: the planner's atlas when it is given none.

An atlas depends on the robot only through its dimensionless model (l, r, phi0, k; the damping
and torque are swept). The cache holds one atlas per model, the default sweep (``AtlasSpec``'s
grids, tau_rise 0: the planner continues it to any tau_rise), at

    $TDRSLIP_ATLAS_CACHE, else $XDG_CACHE_HOME/tdrslip_hexapod, else ~/.cache/tdrslip_hexapod

named ``atlas-<key>.json``, key = the first 16 hex digits of the SHA-256 of the spec's JSON (so
another grid or format version is another file). It is built by ``tdrslip_core.sweep.run_sweep``
(resumable: an interrupted build continues from its journal beside the file). Run as
``python -m tdrslip_core.atlas_cache OUT L R PHI0 K`` it builds one (the planner starts it so).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import signal
import sys
from pathlib import Path

from tdrslip_core.atlas import Atlas, AtlasError, AtlasSpec
from tdrslip_core.params import ModelParams

CACHE_ENV = 'TDRSLIP_ATLAS_CACHE'
CACHE_SUBDIR = 'tdrslip_hexapod'
#: The dimensionless parameters that make an atlas one robot's.
MODEL_KEYS = ('l', 'r', 'phi0', 'k')


def cache_dir() -> Path:
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    base = os.environ.get('XDG_CACHE_HOME') or str(Path.home() / '.cache')
    return Path(base) / CACHE_SUBDIR


def robot_spec(model: ModelParams) -> AtlasSpec:
    """The default sweep for the robot whose dimensionless model is ``model``."""
    return AtlasSpec(l=model.l, r=model.r, phi0=model.phi0, k=model.k)


def cache_path(spec: AtlasSpec) -> Path:
    text = json.dumps(spec.to_json(), sort_keys=True, separators=(',', ':'))
    return cache_dir() / f'atlas-{hashlib.sha256(text.encode()).hexdigest()[:16]}.json'


def matches(atlas: Atlas, model: ModelParams) -> list[str]:
    """The names of MODEL_KEYS where the atlas was made for another model (empty: it fits)."""
    return [name for name in MODEL_KEYS
            if not math.isclose(getattr(atlas.spec, name), getattr(model, name), rel_tol=1e-9)]


def load_cached(model: ModelParams) -> tuple[Atlas | None, Path]:
    """The cached atlas of ``model`` (None when there is none yet) and its path. A file that
    cannot be read or was made for another model raises AtlasError naming it."""
    path = cache_path(robot_spec(model))
    if not path.exists():
        return None, path
    atlas = Atlas.load(path)
    bad = matches(atlas, model)
    if bad:
        msg = f'{path}: cached atlas made for another robot ({", ".join(bad)} differ); delete it'
        raise AtlasError(msg)
    return atlas, path


def build(out: Path, spec: AtlasSpec) -> Atlas:
    from tdrslip_core.sweep import run_sweep

    out.parent.mkdir(parents=True, exist_ok=True)
    return run_sweep(spec, out)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 5:
        print('usage: python -m tdrslip_core.atlas_cache OUT L R PHI0 K', file=sys.stderr)
        return 2
    l, r, phi0, k = (float(x) for x in args[1:])
    if os.getpgrp() == os.getpid():
        # Started in a session of its own (as the planner does): SIGTERM ends the worker processes
        # too, which would otherwise outlive it. The journal keeps every finished cell.
        signal.signal(signal.SIGTERM, lambda signum, frame: os.killpg(0, signal.SIGKILL))
    build(Path(args[0]), AtlasSpec(l=l, r=r, phi0=phi0, k=k))
    return 0


if __name__ == '__main__':
    sys.exit(main())
