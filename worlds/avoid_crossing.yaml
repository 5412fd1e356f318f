# An avoidance scene none of the shipped models was trained or tuned on: a 12 m x 10 m hall
# that five people cross at different angles and speeds (0.6-1.3 m/s), all ignoring the
# robot, which crosses the hall diagonally; each seed varies their speeds by up to 20% and
# their starts by up to 1 m.
name: avoid_crossing
laser: urg04lx
start: [1.0, 1.0, 0.6]
goal: [11.0, 9.0]
walls:
- - [0, 0]
  - [12, 0]
  - [12, 10]
  - [0, 10]
  - [0, 0]
pedestrian_jitter: {speed: 0.2, start: 1.0}
pedestrians:
- {start: [3.0, 9.0], waypoints: [[3.0, 1.0], [3.0, 9.0]], mode: pingpong, speed: 0.9,
   reacts_to_robot: false}
- {start: [11.0, 3.0], waypoints: [[1.0, 3.0], [11.0, 3.0]], mode: pingpong, speed: 1.3,
   reacts_to_robot: false}
- {start: [7.0, 1.0], waypoints: [[7.0, 9.0], [7.0, 1.0]], mode: pingpong, speed: 0.6,
   reacts_to_robot: false}
- {start: [1.0, 8.0], waypoints: [[11.0, 5.0], [1.0, 8.0]], mode: pingpong, speed: 1.1,
   reacts_to_robot: false}
- {start: [11.0, 9.0], waypoints: [[5.0, 4.0], [11.0, 9.0]], mode: pingpong, speed: 0.8,
   reacts_to_robot: false}
