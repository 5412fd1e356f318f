# The explorer's state, published at ~status_rate.
std_msgs/Header header
string method              # cae | gdae
string state               # waiting_for_goal | select | drive | look_around | frontier | done
string outcome             # "" while running; reached | unreachable | timeout | collision
geometry_msgs/Point goal   # map frame (the header's), m
bool has_waypoint
geometry_msgs/Point waypoint
float32 distance_travelled # m, driven by odometry
float32 elapsed            # s since the goal was received
uint32 candidates_generated
uint32 candidates_open
float32 map_area           # m^2 of known cells
float32 turn               # rad/s to turn on the spot while there is no waypoint (look_around)
uint32 matches             # scans matched to the map (map_source internal)
uint32 matches_refused     # matches refused (too few points, a poor fit, a jump): odometry kept
float32 since_progress     # s since the map distance to the goal, the known area or the best
                           # open candidate's cost last improved (the stall watch)
float32 longest_no_progress # s, the longest such time in this run so far
uint32 stalls              # stalls so far, each answered by a recovery step
string recovery            # the last step: switch | frontier | back_off | blacklist ("" none)
string recovery_outcome    # running | progress | stalled (the next step followed); "" none
