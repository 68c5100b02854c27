"""tdrslip_core is numbers in, numbers out: it imports numpy, scipy and numba and nothing of ROS, the
simulator, file formats, Dask or plotting - neither in its source nor at run time (a fresh
interpreter that imports every module of it loads none of them beyond what numba itself loads)."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import tdrslip_core

#: Top-level modules tdrslip_core must not load (directly or through a dependency).
FORBIDDEN = frozenset({
    'rclpy', 'rosidl_runtime_py', 'rcl_interfaces', 'ament_index_python', 'launch', 'launch_ros',
    'pybullet', 'rosbags', 'mcap', 'mcap_ros2', 'yaml', 'csv', 'dask', 'distributed', 'matplotlib',
    'tqdm', 'tdrslip_ros', 'hexapod_sim_node'})
ALLOWED_THIRD_PARTY = frozenset({'numpy', 'scipy', 'numba'})

_PROBE = """
import importlib, json, pkgutil, sys
before = set(sys.modules)
import numpy, scipy.integrate, scipy.linalg, scipy.optimize, numba
deps = {m.split('.')[0] for m in sys.modules} - {m.split('.')[0] for m in before}
import tdrslip_core
names = [m.name for m in pkgutil.walk_packages(tdrslip_core.__path__, 'tdrslip_core.')]
for name in names:
    importlib.import_module(name)
for name in tdrslip_core.__all__:
    getattr(tdrslip_core, name)
loaded = {m.split('.')[0] for m in sys.modules}
print(json.dumps({'modules': names, 'deps': sorted(deps), 'loaded': sorted(loaded)}))
"""


def _forbidden(names: set[str]) -> list[str]:
    return sorted(n for n in names if n in FORBIDDEN or n.endswith(('_msgs', '_interfaces')))


def test_importing_tdrslip_core_loads_no_ros_io_or_plotting() -> None:
    out = subprocess.run([sys.executable, '-c', _PROBE], capture_output=True, text=True, check=True)
    report = json.loads(out.stdout.strip().splitlines()[-1])
    assert len(report['modules']) >= 15, report['modules']  # the probe did walk the package
    assert 'tdrslip_core' in report['loaded']
    # numba loads yaml for its own config; only what tdrslip_core adds beyond its dependencies counts.
    added = set(report['loaded']) - set(report['deps'])
    assert _forbidden(added) == [], f'importing tdrslip_core loaded {_forbidden(added)}'


def test_tdrslip_core_source_imports_only_numpy_scipy_numba_and_stdlib() -> None:
    root = Path(tdrslip_core.__file__).parent
    offenders: list[str] = []
    for path in sorted(root.rglob('*.py')):
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.Import):
                mods = [a.name.split('.')[0] for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                mods = [node.module.split('.')[0]]
            else:
                continue
            for mod in mods:
                third_party = mod not in sys.stdlib_module_names and mod != 'tdrslip_core'
                if mod in FORBIDDEN or (third_party and mod not in ALLOWED_THIRD_PARTY):
                    offenders.append(f'{path.relative_to(root.parent)}:{node.lineno} imports {mod}')
    assert offenders == [], offenders
