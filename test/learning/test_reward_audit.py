"""The reward audit and the shaped (potential-based) reward."""
import math
from pathlib import Path

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.observation import unscale_action
from cae_explore.policy.reward_audit import (REWARDS, audit, discounted_return,
                                             ranking_failures)
from cae_explore.policy.rewards import RewardParams

REPO = Path(__file__).resolve().parents[2]
WORLDS = REPO / "worlds"


def test_discounted_return_credits_the_terminal_reward_to_the_steps_before_it():
    params = RewardParams(attribution_steps=2, attribution_decay=0.5)
    rewards = [1.0, 1.0, 1.0, -100.0]
    # steps 2 and 1 get -50 and -25 on top of their own 1
    expected = 1.0 + 0.9 * (1.0 - 25.0) + 0.81 * (1.0 - 50.0) + 0.729 * -100.0
    got = discounted_return(rewards, "collision", 0.9, params, attribute=True)
    assert math.isclose(got, expected)
    plain = 1.0 + 0.9 + 0.81 - 72.9
    assert math.isclose(discounted_return(rewards, "collision", 0.9, params, attribute=False),
                        plain)
    assert math.isclose(discounted_return(rewards, "timeout", 0.9, params, attribute=True),
                        plain)  # a time-out has no terminal reward to share


def _shaped_env(**kw):
    params = RewardParams(time_penalty=0.1, timeout_penalty=50.0, ttc_zone_speed="relative",
                          k_att=10.0, **kw)
    return NavigationEnv(WORLDS / "env2.yaml", reward="shaped", rewards=params, max_steps=5)


def test_shaped_reward_standing_still_earns_only_the_discounted_potential_and_pays_time():
    env = _shaped_env()
    env.reset(seed=2 ** 31)
    d0 = env.prev_goal_distance
    assert env.prev_potential == 0.0  # the start is clear of everything
    _, reward, terminated, truncated, _ = env.step(unscale_action(0.0, 0.0, env.obs_params))
    p = env.reward_params
    # gamma Phi(s') - Phi(s) with Phi = -k d, d unchanged, no person near yet
    assert math.isclose(reward, p.k_att * d0 * (1 - p.gamma) - p.time_penalty, abs_tol=1e-9)
    assert not terminated and not truncated
    for _ in range(3):
        env.step(unscale_action(0.0, 0.0, env.obs_params))
    _, reward, _, truncated, info = env.step(unscale_action(0.0, 0.0, env.obs_params))
    assert truncated and info["event"] == "timeout"
    assert math.isclose(reward, p.k_att * d0 * (1 - p.gamma) - p.time_penalty
                        - p.timeout_penalty, abs_tol=1e-6)


def test_shaped_reward_progress_pays_as_a_potential_difference():
    env = _shaped_env()
    env.reset(seed=2 ** 31)
    d0 = env.prev_goal_distance
    _, reward, _, _, info = env.step(unscale_action(env.obs_params.v_max, 0.0, env.obs_params))
    p = env.reward_params
    d1 = info["goal_distance"]
    assert d1 < d0
    assert math.isclose(reward, p.k_att * (d0 - p.gamma * d1) - p.time_penalty, abs_tol=1e-9)


def test_reward_parameters_are_checked():
    with pytest.raises(ParameterError, match="reward.timeout_penalty"):
        RewardParams(timeout_penalty=-1.0)
    with pytest.raises(ParameterError, match="reward.gamma"):
        RewardParams(gamma=1.0)
    with pytest.raises(ParameterError, match="env.reward"):
        NavigationEnv(WORLDS / "env2.yaml", reward="shapely")


def test_the_audit_rejects_unknown_names():
    with pytest.raises(ParameterError, match="unknown behaviour 'sprint'"):
        audit({"env2": WORLDS / "env2.yaml"}, behaviours=("sprint",), episodes=1)
    with pytest.raises(ParameterError, match="unknown reward 'nice'"):
        audit({"env2": WORLDS / "env2.yaml"}, rewards=("nice",), behaviours=("stand",),
              episodes=1)
    with pytest.raises(ParameterError, match="needs an actor"):
        audit({"env2": WORLDS / "env2.yaml"}, behaviours=("pretrained",), episodes=1)


def test_the_audit_on_a_few_episodes_ranks_the_safe_planners_first():
    """The audit as CI runs it: the shaped reward and (c)'s rank the ground-truth planners
    above standing still and driving straight, on env2 and the dynamic training worlds."""
    actor = NumpyActor.load(REPO / "models" / "pretrained.npz")
    rows = audit({"env2": WORLDS / "env2.yaml", "train_dynamic": WORLDS / "train_dynamic.yaml"},
                 rewards=("shaped", "transfer_c"),
                 behaviours=("line", "cv", "pretrained", "stand", "straight"), episodes=3,
                 actor=actor, observation=actor.observation)
    assert len(rows) == 2 * 2 * 5
    by = {(r.scene, r.reward, r.behaviour): r for r in rows}
    assert by["env2", "shaped", "line"].episodes == 3  # env2's walkers ignore the robot
    assert by["train_dynamic", "shaped", "line"].episodes == 0  # its people react
    assert by["env2", "shaped", "stand"].timeout == 1.0
    assert np.isfinite([r.mean_return for r in rows if r.episodes]).all()
    assert ranking_failures(rows) == []


def test_ranking_failures_name_the_planner_beaten():
    rows = audit({"env2": WORLDS / "env2.yaml"}, rewards=("static",),
                 behaviours=("cv", "stand"), episodes=1)
    cv = next(r for r in rows if r.behaviour == "cv")
    stand = next(r for r in rows if r.behaviour == "stand")
    cv.mean_return = stand.mean_return - 1.0
    assert ranking_failures(rows) == [("env2", "static", "cv", "stand")]
    assert "shaped" in REWARDS
