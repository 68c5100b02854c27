"""Offline runs of the simulator without ROS (open loop, one gait, tau_rise comparisons)."""
