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


def anchored_actor_loss(alpha):
    """TD3's actor loss, anchored on the actor it first trains from."""
    def actor_loss(self, obs):
        if not hasattr(self, "anchor"):
            self.anchor = copy.deepcopy(self.actor).requires_grad_(False)
        pi = self.actor(obs)
        q = self.critic.q1(obs, pi)
        scale = alpha / q.abs().mean().detach().clamp(min=1e-6)
        with torch.no_grad():
            pi0 = self.anchor(obs)
        return -scale * q.mean() + F.mse_loss(pi, pi0)
    return actor_loss


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recipe")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    options = dict(yaml.safe_load(open(args.recipe))["train"])
    alpha = options.pop("anchor_alpha")
    config = train_config("transfer", {**options, "seed": args.seed}, args.out)
    td3.TD3._actor_loss = anchored_actor_loss(alpha)
    print(train_module.train(config, progress=False))


if __name__ == "__main__":
    main()
