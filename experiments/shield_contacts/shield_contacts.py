"""Where the shielded contacts of env1 and env2 come from: the tracker's people against the
simulator's true people, and what each contact looked like.

Runs a model through the shield and the safety layer, as ``eval-avoid --shield on`` does,
with the shield fed either the laser tracker's people (``--people tracker``, what ships) or
the simulator's people moved into the odom frame (``--people truth``, evaluation only), or
only those of them the laser sees at each scan (``--people truth-in-view``: what a perfect
tracker without memory would give).
Each contact is put in one class, from the walker who made it:

* ``behind``: the walker was more than 120 deg off the robot's heading (the URG-04LX sees
  240 deg) for the whole last second: the laser could not see them come;
* ``turned``: the walker's velocity changed by more than 0.5 m/s within the last 2 s (a
  turn at the end of its beat, or a start from standing): a constant-velocity prediction
  made before it was wrong;
* ``other``.

    tools/env.sh python experiments/shield_contacts/shield_contacts.py \
        models/pretrained.npz worlds/env2.yaml --episodes 100 --people truth \
        [--first-seed 2147484648] [--set turn_at_walls=false] [--turn-back-reach 1.5]
"""
import argparse
import dataclasses
import math
from collections import Counter

import numpy as np
import yaml

from cae_explore.frames import to_local, to_parent
from cae_explore.perception.people import Detections, PeopleParams
from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.evaluate import UNSEEN_SEED, pedestrian_gaps
from cae_explore.policy.observation import scale_action
from cae_explore.safety import SafetyLayer, SafetyParams, Shield, ShieldParams, people_now
from cae_explore.safety.shield import People


def true_people(env):
    """The simulator's people in the odom frame (exact odometry differs from the world
    frame by the start pose)."""
    peds, gt, odom = env.result.pedestrians, env.result.ground_truth, env.result.odom
    turn = odom.yaw - gt.yaw
    rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    xy = (peds[:, :2] - [gt.x, gt.y]) @ rot.T + [odom.x, odom.y]
    return People(xy, peds[:, 2:4] @ rot.T, peds[:, 4].copy())


def settings_from(items):
    """``{field: value}`` from ``FIELD=VALUE`` strings, the values read as YAML."""
    return {k: yaml.safe_load(v) for k, v in (item.split("=", 1) for item in items)}


def nearest_walker(env):
    """``(index, bearing, velocity)`` of the simulator's walker nearest the robot (edge to
    edge): bearing in rad off the robot's heading, velocity ``(2,)`` m/s."""
    peds, gt = env.result.pedestrians, env.result.ground_truth
    nearest = int(np.argmin(pedestrian_gaps(env)))
    bearing = math.atan2(peds[nearest, 1] - gt.y, peds[nearest, 0] - gt.x) - gt.yaw
    return nearest, math.remainder(bearing, math.tau), peds[nearest, 2:4].copy()


def classify(history):
    """The class of a contact from ``history``: per step ``(bearing, velocity)`` of the
    walker who made it, bearing in rad off the robot's heading, the last step last."""
    last_second = history[-10:]
    if all(abs(b) > math.radians(120) for b, _ in last_second):
        return "behind"
    velocities = np.array([v for _, v in history[-20:]])
    if np.hypot(*(velocities - velocities[-1]).T).max() > 0.5:
        return "turned"
    return "other"


class TurnBackShield(Shield):
    """The shield, also predicting every moving person within ``reach`` m of the robot
    turning back now (walkers reverse at the ends of their beats, in open space too)."""

    def __init__(self, params, reach):
        super().__init__(params)
        self.reach = reach

    def _turned_back(self, xy, vel, radius, points):
        turned, who = super()._turned_back(xy, vel, radius, points)
        speed = np.hypot(vel[:, 0], vel[:, 1])
        near = np.flatnonzero((speed > 0.1) & (np.hypot(xy[:, 0], xy[:, 1]) < self.reach))
        back = xy[None, near] - self.times[:, None, None] * vel[None, near]
        return np.concatenate([turned, back], axis=1), np.concatenate([who, near])


