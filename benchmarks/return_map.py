"""Return-map throughput: compiled batched evaluator vs a plain scipy solve_ivp loop.

Evaluates the same random touchdown states with
  (a) a per-state loop of scipy solve_ivp(DOP853, rtol 1e-10, atol 1e-12) with a terminal
      liftoff event (tdrslip_core.model.stride, method='reference'), and
  (b) tdrslip_core.maps.return_map.evaluate_map (numba DOP853, all states in one call),
in one process, and prints evaluations/s of both, their ratio and the largest difference
in (v', alpha') over states both integrators complete. Goal: ratio >= 100, diff <= 1e-7.

    .venv/bin/python benchmarks/return_map.py [--states N] [--seed S]
"""

from __future__ import annotations

import argparse
import math
import os
import time

import numpy as np

from tdrslip_core.maps.return_map import evaluate_map
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import DEFAULT_ATOL, DEFAULT_RTOL, simulate_stride


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--states', type=int, default=3000)
    ap.add_argument('--seed', type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    n = args.states
    models = [ModelParams(k=5.0, c=1.0, tau=0.3), ModelParams(k=10.0, c=0.5, tau=0.6),
              ModelParams(k=5.0, c=0.0, tau=0.0)]
    which = rng.integers(0, len(models), n)
    beta = np.radians(rng.uniform(70.0, 88.0, n))
    v = rng.uniform(0.8, 3.0, n)
    alpha = np.radians(rng.uniform(2.0, 30.0, n))
    params = [models[i] for i in which]

    evaluate_map(params[:4], beta[:4], v[:4], alpha[:4])  # compile / load the cache

    def timed(rtol: float, atol: float) -> tuple[object, float]:
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            res = evaluate_map(params, beta, v, alpha, rtol=rtol, atol=atol)
            times.append(time.perf_counter() - t0)
        return res, float(np.median(times))

    fast, t_fast = timed(DEFAULT_RTOL, DEFAULT_ATOL)  # the project's default tolerances
    fast10, t_fast10 = timed(1e-10, 1e-12)  # the baseline's tolerances

    t0 = time.perf_counter()
    ref_v = np.full(n, np.nan)
    ref_a = np.full(n, np.nan)
    ref_ok = np.zeros(n, dtype=bool)
    for i in range(n):
        r = simulate_stride(params[i], float(beta[i]), float(v[i]), float(alpha[i]), samples=0,
                            rtol=1e-10, atol=1e-12, method='reference')
        ref_ok[i], ref_v[i], ref_a[i] = r.ok, r.next_v, r.next_alpha
    t_ref = time.perf_counter() - t0

    print(f'states: {n}; threads: numba {os.environ.get("NUMBA_NUM_THREADS", "default")}, '
          f'cores {os.cpu_count()}')
    print(f'(a)  scipy solve_ivp DOP853 loop, rtol 1e-10    : {n / t_ref:9.0f} evaluations/s')
    for label, res, t in ((f'(b)  compiled batch, rtol {DEFAULT_RTOL:.0e} (default)', fast, t_fast),
                          ('(b2) compiled batch, rtol 1e-10 (matched)', fast10, t_fast10)):
        both = ref_ok & res.ok  # type: ignore[attr-defined]
        dv = np.abs(res.v[both] - ref_v[both])  # type: ignore[attr-defined]
        da = np.abs(res.alpha[both] - ref_a[both])  # type: ignore[attr-defined]
        same = np.count_nonzero(ref_ok == res.ok)  # type: ignore[attr-defined]
        print(f'{label} : {n / t:9.0f} evaluations/s   ratio to (a): {t_ref / t:6.1f} (goal >= 100)')
        print(f"     same outcome {same}/{n}; largest difference |dv'| {dv.max():.2e}, "
              f"|dalpha'| {da.max():.2e} rad ({math.degrees(da.max()):.2e} deg) (goal <= 1e-7)")


if __name__ == '__main__':
    main()
