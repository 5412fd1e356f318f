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
