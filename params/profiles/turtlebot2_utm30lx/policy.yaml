# TurtleBot2 + UTM-30LX: overrides of params/policy.yaml for the policy node.
max_odom_jump: 0.5          # m
safety_stale_after: 0.1     # s: 4 scan periods of a 40 Hz laser
safety_margin: 0.08         # m
