#!/usr/bin/env python3
"""Two ways to count a run's candidate points, CAE against GDAE, over the same trials.

``offered``: every candidate a scan offers to the store, merged or not, summed over the
run: the ``candidates`` column of results.csv and what the paper-experiment targets
compare (the paper's Av.p, "the total number of potential local target points generated
during exploration"). ``stored``: the distinct candidates the store kept, after merging
offers within ``store.merge_radius`` of one already stored. The paper does not say which it
counted; this prints both.

  OPENBLAS_CORETYPE=Haswell tools/env.sh python experiments/explorer_sweeps/candidate_counts.py [--trials 5]
"""
import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.runner import run_trial  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=5, help="seeds 0..N-1")
    parser.add_argument("--worlds", nargs="+", default=["corridor", "cafeteria", "car_park"])
    args = parser.parse_args()
    model = REPO / "models" / "pretrained.npz"
    for world in args.worlds:
        for method in ("cae", "gdae"):
            offered = stored = 0
            for seed in range(args.trials):
                _, explorer, _ = run_trial(REPO / "worlds" / f"{world}.yaml", method=method,
                                           seed=seed, policy=model)
                offered += explorer.store.generated
                stored += explorer.store.stored
            print(f"{world:9s} {method:4s} mean per trial over seeds 0-{args.trials - 1}: "
                  f"offered {offered / args.trials:.0f}, stored {stored / args.trials:.1f}")


if __name__ == "__main__":
    main()
