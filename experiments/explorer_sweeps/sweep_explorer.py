#!/usr/bin/env python3
"""Headless trials over values of one explorer parameter: how a setting moves the paper
experiment's numbers before anyone changes a default.

  tools/env.sh python experiments/explorer_sweeps/sweep_explorer.py WORLD... --param clusters.eps \
      --values 0.5 1.0 2.0 [--trials 5] [--first-seed 0] [--workers 2] [--model M] \
      [--method cae|gdae|frontier]

``--param`` is an ExplorerParams field (``look_around_time``) or one of a group
(``clusters.eps``, ``store.merge_radius``, ``selection.w_robot``, ...). Prints a row per
trial and, per world and value, reached / trials and the means of time (s, over the
reached), distance (m, over the reached) and candidates (over all), as table.md does.
"""
import argparse
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "src"))

from cae_explore.planning.explorer import ExplorerParams  # noqa: E402
from cae_explore.runner import run_trial  # noqa: E402


def with_value(param, value, method="cae"):
    """ExplorerParams(method=method) with ``param`` (``field`` or ``group.field``) set."""
    params = ExplorerParams(method=method)
    if "." in param:
        group, name = param.split(".", 1)
        return replace(params, **{group: replace(getattr(params, group), **{name: value})})
    return replace(params, **{param: value})


def one_trial(job):
    world, param, value, seed, model, method = job
    result, _, _ = run_trial(REPO / "worlds" / f"{world}.yaml", method=method, seed=seed,
                             policy=model, explorer_params=with_value(param, value, method))
    return world, value, seed, result


def number_or_word(text):
    """``--values`` items: numbers, words for the choices (``selection.distance map``), or
    comma lists for the tuples (``clusters.pull_in 0.75,0.5``; ``none``: empty)."""
    if text == "none":
        return ()
    if "," in text:
        return tuple(float(part) for part in text.split(",") if part)
    try:
        return float(text)
    except ValueError:
        return text


def show(value):
    if isinstance(value, tuple):
        return ",".join(f"{v:g}" for v in value) or "none"
    return f"{value:g}" if isinstance(value, float) else value


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("worlds", nargs="+", help="names in worlds/ (corridor cafeteria ...)")
    parser.add_argument("--param", required=True)
    parser.add_argument("--values", nargs="+", type=number_or_word, required=True)
    parser.add_argument("--trials", type=int, default=5, help="seeds FIRST..FIRST+N-1")
    parser.add_argument("--first-seed", type=int, default=0,
                        help="first seed (the paper experiment runs 0-4: choose a setting "
                             "on other seeds, say 100 on, and test it there)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--model", default=str(REPO / "models" / "pretrained.npz"))
    parser.add_argument("--method", choices=("cae", "gdae", "frontier"), default="cae")
    args = parser.parse_args()
    for value in args.values:  # a bad name or value fails here, before any trial
        try:
            with_value(args.param, value, args.method)
        except (TypeError, AttributeError):
            parser.error(f"--param {args.param}: not a field of ExplorerParams or of one "
                         "of its groups (clusters, poi, store, selection, grid, frontier)")
        except ValueError as exc:  # ParameterError: out of range
            parser.error(str(exc))
    jobs = [(w, args.param, v, s, args.model, args.method) for w in args.worlds for v in args.values
            for s in range(args.first_seed, args.first_seed + args.trials)]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(one_trial, jobs))
    for world, value, seed, r in rows:
        print(f"{world} {args.param}={show(value)} seed {seed}: {r.outcome}, {r.time_s:.1f} s, "
              f"{r.distance_m:.1f} m, {r.candidates} candidates")
    for world in args.worlds:
        for value in args.values:
            runs = [r for w, v, _, r in rows if w == world and v == value]
            done = [r for r in runs if r.reached]
            print(f"{world} {args.param}={show(value)}: reached {len(done)}/{len(runs)}, time "
                  f"{mean([r.time_s for r in done]):.1f} s, distance "
                  f"{mean([r.distance_m for r in done]):.1f} m, candidates "
                  f"{mean([r.candidates for r in runs]):.0f}")


if __name__ == "__main__":
    main()
