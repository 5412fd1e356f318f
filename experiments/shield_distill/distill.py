#!/usr/bin/env python3
"""Distil the shielded driver into a policy that sees the tracked people (DAgger).

The teacher is what the robot already drives with: the pretrained actor (laser bins,
goal, previous action) whose command passes the time-to-collision shield (on the laser
tracker's people and its hypotheses of people out of view) and the safety layer, as
``eval-avoid --shield on`` drives (env1 1.00, env2 0.94 on the test seeds). Unlike
``../imitation/`` (a teacher that sees the simulator's truth), this teacher sees only what
the robot sees, so a student given the tracker's people can in principle do what it does
without the shield. The student starts as the pretrained actor widened to the people
(zero weights on them: it first acts as the teacher's actor does).

Iteration ``i`` drives ``--episodes`` episodes; each step the teacher's command is worked
out (its shield and safety layer kept on the commands actually sent), and the teacher
drives with probability ``beta_decay ** i``, the student (through the safety layer
alone) otherwise. Every visited observation is labelled with the teacher's command
(the actor's units; a back-off as standing, since the actor's speeds start at 0); then
the student is fitted to all labels so far (``../imitation/imitation.py``'s fit).

Run: tools/env.sh python experiments/shield_distill/distill.py --out runs/distill_s0 --seed 0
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

from cae_explore.perception.people import PeopleParams  # noqa: E402
from cae_explore.policy.actor import NumpyActor  # noqa: E402
from cae_explore.policy.env import NavigationEnv  # noqa: E402
from cae_explore.policy.observation import ObservationParams  # noqa: E402
from cae_explore.policy.shielded import ShieldedDrive  # noqa: E402
from imitation import _fit, _save_iteration, _start_widened_student  # noqa: E402


def collect(env, student, teacher_actor, beta, episodes, rng):
    """Drive ``episodes`` episodes, the teacher with probability ``beta`` each step;
    returns the visited observations, the teacher's commands there (the actor's units),
    whether the layers changed the teacher's actor's own, and each episode's outcome."""
    observations, labels, changed, events = [], [], [], []
    base = teacher_actor.observation.size  # the student's observation starts with theirs
    for _ in range(episodes):
        obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
        teacher = ShieldedDrive(env)
        alone = ShieldedDrive(env, shield=False)  # the student: the safety layer alone
        while True:
            own = teacher_actor(obs[:base])
            v, w = teacher.command(own)
            observations.append(obs)
            labels.append(teacher.sent(v, w))
            changed.append(np.abs(labels[-1] - own).max() > 0.05)  # the layers stepped in
            if rng.random() >= beta:  # the student drives
                v, w = alone.command(student.act(obs))
                teacher.layer.previous = (v, w)  # (the teacher's layers follow what is sent)
            obs, _, terminated, truncated, info = env.drive(v, w)
            if terminated or truncated:
                events.append(info["event"])
                break
    return (np.array(observations, np.float32), np.array(labels, np.float32),
            np.array(changed, bool), events)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--world", default=str(REPO / "worlds" / "train_dynamic.yaml"))
    parser.add_argument("--init", default=str(REPO / "models" / "pretrained_checkpoint.pt"))
    parser.add_argument("--teacher", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--people", type=int, default=4)
    parser.add_argument("--iterations", type=int, default=6)
    parser.add_argument("--episodes", type=int, default=60)
    parser.add_argument("--epochs", type=int, default=10)
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--lr", type=float, default=1e-4)
    parser.add_argument("--beta-decay", type=float, default=0.5)
    parser.add_argument("--max-steps", type=int, default=300)
    parser.add_argument("--changed-weight", type=int, default=1,
                        help="labels where the shield or the safety layer changed the actor's "
                             "command count this many times in the fit (rare, and they are "
                             "what the student must learn)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(args.seed)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    (out / "config.json").write_text(json.dumps({k: str(v) if isinstance(v, Path) else v
                                                 for k, v in vars(args).items()}, indent=2))
    observation = ObservationParams(people=args.people)
    env = NavigationEnv(args.world, observation=observation, max_steps=args.max_steps,
                        people=PeopleParams())
    teacher_actor = NumpyActor.load(args.teacher)
    agent, optimiser, state, resumed, obs_all, act_all = _start_widened_student(
        out, args.init, observation, args.seed, args.lr)
    first, steps, episodes_done, wall_before = 0, 0, 0, 0.0
    changed_all = np.zeros(0, bool)
    if resumed:
        first, steps, episodes_done = state["iteration"], state["steps"], state["episode"]
        wall_before = state["wall_s"]
        changed_all = np.load(out / "changed.npy")
    wall0 = time.perf_counter()
    for iteration in range(first, args.iterations):
        rng = np.random.default_rng([args.seed, iteration])
        beta = args.beta_decay ** iteration
        new_obs, new_act, new_changed, events = collect(env, agent, teacher_actor, beta,
                                                        args.episodes, rng)
        steps += len(new_obs)
        episodes_done += len(events)
        obs_all = np.concatenate([obs_all, new_obs])
        act_all = np.concatenate([act_all, new_act])
        changed_all = np.concatenate([changed_all, new_changed])
        np.save(out / "changed.npy", changed_all)
        extra = np.repeat(np.flatnonzero(changed_all), args.changed_weight - 1)
        fit_idx = np.concatenate([np.arange(len(obs_all)), extra])
        loss = _fit(agent.actor, optimiser, obs_all[fit_idx],
                    np.clip(act_all[fit_idx], -0.98, 0.98), args.epochs, args.batch_size, rng)
        agent.actor_target.load_state_dict(agent.actor.state_dict())
        row = {"iteration": iteration + 1, "beta": round(beta, 4), "episodes": len(events),
               "goal": events.count("goal"), "collision": events.count("collision"),
               "timeout": events.count("timeout"), "steps": steps,
               "samples": len(obs_all), "loss": round(loss, 5),
               "wall_s": round(wall_before + time.perf_counter() - wall0, 1)}
        _save_iteration(out, agent, observation, obs_all, act_all, row, episodes_done)
        print(row, "changed by the layers:", int(changed_all.sum()), flush=True)


if __name__ == "__main__":
    main()
