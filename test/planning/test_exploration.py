"""Headless exploration with the simple controller: traps, the corridor, a sealed goal."""

import pytest

from cae_explore.runner import run_trial

from repo_paths import REPO


@pytest.mark.parametrize("method", ["cae", "gdae"])
def test_u_trap_is_escaped(method):
    result, explorer, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method=method,
                                    seed=0, time_limit=300)
    assert result.outcome == "reached", result
    assert result.collisions == 0


def test_the_frontier_explorer_reaches_a_goal_from_frontiers_alone():
    result, explorer, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="frontier",
                                    seed=0, time_limit=300)
    assert result.outcome == "reached", result
    assert result.candidates == 0 and explorer.store.generated == 0


def test_the_frontier_explorer_ends_a_sealed_goal_unreachable():
    result, _, _ = run_trial(REPO / "test" / "data" / "sealed_room.yaml", method="frontier",
                             seed=0, time_limit=300)
    assert result.outcome == "unreachable", result


def test_corridor_goal_is_reached():
    result, explorer, _ = run_trial(REPO / "worlds" / "corridor.yaml", method="cae", seed=0,
                                    time_limit=600)
    assert result.outcome == "reached", result
    # The way round the block by the bypass is about 56 m; with the simple controller the
    # first pass misses the bypass's way down and the frontier fallback brings it back.
    assert 50 < result.distance_m < 160


def test_sealed_goal_ends_unreachable_in_bounded_time():
    result, _, _ = run_trial(REPO / "test" / "data" / "sealed_room.yaml", method="cae", seed=0,
                             time_limit=300)
    assert result.outcome == "unreachable", result
    assert result.time_s < 300


def test_a_sealed_room_in_a_hall_wider_than_the_laser_reaches_ends_unreachable():
    # The hall's walls stand up to 8 m from the robot, beyond the URG-04LX's 5.6 m: the map
    # must not take them for open space (circling the room then lasted to the time limit).
    # (With exact odometry it said so in 157 s; with the drifting default, 390-460 s.)
    result, _, _ = run_trial(REPO / "worlds" / "suite" / "sealed_room_1.yaml", method="cae",
                             seed=0, time_limit=600, policy=REPO / "models" / "pretrained.npz")
    assert result.outcome == "unreachable", result


def test_the_td3_policy_drives_the_explorer_out_of_the_u_trap():
    """The shipped numpy actor as the local controller, as the policy node runs it."""
    result, _, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="cae", seed=0,
                             time_limit=300, policy=REPO / "models" / "pretrained.npz")
    assert result.outcome == "reached", result
    assert result.collisions == 0


def test_frontier_fallback_plans_round_a_corner_on_the_built_map():
    """A map known up to an L-bend: the path to the best frontier goes round the bend."""
    import numpy as np

    from cae_explore.mapping import GridParams, OccupancyGrid
    from cae_explore.planning.frontier import carrot, plan_to_frontier
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(0.0, 0.0), size=(10.0, 10.0))
    data = np.full((100, 100), -1, np.int8)
    data[10:30, 0:80] = 0                 # corridor y 1-3 m, x 0-8 m
    data[30:60, 60:80] = 0                # then north, x 6-8 m, y 3-6 m; unknown beyond
    grid.logodds[data == 0] = -5.0
    grid.observed[data == 0] = True
    walls = np.zeros_like(data, bool)
    walls[9, 0:81] = walls[30, 0:60] = walls[9:61, 80] = walls[30:61, 59] = True
    grid.logodds[walls] = 5.0
    grid.observed[walls] = True
    grid._data = None
    path = plan_to_frontier(grid, np.array([1.0, 2.0]), np.array([7.0, 20.0]))
    assert path is not None
    assert np.hypot(*(path[0] - [1.0, 2.0])) < 0.3
    assert 5.6 < path[-1][0] < 8.4 and path[-1][1] > 5.5     # the frontier at y = 6 m
    assert path[:, 1].max() <= 6.2 and path[:, 0].min() >= 0.0
    assert np.all(np.hypot(*np.diff(path, axis=0).T) < 0.3)  # a connected cell path
    ahead = carrot(path, np.array([1.0, 2.0]), 1.2)
    assert 1.9 < ahead[0] < 2.5 and abs(ahead[1] - 2.0) < 0.5
    # Excluding that frontier leaves none reachable.
    assert plan_to_frontier(grid, np.array([1.0, 2.0]), np.array([7.0, 20.0]),
                            excluded=[path[-1]]) is None


