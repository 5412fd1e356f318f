"""The training loop: TD3 on :class:`NavigationEnv`, with logs, checkpoints and resume.

Writes into ``out``: ``episodes.csv`` (one row per episode), ``checkpoint.pt`` (networks,
optimisers, counters, every ``checkpoint_every`` steps and at the end) and ``actor.npz``
(the numpy actor); with ``snapshot_every`` also ``snapshots/actor_STEPS.npz``, the numpy
actor every that many steps, so that a run can be judged over its course (transfers here
lose training success as they go on; recipes/c_katt10.yaml). Started again with
the same ``out``, it resumes from the checkpoint (the replay buffer is not saved: it
refills; said in the log). One thread per process.
The goal-distance curriculum grows the goal range from ``curriculum_start`` to
``curriculum_end`` metres over ``curriculum_steps`` steps (our choice, after
DRL-robot-navigation's growing goal range).
"""
import csv
import json
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from ..errors import ParameterError
from ..perception.people import PeopleParams
from .actor import PolicyModelError
from .env import NavigationEnv
from .observation import ObservationParams, widen_first_layer
from .privileged import HorizonTeacher, TeacherParams
from .rewards import RewardParams
from .shielded import ShieldedDrive
from .td3 import TD3, ReplayBuffer

CSV_FIELDS = ["episode", "steps", "return", "length", "event", "wall_s"]


def train(config, progress=True):
    """Run (or resume) a training job; returns the path of the numpy actor."""
    torch.set_num_threads(1)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    observation = ObservationParams(motion_cue=config.motion_cue, motion_lag=config.motion_lag,
                                    people=config.people)
    env = NavigationEnv(config.world, reward=config.reward, observation=observation,
                        rewards=RewardParams(time_penalty=config.time_penalty,
                                             c_danger=config.c_danger,
                                             c_warning=config.c_warning,
                                             k_att=config.k_att,
                                             ttc_zone_speed=config.ttc_zone_speed,
                                             timeout_penalty=config.timeout_penalty,
                                             gamma=config.td3.gamma),
                          people=PeopleParams() if config.shield else None)
    agent = TD3(env.observation_space.shape[0], config.td3, seed=config.seed)
    buffer = ReplayBuffer(agent.obs_size, config.td3.buffer_size, config.seed)
    rng = np.random.default_rng(config.seed)
    steps, episode, wall_before = 0, 0, 0.0
    checkpoint = out / "checkpoint.pt"
    if checkpoint.exists():
        state = load_checkpoint(checkpoint)
        check_observation(checkpoint, state, observation)
        agent.load_state_dict(state["agent"])
        steps, episode, wall_before = state["steps"], state["episode"], state["wall_s"]
        rng = np.random.default_rng([config.seed, steps])
        print(f"resuming {out} at step {steps} (episode {episode}); the replay buffer refills")
        keep_log_rows(out / "episodes.csv", CSV_FIELDS, "steps", steps)
    elif config.init:
        state = load_checkpoint(config.init)
        check_observation(config.init, state, observation, new_lag_ok=True, new_people_ok=True)
        state = {**state, "agent": widen_agent(state["agent"], observation)}
        sizes = tuple(state["agent"]["actor"]["l2.weight"].shape[::-1])
        if sizes != (config.td3.hidden1, config.td3.hidden2):
            raise ParameterError(f"{config.init}: its networks have hidden layers of {sizes[0]} "
                                 f"and {sizes[1]} units, this run asks for "
                                 f"{config.td3.hidden1} and {config.td3.hidden2} "
                                 "(--hidden1, --hidden2)")
        agent.load_state_dict(state["agent"], networks_only=True)
        print(f"starting from {config.init} (networks only)")
    (out / "config.json").write_text(json.dumps(asdict(config), indent=2, default=str))
    log_new = not (out / "episodes.csv").exists()
    log_file = open(out / "episodes.csv", "a", newline="")
    log = csv.DictWriter(log_file, CSV_FIELDS)
    if log_new:
        log.writeheader()
    demos = (demonstrations(env, config, agent.obs_size) if config.demo_episodes
             and steps < config.demo_steps else None)
    bar = _progress(config.steps, steps) if progress else None
    wall0 = time.perf_counter()
    guard = ShieldedDrive(env) if config.shield else None
    obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
    ep_return, ep_len, recent = 0.0, 0, []
    warm = steps < config.td3.learning_starts and config.init is None
    while steps < config.steps:
        frac = min(1.0, steps / config.curriculum_steps)
        env.set_goal_range(0.0, config.curriculum_start
                           + frac * (config.curriculum_end - config.curriculum_start))
        if warm and steps < config.td3.learning_starts:
            action = rng.uniform(-1.0, 1.0, 2).astype(np.float32)
        else:
            action = agent.act(obs) + rng.normal(0.0, config.td3.exploration_noise, 2)
            action = np.clip(action, -1.0, 1.0).astype(np.float32)
        if guard is None:
            next_obs, reward, terminated, truncated, info = env.step(action)
        else:
            action, (next_obs, reward, terminated, truncated, info) = guard.step(action)
        index = buffer.add(obs, action, reward, next_obs, terminated)
        recent.append(index)
        recent = recent[-(env.reward_params.attribution_steps + 1):]
        if terminated:
            _attribute(buffer, recent, reward, env.reward_params, config)
        obs = next_obs
        ep_return += reward
        ep_len += 1
        steps += 1
        if buffer.count >= config.td3.batch_size and steps >= config.td3.learning_starts:
            agent.update(_batch(buffer, demos, steps, config),
                         train_actor=config.init is None or steps > config.critic_warmup)
        if terminated or truncated:
            episode += 1
            log.writerow({"episode": episode, "steps": steps, "return": round(ep_return, 3),
                          "length": ep_len, "event": info["event"],
                          "wall_s": round(wall_before + time.perf_counter() - wall0, 1)})
            obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
            ep_return, ep_len, recent = 0.0, 0, []
            if guard is not None:
                guard.reset()
        if bar is not None:
            bar.update(1)
        wall_s = wall_before + time.perf_counter() - wall0
        over_budget = config.max_minutes > 0 and wall_s >= 60.0 * config.max_minutes
        save_now = steps % config.checkpoint_every == 0 or steps == config.steps or over_budget
        snapshot_now = config.snapshot_every and steps % config.snapshot_every == 0
        if save_now or snapshot_now:
            actor = agent.actor.to_numpy_actor(env.obs_params, {"steps": steps})
        if save_now:
            log_file.flush()
            save_checkpoint(checkpoint, agent, steps, episode, wall_s, observation)
            actor.save(out / "actor.npz")
        if snapshot_now:
            (out / "snapshots").mkdir(exist_ok=True)
            actor.save(out / "snapshots" / f"actor_{steps:07d}.npz")
        if over_budget:
            print(f"stopped at the wall-time budget of {config.max_minutes:g} min: "
                  f"{steps} steps")
            break
    log_file.close()
    if bar is not None:
        bar.close()
    return out / "actor.npz"


