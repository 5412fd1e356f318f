# An avoidance scene none of the shipped models was trained or tuned on: a 3 m wide, 16 m
# long corridor where the robot meets people walking both ways. Two come toward it (one
# reacts to the robot, one does not), one walks ahead of it more slowly and one passes it
# from behind; each seed varies their speeds by up to 20% and their starts by up to 1 m.
name: avoid_corridor
laser: urg04lx
start: [1.0, 1.5, 0.0]
goal: [15.0, 1.5]
walls:
- - [0, 0]
  - [16, 0]
  - [16, 3]
  - [0, 3]
  - [0, 0]
pedestrian_jitter: {speed: 0.2, start: 1.0}
pedestrians:
- {start: [14.0, 1.0], waypoints: [[1.0, 1.0], [14.0, 1.0]], mode: pingpong, speed: 1.0,
   reacts_to_robot: false}
- {start: [11.0, 2.2], waypoints: [[1.0, 2.2], [11.0, 2.2]], mode: pingpong, speed: 1.2,
   reacts_to_robot: true}
- {start: [4.0, 1.8], waypoints: [[15.0, 1.8], [4.0, 1.8]], mode: pingpong, speed: 0.5,
   reacts_to_robot: true}
- {start: [1.0, 0.7], waypoints: [[15.0, 0.7], [1.0, 0.7]], mode: pingpong, speed: 1.3,
   reacts_to_robot: false}