def test_a_person_in_the_only_passage_does_not_close_it_for_good():
    """Scans first see a corridor free, then a person standing in it: planning through
    the once-free cells finds the frontier behind them; a wall never seen free blocks."""
    import math

    import numpy as np

    from cae_explore.mapping import GridParams, OccupancyGrid
    from cae_explore.planning.frontier import FrontierParams, plan_to_frontier

    def scan_from(grid, x, person):
        """A fan of beams along a corridor y in [-1, 1]: walls at y = +-1, open ahead."""
        points, open_angles = [], []
        for a in np.linspace(-1.2, 1.2, 121):
            t_wall = 1.0 / abs(math.sin(a)) if abs(math.sin(a)) > 1e-6 else math.inf
            t_person = math.inf
            if person is not None and math.cos(a) > 0:  # two people side by side, 1.2 m
                t = (person - x) / math.cos(a)
                if abs(t * math.sin(a)) <= 0.6:
                    t_person = t
            t = min(t_wall, t_person)
            if t > 6.0:
                open_angles.append(a)
            else:
                points.append((t * math.cos(a), t * math.sin(a)))
        grid.update((x, 0.0, 0.0), np.array(points), np.array(open_angles))

    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(-2.0, -3.0), size=(20.0, 6.0))
    for _ in range(5):
        scan_from(grid, 0.0, None)     # the corridor seen free to 6 m and beyond
    for _ in range(20):
        scan_from(grid, 0.0, 2.0)      # then people stand 2 m ahead
    assert grid.to_msg_data()[30, 40] == 100  # (2.0, 0.0) is occupied now
    robot, goal = np.array([0.0, 0.0]), np.array([15.0, 0.0])
    strict = FrontierParams(through_vacated=False, min_distance=3.0)
    assert plan_to_frontier(grid, robot, goal, strict) is None
    path = plan_to_frontier(grid, robot, goal, FrontierParams(min_distance=3.0))
    assert path is not None and path[-1][0] > 3.0  # past the people

    # A wall across the corridor, never seen free, keeps it closed.
    wall = OccupancyGrid(GridParams(resolution=0.1), origin=(-2.0, -3.0), size=(20.0, 6.0))
    for _ in range(20):
        scan_from(wall, 0.0, 2.0)
    assert plan_to_frontier(wall, robot, goal, FrontierParams(min_distance=3.0)) is None


