# The goal lies inside a closed room: nothing leads there, the explorer must give up.
name: sealed_room
laser: urg04lx
start: [1.0, 0.0, 0.0]
goal: [7.0, 0.0]
walls:
- [[-1, -3], [5, -3], [5, 3], [-1, 3], [-1, -3]]
- [[6, -1], [8, -1], [8, 1], [6, 1], [6, -1]]
