# TurtleBot2 + URG-04LX: overrides of params/explorer.yaml for the explorer node.
max_odom_jump: 0.5          # m: Kobuki odometry never moves this far between messages
