"""Start the tdrslip_hexapod node graph, every node loading the same params file.

    ros2 launch tdrslip_hexapod experiment.launch.py params_file:=/path/to/params.yaml

Params files use the standard format (``node_name:`` or ``/**:`` then ``ros__parameters:``), so
one file can carry the parameters of every node. Without ``params_file`` the nodes start with
their declared defaults. Needs a ROS 2 installation with launch_ros (not on PyPI); the nodes
themselves also run without it, through their console entry points.
"""

from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.launch_context import LaunchContext
from launch.launch_description import LaunchDescription
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

PACKAGE = 'tdrslip_hexapod'

# Executables (console_scripts in setup.py) started by this launch file, in start order.
NODE_EXECUTABLES = ('recorder_node',)


def _nodes(context: LaunchContext) -> list[Node]:
    params_file = LaunchConfiguration('params_file').perform(context)
    parameters = [params_file] if params_file else []
    return [
        Node(package=PACKAGE, executable=executable, parameters=parameters, output='screen')
        for executable in NODE_EXECUTABLES
    ]


def generate_launch_description() -> LaunchDescription:
    return LaunchDescription([
        DeclareLaunchArgument(
            'params_file',
            default_value='',
            description='ROS 2 params file loaded by every node ("" = node defaults)',
        ),
        OpaqueFunction(function=_nodes),
    ])