def test_frontier_pooling_equals_the_block_reduction():
    """The frontier planner's coarse cells: occupied when any of a block's cells is (>= 50),
    unknown when all are (< 0), the grid padded with unknown to whole blocks."""
    import numpy as np

    from cae_explore.planning.graph import pool_blocks
    rng = np.random.default_rng(0)
    for _ in range(200):
        h, w, f = int(rng.integers(1, 40)), int(rng.integers(1, 40)), int(rng.integers(1, 5))
        data = rng.choice(np.array([-1, 0, 30, 60, 100], np.int8), (h, w))
        padded = np.pad(data, ((0, -h % f), (0, -w % f)), constant_values=-1)
        blocks = padded.reshape(padded.shape[0] // f, f, padded.shape[1] // f, f)
        occupied, unknown, factor = pool_blocks(data, f)
        assert factor == f
        assert np.array_equal(occupied, (blocks >= 50).any(axis=(1, 3)))
        assert np.array_equal(unknown, (blocks < 0).all(axis=(1, 3)))


def test_the_frontier_carrot_round_a_wall_tip_is_one_the_robot_can_drive_straight_to():
    """A path that turns back round a wall's tip: 2 m along it lies behind the tip; with
    the map the carrot is the farthest point the straight way to which keeps the robot's
    radius off the wall."""
    import numpy as np

    from cae_explore.mapping import GridParams, OccupancyGrid
    from cae_explore.planning.frontier import _clear_way, carrot
    grid = OccupancyGrid(GridParams(resolution=0.05), origin=(0.0, 0.0), size=(6.0, 6.0))
    grid.logodds[0:60, 60] = 5.0  # a wall at x = 3.0 m from y = 0 up to its tip at y = 3 m
    grid.observed[0:60, 60] = True
    grid._data = None
    up = np.column_stack([np.full(9, 2.5), np.linspace(2.0, 3.6, 9)])   # up the left side
    down = np.column_stack([np.full(9, 3.5), np.linspace(3.6, 2.0, 9)])  # down the right
    path = np.vstack([up, [[3.0, 3.6]], down])
    robot = np.array([2.5, 3.0])
    plain = carrot(path, robot, 2.0)
    assert plain[0] > 3.0 and not _clear_way(grid, robot, plain, 0.177)  # grazes the tip
    seen = carrot(path, robot, 2.0, grid, 0.177)
    assert _clear_way(grid, robot, seen, 0.177)
    assert seen[0] > 3.0 and seen[1] > plain[1]  # past the tip, not as far down its side
    # With nothing in the way the two agree.
    assert np.allclose(carrot(up, robot, 2.0, grid, 0.177), carrot(up, robot, 2.0))


def test_a_robot_pressed_against_a_wall_tip_gets_a_carrot_it_will_drive_to():
    """0.1 m from the tip (nearer than its radius): the carrot keeps the robot's own
    distance from the wall instead of the radius, and is never nearer than ``least``
    (the policy driver stops within 0.3 m of its local goal)."""
    import numpy as np

    from cae_explore.mapping import GridParams, OccupancyGrid
    from cae_explore.planning.frontier import carrot
    grid = OccupancyGrid(GridParams(resolution=0.05), origin=(0.0, 0.0), size=(6.0, 6.0))
    grid.logodds[0:60, 60] = 5.0  # a wall at x = 3.0 m up to its tip at y = 3 m
    grid.observed[0:60, 60] = True
    grid._data = None
    robot = np.array([2.9, 2.9])  # beside the tip, 0.1 m off the wall's cells
    up = np.column_stack([np.full(6, 2.9), np.linspace(2.9, 3.4, 6)])
    over = np.column_stack([np.linspace(3.0, 3.5, 6), np.full(6, 3.4)])
    down = np.column_stack([np.full(6, 3.5), np.linspace(3.2, 2.2, 6)])
    path = np.vstack([up, over, down])
    point = carrot(path, robot, 1.2, grid, 0.177, least=0.5)
    assert np.hypot(*(point - robot)) >= 0.5
    assert point[1] >= 3.3  # up over the tip, not through it
    # Without ``least`` a short lookahead leaves it within the driver's 0.3 m tolerance.
    assert np.hypot(*(carrot(path, robot, 0.2, grid, 0.177) - robot)) < 0.3


def test_a_policy_that_sees_people_gets_the_trackers_people(tmp_path):
    """The shipped driver widened to see 4 tracked people with zero weights on them drives
    the head-on corridor exactly as the driver does (the runner runs the tracker for it,
    and feeds its people to the observation), with the shield on and off."""
    from dataclasses import replace

    from cae_explore.policy import NumpyActor
    from cae_explore.policy.observation import widen_first_layer
    base = NumpyActor.load(REPO / "models" / "pretrained.npz")
    seeing = replace(base.observation, people=4)
    (w0, b0), *rest = base.layers
    NumpyActor([(widen_first_layer(w0, seeing), b0), *rest], seeing, base.meta).save(
        tmp_path / "seeing.npz")
    for shield in (True, False):
        trials = [run_trial(REPO / "test" / "data" / "head_on.yaml", method="cae", seed=0,
                            policy=model, time_limit=20, shield=shield)[0]
                  for model in (REPO / "models" / "pretrained.npz", tmp_path / "seeing.npz")]
        assert trials[0].outcome == trials[1].outcome
        assert trials[0].distance_m == trials[1].distance_m > 0.0


def test_the_frontier_path_keeps_to_the_middle_of_a_door():
    """A wall across a room with a 1.2 m door at its left end; the frontier lies beyond.
    The shortest way grazes the door's jamb at the inflation edge; the planner's keeps
    farther off it (a path hugging the edge had pressed the robot against a
    maze's wall tip until the way out was given up on)."""
    import dataclasses

    import numpy as np

    from cae_explore.mapping import GridParams, OccupancyGrid
    from cae_explore.planning.frontier import FrontierParams, plan_to_frontier
    grid = OccupancyGrid(GridParams(resolution=0.05), origin=(0.0, 0.0), size=(8.0, 8.0))
    grid.logodds[0:120, :] = -5.0  # known free up to y = 6 m, unknown beyond
    grid.logodds[80, 24:160] = 5.0  # the wall at y = 4 m from x = 1.2 m to the far side
    grid.logodds[0:120, 0] = grid.logodds[0:120, 159] = 5.0  # side walls
    grid.observed[0:120, :] = True
    grid._data = None
    robot, goal = np.array([6.0, 1.0]), np.array([0.6, 7.5])
    params = FrontierParams()
    shortest = plan_to_frontier(grid, robot, goal, dataclasses.replace(params,
                                                                      clearance_weight=0.0))
    wide = plan_to_frontier(grid, robot, goal, params)
    def off_the_jamb(path):  # m, the path's least distance to the wall's tip
        return float(np.hypot(*(path - [1.2, 4.0]).T).min())
    assert off_the_jamb(wide) > off_the_jamb(shortest) + 0.1
    assert off_the_jamb(wide) < 0.6  # (through the door, not elsewhere)
