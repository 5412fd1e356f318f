#!/usr/bin/env python3
"""How well can the avoidance scenes be done at all? A planner that cheats, for scale.

The default method is the constant-velocity planner of ``cae_explore.policy.privileged``
(:class:`HorizonTeacher`): each 0.1 s
it tries 5 speeds x 9 turn rates held for ``--horizon`` s, predicts the robot's arc and
every pedestrian's straight walk from the simulator's ground truth (positions and
velocities the policy never sees), and takes the command with the most progress toward
the goal among those keeping ``--margin`` m from people and walls; with none, the one with
the most clearance. Same episodes as ``cae-explore eval-avoid`` (seeds from 2^31, 300 steps,
the robot's speed and acceleration limits). An existence check of what the scenes allow,
not a method: the robot has no ground truth.

``--method line`` is a stronger cheat for scenes whose people all ignore the robot (their
walks then do not depend on it): it knows every person's whole future (a copy of the crowd
stepped ahead) and searches, over the 0.1 s steps, every speed profile along the straight
line from the start to the goal (speeds 0 to v_max in steps of a_max x 0.1 s, the robot
facing the goal), for the earliest arrival that keeps ``--margin`` m from everyone at every
step; then drives it in the real episode. Turning is never used, so this is a lower
bound of what the scene allows.

  tools/env.sh python experiments/oracle_planners/avoid_oracle.py env2 --horizon 3 --margin 0.3 \
      [--episodes 100]
  tools/env.sh python experiments/oracle_planners/avoid_oracle.py env2 --method line --margin 0.1
"""
import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import UNSEEN_SEED  # noqa: E402
from cae_explore.policy.observation import unscale_action  # noqa: E402
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams, line_plan  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world", help="env1 or env2 (any world name in worlds/)")
    parser.add_argument("--horizon", type=float, default=3.0, help="s")
    parser.add_argument("--margin", type=float, default=0.3, help="m")
    parser.add_argument("--smoothness", type=float, default=0.0,
                        help="m of progress a change of 1 m/s or rad/s costs (teacher)")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--method", choices=["sample", "line"], default="sample")
    parser.add_argument("--keep-right", type=float, default=0.0,
                        help="m of progress a full right turn is worth (teacher)")
    args = parser.parse_args()
    env = NavigationEnv(REPO / "worlds" / f"{args.world}.yaml", max_steps=300)
    teacher = HorizonTeacher(env.obs_params, TeacherParams(
        horizon=args.horizon, margin=args.margin, smoothness=args.smoothness,
        keep_right=args.keep_right))
    events = {"goal": 0, "collision": 0, "timeout": 0}
    arrivals = []  # s, of the successful episodes
    for k in range(args.episodes):
        env.reset(seed=UNSEEN_SEED + k)
        profile = line_plan(env, args.margin) if args.method == "line" else None
        if args.method == "line" and profile is None:
            profile = [0.0] * env.max_steps  # no safe profile: stand still (and be judged)
        while True:
            if profile is not None:
                v, w = (profile[env.steps] if env.steps < len(profile) else 0.0), 0.0
            else:
                v, w = teacher.command(env)
            action = unscale_action(v, w, env.obs_params)
            _, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                events[info["event"]] += 1
                if info["event"] == "goal":
                    arrivals.append(env.steps * env.dt)
                break
    n = args.episodes
    how = "line plan" if args.method == "line" else f"horizon {args.horizon:g} s"
    print(f"{args.world} {how} margin {args.margin:g} m, {n} episodes: "
          f"success {events['goal'] / n:.2f}, collision {events['collision'] / n:.2f}, "
          f"timeout {events['timeout'] / n:.2f}, mean time to the goal "
          f"{np.mean(arrivals) if arrivals else float('nan'):.1f} s")


if __name__ == "__main__":
    main()
