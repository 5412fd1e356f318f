#!/usr/bin/env python3
"""Fit a finished distillation run's student harder on all its labels, then score it.

Was the student of ``distill_truth.py`` (10 epochs at lr 1e-4 or 3e-4 per iteration)
underfitting? This refits the run's last student for ``EPOCHS`` more epochs at ``LR`` and
scores it on ``--episodes`` validation episodes of env1 and env2.

Run: tools/env.sh python experiments/truth_distill/refit.py RUN EPOCHS LR OUT.npz [--episodes 30]
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
sys.path.insert(0, str(REPO / "experiments" / "imitation"))

import numpy as np  # noqa: E402
import torch  # noqa: E402

from cae_explore.policy.config import TD3Config  # noqa: E402
from cae_explore.policy.evaluate import VALIDATION_SEED, evaluate  # noqa: E402
from cae_explore.policy.observation import ObservationParams  # noqa: E402
from cae_explore.policy.td3 import TD3  # noqa: E402
from cae_explore.policy.train import load_checkpoint  # noqa: E402
from imitation import _fit  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("epochs", type=int)
    parser.add_argument("lr", type=float)
    parser.add_argument("out", type=Path)
    parser.add_argument("--people", type=int, default=4)
    parser.add_argument("--episodes", type=int, default=30)
    args = parser.parse_args()
    torch.set_num_threads(1)
    state = load_checkpoint(args.run / "checkpoint.pt")
    observation = ObservationParams(people=args.people)
    agent = TD3(observation.size, TD3Config(**state["agent"]["config"]), seed=0)
    agent.load_state_dict(state["agent"], networks_only=True)
    with np.load(args.run / "data.npz") as data:
        obs, target = data["obs"], np.clip(data["action"], -0.98, 0.98)
    optimiser = torch.optim.Adam(agent.actor.parameters(), lr=args.lr)
    rng = np.random.default_rng(0)
    for done in range(5, args.epochs + 1, 5):
        loss = _fit(agent.actor, optimiser, obs, target, 5, 256, rng)
        print(f"epoch {done} loss {loss:.5f}", flush=True)
    agent.actor.to_numpy_actor(observation, {}).save(args.out)
    for world in ("env1", "env2"):
        s = evaluate(args.out, REPO / "worlds" / f"{world}.yaml", args.episodes,
                     seed=VALIDATION_SEED)
        print(f"{world}: success {s.success:.2f}, collision {s.collision:.2f}, "
              f"timeout {s.timeout:.2f}")


if __name__ == "__main__":
    main()
