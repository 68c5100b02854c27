"""The anchor model's identification runs on the planner's candidates, and what the criteria plan with it.

    .venv/bin/python benchmarks/anchor_candidates.py config/anchor.yaml [--atlas results/atlas.json]
                     [--before OLD_ANCHOR_FILE]

Prints, per leg setting: the ratio designs tried with their leave-one-out s.d. and the chosen one;
per requested speed of the six experiments: every candidate's measured speed ratio (mean +- s.d.
over its seeded runs: the open-loop error of running that plan uncorrected) against the model's
prediction (+- its standard error). With --atlas: the anchor_similar_ics plan of each experiment
under this file (and under --before), with its identification runs' measured ratio.
"""

from __future__ import annotations

import argparse
import math
import re
from collections import defaultdict
from pathlib import Path

import numpy as np

EXPERIMENTS = (('none', 1.5), ('none', 2.0), ('1M', 1.5), ('1M', 2.0), ('500k', 1.5), ('500k', 2.0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('anchor', type=Path)
    ap.add_argument('--atlas', type=Path, default=None)
    ap.add_argument('--before', type=Path, default=None)
    a = ap.parse_args()
    from tdrslip_ros.cli.anchor import load_model

    models = load_model(a.anchor)
    runs: dict[tuple[str, float, str], list] = defaultdict(list)
    for s in models.models['*'].samples:
        m = re.match(r'(\S+) v (\S+) (tau~\S+ beta \S+ deg)', s.label)
        if m:
            runs[(m.group(1), float(m.group(2)), m.group(3))].append(s)
    for key, m in models.models.items():
        tried = ', '.join(f'{k or "const"} {v:.4f}' for k, v in m.ratio_loo_sd.items())
        n = m.runs if key == '*' else sum(s.usable for s in m.samples)
        print(f'{key}: {n} usable runs; rho = {m.ratio_text()}; residual sd {m.ratio_sd:.4f}; '
              f'leave-one-out sd: {tried}')
    print()
    print('| setting | request m/s | candidate | T ms | runs | measured rho (mean +- sd) | '
          'predicted rho +- s.e. |')
    print('|---|---|---|---|---|---|---|')
    for d, v in EXPERIMENTS:
        model = models.for_setting(d)
        for (dd, vv, cand), ss in sorted(runs.items()):
            if dd != d or abs(vv - v) > 1e-9:
                continue
            ok = [s for s in ss if s.usable]
            r = np.array([s.speed_ratio for s in ok])
            s0 = ss[0]
            p = model.predict(s0.stance_s, s0.flight_s, s0.template_speed, beta_deg=s0.beta_deg or math.nan,
                              tau=s0.tau if s0.tau is not None else math.nan)
            meas = f'{r.mean():.3f} +- {r.std(ddof=1) if r.size > 1 else 0:.3f}' if r.size else 'fell'
            print(f'| {d} | {v:g} | {cand} | {(s0.stance_s + s0.flight_s) * 1e3:.0f} | {len(ok)}/{len(ss)} '
                  f'| {meas} | {p.speed_ratio:.3f} +- {p.speed_ratio_se:.3f} |')
    if a.atlas is None:
        return
    from hexapod_sim_node.robot_model import load_robot_config
    from tdrslip_core.maps.atlas import Atlas
    from tdrslip_core.planning.planner_index import PlannerIndex
    from tdrslip_ros.cli.plan import robot_limits, robot_params

    robot = load_robot_config()
    limits = robot_limits(leg=robot, hip_speed_limit=robot.hip_speed_limit,
                          hip_torque_limit=robot.hip_torque_limit, friction=robot.friction,
                          ground_friction=1.0)
    index = PlannerIndex(robot_params(robot, c_t=0.0, tau=0.0), Atlas.load(a.atlas), limits=limits)
    print()
    print('| experiment | criterion\'s file | template m/s | beta deg | tau~ | T ms | plan FF | '
          'rho predicted by the first file +- s.e. (applied) | goal ratio | '
          'identification runs: measured rho |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for d, v in EXPERIMENTS:
        for path in [p for p in (a.before, a.anchor) if p is not None]:
            plan = index.plan(v, d, 'anchor_similar_ics', anchor=load_model(path))
            fp = plan.fixed_point
            sc = plan.anchor
            beta = math.degrees(fp.beta)
            p = models.for_setting(d).predict(plan.stance_s, plan.flight_s, plan.average_speed_mps,
                                              beta_deg=beta, tau=fp.params.tau)
            near = [s for (dd, vv, cand), ss in runs.items() if dd == d
                    and abs(vv - plan.average_speed_mps) < 1e-3
                    and abs(float(cand.split()[2]) - beta) < 0.06 for s in ss if s.usable]
            r = np.array([s.speed_ratio for s in near])
            meas = f'{r.mean():.3f} +- {r.std(ddof=1):.3f} ({r.size})' if r.size > 1 else '-'
            print(f'| {d} {v:g} | {path} | {plan.average_speed_mps:.3f} | {beta:.2f} | {fp.params.tau:.3f} | '
                  f'{plan.period_s * 1e3:.1f} | '
                  f'{plan.flight_s / plan.period_s:.3f} | {p.speed_ratio:.3f} +- {p.speed_ratio_se:.3f} '
                  f'({p.significant_ratio:.3f}) | {sc.goal_ratio if sc else math.nan:.2f} | {meas} |')


if __name__ == '__main__':
    main()
