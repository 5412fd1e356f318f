# Parameters of the policy node (cae_policy), all private. Units: SI. Equal to the
# dataclass defaults (cae_explore.node_params.PolicyNodeParams; a test keeps them so). The
# robot's radius, speed and acceleration limits and laser mount are ~robot: params/robot.yaml.
model: ""                 # required: an actor .npz from models/ (set by the launch file)
stale_after: 0.5          # s (wall clock): scan or odometry older than this stops the robot, (0, 10]
goal_tolerance: 0.3       # m: stop this near the local goal, [0, 10]
turn_in_place_above: 1.5707963267948966  # rad: a goal beyond this bearing is turned to on
                          #   the spot, (0, pi] (pi: never)
turn_in_place_until: 0.5  # rad: ... until its bearing is within this, (0, turn_in_place_above]
turn_in_place_clear: 1.5  # m: ... only with no laser hit nearer in the robot-wide lane
                          #   toward it (or beyond the laser's field), [0, 100]
stuck_speed: 0.05         # m/s: an actor driving slower than this ... [0, 10]
stuck_after: 3.0          # s: ... this long is taken over (the goal pursued) (0: never), [0, 1e6]
stuck_clear: 0.8          # m: ... while the robot-wide lane toward the goal is free this far,
                          #   [0, 100]
max_odom_jump: 1.0        # m: odometry moving farther in one message is refused, (0, 1000]
odom_settle_time: 1.0     # s (wall clock) the odometry after a refused jump must agree with
                          #   itself before it is taken as the new stream, [0, 60]
max_no_return_time: 0.5   # s (wall clock) of scans with no hit at all before the laser
                          #   counts as blind, [0, 60]
laser_mount: parameters   # parameters: ~robot/laser_* | tf: from the odometry's child
                          # frame to the scan's frame_id
# The safety layer between the policy and cmd_vel (cae_explore.safety):
safety_margin: 0.05       # m the swept braking path keeps from any laser hit, [0, 2]
safety_reaction_time: 0.2 # s of motion before braking starts, [0, 5]
safety_stale_after: 0.15  # s (wall clock): scan or odometry older than this zeroes cmd_vel within one
                          #   20 ms watchdog tick; must exceed the laser's scan period, (0, 10]
safety_escape_turn: 0.8   # rad/s turned toward the freer side when blocked, [0, 20]
safety_back_off_after: 2.0  # s asked to drive and blocked before a wedged robot backs off, (0, 60]
safety_back_off_speed: 0.1  # m/s of that backing, straight (0: never back), [0, 1]
safety_back_off_time: 1.5   # s of it, [0, 10]
# The time-to-collision shield before the safety layer (cae_explore.safety.Shield):
shield: true              # pass the policy's commands through the shield first
shield_horizon: 3.0       # s people are predicted ahead at constant velocity, (0, 20]
shield_person_margin: 0.15  # m kept from a person beyond both radii, [0, 2]
shield_static_margin: 0.05  # m an evasion from a person keeps from any laser hit, [0, 2]
shield_turn_at_walls: true  # also predict that a person walking into a wall turns back
shield_wall_clearance: 0.2  # m before a laser hit at which such a person turns, [0, 2]
shield_back_off_speed: 0.1  # m/s of the shield's backing-off (0: never back), [0, v_max]
shield_walking_speed: 1.4  # m/s a slower walking person may speed up to (0: never), [0, 5]
shield_speed_up_reach: 2.5  # m: only people this near the robot are predicted to, [0, 100]
shield_min_person_radius: 0.25  # m a person's body is taken at least, [0, 2]
shield_people_max_age: 1.0  # s: people messages older than this are not used, (0, 60]
