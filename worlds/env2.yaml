# The paper's Fig. 8 env2: several pedestrians cross the robot's way from both sides,
# ignoring it. Each seed varies their speeds by up to 20% and starts by up to 1 m. Built by
# tools/build_worlds.py.
name: env2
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
- start: [3.5, 0.5]
  waypoints:
  - [3.5, 5.5]
  - [3.5, 0.5]
  mode: pingpong
  speed: 0.8
  reacts_to_robot: false
- start: [5.5, 5.5]
  waypoints:
  - [5.5, 0.5]
  - [5.5, 5.5]
  mode: pingpong
  speed: 1.0
  reacts_to_robot: false
- start: [7.5, 0.5]
  waypoints:
  - [7.5, 5.5]
  - [7.5, 0.5]
  mode: pingpong
  speed: 1.2
  reacts_to_robot: false
