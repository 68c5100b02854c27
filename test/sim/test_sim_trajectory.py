"""Hip command windows: sampling, replacement, hold and timeout (no ROS, no pybullet)."""

from __future__ import annotations

import numpy as np
import pytest

from hexapod_sim_node.trajectory import HipCommander, HipTrajectory, TrajectoryError


def test_hermite_reproduces_a_cubic_and_its_derivative():
    t = np.array([1.0, 1.3, 2.0])
    a = np.linspace(0.5, 1.5, 6)

    def q(t):
        return np.outer(t**3 - 2 * t, a)

    def v(t):
        return np.outer(3 * t**2 - 2, a)

    traj = HipTrajectory()
    traj.insert(t, q(t), v(t), np.ones((3, 6)))
    for tt in (1.0, 1.1, 1.77, 2.0):
        pos, vel, eff = traj.sample(tt)
        assert pos == pytest.approx(q(np.array([tt]))[0], abs=1e-12)
        assert vel == pytest.approx(v(np.array([tt]))[0], abs=1e-12)
        assert eff == pytest.approx(np.ones(6))
    assert traj.sample(0.99) is None and traj.sample(2.01) is None


def test_newer_window_replaces_from_its_start():
    traj = HipTrajectory()
    traj.insert(np.array([0.0, 1.0, 2.0]), np.zeros((3, 6)))
    traj.insert(np.array([1.5, 3.0]), np.ones((2, 6)))
    assert len(traj) == 4  # 0, 1 kept; 2 replaced; 1.5, 3 added
    assert traj.end_time == 3.0
    assert traj.sample(3.0)[0] == pytest.approx(np.ones(6))


@pytest.mark.parametrize(('t', 'q', 'match'), [
    (np.array([]), np.zeros((0, 6)), 'no points'),
    (np.array([0.0, 0.0]), np.zeros((2, 6)), 'strictly increase'),
    (np.array([0.0]), np.zeros((1, 5)), 'shape'),
    (np.array([0.0]), np.full((1, 6), np.nan), 'finite'),
])
def test_bad_windows_are_rejected(t, q, match):
    with pytest.raises(TrajectoryError, match=match):
        HipTrajectory().insert(t, q)


def test_commander_holds_then_times_out():
    cmd = HipCommander(np.full(6, 0.1), timeout_s=0.5, hold_torque_limit=1.5)
    sp = cmd.setpoint(0.0, np.zeros(6))
    assert not sp.covered and sp.torque_limit == 1.5 and sp.position == pytest.approx(np.full(6, 0.1))
    cmd.trajectory.insert(np.array([0.1, 0.2]), np.ones((2, 6)))
    assert cmd.setpoint(0.15, np.zeros(6)).covered
    assert not cmd.timed_out(0.15)
    sp = cmd.setpoint(0.25, np.full(6, 0.9))
    assert not sp.covered and sp.position == pytest.approx(np.full(6, 0.9))
    assert not cmd.timed_out(0.7)
    assert cmd.timed_out(0.75)


def _commander() -> HipCommander:
    cmd = HipCommander(np.zeros(6), timeout_s=0.5, hold_torque_limit=1.5)
    cmd.accept(np.array([0.0, 1.0]), np.zeros((2, 6)), None, None, now=0.0, horizon_s=2.0, speed_limit=40.0)
    return cmd


@pytest.mark.parametrize(('t', 'q', 'v', 'now', 'reason'), [
    (np.array([0.0, 0.2]), np.zeros((2, 6)), None, 0.5, 'stale'),
    (np.array([30.0, 31.0]), np.zeros((2, 6)), None, 0.5, 'beyond horizon'),
    (np.array([1.5, 2.0]), np.zeros((2, 6)), None, 0.5, 'gap'),
    (np.array([0.9, 1.5]), np.full((2, 6), 1e300), None, 0.5, 'motor envelope'),
    (np.array([0.9, 1.5]), np.zeros((2, 6)), np.full((2, 6), 1e300), 0.5, 'motor envelope'),
    (np.array([0.9, 1.5]), np.array([[0.0] * 6, [500.0] * 6]), None, 0.5, 'motor envelope'),
])
def test_commander_refuses_windows_and_keeps_the_stored_ones(t, q, v, now, reason):
    cmd = _commander()
    with pytest.raises(TrajectoryError) as info:
        cmd.accept(t, q, v, None, now=now, horizon_s=2.0, speed_limit=40.0)
    assert info.value.reason == reason
    assert cmd.trajectory.start_time == 0.0 and cmd.trajectory.end_time == 1.0


def test_commander_takes_a_window_that_continues_or_overlaps():
    cmd = _commander()
    cmd.accept(np.array([1.0, 1.5]), np.full((2, 6), 0.5), None, None, now=0.5, horizon_s=2.0,
               speed_limit=40.0)
    cmd.accept(np.array([0.4, 2.0]), np.full((2, 6), 0.5), None, None, now=0.5, horizon_s=2.0,
               speed_limit=40.0)
    assert cmd.trajectory.end_time == 2.0
