# Parameters of the policy node (cae_policy). Units: SI.
model: ""                 # required: an actor .npz from models/ (set by the launch file)
stale_after: 0.5          # s: scan or odometry older than this stops the robot, (0, 10]
goal_tolerance: 0.3       # m: stop this near the local goal
v_max: 0.7                # m/s, TurtleBot2 profile (the actor itself asks at most its own v_max)
w_max: 3.14159            # rad/s
a_max: 1.0                # m/s^2 between consecutive commands
alpha_max: 2.0            # rad/s^2
laser_x: 0.0              # laser mount on base_link, m
laser_y: 0.0
laser_yaw: 0.0            # rad
