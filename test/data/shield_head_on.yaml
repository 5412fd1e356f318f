# The shield's scene: in an 8 m wide hall a person who ignores the robot walks straight at
# it, head-on, at 1 m/s, from 8 m ahead, and stops at the hall's far end. Without the
# shield the shipped policy drives into them; with it the robot must keep clear.
name: shield_head_on
laser: urg04lx
start: [0.0, 0.0, 0.0]
goal: [10.0, 0.0]
walls:
- - [-6, -4]
  - [12, -4]
  - [12, 4]
  - [-6, 4]
  - [-6, -4]
pedestrians:
- {start: [8.0, 0.0], waypoints: [[-5.0, 0.0]], speed: 1.0, reacts_to_robot: false}
