"""A people-seeing transfer whose walkers start slow and speed up to their own pace.

Asked: the shaped, people-seeing transfer (`../people_shaped/`) froze or forgot within 40k
steps, the reward audit having found that standing still pays more than a driver that
cannot yet get through crossings. With the training world's walkers at a fraction of their
speed at first (the pretrained driver gets past slow walkers more often, so crossing pays
from the start) and at their full speed after ``--ramp`` steps, does it hold?

Runs ``cae-explore train transfer`` with the recipe's options, the walkers' preferred
speeds (and their caps) scaled at each episode's start by ``start + (1 - start) *
min(1, steps / ramp)``. Nothing here is part of the package.

    tools/env.sh python experiments/people_curriculum/curriculum_transfer.py \
        experiments/people_curriculum/recipe.yaml --seed 0 --out runs/curriculum/seed0
"""
import argparse

import numpy as np
import yaml

from cae_explore.cli import train_config
from cae_explore.policy import train as train_module
from cae_explore.sim.pedestrians import MAX_SPEED


def curriculum_env(start, ramp):
    """A NavigationEnv class whose walkers walk at the curriculum's share of their speed."""
    class CurriculumEnv(train_module.NavigationEnv):
        total_steps = 0

        def reset(self, seed=None, options=None):
            out = super().reset(seed=seed, options=options)
            crowd = self.sim.crowd
            scale = start + (1.0 - start) * min(1.0, CurriculumEnv.total_steps / ramp)
            crowd.speed = crowd.speed * scale
            crowd._cap = np.minimum(crowd.speed * crowd.params.max_speed_factor, MAX_SPEED)
            return out

        def drive(self, v, w):
            CurriculumEnv.total_steps += 1
            return super().drive(v, w)
    return CurriculumEnv


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recipe")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    recipe = yaml.safe_load(open(args.recipe))
    options = dict(recipe["train"])
    start, ramp = options.pop("speed_start"), options.pop("speed_ramp")
    config = train_config("transfer", {**options, "seed": args.seed, "no_progress": True},
                          args.out)
    train_module.NavigationEnv = curriculum_env(start, ramp)
    print(train_module.train(config, progress=False))


if __name__ == "__main__":
    main()
