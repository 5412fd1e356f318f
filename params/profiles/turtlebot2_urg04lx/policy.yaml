# TurtleBot2 + URG-04LX: overrides of params/policy.yaml for the policy node.
max_odom_jump: 0.5          # m
safety_stale_after: 0.25    # s: 2.5 scan periods of a 10 Hz laser
safety_margin: 0.08         # m
