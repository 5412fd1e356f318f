# Parameters of the simulator node (cae_sim), all private. Units: SI (REP 103). Equal to
# the dataclass defaults (cae_explore.node_params.SimNodeParams; a test keeps them so).
world: ""                # required: a world YAML or map_server YAML (set by the launch file)
seed: 0                  # random seed of the run (noise, pedestrians, training layouts)
update_rate: 40.0        # Hz of simulated time, (0, 1000]: physics steps per simulated second
odom_rate: 20.0          # Hz, (0, update_rate]: odom, TF and ground-truth publishing rate
real_time_factor: 1.0    # simulated s per wall s, [0, 1000]; 0 = as fast as possible
cmd_vel_timeout: 0.2     # s of sim time, (0, 10]: older commands are replaced by zero (stage_ros)
lockstep: false          # after each scan wait for the next cmd_vel (once one came) before
                         # simulating on: at any real_time_factor runs drive as at 1
lockstep_timeout: 0.5    # s of wall time, (0, 10]: waited at most for that command
odom_frame: odom
base_frame: base_footprint
robot_frame: base_link
laser_frame: base_laser_link
world_frame: world          # ground truth and pedestrians: the world file's coordinates (no TF)
# laser: utm30lx         # a profile name (urg04lx, utm30lx) or overrides; default: the world's
# start: [0.0, 0.0, 0.0] # m, m, rad; default: the world's
# goal: [5.0, 0.0]       # m; default: the world's
# pedestrians_react: true  # override every pedestrian's; default: as the world says
pedestrians: true        # false: the world without its pedestrians (its static version)
