#!/usr/bin/env python3
"""People's predicted paths drawn into the laser bins: does the pretrained actor, unchanged,
then avoid them?

The pretrained actor keeps off anything its 20 frontal bins show. Here each person the
tracker reports (``--people tracker``: tracks and out-of-view hypotheses, as the shield
takes them; ``truth``: the simulator's people, evaluation only) is drawn into the bins as
the discs it would cover walking on at constant velocity for ``--horizon`` s (every
``--time-step`` s), so a crossing walker shows as a wall across the robot's way, ahead
of where the walker is now, and a head-on walker as a wall nearer than they are. The
observation keeps its layout (every model of that layout reads it).

Run: tools/env.sh python experiments/predicted_bins/predicted_bins.py worlds/env2.yaml \
    --horizon 2 [--people truth] [--episodes 100] [--first-seed 2147484648] [--shield on]
"""
import argparse
import math
import sys
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "experiments" / "shield_contacts"))

import numpy as np  # noqa: E402

from cae_explore.frames import to_local  # noqa: E402
from cae_explore.perception.people import PeopleParams  # noqa: E402
from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import VALIDATION_SEED  # noqa: E402
from cae_explore.policy.observation import scale_action  # noqa: E402
from cae_explore.safety import SafetyLayer, SafetyParams, Shield, ShieldParams, people_now  # noqa: E402
from cae_explore.safety.shield import People  # noqa: E402
from shield_contacts import true_people  # noqa: E402


def predicted_bins(people, pose, params, horizon, time_step, margin=0.0):
    """``(bins,)`` normalised ranges (as :func:`laser_bins`) of the discs ``people``
    (:class:`People`, odom frame) cover from now to ``horizon`` s at constant velocity,
    seen from ``pose`` ``(x, y, yaw)``; a disc's range is its centre's distance less its
    radius plus ``margin`` m, over the bins its angular width touches."""
    out = np.full(params.bins, 1.0)
    if len(people.xy) == 0:
        return out
    times = np.arange(0.0, horizon + 1e-9, time_step)
    xy = (people.xy[None] + times[:, None, None] * people.velocity[None]).reshape(-1, 2)
    radius = np.tile(people.radius + margin, len(times))
    local = to_local(pose, xy)
    dist = np.hypot(local[:, 0], local[:, 1])
    bearing = np.arctan2(local[:, 1], local[:, 0])
    width = np.arcsin(np.clip(radius / np.maximum(dist, 1e-6), 0.0, 1.0))
    width = np.where(dist <= radius, math.pi, width)  # inside the disc: every bin
    rng = np.maximum(dist - radius, 0.0) / params.range_cap
    half = math.radians(params.fov_deg) / 2
    step = 2 * half / params.bins
    low = -half + step * np.arange(params.bins)  # (bins,) each bin's first angle
    touches = ((bearing[:, None] + width[:, None] > low[None])
               & (bearing[:, None] - width[:, None] < low[None] + step))
    cand = np.where(touches, rng[:, None], 1.0).min(axis=0)
    return np.minimum(out, cand)


def run(world, episodes, source, horizon, time_step, margin, shield_on, first_seed,
        max_steps, model):
    actor = NumpyActor.load(model)
    limits = actor.observation
    env = NavigationEnv(world, observation=limits, max_steps=max_steps,
                        people=None if source == "none" else PeopleParams())
    events = Counter()
    for k in range(episodes):
        obs, _ = env.reset(seed=first_seed + k)
        layer = SafetyLayer(SafetyParams(v_max=limits.v_max, w_max=limits.w_max))
        shield = Shield(ShieldParams(v_max=limits.v_max, w_max=limits.w_max))
        while True:
            now = env.steps * env.dt
            if source == "tracker":
                people = people_now(env.hazards, env.result.time)
            elif source == "truth":
                people = true_people(env)
            else:
                people = People.none()
            if source != "none" and horizon >= 0:
                obs = obs.copy()
                obs[:limits.bins] = np.minimum(obs[:limits.bins], predicted_bins(
                    people, env.odom_pose, limits, horizon, time_step, margin))
            v, w = scale_action(actor(obs), limits)
            if shield_on:
                points = env.beams.points()
                v, w = shield.command(v, w, env.odom_pose, points, people, layer.previous)
                v, w = layer.filter(now, v, w, points, now, now)
            obs, _, terminated, truncated, info = env.drive(v, w)
            if terminated or truncated:
                events[info["event"]] += 1
                break
    return events


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world")
    parser.add_argument("--model", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--people", choices=("tracker", "truth", "none"), default="tracker")
    parser.add_argument("--horizon", type=float, default=2.0, help="s (-1: draw nothing)")
    parser.add_argument("--time-step", type=float, default=0.25, help="s")
    parser.add_argument("--margin", type=float, default=0.0, help="m")
    parser.add_argument("--shield", choices=("on", "off"), default="off")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--first-seed", type=int, default=VALIDATION_SEED)
    parser.add_argument("--max-steps", type=int, default=300)
    args = parser.parse_args()
    events = run(args.world, args.episodes, args.people, args.horizon, args.time_step,
                 args.margin, args.shield == "on", args.first_seed, args.max_steps, args.model)
    n = sum(events.values())
    print(f"{Path(args.world).stem} people={args.people} horizon={args.horizon} "
          f"step={args.time_step} margin={args.margin} shield={args.shield} episodes={n} "
          + " ".join(f"{e}={events[e] / n:.2f}" for e in ("goal", "collision", "timeout")))


if __name__ == "__main__":
    main()
