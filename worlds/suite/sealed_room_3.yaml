# Trap world 'sealed_room', seed 3: made by tools/build_suite.py (cae_explore.sim.traps).
name: sealed_room_3
laser: urg04lx
start: [-1.0, -4.52, 3.1416]
goal: [-9.676, -4.791]
walls:
- - [0, 0]
  - [-14.66, 0.0]
  - [-14.66, -9.04]
  - [0.0, -9.04]
  - [0, 0]
- - [-8.696, -3.811]
  - [-10.656, -3.811]
  - [-10.656, -5.771]
  - [-8.696, -5.771]
  - [-8.696, -3.811]
boxes:
- center: [-7.45, -6.06]
  size: [1.28, 0.82]
  yaw: 0.0
- center: [-6.53, -3.78]
  size: [0.87, 0.93]
  yaw: 0.0
