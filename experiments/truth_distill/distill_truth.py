#!/usr/bin/env python3
"""Distil the constant-velocity planner (ground truth) into a policy that sees the tracks.

``../imitation/`` distilled this planner (:class:`HorizonTeacher`, which sees every
person's true position and velocity) into a student that saw only laser bins and a motion
cue: it crossed env2 but walked into env1's walker, having no velocities. Here the student
also sees the laser tracker's ``--people`` nearest people (relative position and velocity,
as the robot's own tracker gives them: never the truth), so in principle it can do what the
planner does. The teacher: the planner while a person is within ``--near`` m of the robot
(gap between bodies, true positions), the pretrained actor (laser bins, goal, previous
action: the student's observation without the people) otherwise, so that far from people,
and in static worlds, the student keeps the pretrained driver's way to the goal (the planner
has no map and stalls behind walls). The student starts as the pretrained actor widened to
the people (zero weights on them).

DAgger (Ross et al. 2011), as ``../imitation/imitation.py``: iteration ``i`` drives
``--episodes`` episodes per training world, the teacher with probability
``beta_decay ** i`` each step and the student otherwise; every visited observation is
labelled with the teacher's action; the student is fitted to all labels so far.

Run: tools/env.sh python experiments/truth_distill/distill_truth.py --out runs/truth_s0 --seed 0
Writes ``OUT/iterations.csv``, ``OUT/snapshots/actor_STEPS.npz`` and ``OUT/actor.npz``;
resumes after the last finished iteration.
"""
import argparse
import json
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "experiments" / "imitation"))

import numpy as np  # noqa: E402
import torch  # noqa: E402

from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.evaluate import pedestrian_gaps  # noqa: E402
from cae_explore.policy.observation import ObservationParams  # noqa: E402
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams  # noqa: E402
from imitation import _fit, _save_iteration, _start_widened_student  # noqa: E402


def teacher_label(env, obs, planner, pretrained, near):
    """``(label (2,), by_planner)``: the planner's action while a person is within ``near``
    m of the robot (edge to edge, true positions), else the pretrained actor's on the
    observation's leading part (``obs[:pretrained.observation.size]``: theirs)."""
    people = env.result.pedestrians
    if len(people) and pedestrian_gaps(env).min() < near:
        return planner(env), True
    return pretrained(obs[:pretrained.observation.size]), False


def collect(envs, student, planner, pretrained, near, beta, episodes, rng):
    """``episodes`` episodes in each env; returns observations, labels, whether the planner
    gave the label, and the outcomes."""
    observations, labels, planned, events = [], [], [], []
    for env in envs:
        for _ in range(episodes):
            obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
            while True:
                label, by_planner = teacher_label(env, obs, planner, pretrained, near)
                observations.append(obs)
                labels.append(label)
                planned.append(by_planner)
                action = label if rng.random() < beta else student.act(obs)
                obs, _, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    events.append(info["event"])
                    break
    return (np.array(observations, np.float32), np.array(labels, np.float32),
            np.array(planned, bool), events)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--worlds", nargs="+",
                        default=[str(REPO / "worlds" / "train_dynamic.yaml"),
                                 str(REPO / "worlds" / "train_avoid.yaml")])
    parser.add_argument("--init", default=str(REPO / "models" / "pretrained_checkpoint.pt"))
    parser.add_argument("--teacher", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--people", type=int, default=4)
    parser.add_argument("--near", type=float, default=3.0, help="m: the planner labels within it")
    parser.add_argument("--horizon", type=float, default=3.0, help="s, the planner's")
    parser.add_argument("--margin", type=float, default=0.3, help="m, the planner's")
    parser.add_argument("--keep-right", type=float, default=0.3,
                        help="m of progress a full right turn is worth to the planner: one side "
                             "for head-on meetings, so that the labels do not average a left "
                             "and a right dodge into none")
    parser.add_argument("--smoothness", type=float, default=0.2,
                        help="m of progress a change of 1 m/s or rad/s costs the planner")
    parser.add_argument("--iterations", type=int, default=8)
    parser.add_argument("--episodes", type=int, default=40, help="per world and iteration")
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--lr", type=float, default=1e-4)
    parser.add_argument("--beta-decay", type=float, default=0.5)
    parser.add_argument("--max-steps", type=int, default=300)
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.json").write_text(json.dumps(
        {**{k: str(v) if isinstance(v, Path) else v for k, v in vars(args).items()},
         "world": args.worlds[0]}, indent=2))  # (eval_snapshots judges on the first world)
    observation = ObservationParams(people=args.people)
    envs = [NavigationEnv(w, observation=observation, max_steps=args.max_steps)
            for w in args.worlds]
    planner = HorizonTeacher(observation, TeacherParams(
        horizon=args.horizon, margin=args.margin, keep_right=args.keep_right,
        smoothness=args.smoothness), envs[0].dt)
    pretrained = NumpyActor.load(args.teacher)
    agent, optimiser, state, resumed, obs_all, act_all = _start_widened_student(
        out, args.init, observation, args.seed, args.lr)
    first, steps, episodes_done, wall_before = 0, 0, 0, 0.0
    if resumed:
        first, steps, episodes_done = state["iteration"], state["steps"], state["episode"]
        wall_before = state["wall_s"]
    wall0 = time.perf_counter()
    for iteration in range(first, args.iterations):
        rng = np.random.default_rng([args.seed, iteration])
        beta = args.beta_decay ** iteration
        new_obs, new_act, planned, events = collect(envs, agent, planner, pretrained,
                                                    args.near, beta, args.episodes, rng)
        steps += len(new_obs)
        episodes_done += len(events)
        obs_all = np.concatenate([obs_all, new_obs])
        act_all = np.concatenate([act_all, new_act])
        loss = _fit(agent.actor, optimiser, obs_all, np.clip(act_all, -0.98, 0.98),
                    args.epochs, args.batch_size, rng)
        agent.actor_target.load_state_dict(agent.actor.state_dict())
        row = {"iteration": iteration + 1, "beta": round(beta, 4), "episodes": len(events),
               "goal": events.count("goal"), "collision": events.count("collision"),
               "timeout": events.count("timeout"), "steps": steps,
               "samples": len(obs_all), "loss": round(loss, 5),
               "wall_s": round(wall_before + time.perf_counter() - wall0, 1)}
        _save_iteration(out, agent, observation, obs_all, act_all, row, episodes_done)
        print(row, "planner labels this iteration:", int(planned.sum()), "of", len(planned),
              flush=True)


if __name__ == "__main__":
    main()
