# A 12 m x 12 m empty room for the simulator's ROS test: the robot drives straight east.
name: open_room
laser: urg04lx
start: [-4.0, 0.0, 0.0]
goal: [4.0, 0.0]
walls:
- [[-6, -6], [6, -6], [6, 6], [-6, 6], [-6, -6]]
