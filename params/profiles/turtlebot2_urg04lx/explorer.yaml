# TurtleBot2 (Kobuki base) with a Hokuyo URG-04LX (240 deg, 5.6 m, 10 Hz, 683 beams) on the
# top plate: overrides of params/explorer.yaml for the explorer node (robot.launch loads
# this after the defaults). The nodes read the laser mount from these parameters (base_link
# frame, m and rad): measure yours, or launch with laser_mount:=tf to take it from TF.
laser_x: 0.0                # m ahead of base_link (URG-04LX centred on the top plate)
laser_y: 0.0                # m
laser_yaw: 0.0              # rad (upside down: laser_upside_down: true)
max_odom_jump: 0.5          # m: Kobuki odometry never moves this far between messages
clusters:
  robot_radius: 0.177       # m, Kobuki
frontier:
  robot_radius: 0.177
