"""Every world x method x seed, headless, in parallel worker processes."""
import os
from dataclasses import asdict
from multiprocessing import get_context
from pathlib import Path

from ..errors import ParameterError
from ..params import check_int
from .tables import world_tables, write_results


def _one(job):
    os.environ["OMP_NUM_THREADS"] = "1"
    from ..runner import run_trial
    world, method, seed, time_limit, policy, bag, shield = job
    if bag is not None:
        Path(bag).unlink(missing_ok=True)  # a rerun replaces the trial's bag
    result, _, _ = run_trial(world, method=method, seed=seed, time_limit=time_limit,
                             policy=policy, bag=bag, shield=shield)
    return asdict(result)


def run_benchmark(worlds, methods, trials, workers, out, time_limit=600.0, progress=True,
                  policy=None, bags=False, shield=True):
    """Run the trials, write ``out/results.csv`` and ``out/table.md``; returns the rows.

    ``policy``: numpy actor path the explorers drive with (None: the simple controller).
    ``bags``: also write every trial's bag to ``out/bags/WORLD_METHOD_SEED.bag`` (for
    ``cae-explore analyze``). ``shield``: the time-to-collision shield on (the default, as
    the nodes run) or off.
    """
    check_int("bench.trials", trials, 1, 10 ** 6)
    check_int("bench.workers", workers, 1, 1024)
    if not worlds or not methods:
        raise ParameterError("bench: needs at least one world and one method")
    from ..sim import load_world
    for world in worlds:  # a bad world file fails here, named, before any trial starts
        load_world(world)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if bags:
        (out / "bags").mkdir(exist_ok=True)

    def bag(world, method, seed):
        return str(out / "bags" / f"{Path(world).stem}_{method}_{seed}.bag") if bags else None
    jobs = [(str(w), m, s, time_limit, policy, bag(w, m, s), shield)
            for w in worlds for m in methods for s in range(trials)]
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
