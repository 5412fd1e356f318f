#!/usr/bin/env python3
"""For each contact of the shipped driver (the pretrained actor through the shield and the
safety layer, the tracker's people), what the shield knew and could do before it.

Per contact, from the last ``--window`` s before it:
* ``represented``: the share of steps at which the walker who made the contact (the
  simulator's, evaluation only) was within ``--near`` m of something the shield keeps clear
  of (a track or an out-of-view hypothesis, predicted to the step);
* ``boxed``: the share of steps at which no command of the shield's set was clear of every
  person for its horizon (it fell back on the least bad);
* ``changed``: the share at which the shield changed the actor's command;
and the contact's class as ``shield_contacts.py`` gives it.

    tools/env.sh python experiments/shield_contacts/contact_causes.py worlds/env2.yaml \
        --episodes 300 --first-seed 2147485648 [--set speed_up_reach=100]
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402

from cae_explore.perception.people import PeopleParams  # noqa: E402
from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.observation import scale_action  # noqa: E402
from cae_explore.safety import SafetyLayer, SafetyParams, ShieldParams, people_now  # noqa: E402
from shield_contacts import (RecordingShield, classify, nearest_walker, settings_from,  # noqa: E402
                             true_people)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world")
    parser.add_argument("--model", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--first-seed", type=int, required=True)
    parser.add_argument("--window", type=float, default=1.5, help="s")
    parser.add_argument("--near", type=float, default=0.6, help="m")
    parser.add_argument("--set", nargs="*", default=[], metavar="FIELD=VALUE",
                        help="ShieldParams fields, as YAML values (speed_up_reach=100)")
    args = parser.parse_args()
    actor = NumpyActor.load(args.model)
    limits = actor.observation
    env = NavigationEnv(args.world, observation=limits, people=PeopleParams())
    steps_back = int(round(args.window / env.dt))
    rows = []
    for k in range(args.episodes):
        obs, _ = env.reset(seed=args.first_seed + k)
        layer = SafetyLayer(SafetyParams(v_max=limits.v_max, w_max=limits.w_max))
        shield = RecordingShield(ShieldParams(
            **{"v_max": limits.v_max, "w_max": limits.w_max, **settings_from(args.set)}))
        history = []  # per step: (hazard xy (H, 2), true people xy (P, 2), clear, changed)
        bearings = []
        while True:
            now = env.steps * env.dt
            v0, w0 = scale_action(actor(obs), limits)
            people = people_now(env.hazards, env.result.time)
            points = env.beams.points()
            v, w = shield.command(v0, w0, env.odom_pose, points, people, layer.previous)
            history.append((people.xy.copy(), true_people(env).xy.copy(), shield.clear,
                            shield.last_reason is not None))
            v, w = layer.filter(now, v, w, points, now, now)
            obs, _, terminated, truncated, info = env.drive(v, w)
            bearings.append(nearest_walker(env))
            if terminated or truncated:
                break
        if info["event"] != "collision":
            continue
        who = bearings[-1][0]
        kind = classify([(b, vel) for n, b, vel in bearings if n == who])
        recent = history[-steps_back:]
        represented = np.mean([len(h) > 0 and np.hypot(*(h - truth[who]).T).min() <= args.near
                               for h, truth, _, _ in recent])
        boxed = np.mean([not clear for _, _, clear, _ in recent])
        changed = np.mean([c for _, _, _, c in recent])
        rows.append((args.first_seed + k, kind, represented, boxed, changed))
        print(f"seed {args.first_seed + k} {kind:7s} represented {represented:.2f} "
              f"boxed {boxed:.2f} changed {changed:.2f}", flush=True)
    n = len(rows)
    print(f"{Path(args.world).stem} episodes={args.episodes} contacts={n}"
          + (" mean represented {:.2f} boxed {:.2f} changed {:.2f}".format(
              *np.mean([r[2:] for r in rows], axis=0)) if n else ""))


if __name__ == "__main__":
    main()
