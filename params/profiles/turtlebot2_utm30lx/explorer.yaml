# TurtleBot2 (Kobuki base) with a Hokuyo UTM-30LX (270 deg, 30 m, 40 Hz, 1081 beams):
# overrides of params/explorer.yaml for the explorer node (robot.launch loads this after
# the defaults). The mount is read from these parameters, in base_link, m and rad (or
# from TF with laser_mount:=tf).
laser_x: 0.0
laser_y: 0.0
laser_yaw: 0.0
max_odom_jump: 0.5
clusters:
  robot_radius: 0.177
frontier:
  robot_radius: 0.177
