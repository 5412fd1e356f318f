"""Pedestrians stay out of walls and apart, walk at people's speeds, react or ignore."""
from itertools import combinations

import numpy as np
import pytest

from cae_explore.sim import Simulator, build_world, load_world

from repo_paths import REPO


@pytest.mark.parametrize("name", ["cafeteria", "car_park", "env2"])
def test_pedestrians_stay_out_of_walls_and_apart(name):
    world = load_world(REPO / "worlds" / f"{name}.yaml")
    sim = Simulator(world)
    sim.reset(seed=2)
    for _ in range(300):  # 30 s
        result = sim.step(0.0, 0.0, 0.1, scan=False)
        peds = result.pedestrians
        clearance = sim.world.clearance(peds[:, :2], reach=1.0)
        assert np.all(clearance >= peds[:, 4] - 1e-6), "a pedestrian is inside a wall"
        for i, j in combinations(range(len(peds)), 2):
            gap = np.hypot(*(peds[i, :2] - peds[j, :2])) - peds[i, 4] - peds[j, 4]
            assert gap >= -1e-6, "two pedestrians overlap"
        speeds = np.hypot(peds[:, 2], peds[:, 3])
        assert np.all(speeds <= 1.5 + 1e-9)


def test_waypoint_walker_reaches_its_waypoints():
    doc = {"start": [0, -3, 0], "walls": [[[-6, -6], [6, -6], [6, 6], [-6, 6], [-6, -6]]],
           "pedestrians": [{"start": [-4, 0], "waypoints": [[4, 0], [-4, 0]],
                            "mode": "pingpong", "speed": 1.0}]}
    sim = Simulator(build_world(doc, "t.yaml", "."))
    sim.reset(seed=0)
    xs = [sim.step(0, 0, 0.1, scan=False).pedestrians[0, 0] for _ in range(200)]
    assert max(xs) > 3.6 and min(xs[100:]) < -3.6  # went there and came back
    speeds = [np.hypot(*sim.step(0, 0, 0.1, scan=False).pedestrians[0, 2:4]) for _ in range(5)]
    assert 0.5 <= np.median(speeds) <= 1.5


def _closest_approach(reacts):
    doc = {"start": [0, 0, 0], "walls": [[[-6, -3], [6, -3], [6, 3], [-6, 3], [-6, -3]]],
           "pedestrians": [{"start": [4, 0.05], "waypoints": [[-4, 0.05]], "speed": 1.0,
                            "reacts_to_robot": reacts}]}
    sim = Simulator(build_world(doc, "t.yaml", "."))
    sim.reset(seed=0)
    closest, hit = np.inf, None
    for _ in range(80):
        result = sim.step(0, 0, 0.1, scan=False)
        closest = min(closest, np.hypot(*result.pedestrians[0, :2]) - 0.25 - 0.177)
        hit = hit or result.collision
    return closest, hit


def test_pedestrians_react_to_the_robot_or_ignore_it():
    closest, hit = _closest_approach(reacts=True)
    assert hit is None and closest > 0.05
    closest, hit = _closest_approach(reacts=False)
    assert hit is not None and hit.kind == "pedestrian"


def _corridor_meeting(seed, offset, speed, robot_y):
    """A reacting walker meets the standing robot head-on in a 2 m corridor: ``passed``,
    ``hit`` (a contact) or ``stuck`` (not past the robot within 30 s)."""
    doc = {"start": [0, robot_y, 0], "walls": [[[-8, -1], [8, -1], [8, 1], [-8, 1], [-8, -1]]],
           "pedestrians": [{"start": [6, offset], "waypoints": [[-6, offset]], "speed": speed,
                            "reacts_to_robot": True}],
           "pedestrian_jitter": {"speed": 0.2, "start": 0.5}}
    sim = Simulator(build_world(doc, "t.yaml", "."))
    sim.reset(seed=seed)
    for _ in range(300):
        result = sim.step(0, 0, 0.1, scan=False)
        if result.collision is not None:
            return "hit"
        if result.pedestrians[0, 0] < -1.5:
            return "passed"
    return "stuck"


