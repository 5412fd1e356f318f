# People in a corridor of a real floor plan: six rooms off a 1.9 m corridor (the Stage
# simulator's "simple rooms" bitmap, 20 m x 15 m at our choice of 0.05 m/px, copied from the
# workplace's shared maps). Six people walk the corridor both ways and two wander in rooms,
# all reacting to the robot; the robot starts at the corridor's west end and must reach the
# south-east room. Each seed varies their speeds by up to 20% and their starts by up to 1 m.
name: rooms_people
laser: urg04lx
start: [1.5, 7.6, 0.0]
goal: [17.0, 3.0]
map:
  image: simple_rooms.pgm
  resolution: 0.05
  origin: [0.0, 0.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
pedestrian_jitter: {speed: 0.2, start: 1.0}
pedestrians:
- {start: [17.0, 7.2], waypoints: [[2.0, 7.2], [17.0, 7.2]], mode: pingpong, speed: 1.1}
- {start: [13.0, 8.0], waypoints: [[2.0, 8.0], [18.0, 8.0]], mode: pingpong, speed: 0.9}
- {start: [6.0, 7.4], waypoints: [[18.0, 7.4], [2.0, 7.4]], mode: pingpong, speed: 0.7}
- {start: [10.0, 7.9], waypoints: [[18.0, 7.9], [3.0, 7.9]], mode: pingpong, speed: 1.3}
- {start: [15.0, 7.6], waypoints: [[4.5, 7.6], [15.0, 7.6]], mode: pingpong, speed: 1.0}
- {start: [8.5, 7.1], waypoints: [[8.5, 4.0], [8.5, 11.0], [8.5, 7.1]], mode: loop, speed: 0.8}
- {start: [15.0, 3.5], wander: {center: [15.0, 3.5], radius: 2.0}, speed: 0.8}
- {start: [5.0, 11.5], wander: {center: [5.0, 11.5], radius: 2.0}, speed: 0.8}
