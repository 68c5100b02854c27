"""The graph contract: every node, topic, joint and frame name and the shared QoS profiles.

Everything that publishes, subscribes, records, reads a bag or starts a node imports its names
from here (the launch file too); nothing spells them itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tdrslip_core.planning.tripods import HIP_JOINTS as HIP_JOINTS
from tdrslip_core.planning.tripods import KNEE_JOINTS as KNEE_JOINTS

# The legs, tripods and joint names are the gait's (tdrslip_core); the ROS side takes them from here.
from tdrslip_core.planning.tripods import LEG_NAMES as LEG_NAMES
from tdrslip_core.planning.tripods import PREDICTION_CHANNELS
from tdrslip_core.planning.tripods import TRIPOD_A as TRIPOD_A
from tdrslip_core.planning.tripods import TRIPOD_B as TRIPOD_B

PACKAGE = 'tdrslip_hexapod'

# --------------------------------------------------------------------------- nodes
SIM_NODE = 'hexapod_sim'
GAIT_NODE = 'tripod_gait'
RECORDER_NODE = 'recorder'
PLANNER_NODE = 'planner'

#: executable (setup.py console_scripts) -> node name, in the order an experiment starts them.
NODE_NAMES: dict[str, str] = {
    'hexapod_sim_node': SIM_NODE,
    'tripod_gait_node': GAIT_NODE,
    'recorder_node': RECORDER_NODE,
    'planner_node': PLANNER_NODE,
}
NODE_EXECUTABLES: tuple[str, ...] = tuple(NODE_NAMES)
CLOCK_SOURCE = 'hexapod_sim_node'  # publishes /clock; a run ends when it exits
#: Nodes that follow /clock (use_sim_time:=true). Not the planner: nothing it does depends on
#: time, and following /clock through its MultiThreadedExecutor costs it CPU every tick.
SIM_TIME_NODES: tuple[str, ...] = ('tripod_gait_node', 'recorder_node')
#: The launch file starts these planner_delay_s after the others (default 0: at once). The
#: simulator's wait_for_subscriber, which the launch file and `tdrslip experiment run` set to the
#: recorder, is what keeps t = 0 until the recorder has subscribed.
START_LAST: tuple[str, ...] = ('planner_node',)

# --------------------------------------------------------------------------- topics
CLOCK_TOPIC = '/clock'
COMMAND_TOPIC = '/hip_trajectory'
JOINT_STATES_TOPIC = '/joint_states'
ODOM_TOPIC = '/odom'
DESCRIPTION_TOPIC = '/robot_description'
PLATES_TOPIC = '/force_plates'  # std_msgs/String, latched: JSON of the plates' geometry
DIAGNOSTICS_TOPIC = '/diagnostics'
TRAJECTORY_TOPIC = '/plan/trajectory'
SUMMARY_TOPIC = '/plan/summary'
PREDICTION_TOPIC = '/plan/prediction'
GAIT_STATUS_TOPIC = '/gait/status'
TF_TOPIC = '/tf'
TF_STATIC_TOPIC = '/tf_static'


def wrench_topic(plate: str) -> str:
    """The WrenchStamped topic of force plate `plate` (e.g. force_plate_1)."""
    return f'/{plate}/wrench'


def plate_of_topic(topic: str) -> str:
    """The plate name of a wrench topic (inverse of wrench_topic)."""
    return topic.strip('/').removesuffix('/wrench')


# --------------------------------------------------------------------------- joints and frames
BASE_FRAME = 'base_link'
ODOM_FRAME = 'odom'
PLAN_FRAME = 'tdrslip_model'  # /plan/trajectory: the template's coordinates, not the robot's
PLAN_JOINTS: tuple[str, ...] = ('theta', 'phi')  # /plan/trajectory's joint_names: the model's angles

# --------------------------------------------------------------------------- message conventions
SUMMARY_NAME = 'tdrslip_plan'  # /plan/summary's status name
SIM_STATUS = SIM_NODE  # the simulator's status name in /diagnostics (its final one has end_reason)
#: /plan/prediction's layout.dim[0].label: the rows of the 5 x N array.
PREDICTION_LABEL = 'channel:' + ','.join(PREDICTION_CHANNELS)

# --------------------------------------------------------------------------- QoS
# All reliable and keep last; built on first use (module __getattr__), so that the names above load
# without rclpy (the orchestrator and the bag tools use only those).
#: COMMAND_QOS, /hip_trajectory (transient local, depth 10): a simulator that joins after the gait
#: node published its first windows (any start order) still gets them. The depth covers the
#: windows in flight: at a plan's arrival the gait node sends every window through the gait start
#: (3 with the defaults), then one a window_s; older ones are stale and the simulator drops them.
#: LATCHED_QOS (transient local, depth 1): the plan topics, /robot_description, /force_plates: the
#: last message reaches every subscriber, whenever it joins.
#: STATUS_QOS (transient local, depth 10): /gait/status, whose first statuses (waiting, standing)
#: come within milliseconds: a recorder that joins a little late still records each of them.
#: DIAGNOSTICS_QOS (transient local, depth 10): /diagnostics, room for the periodic statuses
#: before the final one.
#: FEEDBACK_ODOM_QOS (volatile, depth 250): a controller's /odom subscription (the gait node's
#: stride feedback): reliable like the simulator's sensor publishers, so no sample a touchdown is
#: measured from is lost; 1 s of 250 Hz samples queued.
_QOS: dict[str, tuple[int, bool]] = {  # name: (depth, transient local)
    'COMMAND_QOS': (10, True),
    'LATCHED_QOS': (1, True),
    'STATUS_QOS': (10, True),
    'DIAGNOSTICS_QOS': (10, True),
    'FEEDBACK_ODOM_QOS': (250, False),
}

if TYPE_CHECKING:
    from rclpy.qos import QoSProfile

    COMMAND_QOS: QoSProfile
    LATCHED_QOS: QoSProfile
    STATUS_QOS: QoSProfile
    DIAGNOSTICS_QOS: QoSProfile
    FEEDBACK_ODOM_QOS: QoSProfile


def __getattr__(name: str) -> Any:
    if name not in _QOS:
        msg = f'module {__name__!r} has no attribute {name!r}'
        raise AttributeError(msg)
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    depth, latched = _QOS[name]
    extra = {'durability': DurabilityPolicy.TRANSIENT_LOCAL} if latched else {}
    qos = QoSProfile(depth=depth, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                     **extra)
    globals()[name] = qos
    return qos
