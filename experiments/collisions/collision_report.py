#!/usr/bin/env python3
"""Where and how a policy collides in an avoidance scene: one row per collision episode.

Runs a numpy actor on ``eval-avoid``'s test episodes (seeds from ``UNSEEN_SEED``, 300 steps)
and, for each episode that ends in a collision with a person, prints the robot's pose, the
person's bearing from the robot's heading and the person's velocity at the moment of
contact; then how many of the collisions happened inside a lane (``--lanes``: x of the
crossing walkers' straight paths) and from which side.

  tools/env.sh python experiments/collisions/collision_report.py MODEL.npz env2 [--episodes 100]
      [--lanes 3.5 5.5 7.5]
"""
import argparse
import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import UNSEEN_SEED, pedestrian_gaps  # noqa: E402


def collisions(model, world, episodes):
    """``[(episode, x, y, yaw_deg, bearing_deg, person_vx, person_vy, time_s, speed)]`` of
    the episodes ending in a collision with a person (walls are skipped); ``speed``: the
    robot's mean speed over the last 0.5 s before contact, m/s."""
    actor = NumpyActor.load(model)
    env = NavigationEnv(world, observation=actor.observation, max_steps=300)
    rows = []
    for k in range(episodes):
        obs, _ = env.reset(seed=UNSEEN_SEED + k)
        track = []
        while True:
            obs, _, terminated, truncated, info = env.step(actor(obs))
            track.append((env.result.ground_truth.x, env.result.ground_truth.y))
            if terminated or truncated:
                break
        peds = env.result.pedestrians
        if info["event"] != "collision" or len(peds) == 0:
            continue
        gt = env.result.ground_truth
        gap = pedestrian_gaps(env)
        nearest = int(np.argmin(gap))
        if gap[nearest] > 0.05:  # not a person: a wall
            continue
        px, py, vx, vy = peds[nearest, :4]
        bearing = math.remainder(math.atan2(py - gt.y, px - gt.x) - gt.yaw, math.tau)
        back = track[-6:]
        speed = math.hypot(back[-1][0] - back[0][0], back[-1][1] - back[0][1]) / \
            max(env.dt * (len(back) - 1), 1e-9)
        rows.append((k, gt.x, gt.y, math.degrees(gt.yaw), math.degrees(bearing), vx, vy,
                     env.steps * env.dt, speed))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("world", help="a world name in worlds/ (env1, env2) or a path")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--lanes", type=float, nargs="*", default=[3.5, 5.5, 7.5],
                        help="x of the walkers' paths, m (env2's by default)")
    args = parser.parse_args()
    world = Path(args.world)
    if not world.is_file():
        world = REPO / "worlds" / f"{args.world}.yaml"
    if not world.is_file():
        parser.error(f"{args.world}: no such world")
    rows = collisions(args.model, world, args.episodes)
    print("episode  x (m)  y (m)  yaw (deg)  person bearing (deg)  person vx, vy (m/s)  t (s)"
          "  robot speed (m/s)")
    for k, x, y, yaw, bearing, vx, vy, t, speed in rows:
        print(f"{k:7d} {x:6.2f} {y:6.2f} {yaw:9.0f} {bearing:21.0f} {vx:9.2f}, {vy:5.2f} "
              f"{t:8.1f} {speed:6.2f}")
    n = len(rows)
    print(f"{n} collisions with people in {args.episodes} episodes")
    if n and args.lanes:
        lanes = np.array(args.lanes)
        lane = [float(lanes[np.argmin(np.abs(lanes - r[1]))]) for r in rows]
        inside = sum(min(abs(r[1] - lanes)) < 0.6 for r in rows)
        print(f"inside a lane (within 0.6 m of its x): {inside}; by lane: "
              + ", ".join(f"x {x}: {c}" for x, c in sorted(Counter(lane).items())))
        bearings = np.abs([r[4] for r in rows])
        print(f"person behind the frontal 180 deg (|bearing| > 90): {(bearings > 90).sum()}, "
              f"60-90 deg: {((bearings > 60) & (bearings <= 90)).sum()}, "
              f"within 60 deg: {(bearings <= 60).sum()}")
        ys = np.array([r[2] for r in rows])
        print(f"robot's y at contact: {ys.min():.2f} to {ys.max():.2f} m (median "
              f"{np.median(ys):.2f})")
        speeds = np.array([r[8] for r in rows])
        print(f"robot's speed over the last 0.5 s: median {np.median(speeds):.2f} m/s; "
              f"below 0.05 m/s (standing) in {(speeds < 0.05).sum()}")


if __name__ == "__main__":
    main()
