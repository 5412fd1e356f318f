# A U-shaped trap: the goal lies straight behind the closed end of a U that opens toward
# the robot, so driving straight at it leads into a dead end. 14 m x 10 m room.
name: u_trap
laser: urg04lx
start: [1.0, 0.0, 0.0]
goal: [9.0, 0.0]
walls:
- [[-1, -5], [13, -5], [13, 5], [-1, 5], [-1, -5]]
- [[3.5, 2.0], [6.5, 2.0], [6.5, -2.0], [3.5, -2.0]]
