#!/usr/bin/env python3
"""Pose and map on drifting odometry: ATE and map accuracy, with and without scan matching.

Each world x odometry noise (0: exact, 1: the TurtleBot2 profile, 2: twice it) x matching
(on, off; off only at noise 1) x seed, CAE driven by the shipped policy through the shield,
as explore.launch drives, 600 s per trial. Prints the table and writes ``OUT/results.csv``
(a row per trial, resumable), ``OUT/table.md`` and ``OUT/machine.md``. Targets: ATE <= 0.10 m
in every trial of the paper's worlds with noise 1 and matching, and >= 95 % of the map's
occupied cells within 2 cells of a true obstacle.

Run: tools/env.sh python bench/bench_drift.py [--seeds 5] [--workers 2] [--out results/drift]
     [--worlds worlds/corridor.yaml ...] [--conditions 0:on 1:off 1:on 2:on]
"""
import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.analysis.drift import DRIFT_FIELDS, drift_tables, drift_trial  # noqa: E402
from cae_explore.jobs import run_jobs, write_rows  # noqa: E402
from cae_explore.sim import load_world  # noqa: E402

PAPER_WORLDS = [REPO / "worlds" / f"{name}.yaml" for name in ("corridor", "cafeteria", "car_park")]
REAL_MAP_WORLDS = [REPO / "worlds" / "suite" / f"{name}.yaml"
                   for name in ("autolab_0", "cave_0", "rooms_0", "turtlebot3_0")]
CONDITIONS = ["0:on", "1:off", "1:on", "2:on"]  # odometry noise : scan matching


def condition(text):
    """``(noise, matching)`` of ``NOISE:on`` or ``NOISE:off``."""
    noise, _, matching = text.partition(":")
    if matching not in ("on", "off"):
        raise argparse.ArgumentTypeError(f"{text!r}: expected NOISE:on or NOISE:off")
    try:
        value = float(noise)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: the noise {noise!r} is not a number")
    if not 0.0 <= value <= 100.0:
        raise argparse.ArgumentTypeError(f"{text!r}: the noise must lie in [0, 100]")
    return value, matching == "on"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", nargs="+", type=Path, default=PAPER_WORLDS + REAL_MAP_WORLDS)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=600.0)
    parser.add_argument("--out", type=Path, default=REPO / "results" / "drift")
    parser.add_argument("--conditions", nargs="+", type=condition,
                        default=[condition(c) for c in CONDITIONS],
                        help="NOISE:on|off, the odometry profile's scale and scan matching")
    args = parser.parse_args()
    policy = str((REPO / "models" / "pretrained.npz").resolve())
    jobs = [{"path": str(w.resolve()), "world": load_world(w).name, "noise": noise,
             "matching": matching, "seed": seed, "time_limit": args.time_limit,
             "policy": policy}
            for w in args.worlds for noise, matching in args.conditions
            for seed in range(args.seeds)]
    args.out.mkdir(parents=True, exist_ok=True)
    rows = run_jobs(drift_trial, jobs,
                    lambda r: (str(r["world"]), str(float(r["noise"])), str(int(r["matching"])),
                               str(r["seed"])),
                    args.out / "results.csv", DRIFT_FIELDS, workers=args.workers,
                    command="bench_drift",
                    settings={"time_limit": args.time_limit, "policy": policy})
    rows.sort(key=lambda r: (r["world"], float(r["noise"]), int(r["matching"]), int(r["seed"])))
    write_rows(args.out / "results.csv", DRIFT_FIELDS, rows)
    table = drift_tables(rows)
    (args.out / "table.md").write_text(table)
    print(table)


if __name__ == "__main__":
    main()