def test_a_reacting_walker_passes_a_standing_robot_in_a_corridor():
    # 100 seeds: the walker's start, lateral offset and speed (0.7-1.5 m/s, jittered) vary,
    # and the robot stands in the middle or off to one side.
    rng = np.random.default_rng(0)
    outcomes = [_corridor_meeting(seed, float(rng.uniform(-0.3, 0.3)),
                                  float(rng.uniform(0.7, 1.5)), float(rng.choice([-0.4, 0, 0.4])))
                for seed in range(100)]
    assert outcomes.count("passed") == 100, {k: outcomes.count(k) for k in set(outcomes)}


def test_jitter_varies_a_fixed_scene_by_seed_within_its_bounds():
    world = load_world(REPO / "worlds" / "env1.yaml")
    walker = world.pedestrians[0]
    starts, speeds = [], []
    sim = Simulator(world)
    for seed in range(30):
        sim.reset(seed=seed)
        starts.append(sim.crowd.pos[0].copy())
        speeds.append(sim.crowd.speed[0])
    starts, speeds = np.array(starts), np.array(speeds)
    # Along the first leg (toward x = 1) by at most 1 m, speed within +-20%.
    assert np.allclose(starts[:, 1], walker.start[1])
    assert np.all(starts[:, 0] <= walker.start[0]) and np.all(starts[:, 0] >= walker.start[0] - 1)
    assert np.all(np.abs(speeds / walker.speed - 1) <= 0.2 + 1e-12)
    assert starts[:, 0].std() > 0.1 and speeds.std() > 0.02
    sim.reset(seed=3)
    again = sim.crowd.pos[0].copy()
    sim.reset(seed=3)
    assert np.array_equal(again, sim.crowd.pos[0])


def test_generated_crossers_ignore_the_robot_and_cross_its_way():
    sim = Simulator(load_world(REPO / "worlds" / "train_dynamic.yaml"))
    crossing = total = 0
    for seed in range(20):
        sim.reset(seed=seed)
        (sx, sy, _), (gx, gy) = sim.world.start, sim.goal
        crossers = [(i, s) for i, s in enumerate(sim.crowd.specs) if not s.reacts_to_robot]
        assert len(crossers) <= 2
        for i, spec in crossers:
            at_end = min(np.hypot(*(sim.crowd.pos[i] - w)) for w in spec.waypoints) < 1e-9
            assert np.hypot(*(sim.crowd.pos[i] - [sx, sy])) >= 1.5 or at_end
            a, b = spec.waypoints
            total += 1
            # Does its line meet the start-goal segment (or run along it, head-on)?
            d = np.array([gx - sx, gy - sy])
            normal = np.array([-d[1], d[0]]) / np.hypot(*d)
            side_a, side_b = (a - [sx, sy]) @ normal, (b - [sx, sy]) @ normal
            crossing += side_a * side_b <= 1e-9 or max(abs(side_a), abs(side_b)) < 0.5
    # Clamping to the arena may pull a line off the robot's way; most still cross it.
    assert total >= 10 and crossing >= 0.8 * total


def test_pedestrians_starting_on_the_same_spot_are_pushed_apart():
    doc = {"start": [0, -3, 0], "walls": [[[-6, -6], [6, -6], [6, 6], [-6, 6], [-6, -6]]],
           "pedestrians": [{"start": [1, 2], "waypoints": [[1, 2]], "speed": 1.0},
                           {"start": [1, 2], "waypoints": [[1, 2]], "speed": 1.0}]}
    sim = Simulator(build_world(doc, "t.yaml", "."))
    sim.reset(seed=0)
    peds = sim.step(0, 0, 0.1, scan=False).pedestrians
    gap = np.hypot(*(peds[0, :2] - peds[1, :2])) - peds[0, 4] - peds[1, 4]
    assert gap >= -1e-6
    assert peds[1, 0] > peds[0, 0]  # the higher index to +x