def demonstrations(env, config, obs_size):
    """A :class:`ReplayBuffer` of ``config.demo_episodes`` episodes driven by the
    constant-velocity planner in ``env`` (its seeds from ``config.seed``, apart from the
    training's), rewards as the trainer stores them (delayed attribution included)."""
    planner = HorizonTeacher(env.obs_params, TeacherParams(), env.dt)
    demos = ReplayBuffer(obs_size, config.demo_episodes * env.max_steps, config.seed + 1)
    rng = np.random.default_rng([config.seed, 1])
    events = []
    for _ in range(config.demo_episodes):
        obs, _ = env.reset(seed=int(rng.integers(0, 2 ** 31 - 1)))
        recent = []
        while True:
            action = planner(env)
            next_obs, reward, terminated, truncated, info = env.step(action)
            recent.append(demos.add(obs, action, reward, next_obs, terminated))
            recent = recent[-(env.reward_params.attribution_steps + 1):]
            if terminated:
                _attribute(demos, recent, reward, env.reward_params, config)
            obs = next_obs
            if terminated or truncated:
                events.append(info["event"])
                break
    print(f"demonstrations: {config.demo_episodes} episodes of the constant-velocity planner, "
          f"{demos.count} steps, " + ", ".join(f"{e} {events.count(e)}" for e in
                                             ("goal", "collision", "timeout")))
    return demos


def _attribute(buffer, recent, reward, params, config):
    """Delayed attributed reward: the steps that led to a terminal one share it."""
    if config.reward != "static" and params.attribution_steps:
        earlier = np.array(recent[:-1][::-1], np.int64)
        decay = params.attribution_decay ** np.arange(1, len(earlier) + 1)
        buffer.credit(earlier, (reward * decay).astype(np.float32))


