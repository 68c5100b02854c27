"""tdrslip campaign run: a tiny real campaign (real node processes over Fast DDS, the real simulator,
a real small atlas, bags read back), resumed, forced, interrupted, with a failing experiment.

The tiny campaign is one paper experiment (tdr_1m_2p0mps, 1 run, 1.5 s of sim time) plus a copy
of it whose planner is asked for an infeasible speed (it exits 2 at start-up: a failed run).
A robot that falls in the short run is a failed run with its reason, not a test failure.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from campaign_configs import infeasible_config

from tdrslip_ros.orchestration.campaign import DEFAULT_RUNS, finished, plan_runs, salvage_bag, summary_table
from tdrslip_ros.orchestration.experiment import ExperimentConfigError, load_experiment

REPO = Path(__file__).resolve().parents[2]
EXPERIMENTS = REPO / 'config' / 'experiments'
BIN = Path(sys.prefix) / 'bin'
EXP = 'tdr_1m_2p0mps'
DURATION = '1.5'


@pytest.fixture(scope='module')
def atlas_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small atlas at the experiment's damper (1M ~ c 1.0) in which 2.0 m/s is plannable."""
    from tdrslip_core.maps.atlas import Atlas, AtlasSpec
    from tdrslip_core.model.params import RobotParams
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.orchestration.sweep import run_sweep

    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.8, 0.9),
                     beta_values=tuple(math.radians(b) for b in range(86, 90)), rslip_v_values=(1.6,))
    out = tmp_path_factory.mktemp('campaign_atlas') / 'atlas.json'
    run_sweep(spec, out, workers=1)
    plan = plan_running(RobotParams(), 2.0, '1M', atlas=Atlas.load(out))
    assert plan.ok, plan.reason
    return out


def campaign(out: Path, atlas: Path, *configs: Path, extra: tuple[str, ...] = (),
             duration: str = DURATION) -> list[str]:
    return [str(BIN / 'tdrslip'), 'campaign', 'run', *map(str, configs), '--runs', '1', '--out', str(out),
            '--atlas', str(atlas), '-p', f'experiment:duration_s:={duration}', *extra]


def run(cmd: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, capture_output=True, text=True, timeout=400)


def record(out: Path, exp: str) -> dict[str, Any]:
    data = json.loads((out / exp / 'run_1' / 'run.json').read_text())
    assert isinstance(data, dict)
    return data


def assert_processes_gone(rec: dict[str, Any]) -> None:
    assert rec['pids'] and set(rec['pids']) == set(rec['exit_codes'])
    for exe, pid in rec['pids'].items():
        assert rec['exit_codes'][exe] is not None, f'{exe} has no exit code'
        try:
            cmdline = Path(f'/proc/{pid}/cmdline').read_bytes()
        except FileNotFoundError:
            continue
        assert exe.encode() not in cmdline, f'{exe} (pid {pid}) is still running'


