"""Scan-to-map matching: offsets recovered, corridors held by the prior, refusals counted,
the heading drift learnt, and the explorer's map frame kept on the truth."""
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.frames import compose, inverse, to_local
from cae_explore.mapping import GridParams, OccupancyGrid
from cae_explore.mapping.matching import MatchParams, ScanMatcher, nearest_walls, scan_normals
from cae_explore.perception import check_scan
from cae_explore.planning import Explorer, ExplorerParams
from cae_explore.sim import Simulator, load_world
from cae_explore.sim.world import build_world

from repo_paths import REPO

# A prediction trusted little (as after a long time unmatched): the scan decides.
WEAK_PRIOR = MatchParams(heading_noise=0.5, min_position_noise=0.05)


def room_with_pillar():
    """A 10 x 8 m room with a box off centre: every direction is constrained."""
    doc = {"name": "room", "start": [0.0, 0.0, 0.0], "goal": [3.0, 0.0],
           "walls": [[[-5, -4], [5, -4], [5, 4], [-5, 4], [-5, -4]]],
           "boxes": [{"center": [2.0, 1.5], "size": [1.0, 1.0]}], "robot": {"odometry": "exact"}}
    return build_world(doc, Path("room.yaml"), Path("."))


def corridor():
    """Two parallel walls 2 m apart, 40 m long: nothing fixes the position along them."""
    doc = {"name": "long_corridor", "start": [0.0, 0.0, 0.0], "goal": [10.0, 0.0],
           "walls": [[[-20, -1], [20, -1]], [[-20, 1], [20, 1]]], "robot": {"odometry": "exact"}}
    return build_world(doc, Path("long_corridor.yaml"), Path("."))


def scan_at(world, pose, seed=0):
    """Beams of the simulator's laser from the world pose ``pose``."""
    sim = Simulator(world)
    result = sim.reset(seed=seed, start=pose)
    s, lp = result.scan, sim.laser
    return check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                      s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))


def map_of(beams, pose=(0.0, 0.0, 0.0), scans=3):
    grid = OccupancyGrid(GridParams())
    for _ in range(scans):
        grid.update(pose, beams.points(), beams.angle[beams.open], laser_xy=beams.origin,
                    open_range=beams.range_max)
    return grid


def test_an_offset_prediction_is_moved_back_onto_the_map():
    world = room_with_pillar()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    grid = map_of(beams)
    # A long time since the last match: the prior is weak, the scan decides.
    matcher = ScanMatcher(WEAK_PRIOR)
    for _ in range(3):  # each match from the last one's result, as scans follow each other
        matcher._since = None
        pose = matcher.match((0.08, -0.06, 0.04), beams.points(), grid, time=0.0)
    assert math.hypot(pose[0], pose[1]) < 0.015, pose
    assert abs(pose[2]) < 0.004, pose
    assert matcher.matched == 3 and sum(matcher.refused.values()) == 0


def test_along_a_featureless_corridor_the_prediction_holds_and_across_it_the_walls_do():
    world = corridor()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    grid = map_of(beams)
    matcher = ScanMatcher(WEAK_PRIOR)
    pose = matcher.match((0.3, 0.0, 0.0), beams.points(), grid, time=0.0)
    assert pose[0] == pytest.approx(0.3, abs=0.01)  # nothing says otherwise
    matcher = ScanMatcher(WEAK_PRIOR)
    for _ in range(3):
        matcher._since = None
        pose = matcher.match((0.0, 0.07, 0.0), beams.points(), grid, time=0.0)
    assert abs(pose[1]) < 0.01, pose


def test_refusals_keep_the_prediction_and_are_counted_by_reason():
    world = room_with_pillar()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    matcher = ScanMatcher()
    empty = OccupancyGrid(GridParams())
    assert matcher.match((1.0, 2.0, 0.5), beams.points(), empty, time=0.0) == \
        pytest.approx((1.0, 2.0, 0.5))
    assert matcher.refused["few_points"] == 1 and matcher.correction == (0.0, 0.0, 0.0)
    # A map of another place: the scan does not fit (or the fit is a jump away).
    other = map_of(scan_at(world, (-3.0, -2.5, 2.0)))
    matcher.match((0.0, 0.0, 0.0), beams.points(), other, time=0.1)
    assert matcher.matched == 0
    assert sum(matcher.refused.values()) == 2
    assert matcher.correction == (0.0, 0.0, 0.0)


def test_a_match_that_jumps_is_refused():
    world = room_with_pillar()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    grid = map_of(beams)
    matcher = ScanMatcher(dataclasses.replace(WEAK_PRIOR, max_jump=0.01, max_turn=0.001))
    matcher.match((0.08, -0.06, 0.04), beams.points(), grid, time=0.0)
    assert matcher.refused["jump"] == 1 and matcher.matched == 0


def test_normals_are_fitted_across_a_noisy_wall_and_refused_at_a_corner():
    rng = np.random.default_rng(0)
    x = np.linspace(-1.0, 1.0, 101)
    wall = np.column_stack([x, 2.0 + rng.normal(0.0, 0.01, len(x))])  # y = 2 m, 1 cm noise
    normals, valid = scan_normals(wall, np.arange(len(x)), span=0.3)
    assert valid[10:-10].all() and not valid[:4].any() and not valid[-4:].any()
    assert np.all(np.abs(np.abs(normals[valid, 1]) - 1.0) < 0.02)  # within ~11 deg of +-y
    corner = np.vstack([np.column_stack([np.linspace(1, 0, 11), np.zeros(11)]),
                        np.column_stack([np.zeros(10), np.linspace(0.1, 1, 10)])])
    _, at_corner = scan_normals(corner, [10], span=1.0)
    assert not at_corner[0]


