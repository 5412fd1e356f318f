# worlds/env1.yaml with a 360-degree laser (the URG-04LX's range and beam spacing all
# round): what the shield does when nothing walks up out of the laser's view.
name: env1_360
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
- start: [9.0, 3.0]
  waypoints:
  - [1.0, 3.0]
  - [9.0, 3.0]
  mode: pingpong
  speed: 1.0
  reacts_to_robot: false
