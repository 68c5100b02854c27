# Experiment rslip_1p5mps: R-SLIP: legs without oil (spring only, c_t = 0); the planner plans R-SLIP (tau = 0),
# running at 1.5 m/s (paper Section IV: 1.5 and 2 m/s x {no oil, 500k, 1M}, five runs each).
#
# Standard ROS 2 params file: every node loads it directly, after the robot and simulator files:
#   <node> --ros-args --params-file config/robot.yaml --params-file config/sim.yaml \
#          --params-file config/experiments/rslip_1p5mps.yaml [-p node_name:key:=value ...]
# Later files override earlier ones per parameter (this file's robot.damper wins over robot.yaml's);
# a node's own section wins over /**, and so does a -p scoped to the node over every file (an
# unscoped -p key:=value counts as /** and loses against e.g. sim.yaml's hexapod_sim: seed). Per node
# and run `tdrslip experiment run` adds use_sim_time (true for the gait node and the recorder), hexapod_sim:seed
# and :duration_s (from the experiment section) and recorder:output (DIR/run_k/bag).
# launch/experiment.launch.py starts the same graph.

# Every node: the robot's leg setting. The simulator builds its spring-damper legs from it;
# the planner's robot.* parameters carry it too.
/**:
  ros__parameters:
    robot:
      damper: 'none'                       # one of robot.damper_settings in config/robot.yaml

# planner_node: plans the stable fixed point at the requested speed, latched on /plan/*.
planner:
  ros__parameters:
    speed: 1.5                             # m/s, requested average forward speed
    damper: 'none'                         # none | 500k | 1M | a c_t value; same leg setting as robot.damper
    atlas: ''                              # atlas file (tdrslip atlas); '' = search afresh (~30-60 s a plan)
    criterion: 'anchor_similar_ics'        # the paper's similar-ICs choice (touchdown states closest across
                                           # none / 500k / 1M at this speed, so the settings compare like with
                                           # like) among the points the robot can run (robot limits of
                                           # config/robot.yaml) that the anchor model (config/anchor.yaml)
                                           # predicts run at the request and fly as planned: plain similar_ics
                                           # plans fly 48-59 % and the robot 61-70 % (docs/decisions.md)

# hexapod_sim_node: owns /clock. duration_s and seed come from the experiment section below,
# per run; everything else from config/sim.yaml except what is set here.
hexapod_sim:
  ros__parameters:
    real_time_factor: 0.0                  # as fast as it can: 2.75-4.55x real time on 2 shared cores (two
                                           # 18-run campaigns, median 4.0x), every message recorded. 1.0 paces
                                           # it at real time.
    clock_rate: 100.0                      # Hz of sim time: the gait node and the recorder follow /clock
                                           # (use_sim_time); rclpy's executor costs each ~0.5 ms of CPU a tick
                                           # (at 250 Hz and 3x real time, 0.4 of a core each). The motion does
                                           # not depend on it (same bag at 100, 250, 1000 Hz; the recorder's log
                                           # times step by 10 ms); the sensors keep their rates.
    wait_for_first_command_s: 300.0        # s wall: the simulator holds t = 0 until the planner's first
                                           # plan reaches the gait node (planning afresh takes ~30-60 s)
    # Run-to-run variation, all drawn from the run's seed (config/sim.yaml has none, so every
    # run would be identical); the same seeds in all six experiments give every leg setting the
    # same disturbances.
    ground_friction_noise: 0.05            # relative s.d. of the ground friction factor per run
    ground_height_noise: 0.001             # m, s.d. of each runway tile's height (plates stay at 0)
    initial_position_noise: 0.005          # m, s.d. of the initial x and y
    initial_angle_noise_deg: 0.5           # deg, s.d. of the initial roll, pitch and yaw
    plate_force_noise: 0.5                 # N, s.d. of the plates' force noise per component
    plate_moment_noise: 0.05               # N m, same for the moments
    # Force plates for the running experiments: larger than config/sim.yaml's so that whole strides
    # land on them. Nothing steers the robot; after the 2 s start-up its heading drifts and at the
    # plates it is up to ~0.6 m off the centre line (campaign runs), so the plates span |y| <= 0.8 m;
    # 2 x 0.8 m along x hold ~5-7 model strides at 1.5-2 m/s (stride ~0.2-0.27 m).
    plate_x: [2.1, 2.91]                   # m, plate centres (x = 1.7 to 3.31)
    plate_length: [0.8, 0.8]               # m along x
    plate_width: [1.6, 1.6]                # m along y
    runway_length: 12.0                    # m from x = -1: the robot runs up to ~2.8 m/s and must not
    runway_width: 6.0                      # leave the runway (x = 7, |y| = 2 with sim.yaml's) before the end

# tripod_gait_node: turns the plan into /hip_trajectory windows (defaults of the node otherwise).
tripod_gait:
  ros__parameters:
    use_sim_time: true

# recorder_node: one rosbag2/MCAP bag per run; output is set per run (DIR/run_k/bag).
recorder:
  ros__parameters:
    use_sim_time: true                     # log times in sim time
    topics: ['/plan/trajectory', '/plan/summary', '/plan/prediction', '/joint_states', '/odom',
             '/force_plate_1/wrench', '/force_plate_2/wrench', '/hip_trajectory', '/gait/status',
             '/diagnostics', '/robot_description']

# The orchestration (tdrslip_ros.orchestration.experiment); no node has this name, so the nodes ignore it.
experiment:
  ros__parameters:
    duration_s: 4.5                        # s of sim time per run (passed to the simulator as duration_s):
                                           # start-up ramp, then running across both force plates
                                           # (x = 1.7 to 3.31 m) with room to spare on the runway
    runs: 5                                # runs of this experiment (tdrslip experiment run --runs N: first N)
    seeds: [1, 2, 3, 4, 5]                 # simulator seed of each run, in order; at least `runs` of them
    nodes: ['hexapod_sim_node', 'tripod_gait_node', 'recorder_node', 'planner_node']
                                           # executables started per run (ros2 run tdrslip_hexapod <exe>);
                                           # planner_node is started last, once the rest of the graph is up
    graph_timeout_s: 120.0                 # s wall for every node to join the graph
    run_timeout_s: 900.0                   # s wall from the graph being up to the simulator's exit
    stop_timeout_s: 20.0                   # s wall after SIGINT before SIGTERM, then as long before SIGKILL
