"""The last 1.2 s before a trial's collision: the robot's pose and speed, the nearest
pedestrian, its velocity and whether it reacts to the robot.

Run from the repository root: tools/env.sh python THIS_FILE WORLD SEED...
"""
import math
import sys
from collections import deque

import numpy as np

sys.path.insert(0, "src")
from cae_explore.runner import run_trial  # noqa: E402

STEPS_KEPT = 12  # 0.1 s steps


def last_steps(world, seed):
    """The trial's result and its last STEPS_KEPT steps as (time, pose, v, pos, vel)."""
    kept = deque(maxlen=STEPS_KEPT)

    def on_step(sim, explorer, decision):
        kept.append((sim.time, list(sim.pose), sim.twist[0], sim.crowd.pos.copy(),
                     sim.crowd.vel.copy()))

    result, _, sim = run_trial(f"worlds/{world}.yaml", seed=seed,
                               policy="models/pretrained.npz", on_step=on_step)
    return result, sim.crowd.reacts, kept


def main():
    world = sys.argv[1]
    for seed in map(int, sys.argv[2:]):
        result, reacts, kept = last_steps(world, seed)
        print(f"== {world} seed {seed}: {result.outcome} at {result.time_s} s")
        for t, (x, y, yaw), v, pos, vel in kept:
            d = np.hypot(pos[:, 0] - x, pos[:, 1] - y)
            k = int(np.argmin(d))
            print(f"t {t:6.1f} robot ({x:6.2f},{y:6.2f},{math.degrees(yaw):5.0f} deg) "
                  f"{v:.2f} m/s; nearest pedestrian {k} at {d[k]:.2f} m, velocity "
                  f"({vel[k, 0]:.2f},{vel[k, 1]:.2f}) |v| {np.hypot(*vel[k]):.2f}, "
                  f"reacts {bool(reacts[k])}")


if __name__ == "__main__":
    main()
