"""One run of an experiment: the whole tdrslip_hexapod node graph (what `tdrslip experiment run` starts).

    ros2 launch tdrslip_hexapod experiment.launch.py experiment:=tdr_1m_2p0mps seed:=1 \\
        output:=/tmp/tdr_1m_2p0mps/run_1/bag

Arguments
- ``experiment``: a file of share/tdrslip_hexapod/config/experiments (name without .yaml) or a
  path to an experiment params file (default tdr_1m_2p0mps).
- ``seed`` (default: the first of ``experiment.seeds``) and ``duration_s`` (default
  ``experiment.duration_s``): the simulator's, for this run.
- ``output``: the recorder's bag directory, must not exist ('' = results/bags/<timestamp>).
- ``planner_delay_s`` (default 0): wall seconds between starting the other nodes and the
  planner. Any start order runs (/hip_trajectory and /plan/* are latched, test_start_order.py),
  and the simulator holds t = 0 until the recorder has subscribed (wait_for_subscriber, set here),
  so the bag holds the whole run without a delay; a delay only staggers the start-up's CPU.

Every node loads config/robot.yaml, config/sim.yaml and the experiment file, in that order, plus
node-scoped overrides (``-p hexapod_sim:seed:=S``; an unscoped ``-p`` would lose against
sim.yaml's own ``hexapod_sim:`` section); use_sim_time:=true for the gait node and the recorder,
false for the simulator, which owns /clock, and for the planner (as `tdrslip experiment run`).
The launch ends when the simulator exits (duration reached or a fault); launch then stops the
other nodes with SIGINT, so the recorder closes its bag. Needs a ROS 2 installation with
launch_ros (not on PyPI); without it use `tdrslip experiment run`.
"""

from pathlib import Path

import yaml
from ament_index_python.packages import get_package_share_directory
from launch.actions import DeclareLaunchArgument, EmitEvent, OpaqueFunction, RegisterEventHandler, TimerAction
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.launch_context import LaunchContext
from launch.launch_description import LaunchDescription
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

# The executables, their node names, which follow /clock and which start last: the graph contract
# (planner_node starts planner_delay_s after the others, see the docstring).
from tdrslip_ros.graph import (
    CLOCK_SOURCE,
    NODE_EXECUTABLES,
    NODE_NAMES,
    PACKAGE,
    SIM_TIME_NODES,
    START_LAST,
)


def _experiment_file(share: Path, value: str) -> Path:
    path = Path(value)
    if path.suffix != '.yaml':
        path = share / 'config' / 'experiments' / f'{value}.yaml'
    if not path.is_file():
        msg = f'experiment: no experiment file {path}'
        raise RuntimeError(msg)
    return path


def _nodes(context: LaunchContext) -> list[object]:
    share = Path(get_package_share_directory(PACKAGE))
    experiment = _experiment_file(share, LaunchConfiguration('experiment').perform(context))
    section = yaml.safe_load(experiment.read_text())['experiment']['ros__parameters']
    seed = LaunchConfiguration('seed').perform(context) or str(section['seeds'][0])
    duration = LaunchConfiguration('duration_s').perform(context) or repr(float(section['duration_s']))
    output = LaunchConfiguration('output').perform(context)
    delay = float(LaunchConfiguration('planner_delay_s').perform(context))
    files = [str(share / 'config' / 'robot.yaml'), str(share / 'config' / 'sim.yaml'), str(experiment)]
    wanted = [exe for exe in NODE_EXECUTABLES if exe in section.get('nodes', NODE_EXECUTABLES)]

    actions: list[object] = []
    later: list[object] = []
    for exe in wanted:
        name = NODE_NAMES[exe]
        overrides = {'use_sim_time': 'true' if exe in SIM_TIME_NODES else 'false'}
        if exe == CLOCK_SOURCE:
            overrides.update(seed=seed, duration_s=duration)
            if 'recorder_node' in wanted:  # hold t = 0 until the recorder listens: a bag from t = 0
                overrides['wait_for_subscriber'] = NODE_NAMES['recorder_node']
        if exe == 'recorder_node' and output:
            overrides['output'] = output
        ros_arguments: list[str] = []
        for key, value in overrides.items():
            ros_arguments += ['-p', f'{name}:{key}:={value}']
        node = Node(package=PACKAGE, executable=exe, name=name, parameters=files,
                    ros_arguments=ros_arguments, output='screen')
        (later if exe in START_LAST else actions).append(node)
        if exe == CLOCK_SOURCE:
            actions.append(RegisterEventHandler(OnProcessExit(
                target_action=node,
                on_exit=[EmitEvent(event=Shutdown(reason='the simulator ended the run'))])))
    if later and delay > 0.0:
        actions.append(TimerAction(period=delay, actions=later))
    else:
        actions += later
    return actions


def generate_launch_description() -> LaunchDescription:
    return LaunchDescription([
        DeclareLaunchArgument('experiment', default_value='tdr_1m_2p0mps',
                              description='experiment name (config/experiments) or path to its params file'),
        DeclareLaunchArgument('seed', default_value='',
                              description="simulator seed ('' = experiment.seeds[0])"),
        DeclareLaunchArgument('duration_s', default_value='',
                              description="sim seconds of the run ('' = experiment.duration_s)"),
        DeclareLaunchArgument('output', default_value='',
                              description="recorder bag dir, must not exist ('' = results/bags/<time>)"),
        DeclareLaunchArgument('planner_delay_s', default_value='0.0',
                              description='wall seconds before the planner starts (0: with the others)'),
        OpaqueFunction(function=_nodes),
    ])
