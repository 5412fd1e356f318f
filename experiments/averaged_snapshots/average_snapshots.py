#!/usr/bin/env python3
"""Average a training run's actor snapshots, weight by weight (as stochastic weight
averaging does), into one model file.

A run's snapshots a few thousand updates apart can score very differently on the same
episodes (c_katt10: env2 from 0.00 to 0.58 between snapshots 5k steps apart); the mean
of their weights shows what the run has learned steadily rather than at one lucky
moment. Every snapshot must have the same layout and sizes (one run's always do).

  tools/env.sh python experiments/averaged_snapshots/average_snapshots.py RUN \
      --first STEPS --last STEPS --out M.npz

Averages ``RUN/snapshots/actor_STEPS.npz`` for ``first <= STEPS <= last``; the output's
card (its ``meta``) lists the snapshots averaged.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.policy.actor import NumpyActor, PolicyModelError  # noqa: E402
from eval_snapshots import steps_of  # noqa: E402  (this folder: the snapshot names)


def average(files):
    """A :class:`NumpyActor` whose every weight is the mean over the model files."""
    actors = [NumpyActor.load(f) for f in files]
    first = actors[0]
    for f, actor in zip(files[1:], actors[1:]):
        if [w.shape for w, _ in actor.layers] != [w.shape for w, _ in first.layers] or \
                actor.observation != first.observation:
            raise PolicyModelError(f"{f}: layout or sizes differ from {files[0]}")
    layers = [(np.mean([a.layers[k][0] for a in actors], axis=0),
               np.mean([a.layers[k][1] for a in actors], axis=0))
              for k in range(len(first.layers))]
    return NumpyActor(layers, first.observation, first.meta)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("--first", type=int, required=True, help="first snapshot's steps")
    parser.add_argument("--last", type=int, required=True, help="last snapshot's steps")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    folder = Path(args.run) / "snapshots"
    if not folder.is_dir():
        parser.error(f"{folder}: no snapshots folder (train with --snapshot-every)")
    files = sorted((p for p in folder.glob("actor_*.npz")
                    if args.first <= steps_of(p) <= args.last), key=steps_of)
    if not files:
        parser.error(f"{folder}: no snapshot between {args.first} and {args.last} steps")
    try:
        model = average(files)
    except PolicyModelError as exc:
        parser.error(str(exc))
    model.save(args.out, {"averaged_snapshots": [f"{args.run}/snapshots/{f.name}"
                                                 for f in files]})
    print(f"{args.out}: the mean of {len(files)} snapshots, "
          f"{steps_of(files[0])} to {steps_of(files[-1])} steps")


if __name__ == "__main__":
    main()
