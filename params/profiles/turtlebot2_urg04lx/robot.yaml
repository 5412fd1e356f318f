# TurtleBot2 (Kobuki base) with a Hokuyo URG-04LX (240 deg, 5.6 m, 10 Hz, 683 beams) on the
# top plate: overrides of params/robot.yaml (robot.launch loads this after the defaults into
# both nodes' ~robot). Measure your laser mount (base_link frame, m and rad), or launch with
# laser_mount:=tf to take it from TF.
radius: 0.177               # m, Kobuki
v_max: 0.5                  # m/s: below Kobuki's 0.7, what the policy was trained for
w_max: 1.5                  # rad/s
a_max: 0.8                  # m/s^2 (kobuki_velocity_smoother's default accel_lim_v 1.0)
alpha_max: 2.0              # rad/s^2
laser_x: 0.0                # m ahead of base_link (URG-04LX centred on the top plate)
laser_y: 0.0                # m
laser_yaw: 0.0              # rad (upside down: laser_upside_down: true)
