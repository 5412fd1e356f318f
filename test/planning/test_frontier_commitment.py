"""While following a path to a frontier, the explorer weighs the open candidates against
the frontier by the same heuristic, and leaves the frontier only for a clearly cheaper one;
with no frontier left and a candidate open it goes back to the candidates. ``unreachable``
only when the map says so: frontiers given up on are tried again first (up to
``frontier.attempts`` times each), and a goal the map cuts off is declared with candidates
still open. The best candidate and the map's best frontier are weighed by the same
heuristic, and the cheaper is followed.

The map: a corridor known up to an L-bend (y 1-3 m, then north at x 6-8 m, unknown
beyond y 6 m), the goal 14 m beyond the bend, the robot 3 m into the corridor.
"""
import math

import numpy as np
import pytest

from cae_explore.mapping import GridParams, OccupancyGrid
from cae_explore.perception import check_scan
from cae_explore.planning import Explorer, ExplorerParams, SelectionParams
from cae_explore.planning.frontier import plan_to_frontier

ROBOT, GOAL = np.array([3.0, 2.0]), np.array([7.0, 20.0])


def l_bend_grid(closed=False):
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(0.0, 0.0), size=(10.0, 10.0))
    free = np.zeros((100, 100), bool)
    free[10:30, 0:80] = True
    free[30:60, 60:80] = True
    walls = np.zeros_like(free)
    walls[9, 0:81] = walls[30, 0:60] = walls[9:61, 80] = walls[30:61, 59] = True
    walls[10:30, 0] = True  # the corridor's back end
    if closed:  # the bend's far end walled too: no frontier anywhere
        walls[60, 59:81] = True
    grid.logodds[free] = -5.0
    grid.logodds[walls] = 5.0
    grid.observed[free | walls] = True
    grid._data = None
    return grid


def following_a_frontier(candidate_xy, closed=False, params=ExplorerParams()):
    """An explorer following a path to the bend's frontier, one candidate open."""
    explorer = Explorer(GOAL, params)
    explorer.grid = l_bend_grid()
    path = plan_to_frontier(explorer.grid, ROBOT, GOAL, explorer.params.frontier)
    assert path is not None and path[-1][1] > 5.5
    if closed:
        explorer.grid = l_bend_grid(closed=True)
    explorer.state, explorer.frontier_path = "frontier", path
    explorer._frontier_since = explorer._frontier_moved = 0.0
    explorer._frontier_anchor = ROBOT.copy()
    explorer.store.add([candidate_xy], 0, 0.0)
    return explorer


def scan():
    # Corridor walls 1 m either side, 181 beams over the front half.
    angle = np.linspace(-math.pi / 2, math.pi / 2, 181)
    ranges = np.minimum(1.0 / np.maximum(np.abs(np.sin(angle)), 1e-3), 5.0)
    return check_scan(-math.pi / 2, math.pi / 180, 0.05, 5.6, ranges)


def test_a_candidate_back_down_the_corridor_does_not_take_the_robot_off_the_frontier():
    explorer = following_a_frontier([0.6, 2.0])
    decision = explorer.update(10.0, (*ROBOT, 0.0), scan())  # the periodic check is due
    assert decision.state == "frontier" and explorer.state == "frontier"
    assert len(explorer.store.open_indices()) == 1


def test_a_clearly_cheaper_candidate_takes_the_robot_off_the_frontier():
    # Up the bend, 4 m nearer the goal; by the default weights (the robot's way counted in
    # full) no candidate on the frontier's own way is clearly cheaper than it, so with the
    # robot's way counted at half.
    explorer = following_a_frontier([7.0, 10.0], params=ExplorerParams(
        selection=SelectionParams(w_robot=0.5)))
    candidate = int(explorer.store.ids[-1])
    decision = explorer.update(10.0, (*ROBOT, 0.0), scan())
    assert decision.state == "drive" and explorer.waypoint_id == candidate
    assert explorer.frontier_path is None


def test_no_frontier_left_with_a_candidate_open_goes_back_to_the_candidates():
    explorer = following_a_frontier([0.6, 2.0], closed=True)
    explorer._checked_at = 10.0  # no check due: the plan is what finds the frontier gone
    explorer.update(10.0, (*ROBOT, 0.0), scan())
    assert explorer.state == "select" and explorer.outcome is None
    decision = explorer.update(10.1, (*ROBOT, 0.0), scan())
    assert decision.state == "drive" and explorer.outcome is None



