"""Write test/support/data/tau_rise0_reference.json: strides, sampled stances and fixed points of the
model as computed BEFORE the torque profile existed (run once at commit 96f9a85).

test_core_torque_profile.py checks that tau_rise = 0 reproduces every value bit for bit.
Rerunning this script on a later commit would only re-record that commit's values: do not,
unless a deliberate change of the numerics is being recorded.

    .venv/bin/python test/support/data/make_tau_rise0_reference.py
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from tdrslip_core.maps.return_map import evaluate_map, find_fixed_points
from tdrslip_core.model import kernel as K
from tdrslip_core.model.params import ModelParams
from tdrslip_core.model.stride import simulate_stride

OUT = Path(__file__).with_name('tau_rise0_reference.json')


def _models() -> list[dict[str, float]]:
    return [dict(k=5.0, c=1.0, tau=0.3), dict(k=5.0, c=0.25, tau=0.3), dict(k=5.0, c=0.0, tau=0.0),
            dict(k=12.0, c=0.5, tau=0.8), dict(k=5.2, c=1.1, tau=0.6)]


def _states() -> list[tuple[dict[str, float], float, float, float]]:
    rng = np.random.default_rng(20261215)
    out = []
    for m in _models():
        for _ in range(8):
            out.append((m, math.radians(float(rng.uniform(70, 90))), float(rng.uniform(1.0, 3.0)),
                        math.radians(float(rng.uniform(3, 30)))))
    return out


def _stride_doc(r: object) -> dict[str, object]:
    keys = ('ok', 'reason', 'next_v', 'next_alpha', 'stance_time', 'flight_time', 'work_tau',
            'dissipated', 'dropped_at_reset', 'energy_touchdown', 'energy_liftoff', 'peak_friction',
            'reverse_rotation', 'x_touchdown')
    d: dict[str, object] = {k: getattr(r, k) for k in keys}
    d['liftoff'] = list(vars(r.liftoff).values())  # type: ignore[attr-defined]
    st = r.stance  # type: ignore[attr-defined]
    d['stance'] = None if st is None else {k: v for k, v in st.as_dict().items()}
    return d


def main() -> None:
    strides = []
    for m, b, v, a in _states():
        p = ModelParams(**m)
        doc = {'model': m, 'beta': b, 'v': v, 'alpha': a}
        for method in ('compiled', 'reference'):
            doc[method] = _stride_doc(simulate_stride(p, b, v, a, samples=11, method=method))
        strides.append(doc)
    st = _states()
    rows = evaluate_map([ModelParams(**m) for m, *_ in st], np.array([s[1] for s in st]),
                        np.array([s[2] for s in st]), np.array([s[3] for s in st])).rows
    fixed = []
    for m, betas, vv in ((dict(k=5.0, c=1.0, tau=0.3), [80.0, 82.5], None),
                         (dict(k=5.0, c=0.25, tau=0.3), [85.0], None),
                         (dict(k=5.0, c=0.0, tau=0.0), [80.0], [1.67])):
        fps = find_fixed_points(ModelParams(**m), [math.radians(b) for b in betas], v_values=vv)
        fixed.append({'model': m, 'beta_deg': betas, 'v_values': vv, 'fixed_points': [
            {'beta': fp.beta, 'v': fp.v, 'alpha': fp.alpha, 'residual': fp.residual,
             'eigenvalues': [[e.real, e.imag] for e in fp.eigenvalues], 'stability': fp.stability,
             'period': fp.period, 'average_speed': fp.average_speed,
             'peak_friction': fp.peak_friction} for fp in fps]})
    doc = {'nout': K.NOUT, 'strides': strides, 'batch_rows': rows.tolist(), 'fixed': fixed}
    OUT.write_text(json.dumps(doc) + '\n')
    print(f'{len(strides)} strides, {sum(len(f["fixed_points"]) for f in fixed)} fixed points -> {OUT}')


if __name__ == '__main__':
    main()
