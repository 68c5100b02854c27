# The pybullet simulator node (hexapod_sim_node). Load with --params-file together with
# config/robot.yaml; without ROS use hexapod_sim_node.world.load_sim_config(path).
# Rates are in sim time and must divide the physics rate (1 / physics_step_s).
hexapod_sim:
  ros__parameters:
    physics_step_s: 0.001           # s, fixed pybullet step
    solver_iterations: 20           # pybullet solver iterations per step (10-50 cost the same here:
                                    # collision detection of the 6 rims dominates a step)
    gravity: 9.81                   # m/s^2, along -z
    seed: 0                         # one seed for every disturbance and sensor noise below
    duration_s: 10.0                # s of sim time, then the run ends (0: no limit)
    real_time_factor: 0.0           # 0: as fast as possible; > 0: pace sim time to this x wall time
    # Runway: static ground from x = runway_start_x to runway_start_x + runway_length, |y| <
    # runway_width / 2, top at z = 0, cut into tiles along x; the force plates sit flush in it.
    runway_start_x: -1.0
    runway_length: 8.0
    runway_width: 4.0               # m; nothing steers the robot: running, its heading drifts 10-30 deg and
                                    # it leaves a 1 m runway sideways after ~2 m (run_offline, 1M 2 m/s)
    tile_length: 0.5
    ground_friction: 1.0            # pybullet multiplies it by the rim's robot.friction
    ground_friction_noise: 0.0      # relative s.d. of a seeded factor on the ground's friction, per run
    ground_height_noise: 0.0        # m, s.d. of a seeded height offset of each tile (plates stay at 0)
    plate_names: ['force_plate_1', 'force_plate_2']
    plate_x: [2.0, 2.61]            # m, plate centres (origin of the plate frame: top surface centre)
    plate_y: [0.0, 0.0]
    plate_length: [0.6, 0.6]        # m along x
    plate_width: [0.6, 0.6]         # m along y; 0.6 so the middle rims (robot.hip_y_middle 0.25 m) stand on them
    plate_force_noise: 0.0          # N, s.d. of seeded Gaussian noise on each force component
    plate_moment_noise: 0.0         # N m, same for each moment component
    # Initial state: body at (initial_x, initial_y), yaw initial_yaw_deg, level, dropped from just
    # above the ground; hips at initial_hip_positions (L1, L2, L3, R1, R2, R3), knees at rest.
    initial_x: 0.0
    initial_y: 0.0
    initial_yaw_deg: 0.0
    initial_hip_positions: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    initial_position_noise: 0.0     # m, s.d. of seeded offsets of initial x and y
    initial_angle_noise_deg: 0.0    # deg, s.d. of seeded offsets of initial roll, pitch, yaw
    # Publication rates (Hz of sim time).
    clock_rate: 1000.0
    joint_state_rate: 500.0
    odom_rate: 250.0
    wrench_rate: 1000.0
    diagnostics_rate: 1.0
    # Sensor topics (/joint_states, /odom, plate wrenches) RELIABLE so recordings are complete;
    # false: BEST_EFFORT, ~30 % less CPU in the simulator (acknowledgements) but may drop under load.
    reliable_sensors: true
    # Faults: each ends the run with a reason on /diagnostics.
    fall_tilt_deg: 60.0             # body roll or pitch beyond this: fell over
    command_timeout_s: 0.5          # s of sim time without a command covering the current time
    require_commands: true          # false: hips hold their initial positions, no timeout fault
    hold_torque_limit: 1.5          # N m, hip torque limit while holding position without commands
    wait_for_first_command_s: 10.0  # s of wall time to wait at t = 0 for the first command
    # A node (e.g. recorder) that must subscribe to /odom, /joint_states and the plates' wrenches
    # before the run leaves t = 0, so its bag has them from the start whatever the start order; ''
    # none. Waits up to wait_for_first_command_s, then runs anyway.
    wait_for_subscriber: ''
    command_wait_wall_s: 1.0        # s of wall time to wait for a new window when the stored one ends
    command_horizon_s: 2.0          # s: windows starting further ahead of sim time are refused (a far-future
                                    # window would count as covering the time until then)
    spin_period_steps: 5            # process incoming messages every this many physics steps
    # Set disturbances (issue 15; the disturbance experiments in config/experiments/ set them). None
    # by default. Reported on /diagnostics (disturbance_* keys) when set.
    step_down_x: 0.0                # m: the runway and plates beyond this x lie step_down_depth lower
    step_down_depth: 0.0            # m, >= 0; 0: no step
    friction_patch_x: 0.0           # m, start of a runway patch (not the plates) of different friction
    friction_patch_length: 0.0      # m along x; 0: no patch
    friction_patch_factor: 1.0      # the patch's friction over the ground's (0.5: half as grippy)
    push_time_s: 0.0                # s of sim time the push starts
    push_impulse_ns: 0.0            # N s along world x on the body (+ forward, - backward); 0: no push
    push_duration_s: 0.02           # s the push's constant force lasts (force = impulse / duration)
