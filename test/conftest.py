"""Shared fixtures.

Every pytest run gets its own ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST,
set before any test (and so inherited by every node subprocess), so parallel runs on one
machine never see each other and nothing leaves the machine.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


# Held for the whole pytest run: no other pytest run on this machine gets the same id.
_LEASE = None


def _lease_domain_id() -> int:
    # 1..101 are safe domain ids for Fast DDS on Linux and disjoint from the runs' ids
    # (tdrslip_ros.experiment.DOMAIN_IDS); an flock per id, as the runs lease theirs.
    global _LEASE
    from tdrslip_ros.experiment import DomainLease

    _LEASE = DomainLease(ids=range(1, 102))
    return _LEASE.domain_id


def pytest_configure(config: pytest.Config) -> None:
    if 'ROS_DOMAIN_ID' not in os.environ:
        os.environ['ROS_DOMAIN_ID'] = str(_lease_domain_id())
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    prefix = sys.prefix
    ament = os.environ.get('AMENT_PREFIX_PATH', '')
    if prefix not in ament.split(os.pathsep):
        os.environ['AMENT_PREFIX_PATH'] = os.pathsep.join(p for p in (prefix, ament) if p)
    os.environ.setdefault('MPLBACKEND', 'Agg')
    # planner_node without an atlas builds one into this cache: never the user's own (~/.cache).
    os.environ['TDRSLIP_ATLAS_CACHE'] = tempfile.mkdtemp(prefix='tdrslip_atlas_cache_')


@pytest.fixture(scope='session')
def ros_domain() -> Iterator[int]:
    """The ROS_DOMAIN_ID of this test run (isolated, loopback only)."""
    yield int(os.environ['ROS_DOMAIN_ID'])


@pytest.fixture
def rclpy_context(ros_domain: int) -> Iterator[object]:
    """A fresh rclpy context in the run's isolated domain, shut down after the test."""
    import rclpy
    from rclpy.context import Context

    context = Context()
    rclpy.init(context=context, domain_id=ros_domain)
    try:
        yield context
    finally:
        rclpy.try_shutdown(context=context)


@pytest.fixture(scope='session')
def small_1m_atlas_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """model_plans.small_1m_atlas, built once per run for every module that plans on it (read only)."""
    from model_plans import small_1m_atlas

    return small_1m_atlas(tmp_path_factory.mktemp('small_1m_atlas') / 'atlas.json')
