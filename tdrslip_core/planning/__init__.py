"""From fixed points to plans: planner, tripod gait schedule, stride-to-stride control, anchor corrections."""
