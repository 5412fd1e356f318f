# Parameters of the explorer node (cae_explorer), all private. Units: m, s, rad unless said.
# Equal to the dataclass defaults (cae_explore.node_params.ExplorerNodeParams and
# cae_explore.planning.ExplorerParams; a test keeps them so). The robot (its radius, limits
# and laser mount) is ~robot: params/robot.yaml. Where the CAE paper gives no value the
# choice is ours (see the docstrings of cae_explore.perception.clusters and
# cae_explore.planning.*); GDAE's values are those of its published code.
# --- the node
controller: simple          # simple: publish cmd_vel (go-to-point) | external: only ~waypoint
odom_frame: odom            # odometry's frame (and ~waypoint's and ~people's)
map_frame: map              # the map's, the goal's and ~status's (REP 105); starts as odom
map_source: internal        # internal: scan matching to this node's map, publishes map and
                            # TF map -> odom | external: a SLAM node publishes both (map,
                            # TF); this node builds no map
transform_tolerance: 0.1    # s the published map -> odom is dated past its scan
status_rate: 2.0            # Hz, ~status (ExplorationStatus)
candidates_rate: 2.0        # Hz, ~candidates, ~candidate_markers, ~trajectory
map_rate: 1.0               # Hz, map (nav_msgs/OccupancyGrid)
time_limit: 0.0             # s of ROS time after the goal, 0 = none (then outcome timeout)
max_odom_jump: 1.0          # m: odometry moving farther in one message is refused
odom_settle_time: 1.0       # s (wall clock) the odometry after a refused jump must agree
                            # with itself before it is taken as the new stream, [0, 60]
max_no_return_time: 0.5     # s (wall clock) of scans with no hit at all (+inf / beyond
                            # range_max) before the laser counts as blind, [0, 60]
max_goal_distance: 200.0    # m from the robot: farther goals are refused, (0, 5000]
end_on_contact: true        # a contact on `contacts` (the simulator's) ends the run: collision
scan_odom_tolerance: 0.1    # s, [0, 1]: each scan is mapped with the odometry pose at its own
                            # stamp (interpolated); a stamp this far past the newest odometry is
                            # extrapolated, farther is skipped with a warning
shutdown_on_done: false     # end the node (and a required launch) with the outcome
laser_mount: parameters     # parameters: ~robot/laser_* | tf: from the odometry's child
                            # frame to the scan's frame_id
world: ""                   # run name published on /cae_explore/run_info (latched, for bags)
seed: 0                     # recorded in /cae_explore/run_info
shield: true                # controller simple: its commands pass the time-to-collision shield
# goal: [x, y]              # in map_frame; otherwise /move_base_simple/goal (RViz 2D Nav Goal)
# --- the exploration (cae_explore.planning.ExplorerParams)
method: cae                 # cae (cluster points + CAE heuristic) | gdae (POIs + GDAE heuristic) | frontier (frontiers alone)
goal_tolerance: 1.0         # the goal counts as reached this near, m (GDAE 1.5)
reach_radius: 0.75          # a waypoint counts as reached this near, m
goal_sight_range: 5.0       # the goal itself becomes the waypoint when visible this near, m
reselect_period: 2.0        # s between checks for a clearly cheaper candidate
progress_timeout: 40.0      # s without getting progress_delta closer to the goal = local optimum
progress_delta: 0.5         # m
frozen_window: 20.0         # s of positions looked at for "frozen"
frozen_spread: 0.16         # m: std of x and y below this = frozen (GDAE)
blacklist_radius: 1.5       # m round the robot given up on at a local optimum
look_around_time: 8.0       # s turning on the spot when no candidate is open
waypoint_timeout: 60.0      # s on one waypoint before giving up on it
back_off_distance: 2.0      # m back along the robot's track: the recovery ladder's back_off
map_update_distance: 0.0    # m moved since the last map update that triggers one
map_update_angle: 0.0       # rad turned since then that triggers one
map_update_period: 0.0      # s since then that triggers one (0, 0, 0: every scan)
known_way_ratio: 1.5        # CAE drives the goal's known way once its cell is known free
                            #   and that way is at most this x the map distance (0: never), [0, 100]
clusters:
  fov_deg: 180.0            # frontal field for candidates, deg
  bin_deg: 1.0              # canonical bin width, deg
  window_min: 0.3           # normalised range window r / range_max ...
  window_max: 0.95          # ... for clustering
  eps: 0.5                  # DBSCAN radius, m
  min_samples: 3            # DBSCAN core size, bins
  scale: 0.6                # candidate = scale x cluster centroid
  open_run_deg: 10.0        # narrowest run of no-return bins that makes a candidate, deg
  open_distance: 3.0        # m from the laser for such a candidate
  clearance_margin: 0.15    # m of free space round a candidate beyond ~robot/radius
  sight_margin: 0.03        # m of free space along the way to it beyond the radius
