"""Every world x method x seed, headless, in parallel worker processes."""
import os
from dataclasses import asdict
from multiprocessing import get_context
from pathlib import Path

from .tables import world_tables, write_results


def _one(job):
    os.environ["OMP_NUM_THREADS"] = "1"
    from ..runner import run_trial
    world, method, seed, time_limit, policy = job
    result, _, _ = run_trial(world, method=method, seed=seed, time_limit=time_limit,
                             policy=policy)
    return asdict(result)


def run_benchmark(worlds, methods, trials, workers, out, time_limit=600.0, progress=True,
                  policy=None):
    """Run the trials, write ``out/results.csv`` and ``out/table.md``; returns the rows.

    ``policy``: numpy actor path the explorers drive with (None: the simple controller).
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(str(w), m, s, time_limit, policy) for w in worlds for m in methods for s in range(trials)]
    rows = []
    bar = None
    if progress:
        try:
            from tqdm import tqdm
            bar = tqdm(total=len(jobs), unit="trial")
        except ImportError:
            pass
    with get_context("spawn").Pool(max(1, workers)) as pool:
        for row in pool.imap_unordered(_one, jobs):
            rows.append(row)
            if bar is not None:
                bar.update(1)
    if bar is not None:
        bar.close()
    rows.sort(key=lambda r: (r["world"], r["method"], r["seed"]))
    write_results(rows, out / "results.csv")
    (out / "table.md").write_text(world_tables(rows))
    return rows