def sigint_when(cmd: list[str], ready: Callable[[], bool], *, timeout_s: float,
                settle_s: float = 0.0) -> tuple[subprocess.Popen[str], str]:
    """Start `cmd`, SIGINT it settle_s after `ready()` holds (which must within timeout_s, the
    process still running); the process once it ended, and its stderr."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + timeout_s
        while not ready():
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.2)
        time.sleep(settle_s)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return proc, err


def test_schedule_and_finished_runs(tmp_path: Path) -> None:
    configs = [load_experiment(EXPERIMENTS / f'{n}.yaml') for n in ('rslip_1p5mps', EXP)]
    default = plan_runs(configs, None)
    assert DEFAULT_RUNS == 3 and [(c.name, k, n) for c, k, n in default] == [
        ('rslip_1p5mps', 1, 3), (EXP, 1, 3), ('rslip_1p5mps', 2, 3), (EXP, 2, 3), ('rslip_1p5mps', 3, 3),
        (EXP, 3, 3)]
    assert len(plan_runs(configs, None, all_runs=True)) == 10
    assert len(plan_runs(configs, 4)) == 8
    with pytest.raises(ExperimentConfigError, match='--runs'):
        plan_runs(configs, 0)
    with pytest.raises(ExperimentConfigError, match=r'experiment\.seeds'):
        plan_runs(configs, 6)
    with pytest.raises(ExperimentConfigError, match='twice'):
        plan_runs(configs + configs[:1], 1)
    assert finished({'status': 'ok'}) and finished({'status': 'failed', 'failure': 'sim_fault'})
    assert not finished({'status': 'failed', 'failure': 'interrupted'}) and not finished(None)
    table = summary_table({EXP: {'requested_speed_mps': 2.0, 'average_speed_mps': 1.8,
                                 'flight_fraction': {'mean': 0.37, 'std': 0.02}, 'pitch_amplitude_deg': 3.1,
                                 'vertical_force_over_weight': 1.01}}, {EXP: (2, 1)})
    assert '2/1' in table and '37.0 +- 2.0' in table and '1.80' in table
    # bad requests: one line, exit 2
    r = run([str(BIN / 'tdrslip'), 'campaign', 'run', str(tmp_path / 'nope.yaml'), '--out', str(tmp_path)])
    assert r.returncode == 2 and 'nope.yaml' in r.stderr.strip().splitlines()[-1]
    r = run([str(BIN / 'tdrslip'), 'campaign', 'run', str(EXPERIMENTS / f'{EXP}.yaml'),
             '--out', str(tmp_path), '--atlas', str(tmp_path / 'missing_atlas.json')])
    assert r.returncode == 2 and 'missing_atlas.json' in r.stderr


@pytest.mark.ros
@pytest.mark.slow
def test_tiny_campaign_resume_force_interrupt(tmp_path: Path, atlas_file: Path) -> None:
    from rosbags.highlevel import AnyReader

    out = tmp_path / 'campaign'
    bad = infeasible_config(EXPERIMENTS / f'{EXP}.yaml', tmp_path)
    good = EXPERIMENTS / f'{EXP}.yaml'

    # 1. The failing experiment first: it is recorded and the campaign goes on to the next one.
    r = run(campaign(out, atlas_file, bad, good))
    failed, rec = record(out, 'infeasible_50mps'), record(out, EXP)
    assert failed['status'] == 'failed' and failed['failure'] == 'node_died', failed
    assert failed['failed_node'] == 'planner_node' and 'speed' in failed['reason']
    assert rec['status'] in ('ok', 'failed') and rec['failure'] in (None, 'sim_fault'), rec
    assert r.returncode == 3, r.stderr  # some runs failed, all recorded (documented exit status)
    assert_processes_gone(failed)
    assert_processes_gone(rec)
    assert '[1/2] infeasible_50mps run 1/1: failed (node_died: planner_node exited with code 2' in r.stderr
    assert f'[2/2] {EXP} run 1/1: {rec["status"]}' in r.stderr
    assert rec['plan']['speed_mps'] == '2.0' and rec['plan']['damper'] == '1M'
    bag = out / EXP / 'run_1' / 'bag'
    assert (bag / 'metadata.yaml').is_file()
    with AnyReader([bag]) as reader:
        topics = {c.topic for c in reader.connections}
        assert {'/odom', '/force_plate_1/wrench', '/plan/summary'} <= topics
        assert sum(1 for c in reader.connections if c.topic == '/odom' for _ in reader.messages([c])) > 100
    # The analysis ran over both experiment folders; the table names both with their run counts.
    summary = json.loads((out / 'analysis' / 'summary.json').read_text())['experiments']
    assert EXP in summary
    assert summary[EXP]['runs_ok'] + summary[EXP]['runs_failed'] == 1
    table = {line.split()[0]: line.split()[1] for line in r.stdout.splitlines() if line.strip()[:1].isalpha()}
    assert table.get('infeasible_50mps') == '0/1'
    assert table.get(EXP) == ('1/0' if rec['status'] == 'ok' else '0/1')
    assert 'fig8_strides.png' in r.stdout and str(out) in r.stdout

    # 2. Again: both runs are finished, nothing is started, the files stay as they were.
    stamps = {e: (out / e / 'run_1' / 'run.json').stat().st_mtime_ns for e in ('infeasible_50mps', EXP)}
    r2 = run(campaign(out, atlas_file, bad, good, extra=('--no-analysis',)))
    assert r2.returncode == 3, r2.stderr
    assert r2.stderr.count(': skipped (') == 2, r2.stderr
    assert 'starting' not in (out / 'campaign.log').read_text().split('campaign: 2 runs')[-1]
    assert {e: (out / e / 'run_1' / 'run.json').stat().st_mtime_ns for e in stamps} == stamps
    assert record(out, EXP)['pids'] == rec['pids']

    # 3. --force reruns the finished run; Ctrl-C in the middle stops every node and keeps it resumable.
    # Paced at real time: unpaced, the short plan can end (leave the runway) before the run is seen up.
    paced = ('-p', 'hexapod_sim:real_time_factor:=1.0')
    cmd = campaign(out, atlas_file, good, extra=('--force', '--no-analysis', *paced), duration='60')
    log = out / 'campaign.log'

    # Until the forced campaign's own header is in the log, the split holds the first campaign's lines.
    def forced_run_up() -> bool:
        text = log.read_text()
        return '(force=True)' in text and 'all 4 nodes up' in text.split('(force=True)')[-1]

    proc, err = sigint_when(cmd, forced_run_up, timeout_s=120, settle_s=1.0)
    assert proc.returncode == 130, err
    assert 'interrupted' in err and 'run the same command again' in err
    interrupted = record(out, EXP)
    assert interrupted['status'] == 'failed' and interrupted['failure'] == 'interrupted'
    assert interrupted['pids'] != rec['pids']  # a new run was started
    assert_processes_gone(interrupted)
    assert (out / 'infeasible_50mps' / 'run_1' / 'run.json').stat().st_mtime_ns == stamps['infeasible_50mps']

    # 4. Without --force the interrupted run is not finished: it runs again, to a final status.
    r4 = run(campaign(out, atlas_file, good, extra=('--no-analysis',)))
    again = record(out, EXP)
    assert finished(again) and again['pids'] != interrupted['pids'], again
    assert r4.returncode == (0 if again['status'] == 'ok' else 3), r4.stderr
    assert f'[1/1] {EXP} run 1/1: {again["status"]}' in r4.stderr
    assert_processes_gone(again)

    # 5. A finished run made with other settings (here another -p) is not kept: it runs again.
    before = record(out, 'infeasible_50mps')
    r5 = run(campaign(out, atlas_file, bad, extra=('--no-analysis',), duration='1.6'))
    after = record(out, 'infeasible_50mps')
    assert r5.returncode == 3 and 'recorded with other settings' in r5.stderr, r5.stderr
    assert after['pids'] != before['pids'] and after['failure'] == 'node_died'
    assert after['campaign']['params'] == ['experiment:duration_s:=1.6']

    # 6. A bag left unclosed (recorder killed: no metadata.yaml, no footer) is salvaged in place.
    run_dir = tmp_path / 'killed' / 'run_1'
    shutil.copytree(out / EXP / 'run_1' / 'bag', run_dir / 'bag')
    (run_dir / 'bag' / 'metadata.yaml').unlink()
    mcap = next((run_dir / 'bag').glob('*.mcap'))
    os.truncate(mcap, mcap.stat().st_size * 2 // 3)
    report = salvage_bag(run_dir)
    assert report is not None and report['salvaged'] and report['messages'] > 0, report
    assert (run_dir / 'bag' / 'metadata.yaml').is_file()
    raw = run_dir / 'bag.partial'
    assert not list(raw.glob('*.mcap')) and list(raw.glob('*.mcap.partial'))
    with AnyReader([run_dir / 'bag']) as reader:
        assert sum(1 for _ in reader.messages()) == report['messages']
    assert salvage_bag(run_dir) is None  # complete now: left alone


@pytest.mark.ros
@pytest.mark.slow
def test_two_runs_at_once_interrupted_stop_both(tmp_path: Path, atlas_file: Path) -> None:
    """--jobs 2: after the first run (alone: it makes the planners' shared index), runs are made two
    at once; Ctrl-C while two are up stops both, records both as interrupted and leaves no node."""
    out = tmp_path / 'campaign'
    bad = infeasible_config(EXPERIMENTS / f'{EXP}.yaml', tmp_path)
    good = EXPERIMENTS / f'{EXP}.yaml'
    # Schedule: bad 1 (alone, fails at once), then good 1 and bad 2 at once, then good 2 beside good 1.
    cmd = [str(BIN / 'tdrslip'), 'campaign', 'run', str(bad), str(good), '--runs', '2', '--jobs', '2',
           '--out', str(out), '--atlas', str(atlas_file), '-p', 'experiment:duration_s:=60', '--no-analysis',
           '-p', 'hexapod_sim:real_time_factor:=1.0']  # paced: both still running when seen up
    log = out / 'campaign.log'

    def both_up() -> bool:
        text = log.read_text() if log.exists() else ''
        return all(f'{EXP} run {k} (seed {s}): all 4 nodes up' in text for k, s in ((1, 1), (2, 2)))

    proc, err = sigint_when(cmd, both_up, timeout_s=180)
    assert proc.returncode == 130, err
    for k in (1, 2):
        rec = json.loads((out / EXP / f'run_{k}' / 'run.json').read_text())
        assert rec['status'] == 'failed' and rec['failure'] == 'interrupted', rec
        assert_processes_gone(rec)
        assert f'{EXP} run {k}/2: interrupted' in err, err
    # The two ran at the same time, in domains of their own.
    recs = [json.loads((out / EXP / f'run_{k}' / 'run.json').read_text()) for k in (1, 2)]
    assert recs[0]['ros_domain_id'] != recs[1]['ros_domain_id']
    for name in ('run_1', 'run_2'):
        bad_run = json.loads((out / 'infeasible_50mps' / name / 'run.json').read_text())
        assert bad_run['failure'] == 'node_died', bad_run
