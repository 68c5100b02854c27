"""The `tdrslip` console script: --help lists every subcommand, --version, unknown subcommands."""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from pathlib import Path

TDRSLIP = Path(sys.executable).parent / 'tdrslip'


def _run(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(TDRSLIP), *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def _registered_subcommands() -> list[str]:
    from tdrslip_ros.cli import build_parser

    parser = build_parser()
    groups = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    assert len(groups) == 1
    return sorted(groups[0].choices)


def test_help_lists_every_registered_subcommand(tmp_path: Path) -> None:
    expected = _registered_subcommands()
    assert expected, 'tdrslip has no subcommands registered'
    result = _run('--help', cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith('usage: tdrslip')
    for name in expected:
        assert re.search(rf'^\s+{re.escape(name)}\s', result.stdout, re.MULTILINE), (
            f'`tdrslip --help` does not list {name!r} (add_parser(..., help=...) missing?):\n{result.stdout}'
        )


def test_version_prints_the_package_version(tmp_path: Path) -> None:
    from tdrslip_core import __version__

    result = _run('--version', cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f'tdrslip {__version__}'


def test_unknown_subcommand_exits_2_with_one_error_line(tmp_path: Path) -> None:
    result = _run('no-such-command', cwd=tmp_path)
    assert result.returncode == 2
    assert 'Traceback' not in result.stderr
    errors = [line for line in result.stderr.splitlines() if 'error' in line]
    assert len(errors) == 1, result.stderr
    assert errors[0].startswith('tdrslip: error:') and 'no-such-command' in errors[0]
    assert result.stdout == ''
