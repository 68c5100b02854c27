"""Experiment files made for campaign tests."""

from __future__ import annotations

from pathlib import Path

import yaml


def infeasible_config(experiment: Path, tmp: Path) -> Path:
    """A copy of `experiment` asking the planner for 50 m/s: refused, so its run fails (named)."""
    doc = yaml.safe_load(experiment.read_text())
    doc['planner']['ros__parameters']['speed'] = 50.0
    path = tmp / 'infeasible_50mps.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path
