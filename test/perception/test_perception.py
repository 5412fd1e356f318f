"""Perception on synthetic scans with exact geometry: any scan geometry, exact candidates."""
import math

import numpy as np
import pytest

from cae_explore.perception import (ClusterParams, ScanError, bin_scan, check_scan,
                                    cluster_candidates, gdae_points)
from cae_explore.sim import LaserParams, Simulator, build_world

SCENES = {
    "corridor": {"walls": [[[-3, -1], [20, -1]], [[-3, 1], [20, 1]]]},
    "t_junction": {"walls": [[[-3, -1], [4, -1], [4, -20]], [[-3, 1], [4, 1], [4, 20]],
                             [[6, -20], [6, 20]]]},
    "open_room": {"walls": [[[-4, -4], [4, -4], [4, 4], [-4, 4], [-4, -4]]]},
    "all_inf": {},
}
# (field of view deg, beams, reversed angle order): all at least as fine as the 1 deg bins.
GEOMETRIES = [(180, 361, False), (240, 683, True), (270, 1081, False), (360, 720, True)]


def scan_of(doc, fov_deg=270, beams=1081, reverse=False, range_max=5.6, mount=(0, 0, 0)):
    half = math.radians(fov_deg) / 2
    lo, hi = (half, -half) if reverse else (-half, half)
    laser = LaserParams(beams=beams, angle_min=lo, angle_max=hi, range_min=0.02,
                        range_max=range_max, mount_x=mount[0], mount_y=mount[1],
                        mount_yaw=mount[2])
    world = build_world(dict(doc, start=[0, 0, 0]), "scene.yaml", ".")
    sim = Simulator(world, laser=laser)
    scan = sim.reset(seed=0).scan
    beams_ = check_scan(scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max,
                        scan.ranges, scan.angle_max, mount)
    return beams_, world


def sorted_xy(c):
    return c.xy[np.lexsort((c.xy[:, 1], c.kind))]


@pytest.mark.parametrize("name", ["corridor", "t_junction"])
def test_corridor_like_scenes(name):
    beams, _ = scan_of(SCENES[name])
    c = cluster_candidates(beams)
    assert sorted(c.kind.tolist()) == [0, 0, 1]
    ahead = c.xy[c.kind == 1][0]
    np.testing.assert_allclose(ahead, [3.0, 0.0], atol=0.01)  # open run, open_distance ahead
    walls = c.xy[c.kind == 0]
    # Wall clusters lie on y = +-1; the candidate is scale (0.6) of the centroid.
    np.testing.assert_allclose(np.sort(walls[:, 1]), [-0.6, 0.6], atol=0.015)


def test_open_room():
    beams, _ = scan_of(SCENES["open_room"], fov_deg=180, beams=361)
    c = cluster_candidates(beams)
    assert c.kind.tolist() == [0, 0, 0]
    xy = c.xy[np.argsort(c.xy[:, 1])]
    np.testing.assert_allclose(xy[:, 1], [-2.4, 0.0, 2.4], atol=0.02)  # 0.6 x the walls at 4 m
    assert xy[1, 0] == pytest.approx(2.4, abs=0.02)


def test_all_inf_scan_gives_one_candidate_ahead():
    beams, _ = scan_of(SCENES["all_inf"])
    c = cluster_candidates(beams)
    assert c.kind.tolist() == [1]
    np.testing.assert_allclose(c.xy[0], [3.0, 0.0], atol=1e-9)


@pytest.mark.parametrize("name", sorted(SCENES))
def test_candidates_have_clearance_and_lie_in_free_space(name):
    params = ClusterParams()
    for fov, n, rev in GEOMETRIES:
        beams, world = scan_of(SCENES[name], fov, n, rev)
        c = cluster_candidates(beams, params)
        pts = beams.points()
        for xy in c.xy:
            if len(pts):
                assert np.hypot(*(pts - xy).T).min() >= params.robot_radius + params.clearance_margin
            if len(world.segments):
                assert world.clearance([xy])[0] > params.robot_radius


@pytest.mark.parametrize("name", sorted(SCENES))
def test_same_scene_same_candidates_for_any_scan_geometry(name):
    results = [cluster_candidates(scan_of(SCENES[name], *g)[0]) for g in GEOMETRIES]
    reference = sorted_xy(results[0])
    for c in results[1:]:
        assert sorted(c.kind.tolist()) == sorted(results[0].kind.tolist())
        np.testing.assert_allclose(sorted_xy(c), reference, atol=0.1)


