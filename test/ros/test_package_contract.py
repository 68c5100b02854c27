"""The ament_python package contract that a ROS 2 workspace relies on.

`colcon build` of a copy of the repository into a temporary workspace must install every
console_scripts entry point as an executable under install/tdrslip_hexapod/lib/tdrslip_hexapod/,
package.xml with the config and launch files under share/tdrslip_hexapod/, and the ament index
marker. `ros2 run PKG EXE` (ros2cli, not installable here) resolves the package prefix through the
ament index and runs <prefix>/lib/PKG/EXE; that lookup is emulated with ament_index_python.
"""

from __future__ import annotations

import ast
import importlib
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[2]
PACKAGE = 'tdrslip_hexapod'
VENV_BIN = Path(sys.executable).parent
SKIP_DIRS = {'.venv', 'build', 'install', 'log', '.git'}


def _setup_keywords() -> dict[str, object]:
    """The literal keyword arguments of the setup() call in setup.py (parsed, not executed)."""
    tree = ast.parse((REPO / 'setup.py').read_text(), filename='setup.py')
    names = {n.targets[0].id: n.value for n in tree.body
             if isinstance(n, ast.Assign) and isinstance(n.targets[0], ast.Name)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, 'id', None) == 'setup':
            out: dict[str, object] = {}
            for kw in node.keywords:
                value = names.get(kw.value.id, kw.value) if isinstance(kw.value, ast.Name) else kw.value
                try:
                    out[str(kw.arg)] = ast.literal_eval(value)
                except ValueError:
                    continue  # computed (find_packages, glob): not needed here
            return out
    raise AssertionError('setup.py has no setup(...) call')


def _console_scripts() -> dict[str, str]:
    entry_points = _setup_keywords()['entry_points']
    assert isinstance(entry_points, dict)
    scripts = {}
    for line in entry_points['console_scripts']:
        name, _, target = (part.strip() for part in line.partition('='))
        scripts[name] = target
    assert scripts, 'setup.py declares no console_scripts'
    return scripts


def _repo_files() -> list[Path]:
    """Tracked and untracked-but-not-ignored files of the working tree (what a clone would hold)."""
    out = subprocess.run(['git', 'ls-files', '-z', '--cached', '--others', '--exclude-standard'], cwd=REPO,
                         check=True, capture_output=True).stdout.decode()
    files = [Path(p) for p in out.split('\0') if p]
    return [p for p in files if p.parts[0] not in SKIP_DIRS and (REPO / p).is_file()]


def _source_data(pattern: str) -> set[str]:
    return {str(p.relative_to(REPO)) for p in REPO.glob(pattern) if p.is_file()}


