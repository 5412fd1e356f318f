"""The simple go-to-point controller: free headings, and leaving a wall it is pressed against."""
import math

import numpy as np
import pytest

from cae_explore.perception import check_scan
from cae_explore.planning import GoToPointParams, go_to_point
from cae_explore.planning.controller import free_distance

N_BEAMS = 720


def wall_scan(wall_x):
    """A 360 deg scan (robot frame) of an endless wall across the line x = wall_x (m)."""
    increment = 2 * math.pi / N_BEAMS
    angles = -math.pi + increment * np.arange(N_BEAMS)
    with np.errstate(divide="ignore"):
        ranges = np.where(np.sign(np.cos(angles)) == np.sign(wall_x),
                          wall_x / np.cos(angles), np.inf)
    ranges = np.where(ranges > 10.0, np.inf, ranges)
    return check_scan(-math.pi, increment, 0.05, 10.0, ranges)


def test_free_distance_straight_at_a_point():
    # A point 1 m ahead: the front (half width 0.25 m) touches it 0.75 m on; beside it is free.
    free = free_distance(np.array([[1.0, 0.0]]), np.radians([0.0, 90.0, 180.0]), 0.25)
    assert free[0] == pytest.approx(0.75)
    assert np.isinf(free[1]) and np.isinf(free[2])


def test_a_point_behind_never_blocks_even_when_nearer_than_the_half_width():
    # 0.2 m behind the centre, inside the corridor's half width: driving ahead leaves it.
    free = free_distance(np.array([[-0.2, 0.0]]), np.radians([0.0, 180.0]), 0.257)
    assert np.isinf(free[0])
    assert free[1] < 0.0  # toward it: already overlapping, blocked


def test_drives_away_from_a_wall_it_is_pressed_against():
    params = GoToPointParams()
    beams = wall_scan(-0.2)  # the wall 0.2 m behind the centre (< radius + margin 0.257 m)
    v, w = go_to_point(params, (0.0, 0.0, 0.0), (3.0, 0.0), beams)
    assert v > 0.4 and abs(w) < 1e-9


def test_turns_away_from_a_wall_it_faces_too_closely_and_never_drives_into_it():
    params = GoToPointParams()
    beams = wall_scan(0.2)  # the wall 0.2 m ahead, the waypoint beyond it
    v, w = go_to_point(params, (0.0, 0.0, 0.0), (3.0, 0.5), beams)
    assert v == pytest.approx(0.0, abs=1e-9)  # every free heading points away from the wall
    assert abs(w) == pytest.approx(params.w_max)
    # Once turned round, it leaves the wall instead of turning on the spot for ever.
    v, w = go_to_point(params, (0.0, 0.0, math.pi), (-3.0, 0.0), wall_scan(-0.2))
    assert v > 0.4
