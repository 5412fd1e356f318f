#!/usr/bin/env python3
"""How well can the avoidance scenes be done at all? A planner that cheats, for scale.

The default method is the privileged teacher of ``cae_explore.policy.teacher``: each 0.1 s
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
import copy
import math
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import UNSEEN_SEED  # noqa: E402
from cae_explore.policy.observation import unscale_action  # noqa: E402
from cae_explore.policy.teacher import HorizonTeacher, TeacherParams  # noqa: E402


def line_plan(env, margin):
    """Speeds (m/s, one per 0.1 s step) for the earliest safe arrival along the start-goal
    line, or None. Exhaustive over the grid of reachable (position, speed) states."""
    sim, dt = env.sim, env.dt
    if sim.crowd.reacts.any():
        raise SystemExit("--method line: every person must ignore the robot (reacts_to_robot: false)")
    gt, (gx, gy) = env.result.ground_truth, sim.goal
    length = math.hypot(gx - gt.x, gy - gt.y)
    ux, uy = (gx - gt.x) / length, (gy - gt.y) / length
    if abs(math.remainder(math.atan2(uy, ux) - gt.yaw, math.tau)) > 1e-6:
        raise SystemExit("--method line: the robot must start facing the goal")
    dv = sim.robot.a_max * dt
    speeds = np.arange(0.0, env.obs_params.v_max + 1e-9, dv)  # (V,)
    ds = dv * dt                                                 # position grid, m
    shifts = [int(round(v * dt / ds)) for v in speeds]           # cells moved per step
    cells = int(math.ceil(length / ds)) + 1
    crowd = copy.deepcopy(sim.crowd)
    reach = sim.robot.radius + crowd.radius + margin             # (N,)
    along = np.arange(cells) * ds                                # (S,)
    alive = np.zeros((cells, len(speeds)), bool)
    alive[0, 0] = True
    history = []
    goal_cell = int(math.ceil((length - env.goal_tolerance) / ds))
    for _ in range(env.max_steps):
        crowd.step(dt)
        # Which positions along the line are clear of everyone at the end of this step.
        px = gt.x + ux * along[:, None] - crowd.pos[:, 0]
        py = gt.y + uy * along[:, None] - crowd.pos[:, 1]
        clear = (np.hypot(px, py) > reach).all(axis=1)           # (S,)
        nxt = np.zeros_like(alive)
        parent = np.full(alive.shape, -1, np.int64)
        for j, shift in enumerate(shifts):   # the speed held over this step
            for i in (j - 1, j, j + 1):      # the speed before it
                if 0 <= i < len(speeds):
                    moved = np.zeros(cells, bool)
                    moved[shift:] = alive[:cells - shift, i]
                    new = moved & clear & ~nxt[:, j]
                    nxt[:, j] |= new
                    parent[new, j] = i
        history.append(parent)
        alive = nxt
        done = np.flatnonzero(alive[goal_cell:].any(axis=1))
        if len(done):
            cell, j = goal_cell + done[0], int(np.flatnonzero(alive[goal_cell + done[0]])[0])
            profile = []
            for parent in reversed(history):  # walk back: cell and speed of every step
                profile.append(speeds[j])
                cell, j = cell - shifts[j], parent[cell, j]
            return profile[::-1]
        if not alive.any():
            return None
    return None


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
