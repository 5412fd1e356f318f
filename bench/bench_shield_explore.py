#!/usr/bin/env python3
"""Exploration with and without the time-to-collision shield, headless, as a table.

Each world x seed runs twice with the shipped driver (the policy ``models/pretrained.npz``
through the safety layer, as explore.launch drives): with ``shield=False`` and with
``shield=True`` (the laser people tracker and the shield before the safety layer). Per
world and setting: goals reached, collisions (walls or people: a trial ends at its first),
the mean time and distance of the reached trials.

Run: tools/env.sh python bench/bench_shield_explore.py [--worlds corridor cafeteria car_park]
     [--seeds 0-4] [--out results/shield/explore.csv] [--workers 2]
"""
import argparse
import csv
import os
from dataclasses import asdict
from multiprocessing import get_context
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MODEL = REPO / "models" / "pretrained.npz"


def one(job):
    os.environ["OMP_NUM_THREADS"] = "1"
    from cae_explore.runner import run_trial
    world, seed, shield = job
    result, _, _ = run_trial(REPO / "worlds" / f"{world}.yaml", seed=seed, policy=str(MODEL),
                             shield=shield)
    return {**asdict(result), "shield": "on" if shield else "off"}


def seeds(text):
    low, _, high = text.partition("-")
    return list(range(int(low), int(high or low) + 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", default=["corridor", "cafeteria", "car_park"])
    parser.add_argument("--seeds", type=seeds, default=seeds("0-4"), help="e.g. 0-4")
    parser.add_argument("--out", help="CSV of every trial")
    parser.add_argument("--workers", type=int, default=2, help="processes (default 2)")
    args = parser.parse_args()
    jobs = [(w, s, shield) for w in args.worlds for s in args.seeds for shield in (False, True)]
    with get_context("spawn").Pool(args.workers) as pool:
        rows = list(pool.imap(one, jobs))
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        with open(args.out, "w", newline="") as f:
            writer = csv.DictWriter(f, list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    print("| world | seeds | shield | reached | collisions | mean time (s) | mean distance (m) |")
    print("|---|---|---|---|---|---|---|")
    for world in args.worlds:
        for shield in ("off", "on"):
            group = [r for r in rows if r["world"] == world and r["shield"] == shield]
            done = [r for r in group if r["reached"]]
            mean = (lambda key: sum(r[key] for r in done) / len(done)) if done else None
            print(f"| {world} | {args.seeds[0]}-{args.seeds[-1]} | {shield} | "
                  f"{len(done)}/{len(group)} | {sum(r['collisions'] for r in group)} | "
                  f"{mean('time_s') if mean else float('nan'):.1f} | "
                  f"{mean('distance_m') if mean else float('nan'):.1f} |")


if __name__ == "__main__":
    main()