class RecordingShield(Shield):
    """The shield, recording in ``clear`` whether, at the last :meth:`command`, the
    controller's command was clear of people or some command of the set was clear of every
    person and of the walls."""

    def command(self, v, w, pose, points, people, current=None):
        self.clear = True  # (stays so when the controller's command passes)
        return super().command(v, w, pose, points, people, current)

    def _replacement(self, commands, person_hit, person_gap, static_hit):
        self.clear = bool(np.isinf(np.minimum(person_hit, static_hit)).any())
        return super()._replacement(commands, person_hit, person_gap, static_hit)


class CertainFallbackShield(RecordingShield):
    """The shield; when no command is clear of every hazard, the one the shield would send
    judging only ``certain`` (the tracks, set before each :meth:`command`) at constant
    velocity, if some command is clear of those: the out-of-view hypotheses and the
    turned-back and sped-up paths are what might happen, and dodging them had taken the
    robot into people who were there."""

    def __init__(self, params):
        super().__init__(params)
        self.plain = RecordingShield(dataclasses.replace(params, turn_at_walls=False,
                                                         walking_speed=0.0))
        self.certain = People.none()

    def command(self, v, w, pose, points, people, current=None):
        start = self.previous if current is None else current
        out = super().command(v, w, pose, points, people, current)
        if self.clear:
            return out
        alternative = self.plain.command(v, w, pose, points, self.certain, start)
        if self.plain.clear:
            self.previous = alternative
            return alternative
        return out


class ViableShield(Shield):
    """The shield, also asking of the command it sends that, driven for ``delay`` s, it
    leaves the robot some command clear of every person (predicted on by ``delay``) for
    the horizon: a way out a moment on. Contacts had come after more than a second in
    which no command was clear (``contact_causes.py``)."""

    def __init__(self, params, delay):
        super().__init__(params)
        self.delay = delay
        self.steps_ahead = int(round(delay / params.time_step))

    def command(self, v, w, pose, points, people, current=None):
        start = self.previous if current is None else (float(current[0]), float(current[1]))
        self._scene = (pose, np.asarray(points, np.float64).reshape(-1, 2), people, start)
        out = super().command(v, w, pose, points, people, current)
        if self.last_reason is not None or len(people.xy) == 0 or self._viable(np.array(out)):
            return out
        # clear of people, but with no way out later: choose among the rest
        self.last_reason, self.previous = "people", start
        commands = self.commands(*out)
        path = self.rollout(commands, start)
        person_hit, person_gap = self._people_contact(path, pose, people, points)
        static_hit = self._static_contact(path[:, :self.static_steps], points)
        best = self._replacement(commands, person_hit, person_gap, static_hit)
        self.previous = (float(commands[best, 0]), float(commands[best, 1]))
        return self.previous

    def _replacement(self, commands, person_hit, person_gap, static_hit):
        """The nearest safe command that leaves a way out, else the shield's own choice."""
        hit = person_hit.copy()
        while True:
            best = super()._replacement(commands, hit, person_gap, static_hit)
            if not np.isinf(min(hit[best], static_hit[best])):  # no safe one left
                return super()._replacement(commands, person_hit, person_gap, static_hit)
            if self._viable(commands[best]):
                return best
            hit[best] = 0.0  # safe now, but not later

    def _viable(self, command):
        """Whether some command is clear of people and walls after ``command`` for
        ``delay`` s (the people on at constant velocity, the walls where they are)."""
        pose, points, people, start = self._scene
        p = self.params
        t = self.times[:self.steps_ahead + 1]
        x, y = self.rollout(command[None], start)[0, self.steps_ahead]
        turn = start[1] + np.clip(command[1] - start[1], -p.alpha_max * t, p.alpha_max * t)
        yaw = float(np.sum(0.5 * (turn[1:] + turn[:-1]) * np.diff(t)))
        speed = start[0] + np.clip(command[0] - start[0], -p.a_max * t[-1], p.a_max * t[-1])
        later_pose = (*to_parent(pose, (x, y)), pose[2] + yaw)
        later = People(people.xy + self.delay * people.velocity, people.velocity,
                       people.radius)
        seen = to_local(later_pose, to_parent(pose, points))
        escapes = self.commands(float(speed), float(turn[-1]))
        path = self.rollout(escapes, (float(speed), float(turn[-1])))
        hit, _ = self._people_contact(path, later_pose, later, seen)
        static = self._static_contact(path[:, :self.static_steps], seen)
        return bool(np.isinf(np.minimum(hit, static)).any())


