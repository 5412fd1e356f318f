"""The suite's table: trials scored against each pair's truth."""
import numpy as np
import pytest

from cae_explore.analysis.suite import score, suite_table

MANIFEST = [{"world": "u_trap_0", "kind": "u_trap", "reachable": "1", "shortest_m": "10.0"},
            {"world": "sealed_room_0", "kind": "sealed_room", "reachable": "0",
             "shortest_m": "inf"}]


def trial(world, method, outcome, distance, collisions=0, time=0.0):
    return {"world": world, "method": method, "outcome": outcome, "distance_m": str(distance),
            "collisions": str(collisions), "time_s": str(time)}


def test_trials_are_scored_against_the_truth_and_the_baseline():
    results = [trial("u_trap_0", "dijkstra", "reached", 10.0),
               trial("u_trap_0", "dijkstra", "reached", 12.0),
               trial("u_trap_0", "cae", "reached", 22.0),
               trial("u_trap_0", "cae", "unreachable", 5.0),
               trial("sealed_room_0", "cae", "unreachable", 40.0, time=90.0),
               trial("sealed_room_0", "cae", "timeout", 300.0, collisions=1)]
    cae = score(results, MANIFEST)[("cae", "all")]
    assert (cae["reached"], cae["reachable"], cae["declared"], cae["unreachable"]) == (1, 2, 1, 2)
    assert cae["wrongly_declared"] == 1 and cae["timeouts"] == 1 and cae["collisions"] == 1
    assert cae["median_ratio"] == pytest.approx(2.0)  # 22 m against the baseline's 11 m
    assert score(results, MANIFEST)[("cae", "sealed_room")]["declared"] == 1
    assert "| cae | all | 4 | 1/2 | 1/2 | 1 | 1 | 1 | 2.00 | 2.00 | - | - |" in suite_table(
        results, MANIFEST)  # (no frontier explorer, rows from before the progress watch)
    results[2]["longest_no_progress_s"], results[4]["longest_no_progress_s"] = "35.5", "80.2"
    results[0]["longest_no_progress_s"] = "nan"  # (the baseline has no watch)
    assert score(results, MANIFEST)[("cae", "all")]["longest_no_progress"] == pytest.approx(80.2)
    assert "| 2.00 | 2.00 | - | 80 |" in suite_table(results, MANIFEST)


def test_a_declaration_is_timed_against_the_frontier_explorers_on_its_world():
    results = [trial("sealed_room_0", "frontier", "unreachable", 30.0, time=50.0),
               trial("sealed_room_0", "frontier", "unreachable", 30.0, time=70.0),
               trial("sealed_room_0", "frontier", "timeout", 300.0, time=600.0),  # not one
               trial("sealed_room_0", "cae", "unreachable", 40.0, time=90.0),
               trial("sealed_room_0", "cae", "unreachable", 40.0, time=60.0),
               trial("sealed_room_0", "cae", "timeout", 40.0, time=600.0)]  # not declared
    table = score(results, MANIFEST)
    assert table[("cae", "all")]["worst_declare_ratio"] == pytest.approx(1.5)  # 90 s / 60 s
    assert table[("frontier", "all")]["worst_declare_ratio"] == pytest.approx(70 / 60)
    assert "| 1.50 |" in suite_table(results, MANIFEST)


def test_a_world_outside_the_suite_is_named():
    with pytest.raises(ValueError, match="not in the suite's manifest: office"):
        score([trial("office", "cae", "reached", 3.0)], MANIFEST)


def test_the_shipped_suite_is_what_the_generator_and_the_check_give(repo):
    import csv
    import math

    import yaml

    from cae_explore.planning.dijkstra import shortest_path
    from cae_explore.sim import load_world
    from cae_explore.sim.traps import trap_world
    suite = repo / "worlds" / "suite"
    with open(suite / "suite.csv", newline="") as f:
        manifest = list(csv.DictReader(f))
    assert len(manifest) >= 30
    for row in manifest:
        world = load_world(suite / f"{row['world']}.yaml")
        _, length = shortest_path(world, world.start[:2], world.goal)
        assert int(row["reachable"]) == math.isfinite(length), row["world"]
        if row["source"] == "traps":
            kind, seed = row["world"].rsplit("_", 1)
            shipped = yaml.safe_load((suite / f"{row['world']}.yaml").read_text())
            assert shipped == yaml.safe_load(yaml.safe_dump(trap_world(kind, int(seed))))


def test_a_small_part_of_the_suite_runs_through_bench(repo, tmp_path):
    pytest.importorskip("ray")
    import csv

    from cae_explore import cli
    suite = repo / "worlds" / "suite"
    worlds = [str(suite / "u_trap_0.yaml"), str(suite / "sealed_room_0.yaml")]
    assert cli.main(["bench", *worlds, "--methods", "cae", "--trials", "1", "--controller",
                     "simple", "--time-limit", "60", "--workers", "2",
                     "--out", str(tmp_path)]) == 0
    with open(tmp_path / "results.csv", newline="") as f:
        results = list(csv.DictReader(f))
    with open(suite / "suite.csv", newline="") as f:
        manifest = list(csv.DictReader(f))
    cae = score(results, manifest)[("cae", "all")]
    assert (cae["reached"], cae["reachable"], cae["unreachable"]) == (1, 1, 1)
    sealed = next(r for r in results if r["world"] == "sealed_room_0")
    assert cae["declared"] == (sealed["outcome"] == "unreachable")
    assert cae["timeouts"] == (sealed["outcome"] == "timeout")


def test_the_declaration_is_timed_against_the_reachable_part_explored():
    from cae_explore.analysis.suite import declaration_bound
    t = np.arange(0.0, 60.1, 0.5)
    area = np.minimum(100.0, 5.0 * t)  # all known at 20 s, 95 % at 19 s
    declared, explored, ratio = declaration_bound(np.column_stack([t, area]))
    assert (declared, explored) == (60.0, 19.0) and ratio == pytest.approx(60.0 / 19.0)
    assert declaration_bound(np.column_stack([t, area]), share=1.0)[1] == 20.0
    with pytest.raises(ValueError, match="share"):
        declaration_bound(np.column_stack([t, area]), share=0.0)
    with pytest.raises(ValueError, match="no status"):
        declaration_bound(np.zeros((0, 2)))