def _batch(buffer, demos, steps, config):
    """A training batch: from ``demos`` a share falling linearly from demo_fraction at
    step 0 to nothing at demo_steps, the rest from ``buffer``."""
    size = config.td3.batch_size
    share = 0.0 if demos is None or config.demo_steps == 0 else \
        config.demo_fraction * max(0.0, 1.0 - steps / config.demo_steps)
    n_demo = int(round(share * size))
    if n_demo == 0:
        return buffer.sample(size)
    main, demo = buffer.sample(size - n_demo), demos.sample(n_demo)
    return tuple(torch.cat([a, b]) for a, b in zip(main, demo))


def keep_log_rows(path, fields, column, last):
    """Drop the CSV log's rows whose ``column`` exceeds ``last``: written after the
    checkpoint, they will be played again on resume."""
    if not path.exists():
        return
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if int(r[column]) <= last]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fields)
        writer.writeheader()
        writer.writerows(rows)


def check_observation(path, state, observation, new_lag_ok=False, new_people_ok=False):
    """A checkpoint trained on another observation cannot go on (its input layer differs).
    Checkpoints from before motion cues carry no observation: theirs is the default.
    ``new_lag_ok`` (a transfer's initial model): the motion lag may differ, since it
    changes what the cue means, not its size; ``new_people_ok`` (the same): a model that
    saw no people may start one that does (:func:`widen_agent`); a resumed run must keep
    everything."""
    saved = {**asdict(ObservationParams()), **state.get("observation", {})}
    wanted = asdict(observation)
    if new_people_ok and not saved["people"] and wanted["people"]:
        for name in ("people", "people_range", "people_speed"):
            saved[name] = wanted[name]
    if new_lag_ok and saved.get("motion_lag") != wanted["motion_lag"] and wanted["motion_cue"]:
        print(f"{path}: trained with a motion lag of {saved.get('motion_lag')} s, "
              f"this run uses {wanted['motion_lag']} s")
        saved["motion_lag"] = wanted["motion_lag"]
    if saved != wanted:
        raise ParameterError(f"{path}: trained with observation {saved}, this run uses "
                             f"{wanted} (see --motion-cue, --motion-lag)")


def widen_agent(agent_state, observation):
    """A TD3 state dict whose networks took the observation without its people, widened to
    take ``observation`` (:func:`~.observation.widen_first_layer`: zero weights on the
    people, so the widened actor acts and the critics value as before); one that already
    fits is returned as it is."""
    out = dict(agent_state)
    for net, first in (("actor", "l1.weight"), ("actor_target", "l1.weight"),
                       ("critic", "q1.state.weight"), ("critic", "q2.state.weight"),
                       ("critic_target", "q1.state.weight"),
                       ("critic_target", "q2.state.weight")):
        weights = dict(out[net])
        weights[first] = torch.as_tensor(widen_first_layer(weights[first].numpy(), observation))
        out[net] = weights
    return out


def load_checkpoint(path):
    """A checkpoint written by :func:`save_checkpoint`; :class:`PolicyModelError` naming
    the file when it is missing, unreadable (truncated, not a torch file) or holds no
    agent."""
    try:
        state = torch.load(path, weights_only=False)
    except FileNotFoundError:
        raise PolicyModelError(f"{path}: checkpoint not found") from None
    except Exception as exc:  # torch raises many kinds (zip, pickle, EOF) for a bad file
        raise PolicyModelError(f"{path}: not a readable checkpoint ({exc})") from None
    if not isinstance(state, dict) or "agent" not in state:
        raise PolicyModelError(f"{path}: not a cae_explore training checkpoint (no agent)")
    return state


def save_checkpoint(path, agent, steps, episode, wall_s, observation, **extra):
    """The agent and the counters a resume needs (``extra``: more of them, by name);
    ``train transfer --init`` reads the same file (networks and observation only)."""
    tmp = path.with_suffix(".tmp")
    torch.save({"agent": agent.state_dict(), "steps": steps, "episode": episode,
                "wall_s": wall_s, "observation": asdict(observation), **extra}, tmp)
    tmp.replace(path)  # never a half-written checkpoint


def _progress(total, done):
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=done, unit="step", smoothing=0.05, mininterval=5.0)
