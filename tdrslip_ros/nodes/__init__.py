"""The ROS 2 nodes (planner, tripod gait, recorder, bag player) and their message helpers."""
