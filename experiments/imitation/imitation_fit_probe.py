#!/usr/bin/env python3
"""Can the student's observation explain the teacher's labels at all? A fit on held-out data.

Fits the initial model's actor to an imitation run's labels (``RUN/data.npz``, clipped as
the run clips them) on 90 % of them and prints the mean squared error (tanh units) on
those and on the held-out 10 % every 5 epochs. A held-out error that stays high however
long the fit runs is the part of the teacher's choice the observation does not show (the
people's velocities, the sides the 180 deg scan misses).

  tools/env.sh python experiments/imitation/imitation_fit_probe.py runs/imitate/d_kr1 \
      [--lr 1e-3] [--epochs 30]
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))
from cae_explore.policy.config import TD3Config  # noqa: E402
from cae_explore.policy.td3 import TD3  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="an imitation run's output directory")
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--epochs", type=int, default=30)
    parser.add_argument("--batch-size", type=int, default=256)
    args = parser.parse_args()
    torch.set_num_threads(1)
    config = json.loads((args.run / "config.json").read_text())
    with np.load(args.run / "data.npz") as data:
        obs = torch.as_tensor(data["obs"])
        labels = torch.as_tensor(np.clip(data["action"], -config["target_clip"],
                                         config["target_clip"]))
    init = Path(config["init"])
    state = torch.load(init if init.is_absolute() else REPO / init, weights_only=False)
    agent = TD3(obs.shape[1], TD3Config(**state["agent"]["config"]))
    agent.actor.load_state_dict(state["agent"]["actor"])
    optimiser = torch.optim.Adam(agent.actor.parameters(), lr=args.lr)
    rng = np.random.default_rng(0)
    order = rng.permutation(len(obs))
    held, fit = order[:len(obs) // 10], order[len(obs) // 10:]
    print(f"{args.run}: {len(obs)} labels, {len(fit)} fitted, {len(held)} held out")
    for epoch in range(1, args.epochs + 1):
        batches = rng.permutation(fit)
        for start in range(0, len(batches), args.batch_size):
            batch = torch.as_tensor(batches[start:start + args.batch_size])
            loss = F.mse_loss(agent.actor(obs[batch]), labels[batch])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        if epoch % 5 == 0 or epoch == args.epochs:
            with torch.no_grad():
                on_fit = float(F.mse_loss(agent.actor(obs[fit]), labels[fit]))
                on_held = float(F.mse_loss(agent.actor(obs[held]), labels[held]))
            print(f"epoch {epoch}: mean squared error fitted {on_fit:.4f}, held out "
                  f"{on_held:.4f}", flush=True)


if __name__ == "__main__":
    main()
