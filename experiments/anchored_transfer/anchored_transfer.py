"""A people-seeing transfer whose actor is held near the pretrained actor it started from.

Asked: every people-seeing transfer slid from goals into standing still or forgot its
skill (`../people_shaped/`, `../demo_transfer/`, `../people_curriculum/`). With the actor's
loss that of TD3+BC (Fujimoto and Gu 2021), but anchored on the starting actor's own
action instead of a dataset's, ``-lambda Q(s, pi(s)) + |pi(s) - pi_0(s)|^2`` with ``lambda
= alpha / mean |Q|``, can the policy learn where to yield without losing the way to the
goal?

Runs ``cae-explore train transfer`` with the recipe's options; ``pi_0`` is the actor when
its first update comes (after the critic warm-up: the pretrained actor, widened to the
people). Nothing here is part of the package.

    tools/env.sh python experiments/anchored_transfer/anchored_transfer.py \
        experiments/anchored_transfer/recipe.yaml --seed 0 --out runs/anchored/seed0
"""
import argparse
import copy

import torch
import torch.nn.functional as F
import yaml

from cae_explore.cli import train_config
from cae_explore.policy import td3
from cae_explore.policy import train as train_module


def anchored_update(alpha):
    """TD3.update with the actor's loss anchored on the actor it first trains from."""
    def update(self, batch, train_actor=True):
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
                if not hasattr(self, "anchor"):
                    self.anchor = copy.deepcopy(self.actor).requires_grad_(False)
                pi = self.actor(obs)
                q = self.critic.q1(obs, pi)
                scale = alpha / q.abs().mean().detach().clamp(min=1e-6)
                with torch.no_grad():
                    pi0 = self.anchor(obs)
                actor_loss = -scale * q.mean() + F.mse_loss(pi, pi0)
                self.actor_opt.zero_grad()
                actor_loss.backward()
                self.actor_opt.step()
                nets = ((self.actor, self.actor_target),) + nets
            for net, target_net in nets:
                for p, tp in zip(net.parameters(), target_net.parameters()):
                    tp.data.mul_(1.0 - c.tau).add_(c.tau * p.data)
            actor_loss = None if actor_loss is None else float(actor_loss.detach())
        return float(critic_loss.detach()), actor_loss
    return update


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recipe")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    options = dict(yaml.safe_load(open(args.recipe))["train"])
    alpha = options.pop("anchor_alpha")
    config = train_config("transfer", {**options, "seed": args.seed}, args.out)
    td3.TD3.update = anchored_update(alpha)
    print(train_module.train(config, progress=False))


if __name__ == "__main__":
    main()
