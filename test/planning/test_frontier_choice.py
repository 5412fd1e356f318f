"""Which frontier the planner chooses: by its path length plus its distance to the goal
over the built map (walls seen so far in the way, unknown cells passable); small unknown
patches (the inside of a box) make none.

The maps: a known free hall (y 0-4 m) under a wall at y = 4 m, unknown beyond it.
"""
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
    grid = hall(pocket=(3.4, 4.6, 2.4, 3.4))  # 1.2 m^2
    robot, goal = np.array([7.0, 1.0]), np.array([4.0, 6.0])
    path = plan_to_frontier(grid, robot, goal, FrontierParams())
    assert path is not None and path[-1][0] > 7.9  # past the wall's end
    straight = plan_to_frontier(grid, robot, goal, FrontierParams(goal_distance="straight"))
    assert abs(straight[-1][0] - 4.0) < 1.0 and straight[-1][1] < 3.7  # the patch


def test_a_small_unknown_patch_makes_no_frontier_unless_it_holds_the_goal():
    """A 0.6 m x 0.6 m patch no ray crossed (the inside of a box): no frontier, and with
    the hall's other frontier walled off, none at all; holding the goal, it is one."""
    grid = hall(wall_x=(0.0, 10.0), pocket=(3.7, 4.3, 2.4, 3.0))
    robot = np.array([7.0, 1.0])
    assert plan_to_frontier(grid, robot, np.array([4.0, 8.0]), FrontierParams()) is None
    path = plan_to_frontier(grid, robot, np.array([4.0, 2.7]), FrontierParams())
    assert path is not None and np.hypot(*(path[-1] - [4.0, 2.7])) < 0.8
    assert plan_to_frontier(grid, robot, np.array([4.0, 8.0]),
                            FrontierParams(min_pocket_area=0.0)) is not None


def test_the_frontier_choice_parameters_are_checked():
    with pytest.raises(ParameterError, match="goal_distance"):
        FrontierParams(goal_distance="geodesic")
    with pytest.raises(ParameterError, match="min_pocket_area"):
        FrontierParams(min_pocket_area=-1.0)
