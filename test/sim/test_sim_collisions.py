"""Collisions: contact and near miss for every pair, stalling, reporting what was hit."""
import math

import numpy as np

from cae_explore.sim import RobotParams, Simulator, build_world
from cae_explore.sim.image_io import write_png

R = RobotParams().radius
TOUCH, MISS = R - 1e-9, R + 1e-6


def make(doc, start=(0.0, 0.0, 0.0), base="."):
    sim = Simulator(build_world(dict(doc, start=list(start)), "t.yaml", base))
    sim.reset(seed=0)
    return sim


def test_wall_segment_contact_and_near_miss():
    sim = make({"walls": [[[2.0, -1.0], [2.0, 1.0]]]})
    assert sim.contact_at(2.0 - TOUCH, 0.3).kind == "wall"
    assert sim.contact_at(2.0 - MISS, 0.3) is None
    # Past the segment's end point, distance is to the end point.
    d = TOUCH / math.sqrt(2)
    assert sim.contact_at(2.0 - d, 1.0 + d).kind == "wall"
    assert sim.contact_at(2.0 - MISS / math.sqrt(2), 1.0 + MISS / math.sqrt(2)) is None


def test_box_contact_near_miss_and_inside():
    sim = make({"boxes": [{"center": [3.0, 0.0], "size": [1.0, 1.0], "yaw": 0.0}]})
    hit = sim.contact_at(2.5 - TOUCH, 0.0)
    assert hit.kind == "polygon" and hit.index == 0
    assert sim.contact_at(2.5 - MISS, 0.0) is None
    assert sim.contact_at(3.0, 0.0).kind == "polygon"  # a large box swallowing the robot


def test_circle_contact_and_near_miss():
    sim = make({"circles": [{"center": [3.0, 0.0], "radius": 0.4}]})
    assert sim.contact_at(3.0 - 0.4 - TOUCH, 0.0).kind == "circle"
    assert sim.contact_at(3.0 - 0.4 - MISS, 0.0) is None


def test_pedestrian_contact_and_near_miss():
    sim = make({"pedestrians": [{"start": [3.0, 0.0], "waypoints": [[3.0, 0.0]], "radius": 0.3}]})
    hit = sim.contact_at(3.0 - 0.3 - TOUCH, 0.0)
    assert hit.kind == "pedestrian" and hit.index == 0
    assert sim.contact_at(3.0 - 0.3 - MISS, 0.0) is None


def test_driving_into_a_standing_pedestrian_stops_at_contact_and_reports_it():
    # A person standing still 3 m ahead: the robot's drive must check the people even
    # though they did not move this step.
    sim = make({"pedestrians": [{"start": [3.0, 0.0], "waypoints": [[3.0, 0.0]], "radius": 0.3,
                                 "reacts_to_robot": False}]})
    for _ in range(100):
        result = sim.step(0.7, 0.0, 0.1)
        if result.collision:
            break
    assert result.collision.kind == "pedestrian" and result.collision.index == 0
    gap = 3.0 - 0.3 - result.ground_truth.x
    assert R < gap < R + 1e-3


def test_nearest_segment_equals_the_vectorised_nearest_exactly():
    """The scalar search the robot's contact test uses gives nearest_on_segments' distance,
    bit for bit, and its index (the first of equals), for any subset of candidates."""
    from cae_explore.sim.geometry import nearest_on_segments, nearest_segment
    rng = np.random.default_rng(7)
    segments = rng.uniform(-3, 3, (30, 4))
    segments[5, 2:] = segments[5, :2]  # a zero-length segment
    segments[6] = segments[7]  # two equal segments: the first wins
    as_list = segments.tolist()
    for _ in range(300):
        x, y = rng.uniform(-4, 4, 2)
        candidates = np.sort(rng.choice(30, int(rng.integers(1, 31)), replace=False))
        d, _, idx = nearest_on_segments(np.array([[x, y]]), segments[candidates])
        assert nearest_segment(x, y, as_list, candidates.tolist()) == (d[0], candidates[idx[0]])
    assert nearest_segment(0.0, 0.0, as_list, []) == (math.inf, -1)


def test_contact_test_agrees_with_a_full_scan_right_at_touching():
    """Points within a few ulps of touching a wall: the contact test (a box filter, then
    the nearest of the few) decides as the exact distance to every wall does."""
    from cae_explore.sim.geometry import nearest_on_segments
    rng = np.random.default_rng(11)
    walls = [[[float(a), float(b)], [float(c), float(d)]]
             for a, b, c, d in rng.uniform(-6, 6, (12, 4))]
    # and axis-aligned ones, whose bounding box is the wall itself
    walls += [[[float(a), float(b)], [float(a), float(c)]] for a, b, c in rng.uniform(-6, 6, (6, 3))]
    walls += [[[float(b), float(a)], [float(c), float(a)]] for a, b, c in rng.uniform(-6, 6, (6, 3))]
    sim = make({"walls": walls}, start=(30.0, 30.0, 0.0))
    segments = sim.world.segments
    for _ in range(2000):
        k, u = int(rng.integers(len(segments))), rng.uniform(0, 1)
        x1, y1, x2, y2 = segments[k]
        length = math.hypot(x2 - x1, y2 - y1)
        nx, ny = -(y2 - y1) / length, (x2 - x1) / length
        off = R + rng.choice([-1, 0, 1]) * rng.integers(0, 4) * 1e-16
        x, y = x1 + u * (x2 - x1) + off * nx, y1 + u * (y2 - y1) + off * ny
        d = nearest_on_segments(np.array([[x, y]]), segments)[0][0]
        assert (sim._static_contact(x, y, moving=True) is not None) == (d <= R)


def test_map_cell_contact_and_near_miss(tmp_path):
    # 100 x 100 px at 0.05 m: one occupied column at px 60 -> x in [3.0, 3.05).
    image = np.full((100, 100), 254, np.uint8)
    image[:, 60] = 0
    write_png(tmp_path / "wall.png", image)
    doc = {"map": {"image": "wall.png", "resolution": 0.05, "origin": [0.0, 0.0, 0.0]}}
    sim = make(doc, start=(1.0, 2.5, 0.0), base=tmp_path)
    assert sim.contact_at(3.0 - TOUCH, 2.5).kind == "map"
    assert sim.contact_at(3.0 - MISS, 2.5) is None
    assert sim.contact_at(3.05 + TOUCH, 2.5).kind == "map"


def test_driving_into_a_wall_stops_at_contact_and_reports_it():
    sim = make({"walls": [[[1.0, -5.0], [1.0, 5.0]]]})
    for _ in range(40):
        result = sim.step(0.5, 0.0, 0.1)
        if result.collision:
            break
    assert result.collision.kind == "wall"
    # Stopped short of the wall, within the bisection's resolution (under 1 mm), not in it.
    gap = 1.0 - result.ground_truth.x
    assert R < gap < R + 1e-3
    assert (result.ground_truth.v, result.ground_truth.w) == (0.0, 0.0)


def test_no_tunnelling_through_a_thin_wall_with_a_long_step():
    sim = make({"walls": [[[0.5, -5.0], [0.5, 5.0]]]})
    result = sim.step(0.7, 0.0, 3.0)
    assert result.collision is not None and result.ground_truth.x < 0.5 - R
