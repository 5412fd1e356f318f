#!/usr/bin/env python3
"""The reward audit (:mod:`cae_explore.policy.reward_audit`) as a table: each reward's mean
discounted return for the scripted behaviours on env1, env2 and the dynamic training
worlds, and whether it ranks the safe planners above standing still and driving straight.

    tools/env.sh python tools/reward_audit.py [--episodes 100] [--rewards static transfer]
Exits 1 when a reward of ``--require`` fails the ranking.
"""
import argparse
import sys
from pathlib import Path

from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.reward_audit import BEHAVIOURS, REWARDS, audit, ranking_failures

REPO = Path(__file__).resolve().parent.parent
SCENES = {"env1": REPO / "worlds" / "env1.yaml", "env2": REPO / "worlds" / "env2.yaml",
          "train_dynamic": REPO / "worlds" / "train_dynamic.yaml"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--first-seed", type=int, default=2 ** 31)
    parser.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    parser.add_argument("--rewards", nargs="+", default=list(REWARDS), choices=list(REWARDS))
    parser.add_argument("--behaviours", nargs="+", default=list(BEHAVIOURS),
                        choices=list(BEHAVIOURS))
    parser.add_argument("--model", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--require", nargs="*", default=[], choices=list(REWARDS),
                        help="rewards that must pass the ranking (exit 1 otherwise)")
    args = parser.parse_args()
    actor = NumpyActor.load(args.model)
    rows = audit({s: SCENES[s] for s in args.scenes}, args.rewards, args.behaviours,
                 args.episodes, args.first_seed, actor, actor.observation)
    print(f"Seeds {args.first_seed}..{args.first_seed + args.episodes - 1}; "
          f"pretrained = {Path(args.model).name}")
    print("| scene | reward | behaviour | episodes | success | collision | timeout "
          "| mean discounted return | std. error |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r.scene} | {r.reward} | {r.behaviour} | {r.episodes} | {r.success:.2f} | "
              f"{r.collision:.2f} | {r.timeout:.2f} | {r.mean_return:.1f} | {r.stderr:.1f} |")
    failures = ranking_failures(rows)
    print()
    for reward in args.rewards:
        mine = [f for f in failures if f[1] == reward]
        print(f"{reward}: " + ("ranks the safe planners first in every scene" if not mine else
                               "; ".join(f"{s}: {b} not above {o}" for s, _, b, o in mine)))
    if any(f[1] in args.require for f in failures):
        sys.exit(1)


if __name__ == "__main__":
    main()
