# Trap world 'u_trap', seed 0: made by tools/build_suite.py (cae_explore.sim.traps).
name: u_trap_0
laser: urg04lx
start: [-5.222, -6.37, 3.1416]
goal: [-14.262, -6.46]
walls:
- - [0, 0]
  - [-16.55, 0.0]
  - [-16.55, -11.08]
  - [0.0, -11.08]
  - [0, 0]
- - [-6.752, -7.65]
  - [-8.772, -7.65]
  - [-8.772, -5.09]
  - [-6.752, -5.09]
