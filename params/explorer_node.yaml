# ROS-side parameters of the explorer node (the exploration itself: params/explorer.yaml).
controller: simple          # simple (publish cmd_vel with the go-to-point controller) | external
odom_frame: odom
status_rate: 2.0            # Hz, ExplorationStatus
candidates_rate: 2.0        # Hz, CandidateArray + MarkerArray
map_rate: 1.0               # Hz, nav_msgs/OccupancyGrid
time_limit: 0.0             # s of ROS time after the goal; 0 = none
max_odom_jump: 1.0          # m: odometry moving farther in one message is refused
shutdown_on_done: false     # end the node (and a required launch) with the outcome
# goal: [x, y]              # in odom_frame; otherwise /move_base_simple/goal (RViz 2D Nav Goal)
