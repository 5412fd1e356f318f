# Avoidance scenes none of the shipped models was trained or tuned on, drawn anew for each
# seed: a 14 m x 8 m hall (the training arenas are 10 m x 10 m) with 2-5 boxes, 0-3
# pillars, 4-7 people who wander and react to the robot and 2-4 who cross or walk head-on
# along its way ignoring it. Keys: worlds/README.md.
name: avoid_crowd
laser: urg04lx
generator:
  size: [14.0, 8.0]
  boxes: [2, 5]
  box_size: [0.3, 1.2]
  walls: [0, 1]
  wall_length: [1.0, 3.0]
  circles: [0, 3]
  circle_radius: [0.15, 0.4]
  goal_distance: [6.0, 10.0]
  clearance: 0.3
  pedestrians: [4, 7]
  crossers: [2, 4]
