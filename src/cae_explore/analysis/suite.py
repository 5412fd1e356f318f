"""The exploration suite's table: benchmark rows scored against each pair's truth.

``suite.csv`` (``tools/build_suite.py``) says for each world whether its goal can be
reached and the shortest way's length; ``results.csv`` (``cae-explore bench``) holds the
trials. Per method: the share of reachable trials reached, of unreachable ones declared
``unreachable`` (and how many of the reachable ones were declared so: wrongly), time-outs,
collisions, the distance driven over the Dijkstra baseline's on the same world (its
mean over its reached trials; the shortest way's length where the baseline did not run or
reach), median and worst over the reached trials, the worst time to declare a sealed goal
``unreachable`` over the ``frontier`` explorer's on the same world (the time driving to
every reachable frontier takes: its mean over its declared trials; ``-`` where it did not
run), and the longest time any trial went without progress (the explorer's progress
watch; ``-`` where not measured); then the same per kind of world.
"""
import csv
import math
import statistics
from collections import defaultdict

import numpy as np


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def score(results, manifest):
    """Per ``(method, kind)`` (kind ``all`` too): a dict of counts and ratios.

    ``results``: bench rows; ``manifest``: suite rows. A result whose world is not in the
    manifest is an error (a table of the wrong suite would mislead)."""
    truth = {m["world"]: m for m in manifest}
    unknown = sorted({r["world"] for r in results} - set(truth))
    if unknown:
        raise ValueError(f"worlds not in the suite's manifest: {', '.join(unknown)}")
    baseline = defaultdict(list)
    for r in results:
        if r["method"] == "dijkstra" and r["outcome"] == "reached":
            baseline[r["world"]].append(float(r["distance_m"]))

    declared = defaultdict(list)  # world: the frontier explorer's declaration times, s
    for r in results:
        if r["method"] == "frontier" and r["outcome"] == "unreachable":
            declared[r["world"]].append(float(r["time_s"]))
    exhausted = {world: statistics.fmean(times) for world, times in declared.items()}

    def reference(world):
        if baseline[world]:
            return statistics.fmean(baseline[world])
        return float(truth[world]["shortest_m"])
    groups = defaultdict(list)
    for r in results:
        kind = truth[r["world"]]["kind"]
        groups[(r["method"], "all")].append(r)
        groups[(r["method"], kind)].append(r)
    table = {}
    for key, trials in groups.items():
        reachable = [t for t in trials if int(truth[t["world"]]["reachable"])]
        sealed = [t for t in trials if not int(truth[t["world"]]["reachable"])]
        ratios = [float(t["distance_m"]) / reference(t["world"])
                  for t in reachable if t["outcome"] == "reached"]
        declare_ratios = [float(t["time_s"]) / exhausted[t["world"]] for t in sealed
                          if t["outcome"] == "unreachable" and t["world"] in exhausted]
        # (Rows from before the watch, and the baseline's, have none: NaN or missing.)
        stalls = [float(t["longest_no_progress_s"]) for t in trials
                  if t.get("longest_no_progress_s") not in (None, "")]
        stalls = [v for v in stalls if math.isfinite(v)]
        table[key] = {
            "trials": len(trials),
            "reachable": len(reachable),
            "reached": sum(t["outcome"] == "reached" for t in reachable),
            "unreachable": len(sealed),
            "declared": sum(t["outcome"] == "unreachable" for t in sealed),
            "wrongly_declared": sum(t["outcome"] == "unreachable" for t in reachable),
            "timeouts": sum(t["outcome"] == "timeout" for t in trials),
            "collisions": sum(int(t["collisions"]) > 0 for t in trials),
            "median_ratio": statistics.median(ratios) if ratios else float("nan"),
            "worst_ratio": max(ratios) if ratios else float("nan"),
            "worst_declare_ratio": max(declare_ratios) if declare_ratios else float("nan"),
            "longest_no_progress": max(stalls) if stalls else float("nan"),
        }
    return table


def suite_table(results, manifest):
    """Markdown of :func:`score`: one row per method over the suite, then per kind."""
    table = score(results, manifest)
    head = ("| method | kind | trials | reachable reached | unreachable declared | "
            "wrongly unreachable | time-outs | collisions | distance / Dijkstra's, median | "
            "worst | declared / frontier's, worst | longest without progress, s |")
    lines = [head, "|" + "---|" * 12]
    kinds = sorted({k for _, k in table} - {"all"})
    for method in sorted({m for m, _ in table}):
        for kind in ["all"] + kinds:
            s = table.get((method, kind))
            if s is None:
                continue
            reached = f"{s['reached']}/{s['reachable']}" if s["reachable"] else "-"
            declared = f"{s['declared']}/{s['unreachable']}" if s["unreachable"] else "-"
            longest = s["longest_no_progress"]
            longest = f"{longest:.0f}" if math.isfinite(longest) else "-"
            declare = s["worst_declare_ratio"]
            declare = f"{declare:.2f}" if math.isfinite(declare) else "-"
            lines.append(f"| {method} | {kind} | {s['trials']} | {reached} | {declared} | "
                         f"{s['wrongly_declared']} | {s['timeouts']} | {s['collisions']} | "
                         f"{s['median_ratio']:.2f} | {s['worst_ratio']:.2f} | {declare} | "
                         f"{longest} |")
    return "\n".join(lines) + "\n"


def declaration_bound(series, share=0.95):
    """How soon after the reachable part was explored a goal was declared ``unreachable``.

    ``series``: ``(N, 2)`` ``(elapsed s, map_area m^2)`` of a run's status, to its outcome
    (:func:`~cae_explore.analysis.bags.status_series`). The reachable part counts as
    explored (every reachable frontier driven to) when the known area first reaches
    ``share`` of the run's final area: a stricter measure than the ``frontier``
    explorer's time (:func:`score`), as the last frontiers, along the sealed walls, add
    little area. Returns
    ``(declared s, explored s, declared / explored)``."""
    series = np.asarray(series, np.float64).reshape(-1, 2)
    if len(series) == 0:
        raise ValueError("no status messages")
    if not 0.0 < share <= 1.0:
        raise ValueError(f"share must be in (0, 1], got {share}")
    declared, final = float(series[-1, 0]), float(series[-1, 1])
    explored = float(series[np.argmax(series[:, 1] >= share * final), 0])
    return declared, explored, declared / explored if explored > 0 else math.inf
