#!/usr/bin/env python3
"""How well can the avoidance scenes be done at all? A planner that cheats, for scale.

Each 0.1 s it tries 5 speeds x 9 turn rates held for ``--horizon`` s, predicts the robot's
arc and every pedestrian's straight walk from the simulator's ground truth (positions and
velocities the policy never sees), and takes the command with the most progress toward
the goal among those keeping ``--margin`` m from people and walls; with none, the one with
the most clearance. Same episodes as ``cae-explore eval-avoid`` (seeds from 2^31, 300 steps,
the robot's speed and acceleration limits). An existence check of what the scenes allow,
not a method: the robot has no ground truth.

  tools/env.sh python tools/avoid_oracle.py env2 --horizon 3 --margin 0.3 [--episodes 100]
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import UNSEEN_SEED  # noqa: E402
from cae_explore.sim.robot import integrate_arc  # noqa: E402


def choose(env, commands, times, margin):
    gt, (gx, gy) = env.result.ground_truth, env.sim.goal
    people, radius = env.result.pedestrians, env.sim.robot.radius
    px = people[:, 0] + people[:, 2] * times[:, None]  # (T, N) straight walks
    py = people[:, 1] + people[:, 3] * times[:, None]
    best, best_key = (0.0, 0.0), None
    for v, w in commands:
        rx, ry = np.array([integrate_arc(gt.x, gt.y, gt.yaw, v, w, t)[:2] for t in times]).T
        gap = (np.hypot(px - rx[:, None], py - ry[:, None]) - people[:, 4]).min() - radius
        wall = env.sim.world.clearance(np.stack([rx, ry], 1), reach=1.0).min() - radius
        clear = min(gap, wall)
        progress = math.hypot(gx - gt.x, gy - gt.y) - math.hypot(gx - rx[-1], gy - ry[-1])
        key = (clear >= margin, progress if clear >= margin else clear)
        if best_key is None or key > best_key:
            best, best_key = (v, w), key
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world", help="env1 or env2 (any world name in worlds/)")
    parser.add_argument("--horizon", type=float, default=3.0, help="s")
    parser.add_argument("--margin", type=float, default=0.3, help="m")
    parser.add_argument("--episodes", type=int, default=100)
    args = parser.parse_args()
    env = NavigationEnv(REPO / "worlds" / f"{args.world}.yaml", max_steps=300)
    v_max, w_max = env.obs_params.v_max, env.obs_params.w_max
    commands = [(v, w) for v in np.linspace(0, v_max, 5) for w in np.linspace(-w_max, w_max, 9)]
    times = np.arange(0.1, args.horizon + 1e-9, 0.1)
    events = {"goal": 0, "collision": 0, "timeout": 0}
    for k in range(args.episodes):
        env.reset(seed=UNSEEN_SEED + k)
        while True:
            v, w = choose(env, commands, times, args.margin)
            action = np.array([2 * v / v_max - 1, w / w_max], np.float32)
            _, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                events[info["event"]] += 1
                break
    n = args.episodes
    print(f"{args.world} horizon {args.horizon:g} s margin {args.margin:g} m, {n} episodes: "
          f"success {events['goal'] / n:.2f}, collision {events['collision'] / n:.2f}, "
          f"timeout {events['timeout'] / n:.2f}")


if __name__ == "__main__":
    main()
