"""The Dijkstra baseline: shortest paths on the inflated full map, and following them."""

import numpy as np

from cae_explore.planning.dijkstra import DijkstraParams, shortest_path
from cae_explore.runner import run_trial
from cae_explore.sim import build_world, load_world

from repo_paths import REPO


def test_open_room_path_is_the_straight_line():
    world = build_world({"walls": [[[-5, -5], [5, -5], [5, 5], [-5, 5], [-5, -5]]],
                         "start": [-3, 0, 0]}, "room.yaml", ".")
    path, length = shortest_path(world, np.array([-3.0, 0.0]), np.array([3.0, 0.0]))
    assert abs(length - 6.0) < 0.15  # within a cell of the straight line
    assert np.all(np.abs(path[:, 1]) < 0.1)


def test_path_keeps_clear_of_walls_and_goes_round_the_trap():
    world = load_world(REPO / "test" / "data" / "u_trap.yaml")
    params = DijkstraParams()
    path, length = shortest_path(world, np.array(world.start[:2]), np.array(world.goal), params)
    assert 9.0 < length < 12.0  # straight line 8 m, the U forces a detour round its end
    assert world.clearance(path).min() > params.robot_radius + params.inflation - 0.01


def test_sealed_goal_has_no_path():
    world = load_world(REPO / "test" / "data" / "sealed_room.yaml")
    path, length = shortest_path(world, np.array(world.start[:2]), np.array(world.goal))
    assert path is None and length == float("inf")


def test_follower_reaches_the_goal_through_the_runner():
    result, agent, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="dijkstra",
                                 time_limit=120)
    assert result.outcome == "reached" and result.collisions == 0
    assert result.candidates == 0 and result.distance_m < agent.path_length + 0.5


def test_the_car_park_goal_is_reachable_only_through_the_plant_room_door():
    from cae_explore.planning.dijkstra import shortest_path
    from cae_explore.sim import load_world
    world = load_world(REPO / "worlds" / "car_park.yaml")
    path, length = shortest_path(world, np.array(world.start[:2]), np.array(world.goal))
    assert path is not None
    # In through the door (x 42.4-43.6 at y = 30): the path passes north of the room.
    assert path[:, 1].max() > 30.0
    assert np.hypot(*(world.goal - np.array(world.start[:2]))) < length < 60.0


def test_the_path_swings_wide_round_wall_tips_where_there_is_room():
    world = load_world(REPO / "worlds" / "suite" / "maze_0.yaml")
    start, goal = np.array(world.start[:2]), np.array(world.goal)
    shortest, short_length = shortest_path(world, start, goal, DijkstraParams(clearance_weight=0))
    wide, wide_length = shortest_path(world, start, goal)
    assert short_length < wide_length < 1.2 * short_length
    # the shortest way grazes each wall tip at the inflation edge; the baseline's keeps off
    assert np.percentile(world.clearance(wide), 10) > np.percentile(world.clearance(shortest),
                                                                   10) + 0.1


def test_the_follower_drives_a_maze_with_the_shipped_policy():
    # (Following the shortest way, which grazes the wall tips, the policy and the safety
    # layer stopped 0.23 m from the second wall's tip and sat there.)
    result, _, _ = run_trial(REPO / "worlds" / "suite" / "maze_0.yaml", method="dijkstra",
                             policy=str(REPO / "models" / "pretrained.npz"), time_limit=200)
    assert result.outcome == "reached" and result.collisions == 0
