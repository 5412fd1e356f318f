"""Laser ranges against exact geometry: walls, circles, rooms, range limits, beam order."""
import math

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.sim import LaserParams, Simulator, build_world, laser_from_spec, load_world
from cae_explore.sim.laser import finish_scan

EXACT = LaserParams(beams=361, angle_min=-math.pi / 2, angle_max=math.pi / 2, range_min=0.05,
                    range_max=20.0)


def sim_for(doc, laser=EXACT, start=(0.0, 0.0, 0.0)):
    doc = dict(doc, start=list(start))
    sim = Simulator(build_world(doc, "test.yaml", "."), laser=laser)
    sim.reset(seed=0)
    return sim


def beam_angles(scan):
    return scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges))


def test_wall_at_known_distance_and_angle():
    # A long wall along x = 3 m; the robot faces +x at the origin, yawed by 20 degrees.
    yaw = math.radians(20)
    sim = sim_for({"walls": [[[3.0, -100.0], [3.0, 100.0]]]}, start=(0.0, 0.0, yaw))
    scan = sim.scan()
    world_angle = yaw + beam_angles(scan)
    hits = np.abs(world_angle) < math.radians(80)
    expected = 3.0 / np.cos(world_angle[hits])
    np.testing.assert_allclose(scan.ranges[hits], expected, rtol=1e-6)
    # Beams pointing away from the wall see nothing.
    assert np.all(np.isinf(scan.ranges[world_angle > math.pi / 2 + 1e-9]))


def test_circular_room_from_its_centre():
    # A regular 720-gon of circumradius 4 m: along angle a the wall is at
    # apothem / cos(a - a_mid) with a_mid the middle of the side the beam meets.
    n, radius = 720, 4.0
    corners = [[radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n)]
               for k in range(n + 1)]
    laser = LaserParams(beams=1081, angle_min=-math.pi, angle_max=math.pi * (1 - 2 / 1081),
                        range_max=10.0)
    sim = sim_for({"walls": [corners]}, laser=laser)
    scan = sim.scan()
    a = beam_angles(scan)
    side = np.floor(np.mod(a, 2 * math.pi) / (2 * math.pi / n))
    a_mid = (side + 0.5) * 2 * math.pi / n
    expected = radius * math.cos(math.pi / n) / np.cos(np.mod(a, 2 * math.pi) - a_mid)
    np.testing.assert_allclose(scan.ranges, expected, rtol=1e-6)


def test_circle_obstacle_straight_ahead():
    sim = sim_for({"circles": [{"center": [5.0, 0.0], "radius": 0.5}]})
    scan = sim.scan()
    a = beam_angles(scan)
    ahead = np.argmin(np.abs(a))
    assert scan.ranges[ahead] == pytest.approx(4.5, abs=1e-6)
    # Tangent beams: the disc subtends asin(0.5 / 5) either side.
    half = math.asin(0.1)
    assert np.all(np.isfinite(scan.ranges[np.abs(a) < half - 1e-3]))
    assert np.all(np.isinf(scan.ranges[np.abs(a) > half + 1e-3]))


def test_pedestrian_is_seen_by_the_laser():
    doc = {"pedestrians": [{"start": [2.0, 0.0], "waypoints": [[2.0, 0.0]], "radius": 0.3}]}
    scan = sim_for(doc).scan()
    assert scan.ranges[np.argmin(np.abs(beam_angles(scan)))] == pytest.approx(1.7, abs=1e-6)


def test_a_walking_pedestrian_is_seen_where_it_stands_now():
    # A person walking across in front of the robot: each scan reads the disc at the
    # person's current position (not where the scene was laid out at reset).
    doc = {"pedestrians": [{"start": [3.0, -2.0], "waypoints": [[3.0, 2.0]], "radius": 0.3,
                            "speed": 1.0, "reacts_to_robot": False}]}
    sim = sim_for(doc)
    for _ in range(15):
        result = sim.step(0.0, 0.0, 0.1)
    px, py = result.pedestrians[0, :2]
    assert py > -1.0  # it has walked
    a = beam_angles(result.scan)
    k = int(np.argmin(np.abs(a - math.atan2(py, px))))
    d, off = math.hypot(px, py), a[k] - math.atan2(py, px)  # the beam passes off-centre
    expected = d * math.cos(off) - math.sqrt(0.3 ** 2 - (d * math.sin(off)) ** 2)
    assert result.scan.ranges[k] == pytest.approx(expected, abs=1e-5)


