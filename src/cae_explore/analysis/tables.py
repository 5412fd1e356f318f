"""Results: one CSV row per trial, and per-world Markdown tables as in the paper."""
import csv
from collections import defaultdict

import numpy as np

FIELDS = ["world", "method", "seed", "outcome", "reached", "time_s", "distance_m", "candidates",
          "map_area_m2", "collisions", "min_clearance_m", "wall_s"]


def write_results(rows, path):
    """Write trial rows (dicts with FIELDS) as CSV."""
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, FIELDS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row[k] for k in FIELDS})


def read_results(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def world_tables(rows):
    """Markdown: one table per world, a row per method: success and means over trials
    (time, distance and candidates over the successful trials when there are any)."""
    by_world = defaultdict(lambda: defaultdict(list))
    for r in rows:
        by_world[r["world"]][r["method"]].append(r)
    out = []
    for world in sorted(by_world):
        out += [f"### {world}", "",
                "| method | trials | reached | mean time (s) | mean distance (m) | "
                "mean candidates | mean map area (m2) | collisions |",
                "|---|---|---|---|---|---|---|---|"]
        for method in sorted(by_world[world]):
            trials = by_world[world][method]
            ok = [t for t in trials if int(t["reached"])] or trials
            mean = lambda key, ts=ok: float(np.mean([float(t[key]) for t in ts]))  # noqa: E731
            out.append(f"| {method} | {len(trials)} | {sum(int(t['reached']) for t in trials)}/"
                       f"{len(trials)} | {mean('time_s'):.1f} | {mean('distance_m'):.1f} | "
                       f"{mean('candidates', trials):.0f} | {mean('map_area_m2', trials):.0f} | "
                       f"{sum(int(t['collisions']) for t in trials)} |")
        out.append("")
    return "\n".join(out)


