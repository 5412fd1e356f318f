"""Teacher-student transfer (DAgger): the policy learns the privileged teacher's actions.

Every TD3 transfer tried here drifted from goals to time-outs on its training worlds and
swung from one snapshot to the next (models/runs/*). This is the supervised route to the
same end, our choice (the paper transfers with TD3 only): the student is a pretrained
actor and sees only what the robot sees (laser bins, goal, previous action, motion cue);
the teacher (:class:`~cae_explore.policy.privileged.HorizonTeacher`) sees the simulator's
ground truth. Iteration ``i`` drives ``episodes`` episodes, each step with the teacher's
action with probability ``beta_decay ** i`` and the student's otherwise, and labels every
visited observation with the teacher's action; then the student is fitted to all labels
so far (mean squared error in tanh units, targets clipped to +-``target_clip`` so that
tanh need not saturate). So the student learns, in the states its own mistakes lead to,
what the teacher would do there (Ross et al., 2011).

Writes into ``out``: ``config.json``, ``iterations.csv`` (a row per iteration: beta, the
episodes' outcomes, samples, fit loss), ``data.npz`` (every label so far),
``checkpoint.pt`` (in the TD3 trainer's format: a ``train transfer --init`` can go on from
it with the transfer reward), ``actor.npz`` and ``snapshots/actor_STEPS.npz`` (after each
iteration; STEPS counts the environment steps driven so far, as the TD3 snapshots do).
Started again with the same ``out``, it resumes after the last finished iteration (with a
fresh Adam state: the optimiser is not saved). One thread.
"""
import csv
import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

from cae_explore.errors import ParameterError
from cae_explore.params import check_bool, check_int, check_number
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.observation import ObservationParams
from cae_explore.policy.config import TD3Config
from cae_explore.policy.td3 import TD3
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams
from cae_explore.policy.train import (check_observation, keep_log_rows, load_checkpoint,
                                      save_checkpoint, widen_agent)

ITERATION_FIELDS = ["iteration", "beta", "episodes", "goal", "collision", "timeout",
                    "steps", "samples", "loss", "wall_s"]


@dataclass(frozen=True)
class ImitationConfig:
    """Attributes: world (training worlds' YAML), out (directory), init (TD3 checkpoint
    whose actor is the student), seed, iterations, episodes (per iteration), epochs
    (passes over all labels after each iteration), batch_size, lr (Adam, the actor's),
    beta_decay (the teacher drives with probability beta_decay^i in iteration i),
    target_clip (labels clipped to +- this, tanh units), max_steps (0.1 s steps per
    episode), motion_cue / motion_lag (the student's observation, as in TrainConfig),
    teacher (:class:`TeacherParams`). Every default is our choice."""

    world: str
    out: str
    init: str
    seed: int = 0
    iterations: int = 8
    episodes: int = 50
    epochs: int = 10
    batch_size: int = 256
    lr: float = 1e-4
    beta_decay: float = 0.5
    target_clip: float = 0.98
    max_steps: int = 300
    motion_cue: bool = False
    motion_lag: float = 0.1
    teacher: TeacherParams = field(default_factory=TeacherParams)

    def __post_init__(self):
        if not self.init:
            raise ParameterError("imitation.init: a TD3 checkpoint to start from is needed")
        check_int("imitation.seed", self.seed, 0, 2 ** 31)
        check_int("imitation.iterations", self.iterations, 1, 1000)
        check_int("imitation.episodes", self.episodes, 1, 10 ** 6)
        check_int("imitation.epochs", self.epochs, 1, 1000)
        check_int("imitation.batch_size", self.batch_size, 1, 10 ** 6)
        check_number("imitation.lr", self.lr, 0, 1, low_open=True)
        check_number("imitation.beta_decay", self.beta_decay, 0, 1)
        check_number("imitation.target_clip", self.target_clip, 0, 1, low_open=True)
        check_int("imitation.max_steps", self.max_steps, 1, 10 ** 6)
        check_bool("imitation.motion_cue", self.motion_cue)
        check_number("imitation.motion_lag", self.motion_lag, 0, 1, "s", low_open=True)


