# The robot touching a wall or a pedestrian, from the simulator (cae_sim), once when the
# contact starts. SI units (REP 103).
Header header                 # stamp: ROS time of the contact; frame_id: the world frame
string kind                   # wall, polygon, circle, map (an occupied cell) or pedestrian
int32 index                   # the thing within its kind (a pedestrian: its index in
                              # /pedestrians); -1 for a map cell
geometry_msgs/Point position  # the robot's ground-truth position, m
