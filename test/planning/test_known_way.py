"""With the goal's cell known free and a way to it over the known free cells no longer
than ``known_way_ratio`` x the map distance, CAE drives that way instead of choosing among
its candidates; with the goal in unknown space, or the ratio 0, it chooses as before.

The map: the L-bend corridor of the frontier tests (y 1-3 m, then north at x 6-8 m), the
goal in the bend's known part, one candidate open back down the corridor.
"""
import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.planning import Explorer, ExplorerParams

from test_frontier_commitment import l_bend_grid

ROBOT = np.array([3.0, 2.0])


def selecting(goal, **params):
    explorer = Explorer(np.asarray(goal, np.float64), ExplorerParams(**params))
    explorer.grid = l_bend_grid()
    explorer.trajectory = [(0.0, 1.5, 2.0), (5.0, *ROBOT)]
    explorer.store.add([[1.0, 2.0]], 0, 0.0)
    explorer.state = "select"
    explorer._select(10.0, ROBOT, goal_in_sight=False)
    return explorer


def test_a_goal_on_known_free_cells_is_driven_to_over_them():
    explorer = selecting([7.0, 5.0])
    assert explorer.state == "frontier" and explorer._path_to_goal
    path = explorer.frontier_path
    assert np.hypot(*(path[0] - ROBOT)) < 0.3
    assert np.hypot(*(path[-1] - explorer.goal)) <= 0.5 * explorer.params.goal_tolerance
    assert np.all(path[:, 1] < 6.0)  # round the bend, on known cells


@pytest.mark.parametrize("goal, params", [([7.0, 20.0], {}),  # beyond the map: unknown
                                          ([7.0, 5.0], {"known_way_ratio": 0.0})])
def test_otherwise_the_candidates_and_frontiers_are_weighed_as_before(goal, params):
    explorer = selecting(goal, **params)
    assert not explorer._path_to_goal


def test_the_ratio_is_checked():
    with pytest.raises(ParameterError, match="known_way_ratio"):
        ExplorerParams(known_way_ratio=-1.0)
