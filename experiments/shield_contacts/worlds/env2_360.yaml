# worlds/env2.yaml with a 360-degree laser (the URG-04LX's range and beam spacing all
# round): what the shield does when nothing walks up out of the laser's view.
name: env2_360
laser: {profile: urg04lx, fov_deg: 360, beams: 1023}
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
