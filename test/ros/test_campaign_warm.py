"""The campaign's fast path (nodes forked from a zygote, planners sharing their atlas index) records
the bags a fresh graph records, and a failed run does not poison the next one.

One real campaign of 2 runs (real node processes over Fast DDS, the real simulator, a real small
atlas): first a copy of tdr_1m_2p0mps whose planner is asked for 50 m/s (it refuses and exits 2 at
start-up, after sharing its index: a failed run), then tdr_1m_2p0mps itself, whose planner loads
that index. Then the same run of tdr_1m_2p0mps on a fresh graph (every node from its executable, the
planner indexing afresh), and its bag compared with benchmarks/bag_identity.py.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any

from campaign_configs import infeasible_config

from tdrslip_ros.orchestration.campaign import run_campaign
from tdrslip_ros.orchestration.experiment import load_experiment, run_once, with_params

REPO = Path(__file__).resolve().parents[2]
EXPERIMENTS = REPO / 'config' / 'experiments'
EXP = 'tdr_1m_2p0mps'
DURATION = '1.5'
sys.path.insert(0, str(REPO / 'benchmarks'))

from bag_identity import _mcap_contents, compare_bag_dirs  # noqa: E402


def record(run_dir: Path) -> dict[str, Any]:
    data = json.loads((run_dir / 'run.json').read_text())
    assert isinstance(data, dict)
    return data


def assert_gone(rec: dict[str, Any]) -> None:
    assert set(rec['pids']) == set(rec['exit_codes']) and rec['pids']
    for exe, pid in rec['pids'].items():
        assert rec['exit_codes'][exe] is not None, exe
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            continue
        raise AssertionError(f'{exe} (pid {pid}) is still running')


def only_recorder_drops(a: Path, b: Path) -> list[str]:
    """For bags that DIFFER: the topics whose messages are not one an ordered subset of the other's
    (a loaded machine's recorder may drop a few sensor messages, test_experiment allows it; anything
    else, a message that differs or is in one bag only, is a difference here)."""
    ma, mb = (_mcap_contents(next(p.glob('*.mcap')))['messages'] for p in (a, b))
    bad = []
    for topic in sorted(set(ma) | set(mb)):
        if topic in ('/tf', '/tf_static', '/diagnostics', '/plan/trajectory'):
            continue  # derived or wall-clock fields: compared by bag_identity when the counts agree
        short, long = sorted(([m[2] for m in ma.get(topic, [])], [m[2] for m in mb.get(topic, [])]), key=len)
        it = iter(long)
        if not all(any(x == y for y in it) for x in short) or len(short) < 0.9 * len(long):
            bad.append(topic)
    return bad


def test_warm_campaign_bags_equal_a_fresh_graphs_and_a_failed_run_does_not_poison_the_next(
        tmp_path: Path, small_1m_atlas_file: Path) -> None:
    lines: list[str] = []
    out = tmp_path / 'warm'
    params = [f'experiment:duration_s:={DURATION}']
    good_file = EXPERIMENTS / f'{EXP}.yaml'
    result = run_campaign([infeasible_config(good_file, tmp_path), good_file], out, runs=1,
                          atlas=small_1m_atlas_file, params=params, progress=lines.append)
    assert [o.experiment for o in result.outcomes] == ['infeasible_50mps', EXP], lines

    bad = record(out / 'infeasible_50mps' / 'run_1')
    assert bad['status'] == 'failed' and bad['failure'] == 'node_died', bad
    assert bad['failed_node'] == 'planner_node' and bad['exit_codes']['planner_node'] == 2, bad
    assert '50' in bad['reason']  # the planner's own refusal, from its log
    assert bad['campaign']['graph'] == 'warm'
    assert_gone(bad)

    good = record(out / EXP / 'run_1')
    assert good['campaign']['graph'] == 'warm'
    assert_gone(good)
    # The failed run's planner shared its index; this run's planner loaded it instead of indexing.
    planner_log = (out / EXP / 'run_1' / 'planner_node.log').read_text()
    assert 'atlas index from ' in planner_log and 'atlas indexed by damper' not in planner_log, planner_log
    shared = Path(planner_log.split('atlas index from ', 1)[1].split(' in ', 1)[0])
    assert not shared.parent.exists()  # the campaign's private index directory is gone with it

    fresh_cfg = with_params(load_experiment(EXPERIMENTS / f'{EXP}.yaml'),
                            [f'planner:atlas:={small_1m_atlas_file.resolve()}', *params])
    fresh = run_once(fresh_cfg, 1, tmp_path / 'fresh', progress=lines.append)
    assert 'atlas indexed by damper' in (tmp_path / 'fresh' / 'run_1' / 'planner_node.log').read_text()
    assert fresh.status == good['status'] and fresh.end_reason == good['end_reason'], (fresh, good)
    assert fresh.plan == good['plan']  # the same plan from the loaded index as from a fresh one
    a, b = out / EXP / 'run_1' / 'bag', tmp_path / 'fresh' / 'run_1' / 'bag'
    verdict, notes = compare_bag_dirs(a, b)
    if verdict == 'DIFFER':  # tolerated only if every difference is a message the recorder dropped
        assert not only_recorder_drops(a, b), notes
        assert not [n for n in notes if 'data differs' in n], notes
    else:
        assert verdict in ('IDENTICAL', 'EQUIVALENT'), notes
