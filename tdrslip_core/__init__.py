"""TDR-SLIP model and its analysis: pure numerics, no ROS, no pybullet, no I/O."""

from __future__ import annotations

__version__ = '0.1.0'