def test_frontiers_given_up_on_are_tried_again_before_unreachable_up_to_their_attempts():
    explorer = Explorer(GOAL, ExplorerParams())
    explorer.grid = l_bend_grid()
    fp = explorer.params.frontier
    bend = plan_to_frontier(explorer.grid, ROBOT, GOAL, fp)[-1]
    explorer.state = "frontier"
    t = 0.0
    for attempt in range(1, fp.attempts + 1):
        explorer._give_up_frontier(bend + 0.3 * attempt)  # (it moves as the map grows)
        explorer.frontier_path, start, decision = None, t, None
        while t <= start + fp.give_up_after + 3 * fp.replan_period and explorer.outcome is None:
            decision = explorer._follow_frontier(t, ROBOT)  # (no candidate open)
            t += 0.1
        if attempt < fp.attempts:  # tried again: the path to the bend is followed
            assert explorer.outcome is None and decision.state == "frontier"
            assert explorer._frontier_excluded == [] and explorer.frontier_path is not None
            assert np.hypot(*(explorer.frontier_path[-1] - bend)) < fp.exclusion_radius
    # Given up on ``attempts`` times, the bend stays excluded: now the run ends.
    assert explorer.outcome == "unreachable"
    assert explorer._frontier_failures[0][1] == fp.attempts


def test_a_frontier_reached_is_never_tried_again():
    explorer = Explorer(GOAL, ExplorerParams())
    explorer.grid = l_bend_grid()
    fp = explorer.params.frontier
    explorer._give_up_frontier(plan_to_frontier(explorer.grid, ROBOT, GOAL, fp)[-1],
                               arrived=True)
    assert not explorer._forget_exclusions(0.0, ROBOT)


def selecting_with(candidate_xy, robot=ROBOT + [2.0, 0.0], came_from=None):
    """An explorer at ``robot`` (5 m into the corridor), having come from ``came_from``
    (2.5 m back down the corridor unless given), choosing among the open candidates (only
    ``candidate_xy``) on the L-bend's map (the selection alone: a scan would add
    candidates of its own)."""
    explorer = Explorer(GOAL, ExplorerParams())
    explorer.grid = l_bend_grid()
    came_from = robot - [2.5, 0.0] if came_from is None else np.asarray(came_from)
    explorer.trajectory = [(0.0, *came_from), (5.0, *robot)]
    explorer.store.add([candidate_xy], 0, 0.0)
    explorer.state = "select"
    explorer._select(10.0, robot, goal_in_sight=False)
    return explorer


@pytest.mark.parametrize("came_from", [None, ROBOT + [4.5, 0.0]])
def test_with_only_a_candidate_leading_back_the_frontier_on_the_way_is_followed(came_from):
    """The one open candidate lies 4.4 m back down the corridor, farther from the goal
    than the robot; the bend's frontier leads on: the selection follows the frontier, not
    the candidate, whichever way the robot came."""
    robot = ROBOT + [2.0, 0.0]
    explorer = selecting_with([0.6, 2.0], robot, came_from)
    assert explorer.state == "frontier" and explorer.waypoint_id is None
    assert explorer.frontier_path[-1][1] > 5.5  # up the bend
    assert len(explorer.store.open_indices()) == 1
    decision = explorer._follow_frontier(10.0, robot)
    assert decision.state == "frontier" and decision.waypoint[0] > robot[0]


def test_a_candidate_behind_the_robot_loses_to_a_cheaper_frontier_ahead():
    """The same candidate behind the robot, which came up the corridor: the cheaper
    frontier wins (in a corridor loop the robot had turned back for such a candidate and
    driven the loop's first side twice)."""
    explorer = selecting_with([0.6, 2.0], ROBOT, came_from=ROBOT - [2.5, 0.0])
    assert explorer.state == "frontier" and explorer.frontier_path[-1][1] > 5.5


def test_a_frontier_cheaper_than_a_candidate_on_the_way_is_followed():
    """A candidate in the bend, toward the goal: the bend's open end, nearer the goal,
    costs less by the same heuristic, and is followed."""
    explorer = selecting_with([7.0, 4.0])
    assert explorer.state == "frontier" and explorer.waypoint_id is None
    assert explorer.frontier_path[-1][1] > 5.5


