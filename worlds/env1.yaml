# The paper's Fig. 8 env1: one pedestrian walks head-on at the robot down a 6 m wide hall.
# It ignores the robot, so the robot must avoid it. Each seed varies its speed by up to 20%
# and its start by up to 1 m. Built by tools/build_worlds.py.
name: env1
laser: urg04lx
start: [1.0, 3.0, 0.0]
goal: [9.0, 3.0]
walls:
- - [0, 0]
  - [10, 0]
  - [10, 6]
  - [0, 6]
  - [0, 0]
pedestrian_jitter: {speed: 0.2, start: 1.0}
pedestrians:
- start: [9.0, 3.0]
  waypoints:
  - [1.0, 3.0]
  - [9.0, 3.0]
  mode: pingpong
  speed: 1.0
  reacts_to_robot: false
