"""The occupancy grid: cell values after known rays, growth, known area, PGM/YAML round trip."""
import math

import numpy as np
import pytest

from cae_explore.errors import CaeError
from cae_explore.mapping import GridParams, MapBoundsError, MapFileError, OccupancyGrid
from cae_explore.perception import check_scan
from cae_explore.planning import Explorer, ExplorerParams


def test_one_ray_marks_free_cells_and_the_hit():
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(-1, -1), size=(4, 2))
    # One hit 2.05 m straight ahead of a robot at (0.05, 0.05).
    grid.update((0.05, 0.05, 0.0), [[2.0, 0.0]], [])
    values = grid.value_at([[x + 0.05, 0.05] for x in np.arange(0.0, 2.0, 0.1)] + [[2.05, 0.05]])
    assert values[-1] == 100 or grid.logodds[10, 30] > 0  # the hit cell (ix 30, iy 10)
    assert grid.logodds[10, 30] == pytest.approx(grid.params.hit_logodds)
    crossed = grid.logodds[10, 10:30]
    assert np.allclose(crossed, grid.params.free_logodds)  # once each, though sampled twice
    assert grid.logodds[12, 20] == 0 and not grid.observed[12, 20]  # off the ray: unknown


def test_repeated_scans_decide_cells_and_open_beams_clear_without_marking():
    grid = OccupancyGrid(GridParams(resolution=0.1, max_clear_range=3.0), origin=(-5, -5),
                         size=(10, 10))
    for _ in range(3):
        grid.update((0.0, 0.0, 0.0), [[2.0, 0.0]], [math.pi / 2])
    data = grid.to_msg_data()
    assert grid.value_at([[2.01, 0.01]])[0] == 100
    assert grid.value_at([[1.0, 0.01]])[0] == 0
    assert grid.value_at([[0.01, 2.5]])[0] == 0       # cleared by the open beam
    assert (data == 100).sum() == 1                   # an open beam marks nothing
    assert grid.value_at([[0.01, 3.5]])[0] == -1      # beyond max_clear_range


def test_an_open_beam_clears_no_farther_than_the_laser_reaches():
    # A URG-04LX (5.6 m) sees nothing of a wall 6 m away: the cells there and beyond stay
    # unknown (cleared to 8 m, they had opened the map through the walls of a hall).
    grid = OccupancyGrid(GridParams(resolution=0.1, max_clear_range=8.0), origin=(-10, -10),
                         size=(20, 20))
    for _ in range(3):
        grid.update((0.0, 0.0, 0.0), [], [0.0], open_range=5.6)
    assert grid.value_at([[5.0, 0.01]])[0] == 0       # within the laser's range: free
    assert grid.value_at([[6.5, 0.01]])[0] == -1      # beyond it: unknown
    for _ in range(3):
        grid.update((0.0, 0.0, 0.0), [], [math.pi / 2])  # without open_range: max_clear_range
    assert grid.value_at([[0.01, 7.5]])[0] == 0


def test_hits_beyond_the_clearing_range_are_not_marked():
    """What a scan marks, a later scan from there can clear: a person seen 5 m away once
    is not an obstacle for good once they have left (the ray then ends on the wall)."""
    grid = OccupancyGrid(GridParams(resolution=0.1, max_clear_range=4.0), origin=(-5, -5),
                         size=(15, 10))
    grid.update((0.0, 0.0, 0.0), [[5.0, 0.0], [3.0, 1.0]], [])
    assert grid.logodds[50, 100] == 0 and not grid.observed[50, 100]  # 5 m: not marked
    p = grid.params
    assert grid.logodds[60, 80] == pytest.approx(p.hit_logodds)   # (3, 1), 3.2 m: marked
    assert grid.logodds[50, 85] == pytest.approx(p.free_logodds)  # on the 5 m ray: cleared
    assert grid.logodds[50, 95] == 0                             # past 4 m: untouched


