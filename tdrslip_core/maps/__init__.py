"""The touchdown return map, its fixed points and the atlas of them over (speed, damper, torque)."""
