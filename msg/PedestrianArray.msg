# Ground-truth pedestrians published by the simulator (for analysis: distance to people).
std_msgs/Header header
cae_explore/Pedestrian[] pedestrians