poi:                        # GDAE's POI thresholds (method gdae)
  fov_deg: 180.0
  gap_jump: 1.5
  gap_max: 8.5
  free_run_deg: 8.75
  free_min: 4.5
  free_max: 9.9
  free_distance: 4.0
  open_run_deg: 12.5
  open_min: 6.9
store:
  merge_radius: 1.0         # m (GDAE 2.5)
  deleted_radius: 0.75      # m (GDAE)
  prune_radius: 0.3         # m (GDAE)
  visit_radius: 0.75        # m (GDAE)
  max_size: 2000
grid:
  resolution: 0.1           # m
  hit_logodds: 0.9
  free_logodds: -0.4
  clamp: 5.0
  occupied_logodds: 0.6
  free_threshold_logodds: -0.6
  max_clear_range: 8.0      # m
  grow_margin: 10.0         # m
  max_size: 400.0           # m, the largest side; beyond it the run ends: map_limit
  wall_hits: 20             # a cell's wall place is the mean of its first this many hits
matching:                   # scan-to-map matching (cae_explore.mapping.matching), m, rad, s
  enabled: true             # false: the map frame stays the odom frame
  max_points: 200           # hits per match
  max_distance: 0.3         # m: a hit pairs with an occupied cell this near
  max_slide: 0.12           # m: ... and no farther along the wall
  normal_span: 0.3          # m: a hit's normal from a line through its 4 + 4 neighbours this near
  iterations: 8             # Gauss-Newton steps per match, at most
  range_noise: 0.02         # m: one hit's distance to its wall (laser and map)
  odom_distance_noise: 0.05 # of the distance driven since the last match (std)
  odom_turn_noise: 0.03     # of the angle turned since then (std)
  heading_noise: 0.001      # rad/s^0.5: the heading's random walk beyond the turn noise
  min_position_noise: 0.002 # m
  min_points: 30            # paired hits a match needs
  inlier_distance: 0.1      # m: a paired hit this near fits
  min_inlier_fraction: 0.5  # of the paired hits that must fit
  drift_noise: 0.002        # rad/s: std of the heading drift (gyro bias) at the start
  drift_walk: 0.00001       # rad/s^1.5: how fast the drift itself may change
  max_drift: 0.02           # rad/s: the drift estimate's bound
  max_jump: 0.3             # m: a match moving the pose farther is refused
  max_turn: 0.15            # rad: ... or turning it more
frontier:                   # last resort before "unreachable": a path over the built map
  resolution: 0.2           # m planning cell (the map is pooled to it)
  inflation: 0.08           # m kept beyond ~robot/radius from occupied cells
  goal_weight: 1.0          # cost = path length + goal_weight x distance to goal
  goal_distance: map        # map: over the built map, unknown passable | straight
  min_pocket_area: 1.0      # m^2: a smaller unknown patch (not the goal's) makes no frontier
  min_distance: 1.0         # m: nearer frontiers are not chosen
  exclusion_radius: 1.5     # m round frontiers reached or given up on
  lookahead: 1.2            # m along the path: the waypoint
  carrot_min: 0.5           # m: a nearer waypoint moves on along the path (the driver stops within 0.3 m)
  replan_period: 2.0        # s
  stall_distance: 0.3       # m: not moved this far ...
  stall_time: 10.0          # s ... in this long: the frontier is given up on
  give_up_after: 20.0       # s of plans finding no frontier (turning between) before "unreachable"
  through_vacated: true     # nothing reachable: plan again through occupied cells once seen free
  vacated_give_up: 60.0     # s of plans finding frontiers only through those before "unreachable"
  preferred_clearance: 0.45 # m: path steps nearer an occupied cell than this cost more ...
  clearance_weight: 1.0     # ... up to 1 + this times at the inflation edge (0: shortest path)
  attempts: 3               # a frontier given up on this often is not retried without progress
progress:                   # the stall watch: no progress for window s takes the next recovery
  window: 60.0              #   step (switch, frontier, back_off, blacklist), s
  distance_step: 0.5        # m the map distance to the goal (or a frontier's path) must shrink
  area_step: 2.0            # m^2 the known area must grow
  cost_step: 0.5            # m the best candidate's cost (without its robot distance) must fall
# selection: {heuristic: cae, w_robot: 1.0, w_unknown: 3.0, window: 1.5, visited_penalty: 4.0,
#             failed_penalty: 30.0, penalty_sigma: 1.5, l1: 5.0, l2: 10.0, switch_ratio: 0.8,
#             distance: map, robot_distance: map, map_cell: 0.2, map_clearance: 0.257,
#             unreachable_cost: 100.0}
#   (by default each method uses its own heuristic; distance: map measures cae's
#   candidate-goal distance as the shortest path over the built map, unknown space
#   passable; straight: a straight line; robot_distance: map measures the robot-candidate
#   distance over the map too)
