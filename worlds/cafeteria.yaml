# The paper's second site (Fig. 11): a cafeteria with rows of tables and chairs and walking
# people. Hall 30 m x 16 m; tables 1.4 m x 0.8 m on a 3 m grid, four chairs each (r 0.2 m);
# aisles about 1.3 m (between chair rows) and 1.6 m (between tables). Goal 27.9 m from the start.
# Built by tools/build_worlds.py.
name: cafeteria
description: Cafeteria hall 30 m x 16 m with 4 rows of 8 tables and their chairs, a serving counter and
  ten walking people; goal about 27 m away.
laser: utm30lx
start: [1.5, 1.5, 0.0]
goal: [27.5, 13.5]
walls:
- - [0, 0]
  - [30, 0]
  - [30, 16]
  - [0, 16]
  - [0, 0]
- - [18.5, 0]
  - [18.5, 2.0]
boxes:
- center: [5.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [5.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [5.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [5.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [8.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [8.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [8.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [8.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [11.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [11.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [11.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [11.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [14.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [14.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [14.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [14.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [17.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [17.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [17.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [17.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [20.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [20.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [20.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [20.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [23.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [23.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [23.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [23.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [26.0, 3.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [26.0, 6.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [26.0, 9.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [26.0, 12.5]
  size: [1.4, 0.8]
  yaw: 0.0
- center: [15.0, 15.3]
  size: [14.0, 0.8]
  yaw: 0.0
circles:
- center: [4.65, 2.85]
  radius: 0.2
- center: [4.65, 4.15]
  radius: 0.2
- center: [5.35, 2.85]
  radius: 0.2
- center: [5.35, 4.15]
  radius: 0.2
- center: [4.65, 5.85]
  radius: 0.2
- center: [4.65, 7.15]
  radius: 0.2
- center: [5.35, 5.85]
  radius: 0.2
- center: [5.35, 7.15]
  radius: 0.2
- center: [4.65, 8.85]
  radius: 0.2
- center: [4.65, 10.15]
  radius: 0.2
- center: [5.35, 8.85]
  radius: 0.2
- center: [5.35, 10.15]
  radius: 0.2
- center: [4.65, 11.85]
  radius: 0.2
- center: [4.65, 13.15]
  radius: 0.2
- center: [5.35, 11.85]
  radius: 0.2
- center: [5.35, 13.15]
  radius: 0.2
- center: [7.65, 2.85]
  radius: 0.2
- center: [7.65, 4.15]
  radius: 0.2
- center: [8.35, 2.85]
  radius: 0.2
- center: [8.35, 4.15]
  radius: 0.2
- center: [7.65, 5.85]
  radius: 0.2
- center: [7.65, 7.15]
  radius: 0.2
- center: [8.35, 5.85]
  radius: 0.2
- center: [8.35, 7.15]
  radius: 0.2
- center: [7.65, 8.85]
  radius: 0.2
- center: [7.65, 10.15]
  radius: 0.2
- center: [8.35, 8.85]
  radius: 0.2
- center: [8.35, 10.15]
  radius: 0.2
- center: [7.65, 11.85]
  radius: 0.2
- center: [7.65, 13.15]
  radius: 0.2
- center: [8.35, 11.85]
  radius: 0.2
- center: [8.35, 13.15]
  radius: 0.2
- center: [10.65, 2.85]
  radius: 0.2
- center: [10.65, 4.15]
  radius: 0.2
- center: [11.35, 2.85]
  radius: 0.2
- center: [11.35, 4.15]
  radius: 0.2
- center: [10.65, 5.85]
  radius: 0.2
- center: [10.65, 7.15]
  radius: 0.2
- center: [11.35, 5.85]
  radius: 0.2
- center: [11.35, 7.15]
  radius: 0.2
- center: [10.65, 8.85]
  radius: 0.2
- center: [10.65, 10.15]
  radius: 0.2
- center: [11.35, 8.85]
  radius: 0.2
- center: [11.35, 10.15]
  radius: 0.2
- center: [10.65, 11.85]
  radius: 0.2
- center: [10.65, 13.15]
  radius: 0.2
- center: [11.35, 11.85]
  radius: 0.2
- center: [11.35, 13.15]
  radius: 0.2
- center: [13.65, 2.85]
  radius: 0.2
- center: [13.65, 4.15]
  radius: 0.2
- center: [14.35, 2.85]
  radius: 0.2
- center: [14.35, 4.15]
  radius: 0.2
- center: [13.65, 5.85]
  radius: 0.2
- center: [13.65, 7.15]
  radius: 0.2
- center: [14.35, 5.85]
  radius: 0.2
- center: [14.35, 7.15]
  radius: 0.2
- center: [13.65, 8.85]
  radius: 0.2
- center: [13.65, 10.15]
  radius: 0.2
- center: [14.35, 8.85]
  radius: 0.2
- center: [14.35, 10.15]
  radius: 0.2
- center: [13.65, 11.85]
  radius: 0.2
- center: [13.65, 13.15]
  radius: 0.2
- center: [14.35, 11.85]
  radius: 0.2
- center: [14.35, 13.15]
  radius: 0.2
- center: [16.65, 2.85]
  radius: 0.2
- center: [16.65, 4.15]
  radius: 0.2
- center: [17.35, 2.85]
  radius: 0.2
- center: [17.35, 4.15]
  radius: 0.2
- center: [16.65, 5.85]
  radius: 0.2
- center: [16.65, 7.15]
  radius: 0.2
- center: [17.35, 5.85]
  radius: 0.2
- center: [17.35, 7.15]
  radius: 0.2
- center: [16.65, 8.85]
  radius: 0.2
- center: [16.65, 10.15]
  radius: 0.2
- center: [17.35, 8.85]
  radius: 0.2
- center: [17.35, 10.15]
  radius: 0.2
- center: [16.65, 11.85]
  radius: 0.2
- center: [16.65, 13.15]
  radius: 0.2
- center: [17.35, 11.85]
  radius: 0.2
- center: [17.35, 13.15]
  radius: 0.2
- center: [19.65, 2.85]
  radius: 0.2
- center: [19.65, 4.15]
  radius: 0.2
- center: [20.35, 2.85]
  radius: 0.2
- center: [20.35, 4.15]
  radius: 0.2
- center: [19.65, 5.85]
  radius: 0.2
- center: [19.65, 7.15]
  radius: 0.2
- center: [20.35, 5.85]
  radius: 0.2
- center: [20.35, 7.15]
  radius: 0.2
- center: [19.65, 8.85]
  radius: 0.2
- center: [19.65, 10.15]
  radius: 0.2
- center: [20.35, 8.85]
  radius: 0.2
- center: [20.35, 10.15]
  radius: 0.2
- center: [19.65, 11.85]
  radius: 0.2
- center: [19.65, 13.15]
  radius: 0.2
- center: [20.35, 11.85]
  radius: 0.2
- center: [20.35, 13.15]
  radius: 0.2
- center: [22.65, 2.85]
  radius: 0.2
- center: [22.65, 4.15]
  radius: 0.2
- center: [23.35, 2.85]
  radius: 0.2
- center: [23.35, 4.15]
  radius: 0.2
- center: [22.65, 5.85]
  radius: 0.2
- center: [22.65, 7.15]
  radius: 0.2
- center: [23.35, 5.85]
  radius: 0.2
- center: [23.35, 7.15]
  radius: 0.2
- center: [22.65, 8.85]
  radius: 0.2
- center: [22.65, 10.15]
  radius: 0.2
- center: [23.35, 8.85]
  radius: 0.2
- center: [23.35, 10.15]
  radius: 0.2
- center: [22.65, 11.85]
  radius: 0.2
- center: [22.65, 13.15]
  radius: 0.2
- center: [23.35, 11.85]
  radius: 0.2
- center: [23.35, 13.15]
  radius: 0.2
- center: [25.65, 2.85]
  radius: 0.2
- center: [25.65, 4.15]
  radius: 0.2
- center: [26.35, 2.85]
  radius: 0.2
- center: [26.35, 4.15]
  radius: 0.2
- center: [25.65, 5.85]
  radius: 0.2
- center: [25.65, 7.15]
  radius: 0.2
- center: [26.35, 5.85]
  radius: 0.2
- center: [26.35, 7.15]
  radius: 0.2
- center: [25.65, 8.85]
  radius: 0.2
- center: [25.65, 10.15]
  radius: 0.2
- center: [26.35, 8.85]
  radius: 0.2
- center: [26.35, 10.15]
  radius: 0.2
- center: [25.65, 11.85]
  radius: 0.2
- center: [25.65, 13.15]
  radius: 0.2
- center: [26.35, 11.85]
  radius: 0.2
- center: [26.35, 13.15]
  radius: 0.2
- center: [9.5, 8.0]
  radius: 0.3
- center: [20.5, 8.0]
  radius: 0.3
pedestrians:
- waypoints:
  - [1.5, 5.0]
  - [28.5, 5.0]
  mode: pingpong
  speed: 1.0
- waypoints:
  - [28.5, 11.0]
  - [1.5, 11.0]
  mode: pingpong
  speed: 1.2
- waypoints:
  - [6.5, 1.0]
  - [6.5, 14.0]
  mode: pingpong
  speed: 0.8
- waypoints:
  - [15.5, 14.0]
  - [15.5, 1.0]
  mode: pingpong
  speed: 1.1
- waypoints:
  - [24.5, 1.0]
  - [24.5, 14.0]
  mode: pingpong
  speed: 0.9
- waypoints:
  - [2.0, 14.0]
  - [28.0, 14.0]
  - [28.0, 8.0]
  - [2.0, 8.0]
  mode: loop
  speed: 1.0
- area: [1.0, 1.0, 29.0, 14.0]
  count: 4
  speed: 0.7
