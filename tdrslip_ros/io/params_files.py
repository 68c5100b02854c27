"""Checks of layered ROS 2 params files, and the start-up every node's main() shares.

rcl is silent or loud in the wrong places with params files:
- a missing or malformed file makes rclpy.init raise RCLError with a 13-line traceback;
- when a later ``--params-file`` gives a key another type than an earlier one (``duration_s:
  "ten"`` over sim.yaml's 10.0, or ``10`` over ``10.0``), rcl keeps the earlier value silently;
- a misspelled key in a node's section (``duraton_s``) is ignored.

`check_files` reads the files as rcl would layer them for one node and raises ParamsFileError
(one line naming the file and key) for the first two; `check_declared` compares a constructed
node's sections with its declared parameters (wrong type: error, unknown key: warning). `init`
is rclpy.init with `check_files` before it and rclpy's RCLError turned into one line: on a bad
file it prints ``<node>: error: <file>: <reason>`` and raises SystemExit(2). The orchestrator
(tdrslip_ros.orchestration.experiment) runs `check_files` itself before it starts anything.

    params_files.init(NODE_NAME, args)              # instead of rclpy.init(args=args)
    params_files.init(NODE_NAME, args, signals=False)  # ... without rclpy's signal handlers
    params_files.check_declared(node, args)          # after constructing the node
"""

from __future__ import annotations

import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

EXIT_BAD_PARAMS = 2
ALL_NODES = ('/**', '/*')  # wildcard sections rcl applies to every node


class ParamsFileError(ValueError):
    """A params file that rcl would reject or read differently than written; one line."""


@dataclass(frozen=True)
class Entry:
    """One parameter value of one file: where it comes from and its rcl type name."""

    file: Path
    section: str
    key: str
    value: Any
    kind: str


def params_file_args(args: Sequence[str] | None = None) -> list[Path]:
    """The ``--params-file`` paths of the ``--ros-args`` parts of args (default sys.argv), in order."""
    argv = list(sys.argv if args is None else args)
    files: list[Path] = []
    in_ros = False
    i = 0
    while i < len(argv):
        tok = argv[i]
        if tok == '--ros-args':
            in_ros = True
        elif tok == '--':
            in_ros = False
        elif in_ros and tok == '--params-file' and i + 1 < len(argv):
            files.append(Path(argv[i + 1]))
            i += 1
        i += 1
    return files


def kind_of(value: Any) -> str | None:
    """rcl's parameter type of a YAML value ('double', 'string array', ...); None if rcl has none."""
    if isinstance(value, bool):
        return 'bool'
    if isinstance(value, int):
        return 'integer'
    if isinstance(value, float):
        return 'double'
    if isinstance(value, str):
        return 'string'
    if isinstance(value, list) and value:
        kinds = {kind_of(v) for v in value}
        if len(kinds) == 1:
            (k,) = kinds
            if k is not None and not k.endswith('array'):
                return f'{k} array'
    return None


def _flatten(prefix: str, d: dict[str, Any]) -> Iterator[tuple[str, Any]]:
    for k, v in d.items():
        key = f'{prefix}{k}'
        if isinstance(v, dict):
            yield from _flatten(f'{key}.', v)
        else:
            yield key, v


def _matches(section: str, node: str) -> bool:
    return section in ALL_NODES or section.lstrip('/') == node.lstrip('/')


#: libyaml's parser where the PyYAML wheel has it: the same documents as yaml.safe_load, ~10x faster
#: (every node parses each of its layered params files twice at start-up).
_YAML_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)


def parse_yaml(text: str) -> Any:
    """yaml.safe_load(text), with libyaml's parser where available."""
    return yaml.load(text, Loader=_YAML_LOADER)


def load_yaml(path: Path, error: type[Exception], label: str = '') -> Any:
    """The YAML document of ``path``; ``error`` with one line ``<label><path>: <reason>`` if the
    file cannot be read or is not YAML (shared by the params files and the experiment files)."""
    try:
        return parse_yaml(path.read_text())
    except OSError as exc:
        msg = f'{label}{path}: cannot read: {exc.strerror or exc}'
        raise error(msg) from None
    except yaml.YAMLError as exc:
        msg = f'{label}{path}: not valid YAML ({" ".join(str(exc).split())})'
        raise error(msg) from None


