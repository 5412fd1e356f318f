#!/usr/bin/env python3
"""Judge a training run's snapshots (``RUN/snapshots/actor_STEPS.npz``) on validation seeds.

Each snapshot runs ``--episodes`` seeded episodes on env1, env2 and the run's own training
world. The seeds start at ``UNSEEN_SEED + 10**6``: never drawn in training (those are below
2^31) and disjoint from eval-avoid's test seeds (``UNSEEN_SEED`` onwards, at most 10^6
episodes), so a snapshot chosen here is then tested on episodes it was not chosen on.
Writes ``RUN/snapshots.csv`` (a row per snapshot and world) and prints the snapshot with
the best mean success over env1 and env2.

Run: tools/env.sh python tools/eval_snapshots.py RUN [--episodes N] [--steps STEPS...]
[--shield]
(``--steps``: judge only the snapshots of those step counts; ``snapshots.csv`` then holds
only them.)
"""
import argparse
import csv
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.policy.evaluate import VALIDATION_SEED, evaluate  # noqa: E402


def steps_of(snapshot):
    """The step count in a snapshot's name, ``actor_STEPS.npz``."""
    return int(snapshot.stem.split("_")[1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="a training run's output directory")
    parser.add_argument("--episodes", type=int, default=50, help="per snapshot and world")
    parser.add_argument("--steps", type=int, nargs="+", help="only these snapshots")
    parser.add_argument("--shield", action="store_true",
                        help="drive through the tracker, the shield and the safety layer, as "
                             "eval-avoid --shield on (for a model trained with --shield)")
    args = parser.parse_args()
    snapshots = sorted((args.run / "snapshots").glob("actor_*.npz"))
    if not snapshots:
        parser.error(f"{args.run / 'snapshots'}: no actor_STEPS.npz (train with --snapshot-every)")
    if args.steps:
        missing = set(args.steps) - {steps_of(p) for p in snapshots}
        if missing:
            parser.error(f"{args.run / 'snapshots'}: no snapshot at steps {sorted(missing)}")
        snapshots = [p for p in snapshots if steps_of(p) in args.steps]
    try:
        own = Path(json.loads((args.run / "config.json").read_text())["world"])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        parser.error(f"{args.run / 'config.json'}: cannot read the run's training world ({exc!r})")
    own = own if own.is_absolute() else REPO / own
    worlds = [REPO / "worlds" / "env1.yaml", REPO / "worlds" / "env2.yaml", own]
    rows = []
    for snapshot in snapshots:
        steps = steps_of(snapshot)
        for world in worlds:
            s = evaluate(snapshot, world, args.episodes, seed=VALIDATION_SEED,
                         shield=args.shield)
            rows.append({"steps": steps, "world": s.world, "episodes": s.episodes,
                         "success": s.success, "collision": s.collision, "timeout": s.timeout})
            print(json.dumps(rows[-1]), flush=True)
    with open(args.run / "snapshots.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    avoid = {}
    for row in rows:
        if row["world"] in ("env1", "env2"):
            avoid.setdefault(row["steps"], []).append(row["success"])
    best = max(avoid, key=lambda k: (sum(avoid[k]) / len(avoid[k]), k))
    print(f"best on validation (mean env1/env2 success {sum(avoid[best]) / 2:.2f}): "
          f"{args.run / 'snapshots' / f'actor_{best:07d}.npz'}")


if __name__ == "__main__":
    main()