def test_one_scan_of_a_round_room_clears_its_floor_and_marks_its_wall():
    """Thinned rays (1.5 cells apart at max_clear_range) still clear nearly every cell a
    1081-beam scan sweeps, and every hit is marked."""
    grid = OccupancyGrid(GridParams(resolution=0.1, max_clear_range=8.0), origin=(-7, -7),
                         size=(14, 14))
    fov = math.radians(270)
    angles = -fov / 2 + fov * np.arange(1081) / 1080
    grid.update((0.0, 0.0, 0.0), np.stack([5.0 * np.cos(angles), 5.0 * np.sin(angles)], 1), [])
    ix, iy = np.meshgrid(np.arange(140), np.arange(140))
    cx, cy = -7 + 0.1 * (ix + 0.5), -7 + 0.1 * (iy + 0.5)
    r, a = np.hypot(cx, cy), np.arctan2(cy, cx)
    inside_fov = np.abs(a) < math.radians(134)
    assert np.mean(grid.logodds[(r > 0.3) & (r < 4.0) & inside_fov] < 0) > 0.98
    assert np.mean(grid.logodds[(r > 4.0) & (r < 4.8) & inside_fov] < 0) > 0.95
    wall = (np.abs(r - 5.0) < 0.03) & (np.abs(a) < math.radians(130))
    assert np.all(grid.logodds[wall] > 0)


def test_grid_grows_and_keeps_what_it_knew():
    grid = OccupancyGrid(GridParams(resolution=0.1, grow_margin=1.0), origin=(0, 0), size=(2, 2))
    grid.update((1.0, 1.0, 0.0), [[0.5, 0.0]], [])
    before = grid.known_area()
    grid.update((1.0, 1.0, 0.0), [[-5.0, 0.0]], [])
    assert grid.origin[0] < -3.9 and grid.value_at([[1.55, 1.05]])[0] != -1
    assert grid.known_area() > before


def test_grid_growth_is_bounded_and_a_runaway_run_ends_map_limit():
    grid = OccupancyGrid(GridParams(grow_margin=1.0, max_size=30.0), origin=(0, 0), size=(2, 2))
    grid.update((1.0, 1.0, 0.0), [[0.5, 0.0]], [])
    grid.update((20.0, 1.0, 0.0), [[0.5, 0.0]], [])  # 29.6 m: still fits
    with pytest.raises(MapBoundsError, match=r"map.max_size 30 m"):
        grid.update((40.0, 1.0, 0.0), [[0.5, 0.0]], [])
    params = ExplorerParams(grid=GridParams(max_size=30.0))
    explorer = Explorer(np.array([1000.0, 0.0]), params)
    scan = check_scan(-math.pi / 2, math.pi / 180, 0.05, 5.6, np.full(181, 3.0))
    explorer.update(0.0, (0.0, 0.0, 0.0), scan)
    explorer.update(0.1, (0.0, 0.0, 0.0), scan)  # the selection's scan, left out of the map
    decision = explorer.update(0.2, (60.0, 0.0, 0.0), scan)
    assert (decision.state, decision.outcome) == ("done", "map_limit")
    with pytest.raises(CaeError, match="max_size"):
        GridParams(max_size=0.0)


def test_known_area_counts_free_and_occupied_cells():
    grid = OccupancyGrid(GridParams(resolution=0.5), origin=(0, 0), size=(5, 5))
    grid.logodds[0, 0:3] = -2.0
    grid.logodds[1, 0] = 2.0
    grid.observed[0, 0:3] = True
    grid.observed[1, 0] = True
    assert grid.known_area() == pytest.approx(4 * 0.25)


