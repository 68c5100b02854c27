"""The names the gait shares with the ROS graph: the legs (order, the two alternating tripods), the
joint names that follow from them, and the channels of a stride prediction.

Arrays over legs (hip commands, joint states) are in LEG_NAMES order everywhere;
tdrslip_ros.graph re-exports these names with the topic and frame names of the ROS graph. No
imports: the graph's users (the launch file, the orchestrator) load it for its names alone.
"""

from __future__ import annotations

LEG_NAMES: tuple[str, ...] = ('L1', 'L2', 'L3', 'R1', 'R2', 'R3')
TRIPOD_A: tuple[str, ...] = ('L1', 'R2', 'L3')
TRIPOD_B: tuple[str, ...] = ('R1', 'L2', 'R3')
TRIPOD_LEGS = len(TRIPOD_A)  # legs in stance together: the model's single leg is a tripod
HIP_JOINTS: tuple[str, ...] = tuple(f'{leg}_hip' for leg in LEG_NAMES)  # the motors, command order
KNEE_JOINTS: tuple[str, ...] = tuple(f'{leg}_knee' for leg in LEG_NAMES)  # the passive spring joints
#: Rows of a model stride's prediction (gait.StridePrediction; /plan/prediction's layout label).
PREDICTION_CHANNELS: tuple[str, ...] = ('t_s', 'vx_mps', 'vz_mps', 'fx_n', 'fz_n')
