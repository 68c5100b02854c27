"""stride_feedback through the node graph (issue 15): simulator + gait + planner + recorder over DDS.

A forward push at t = 3 s (config/experiments/disturbances/push_forward.yaml): the gait node's
/gait/status, recorded in the bag, shows the stride after the push measured faster than the one
before it, and the next stride's beta and tau changed against it. The simulator reports the push on
/diagnostics.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = [pytest.mark.ros, pytest.mark.slow]

REPO = Path(__file__).resolve().parent.parent
CONFIG = REPO / 'config' / 'experiments' / 'disturbances' / 'push_forward.yaml'


def test_a_push_changes_the_next_strides_beta_and_tau(tmp_path: Path, small_1m_atlas_file: Path) -> None:
    from tdrslip_core.bag_reader import read_run

    out = tmp_path / 'out'
    r = subprocess.run([str(Path(sys.prefix) / 'bin' / 'tdrslip'), 'experiment', 'run', str(CONFIG),
                        '--runs', '1', '--out', str(out), '-p', f'planner:atlas:={small_1m_atlas_file}',
                        '-p', 'experiment:duration_s:=3.6', '-p', 'tripod_gait:control:=stride_feedback'],
                       capture_output=True, text=True, timeout=900)
    record = json.loads((out / 'run_1' / 'run.json').read_text())
    assert r.returncode == 0 and record['status'] == 'ok', (record['reason'], r.stderr[-2000:])
    run = read_run(out / 'run_1' / 'bag')
    assert run.sim_values['disturbance_push_time_s'] == '3.0'
    assert run.sim_values['push_steps_applied'] == '20'
    assert all(v['control'] == 'stride_feedback' for v in run.gait_status if 'control' in v)
    # One status per decision, and again (the same last decision) when the gait's phase changes.
    by_time = {v['feedback_t_s']: v for v in run.gait_status if 'feedback_t_s' in v}
    decisions = list(by_time.values())
    times = [float(t) for t in by_time]
    assert times == sorted(times) and len(times) >= 10
    before = [v for v in decisions if 2.6 < float(v['feedback_t_s']) <= 3.0]
    after = [v for v in decisions if 3.0 < float(v['feedback_t_s']) <= 3.4]
    assert before and after
    speed_before = float(before[-1]['feedback_speed_mps'])
    speed_after = max(float(v['feedback_speed_mps']) for v in after)
    assert speed_after > speed_before + 0.1  # 1 N s on 2.9 kg: +0.34 m/s
    # Faster than planned: less torque or a different landing angle for the next stride.
    fastest = max(after, key=lambda v: float(v['feedback_speed_mps']))
    changed = (abs(float(fastest['feedback_tau']) - float(before[-1]['feedback_tau'])) > 1e-3
               or abs(float(fastest['feedback_beta_deg']) - float(before[-1]['feedback_beta_deg'])) > 0.05)
    assert changed, (before[-1], fastest)
    assert all(math.isfinite(float(v['feedback_heading_offset_deg'])) for v in decisions)
