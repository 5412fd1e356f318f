# A straight corridor 2 m wide where a pedestrian who ignores the robot walks head-on into
# it: every method ends in a contact (the scripted contact of the ROS and headless tests).
name: head_on
laser: urg04lx
start: [0.0, 0.0, 0.0]
goal: [20.0, 0.0]
walls:
- [[-1, -1], [21, -1], [21, 1], [-1, 1], [-1, -1]]
pedestrians:
- waypoints:
  - [10.0, 0.0]
  - [-0.8, 0.0]
  mode: pingpong
  speed: 1.3
  radius: 0.3
  reacts_to_robot: false
