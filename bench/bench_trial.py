#!/usr/bin/env python3
"""How much faster than real time one headless cafeteria trial runs, on one thread.

The whole system as ``cae-explore run`` runs it: the simulator (cafeteria, ten people,
UTM-30LX), the CAE explorer, the shipped TD3 policy and the safety layer, 0.1 s steps.
Target: at least 50x real time (simulated seconds per wall second).

Baseline in the same run: the simulator alone, stepped as many times with the robot
standing still, so the ratio shows what the exploration and the policy cost on top.
The figures are medians over repeats of the whole set of trials (the machines here are
shared and noisy); every repeat's figure is printed beside them. The trials are the same
in every repeat (same seeds): only the wall time varies.

Run: tools/env.sh python bench/bench_trial.py [--seeds N] [--repeats K] [--time-limit S]
"""
import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.runner import run_trial  # noqa: E402
from cae_explore.sim import Simulator, load_world  # noqa: E402

WORLD = REPO / "worlds" / "cafeteria.yaml"
MODEL = REPO / "models" / "pretrained.npz"
TARGET = 50.0


def simulator_only(steps):
    """Real-time factor of the bare simulator over ``steps`` 0.1 s steps."""
    sim = Simulator(load_world(WORLD))
    sim.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step(0.0, 0.0, 0.1)
    return steps * 0.1 / (time.perf_counter() - t0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3, help="trials (seeds 0..N-1)")
    parser.add_argument("--repeats", type=int, default=3, help="runs of the whole set")
    parser.add_argument("--time-limit", type=float, default=600.0, help="s of sim time")
    args = parser.parse_args()
    if args.seeds < 1 or args.repeats < 1:
        parser.error("--seeds and --repeats must be at least 1")
    rtfs, bases = [], []
    for repeat in range(args.repeats):
        sim_s = wall_s = 0.0
        for seed in range(args.seeds):
            result, _, _ = run_trial(WORLD, method="cae", seed=seed, policy=MODEL,
                                     time_limit=args.time_limit)
            sim_s += result.time_s
            wall_s += result.wall_s
            if repeat == 0:
                print(f"seed {seed}: {result.outcome} in {result.time_s:.1f} s sim, "
                      f"{result.wall_s:.2f} s wall: {result.time_s / result.wall_s:.1f}x real time")
        rtfs.append(sim_s / wall_s)
        bases.append(simulator_only(int(round(sim_s / 0.1 / args.seeds))))
    rtf, base = statistics.median(rtfs), statistics.median(bases)
    print(f"headless cafeteria trial (CAE + TD3 + safety): {rtf:.1f}x real time "
          f"(runs: {', '.join(f'{r:.1f}' for r in rtfs)}; "
          f"target >= {TARGET:g}x: {'met' if rtf >= TARGET else 'MISSED'})")
    print(f"baseline, the simulator alone in the same runs: {base:.1f}x real time "
          f"(runs: {', '.join(f'{b:.1f}' for b in bases)}); the trial runs at "
          f"{rtf / base:.2f} of it")


if __name__ == "__main__":
    main()
