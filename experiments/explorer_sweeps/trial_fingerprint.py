#!/usr/bin/env python3
"""Fingerprint of a few headless trials, to check that a speed-up changes no result.

Runs CAE with the shipped pretrained policy on cafeteria seeds 0-2, corridor seed 0 and
car park seed 0 (about 30 s of wall time) and prints every field of each TrialResult but
the wall time, one JSON line a trial. Run it before and after a change and compare:

  tools/env.sh python experiments/explorer_sweeps/trial_fingerprint.py > /tmp/before.txt
  ... change the code ...
  tools/env.sh python experiments/explorer_sweeps/trial_fingerprint.py | diff /tmp/before.txt - && echo same

``--src DIR`` runs the package from another source tree (a copy of ``src/`` taken before
the change, say), so both can be fingerprinted from one checkout.
"""
import argparse
import json
import os
import sys
from dataclasses import asdict
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parents[2]
TRIALS = (("cafeteria", 0), ("cafeteria", 1), ("cafeteria", 2), ("corridor", 0), ("car_park", 0))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--src", type=Path, default=REPO / "src",
                        help="source tree holding the cae_explore package (default: ours)")
    args = parser.parse_args()
    if not (args.src / "cae_explore" / "__init__.py").is_file():
        parser.error(f"--src {args.src}: no cae_explore package there")
    sys.path.insert(0, str(args.src))
    from cae_explore.runner import run_trial
    for world, seed in TRIALS:
        result, _, _ = run_trial(REPO / "worlds" / f"{world}.yaml", method="cae", seed=seed,
                                 policy=REPO / "models" / "pretrained.npz", time_limit=600)
        fields = asdict(result)
        del fields["wall_s"]  # the only field that may differ between identical runs
        print(json.dumps(fields), flush=True)


if __name__ == "__main__":
    main()
