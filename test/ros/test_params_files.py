"""Issue 12 items 6-7: layered params files checked as rcl will read them, in every node and in the
orchestrator. Real files; the node cases start the real executables (in parallel: ~2 s each)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tdrslip_ros.graph import NODE_EXECUTABLES
from tdrslip_ros.io.params_files import ParamsFileError, check_files, params_file_args

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.prefix) / 'bin'
ROBOT, SIM = REPO / 'config' / 'robot.yaml', REPO / 'config' / 'sim.yaml'
EXECUTABLES = NODE_EXECUTABLES


def test_layered_types_as_rcl_reads_them(tmp_path: Path) -> None:
    later = tmp_path / 'later.yaml'
    later.write_text('hexapod_sim:\n  ros__parameters:\n    duration_s: "ten"\n')
    with pytest.raises(ParamsFileError, match=r"later\.yaml: section hexapod_sim: parameter 'duration_s'"):
        check_files([ROBOT, SIM, later], 'hexapod_sim')
    check_files([ROBOT, SIM, later], 'tripod_gait')  # not that node's section
    later.write_text('hexapod_sim:\n  ros__parameters:\n    duration_s: 10\n')  # an integer over 10.0
    with pytest.raises(ParamsFileError, match='decimal point'):
        check_files([ROBOT, SIM, later], 'hexapod_sim')
    later.write_text('/**:\n  ros__parameters:\n    robot:\n      mass: [1.0, "a"]\n')
    with pytest.raises(ParamsFileError, match=r'robot\.mass'):
        check_files([ROBOT, later], 'planner')
    later.write_text('/**:\n  ros__parameters:\n    robot:\n      mass: 3.5\n')
    assert check_files([ROBOT, later], 'planner')['robot.mass'].value == 3.5
    assert params_file_args(['x', '--ros-args', '--params-file', 'a', '-p', 'b:=1', '--', '--params-file',
                             'c', '--ros-args', '--params-file', 'd']) == [Path('a'), Path('d')]


def test_orchestrator_refuses_a_wrongly_typed_layered_file(tmp_path: Path) -> None:
    import yaml

    from tdrslip_ros.orchestration.experiment import ExperimentConfigError, load_experiment

    doc = yaml.safe_load((REPO / 'config' / 'experiments' / 'tdr_1m_2p0mps.yaml').read_text())
    doc['hexapod_sim'] = {'ros__parameters': {'physics_step_s': 'fast'}}
    bad = tmp_path / 'bad.yaml'
    bad.write_text(yaml.safe_dump(doc))
    named = r"bad\.yaml: section hexapod_sim: parameter 'physics_step_s'"
    with pytest.raises(ExperimentConfigError, match=named):
        load_experiment(bad)
    r = subprocess.run([str(BIN / 'tdrslip'), 'experiment', 'run', str(bad), '--out', str(tmp_path / 'o')],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and 'physics_step_s' in r.stderr.strip().splitlines()[-1], r.stderr
    assert not (tmp_path / 'o').exists()


@pytest.mark.ros
def test_every_node_one_line_exit_2_on_a_bad_file(tmp_path: Path) -> None:
    """A missing file, a malformed one and a wrongly typed layered value: each node prints one line
    naming the file (and key) and exits 2 (was: a 13-line RCLError traceback and exit 1, or the
    earlier file's value kept silently)."""
    broken = tmp_path / 'broken.yaml'
    broken.write_text('hexapod_sim:\n  ros__parameters:\n    seed: [1, 2\n')
    typed = tmp_path / 'typed.yaml'
    typed.write_text('/**:\n  ros__parameters:\n    robot:\n      k_t: "stiff"\n')
    cases = [(exe, bad) for exe in EXECUTABLES for bad in (tmp_path / 'missing.yaml', broken, typed)]
    procs = [subprocess.Popen([str(BIN / exe), '--ros-args', '--params-file', str(ROBOT), '--params-file',
                               str(SIM), '--params-file', str(bad)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, cwd=tmp_path) for exe, bad in cases]
    for (exe, bad), proc in zip(cases, procs, strict=True):
        out, err = proc.communicate(timeout=120)
        lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith('pybullet build time')]
        assert proc.returncode == 2, (exe, bad.name, out, err)
        assert len(lines) == 1 and bad.name in lines[0] and 'Traceback' not in err, (exe, lines)
        if bad == typed:
            assert "'robot.k_t'" in lines[0], lines


@pytest.mark.ros
def test_misspelled_key_in_a_node_section_is_reported(tmp_path: Path) -> None:
    typo = tmp_path / 'typo.yaml'
    typo.write_text('tripod_gait:\n  ros__parameters:\n    windw_s: 1.0\n')
    proc = subprocess.Popen([str(BIN / 'tripod_gait_node'), '--ros-args', '--params-file', str(ROBOT),
                             '--params-file', str(typo)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    assert proc.stdout is not None
    seen = []
    deadline = time.monotonic() + 60
    try:
        for line in proc.stdout:
            seen.append(line)
            if 'windw_s' in line or time.monotonic() > deadline:
                break
    finally:
        proc.send_signal(signal.SIGINT)
        rest, _ = proc.communicate(timeout=30)
    text = ''.join(seen)
    assert "parameter 'windw_s'" in text and 'misspelled' in text and 'typo.yaml' in text, text + rest
    assert proc.returncode == 0, text + rest


def test_robot_yaml_holds_table_i_and_ii() -> None:
    """config/robot.yaml is the robot's params file; its Table I / II values are the model's constants
    (tdrslip_core.model.params, tdrslip_core.damper), not a second copy that may drift."""
    import math

    from hexapod_sim_node.robot_model import load_robot_config
    from tdrslip_core.damper import DAMPER_PRESETS, TABLE_II_K_T
    from tdrslip_core.model import params

    cfg = load_robot_config(ROBOT)
    assert cfg.mass == params.ROBOT_MASS_KG
    assert cfg.leg_r == params.TABLE_I_RIM_RADIUS_M and cfg.phi0_deg == params.TABLE_I_PHI0_DEG
    assert math.isclose(cfg.l0, params.TABLE_I_L0_M, abs_tol=5e-4)  # leg_l + leg_r (1 - cos phi0)
    assert cfg.k_t == TABLE_II_K_T
    assert dict(zip(cfg.damper_settings, cfg.damper_c_t, strict=True)) == DAMPER_PRESETS


def test_sim_yaml_gravity_is_the_one_the_planning_assumes() -> None:
    from tdrslip_core.model.params import SIM_GRAVITY
    from tdrslip_ros.graph import SIM_NODE
    from tdrslip_ros.io.params_files import load_yaml

    assert load_yaml(SIM, ParamsFileError)[SIM_NODE]['ros__parameters']['gravity'] == SIM_GRAVITY
