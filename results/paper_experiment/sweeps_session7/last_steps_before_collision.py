"""The last 1.2 s before a trial's collision: robot pose, the nearest pedestrian, its
velocity and whether it reacts to the robot, and the robot's speed (from its poses).
Run from the repository root: tools/env.sh python THIS_FILE WORLD SEED..."""
import math
import sys

import numpy as np

sys.path.insert(0, "src")
from cae_explore.runner import run_trial
world = sys.argv[1]
for seed in map(int, sys.argv[2:]):
    hist = []
    def on_step(sim, explorer, decision):
        hist.append((sim.time, list(sim.pose), sim.crowd.pos.copy(), sim.crowd.vel.copy(), sim.crowd.reacts.copy()))
    res, ex, sim = run_trial(f"worlds/{world}.yaml", seed=seed, policy="models/pretrained.npz", on_step=on_step)
    print(f"== {world} seed {seed}: {res.outcome} at {res.time_s} s")
    for t, pose, pos, vel, reacts in hist[-12:]:
        d = np.hypot(pos[:, 0] - pose[0], pos[:, 1] - pose[1])
        k = int(np.argmin(d))
        print(f"t {t:6.1f} robot ({pose[0]:6.2f},{pose[1]:6.2f},{math.degrees(pose[2]):6.0f}deg) "
              f"nearest ped {k} at {d[k]:.2f} m, ped vel ({vel[k,0]:.2f},{vel[k,1]:.2f}) |v| {np.hypot(*vel[k]):.2f} reacts {reacts[k]}")
    poses = np.array([h[1] for h in hist[-12:]])
    sp = np.hypot(*np.diff(poses[:, :2], axis=0).T) / 0.1
    print("robot speeds m/s:", np.round(sp, 2))
