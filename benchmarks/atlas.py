"""Atlas sweep time: the compiled evaluator against the plain scipy per-state loop.

Runs the same fixed-point search (two-step seeding, Newton, eq. (13) stability) on a
sub-grid twice in this process - once with the compiled batched evaluator, once with every
return-map evaluation done by scipy solve_ivp(DOP853, rtol 1e-10) one state at a time -
prints the ratio, and extrapolates both to the full default atlas; then times the full
default atlas itself (local worker processes). Goal: full default atlas < 120 s on 2 cores.

    .venv/bin/python benchmarks/atlas.py [--skip-full] [--workers N]
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

import tdrslip_core.maps.return_map as rm
from tdrslip_core.maps.atlas import AtlasSpec, Cell, compute_cell
from tdrslip_core.model.stride import simulate_stride
from tdrslip_ros.orchestration.sweep import run_sweep


def scipy_evaluate_map(params: Any, beta: Any, v: Any, alpha: Any, **_: Any) -> rm.MapValues:
    """evaluate_map with a plain per-state scipy loop (same outputs the search uses)."""
    from tdrslip_core.model import kernel as K

    b, vv, aa = np.broadcast_arrays(np.asarray(beta, float), np.asarray(v, float), np.asarray(alpha, float))
    shape = b.shape
    flat = [x.ravel() for x in (b, vv, aa)]
    rows = np.full((flat[0].size, K.NOUT), np.nan)
    plist = params if isinstance(params, list) else [params] * flat[0].size
    for i in range(flat[0].size):
        r = simulate_stride(plist[i], float(flat[0][i]), float(flat[1][i]), float(flat[2][i]), samples=0,
                            rtol=1e-10, atol=1e-12, method='reference')
        code = 0 if r.ok else 1
        rows[i, [K.O_STATUS, K.O_V, K.O_ALPHA, K.O_T_STANCE, K.O_T_FLIGHT, K.O_X, K.O_XD, K.O_X_TD]] = (
            code, r.next_v, r.next_alpha, r.stance_time, r.flight_time, r.liftoff.x, r.liftoff.xdot,
            r.x_touchdown)
    ok = rows[:, K.O_STATUS] == K.OK
    return rm.MapValues(v=rows[:, K.O_V].reshape(shape), alpha=rows[:, K.O_ALPHA].reshape(shape),
                        ok=ok.reshape(shape), rows=rows.reshape((*shape, K.NOUT)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--skip-full', action='store_true', help='do not time the full default atlas')
    ap.add_argument('--workers', type=int, default=None)
    args = ap.parse_args()
    full = AtlasSpec()
    sub = AtlasSpec(c_values=(1.0,), tau_values=(0.3,), beta_values=(math.radians(80.0),), rslip_v_values=())
    cell = Cell('tdr', 1.0, 0.3, None)
    compute_cell(sub, cell)  # compile / load the cache
    t0 = time.perf_counter()
    fast = compute_cell(sub, cell)
    t_fast = time.perf_counter() - t0
    original = rm.evaluate_map
    rm.evaluate_map = scipy_evaluate_map  # type: ignore[assignment]
    try:
        t0 = time.perf_counter()
        slow = compute_cell(sub, cell)
        t_slow = time.perf_counter() - t0
    finally:
        rm.evaluate_map = original
    same = len(fast) == len(slow) and all(abs(a.v - b.v) < 1e-7 and abs(a.alpha - b.alpha) < 1e-7
                                          for a, b in zip(fast, slow, strict=False))
    n_tdr_beta = sum(1 for c in full.cells() if c.kind == 'tdr') * len(full.beta_values)
    print(f'sub-grid: one TDR-SLIP landing angle (c=1, tau=0.3, beta=80 deg): '
          f'{len(fast)} fixed point(s), same with scipy: {same}')
    print(f'  compiled evaluator      : {t_fast:8.3f} s')
    print(f'  scipy per-state loop    : {t_slow:8.3f} s')
    print(f'  ratio                   : {t_slow / t_fast:8.1f}')
    print(f'extrapolated to the default atlas TDR-SLIP part ({n_tdr_beta} landing-angle searches, 1 core): '
          f'compiled {t_fast * n_tdr_beta:.0f} s, scipy {t_slow * n_tdr_beta / 3600:.1f} h')
    if args.skip_full:
        return
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        atlas = run_sweep(full, Path(tmp) / 'atlas.json', workers=args.workers)
        t_full = time.perf_counter() - t0
    print(f'full default atlas: {len(full.cells())} cells, {len(atlas.points)} fixed points, '
          f'{t_full:.1f} s wall ({atlas.meta.get("scheduler")})   (goal < 120 s)')


if __name__ == '__main__':
    main()
