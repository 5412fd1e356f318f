#!/usr/bin/env python3
"""Score the distillation's teacher alone on the validation seeds of an avoidance scene.

The teacher of ``distill_truth.py``: the constant-velocity planner (ground truth) while a
person is within ``--near`` m, the pretrained actor otherwise. ``--variant`` swaps in one of
``planner_variants.py``'s planners.

Run: tools/env.sh python experiments/truth_distill/teacher_check.py env2 --near 4 --horizon 4 \
    --keep-right 0.3 --smoothness 0.2 [--episodes 100] [--variant latest_contact|two_segment]
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import VALIDATION_SEED  # noqa: E402
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams  # noqa: E402
from distill_truth import teacher_label  # noqa: E402
from planner_variants import LatestContactTeacher, TwoSegmentTeacher  # noqa: E402

VARIANTS = {"plain": HorizonTeacher, "latest_contact": LatestContactTeacher,
            "two_segment": TwoSegmentTeacher}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world", help="a world name in worlds/, e.g. env2")
    parser.add_argument("--near", type=float, default=3.0, help="m")
    parser.add_argument("--horizon", type=float, default=3.0, help="s")
    parser.add_argument("--margin", type=float, default=0.3, help="m")
    parser.add_argument("--speeds", type=int, default=5)
    parser.add_argument("--turns", type=int, default=9)
    parser.add_argument("--keep-right", type=float, default=0.0, help="m")
    parser.add_argument("--smoothness", type=float, default=0.0, help="m per m/s or rad/s")
    parser.add_argument("--variant", choices=sorted(VARIANTS), default="plain")
    parser.add_argument("--episodes", type=int, default=100)
    args = parser.parse_args()
    pretrained = NumpyActor.load(REPO / "models" / "pretrained.npz")
    env = NavigationEnv(REPO / "worlds" / f"{args.world}.yaml",
                        observation=pretrained.observation, max_steps=300)
    planner = VARIANTS[args.variant](pretrained.observation, TeacherParams(
        horizon=args.horizon, margin=args.margin, speeds=args.speeds, turns=args.turns,
        keep_right=args.keep_right, smoothness=args.smoothness), env.dt)
    events = []
    for k in range(args.episodes):
        obs, _ = env.reset(seed=VALIDATION_SEED + k)
        while True:
            action, _ = teacher_label(env, obs, planner, pretrained, args.near)
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                events.append(info["event"])
                break
    n = args.episodes
    print(f"{args.world} {vars(args)}: " + ", ".join(
        f"{e} {events.count(e) / n:.2f}" for e in ("goal", "collision", "timeout")))


if __name__ == "__main__":
    main()
