"""The tracker benchmark's rows (bench/bench_people.py: recall, precision, MOTA, velocity
RMSE) for tracker parameters other than the shipped ones.

Runs the benchmark's own scene loop (the explorer exploring, the tracker on its map) with
``PeopleParams`` overridden by ``--set K=V``.

    tools/env.sh python experiments/tracker_precision/tracker_variants.py \
        --scenes cafeteria car_park [--set max_static_share=0.5]
"""
import argparse
import math
import sys
from pathlib import Path

import motmetrics as mm
import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bench"))
import bench_people  # noqa: E402
from cae_explore.perception.people import PeopleParams, PeopleTracker  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", nargs="+", default=list(bench_people.SCENES))
    parser.add_argument("--set", action="append", default=[], metavar="K=V")
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--seeds", type=int, default=2)
    args = parser.parse_args()
    overrides = {k: yaml.safe_load(v) for k, v in (kv.split("=", 1) for kv in args.set)}
    params = PeopleParams(**overrides)
    bench_people.PeopleTracker = lambda: PeopleTracker(params)
    mh = mm.metrics.create()
    for scene in args.scenes:
        for laser in ("urg04lx", "utm30lx"):
            accs, vel = [], []
            for seed in range(args.seeds):
                acc, _, _, v, _ = bench_people.run(scene, laser, seed, args.seconds)
                accs.append(acc)
                vel += v
            row = mh.compute_many(accs, metrics=["recall", "precision", "mota"],
                                  generate_overall=True).loc["OVERALL"]
            print(f"{scene} {laser} {overrides}: recall {row['recall']:.3f} precision "
                  f"{row['precision']:.3f} MOTA {row['mota']:.3f} vel RMSE "
                  f"{math.sqrt(np.mean(vel)) if vel else float('nan'):.3f}", flush=True)


if __name__ == "__main__":
    main()
