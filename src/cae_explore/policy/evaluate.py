"""Seeded evaluation of an actor: success, collision and timeout rates, closeness to people.

``evaluate(model, world, episodes)`` runs the numpy actor (what the robot runs) in
:class:`~cae_explore.policy.env.NavigationEnv` for seeded episodes; with ``safety`` its
commands pass the :class:`~cae_explore.safety.SafetyLayer` first, as in the policy node and
the headless runner, so the figures are the whole local controller's rather than the
model's alone. Seeds start at
``UNSEEN_SEED`` = 2^31, above every seed the trainer draws (it draws below 2^31 - 1), so
training worlds evaluated here are layouts the policy never saw. Models are chosen on
``VALIDATION_SEED`` onwards (``UNSEEN_SEED + 10**6``), disjoint from those test seeds for
up to 10^6 test episodes.
"""
import csv
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ..params import check_int
from ..perception.people import PeopleParams
from .actor import NumpyActor
from .config import EVAL_MAX_STEPS
from .env import NavigationEnv
from .shielded import ShieldedDrive

UNSEEN_SEED = 2 ** 31
VALIDATION_SEED = UNSEEN_SEED + 10 ** 6


@dataclass
class EvalSummary:
    model: str
    world: str
    episodes: int
    success: float
    collision: float
    timeout: float
    min_pedestrian_distance_m: float  # over all episodes (edge to edge), nan without people
    mean_time_s: float                 # of the successful episodes


def evaluate(model_path, world_path, episodes=100, seed=UNSEEN_SEED, max_steps=EVAL_MAX_STEPS,
             goal_range=None, per_episode_csv=None, safety=False, shield=False):
    """``shield``: the tracker, the shield and the safety layer (``safety`` is then implied)."""
    check_int("eval.episodes", episodes, 1, 10 ** 6)
    actor = NumpyActor.load(model_path)
    env = NavigationEnv(world_path, observation=actor.observation, max_steps=max_steps,
                        people=PeopleParams() if shield else None)
    safety = safety or shield
    drive = ShieldedDrive(env, shield=shield) if safety else None
    if goal_range is not None:
        env.set_goal_range(*goal_range)
    events, times, closest = [], [], math.inf
    rows = []
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        if drive is not None:
            drive.reset()
        ep_closest = math.inf
        while True:
            action = actor(obs)
            if drive is not None:
                _, (obs, _, terminated, truncated, info) = drive.step(action)
            else:
                obs, _, terminated, truncated, info = env.step(action)
            if len(env.result.pedestrians):
                ep_closest = min(ep_closest, float(pedestrian_gaps(env).min()))
            if terminated or truncated:
                break
        event = info["event"]
        events.append(event)
        closest = min(closest, ep_closest)
        if event == "goal":
            times.append(env.steps * env.dt)
        rows.append({"episode": k, "seed": seed + k, "event": event,
                     "time_s": round(env.steps * env.dt, 2),
                     "min_pedestrian_distance_m": round(ep_closest, 3)})
    if per_episode_csv:
        with open(per_episode_csv, "w", newline="") as f:
            writer = csv.DictWriter(f, list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    n = len(events)
    name = Path(model_path).name + (" + shield" if shield else
                                    " + safety layer" if safety else "")
    return EvalSummary(model=name, world=Path(world_path).stem, episodes=n,
                       success=events.count("goal") / n, collision=events.count("collision") / n,
                       timeout=events.count("timeout") / n,
                       min_pedestrian_distance_m=closest if math.isfinite(closest) else float("nan"),
                       mean_time_s=float(np.mean(times)) if times else float("nan"))


def pedestrian_gaps(env):
    """``(N,)`` edge-to-edge distances (m, ground truth) from the robot to each person of
    the ``env``'s last step; negative: overlapping."""
    peds, gt = env.result.pedestrians, env.result.ground_truth
    return np.hypot(peds[:, 0] - gt.x, peds[:, 1] - gt.y) - peds[:, 4] - env.sim.robot.radius


def bar_chart(summaries, path, title):
    """Success / collision / timeout bars per (model, world) as a PNG (the paper's Fig. 8c)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = [f"{s.model}\n{s.world}" for s in summaries]
    x = np.arange(len(summaries))
    fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(summaries)), 4))
    for k, (key, colour) in enumerate((("success", "tab:green"), ("collision", "tab:red"),
                                       ("timeout", "tab:grey"))):
        ax.bar(x + (k - 1) * 0.27, [getattr(s, key) for s in summaries], 0.27, label=key,
               color=colour)
    ax.set_xticks(x, labels, fontsize=8)
    ax.set_ylim(0, 1)
    ax.set_ylabel("fraction of episodes")
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def summaries_table(summaries):
    """A Markdown table of the summaries."""
    keys = list(asdict(summaries[0]))
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for s in summaries:
        vals = [f"{v:.3f}" if isinstance(v, float) else str(v) for v in asdict(s).values()]
        lines.append("| " + " | ".join(vals) + " |")
    return "\n".join(lines)
