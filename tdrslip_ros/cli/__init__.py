"""The ``tdrslip`` command line: one entry point, one module per group of subcommands.

Each module in ``_COMMAND_MODULES`` exposes ``register(subparsers)``, which adds its
subcommands and sets ``func`` on each parser to a callable taking the parsed namespace and
returning an exit code. Modules are imported when the parser is built; heavy imports
(numba kernels, rclpy) happen inside the command functions so ``tdrslip --help`` is fast.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from tdrslip_core import __version__

_COMMAND_MODULES = (
    'tdrslip_ros.cli.model',
    'tdrslip_ros.cli.atlas',
    'tdrslip_ros.cli.plan',
    'tdrslip_ros.cli.report',
    'tdrslip_ros.cli.damper',
    'tdrslip_ros.cli.bag',
    'tdrslip_ros.cli.analyze',
    'tdrslip_ros.cli.experiment',
    'tdrslip_ros.cli.campaign',
    'tdrslip_ros.cli.anchor',
)


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def writable_file(path: Path, option: str) -> None:
    """CliError unless `path` can be written as a file: not a directory, its folder creatable."""
    if path.is_dir():
        msg = f'{option} {path}: is a directory (give a file name)'
        raise CliError(msg)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        msg = f'{option} {path}: cannot create its folder: {exc.strerror or exc}'
        raise CliError(msg) from None
    if not os.access(path.parent, os.W_OK):
        msg = f'{option} {path}: folder {path.parent} is not writable'
        raise CliError(msg)


#: Packages whose error classes carry messages for the user (bad input, each naming what is wrong).
_OWN_PACKAGES = ('tdrslip_core', 'tdrslip_ros', 'hexapod_sim_node')


def _is_user_error(exc: BaseException) -> bool:
    """CliError or one of the packages' own error classes (AtlasError, BagError, ParameterError,
    ...); a builtin ValueError, KeyError or TypeError is a bug and keeps its traceback."""
    return any(cls.__module__.split('.')[0] in _OWN_PACKAGES for cls in type(exc).__mro__)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog='tdrslip',
        description='TDR-SLIP template for legged running: model, analysis and hexapod experiments.',
    )
    parser.add_argument('--version', action='version', version=f'tdrslip {__version__}')
    subparsers = parser.add_subparsers(dest='command', metavar='COMMAND')
    for name in _COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, 'func', None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:  # output piped into head and the like
        sys.stderr.close()
        return 0
    except OSError as exc:  # a file or connection the user named: one line, not a traceback
        where = f'{exc.filename}: ' if exc.filename else ''
        print(f'tdrslip {args.command}: error: {where}{exc.strerror or exc}', file=sys.stderr)
        return 2
    except Exception as exc:
        if not _is_user_error(exc):
            raise  # a bug: the traceback says where
        print(f'tdrslip {args.command}: error: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f'tdrslip {args.command}: interrupted', file=sys.stderr)
        return 130


if __name__ == '__main__':
    sys.exit(main())
