#!/usr/bin/env python3
"""One headless trial with drifting odometry: the map pose's error against the ground truth.

Runs CAE with the go-to-point controller (quicker than the policy), or with ``--policy``
the shipped TD3 policy through the shield as explore.launch drives, on a world whose
odometry is the TurtleBot2 profile scaled by NOISE, with any scan-matching parameters
overridden, and prints the outcome, the ATE (RMS position error), the mean and largest
heading error, the final error and the refusals.

Run: tools/env.sh python experiments/scan_matching/pose_error_trial.py WORLD SEED NOISE
         [--match key=value ...] [--no-people] [--policy models/pretrained.npz]
e.g. ... worlds/corridor.yaml 3 1 --match heading_noise=0.001
"""
import argparse
import dataclasses
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

import numpy as np  # noqa: E402

from cae_explore.analysis.drift import with_odometry_noise  # noqa: E402
from cae_explore.frames import to_local  # noqa: E402
from cae_explore.mapping.matching import MatchParams  # noqa: E402
from cae_explore.planning import ExplorerParams  # noqa: E402
from cae_explore.runner import run_trial  # noqa: E402
from cae_explore.sim import load_world  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world", type=Path)
    parser.add_argument("seed", type=int)
    parser.add_argument("noise", type=float)
    parser.add_argument("--match", nargs="*", default=[], help="MatchParams key=value")
    parser.add_argument("--no-people", action="store_true")
    parser.add_argument("--policy", type=Path, help="a numpy actor to drive with")
    args = parser.parse_args()
    world = with_odometry_noise(load_world(args.world), args.noise)
    if args.no_people:
        world = dataclasses.replace(world, pedestrians=[])
    overrides = {k: float(v) for k, v in (kv.split("=") for kv in args.match)}
    params = ExplorerParams(matching=MatchParams(**overrides))
    errors = []

    def on_step(sim, explorer, decision):
        truth = to_local(sim.start_pose, sim.pose[:2])
        yaw = sim.pose[2] - sim.start_pose[2]
        pose = explorer.pose
        errors.append((pose[0] - truth[0], pose[1] - truth[1],
                       (pose[2] - yaw + math.pi) % (2 * math.pi) - math.pi))

    result, explorer, _ = run_trial(world, method="cae", seed=args.seed, on_step=on_step,
                                    explorer_params=params,
                                    policy=None if args.policy is None else str(args.policy))
    e = np.array(errors[:-1])  # (the last step is the end, after the explorer's last pose)
    print(f"{args.world.stem} seed {args.seed} noise {args.noise:g}x {overrides}: "
          f"{result.outcome} {result.time_s} s, ATE {result.pose_error_m:.4f} m, heading "
          f"error mean {e[:, 2].mean():.4f} max {np.abs(e[:, 2]).max():.4f} rad, final "
          f"{np.round(e[-1], 3).tolist()}, refused {explorer.matcher.refused}")


if __name__ == "__main__":
    main()
