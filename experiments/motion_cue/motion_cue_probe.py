#!/usr/bin/env python3
"""How often the motion cue shows a change, by lag: the robot stands still in a scene
and each step's largest difference between the current bins and the cue's bins is taken.

For each lag: the median and 90th percentile of that largest difference (bins are ranges
/ range_cap, so 0.05 is 0.25 m at the 5 m cap) and the share of steps where it passes
0.05. With the robot still, only the people (and the laser's noise) change the bins.

Run: tools/env.sh python experiments/motion_cue/motion_cue_probe.py [--world worlds/env2.yaml]
         [--lags 0.1 0.3 0.5] [--episodes 20] [--steps 60]
"""
import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.observation import ObservationParams  # noqa: E402

STAND_STILL = np.array([-1.0, 0.0], np.float32)  # tanh outputs for v = 0, w = 0


def largest_changes(world, lag, episodes, steps):
    """``(K,)`` per step, the largest |current bin - cue bin| over the bins."""
    params = ObservationParams(motion_cue=True, motion_lag=lag)
    env = NavigationEnv(world, reward="transfer", observation=params)
    n = params.bins  # the layout: the current bins, then the cue's
    out = []
    for seed in range(episodes):
        env.reset(seed=seed)
        for _ in range(steps):
            obs, _, terminated, truncated, _ = env.step(STAND_STILL)
            out.append(np.abs(obs[:n] - obs[n:2 * n]).max())
            if terminated or truncated:
                break
    return np.array(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default=str(REPO / "worlds" / "env2.yaml"))
    parser.add_argument("--lags", nargs="+", type=float, default=[0.1, 0.3, 0.5])
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--steps", type=int, default=60, help="0.1 s steps per episode")
    args = parser.parse_args()
    for lag in args.lags:
        d = largest_changes(args.world, lag, args.episodes, args.steps)
        print(f"lag {lag:g} s: largest bin change median {np.median(d):.3f}, "
              f"p90 {np.percentile(d, 90):.3f}; steps with a change > 0.05: "
              f"{np.mean(d > 0.05):.2f} of {len(d)}")


if __name__ == "__main__":
    main()
