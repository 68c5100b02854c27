"""The hexapod's legs as the gait sees them: names, order and the two alternating tripods.

Arrays over legs (hip commands, joint states) are in LEG_NAMES order everywhere; the joint
and topic names built from these live in tdrslip_ros.graph.
"""

from __future__ import annotations

LEG_NAMES: tuple[str, ...] = ('L1', 'L2', 'L3', 'R1', 'R2', 'R3')
TRIPOD_A: tuple[str, ...] = ('L1', 'R2', 'L3')
TRIPOD_B: tuple[str, ...] = ('R1', 'L2', 'R3')
TRIPOD_LEGS = len(TRIPOD_A)  # legs in stance together; the model's torque is shared among them
