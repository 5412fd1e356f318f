"""Results: one CSV row per trial, and per-world Markdown tables as in the paper."""
import csv
import math
from collections import defaultdict

import numpy as np

FIELDS = ["world", "method", "seed", "outcome", "reached", "time_s", "distance_m", "candidates",
          "map_area_m2", "collisions", "min_clearance_m", "wall_s", "pose_error_m", "stalls",
          "longest_no_progress_s"]
# Measured later than the rest: a row from a table made before may lack them (NaN).
LATER_FIELDS = ("pose_error_m", "stalls", "longest_no_progress_s")


def write_results(rows, path):
    """Write trial rows (dicts with FIELDS; those of LATER_FIELDS may be missing) as CSV."""
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, FIELDS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, float("nan")) if k in LATER_FIELDS else row[k]
                             for k in FIELDS})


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




def paper_targets(rows, distance_ratio=1.3):
    """Markdown: the whole-system targets per world, each ``met`` or ``MISSED``.

    Per world with CAE trials: CAE reaches the goal in every trial; CAE's mean distance
    (over its successful trials) is at most ``distance_ratio`` x Dijkstra's; CAE generates
    fewer candidate points than GDAE (means over all trials); and in the cafeteria CAE's
    mean time is at most GDAE's. A target whose baseline did not run reads ``n/a``.
    """
    by = defaultdict(lambda: defaultdict(list))
    for r in rows:
        by[r["world"]][r["method"]].append(r)

    def mean(trials, key, successful=True):
        pick = [t for t in trials if int(t["reached"])] if successful else trials
        return float(np.mean([float(t[key]) for t in pick])) if pick else float("nan")

    def verdict(ok):
        return "n/a" if ok is None else ("met" if ok else "MISSED")

    lines = ["| world | target | value | verdict |", "|---|---|---|---|"]
    for world in sorted(by):
        m = by[world]
        if "cae" not in m:
            continue
        cae = m["cae"]
        reached = sum(int(t["reached"]) for t in cae)
        lines.append(f"| {world} | CAE reaches the goal in every trial | {reached}/{len(cae)} "
                     f"| {verdict(reached == len(cae))} |")
        shortest = mean(m["dijkstra"], "distance_m") if "dijkstra" in m else math.nan
        if not math.isnan(shortest):
            ratio = mean(cae, "distance_m") / shortest  # NaN when CAE never arrived: missed
            lines.append(f"| {world} | CAE mean distance <= {distance_ratio:g} x Dijkstra's | "
                         f"{ratio:.2f} x | {verdict(ratio <= distance_ratio)} |")
        else:
            lines.append(f"| {world} | CAE mean distance <= {distance_ratio:g} x Dijkstra's | "
                         f"no Dijkstra run reached | {verdict(None)} |")
        if "gdae" in m:
            c, g = mean(cae, "candidates", False), mean(m["gdae"], "candidates", False)
            lines.append(f"| {world} | CAE candidates < GDAE's | {c:.0f} vs {g:.0f} | "
                         f"{verdict(c < g)} |")
            if world == "cafeteria":
                tc, tg = mean(cae, "time_s"), mean(m["gdae"], "time_s")
                lines.append(f"| {world} | CAE mean time <= GDAE's | {tc:.1f} s vs {tg:.1f} s | "
                             f"{verdict(tc <= tg)} |")
    return "\n".join(lines) + "\n"
