"""Issue 12 items 8-10: every bad request of the command line is one line on stderr and exit 2,
never a traceback, and no typo orders unbounded work. Real files, the real CLI entry point."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tdrslip_ros.cli import main

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.prefix) / 'bin'
MODEL = ['--c', '1', '--tau', '0.5', '--k', '5']


def one_line_error(capsys: pytest.CaptureFixture[str], argv: list[str], named: str) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and 'Traceback' not in err, err
    assert named in err, err
    return err


def test_fixed_points_out_not_writable(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    one_line_error(capsys, ['fixed-points', *MODEL, '--beta-deg', '85', '--out', '/proc/nope/x.json',
                            '--no-progress'], '/proc/nope/x.json')
    one_line_error(capsys, ['fixed-points', *MODEL, '--beta-deg', '85', '--out', str(tmp_path),
                            '--no-progress'], 'is a directory')


def test_unbounded_work_is_refused_before_it_starts(capsys: pytest.CaptureFixture[str]) -> None:
    one_line_error(capsys, ['stride', *MODEL, '--beta-deg', '80', '--v', '1.5', '--alpha-deg', '60',
                            '--samples', '10000000'], '--samples')
    one_line_error(capsys, ['fixed-points', *MODEL, '--beta-deg', '1:179:0.0018', '--no-progress'],
                   '98889 values')
    one_line_error(capsys, ['fixed-points', '--c', '0', '--tau', '0', '--k', '5', '--beta-deg', '60:89:0.5',
                            '--v', '0.6:3.0:0.05', '--no-progress'], 'searches')


def test_bag_info_on_a_tiny_mcap(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for size in (0, 8, 20, 30):
        f = tmp_path / f'b{size}.mcap'
        f.write_bytes((b'\x89MCAP0\r\n' + b'\x01' * 40)[:size])
        code = main(['bag', 'info', str(f)])
        captured = capsys.readouterr()
        assert 'Traceback' not in captured.err
        if code != 0:  # no MCAP magic: one line, exit 2; else a bag of nothing, not closed
            assert code == 2 and len(captured.err.strip().splitlines()) == 1, captured.err
        else:
            assert 'messages: 0' in captured.out and 'NOT closed' in captured.out


def test_analyze_names_the_file_it_was_given(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / 'other.mcap').write_bytes(b'')
    zero = tmp_path / 'zero.mcap'
    zero.write_bytes(b'')
    err = one_line_error(capsys, ['analyze', str(zero), '--no-plots'], 'zero.mcap')
    assert 'more than one' not in err


@pytest.mark.slow
def test_atlas_unreachable_scheduler(tmp_path: Path) -> None:
    env = {**os.environ, 'DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT': '2s'}
    r = subprocess.run([str(BIN / 'tdrslip'), 'atlas', '--scheduler', 'tcp://127.0.0.1:9', '--out',
                        str(tmp_path / 'a.json'), '--no-progress'], capture_output=True, text=True,
                       timeout=120, env=env)
    err = r.stderr.strip()
    assert r.returncode == 2 and 'Traceback' not in err, err
    assert err.splitlines()[-1].startswith('tdrslip atlas: error: --scheduler tcp://127.0.0.1:9'), err


def test_campaign_refuses_links_and_foreign_files(tmp_path: Path) -> None:
    """Item 8: a run folder that is a symlink; item 10: a run folder holding files no run wrote (a
    rerun would have deleted them). Refused before any run starts, nothing touched."""
    from tdrslip_ros.orchestration.campaign import check_run_dir
    from tdrslip_ros.orchestration.experiment import ExperimentConfigError

    target = tmp_path / 'elsewhere'
    target.mkdir()
    (target / 'keep.txt').write_text('mine')
    link = tmp_path / 'out' / 'exp' / 'run_1'
    link.parent.mkdir(parents=True)
    link.symlink_to(target)
    with pytest.raises(ExperimentConfigError, match='symbolic link'):
        check_run_dir(link)
    run = tmp_path / 'out' / 'exp' / 'run_2'
    run.mkdir()
    (run / 'hexapod_sim_node.log').write_text('a node log: a run wrote it')
    (run / 'bag').mkdir()
    check_run_dir(run)
    (run / 'notes.txt').write_text('mine')
    with pytest.raises(ExperimentConfigError, match=r'notes\.txt'):
        check_run_dir(run)
    check_run_dir(tmp_path / 'out' / 'exp' / 'run_3')  # absent: fine
    # Through the command line: one line, exit 2, the files still there.
    exp = REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml'
    out = tmp_path / 'out2'
    (out / 'tdr_1m_2p0mps' / 'run_1').mkdir(parents=True)
    (out / 'tdr_1m_2p0mps' / 'run_1' / 'notes.txt').write_text('mine')
    atlas = tmp_path / 'atlas.json'  # never read: the folders are checked first
    r = subprocess.run([str(BIN / 'tdrslip'), 'campaign', 'run', str(exp), '--out', str(out), '--runs', '1',
                        '--atlas', str(atlas), '--no-analysis'], capture_output=True, text=True, timeout=120)
    last = r.stderr.strip().splitlines()[-1]
    assert r.returncode == 2 and 'notes.txt' in last and 'Traceback' not in r.stderr, r.stderr
    assert (target / 'keep.txt').read_text() == 'mine'
    assert (out / 'tdr_1m_2p0mps' / 'run_1' / 'notes.txt').read_text() == 'mine'
