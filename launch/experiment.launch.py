"""Start the tdrslip_hexapod node graph, every node loading the same params file.

    ros2 launch tdrslip_hexapod experiment.launch.py params_file:=/path/to/params.yaml

The simulator owns time (it publishes /clock); every other node runs with use_sim_time:=true.
Params files use the standard format (``node_name:`` or ``/**:`` then ``ros__parameters:``), so
one file can carry the parameters of every node; without ``params_file`` each node starts with
its declared defaults (the simulator's are config/robot.yaml and config/sim.yaml). The gait node
moves the hips only once a plan is latched on /plan/trajectory and /plan/summary. Needs a ROS 2
installation with launch_ros (not on PyPI); the nodes also run without it, through their console
entry points.
"""

from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.launch_context import LaunchContext
from launch.launch_description import LaunchDescription
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

PACKAGE = 'tdrslip_hexapod'

# Executables (console_scripts in setup.py) started by this launch file, in start order.
NODE_EXECUTABLES = ('hexapod_sim_node', 'tripod_gait_node', 'recorder_node')

# The node that publishes /clock; it must not itself wait for /clock.
CLOCK_SOURCE = 'hexapod_sim_node'


def _nodes(context: LaunchContext) -> list[Node]:
    params_file = LaunchConfiguration('params_file').perform(context)
    nodes = []
    for executable in NODE_EXECUTABLES:
        parameters: list[object] = [{'use_sim_time': executable != CLOCK_SOURCE}]
        if params_file:
            parameters.append(params_file)
        nodes.append(Node(package=PACKAGE, executable=executable, parameters=parameters, output='screen'))
    return nodes


def generate_launch_description() -> LaunchDescription:
    return LaunchDescription([
        DeclareLaunchArgument(
            'params_file',
            default_value='',
            description='ROS 2 params file loaded by every node ("" = node defaults)',
        ),
        OpaqueFunction(function=_nodes),
    ])
