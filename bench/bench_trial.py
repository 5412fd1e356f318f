#!/usr/bin/env python3
"""How much faster than real time one headless cafeteria trial runs, on one thread.

The whole system as ``cae-explore run`` runs it: the simulator (cafeteria, ten people,
UTM-30LX), the CAE explorer, the shipped TD3 policy and the safety layer, 0.1 s steps.
Target: at least 50x real time (simulated seconds per wall second).

Baseline in the same run: the simulator alone, stepped as many times with the robot
standing still, so the ratio shows what the exploration and the policy cost on top.

Run: tools/env.sh python bench/bench_trial.py [--seeds N] [--time-limit S]
"""
import argparse
import os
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
    parser.add_argument("--time-limit", type=float, default=600.0, help="s of sim time")
    args = parser.parse_args()
    sim_s = wall_s = 0.0
    for seed in range(args.seeds):
        result, _, _ = run_trial(WORLD, method="cae", seed=seed, policy=MODEL,
                                 time_limit=args.time_limit)
        sim_s += result.time_s
        wall_s += result.wall_s
        print(f"seed {seed}: {result.outcome} in {result.time_s:.1f} s sim, "
              f"{result.wall_s:.2f} s wall: {result.time_s / result.wall_s:.1f}x real time")
    rtf = sim_s / wall_s
    base = simulator_only(int(round(sim_s / 0.1 / args.seeds)))
    print(f"headless cafeteria trial (CAE + TD3 + safety): {rtf:.1f}x real time "
          f"(target >= {TARGET:g}x: {'met' if rtf >= TARGET else 'MISSED'})")
    print(f"baseline, the simulator alone in the same run: {base:.1f}x real time; "
          f"the trial runs at {rtf / base:.2f} of it")


if __name__ == "__main__":
    main()
