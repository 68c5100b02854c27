"""Compiled kernel before and after a change, in one process: stride_batch throughput and
whether the rows are bit-identical (tau_rise = 0 states; the kernel of another tree has its
own parameter row, whose first 6 columns are today's).

    git archive <commit> tdrslip_core | tar -x -C /tmp/old
    .venv/bin/python benchmarks/kernel_ab.py /tmp/old [--states N] [--repeat R]
"""

from __future__ import annotations

import argparse
import importlib.util
import time
from pathlib import Path

import numpy as np

from tdrslip_core.model import kernel as NEW
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import params_row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('old_tree', help='directory holding the other tdrslip_core/')
    ap.add_argument('--states', type=int, default=3000)
    ap.add_argument('--repeat', type=int, default=7)
    args = ap.parse_args()
    # The kernel's place in the other tree: tdrslip_core/model/kernel.py, or _kernel.py before issue 14.
    where = [Path(args.old_tree, 'tdrslip_core', *p) for p in (('model', 'kernel.py'), ('_kernel.py',))]
    path = next((p for p in where if p.is_file()), where[0])
    spec = importlib.util.spec_from_file_location('old_kernel', path)
    assert spec is not None and spec.loader is not None
    old = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(old)
    rng = np.random.default_rng(1)
    n = args.states
    models = [ModelParams(k=5.0, c=1.0, tau=0.3), ModelParams(k=10.0, c=0.5, tau=0.6),
              ModelParams(k=5.0, c=0.0, tau=0.0)]
    which = rng.integers(0, len(models), n)
    beta = np.radians(rng.uniform(70.0, 88.0, n))
    v = rng.uniform(0.8, 3.0, n)
    alpha = np.radians(rng.uniform(2.0, 30.0, n))
    p_new = np.stack([params_row(models[i]) for i in which])
    p_old = np.ascontiguousarray(p_new[:, :old.P_Q + 1])
    args_ = (beta, v, alpha, 1e-11, 1e-13, 5.0)
    rows_old = old.stride_batch(p_old, *args_)
    rows_new = NEW.stride_batch(p_new, *args_)
    print(f'rows bit-identical: {np.array_equal(rows_old, rows_new, equal_nan=True)}')
    times: dict[str, list[float]] = {'old': [], 'new': []}
    for rep in range(args.repeat):  # alternate, so load changes hit both
        order = [('old', old, p_old), ('new', NEW, p_new)]
        for name, k, p in (order if rep % 2 == 0 else order[::-1]):
            t0 = time.perf_counter()
            k.stride_batch(p, *args_)
            times[name].append(time.perf_counter() - t0)
    for name, ts in times.items():
        print(f'{name}: median {n / np.median(ts):8.0f} evaluations/s, best {n / min(ts):8.0f}')
    print(f'new / old time: median {np.median(times["new"]) / np.median(times["old"]):.3f}, '
          f'best {min(times["new"]) / min(times["old"]):.3f}')


if __name__ == '__main__':
    main()
