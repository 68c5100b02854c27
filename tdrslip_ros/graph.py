"""Names and QoS shared by the nodes that talk over one topic (import them, do not copy them)."""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

COMMAND_TOPIC = '/hip_trajectory'

#: /hip_trajectory: reliable and transient local, so a simulator that joins after the gait node
#: published its first windows (any start order) still gets them. The depth covers the windows in
#: flight: at a plan's arrival the gait node sends every window through the gait start (3 with the
#: defaults), then one a window_s; older ones are stale and the simulator drops them.
COMMAND_QOS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)

ODOM_TOPIC = '/odom'

#: A controller's /odom subscription (the gait node's stride_feedback): reliable like the simulator's
#: sensor publishers, so no sample a touchdown is measured from is lost; 1 s of 250 Hz samples queued.
FEEDBACK_ODOM_QOS = QoSProfile(depth=250, history=HistoryPolicy.KEEP_LAST,
                               reliability=ReliabilityPolicy.RELIABLE)