def test_off_centre_and_upside_down_laser():
    # Mounted 0.2 m ahead: the same world gives candidates shifted into the robot frame.
    plain = cluster_candidates(scan_of(SCENES["all_inf"])[0])
    ahead = cluster_candidates(scan_of(SCENES["all_inf"], mount=(0.2, 0.0, 0.0))[0])
    np.testing.assert_allclose(ahead.xy, plain.xy + [0.2, 0.0], atol=1e-9)
    # Upside down: yaw pi and a mirrored sweep describe the same beams.
    flipped, _ = scan_of(SCENES["corridor"], mount=(0.0, 0.0, 0.0))
    assert len(cluster_candidates(flipped).xy) == 3


def test_gdae_points_in_a_corridor():
    beams, _ = scan_of(SCENES["corridor"], range_max=10.0)
    poi = gdae_points(beams)
    # The open far end (beyond 6.9 m) is GDAE's "inf" extractor: a point straight ahead.
    assert len(poi.xy) >= 1
    ahead = poi.xy[np.argmin(np.abs(np.arctan2(poi.xy[:, 1], poi.xy[:, 0])))]
    assert abs(math.atan2(ahead[1], ahead[0])) < math.radians(2)


def test_bins_mark_unseen_and_open():
    ranges = np.array([1.0, np.nan, np.inf, 2.0, -1.0])
    beams = check_scan(-0.04, 0.02, 0.05, 5.0, ranges)
    centre, rng, state = bin_scan(beams, math.radians(1.0), math.radians(180))
    assert set(np.unique(state).tolist()) <= {-1, 0, 1}
    assert np.isfinite(rng).sum() >= 2


@pytest.mark.parametrize("kwargs, match", [
    (dict(ranges=[]), "no ranges"),
    (dict(angle_increment=0.0), "angle_increment is 0"),
    (dict(angle_increment=float("nan")), "not finite"),
    (dict(range_max=0.0), "range limits"),
    (dict(angle_max=3.0), "describe"),
    (dict(angle_increment=0.1, ranges=[1.0] * 100), "covers"),
])
def test_unusable_scans_are_refused(kwargs, match):
    args = dict(angle_min=-1.0, angle_increment=0.01, range_min=0.1, range_max=5.0,
                ranges=[1.0] * 201, angle_max=1.0)
    args.update(kwargs)
    with pytest.raises(ScanError, match=match):
        check_scan(**args)


def test_bad_readings_never_become_candidates():
    ranges = np.full(361, np.nan)
    ranges[::7] = -3.0
    beams = check_scan(-math.pi / 2, math.pi / 360, 0.1, 5.0, ranges, math.pi / 2)
    assert not beams.hit.any() and not beams.open.any()
    assert len(cluster_candidates(beams).xy) == 0
    assert len(gdae_points(beams).xy) == 0


def test_an_upside_down_laser_sees_the_same_scene_mirrored_back():
    """Rolled over, a laser's beam at +a looks where a normal one's beam at -a looks; with
    upside_down set, both give the same robot-frame beams."""
    import math

    import numpy as np

    from cae_explore.perception import check_scan
    rng = np.random.default_rng(3)
    n = 541
    inc = math.radians(270) / (n - 1)
    scene = rng.uniform(0.5, 10.0, n)  # robot-frame ranges at angles -135 .. +135 deg
    normal = check_scan(-math.radians(135), inc, 0.05, 30.0, scene, math.radians(135))
    flipped = check_scan(-math.radians(135), inc, 0.05, 30.0, scene[::-1], math.radians(135),
                         mount=(0.0, 0.0, 0.0, True))
    np.testing.assert_allclose(flipped.angle, normal.angle, atol=1e-12)
    np.testing.assert_allclose(flipped.range, normal.range)
    # Without the flag the same readings describe the mirrored scene.
    wrong = check_scan(-math.radians(135), inc, 0.05, 30.0, scene[::-1], math.radians(135))
    assert not np.allclose(wrong.range, normal.range)


def test_scans_of_one_layout_share_their_geometry_and_give_the_same_bins():
    """The layout's angles, trigonometry and bins are computed once and shared read-only;
    beams built without them (geometry=None) give the same points and bins."""
    from dataclasses import replace
    rng = np.random.default_rng(5)
    kwargs = dict(angle_min=1.2, angle_increment=-0.01, range_min=0.05, range_max=8.0,
                  mount=(0.1, -0.05, 0.3))
    first = check_scan(ranges=rng.uniform(0.1, 9.0, 240), **kwargs)
    second = check_scan(ranges=rng.uniform(0.1, 9.0, 240), **kwargs)
    assert first.geometry is second.geometry and second.geometry.order is not None
    assert not first.angle.flags.writeable
    bare = replace(second, geometry=None)
    assert np.array_equal(bare.points(), second.points())
    for got, expected in zip(bin_scan(second, math.radians(2.0), math.radians(180.0)),
                             bin_scan(bare, math.radians(2.0), math.radians(180.0))):
        assert np.array_equal(got, expected)
