# The hexapod robot: one place for its parameters (URDF generation, the simulator's
# spring-damper legs and hip motors, and the mapping to dimensionless TDR-SLIP parameters).
# Standard ROS 2 params format: every node can load it with --params-file; without ROS use
# hexapod_sim_node.robot_model.load_robot_config(path).
#
# Frames: body x forward, y left, z up; the body origin is its centre of mass.
# Leg (paper Table I, Fig. 7): hip motor joint -> upper beam of length leg_l -> passive
# revolute joint (torsional spring k_t, damper c_t of the chosen `damper` setting) -> half-circular
# rim of radius leg_r. The passive joint lies on the rim circle; the line joint->rim centre makes
# the angle phi with the beam (joint->hip), phi = phi0 at rest. Standing with the beam vertical the
# hip is at l0 = leg_l + leg_r (1 - cos phi0) = 0.146 m (Table I "leg length").
/**:
  ros__parameters:
    robot:
      mass: 2.9                       # kg, whole robot (body + 6 legs); not given in the paper
      body_size: [0.5, 0.2, 0.05]     # m, box (length x, width y, height z); box inertia
      hip_x: [0.2, 0.0, -0.2]         # m, hip positions along x for legs 1 (front), 2, 3 (rear)
      hip_y: 0.125                    # m, |y| of the front and rear hips (legs just outside the body)
      hip_y_middle: 0.25              # m, |y| of the middle hips: twice hip_y puts each tripod's load
                                      # centre on the centre line (no roll moment each stance; the paper
                                      # gives no hip positions; docs/decisions.md, Issue 14)
      leg_l: 0.111                    # m, hip to passive joint (upper beam)
      leg_r: 0.070                    # m, rim radius (Table I)
      leg_width: 0.030                # m, rim width (Table I)
      leg_bar_width: 0.018            # m, beam width (Table I)
      phi0_deg: 60.0                  # deg, rest angle of the passive joint (Table I "damper position")
      leg_mass: 0.26                  # kg per leg (Table I)
      rim_mass: 0.18                  # kg of leg_mass in the rim (thin half ring, I_joint = 2 m r^2);
                                      # gives k_t / I = (63 rad/s)^2 as Table II's free vibration
      k_t: 7.0                        # N m/rad, torsional spring per leg
      damper: '1M'                    # leg setting, one of damper_settings
      damper_settings: ['none', '200k', '500k', '1M']
      damper_c_t: [0.0, 0.069, 0.1036, 0.1674]   # N m s/rad per leg (Table II measured c_t)
      hip_kp: 60.0                    # N m/rad, hip PD: the 6 N m motor saturates at 0.1 rad of tracking
                                      # error, small against the 0.6-0.9 rad a stance sweeps
      hip_kd: 0.8                     # N m s/rad: damping ratio ~0.8 with the leg's 4.5e-3 kg m^2 about the hip
      hip_torque_limit: 6.0           # N m, stall torque of a hip motor
      hip_speed_limit: 40.0           # rad/s, no-load speed (torque falls linearly to 0 there). The
                                      # planner keeps every plan's hip speed and torque over the whole leg
                                      # cycle inside this torque-speed line (tdrslip_core.planning.planner
                                      # .RobotLimits): beyond it the legs lag the schedule.
      friction: 0.9                   # rim lateral friction (pybullet multiplies it by the ground's)
      rolling_friction: 0.0           # rim rolling friction (m)
      # The rims' rubber tread (pybullet contactStiffness / contactDamping; 0: rigid contact, whose
      # touchdowns put the legs' momentum into the plates within one step): a 3 mm Shore 60A tread,
      # derived by benchmarks/rim_contact.py (docs/decisions.md, issue 11, has the alternatives).
      rim_contact_stiffness: 453000.0 # N/m
      rim_contact_damping: 51.5       # N s/m
