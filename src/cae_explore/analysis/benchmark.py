"""Every world x method x seed, headless, each trial a Ray task (:mod:`cae_explore.jobs`):
on this computer, or on a Ray cluster with ``address``."""
import os
import tempfile
from dataclasses import asdict
from pathlib import Path

from ..errors import ParameterError
from ..jobs import run_jobs
from ..params import check_int
from .tables import FIELDS, world_tables, write_results


def _one(job):
    """One trial: ``(row, files)``, the trial's bag among the files when asked for."""
    from ..runner import run_trial
    with tempfile.TemporaryDirectory() as tmp:
        bag = os.path.join(tmp, "trial.bag") if job["bag"] else None
        result, _, _ = run_trial(job["path"], method=job["method"], seed=job["seed"],
                                 time_limit=job["time_limit"], policy=job["policy"], bag=bag,
                                 shield=job["shield"])
        files = {job["bag"]: Path(bag).read_bytes()} if bag else {}
    return asdict(result), files


def _key(row):
    return (str(row["world"]), str(row["method"]), str(row["seed"]))


def run_benchmark(worlds, methods, trials, workers, out, time_limit=600.0, progress=True,
                  policy=None, bags=False, shield=True, address=None):
    """Run the trials not yet in ``out/results.csv`` (each row appended as its trial ends),
    then write ``out/results.csv`` sorted and ``out/table.md``; returns all its rows.

    ``policy``: numpy actor path the explorers drive with (None: the simple controller).
    ``bags``: also write every trial's bag to ``out/bags/WORLD_METHOD_SEED.bag`` (for
    ``cae-explore analyze``). ``shield``: the time-to-collision shield on (the default, as
    the nodes run) or off. ``workers``: trials at once; ``address``: ``HOST:PORT`` of a
    Ray cluster (None: Ray on this computer, ``workers`` CPUs). A rerun into the same
    ``out`` with the same settings does only the trials missing there.
    """
    check_int("bench.trials", trials, 1, 10 ** 6)
    check_int("bench.workers", workers, 1, 1024)  # (before the worlds load: it is cheap)
    if not worlds or not methods:
        raise ParameterError("bench: needs at least one world and one method")
    from ..sim import load_world
    names = {}
    for world in worlds:  # a bad world file fails here, named, before any trial starts
        names[str(world)] = load_world(world).name
    if len(set(names.values())) < len(names):
        raise ParameterError("bench: two world files have the same name: "
                             + ", ".join(f"{w} ({n})" for w, n in names.items()))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    policy = str(Path(policy).resolve()) if policy else None
    jobs = [{"world": names[str(w)], "path": str(Path(w).resolve()), "method": m, "seed": s,
             "time_limit": time_limit, "policy": policy, "shield": shield,
             "bag": f"bags/{Path(w).stem}_{m}_{s}.bag" if bags else None}
            for w in worlds for m in methods for s in range(trials)]
    rows = run_jobs(_one, jobs, _key, out / "results.csv", FIELDS, workers=workers,
                    address=address, progress=progress, command="bench",
                    settings={"time_limit": time_limit, "policy": policy, "shield": shield,
                              "bags": bags})
    # (rows of other worlds or seeds an earlier run left in out stay: never lose a row)
    rows.sort(key=lambda r: (r["world"], r["method"], int(r["seed"])))
    write_results(rows, out / "results.csv")
    (out / "table.md").write_text(world_tables(rows))
    return rows