def test_pgm_yaml_round_trip(tmp_path):
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(-2, -3), size=(6, 5))
    for yaw in np.linspace(0, 2 * np.pi, 12, endpoint=False):
        grid.update((0.0, 0.0, yaw), [[1.5, 0.3]], [0.5])
    grid.save(tmp_path / "map.yaml")
    assert (tmp_path / "map.pgm").read_bytes().startswith(b"P5")
    back = OccupancyGrid.load(tmp_path / "map.yaml")
    assert np.array_equal(back.to_msg_data(), grid.to_msg_data())
    np.testing.assert_allclose(back.origin, grid.origin)
    assert back.known_area() == pytest.approx(grid.known_area())


def test_bad_map_files_are_named(tmp_path):
    with pytest.raises(MapFileError, match="missing.yaml"):
        OccupancyGrid.load(tmp_path / "missing.yaml")
    (tmp_path / "m.yaml").write_text("image: nope.pgm\nresolution: 0.05\n")
    with pytest.raises(MapFileError, match="nope.pgm"):
        OccupancyGrid.load(tmp_path / "m.yaml")


def test_explorer_map_updates_can_be_throttled_by_motion():
    """map_update_*: a standing robot puts one scan in the map per period, not every scan."""
    import numpy as np

    from cae_explore.perception import check_scan
    from cae_explore.planning import Explorer, ExplorerParams
    ranges = np.full(181, 3.0)
    beams = check_scan(-np.pi / 2, np.pi / 180, 0.05, 5.6, ranges)
    counts = {}
    for period in (0.0, 1.0):
        explorer = Explorer((20.0, 0.0), ExplorerParams(
            map_update_distance=0.25 if period else 0.0, reselect_period=100.0,
            map_update_angle=0.25 if period else 0.0, map_update_period=period))
        calls = []
        update = explorer.grid.update
        explorer.grid.update = lambda *a, **k: (calls.append(1), update(*a, **k))
        for k in range(25):  # 2.4 s standing still at 10 Hz
            explorer.update(k * 0.1, (0.0, 0.0, 0.0), beams)
        explorer.update(2.5, (0.3, 0.0, 0.0), beams)  # moved 0.3 m: due at once
        counts[period] = len(calls)
    assert counts[0.0] == 25  # all but the selection's scan at 0.1 s
    assert counts[1.0] == 4  # t = 0, 1.0, 2.0 s, and the move


def test_the_scans_that_rank_candidates_stay_out_of_the_map():
    """One heavy job per scan: the selection's and the periodic check's updates neither
    match nor map."""
    beams = check_scan(-np.pi / 2, np.pi / 180, 0.05, 5.6, np.full(181, 3.0))
    explorer = Explorer((20.0, 0.0), ExplorerParams(reselect_period=1.0))
    mapped = []
    update = explorer.grid.update
    explorer.grid.update = lambda *a, **k: (mapped.append(a[0]), update(*a, **k))
    times = [0.1 * k for k in range(25)]
    for t in times:
        explorer.update(t, (0.0, 0.0, 0.0), beams)
    assert explorer.state == "drive"
    # Mapped at 0 s, selected at 0.1 s, checked at 1.1 and 2.1 s (the updates left out).
    assert len(mapped) == len(times) - 3
    assert explorer.matcher.matched == len(times) - 4  # (the first scan has no map to match)


def test_a_cells_wall_place_is_set_by_its_first_hits():
    grid = OccupancyGrid(GridParams(resolution=0.1, wall_hits=3), origin=(-5, -5), size=(10, 10))
    for _ in range(3):
        grid.update((0.0, 0.0, 0.0), [[2.02, 0.05]], [])
    for _ in range(10):  # later hits in the same cell, 6 cm off: the wall stays put
        grid.update((0.0, 0.0, 0.0), [[2.08, 0.05]], [])
    iy, ix = np.array([50]), np.array([70])
    assert grid.wall_points(iy, ix)[0] == pytest.approx([2.02, 0.05], abs=1e-5)
    assert grid.hit_count[50, 70] == 3


def test_a_bad_wall_hits_count_is_refused_by_name():
    with pytest.raises(CaeError, match="map.wall_hits"):
        GridParams(wall_hits=0)
