# One simulated pedestrian, in the world (map) frame. SI units (REP 103).
uint32 id
geometry_msgs/Point position     # m
geometry_msgs/Vector3 velocity   # m/s
float32 radius                   # m
