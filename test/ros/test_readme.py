"""README.md's commands are right: `tdrslip` lines parse with the real argument parser, the files
they name exist, `ros2 run` names an installed executable, `ros2 launch` passes only arguments the
launch file declares. (test_package_contract.py runs the workspace walkthrough's `ros2 run`
lines and checks their -p keys against the running nodes.)"""

from __future__ import annotations

import ast
import contextlib
import io
import re

import pytest
from readme_commands import REPO, SHARE, commands, source_path, words

from tdrslip_ros.cli import build_parser
from tdrslip_ros.graph import NODE_NAMES

SKIPPED = {'mkdir', 'cd', 'git', 'colcon', 'source', 'export', 'make', 'bash'}
VARIABLES = {'share': SHARE, 'PWD': '.', 'PATH': ''}


def _scripts() -> set[str]:
    text = (REPO / 'setup.py').read_text()
    return set(re.findall(r"'(\w+) = [\w.]+:main'", text))


def _launch_arguments() -> set[str]:
    tree = ast.parse((REPO / 'launch' / 'experiment.launch.py').read_text())
    return {node.args[0].value for node in ast.walk(tree)
            if isinstance(node, ast.Call) and getattr(node.func, 'id', '') == 'DeclareLaunchArgument'
            and isinstance(node.args[0], ast.Constant)}


def _check(argv: list[str]) -> None:
    head = argv[0]
    if head == 'tdrslip':
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            try:
                build_parser().parse_args(argv[1:])
            except SystemExit as exc:
                if exc.code != 0:  # 0: --help / --version
                    raise AssertionError(f'{argv}: {err.getvalue()}') from exc
        for word in argv[1:]:
            if word.endswith('.yaml'):
                assert source_path(word).is_file(), f'{argv}: no file {word}'
    elif head == 'ros2' and argv[1] == 'run':
        assert argv[2] == 'tdrslip_hexapod' and argv[3] in _scripts(), argv
        for i, word in enumerate(argv):
            if word == '--params-file':
                assert source_path(argv[i + 1]).is_file(), f'{argv}: no file {argv[i + 1]}'
            if word == '-p':
                key = argv[i + 1].partition(':=')[0]
                node, _, _ = key.rpartition(':')
                assert not node or node == NODE_NAMES.get(argv[3]), f'{argv}: -p {key} scoped to another node'
    elif head == 'ros2' and argv[1] == 'launch':
        assert argv[2] == 'tdrslip_hexapod' and (REPO / 'launch' / argv[3]).is_file(), argv
        for word in argv[4:]:
            name = word.partition(':=')[0]
            assert name in _launch_arguments(), f'{argv}: {name!r} is not an argument of {argv[3]}'
    elif head == 'ros2':
        pytest.fail(f'no check for {argv}: extend test_readme.py')


def test_readme_commands_parse_and_name_existing_files() -> None:
    found = commands()
    assert any(c.startswith('ros2 run tdrslip_hexapod hexapod_sim_node') for c in found)
    checked = 0
    for command in found:
        argv = words(command, VARIABLES)
        if argv[0] in SKIPPED or '=' in argv[0]:
            continue
        _check(argv)
        checked += 1
    assert checked >= 5  # tdrslip atlas, the four nodes


def test_inline_tdrslip_commands_parse() -> None:
    """`tdrslip ...` in inline code spans (outside the ```sh blocks) parse too, when complete."""
    text = re.sub(r'```.*?```', '', (REPO / 'README.md').read_text(), flags=re.S)
    for span in re.findall(r'`(tdrslip [^`]+)`', text):
        placeholder = any(w.isupper() for w in span.split()) or any(c in span for c in '[]<>|')
        if placeholder or not any(w.startswith('-') or '/' in w for w in span.split()):
            continue  # a synopsis or a command's name, not a command line
        _check(words(span, VARIABLES))


def _layout_entries() -> list[tuple[int, str]]:
    """(indent, name) of each entry of README's Layout block (the first word of a line)."""
    text = (REPO / 'README.md').read_text()
    block = text.split('## Layout', 1)[1].split('```', 2)[1]
    entries = []
    for line in block.splitlines():
        if line.strip() and not line.startswith(' ' * 8):
            name = line.split()[0]
            entries.append((len(line) - len(line.lstrip()), name))
    return entries


def test_readme_layout_matches_the_tree() -> None:
    """Every folder and file the Layout section names exists; every package and subpackage is named."""
    named: set[str] = set()
    parent = ''
    for indent, name in _layout_entries():
        path = f'{parent}{name}' if indent else name
        if not indent:
            parent = name if name.endswith('/') else ''
        named.add(path.rstrip('/'))
        assert (REPO / path).exists(), f'README Layout names {path}, which does not exist'
    packages = {p.parent.relative_to(REPO).as_posix()
                for top in ('tdrslip_core', 'tdrslip_ros', 'hexapod_sim_node')
                for p in (REPO / top).rglob('__init__.py')}
    missing = sorted(packages - named)
    assert missing == [], f'packages missing from README Layout: {missing}'