def run(model, world, episodes, source, settings, first_seed=UNSEEN_SEED, max_steps=300,
        tracker_settings=None, turn_back_reach=0.0, fallback="all", way_out=0.0):
    actor = NumpyActor.load(model)
    limits = actor.observation
    env = NavigationEnv(world, observation=actor.observation,
                        people=PeopleParams(**(tracker_settings or {})), max_steps=max_steps)
    events, classes = Counter(), Counter()
    for k in range(episodes):
        obs, _ = env.reset(seed=first_seed + k)
        layer = SafetyLayer(SafetyParams(v_max=limits.v_max, w_max=limits.w_max))
        params = ShieldParams(**{"v_max": limits.v_max, "w_max": limits.w_max, **settings})
        shield = (TurnBackShield(params, turn_back_reach) if turn_back_reach > 0.0
                  else CertainFallbackShield(params) if fallback == "certain"
                  else ViableShield(params, way_out) if way_out > 0.0
                  else Shield(params))
        history = []
        while True:
            now = env.steps * env.dt
            v, w = scale_action(actor(obs), limits)
            points = env.beams.points()
            if source == "tracker":
                people = people_now(env.hazards, env.result.time)
                shield.certain = people_now(env.people, env.result.time)
            else:
                people = true_people(env)
                if source == "truth-in-view":  # only those the laser sees now
                    seen = Detections(people.xy, people.radius, people.radius > 0,
                                      people.radius < 0, env.beams, env.odom_pose)
                    keep = seen.visible(people.xy, 0.3)
                    people = People(people.xy[keep], people.velocity[keep], people.radius[keep])
                shield.certain = people
            v, w = shield.command(v, w, env.odom_pose, points, people, layer.previous)
            v, w = layer.filter(now, v, w, points, now, now)
            obs, _, terminated, truncated, info = env.drive(v, w)
            history.append(nearest_walker(env))
            if terminated or truncated:
                break
        events[info["event"]] += 1
        if info["event"] == "collision":
            who = history[-1][0]
            classes[classify([(b, v) for n, b, v in history if n == who])] += 1
    return events, classes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model")
    parser.add_argument("world")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--first-seed", type=int, default=UNSEEN_SEED,
                        help="episode k runs seed FIRST_SEED + k (default: eval-avoid's test "
                             "seeds; choose parameters on others)")
    parser.add_argument("--max-steps", type=int, default=300, help="0.1 s steps per episode")
    parser.add_argument("--people", choices=("tracker", "truth", "truth-in-view"),
                        default="tracker")
    parser.add_argument("--set", nargs="*", default=[], metavar="FIELD=VALUE",
                        help="ShieldParams fields, as YAML values (turn_at_walls=false)")
    parser.add_argument("--tracker-set", nargs="*", default=[], metavar="FIELD=VALUE",
                        help="PeopleParams fields, as YAML values (confirm_hits=2)")
    parser.add_argument("--turn-back-reach", type=float, default=0.0, metavar="M",
                        help="also predict every moving person this near turning back now")
    parser.add_argument("--way-out", type=float, default=0.0, metavar="S",
                        help="also require of the command sent a way out this many s on")
    parser.add_argument("--fallback", choices=("all", "certain"), default="all",
                        help="with no command clear of every hazard: the shipped fallback, "
                             "or the command the shield would send for the tracks alone")
    args = parser.parse_args()
    events, classes = run(args.model, args.world, args.episodes, args.people, settings_from(args.set),
                          args.first_seed, args.max_steps, settings_from(args.tracker_set),
                          args.turn_back_reach, args.fallback, args.way_out)
    n = sum(events.values())
    settings = ' '.join(args.set + args.tracker_set + (
        [f"turn_back_reach={args.turn_back_reach}"] if args.turn_back_reach else [])
        + ([f"fallback={args.fallback}"] if args.fallback != "all" else [])
        + ([f"way_out={args.way_out}"] if args.way_out else []))
    print(f"{args.model} {args.world} people={args.people} {settings} episodes={n} "
          + " ".join(f"{e}={events[e] / n:.2f}" for e in ("goal", "collision", "timeout"))
          + " contacts: " + " ".join(f"{c}={classes[c]}" for c in ("behind", "turned", "other")))


if __name__ == "__main__":
    main()