def test_nearest_walls_finds_the_mean_hit_of_the_nearest_occupied_cell():
    grid = OccupancyGrid(GridParams(resolution=0.1), origin=(-5, -5), size=(10, 10))
    for _ in range(2):
        grid.update((0.0, 0.0, 0.0), [[2.03, 0.04], [2.03, 0.06]], [])
    walls, found = nearest_walls(grid, np.array([[2.2, 0.05], [3.5, 3.5]]), radius=0.3)
    assert found.tolist() == [True, False]
    assert walls[0] == pytest.approx([2.03, 0.05], abs=1e-5)  # not the cell's centre 2.05


def test_a_constant_heading_drift_is_learnt():
    world = room_with_pillar()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    grid = map_of(beams)
    matcher = ScanMatcher()
    bias = 0.002  # rad/s, the odometry's heading drifts; the robot stands still
    for step in range(1, 2001):
        t = 0.1 * step
        pose = matcher.match((0.0, 0.0, bias * t), beams.points(), grid, time=t)
    assert matcher.drift == pytest.approx(bias, rel=0.2)
    assert abs(pose[2]) < 0.005  # the map heading stays on the truth (0.4 rad of odometry)


@pytest.mark.parametrize("field, value", [("max_points", 0), ("max_distance", -0.1),
                                          ("range_noise", 0.0), ("drift_noise", 0.0),
                                          ("max_turn", 4.0), ("enabled", 1)])
def test_bad_parameters_are_refused_by_name(field, value):
    with pytest.raises(ParameterError, match=f"matching.{field}"):
        MatchParams(**{field: value})


def test_the_explorer_keeps_its_map_pose_on_the_truth_while_odometry_drifts():
    world = load_world(REPO / "worlds" / "cafeteria.yaml")
    world = dataclasses.replace(world, pedestrians=[],
                                robot={"odom_noise_v": 0.02, "odom_noise_w": 0.03,
                                       "odom_drift_w": 0.003})  # six times the profile's bias
    sim = Simulator(world)
    result = sim.reset(seed=1)
    start = sim.start_pose
    explorers = {m: Explorer(to_local(start, world.goal),
                             ExplorerParams(matching=MatchParams(enabled=m)))
                 for m in (False, True)}
    rng = np.random.default_rng(1)
    errors = {False: [], True: []}
    for step in range(600):
        s, lp = result.scan, sim.laser
        beams = check_scan(s.angle_min, s.angle_increment, s.range_min, s.range_max, s.ranges,
                           s.angle_max, (lp.mount_x, lp.mount_y, lp.mount_yaw))
        odom = (result.odom.x, result.odom.y, result.odom.yaw)
        truth = to_local(start, (result.ground_truth.x, result.ground_truth.y))
        for m, ex in explorers.items():
            ex.update(result.time, odom, beams)
            errors[m].append(math.hypot(*(np.array(ex.pose[:2]) - truth)))
        # Wander: turn on the spot and drive short stretches (clear of walls by the scan).
        ahead = np.min(np.where(np.abs(beams.angle) < 0.4, beams.range, np.inf))
        v = 0.3 if ahead > 1.0 else 0.0
        result = sim.step(v, 0.4 if v == 0.0 else rng.uniform(-0.3, 0.3), 0.1)
        assert result.collision is None
    assert max(errors[True]) < 0.10, max(errors[True])
    assert max(errors[False]) > 2 * max(errors[True])  # odometry alone drifted away
    assert explorers[True].matcher.matched > 500


def test_with_a_slam_node_the_explorer_neither_matches_nor_maps():
    world = room_with_pillar()
    beams = scan_at(world, (0.0, 0.0, 0.0))
    slam_map = map_of(beams)
    explorer = Explorer((3.0, 0.0))
    correction = (0.5, -0.2, 0.1)
    explorer.use_slam(correction, slam_map)
    before = slam_map.logodds.copy()
    explorer.update(0.0, (0.0, 0.0, 0.0), beams)
    assert explorer.grid is slam_map and np.array_equal(slam_map.logodds, before)
    assert explorer.pose == pytest.approx(correction)
    assert explorer.matcher.matched == 0
    assert explorer.to_odom(np.array(explorer.pose[:2])) == pytest.approx([0.0, 0.0], abs=1e-12)


def test_compose_and_inverse_undo_each_other():
    a, b = (1.0, -2.0, 0.7), (0.3, 0.4, -2.0)
    assert compose(compose(a, b), inverse(b)) == pytest.approx(a)
    assert compose(inverse(a), a) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)


def test_a_grid_from_occupancy_values_reads_free_occupied_and_unknown():
    values = np.array([[-1, 0, 100], [10, 50, 65]], np.int8)
    grid = OccupancyGrid.from_values(values, (1.0, 2.0), GridParams(resolution=0.5))
    assert grid.to_msg_data().tolist() == [[-1, 0, 100], [0, -1, 100]]
    assert grid.origin.tolist() == [1.0, 2.0]
