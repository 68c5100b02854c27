"""ament_python package tdrslip_hexapod: TDR-SLIP model, analysis and ROS 2 hexapod stack."""

from glob import glob

from setuptools import find_packages, setup

package_name = 'tdrslip_hexapod'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*', 'benchmarks', 'benchmarks.*']),
    package_data={'tdrslip_core': ['py.typed']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml') + glob('config/*.xml')),
        ('share/' + package_name + '/config/experiments', glob('config/experiments/*.yaml')),
        ('share/' + package_name + '/config/experiments/disturbances',
         glob('config/experiments/disturbances/*.yaml')),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
        # The rim mesh of config/robot.yaml's legs, for package:// URIs in /robot_description
        # (RViz / Foxglove on any machine with the package); test_tf checks it is up to date.
        ('share/' + package_name + '/meshes', glob('meshes/*.obj')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='tdrslip_hexapod maintainers',
    maintainer_email='maintainers@tdrslip-hexapod.invalid',
    description='TDR-SLIP template for legged running and a ROS 2 hexapod stack',
    license='BSD-3-Clause',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'tdrslip = tdrslip_ros.cli:main',
            'recorder_node = tdrslip_ros.recorder_node:main',
            'hexapod_sim_node = hexapod_sim_node.node:main',
            'tripod_gait_node = tdrslip_ros.tripod_gait_node:main',
            'planner_node = tdrslip_ros.planner_node:main',
        ],
    },
)
