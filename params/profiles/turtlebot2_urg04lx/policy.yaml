# TurtleBot2 + URG-04LX: overrides of params/policy.yaml for the policy node.
laser_x: 0.0
laser_y: 0.0
laser_yaw: 0.0
robot_radius: 0.177         # m, Kobuki
v_max: 0.5                  # m/s: below Kobuki's 0.7, what the policy was trained for
w_max: 1.5                  # rad/s
a_max: 0.8                  # m/s^2 (kobuki_velocity_smoother's default accel_lim_v 1.0)
alpha_max: 2.0              # rad/s^2
safety_stale_after: 0.25    # s: 2.5 scan periods of a 10 Hz laser
safety_margin: 0.08         # m
