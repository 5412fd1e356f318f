"""Distances over the built map for the selection heuristic (planning/geodesic.py)."""
import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.mapping import GridParams, OccupancyGrid
from cae_explore.planning import CandidateStore, SelectionParams, candidate_costs
from cae_explore.planning.geodesic import distances_to_goal, map_distances


def grid_with_walls(walls):
    """A 10 x 10 m map (0.1 m cells, origin 0, 0), all free but the ``walls`` cells."""
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(0.0, 0.0), size=(10.0, 10.0))
    grid.logodds[:] = -5.0
    grid.logodds[walls] = 5.0
    grid.observed[:] = True
    grid._data = None
    return grid


def test_on_an_open_map_the_map_distance_is_the_straight_one():
    grid = grid_with_walls(np.zeros((100, 100), bool))
    points = np.array([[1.0, 1.0], [8.0, 2.0], [5.0, 9.0]])
    goal = np.array([9.0, 9.0])
    to_goal = distances_to_goal(grid, goal, points, 0.2, 0.25)
    straight = np.hypot(*(points - goal).T)
    # 8-connected cell paths: at most 8 % longer than a straight line, plus a cell or two.
    assert np.all(to_goal >= straight - 0.45) and np.all(to_goal <= 1.09 * straight + 0.45)


def test_a_wall_seen_between_a_candidate_and_the_goal_costs_the_way_round():
    walls = np.zeros((100, 100), bool)
    walls[50, 0:80] = True                     # a wall at y = 5 m from x = 0 to 8 m
    walls[:, 0] = True                         # and the map's west side (unknown beyond)
    grid = grid_with_walls(walls)
    goal, robot = np.array([2.0, 8.0]), np.array([5.0, 2.0])
    points = np.array([[2.0, 4.0], [9.0, 4.0]])
    to_goal = distances_to_goal(grid, goal, points, 0.2, 0.25)
    # (2, 4) is 4 m from the goal in a line but must go round the wall's end at x = 8 m.
    way_round = np.hypot(8.3 - 2.0, 5.0 - 4.0) + np.hypot(8.3 - 2.0, 8.0 - 5.0)
    assert to_goal[0] > 0.95 * way_round
    assert to_goal[1] < to_goal[0]             # the candidate past the wall's end wins
    costs = candidate_costs(SelectionParams(), _store(points), np.arange(2), robot, goal, grid)
    straight = candidate_costs(SelectionParams(distance="straight"), _store(points),
                               np.arange(2), robot, goal, grid)
    assert costs[1] < costs[0] and straight[0] < straight[1]


def test_the_goal_and_points_outside_the_map_are_reached_through_unknown_space():
    grid = grid_with_walls(np.zeros((100, 100), bool))
    goal = np.array([25.0, -7.0])              # far outside the 10 x 10 m map
    to_goal = distances_to_goal(grid, goal, np.array([[5.0, 5.0], [12.0, 5.0]]), 0.2, 0.25)
    straight = np.hypot(*(np.array([[5.0, 5.0], [12.0, 5.0]]) - goal).T)
    assert np.all(np.isfinite(to_goal)) and np.all(to_goal <= 1.09 * straight + 0.45)


def test_a_goal_far_in_unknown_space_gets_the_distances_of_a_raster_that_holds_it():
    from scipy.ndimage import distance_transform_edt
    from scipy.sparse.csgraph import dijkstra
    from cae_explore.planning.graph import grid_graph
    rng = np.random.default_rng(3)
    walls = rng.random((50, 50)) < 0.08     # clutter over a 10 x 10 m map of 0.2 m cells
    grid = OccupancyGrid(GridParams(resolution=0.2), origin=(0.0, 0.0), size=(10.0, 10.0))
    grid.logodds[:] = -5.0
    grid.logodds[walls] = 5.0
    grid.observed[:] = True
    grid._data = None
    goal = np.array([31.1, -13.3])
    points = rng.uniform(0.5, 9.5, (12, 2))
    to_goal = distances_to_goal(grid, goal, points, 0.2, 0.25)
    # The reference: one Dijkstra on a raster grown (with unknown, free cells) to hold the
    # goal, from the goal's cell.
    pad = 120
    occupied = np.pad(walls, pad)
    passable = distance_transform_edt(~occupied) * 0.2 > 0.25
    nx = occupied.shape[1]
    gx, gy = (np.floor(goal / 0.2) + pad).astype(int)
    lengths = dijkstra(grid_graph(passable, 0.2), directed=False, indices=gy * nx + gx)
    ix, iy = (np.floor(points / 0.2) + pad).astype(int).T
    best = lengths[iy * nx + ix]  # (a cell blocked: the least round it)
    around = np.min([lengths[(iy + dy) * nx + ix + dx]
                     for dy in (-1, 0, 1) for dx in (-1, 0, 1)], axis=0)
    best = np.where(np.isfinite(best), best, around)
    reached = np.isfinite(best)
    assert reached.sum() >= 8
    assert np.array_equal(np.isfinite(to_goal), reached)
    assert to_goal[reached] == pytest.approx(best[reached], abs=1e-9)


