"""Property-based tests: arbitrary LaserScan and Odometry field values at the core.

At each boundary the core either returns finite, in-range results or raises one of our
documented errors (:class:`~cae_explore.errors.CaeError` subclasses); nothing else may
escape, and no command or candidate may be NaN or infinite. Each boundary runs
``EXAMPLES`` examples (at least 2000, as the project requires), derandomized so that CI
runs the same examples every time.
"""
import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repo_paths import REPO
from cae_explore.perception import (OdometryError, ScanError, check_scan, cluster_candidates,
                                    gdae_points, pose_from_fields)
from cae_explore.perception.pose_history import PoseHistory
from cae_explore.perception.stamps import StampOrder
from cae_explore.planning import Explorer
from cae_explore.policy import ObservationParams
from cae_explore.policy.actor import NumpyActor
from cae_explore.policy.driver import DriverParams, PolicyDriver
from cae_explore.policy.observation import observe
from cae_explore.safety import SafetyLayer

EXAMPLES = 2000
SETTINGS = settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
                    suppress_health_check=list(HealthCheck))

ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True, width=64)
NICE_FLOAT = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
RANGE = st.one_of(st.floats(-10, 100), st.just(math.inf), st.just(-math.inf),
                  st.just(math.nan), st.floats(allow_nan=True, allow_infinity=True))


@st.composite
def laser_scans(draw, plausible=None):
    """LaserScan fields: mostly plausible geometries (so the core gets past the checks),
    sometimes anything at all; ``plausible`` True: only plausible ones (at least 2 beams)."""
    n = draw(st.integers(2 if plausible else 0, 1500))
    if plausible or draw(st.booleans()):
        fov = draw(st.floats(0.1, 2 * math.pi))
        increment = fov / max(n - 1, 1) * draw(st.sampled_from([1.0, -1.0]))
        angle_min = draw(st.floats(-math.pi, math.pi))
        angle_max = angle_min + increment * max(n - 1, 0)
        range_min = draw(st.floats(0.0, 0.5))
        range_max = draw(st.floats(0.6, 60.0))
    else:
        angle_min, increment, angle_max = draw(ANY_FLOAT), draw(ANY_FLOAT), draw(ANY_FLOAT)
        range_min, range_max = draw(ANY_FLOAT), draw(ANY_FLOAT)
    base = draw(st.floats(0.05, 40.0))
    ranges = np.full(n, base)
    for _ in range(draw(st.integers(0, 30))):  # strange readings at random places
        if n:
            ranges[draw(st.integers(0, n - 1))] = draw(RANGE)
    if n and draw(st.booleans()):
        with np.errstate(invalid="ignore"):  # inf x 0 in the strange readings: NaN, fine
            ranges = ranges * np.abs(np.sin(np.arange(n) * draw(st.floats(0.001, 1.0)))) + 0.01
    mount = (draw(st.floats(-0.5, 0.5)), draw(st.floats(-0.5, 0.5)),
             draw(st.floats(-math.pi, math.pi)))
    return angle_min, increment, range_min, range_max, ranges, angle_max, mount


def beams_or_none(fields):
    try:
        return check_scan(*fields)
    except ScanError:
        return None


@SETTINGS
@given(laser_scans())
def test_check_scan_gives_clean_beams_or_scan_error(fields):
    beams = beams_or_none(fields)
    if beams is None:
        return
    assert np.all(np.isfinite(beams.angle)) and np.all(np.abs(beams.angle) <= math.pi + 1e-9)
    assert not np.any(beams.hit & beams.open)
    assert np.all(np.isfinite(beams.range[beams.hit])) and np.all(beams.range[beams.hit] > 0)
    assert np.all(np.isfinite(beams.points()))


@SETTINGS
@given(laser_scans(plausible=True))
def test_a_scan_of_plausible_geometry_is_accepted_whatever_its_readings(fields):
    """Readings never make a scan unusable (they become hits, no-returns or neither): a
    check that refused good scans would pass the test above, not this one."""
    beams = check_scan(*fields)
    assert len(beams.angle) == len(fields[4])


@SETTINGS
@given(laser_scans())
def test_candidates_are_finite(fields):
    beams = beams_or_none(fields)
    if beams is None:
        return
    for found in (cluster_candidates(beams), gdae_points(beams)):
        assert np.all(np.isfinite(found.xy)), found
        assert found.generated >= len(found.xy)


