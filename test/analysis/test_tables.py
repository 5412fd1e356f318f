"""Benchmark rows and tables."""
from cae_explore.analysis.tables import read_results, world_tables, write_results

ROW = dict(world="w", method="cae", seed=0, outcome="reached", reached=1, time_s=10.0,
           distance_m=5.0, candidates=30, map_area_m2=100.0, collisions=0, min_clearance_m=0.2,
           wall_s=1.0)


def test_rows_round_trip_and_table(tmp_path):
    rows = [ROW, dict(ROW, seed=1, outcome="timeout", reached=0, time_s=99.0, distance_m=50.0,
                      candidates=90)]
    write_results(rows, tmp_path / "r.csv")
    back = read_results(tmp_path / "r.csv")
    assert [r["outcome"] for r in back] == ["reached", "timeout"]
    table = world_tables(back)
    # Time and distance over the successful trial; candidates over both.
    assert "| cae | 2 | 1/2 | 10.0 | 5.0 | 60 | 100 | 0 |" in table


def test_paper_targets_say_met_or_missed():
    from cae_explore.analysis.tables import paper_targets

    def row(world, method, seed, reached, time_s, distance, candidates):
        return {"world": world, "method": method, "seed": seed, "reached": reached,
                "time_s": time_s, "distance_m": distance, "candidates": candidates}
    rows = [row("cafeteria", "cae", 0, 1, 80, 40, 400), row("cafeteria", "cae", 1, 1, 100, 44, 600),
            row("cafeteria", "gdae", 0, 1, 70, 35, 4000), row("cafeteria", "dijkstra", 0, 1, 60, 30, 0),
            row("corridor", "cae", 0, 0, 600, 90, 3000), row("corridor", "gdae", 0, 1, 130, 57, 2000)]
    text = paper_targets(rows)
    assert "| cafeteria | CAE reaches the goal in every trial | 2/2 | met |" in text
    assert "| cafeteria | CAE mean distance <= 1.3 x Dijkstra's | 1.40 x | MISSED |" in text
    assert "| cafeteria | CAE candidates < GDAE's | 500 vs 4000 | met |" in text
    assert "| cafeteria | CAE mean time <= GDAE's | 90.0 s vs 70.0 s | MISSED |" in text
    assert "| corridor | CAE reaches the goal in every trial | 0/1 | MISSED |" in text
    assert "| corridor | CAE mean distance <= 1.3 x Dijkstra's | no Dijkstra run reached | n/a |" \
        in text
