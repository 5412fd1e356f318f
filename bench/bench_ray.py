#!/usr/bin/env python3
"""How much faster ``cae-explore bench`` runs its trials on Ray with 2 CPUs than with 1.

The same 20 short trials (the corridor, CAE and the simple controller, seeds 0-19, about
4 s each on one core) run as one bench with ``--workers 1`` and as one with
``--workers 2``, each into a fresh directory, each starting its own Ray; the rate is
trials per wall second of the whole bench, Ray's start included. Ray's start-up is also
measured alone (``ray.init`` to the first task's answer, and ``ray.shutdown``). Target:
2 CPUs at >= 1.8x the rate of 1. Both benches run in this one run, the 1-CPU one first;
on a machine with other jobs running the ratio means little.

Run: tools/env.sh python bench/bench_ray.py [--trials 20] [--repeats 1]
"""
import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "src"))

from cae_explore.analysis.benchmark import run_benchmark  # noqa: E402
from cae_explore.jobs import import_ray  # noqa: E402

WORLD = REPO / "worlds" / "corridor.yaml"
TARGET = 1.8


def ray_start_up():
    """s from ``ray.init`` to the first task's answer, and s to shut Ray down."""
    ray = import_ray("bench_ray")
    t0 = time.perf_counter()
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    ray.get(ray.remote(lambda: None).remote())
    t1 = time.perf_counter()
    ray.shutdown()
    return t1 - t0, time.perf_counter() - t1


def bench_rate(trials, workers):
    """Trials per wall second of one bench of ``trials`` seeds on ``workers`` CPUs."""
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        rows = run_benchmark([WORLD], ["cae"], trials, workers, out, progress=False)
        elapsed = time.perf_counter() - t0
    assert len(rows) == trials
    return trials / elapsed, elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    start, stop = ray_start_up()
    print(f"Ray start-up: {start:.2f} s to the first task's answer, {stop:.2f} s to shut down")
    ratios = []
    for _ in range(args.repeats):
        one, t_one = bench_rate(args.trials, 1)
        two, t_two = bench_rate(args.trials, 2)
        ratios.append(two / one)
        print(f"{args.trials} trials: 1 CPU {t_one:.1f} s ({one:.3f} trials/s), "
              f"2 CPUs {t_two:.1f} s ({two:.3f} trials/s): {two / one:.2f}x")
    ratio = statistics.median(ratios)
    verdict = "met" if ratio >= TARGET else "MISSED"
    print(f"2 CPUs against 1: {ratio:.2f}x (target >= {TARGET}x: {verdict})")


if __name__ == "__main__":
    main()