def read_file(path: Path, node: str) -> list[Entry]:
    """The entries of one params file that apply to `node`; ParamsFileError for what rcl would
    reject (unreadable, not YAML, no ros__parameters, a value rcl cannot type)."""
    doc = load_yaml(path, ParamsFileError, 'params file ')
    if not isinstance(doc, dict):
        msg = f'params file {path}: expected a mapping of node names to ros__parameters'
        raise ParamsFileError(msg)
    out: list[Entry] = []
    for section, body in doc.items():
        params = body.get('ros__parameters') if isinstance(body, dict) else None
        if not isinstance(params, dict):
            msg = f'params file {path}: section {section!r}: expected a ros__parameters mapping'
            raise ParamsFileError(msg)
        if not _matches(str(section), node):
            continue
        for key, value in _flatten('', params):
            kind = kind_of(value)
            if kind is None:
                msg = (f"params file {path}: section {section}: parameter '{key}' = {value!r} is no ROS "
                       'parameter value (a bool, integer, double, string or a non-empty list of one of them)')
                raise ParamsFileError(msg)
            out.append(Entry(path, str(section), key, value, kind))
    return out


def check_files(files: Sequence[Path], node: str) -> dict[str, Entry]:
    """Layer `files` for `node` as rcl does; every key's final Entry. ParamsFileError naming the
    file and key when a later value has another type than an earlier one (rcl would keep the earlier
    value without a word)."""
    final: dict[str, Entry] = {}
    for path in files:
        for e in read_file(Path(path), node):
            before = final.get(e.key)
            if before is not None and before.kind != e.kind:
                numbers = {before.kind, e.kind} == {'integer', 'double'}
                hint = ' (write it with a decimal point)' if numbers else ''
                msg = (f"params file {e.file}: section {e.section}: parameter '{e.key}' = {e.value!r} is a "
                       f'{e.kind} but {before.file} gives it as a {before.kind} ({before.value!r}){hint}; '
                       'rcl would silently keep the earlier value')
                raise ParamsFileError(msg)
            final[e.key] = e
    return final


_DECLARED_KINDS = {1: 'bool', 2: 'integer', 3: 'double', 4: 'string', 6: 'bool array',
                   7: 'integer array', 8: 'double array', 9: 'string array'}


def check_declared(node: Any, args: Sequence[str] | None = None, files: Sequence[Path] | None = None
                   ) -> list[str]:
    """Compare the params files (default: those of args / sys.argv) with `node`'s declared
    parameters. A value whose type is not the declared one (dynamic typing aside): ParamsFileError.
    A key of the node's own section that it does not declare: a warning (logged, and returned)."""
    paths = list(files) if files is not None else params_file_args(args)
    warnings: list[str] = []
    name = node.get_name()
    for path in paths:
        for e in read_file(Path(path), name):
            if not node.has_parameter(e.key):
                if e.section not in ALL_NODES:  # /** holds the shared robot.* keys nodes pick from
                    warnings.append(f"params file {e.file}: section {e.section}: parameter '{e.key}': "
                                    f'{name} has no such parameter (misspelled?); ignored')
                continue
            desc = node.describe_parameter(e.key)
            declared = _DECLARED_KINDS.get(int(desc.type))
            if desc.dynamic_typing or declared is None or declared == e.kind:
                continue
            if declared == 'double' and e.kind == 'integer':
                hint = ' (write it with a decimal point)'
            else:
                hint = ''
            msg = (f"params file {e.file}: section {e.section}: parameter '{e.key}' = {e.value!r} is a "
                   f'{e.kind}, {name} declares a {declared}{hint}')
            raise ParamsFileError(msg)
    for w in warnings:
        node.get_logger().warning(w)
    return warnings


def check_declared_or_exit(node: Any, args: Sequence[str] | None = None) -> None:
    """`check_declared`; a wrongly typed value prints one line and raises SystemExit(2)."""
    try:
        check_declared(node, args)
    except ParamsFileError as exc:
        fail(node.get_name(), exc)


def init(node: str, args: Sequence[str] | None = None, *, signals: bool = True) -> None:
    """rclpy.init(args) after `check_files` on the params files; a bad file prints one line
    ``<node>: error: ...`` and raises SystemExit(2). signals=False: without rclpy's signal handlers."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    try:
        check_files(params_file_args(args), node)
    except ParamsFileError as exc:
        fail(node, exc)
    options = SignalHandlerOptions.ALL if signals else SignalHandlerOptions.NO
    try:
        rclpy.init(args=None if args is None else list(args), signal_handler_options=options)
    except Exception as exc:  # _rclpy.RCLError, not importable as a public name
        if type(exc).__name__ != 'RCLError':
            raise
        fail(node, ' '.join(str(exc).split('\n', 1)[0].split()))


def fail(node: str, exc: BaseException | str) -> None:
    """Print ``<node>: error: <one line>`` and exit 2."""
    text = ' '.join(str(exc).split())
    print(f'{node}: error: {text}', file=sys.stderr, flush=True)
    raise SystemExit(EXIT_BAD_PARAMS)