def test_readings_past_range_max_are_inf_or_range_max():
    doc = {"walls": [[[30.0, -100.0], [30.0, 100.0]]]}
    assert np.all(np.isinf(sim_for(doc).scan().ranges))
    clamped = LaserParams(**{**EXACT.__dict__, "over_range": "range_max"})
    assert np.all(sim_for(doc, laser=clamped).scan().ranges == np.float32(20.0))


def test_too_close_reads_minus_inf_and_dropout_reads_nan():
    params = LaserParams(beams=5, angle_min=-0.1, angle_max=0.1, range_min=0.5, range_max=5.0,
                         dropout=1.0)
    rng = np.random.default_rng(0)
    assert np.all(np.isnan(finish_scan(np.array([0.2, 1.0, 2.0, np.inf, 9.0]), params, rng)))
    params = LaserParams(beams=5, angle_min=-0.1, angle_max=0.1, range_min=0.5, range_max=5.0)
    out = finish_scan(np.array([0.2, 1.0, 2.0, np.inf, 9.0]), params, rng)
    assert out[0] == -np.inf and out[1] == 1.0 and out[2] == 2.0
    assert np.isinf(out[3]) and out[3] > 0 and np.isinf(out[4]) and out[4] > 0


def test_reversed_angle_order_gives_the_same_scene():
    doc = {"walls": [[[-5, -5], [5, -5], [5, 5], [-5, 5], [-5, -5]]],
           "boxes": [{"center": [2.0, 1.0], "size": [1.0, 0.5], "yaw": 0.3}]}
    forward = sim_for(doc).scan()
    backward_laser = LaserParams(**{**EXACT.__dict__, "angle_min": EXACT.angle_max,
                                    "angle_max": EXACT.angle_min})
    backward = sim_for(doc, laser=backward_laser).scan()
    assert backward.angle_increment < 0
    np.testing.assert_allclose(backward.ranges[::-1], forward.ranges, rtol=1e-6)


def test_laser_mount_offset_moves_the_origin():
    doc = {"walls": [[[3.0, -100.0], [3.0, 100.0]]]}
    laser = LaserParams(**{**EXACT.__dict__, "mount_x": 0.5})
    scan = sim_for(doc, laser=laser).scan()
    assert scan.ranges[np.argmin(np.abs(beam_angles(scan)))] == pytest.approx(2.5, abs=1e-6)


def test_profiles_and_bad_laser_specs():
    utm = laser_from_spec("utm30lx")
    assert utm.beams == 1081 and utm.range_max == 30.0
    assert math.degrees(utm.angle_max - utm.angle_min) == pytest.approx(270.0)
    assert math.degrees(utm.angle_increment) == pytest.approx(0.25)
    urg = laser_from_spec("urg04lx")
    assert math.degrees(urg.angle_max - urg.angle_min) == pytest.approx(240.0)
    assert urg.range_max == 5.6
    assert laser_from_spec({"profile": "utm30lx", "fov_deg": 180}).angle_max == pytest.approx(
        math.pi / 2)
    with pytest.raises(ParameterError, match="unknown profile"):
        laser_from_spec("lms100")
    with pytest.raises(ParameterError, match="unknown key"):
        laser_from_spec({"beamz": 3})
    with pytest.raises(ParameterError, match="laser.range_max"):
        LaserParams(range_min=1.0, range_max=0.5)
    with pytest.raises(ParameterError, match="laser.beams"):
        LaserParams(beams=1)


