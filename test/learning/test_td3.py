"""TD3 invariants, the torch/numpy actors agreeing, and the environment's contract."""

import numpy as np
import pytest
import torch
from gymnasium.utils.env_checker import check_env

from cae_explore.policy import NumpyActor, ObservationParams
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.config import TD3Config
from cae_explore.policy.td3 import TD3, ReplayBuffer

from repo_paths import REPO
SMALL = TD3Config(hidden1=64, hidden2=48, batch_size=64, critic_lr=1e-3, actor_lr=1e-3)


def fixed_batch(seed=0, n=64):
    g = torch.Generator().manual_seed(seed)
    return (torch.rand(n, 25, generator=g), torch.rand(n, 2, generator=g) * 2 - 1,
            torch.rand(n, generator=g), torch.rand(n, 25, generator=g), torch.zeros(n))


def test_every_parameter_gets_a_gradient():
    agent = TD3(25, SMALL)
    obs, action, reward, next_obs, done = fixed_batch()
    q1, q2 = agent.critic(obs, action)
    (q1.mean() + q2.mean()).backward()
    for name, p in agent.critic.named_parameters():
        assert p.grad is not None and p.grad.abs().sum() > 0, f"critic {name} gets no gradient"
    (-agent.critic.q1(obs, agent.actor(obs)).mean()).backward()
    for name, p in agent.actor.named_parameters():
        assert p.grad is not None and p.grad.abs().sum() > 0, f"actor {name} gets no gradient"


def test_update_lowers_the_critic_loss_on_a_fixed_batch():
    agent = TD3(25, SMALL, seed=0)
    batch = fixed_batch()
    first = agent.update(batch)[0]
    for _ in range(200):
        last = agent.update(batch)[0]
    assert last < 0.5 * first


def test_delayed_actor_and_soft_targets():
    agent = TD3(25, SMALL, seed=0)
    before = [p.clone() for p in agent.actor_target.parameters()]
    assert agent.update(fixed_batch())[1] is None           # first update: critic only
    assert all(torch.equal(a, b) for a, b in zip(before, agent.actor_target.parameters()))
    assert agent.update(fixed_batch())[1] is not None       # second: actor and targets
    assert not all(torch.equal(a, b) for a, b in zip(before, agent.actor_target.parameters()))


def test_critic_warmup_leaves_the_actor_alone():
    agent = TD3(25, SMALL, seed=0)
    actor = [p.clone() for p in agent.actor.parameters()]
    critic_target = [p.clone() for p in agent.critic_target.parameters()]
    for _ in range(4):
        _, actor_loss = agent.update(fixed_batch(), train_actor=False)
        assert actor_loss is None
    assert all(torch.equal(a, b) for a, b in zip(actor, agent.actor.parameters()))
    assert not all(torch.equal(a, b) for a, b in zip(critic_target,
                                                     agent.critic_target.parameters()))


def test_save_load_round_trip(tmp_path):
    agent = TD3(25, SMALL, seed=3)
    for _ in range(4):
        agent.update(fixed_batch())
    torch.save(agent.state_dict(), tmp_path / "c.pt")
    other = TD3(25, SMALL, seed=99)
    other.load_state_dict(torch.load(tmp_path / "c.pt", weights_only=False))
    obs = torch.rand(5, 25)
    assert torch.equal(other.actor(obs), agent.actor(obs))
    assert other.updates == agent.updates


def test_numpy_actor_matches_torch(tmp_path):
    agent = TD3(25, TD3Config(), seed=1)
    actor = agent.actor.to_numpy_actor(ObservationParams())
    actor.save(tmp_path / "a.npz")
    loaded = NumpyActor.load(tmp_path / "a.npz")
    obs = np.random.default_rng(0).normal(size=(50, 25)).astype(np.float32)
    with torch.no_grad():
        expected = agent.actor(torch.from_numpy(obs)).numpy()
    got = np.stack([loaded(o) for o in obs])
    np.testing.assert_allclose(got, expected, atol=1e-5)


def test_replay_buffer_wraps_and_credits():
    buf = ReplayBuffer(25, 4, seed=0)
    for k in range(6):
        buf.add(np.full(25, k), np.zeros(2), float(k), np.zeros(25), False)
    assert buf.count == 4 and buf.reward.tolist() == [4.0, 5.0, 2.0, 3.0]
    buf.credit(np.array([0, 1]), np.array([10.0, 1.0], np.float32))
    assert buf.reward.tolist() == [14.0, 6.0, 2.0, 3.0]


@pytest.mark.parametrize("world, reward, motion, people", [
    ("train_static", "static", False, 0), ("train_dynamic", "transfer", False, 0),
    ("train_dynamic", "transfer", True, 0), ("train_dynamic", "shaped", True, 4)])
def test_environment_passes_gymnasium_checker(world, reward, motion, people):
    from cae_explore.policy import ObservationParams
    env = NavigationEnv(REPO / "worlds" / f"{world}.yaml", reward=reward,
                        observation=ObservationParams(motion_cue=motion, people=people))
    check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=5)
    obs2, _ = env.reset(seed=5)
    np.testing.assert_array_equal(obs, obs2)  # same seed, same episode start
    for _ in range(50):
        obs, r, terminated, truncated, info = env.step(env.action_space.sample())
        assert np.all(np.isfinite(obs)) and np.isfinite(r)
        if terminated or truncated:
            break


def test_transfer_rewards_stay_bounded_under_random_actions():
    env = NavigationEnv(REPO / "worlds" / "train_dynamic.yaml", reward="transfer")
    rng = np.random.default_rng(0)
    env.reset(seed=1)
    p = env.reward_params
    for k in range(400):
        _, r, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        if terminated:
            assert abs(r) == p.goal_reward or abs(r) == p.collision_penalty
        else:  # step terms: speed/turn/near, APF (progress and capped potential), TTC
            assert abs(r) < 5 + p.u_max + p.c_danger
        if terminated or truncated:
            env.reset(seed=k)


def test_time_penalty_costs_exactly_its_amount_per_step_and_nothing_at_the_end():
    from cae_explore.policy.rewards import RewardParams
    world = REPO / "worlds" / "train_dynamic.yaml"
    plain = NavigationEnv(world, reward="transfer")
    timed = NavigationEnv(world, reward="transfer", rewards=RewardParams(time_penalty=0.25))
    plain.reset(seed=3)
    timed.reset(seed=3)
    rng = np.random.default_rng(1)
    for _ in range(120):
        action = rng.uniform(-1, 1, 2).astype(np.float32)
        _, r0, end0, cut0, _ = plain.step(action)
        _, r1, end1, cut1, _ = timed.step(action)
        assert (end0, cut0) == (end1, cut1)
        assert r1 == pytest.approx(r0 if end0 else r0 - 0.25, abs=1e-9)
        if end0 or cut0:
            break


def test_hyperparameters_out_of_range_are_refused_by_name():
    from cae_explore.errors import ParameterError
    for bad in ({"exploration_noise": -0.1}, {"batch_size": 0}, {"gamma": 1.0}, {"tau": 0.0},
                {"actor_lr": -1e-4}):
        with pytest.raises(ParameterError, match="td3." + next(iter(bad))):
            TD3Config(**bad)
