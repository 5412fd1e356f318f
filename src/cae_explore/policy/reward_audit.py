"""Reward audit: what each reward pays scripted behaviours, to check it ranks safe driving first.

A reward that pays standing still among people about as much as getting through teaches a
transfer to freeze (the shipped transfers drifted from goals to time-outs as they trained).
So before training, each reward of :data:`REWARDS` is scored on the same seeded episodes
of each scene driven by each behaviour of :data:`BEHAVIOURS`: the mean discounted return
(``gamma`` of TD3, the delayed attribution of the terminal reward included, as the trainer
stores it) and the outcomes. A reward passes a scene when every safe planner that could
plan there (``line``, ``cv``) has a higher mean return than standing still and than
driving straight at full speed (which collides or times out).

Behaviours (the planners see the simulator's ground truth, :mod:`.privileged`; the policy
never does):

* ``line``: the line planner (the earliest safe speed profile along the start-goal line;
  only in the episodes where every person ignores the robot, the robot starts facing the
  goal and a safe profile exists: env1's walker blocks the line, so none there);
* ``cv``: the constant-velocity planner (:class:`~.privileged.HorizonTeacher`, its
  defaults: 3 s, 0.3 m);
* ``pretrained``: a policy (the shipped static driver, ``models/pretrained.npz``);
* ``stand``: (0, 0) throughout;
* ``straight``: full speed ahead, no turn.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..params import check_int
from .config import EVAL_MAX_STEPS, TD3Config
from .env import NavigationEnv
from .observation import ObservationParams, unscale_action
from .privileged import HorizonTeacher, TeacherParams, line_plan
from .rewards import RewardParams

# name -> (NavigationEnv reward kind, RewardParams)
REWARDS = {
    "static": ("static", RewardParams()),
    # the paper's transfer as the models (b)/(c) of the paper's figures were trained
    "transfer": ("transfer", RewardParams()),
    # as models/c_katt10_80k was trained (recipes/c_katt10.yaml)
    "transfer_c": ("transfer", RewardParams(time_penalty=0.1, ttc_zone_speed="relative",
                                            k_att=10.0)),
    # potential-based progress and repulsion, relative TTC zones, a time and a time-out cost
    "shaped": ("shaped", RewardParams(time_penalty=0.1, timeout_penalty=50.0,
                                      ttc_zone_speed="relative", k_att=10.0)),
}
BEHAVIOURS = ("line", "cv", "pretrained", "stand", "straight")
SAFE_PLANNERS = ("line", "cv")


@dataclass
class AuditRow:
    scene: str
    reward: str
    behaviour: str
    episodes: int       # episodes the behaviour could drive (line: where it can plan)
    success: float
    collision: float
    timeout: float
    mean_return: float  # discounted, attribution included
    stderr: float       # of the mean return


def discounted_return(rewards, event, gamma, params, attribute):
    """The discounted return of one episode's step ``rewards`` ``(T,)``, with the terminal
    reward (``event`` goal or collision) also credited to the ``attribution_steps`` steps
    before it, decayed by ``attribution_decay`` per step, when ``attribute`` (as the
    trainer's buffer does for the transfer rewards)."""
    r = np.asarray(rewards, np.float64).copy()
    if attribute and event in ("goal", "collision") and params.attribution_steps and len(r) > 1:
        earlier = np.arange(len(r) - 2, max(len(r) - 2 - params.attribution_steps, -1), -1)
        r[earlier] += r[-1] * params.attribution_decay ** np.arange(1, len(earlier) + 1)
    return float(np.sum(r * gamma ** np.arange(len(r))))


def drive_episode(env, behaviour, seed, actor=None, planner=None):
    """One seeded episode of ``behaviour``; returns ``(step rewards, event)``, or None when
    the line planner cannot plan the episode (people who react to the robot, a start not
    facing the goal, or no safe profile)."""
    obs, _ = env.reset(seed=seed)
    profile = None
    if behaviour == "line":
        try:
            profile = line_plan(env, planner.params.margin)
        except ParameterError:
            return None
        if profile is None:  # no safe profile: not a plan (it would stand and be hit)
            return None
    v_max = env.obs_params.v_max
    rewards = []
    while True:
        if behaviour == "line":
            action = unscale_action(profile[env.steps] if env.steps < len(profile) else 0.0,
                                    0.0, env.obs_params)
        elif behaviour == "cv":
            action = planner(env)
        elif behaviour == "pretrained":
            action = actor(obs)
        elif behaviour == "stand":
            action = unscale_action(0.0, 0.0, env.obs_params)
        elif behaviour == "straight":
            action = unscale_action(v_max, 0.0, env.obs_params)
        else:
            raise ParameterError(f"reward audit: unknown behaviour {behaviour!r} "
                                 f"(one of {', '.join(BEHAVIOURS)})")
        obs, reward, terminated, truncated, info = env.step(action)
        rewards.append(reward)
        if terminated or truncated:
            return rewards, info["event"]


def audit(scenes, rewards=tuple(REWARDS), behaviours=BEHAVIOURS, episodes=100,
          first_seed=2 ** 31, actor=None, observation=ObservationParams(),
          gamma=TD3Config.gamma, max_steps=EVAL_MAX_STEPS, reward_table=REWARDS):
    """``[AuditRow]`` for each scene (``{name: world path}``) x reward x behaviour.

    Episode k of every behaviour has seed ``first_seed + k`` (the same start, goal and
    people); ``actor`` (a :class:`~.actor.NumpyActor`) drives ``pretrained``, and
    ``observation`` is the environment's (the actor's own)."""
    check_int("audit.episodes", episodes, 1, 10 ** 6)
    for b in behaviours:
        if b not in BEHAVIOURS:
            raise ParameterError(f"reward audit: unknown behaviour {b!r} "
                                 f"(one of {', '.join(BEHAVIOURS)})")
        if b == "pretrained" and actor is None:
            raise ParameterError("reward audit: behaviour 'pretrained' needs an actor")
    rows = []
    for scene, world in scenes.items():
        for name in rewards:
            if name not in reward_table:
                raise ParameterError(f"reward audit: unknown reward {name!r} "
                                     f"(one of {', '.join(reward_table)})")
            kind, params = reward_table[name]
            env = NavigationEnv(world, reward=kind, rewards=params, observation=observation,
                                max_steps=max_steps)
            planner = HorizonTeacher(observation, TeacherParams(), env.dt)
            for behaviour in behaviours:
                returns, events = [], []
                for k in range(episodes):
                    run = drive_episode(env, behaviour, first_seed + k, actor, planner)
                    if run is None:
                        continue
                    step_rewards, event = run
                    returns.append(discounted_return(step_rewards, event, gamma, params,
                                                     attribute=kind != "static"))
                    events.append(event)
                n = len(returns)
                rows.append(AuditRow(
                    scene, name, behaviour, n,
                    *(events.count(e) / n if n else math.nan
                      for e in ("goal", "collision", "timeout")),
                    float(np.mean(returns)) if n else math.nan,
                    float(np.std(returns) / math.sqrt(n)) if n > 1 else math.nan))
    return rows


def ranking_failures(rows):
    """``[(scene, reward, planner, beaten by)]``: where a safe planner's mean return is not
    above standing still's and driving straight's (the audit's pass test)."""
    by = {(r.scene, r.reward, r.behaviour): r for r in rows}
    failures = []
    for (scene, reward, behaviour), row in by.items():
        if behaviour not in SAFE_PLANNERS or row.episodes == 0:
            continue
        for other in ("stand", "straight"):
            rival = by.get((scene, reward, other))
            if rival is not None and rival.episodes and not row.mean_return > rival.mean_return:
                failures.append((scene, reward, behaviour, other))
    return failures