@pytest.fixture(scope='module')
def colcon_install(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Build the package with colcon in a fresh workspace; returns install/tdrslip_hexapod."""
    ws = tmp_path_factory.mktemp('ws')
    src = ws / 'src' / PACKAGE
    for rel in _repo_files():
        (src / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, src / rel)
    env = dict(os.environ)
    env['PATH'] = os.pathsep.join((str(VENV_BIN), env.get('PATH', '')))
    env['COLCON_HOME'] = str(ws / 'colcon_home')  # no user-level colcon defaults
    cmd = [str(VENV_BIN / 'colcon'), '--log-base', str(ws / 'log'), 'build',
           '--base-paths', str(ws / 'src'), '--build-base', str(ws / 'build'),
           '--install-base', str(ws / 'install'), '--event-handlers', 'console_direct-']
    result = subprocess.run(cmd, cwd=ws, env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, f'colcon build failed:\n{result.stdout}\n{result.stderr}'
    assert 'Summary: 1 package finished' in result.stdout, result.stdout
    return ws / 'install' / PACKAGE


def _site_packages(prefix: Path) -> Path:
    found = sorted(prefix.glob('lib/python3*/site-packages'))
    assert len(found) == 1, f'expected one site-packages under {prefix}, found {found}'
    return found[0]


@pytest.mark.slow
def test_every_console_script_is_an_executable_in_lib_pkg(colcon_install: Path) -> None:
    lib = colcon_install / 'lib' / PACKAGE
    for name in _console_scripts():
        exe = lib / name
        assert exe.is_file(), f'{exe} missing: ros2 run {PACKAGE} {name} would fail'
        assert os.access(exe, os.X_OK), f'{exe} is not executable'


@pytest.mark.slow
def test_share_holds_package_xml_config_and_launch_files(colcon_install: Path) -> None:
    share = colcon_install / 'share' / PACKAGE
    assert (share / 'package.xml').read_bytes() == (REPO / 'package.xml').read_bytes()
    launch = _source_data('launch/*.launch.py')
    config = _source_data('config/**/*.yaml') | _source_data('meshes/*.obj')
    assert launch, 'no launch files in launch/'
    assert config, 'no params files in config/'
    for rel in sorted(launch | config):
        installed = share / rel
        assert installed.is_file(), f'{rel} is not installed to share/{PACKAGE}/{rel} (setup.py data_files)'
        assert installed.read_bytes() == (REPO / rel).read_bytes()


@pytest.mark.slow
def test_ament_index_marker_and_ros2_run_lookup(colcon_install: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    from ament_index_python.packages import get_package_prefix

    marker = colcon_install / 'share' / 'ament_index' / 'resource_index' / 'packages' / PACKAGE
    assert marker.is_file()
    # ros2 run: the package prefix comes from the ament index on AMENT_PREFIX_PATH ...
    monkeypatch.setenv('AMENT_PREFIX_PATH', str(colcon_install))
    prefix = Path(get_package_prefix(PACKAGE))
    assert prefix == colcon_install
    # ... and the executable is <prefix>/lib/<package>/<name>, run directly.
    env = dict(os.environ)
    env['PYTHONPATH'] = str(_site_packages(prefix))
    result = subprocess.run([str(prefix / 'lib' / PACKAGE / 'tdrslip'), '--version'], cwd=prefix, env=env,
                            capture_output=True, text=True, timeout=120)
    from tdrslip_core import __version__

    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f'tdrslip {__version__}'
    # The code that ran is the installed copy, not the source tree.
    where = subprocess.run([sys.executable, '-c', 'import tdrslip_ros.cli; print(tdrslip_ros.cli.__file__)'],
                           cwd=prefix, env=env, capture_output=True, text=True, timeout=120)
    assert where.returncode == 0, where.stderr
    assert Path(where.stdout.strip()).is_relative_to(prefix)


@pytest.mark.slow
def test_sourcing_install_setup_bash_exports_the_package(colcon_install: Path) -> None:
    """The README's `source install/setup.bash` puts the package on AMENT_PREFIX_PATH and PYTHONPATH."""
    install = colcon_install.parent
    env = {k: v for k, v in os.environ.items() if k not in ('AMENT_PREFIX_PATH', 'PYTHONPATH')}
    script = f'source {install / "setup.bash"} && printf "%s\\n%s\\n" "$AMENT_PREFIX_PATH" "$PYTHONPATH"'
    result = subprocess.run(['bash', '-c', script], env=env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    ament, pythonpath = result.stdout.splitlines()[:2]
    assert str(colcon_install) in ament.split(os.pathsep)
    assert str(_site_packages(colcon_install)) in pythonpath.split(os.pathsep)


def test_package_xml_is_format_3_ament_python() -> None:
    from catkin_pkg.package import parse_package

    pkg = parse_package(str(REPO / 'package.xml'))
    assert pkg.package_format == 3
    assert pkg.name == PACKAGE
    assert pkg.get_build_type() == 'ament_python'
    assert 'rclpy' in {d.name for d in pkg.exec_depends}
    from tdrslip_core import __version__

    assert pkg.version == _setup_keywords()['version'] == __version__


def test_license_file_matches_package_xml() -> None:
    from catkin_pkg.package import parse_package

    licenses = [str(x) for x in parse_package(str(REPO / 'package.xml')).licenses]
    assert licenses == ['BSD-3-Clause'] == [_setup_keywords()['license']]
    text = (REPO / 'LICENSE').read_text()
    assert text.startswith('BSD 3-Clause License') and 'Neither the name of the copyright holder' in text


@pytest.mark.parametrize('name', sorted(_console_scripts()))
def test_entry_point_target_is_importable(name: str) -> None:
    module_name, _, attr = _console_scripts()[name].partition(':')
    module = importlib.import_module(module_name)
    assert callable(getattr(module, attr)), f'{name}: {module_name}.{attr} is not callable'


def test_launch_files_compile_and_start_only_existing_executables() -> None:
    """Each launch file is valid Python with generate_launch_description; the experiment launch
    takes its nodes from the graph contract (tdrslip_ros.graph), whose executables are all
    console_scripts."""
    from tdrslip_ros import graph

    scripts = _console_scripts()
    for path in sorted(REPO.glob('launch/*.launch.py')):
        source = path.read_text()
        compile(source, str(path), 'exec')  # valid Python; launch_ros itself is not installable here
        tree = ast.parse(source, filename=str(path))
        functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
        assert 'generate_launch_description' in functions, path.name
        from_graph = {a.name for n in tree.body
                      if isinstance(n, ast.ImportFrom) and n.module == 'tdrslip_ros.graph' for a in n.names}
        if path.name == 'experiment.launch.py':
            assert {'NODE_EXECUTABLES', 'NODE_NAMES'} <= from_graph, f'{path.name}: nodes not from the graph'
    assert graph.NODE_EXECUTABLES, 'tdrslip_ros.graph.NODE_EXECUTABLES is empty'
    missing = sorted(set(graph.NODE_EXECUTABLES) - set(scripts))
    assert not missing, f'the graph starts {missing}, which are not console_scripts in setup.py'


def _list_parameters(node: Any, executor: Any, name: str) -> set[str]:
    from rcl_interfaces.srv import ListParameters
    from service_calls import call_idempotent, ready_client

    # The planner serves its parameters once its first plan is made: seconds, or minutes on busy cores.
    client = ready_client(node, executor, ListParameters, f'/{name}/list_parameters', timeout=240.0)
    return set(call_idempotent(executor, client, ListParameters.Request()).result.names)


@pytest.mark.slow
@pytest.mark.ros
def test_readme_walkthrough_runs_in_the_workspace(colcon_install: Path, rclpy_context: Any) -> None:
    """README's workspace lines as a user types them, after `colcon build`: the shell set-up lines,
    then the four `ros2 run` lines in the README's order (ros2 run emulated by a shell function
    that looks the package up in the ament index, as ros2cli does), unchanged; a small atlas around
    the experiment's plan stands in for `tdrslip atlas --out atlas.json` (the full one takes ~20-60 s).
    Every -p key is checked against the running node's own parameters."""
    import math

    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from readme_commands import commands, words

    from tdrslip_core.maps.atlas import Atlas, AtlasSpec
    from tdrslip_core.planning.planner import plan_running
    from tdrslip_ros.cli.plan import DEFAULT_GROUND_FRICTION, load_limits, load_robot
    from tdrslip_ros.graph import NODE_NAMES
    from tdrslip_ros.orchestration.sweep import run_sweep

    ws = colcon_install.parent.parent
    spec = AtlasSpec(c_values=(1.0,), tau_values=(0.6, 0.8),
                     beta_values=tuple(math.radians(b) for b in range(85, 90)), rslip_v_values=(1.6,))
    run_sweep(spec, ws / 'atlas.json', workers=1)
    # The planner's request of the README's experiment file is plannable from the small atlas.
    robot_yaml = REPO / 'config' / 'robot.yaml'
    probe = plan_running(load_robot(robot_yaml), 2.0, '1M', atlas=Atlas.load(ws / 'atlas.json'),
                         limits=load_limits(robot_yaml, DEFAULT_GROUND_FRICTION), criterion='similar_ics')
    assert probe.ok, probe.message

    found = commands()
    setup = [c for c in found if c.startswith('export ') or re.match(r'^\w+=', c)]
    runs = [c for c in found if c.startswith('ros2 run tdrslip_hexapod ')]
    assert [c.split()[3] for c in runs] == ['hexapod_sim_node', 'tripod_gait_node', 'recorder_node',
                                            'planner_node']
    prelude = '\n'.join([
        'set -e', f'source {colcon_install.parent / "setup.bash"}',
        'ros2() {',
        '  [ "$1" = run ] || { echo "ros2 $1 is not emulated here" >&2; return 2; }',
        '  local prefix; prefix=$(python3 -c "import sys; from ament_index_python.packages import '
        'get_package_prefix as g; print(g(sys.argv[1]))" "$2")',
        '  local exe="$prefix/lib/$2/$3"; shift 3; exec "$exe" "$@"',
        '}', *setup])
    env = dict(os.environ)
    env['PATH'] = os.pathsep.join((str(VENV_BIN), env.get('PATH', '')))
    # The README's PATH line puts the workspace's tdrslip first (not the venv's).
    which = subprocess.run(['bash', '-c', f'{prelude}\ncommand -v tdrslip && tdrslip --version'], cwd=ws,
                           env=env, capture_output=True, text=True, timeout=120)
    assert which.returncode == 0 and which.stdout.startswith(str(ws / 'install')), which
    node = rclpy.create_node('readme_walkthrough', context=rclpy_context)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(node)
    procs: dict[str, subprocess.Popen[bytes]] = {}
    try:
        for line in runs:
            exe = line.split()[3]
            log = (ws / f'{exe}.log').open('wb')
            procs[exe] = subprocess.Popen(['bash', '-c', f'{prelude}\n{line}'], cwd=ws, env=env, stdout=log,
                                          stderr=subprocess.STDOUT)
            name = NODE_NAMES[exe]
            declared = _list_parameters(node, executor, name)
            argv = words(line, {})
            for i, word in enumerate(argv[:-1]):
                if word == '-p':
                    key = argv[i + 1].partition(':=')[0].rpartition(':')[2]
                    assert key in declared, f'README: -p {argv[i + 1]}: {name} has no parameter {key!r}'
        deadline = time.monotonic() + 180.0
        while procs['hexapod_sim_node'].poll() is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
        assert procs['hexapod_sim_node'].returncode == 0, (ws / 'hexapod_sim_node.log').read_text()[-3000:]
        for exe in ('tripod_gait_node', 'recorder_node', 'planner_node'):
            procs[exe].send_signal(signal.SIGINT)
        for exe in ('tripod_gait_node', 'recorder_node'):
            assert procs[exe].wait(timeout=60) == 0, (ws / f'{exe}.log').read_text()[-3000:]
    finally:
        for proc in procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        executor.shutdown(timeout_sec=0.0)
        node.destroy_node()
    sim_log = (ws / 'hexapod_sim_node.log').read_text()
    assert 'run ended at t = 4.500 s: duration reached' in sim_log, sim_log[-3000:]
    from rosbags.highlevel import AnyReader

    with AnyReader([ws / 'bag']) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
    assert counts.get('/odom', 0) >= 250 * 4.5 * 0.99 and counts.get('/tf', 0) > 0, counts


#: import name -> package.xml dependency, where they differ (python3-<name> otherwise, for non-ROS).
_XML_NAMES = {'yaml': 'python3-yaml', 'mcap_ros2': 'python3-mcap-ros2-support'}
_ROS_PACKAGES = {'rclpy', 'ament_index_python', 'launch', 'launch_ros'}


def test_package_xml_dependencies_match_the_imports() -> None:
    """Every third-party import of the installed code (and launch files) is an exec_depend, and
    every exec_depend is imported (tf2_msgs was declared and unused)."""
    from catkin_pkg.package import parse_package

    own = {'tdrslip_core', 'tdrslip_ros', 'hexapod_sim_node'}
    imported: set[str] = set()
    files = [p for d in own for p in (REPO / d).rglob('*.py')] + list(REPO.glob('launch/*.py'))
    for path in files:
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.Import):
                imported |= {a.name.split('.')[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split('.')[0])
    third_party = imported - own - set(sys.stdlib_module_names)
    wanted = {_XML_NAMES.get(m) or (m if m in _ROS_PACKAGES or m.endswith(('_msgs', '_interfaces'))
                                    else f'python3-{m}') for m in third_party}
    declared = {d.name for d in parse_package(str(REPO / 'package.xml')).exec_depends}
    assert sorted(wanted - declared) == [], 'imported but not in package.xml'
    assert sorted(declared - wanted) == [], 'in package.xml but not imported'