def test_a_candidate_cheaper_than_the_best_frontier_is_taken():
    """A scan's candidate lies out at the laser's reach, beyond the map's frontier (the
    bend's open end), nearer the goal: it costs less, and the robot drives to it."""
    explorer = selecting_with([7.0, 7.0])
    assert explorer.state == "drive" and explorer.frontier_path is None
    assert explorer.waypoint_id == int(explorer.store.ids[-1])


def test_a_goal_the_map_cuts_off_is_unreachable_with_candidates_still_open():
    """The L-bend walled shut: no way over the map reaches the goal, no frontier is left;
    the candidate open in the corridor does not keep the run going."""
    explorer = following_a_frontier([0.6, 2.0], closed=True)
    fp = explorer.params.frontier
    t = 10.0
    while explorer.outcome is None and t < 10.0 + 3 * fp.give_up_after:
        explorer.update(t, (*ROBOT, 0.0), scan())
        t += 0.1
    assert explorer.outcome == "unreachable"
    assert t - 10.0 >= fp.give_up_after
    assert len(explorer.store.open_indices()) >= 1


def test_with_the_goal_cut_off_the_frontier_is_followed_over_a_candidate_on_the_way():
    """When the rankings find no way to the goal over the map (``_sealed_since`` set), no
    candidate can lead there: the selection follows the frontier (round a sealed room the
    candidates had taken the robot round it twice)."""
    explorer = Explorer(GOAL, ExplorerParams())
    explorer.grid = l_bend_grid()
    explorer.trajectory = [(0.0, *(ROBOT - [2.5, 0.0])), (5.0, *ROBOT)]
    explorer.store.add([[7.0, 4.0]], 0, 0.0)  # in the bend: taken when a way is found
    explorer.state, explorer._sealed_since = "select", 5.0
    explorer._select(10.0, ROBOT, goal_in_sight=False)
    assert explorer.state == "frontier" and explorer.waypoint_id is None
    assert explorer.frontier_path[-1][1] > 5.5


def test_a_ranking_that_finds_the_way_again_brings_back_the_candidates():
    """Following the frontier while the goal was cut off, the periodic check ranks the
    candidates for the map's verdict instead of weighing them; once a ranking finds a way
    (the bend's unknown end is open), a clearly cheaper candidate wins as before (with
    the robot's way at half weight, as in the test above)."""
    explorer = following_a_frontier([7.0, 10.0], params=ExplorerParams(
        selection=SelectionParams(w_robot=0.5)))
    explorer._sealed_since = 0.0
    decision = explorer.update(10.0, (*ROBOT, 0.0), scan())  # the check is due
    assert decision.state == "frontier" and explorer.frontier_path is not None
    t = 10.1
    while explorer.state == "frontier" and t < 10.0 + 2 * explorer.params.reselect_period:
        decision = explorer.update(t, (*ROBOT, 0.0), scan())
        t += 0.1
    assert explorer._sealed_since is None
    assert decision.state == "drive" and explorer.frontier_path is None


def corridor_known_to(x_end):
    """A corridor along y 1-3 m, known (free, walled) from x 0 to ``x_end`` m."""
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(0.0, 0.0), size=(60.0, 4.0))
    free = np.zeros((40, 600), bool)
    walls = np.zeros_like(free)
    end = int(x_end * 10)
    free[10:30, 1:end] = True
    walls[9, 0:end] = walls[30, 0:end] = walls[10:30, 0] = True
    grid.logodds[free] = -5.0
    grid.logodds[walls] = 5.0
    grid.observed[free | walls] = True
    grid._data = None
    return grid


def test_a_frontier_moving_on_down_a_corridor_is_never_given_up_as_overdue():
    """The robot drives down a corridor at 0.5 m/s for 100 s (past the 60 s waypoint
    timeout) with the map growing ahead of it: the frontier it follows moves on with the
    map, and is neither reached nor given up on."""
    explorer = Explorer(np.array([58.0, 2.0]), ExplorerParams())
    for k in range(51):
        time = 2.0 * k
        robot = np.array([3.0 + 0.5 * time, 2.0])
        explorer.grid = corridor_known_to(robot[0] + 5.0)
        explorer.state = "frontier"
        decision = explorer._follow_frontier(time, robot)
        assert decision is not None and decision.state == "frontier"
    assert explorer._frontier_excluded == [] and explorer.frontier_path[-1][0] > 50.0