def imitate(config, progress=True):
    """Run (or resume) DAgger; returns the path of the student's numpy actor."""
    torch.set_num_threads(1)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    observation = ObservationParams(motion_cue=config.motion_cue, motion_lag=config.motion_lag)
    env = NavigationEnv(config.world, observation=observation, max_steps=config.max_steps)
    teacher = HorizonTeacher(observation, config.teacher, env.dt)
    checkpoint = out / "checkpoint.pt"
    source = checkpoint if checkpoint.exists() else Path(config.init)
    state = torch.load(source, weights_only=False)
    check_observation(source, state, observation, new_lag_ok=source != checkpoint)
    # The checkpoint's own network sizes (and TD3 settings, for a later transfer).
    agent = TD3(observation.size, TD3Config(**state["agent"]["config"]), seed=config.seed)
    agent.load_state_dict(state["agent"], networks_only=True)
    optimiser = torch.optim.Adam(agent.actor.parameters(), lr=config.lr)
    first, steps, episodes_done, wall_before = 0, 0, 0, 0.0
    labels_obs = np.zeros((0, observation.size), np.float32)
    labels_act = np.zeros((0, 2), np.float32)
    if source == checkpoint:
        first, steps, wall_before = state["iteration"], state["steps"], state["wall_s"]
        episodes_done = state["episode"]
        with np.load(out / "data.npz") as data:
            labels_obs, labels_act = data["obs"], data["action"]
        print(f"resuming {out} after iteration {first} ({len(labels_obs)} labels)")
    (out / "config.json").write_text(json.dumps(asdict(config), indent=2, default=str))
    keep_log_rows(out / "iterations.csv", ITERATION_FIELDS, "iteration", first)
    wall0 = time.perf_counter()
    for iteration in range(first, config.iterations):
        rng = np.random.default_rng([config.seed, iteration])
        beta = config.beta_decay ** iteration
        new_obs, new_act, events = _collect(env, agent, teacher, beta, config.episodes, rng)
        steps += len(new_obs)
        episodes_done += len(events)
        labels_obs = np.concatenate([labels_obs, new_obs])
        labels_act = np.concatenate([labels_act, new_act])
        loss = _fit(agent.actor, optimiser, labels_obs,
                    np.clip(labels_act, -config.target_clip, config.target_clip),
                    config.epochs, config.batch_size, rng)
        agent.actor_target.load_state_dict(agent.actor.state_dict())
        wall_s = wall_before + time.perf_counter() - wall0
        row = {"iteration": iteration + 1, "beta": round(beta, 4), "episodes": len(events),
               "goal": events.count("goal"), "collision": events.count("collision"),
               "timeout": events.count("timeout"), "steps": steps,
               "samples": len(labels_obs), "loss": round(loss, 5), "wall_s": round(wall_s, 1)}
        _save_iteration(out, agent, observation, labels_obs, labels_act, row, episodes_done)
        if progress:
            print(json.dumps(row), flush=True)
    return out / "actor.npz"


def _start_widened_student(out, init, observation, seed, lr):
    """The student of a distillation into ``observation`` (which may add people): the TD3
    checkpoint ``init``'s agent widened to it, or, if ``out`` holds a checkpoint, the run
    there resumed. Returns ``(agent, optimiser, state, resumed, labels_obs, labels_act)``,
    ``state`` the checkpoint's (its iteration, steps, episode and wall_s counters when
    resumed), the labels so far ``(S, obs)`` and ``(S, 2)`` (empty when not resumed)."""
    checkpoint = out / "checkpoint.pt"
    resumed = checkpoint.exists()
    state = load_checkpoint(checkpoint if resumed else init)
    if resumed:
        check_observation(checkpoint, state, observation)
    else:
        check_observation(init, state, observation, new_people_ok=True)
        state = {**state, "agent": widen_agent(state["agent"], observation)}
    agent = TD3(observation.size, TD3Config(**state["agent"]["config"]), seed=seed)
    agent.load_state_dict(state["agent"], networks_only=True)
    optimiser = torch.optim.Adam(agent.actor.parameters(), lr=lr)
    labels_obs = np.zeros((0, observation.size), np.float32)
    labels_act = np.zeros((0, 2), np.float32)
    if resumed:
        with np.load(out / "data.npz") as data:
            labels_obs, labels_act = data["obs"], data["action"]
    return agent, optimiser, state, resumed, labels_obs, labels_act


def _collect(env, agent, teacher, beta, episodes, rng):
    """Drive ``episodes`` episodes with the beta-mixture; returns the visited observations
    ``(S, obs)``, the teacher's actions there ``(S, 2)`` and each episode's outcome."""
    observations, actions, events = [], [], []
    for _ in range(episodes):
        obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
        while True:
            label = teacher(env)
            observations.append(obs)
            actions.append(label)
            action = label if rng.random() < beta else agent.act(obs)
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                events.append(info["event"])
                break
    return np.array(observations, np.float32), np.array(actions, np.float32), events


def _fit(actor, optimiser, obs, target, epochs, batch_size, rng):
    """Mean squared error of the actor's actions against the labels; returns the last
    epoch's mean batch loss."""
    obs_t, target_t = torch.as_tensor(obs), torch.as_tensor(target)
    for _ in range(epochs):
        order = torch.as_tensor(rng.permutation(len(obs)))
        losses = []
        for start in range(0, len(obs), batch_size):
            batch = order[start:start + batch_size]
            loss = F.mse_loss(actor(obs_t[batch]), target_t[batch])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            losses.append(float(loss.detach()))
    return float(np.mean(losses))


def _save_iteration(out, agent, observation, labels_obs, labels_act, row, episodes_done):
    """Labels, checkpoint, actors and the log row, each file replaced whole."""
    tmp = out / "data.tmp.npz"
    np.savez(tmp, obs=labels_obs, action=labels_act)
    tmp.replace(out / "data.npz")
    save_checkpoint(out / "checkpoint.pt", agent, row["steps"], episodes_done, row["wall_s"],
                    observation, iteration=row["iteration"])
    actor = agent.actor.to_numpy_actor(observation, {"steps": row["steps"],
                                                     "imitation_iteration": row["iteration"]})
    actor.save(out / "actor.npz")
    (out / "snapshots").mkdir(exist_ok=True)
    actor.save(out / "snapshots" / f"actor_{row['steps']:07d}.npz")
    new = not (out / "iterations.csv").exists()
    with open(out / "iterations.csv", "a", newline="") as f:
        writer = csv.DictWriter(f, ITERATION_FIELDS)
        if new:
            writer.writeheader()
        writer.writerow(row)