ODOM = st.tuples(ANY_FLOAT, ANY_FLOAT, ANY_FLOAT, ANY_FLOAT, ANY_FLOAT, ANY_FLOAT)


@SETTINGS
@given(st.one_of(ODOM, st.tuples(NICE_FLOAT, NICE_FLOAT, st.floats(-1, 1), st.floats(-1, 1),
                                 st.floats(-1, 1), st.floats(-1, 1))))
def test_odometry_gives_a_finite_pose_or_odometry_error(fields):
    try:
        x, y, yaw = pose_from_fields(*fields)
    except OdometryError:
        return
    assert math.isfinite(x) and math.isfinite(y) and -math.pi <= yaw <= math.pi


@SETTINGS
@given(st.lists(st.one_of(NICE_FLOAT, ANY_FLOAT), min_size=1, max_size=20))
def test_stamp_order_never_accepts_a_stamp_older_than_the_last_within_a_second(stamps):
    order = StampOrder()
    accepted = []
    for t in stamps:
        if order.accept(t):
            assert math.isfinite(t)
            if t != 0.0 and accepted and t < accepted[-1]:
                assert accepted[-1] - t > order.reset_after
            if t != 0.0:
                accepted.append(t)



@SETTINGS
@given(st.lists(st.tuples(NICE_FLOAT, NICE_FLOAT, NICE_FLOAT, st.floats(-4, 4)), min_size=1,
                max_size=30), NICE_FLOAT)
def test_pose_history_gives_a_finite_pose_or_none(odometry, query):
    """What the explorer node feeds it: stamps its StampOrder accepted, odometry poses."""
    order, history = StampOrder(), PoseHistory()
    for stamp, x, y, yaw in odometry:
        if order.accept(stamp):
            history.add(stamp, (x, y, yaw))
    pose = history.at(query)
    if pose is None:
        assert history.reason
    else:
        assert all(math.isfinite(v) for v in pose) and -math.pi <= pose[2] <= math.pi


ACTOR = NumpyActor.load(REPO / "models" / "pretrained.npz")


@SETTINGS
@given(laser_scans(), st.tuples(NICE_FLOAT, NICE_FLOAT), st.tuples(NICE_FLOAT, NICE_FLOAT,
                                                                 st.floats(-10, 10)),
       st.floats(0, 2), st.floats(0, 2))
def test_policy_and_safety_commands_are_finite_and_limited(fields, goal, pose, scan_age, odom_age):
    beams = beams_or_none(fields)
    driver, safety = PolicyDriver(ACTOR, DriverParams()), SafetyLayer()
    now = 100.0
    v, w = driver.command(now, beams, now - scan_age, pose, now - odom_age, goal)
    points = None if beams is None else beams.points()
    v, w = safety.filter(now, v, w, points, now - scan_age, now - odom_age)
    assert math.isfinite(v) and math.isfinite(w)
    assert abs(v) <= safety.params.v_max and abs(w) <= safety.params.w_max
    if beams is None or scan_age > safety.params.stale_after:
        assert (v, w) == (0.0, 0.0)
    obs = observe(beams, (goal[0] - pose[0], goal[1] - pose[1]), (0.0, 0.0),
                  ObservationParams()) if beams is not None else None
    if obs is not None:
        assert np.all(np.isfinite(obs)) and np.all(np.abs(obs) <= 1.0 + 1e-6)


@settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(st.lists(st.tuples(laser_scans(), st.tuples(st.floats(-50, 50), st.floats(-50, 50),
                                                   st.floats(-4, 4))), min_size=1, max_size=3))
def test_explorer_gives_finite_waypoints_for_any_scans(steps):
    explorer = Explorer((20.0, 5.0))
    for k, (fields, pose) in enumerate(steps):
        beams = beams_or_none(fields)
        if beams is None:
            continue
        decision = explorer.update(0.1 * k, pose, beams)  # a checked scan: never refused
        if decision.waypoint is not None:
            assert np.all(np.isfinite(decision.waypoint))
        assert math.isfinite(decision.turn)
        assert np.all(np.isfinite(explorer.store.xy))
