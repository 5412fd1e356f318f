"""PoseHistory: the odometry pose at a scan's stamp."""
import math

import pytest

from cae_explore.errors import ParameterError
from cae_explore.perception.pose_history import PoseHistory


def turning(history, t0, t1, dt, rate):
    """Feed a robot driving 1 m/s along x while turning at ``rate`` rad/s."""
    t = t0
    while t <= t1 + 1e-9:
        history.add(t, (t, 0.0, math.remainder(rate * t, math.tau)))
        t = round(t + dt, 9)


def test_interpolates_between_samples():
    h = PoseHistory()
    turning(h, 0.0, 1.0, 0.05, 1.0)
    x, y, yaw = h.at(0.525)
    assert x == pytest.approx(0.525)
    assert y == 0.0
    assert yaw == pytest.approx(0.525)


def test_yaw_is_interpolated_the_short_way_round():
    h = PoseHistory()
    h.add(0.0, (0.0, 0.0, math.pi - 0.1))
    h.add(0.1, (0.0, 0.0, -math.pi + 0.1))  # turned 0.2 rad counter-clockwise across +-pi
    assert abs(h.at(0.05)[2]) == pytest.approx(math.pi)
    assert h.at(0.075)[2] == pytest.approx(-math.pi + 0.05)


def test_extrapolates_a_little_past_the_newest():
    h = PoseHistory(max_extrapolation=0.1)
    turning(h, 0.0, 1.0, 0.05, 0.5)
    x, _, yaw = h.at(1.025)
    assert x == pytest.approx(1.025)
    assert yaw == pytest.approx(0.5125)
    assert h.at(1.2) is None
    assert "past the newest" in h.reason


def test_refuses_stamps_older_than_kept():
    h = PoseHistory(keep=1.0, max_extrapolation=0.05)
    turning(h, 0.0, 3.0, 0.05, 0.0)
    assert len(h) == 21  # 1 s of 20 Hz odometry, both ends
    assert h.at(1.5) is None
    assert "older than" in h.reason
    assert h.at(2.5)[0] == pytest.approx(2.5)


def test_empty_and_single_sample():
    h = PoseHistory()
    assert h.at(1.0) is None
    assert h.reason == "no odometry yet"
    h.add(1.0, (2.0, 3.0, 0.5))
    assert h.at(1.05) == (2.0, 3.0, 0.5)


def test_clock_reset_clears_and_same_stamp_replaces():
    h = PoseHistory()
    turning(h, 10.0, 11.0, 0.1, 0.0)
    h.add(11.0, (5.0, 5.0, 0.0))  # the same stamp again: replaces the newest
    assert h.at(11.0) == (5.0, 5.0, 0.0)
    assert len(h) == 11
    h.add(0.0, (0.0, 0.0, 0.0))  # the clock went back: a new run
    assert len(h) == 1
    assert h.at(10.5) is None


@pytest.mark.parametrize("kwargs, name", [
    ({"keep": 0.0}, "pose_history.keep"),
    ({"max_extrapolation": -0.1}, "pose_history.max_extrapolation"),
    ({"max_extrapolation": 2.0}, "pose_history.max_extrapolation"),
])
def test_bad_parameters_are_named(kwargs, name):
    with pytest.raises(ParameterError, match=name):
        PoseHistory(**kwargs)
