"""Average-reward curves against environment steps, from training logs (the paper's Fig. 7c)."""
import csv
from pathlib import Path

import numpy as np

from ..errors import CaeError


class TrainingLogError(CaeError, ValueError):
    """A run's episodes.csv is missing, empty or not a training log."""


def read_episodes(run_dir):
    """``(steps (E,), returns (E,), events (E,))`` from a run's episodes.csv."""
    path = Path(run_dir) / "episodes.csv"
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as exc:
        raise TrainingLogError(f"{path}: cannot read the training log ({exc.strerror})") \
            from None
    if not rows:
        raise TrainingLogError(f"{path}: no episodes logged yet")
    missing = {"steps", "return", "event"} - set(rows[0])
    if missing:
        raise TrainingLogError(f"{path}: not a training log (no {', '.join(sorted(missing))})")
    return (np.array([int(r["steps"]) for r in rows]), np.array([float(r["return"]) for r in rows]),
            [r["event"] for r in rows])


def moving_average(values, window):
    """Trailing mean over ``window`` episodes (shorter at the start)."""
    cumsum = np.cumsum(np.insert(np.asarray(values, np.float64), 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    lo = np.maximum(idx - window, 0)
    return (cumsum[idx] - cumsum[lo]) / (idx - lo)


def plot_curves(runs, path, window=100, title="average episode reward"):
    """One line per ``{label: run_dir}``, moving-average return against steps, as a PNG."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, run_dir in runs.items():
        steps, returns, _ = read_episodes(run_dir)
        ax.plot(steps, moving_average(returns, window), label=label)
    ax.set_xlabel("environment steps")
    ax.set_ylabel(f"mean return of the last {window} episodes")
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def steps_to_reach(run_dir, level, window=100):
    """First environment step at which the run's moving-average return reaches ``level``
    (None if it never does)."""
    steps, returns, _ = read_episodes(run_dir)
    reached = np.flatnonzero(moving_average(returns, window) >= level)
    return int(steps[reached[0]]) if len(reached) else None


def transfer_speedup(scratch_dir, transfer_dir, window=100):
    """The paper's "transfer pays" check, from two training logs.

    The scratch run's final level is the moving average over its last ``window``
    episodes; it first got there at ``scratch_steps``. Returns ``(final_level,
    scratch_steps, transfer_steps)``, ``transfer_steps`` None when the transferred run
    never reached that level. Transfer pays when ``transfer_steps <= scratch_steps / 2``.
    """
    _, returns, _ = read_episodes(scratch_dir)
    final = float(np.mean(returns[-window:]))
    return final, steps_to_reach(scratch_dir, final, window), steps_to_reach(transfer_dir, final,
                                                                              window)
