# The robot description (cae_explore.robot.RobotDescription), loaded by the launch files
# into both the explorer's and the policy's ~robot namespace. Units: m, s, rad.
# Defaults: TurtleBot2 (Kobuki base) with the laser on base_link's origin.
radius: 0.177               # m, footprint radius (Kobuki: 0.354 m across), (0, 5]
v_max: 0.7                  # m/s, largest speed, (0, 10]
w_max: 3.141592653589793    # rad/s, largest turn rate (180 deg/s), (0, 20]
a_max: 1.0                  # m/s^2 between consecutive commands, > 0
alpha_max: 2.0              # rad/s^2, > 0
laser_x: 0.0                # m ahead of base_link, [-5, 5] (used with laser_mount: parameters)
laser_y: 0.0                # m left of base_link, [-5, 5]
laser_yaw: 0.0              # rad, [-7, 7]
laser_upside_down: false    # rolled over: its beam angles are mirrored