def test_a_wall_between_the_robot_and_a_candidate_costs_the_way_round_to_it():
    walls = np.zeros((100, 100), bool)
    walls[50, 0:80] = True                     # a wall at y = 5 m from x = 0 to 8 m
    walls[:, 0] = True
    grid = grid_with_walls(walls)
    robot, goal = np.array([5.0, 2.0]), np.array([6.0, 9.0])
    # (3, 6): just behind the wall, 4.5 m from the robot in a line, about 9.9 m round the
    # wall's end; (9, 4): as near in a line and on the robot's side.
    points = np.array([[3.0, 6.0], [9.0, 4.0]])
    straight = candidate_costs(SelectionParams(robot_distance="straight", w_unknown=0.0),
                               _store(points), np.arange(2), robot, goal, grid)
    over_map = candidate_costs(SelectionParams(robot_distance="map", w_unknown=0.0),
                               _store(points), np.arange(2), robot, goal, grid)
    assert straight[0] < straight[1]           # by a straight line the one behind the wall
    assert over_map[1] < over_map[0]           # over the map the one that can be driven to
    way_round = np.hypot(8.3 - 5.0, 5.0 - 2.0) + np.hypot(8.3 - 3.0, 6.0 - 5.0)
    extra = SelectionParams().w_robot * (way_round - np.hypot(2.0, 4.0))
    assert over_map[0] - straight[0] > 0.9 * extra


def test_a_candidate_sealed_off_by_walls_is_unreachable_and_costs_extra():
    walls = np.zeros((100, 100), bool)
    walls[60, 60:91] = walls[90, 60:91] = walls[60:91, 60] = walls[60:91, 90] = True  # a box
    grid = grid_with_walls(walls)
    goal, robot = np.array([1.0, 1.0]), np.array([3.0, 1.0])
    points = np.array([[7.5, 7.5], [3.0, 3.0]])
    to_goal = distances_to_goal(grid, goal, points, 0.2, 0.25)
    assert np.isinf(to_goal[0]) and np.isfinite(to_goal[1])
    params = SelectionParams(w_unknown=0.0)
    costs = candidate_costs(params, _store(points), np.arange(2), robot, goal, grid)
    straight = candidate_costs(SelectionParams(w_unknown=0.0, distance="straight"),
                               _store(points), np.arange(2), robot, goal, grid)
    assert costs[0] == pytest.approx(straight[0] + params.unreachable_cost)


def test_selection_distance_parameters_are_checked():
    with pytest.raises(ParameterError, match="selection.distance"):
        SelectionParams(distance="manhattan")
    with pytest.raises(ParameterError, match="selection.robot_distance"):
        SelectionParams(robot_distance="manhattan")
    with pytest.raises(ParameterError, match="selection.map_cell"):
        SelectionParams(map_cell=0.0)
    with pytest.raises(ParameterError, match="selection.unreachable_cost"):
        SelectionParams(unreachable_cost=-1.0)


def _store(points):
    store = CandidateStore()
    store.add(points, 0, 0.0)
    assert len(store) == len(points)
    return store


def test_distances_from_two_sources_at_once_equal_one_source_at_a_time():
    walls = np.zeros((100, 100), bool)
    walls[50, 0:80] = True
    grid = grid_with_walls(walls)
    points = np.array([[3.0, 6.0], [9.0, 4.0], [1.0, 9.5]])
    sources = np.array([[6.0, 9.0], [5.0, 2.0], [30.0, 40.0]])  # the last off the map
    both = map_distances(grid, sources, points, 0.2, 0.25)
    for k, source in enumerate(sources):
        assert both[k] == pytest.approx(distances_to_goal(grid, source, points, 0.2, 0.25))
