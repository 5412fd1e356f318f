# Parameters of the policy node (cae_policy). Units: SI.
model: ""                 # required: an actor .npz from models/ (set by the launch file)
stale_after: 0.5          # s: scan or odometry older than this stops the robot, (0, 10]
goal_tolerance: 0.3       # m: stop this near the local goal
v_max: 0.7                # m/s, TurtleBot2 profile (the actor itself asks at most its own v_max)
w_max: 3.14159            # rad/s
a_max: 1.0                # m/s^2 between consecutive commands
alpha_max: 2.0            # rad/s^2
laser_mount: parameters   # laser_x/y/yaw/upside_down below | tf: from the odometry's
                          # child frame to the scan's frame_id
laser_x: 0.0              # laser mount on base_link, m
laser_y: 0.0
laser_yaw: 0.0            # rad
laser_upside_down: false  # rolled over (upside down): its beam angles are mirrored
robot_radius: 0.177       # m (Kobuki)
max_odom_jump: 1.0        # m: odometry moving farther in one message is refused, (0, 1000]
# The safety layer between the policy and cmd_vel (cae_explore.safety):
safety_margin: 0.05       # m the swept braking path keeps from any laser hit, [0, 2]
safety_reaction_time: 0.2 # s of motion before braking starts, [0, 5]
safety_stale_after: 0.15  # s: scan or odometry older than this zeroes cmd_vel within one
                          #   20 ms watchdog tick; must exceed the laser's scan period
safety_escape_turn: 0.8   # rad/s turned toward the freer side when blocked, [0, 20]
