#!/usr/bin/env python3
"""How much of each CAE trial of the paper's worlds (seeds 0-4) the explorer spends
following a path to a frontier of its map, against driving to a scan candidate: the share
of 0.1 s steps in each state, with the trial's time (s) and distance (m). Two processes.

Run: tools/env.sh python experiments/explorer_sweeps/frontier_share.py
"""
import statistics
import sys
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.runner import run_trial  # noqa: E402

WORLDS = ("corridor", "cafeteria", "car_park")


def shares(job):
    """``(world, seed, time s, distance m, frontier share, drive share)`` of one trial."""
    world, seed = job
    steps = Counter()

    def count(sim, explorer, decision):
        steps[decision.state] += 1
    result, _, _ = run_trial(REPO / "worlds" / f"{world}.yaml", method="cae", seed=seed,
                             time_limit=600, policy=REPO / "models" / "pretrained.npz",
                             on_step=count)
    total = sum(steps.values())
    return (world, seed, result.time_s, result.distance_m, steps["frontier"] / total,
            steps["drive"] / total)


def main():
    jobs = [(world, seed) for world in WORLDS for seed in range(5)]
    with ProcessPoolExecutor(2) as pool:
        rows = list(pool.map(shares, jobs))
    print("| world | seed | time (s) | distance (m) | frontier share | candidate share |")
    print("|---|---|---|---|---|---|")
    for world, seed, time_s, distance, frontier, drive in rows:
        print(f"| {world} | {seed} | {time_s:.1f} | {distance:.1f} | {frontier:.2f} | {drive:.2f} |")
    for world in WORLDS:
        mine = [row[4] for row in rows if row[0] == world]
        print(f"\n{world}: frontier share mean {statistics.fmean(mine):.2f} "
              f"({min(mine):.2f}-{max(mine):.2f})")


if __name__ == "__main__":
    main()