def brute_force(ox, oy, angles, segments, circles):
    """Every beam against every primitive, no culling: the reference for :func:`cast`."""
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)[:, None, :]
    p, q = segments[None, :, :2] - [ox, oy], segments[None, :, 2:] - [ox, oy]
    e = q - p
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (p[..., 0] * e[..., 1] - p[..., 1] * e[..., 0]) / denom
        u = (p[..., 0] * d[..., 1] - p[..., 1] * d[..., 0]) / denom
    t = np.where((denom != 0) & (t >= 0) & (u >= 0) & (u <= 1), t, np.inf)
    c = circles[None, :, :2] - [ox, oy]
    b = np.sum(d * c, axis=2)
    disc = b * b - (np.sum(c * c, axis=2) - circles[None, :, 2] ** 2)
    tc = np.where((disc >= 0) & (b > 0), b - np.sqrt(np.maximum(disc, 0)), np.inf)
    return np.minimum(t.min(axis=1, initial=np.inf), tc.min(axis=1, initial=np.inf))


@pytest.mark.parametrize("seed", range(20))
def test_angular_culling_matches_brute_force(seed):
    from cae_explore.sim.geometry import CastScene, cast
    rng = np.random.default_rng(seed)
    segments = rng.uniform(-8, 8, (40, 4))
    circles = np.column_stack([rng.uniform(-8, 8, (15, 2)), rng.uniform(0.05, 0.6, 15)])
    ox, oy = rng.uniform(-1, 1, 2)
    keep = np.hypot(circles[:, 0] - ox, circles[:, 1] - oy) > circles[:, 2]
    circles = circles[keep]
    n = int(rng.integers(50, 1500))
    fov = rng.uniform(0.5, 2 * math.pi)
    first = rng.uniform(-math.pi, math.pi)
    increment = fov / (n - 1)
    angles = first + increment * np.arange(n)
    got = cast(CastScene(segments, circles), ox, oy, first, increment, np.cos(angles),
               np.sin(angles))
    np.testing.assert_allclose(got, brute_force(ox, oy, angles, segments, circles), rtol=1e-9)


def test_box_straight_ahead_reads_its_near_face(tmp_path):
    # A 1 m box centred 2 m ahead: its near face is 1.5 m away (not its far face at 2.5 m).
    path = tmp_path / "box.yaml"
    path.write_text("start: [0, 0, 0]\nlaser: urg04lx\n"
                    "boxes:\n- {center: [2.0, 0.0], size: [1.0, 1.0], yaw: 0.0}\n")
    sim = Simulator(load_world(path), laser=LaserParams(beams=181, angle_min=-math.pi / 2,
                                                        angle_max=math.pi / 2, noise_std=0.0))
    sim.reset(seed=0)
    ranges = np.asarray(sim.scan().ranges)
    assert ranges[90] == pytest.approx(1.5, abs=1e-6)
    # Every beam as the two-sided brute force of the box's edges says.
    angles = -math.pi / 2 + math.pi / 180 * np.arange(181)
    expected = brute_force(0.0, 0.0, angles, sim.world.segments, np.zeros((0, 3)))
    expected[expected > sim.laser.range_max] = np.inf
    np.testing.assert_allclose(ranges, expected, rtol=1e-6)  # ranges are float32


@pytest.mark.parametrize("seed", range(10))
def test_one_sided_solids_match_two_sided_brute_force_from_outside(seed):
    """Culling the back faces of solids never changes what a laser outside them sees."""
    from cae_explore.sim.geometry import CastScene, cast
    rng = np.random.default_rng(100 + seed)
    edges = []
    for _ in range(12):  # counter-clockwise rotated rectangles away from the origin
        cx, cy = rng.uniform(-8, 8, 2)
        if math.hypot(cx, cy) < 1.5:
            continue
        hw, hh, yaw = rng.uniform(0.1, 0.6), rng.uniform(0.1, 0.6), rng.uniform(-3, 3)
        c, s = math.cos(yaw), math.sin(yaw)
        corners = [(cx + c * x - s * y, cy + s * x + c * y)
                   for x, y in ((-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh))]
        edges += [corners[k] + corners[(k + 1) % 4] for k in range(4)]
    segments = np.array(edges, np.float64)
    n = 720
    increment = 2 * math.pi / n
    angles = -math.pi + increment * np.arange(n)
    got = cast(CastScene(segments, np.zeros((0, 3)), np.ones(len(segments), bool)), 0.0, 0.0,
               angles[0], increment, np.cos(angles), np.sin(angles))
    np.testing.assert_allclose(got, brute_force(0.0, 0.0, angles, segments, np.zeros((0, 3))),
                               rtol=1e-9)
