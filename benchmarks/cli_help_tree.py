"""Print `tdrslip --help` and every subcommand's --help, recursively: the CLI as users see it.

Issue 14 compares this tree before and after a restructuring:
    python benchmarks/cli_help_tree.py > after.txt   # with each checkout's venv; then diff
"""
import argparse
import os

os.environ['COLUMNS'] = '100'
from tdrslip_ros.cli import build_parser


def walk(parser: argparse.ArgumentParser, path: list[str]) -> None:
    print('=' * 20, ' '.join(['tdrslip', *path]))
    print(parser.format_help())
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in sorted(action.choices.items()):
                walk(sub, [*path, name])


walk(build_parser(), [])
