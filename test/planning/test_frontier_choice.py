"""Which frontier the planner chooses: by its path length plus its distance to the goal
over the built map (walls seen so far in the way, unknown cells passable), and, on a
re-plan, the frontier being followed unless another is clearly cheaper (``keep_ratio``).

The maps: a known free hall (y 0-4 m) under a wall at y = 4 m, unknown beyond it.
"""
from dataclasses import replace

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.mapping import GridParams, OccupancyGrid
from cae_explore.planning.frontier import FrontierParams, plan_to_frontier


def hall(wall_x=(0.0, 8.0), pocket=None):
    """10 m x 10 m at 0.1 m: the hall known free, the wall over ``wall_x`` known; an
    unknown ``pocket`` (x0, x1, y0, y1) in the hall (a patch no ray crossed)."""
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(0.0, 0.0), size=(10.0, 10.0))
    free = np.zeros((100, 100), bool)
    free[0:40, :] = True
    walls = np.zeros_like(free)
    walls[40, int(wall_x[0] * 10):int(wall_x[1] * 10)] = True
    walls[0, :] = walls[0:40, 0] = walls[0:40, 99] = True  # the hall's other sides
    free &= ~walls
    known = free | walls
    if pocket is not None:
        x0, x1, y0, y1 = (int(round(v * 10)) for v in pocket)
        free[y0:y1, x0:x1] = known[y0:y1, x0:x1] = False
    grid.logodds[free] = -5.0
    grid.logodds[walls] = 5.0
    grid.observed[known] = True
    grid._data = None
    return grid


def test_a_patch_by_the_goals_wall_loses_to_the_way_round_it():
    """The unknown patch under the wall is 2.7 m from the goal in a straight line, but
    9 m round the wall's end: the frontier at the wall's end is taken."""
    grid = hall(pocket=(3.7, 4.3, 3.0, 3.6))
    robot, goal = np.array([7.0, 1.0]), np.array([4.0, 6.0])
    path = plan_to_frontier(grid, robot, goal, FrontierParams())
    assert path is not None and path[-1][0] > 7.9  # past the wall's end
    straight = plan_to_frontier(grid, robot, goal, FrontierParams(goal_distance="straight"))
    assert abs(straight[-1][0] - 4.0) < 0.5 and straight[-1][1] < 3.7  # the patch


def test_a_re_plan_keeps_the_frontier_followed_unless_another_is_clearly_cheaper():
    """The wall open at both ends (x 0-2 and 8-10 m), the goal north of its middle, the
    robot a little east of the middle: the east end is cheaper by a little."""
    grid = hall(wall_x=(2.0, 8.0))
    robot, goal = np.array([5.6, 1.0]), np.array([5.0, 8.0])
    params = FrontierParams()
    first = plan_to_frontier(grid, robot, goal, params)
    assert first[-1][0] > 6.0  # the east end
    west = np.array([1.5, 3.9])
    kept = plan_to_frontier(grid, robot, goal, params, following=west)
    assert kept[-1][0] < 3.5  # still the west end, followed
    assert plan_to_frontier(grid, robot, goal, replace(params, keep_ratio=1.0),
                            following=west)[-1][0] > 6.0
    # With the robot under the east end, the east end is clearly cheaper: left for it.
    assert plan_to_frontier(grid, np.array([8.5, 1.0]), goal, params,
                            following=west)[-1][0] > 6.0


def test_the_frontier_choice_parameters_are_checked():
    with pytest.raises(ParameterError, match="goal_distance"):
        FrontierParams(goal_distance="geodesic")
    for bad in (0.0, 1.5):
        with pytest.raises(ParameterError, match="keep_ratio"):
            FrontierParams(keep_ratio=bad)
