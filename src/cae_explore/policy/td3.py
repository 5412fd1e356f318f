"""TD3 (Fujimoto et al., 2018) in torch, as the paper uses it: our own code, read top to bottom.

Actor: two fully connected ReLU layers, then the (v, w) head with tanh. Twin critics: the
state passes one ReLU layer, then state and action meet in the transformation layer
``ReLU(W_s h + W_a a + b)`` (DRL-robot-navigation's design, but with real ``nn.Linear``
layers, so that every weight trains: its published critic feeds ``layer.weight.data`` to
``torch.mm`` and its middle layer never learns), then a linear output.
Target policy smoothing, clipped double Q, delayed actor updates, soft target updates.
Training only: the robot runs :class:`~cae_explore.policy.actor.NumpyActor`.
"""
from dataclasses import asdict

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from .actor import NumpyActor
from .config import TD3Config


class Actor(nn.Module):
    def __init__(self, obs_size, config):
        super().__init__()
        self.l1 = nn.Linear(obs_size, config.hidden1)
        self.l2 = nn.Linear(config.hidden1, config.hidden2)
        self.head = nn.Linear(config.hidden2, 2)

    def forward(self, obs):
        return torch.tanh(self.head(F.relu(self.l2(F.relu(self.l1(obs))))))

    def to_numpy_actor(self, observation_params, meta=None):
        layers = [(m.weight.detach().cpu().numpy(), m.bias.detach().cpu().numpy())
                  for m in (self.l1, self.l2, self.head)]
        return NumpyActor(layers, observation_params, meta)


class TwinCritic(nn.Module):
    def __init__(self, obs_size, config):
        super().__init__()
        self.q1 = _CriticHead(obs_size, config)
        self.q2 = _CriticHead(obs_size, config)

    def forward(self, obs, action):
        return self.q1(obs, action), self.q2(obs, action)


class _CriticHead(nn.Module):
    def __init__(self, obs_size, config):
        super().__init__()
        self.state = nn.Linear(obs_size, config.hidden1)
        self.join_state = nn.Linear(config.hidden1, config.hidden2)
        self.join_action = nn.Linear(2, config.hidden2, bias=False)
        self.out = nn.Linear(config.hidden2, 1)

    def forward(self, obs, action):
        h = F.relu(self.state(obs))
        return self.out(F.relu(self.join_state(h) + self.join_action(action)))


class ReplayBuffer:
    """Fixed-size ring buffer of transitions, numpy float32."""

    def __init__(self, obs_size, size, seed):
        self.obs = np.zeros((size, obs_size), np.float32)
        self.next_obs = np.zeros((size, obs_size), np.float32)
        self.action = np.zeros((size, 2), np.float32)
        self.reward = np.zeros(size, np.float32)
        self.done = np.zeros(size, np.float32)
        self.size, self.count, self.pos = size, 0, 0
        self.rng = np.random.default_rng(seed)

    def add(self, obs, action, reward, next_obs, done):
        i = self.pos
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.next_obs[i], self.done[i] = next_obs, float(done)
        self.pos = (i + 1) % self.size
        self.count = min(self.count + 1, self.size)
        return i

    def credit(self, indices, amounts):
        """Add ``amounts`` to the rewards of stored transitions (delayed attribution)."""
        self.reward[indices] += amounts

    def sample(self, batch_size):
        idx = self.rng.integers(0, self.count, batch_size)
        as_t = torch.from_numpy
        return (as_t(self.obs[idx]), as_t(self.action[idx]), as_t(self.reward[idx]),
                as_t(self.next_obs[idx]), as_t(self.done[idx]))


class TD3:
    """The agent: networks, targets, optimisers and the update rule."""

    def __init__(self, obs_size, config=TD3Config(), seed=0):
        torch.manual_seed(seed)
        self.config = config
        self.obs_size = obs_size
        self.actor = Actor(obs_size, config)
        self.actor_target = Actor(obs_size, config)
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic = TwinCritic(obs_size, config)
        self.critic_target = TwinCritic(obs_size, config)
        self.critic_target.load_state_dict(self.critic.state_dict())
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=config.actor_lr)
        self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=config.critic_lr)
        self.updates = 0

    @torch.no_grad()
    def act(self, obs):
        return self.actor(torch.as_tensor(obs, dtype=torch.float32)[None])[0].numpy()

    def update(self, batch, train_actor=True):
        """One TD3 step on a batch; returns ``(critic_loss, actor_loss or None)``.

        ``train_actor=False`` trains the critics only (their targets still follow), for the
        critic warm-up after a transfer.
        """
        c = self.config
        obs, action, reward, next_obs, done = batch
        with torch.no_grad():
            noise = (torch.randn_like(action) * c.policy_noise).clamp(-c.noise_clip, c.noise_clip)
            next_action = (self.actor_target(next_obs) + noise).clamp(-1.0, 1.0)
            q1_t, q2_t = self.critic_target(next_obs, next_action)
            target = reward[:, None] + c.gamma * (1.0 - done[:, None]) * torch.min(q1_t, q2_t)
        q1, q2 = self.critic(obs, action)
        critic_loss = F.mse_loss(q1, target) + F.mse_loss(q2, target)
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()
        self.updates += 1
        actor_loss = None
        if self.updates % c.policy_delay == 0:
            nets = ((self.critic, self.critic_target),)
            if train_actor:
                actor_loss = self._actor_loss(obs)
                self.actor_opt.zero_grad()
                actor_loss.backward()
                self.actor_opt.step()
                nets = ((self.actor, self.actor_target),) + nets
            for net, target_net in nets:
                for p, tp in zip(net.parameters(), target_net.parameters()):
                    tp.data.mul_(1.0 - c.tau).add_(c.tau * p.data)
            actor_loss = None if actor_loss is None else float(actor_loss.detach())
        return float(critic_loss.detach()), actor_loss

    def _actor_loss(self, obs):
        """The actor's loss on a batch of observations: minus the first critic's value of
        its actions."""
        return -self.critic.q1(obs, self.actor(obs)).mean()

    def state_dict(self):
        return {"config": asdict(self.config), "obs_size": self.obs_size,
                "updates": self.updates,
                "actor": self.actor.state_dict(), "actor_target": self.actor_target.state_dict(),
                "critic": self.critic.state_dict(),
                "critic_target": self.critic_target.state_dict(),
                "actor_opt": self.actor_opt.state_dict(), "critic_opt": self.critic_opt.state_dict()}

    def load_state_dict(self, state, networks_only=False):
        """Restore a checkpoint; ``networks_only`` keeps fresh optimisers (transfer)."""
        self.actor.load_state_dict(state["actor"])
        self.actor_target.load_state_dict(state["actor_target"])
        self.critic.load_state_dict(state["critic"])
        self.critic_target.load_state_dict(state["critic_target"])
        if not networks_only:
            self.actor_opt.load_state_dict(state["actor_opt"])
            self.critic_opt.load_state_dict(state["critic_opt"])
            self.updates = state["updates"]
