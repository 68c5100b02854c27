"""The whole graph runs the robot: simulator + tripod gait + planner + recorder, 4.5 s of sim time.

Issue 6's running test through the nodes: the body moves forward at about the planned speed,
does not fall, and the recorded JointState, Odometry and WrenchStamped rates match the
configured ones within 1 %.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = [pytest.mark.ros, pytest.mark.slow]

REPO = Path(__file__).resolve().parents[2]
CONFIG = REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml'
RATES = {'/joint_states': 500, '/odom': 250, '/force_plate_1/wrench': 1000, '/force_plate_2/wrench': 1000}


def test_robot_runs_forward_through_the_node_graph(tmp_path: Path, small_1m_atlas_file: Path) -> None:
    from rosbags.highlevel import AnyReader

    atlas = small_1m_atlas_file
    out = tmp_path / 'out'
    r = subprocess.run([str(Path(sys.prefix) / 'bin' / 'tdrslip'), 'experiment', 'run', str(CONFIG),
                        '--runs', '1', '--out', str(out), '-p', f'planner:atlas:={atlas}'],
                       capture_output=True, text=True, timeout=600)
    record = json.loads((out / 'run_1' / 'run.json').read_text())
    assert r.returncode == 0 and record['status'] == 'ok', (record['reason'], r.stderr[-2000:])
    duration = record['sim_time_s']
    counts = dict.fromkeys(RATES, 0)
    odom: list[tuple[float, float]] = []
    with AnyReader([out / 'run_1' / 'bag']) as reader:
        conns = [c for c in reader.connections if c.topic in RATES]
        for conn, _, raw in reader.messages(connections=conns):
            counts[conn.topic] += 1
            if conn.topic == '/odom':
                msg = reader.deserialize(raw, conn.msgtype)
                stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
                odom.append((stamp, msg.pose.pose.position.x))
    for topic, rate in RATES.items():
        expected = rate * duration + 1  # t = 0 included
        assert abs(counts[topic] - expected) <= 0.01 * expected, (topic, counts[topic], expected)
    t, x = np.array(odom).T
    # After the 0.5 s delay and the 2 s start-up ramp the robot runs: over the last 1.5 s its
    # average forward speed is within 30 % of the planned 2.0 m/s.
    late = t >= duration - 1.5
    speed = (x[late][-1] - x[late][0]) / (t[late][-1] - t[late][0])
    assert 1.4 < speed < 2.6, speed
    assert x[-1] > 2.0
