# TurtleBot2 + UTM-30LX: overrides of params/policy.yaml for the policy node.
laser_x: 0.0
laser_y: 0.0
laser_yaw: 0.0
robot_radius: 0.177
v_max: 0.5
w_max: 1.5
a_max: 0.8
alpha_max: 2.0
safety_stale_after: 0.1     # s: 4 scan periods of a 40 Hz laser
safety_margin: 0.08
