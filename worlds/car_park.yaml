# The paper's third site (Fig. 12): a densely populated underground car park with few static
# obstacles, goal out of sight behind walls. Hall 48 m x 32 m, pillars (r 0.35 m) on a
# 7 m x 8 m grid, cars 1.9 m x 4.5 m in some bays (fixed seed 7), 14 people. The goal
# (43, 27) is inside the room x 40-46, y 24-30, whose only door (x 42.4-43.6) is in its north
# wall. Built by tools/build_worlds.py.
name: car_park
description: 'Underground car park hall 48 m x 32 m with a pillar grid, parked cars and a crowd; the goal
  lies inside a plant room whose only door faces away from the start: out of sight behind walls.'
laser: utm30lx
start: [2.0, 2.0, 0.0]
goal: [43.0, 27.0]
walls:
- - [0, 0]
  - [48, 0]
  - [48, 32]
  - [0, 32]
  - [0, 0]
- - [42.4, 30]
  - [40, 30]
  - [40, 24]
  - [46, 24]
  - [46, 30]
  - [43.6, 30]
boxes:
- center: [5.75, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [9.25, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [5.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [5.75, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [9.25, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [9.25, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [12.75, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [16.25, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [12.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [16.25, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [12.75, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [16.25, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [19.75, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [23.25, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [19.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [23.25, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [19.75, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [30.25, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [26.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [30.25, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [26.75, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [30.25, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [26.75, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [33.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [33.75, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [33.75, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [44.25, 1.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [40.75, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [44.25, 14.6]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [40.75, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [44.25, 17.4]
  size: [1.9, 4.5]
  yaw: 0.0
- center: [44.25, 30.6]
  size: [1.9, 4.5]
  yaw: 0.0
circles:
- center: [4.0, 4.0]
  radius: 0.35
- center: [4.0, 12.0]
  radius: 0.35
- center: [4.0, 20.0]
  radius: 0.35
- center: [4.0, 28.0]
  radius: 0.35
- center: [11.0, 4.0]
  radius: 0.35
- center: [11.0, 12.0]
  radius: 0.35
- center: [11.0, 20.0]
  radius: 0.35
- center: [11.0, 28.0]
  radius: 0.35
- center: [18.0, 4.0]
  radius: 0.35
- center: [18.0, 12.0]
  radius: 0.35
- center: [18.0, 20.0]
  radius: 0.35
- center: [18.0, 28.0]
  radius: 0.35
- center: [25.0, 4.0]
  radius: 0.35
- center: [25.0, 12.0]
  radius: 0.35
- center: [25.0, 20.0]
  radius: 0.35
- center: [25.0, 28.0]
  radius: 0.35
- center: [32.0, 4.0]
  radius: 0.35
- center: [32.0, 12.0]
  radius: 0.35
- center: [32.0, 20.0]
  radius: 0.35
- center: [32.0, 28.0]
  radius: 0.35
- center: [39.0, 4.0]
  radius: 0.35
- center: [39.0, 12.0]
  radius: 0.35
- center: [39.0, 20.0]
  radius: 0.35
- center: [39.0, 28.0]
  radius: 0.35
- center: [46.0, 4.0]
  radius: 0.35
- center: [46.0, 12.0]
  radius: 0.35
- center: [46.0, 20.0]
  radius: 0.35
- center: [46.0, 28.0]
  radius: 0.35
pedestrians:
- area: [1.0, 1.0, 39.0, 31.0]
  count: 12
  speed: 1.0
- waypoints:
  - [2.0, 8.0]
  - [38.0, 8.0]
  mode: pingpong
  speed: 1.3
- waypoints:
  - [2.0, 16.0]
  - [38.0, 16.0]
  mode: pingpong
  speed: 1.2
