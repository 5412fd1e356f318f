"""The policy driver: stops on stale input or no goal, limits, never a non-finite command."""
import math

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.perception import check_scan
from cae_explore.policy import NumpyActor, ObservationParams
from cae_explore.policy.driver import DriverParams, PolicyDriver


class ConstantActor(NumpyActor):
    def __init__(self, action):
        super().__init__([(np.zeros((2, 25)), np.zeros(2))], ObservationParams())
        self.action = np.asarray(action, np.float32)

    def __call__(self, obs):
        return self.action


BEAMS = check_scan(-math.pi / 2, math.pi / 180, 0.05, 5.6, np.full(181, 3.0), math.pi / 2)


def test_stops_without_goal_or_with_stale_input():
    d = PolicyDriver(ConstantActor([1.0, 0.0]))
    assert d.command(10.0, BEAMS, 10.0, (0, 0, 0), 10.0, None) == (0.0, 0.0)
    assert d.command(10.0, BEAMS, 9.4, (0, 0, 0), 10.0, (5, 0)) == (0.0, 0.0)  # scan 0.6 s old
    assert d.command(10.0, BEAMS, 10.0, (0, 0, 0), 9.4, (5, 0)) == (0.0, 0.0)  # odom 0.6 s old
    assert d.command(10.0, BEAMS, 10.0, (4.9, 0, 0), 10.0, (5, 0)) == (0.0, 0.0)  # at the goal


def test_acceleration_and_speed_limits():
    d = PolicyDriver(ConstantActor([1.0, 1.0]), DriverParams(a_max=1.0, alpha_max=2.0))
    d.command(0.0, BEAMS, 0.0, (0, 0, 0), 0.0, (5, 0))          # first command: no history
    d.previous, d.sent_at = (0.0, 0.0), 0.0
    v, w = d.command(0.1, BEAMS, 0.1, (0, 0, 0), 0.1, (5, 0))
    assert abs(v - 0.1) < 1e-9 and abs(w - 0.2) < 1e-9            # 1 m/s^2, 2 rad/s^2 for 0.1 s
    for k in range(2, 40):
        v, w = d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (5, 0))
    assert v <= ObservationParams().v_max + 1e-9 and w <= ObservationParams().w_max + 1e-9


def test_a_non_finite_action_is_a_stop_not_full_speed():
    for action in ([np.nan, 0.0], [0.0, np.inf], [np.nan, np.inf]):
        d = PolicyDriver(ConstantActor(action))
        assert d.command(0.0, BEAMS, 0.0, (0, 0, 0), 0.0, (5, 0)) == (0.0, 0.0)


def test_a_slower_robot_than_the_models_is_held_to_its_own_limits():
    d = PolicyDriver(ConstantActor([1.0, 1.0]),  # (the pose given stands: never taken over)
                     DriverParams(v_max=0.2, w_max=0.5, stuck_after=0.0))
    for k in range(40):  # the model asks for its full 0.5 m/s and 1 rad/s
        v, w = d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (5, 0))
    assert (v, w) == (0.2, 0.5)
    d = PolicyDriver(ConstantActor([-1.0, -1.0]),
                     DriverParams(v_max=0.2, w_max=0.5, stuck_after=0.0))
    for k in range(40):
        v, w = d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (5, 0))
    assert w == -0.5 and 0.0 <= v <= 0.2


def test_inputs_from_the_future_are_stale():
    """After a clock moved back, the last stamps lie ahead of now: stop, never drive."""
    d = PolicyDriver(ConstantActor([1.0, 0.0]))
    assert d.command(10.0, BEAMS, 19.0, (0, 0, 0), 10.0, (5, 0)) == (0.0, 0.0)
    assert d.command(10.0, BEAMS, 10.0, (0, 0, 0), 19.0, (5, 0)) == (0.0, 0.0)


class RecordingActor(NumpyActor):
    """A motion-cue actor that keeps what it was shown."""

    def __init__(self):
        super().__init__([(np.zeros((2, 45)), np.zeros(2))], ObservationParams(motion_cue=True))
        self.seen = []

    def __call__(self, obs):
        self.seen.append(np.array(obs))
        return np.array([0.5, 0.0], np.float32)


def test_motion_cue_driver_shows_the_bins_of_the_scan_a_tenth_of_a_second_before():
    d = PolicyDriver(RecordingActor())
    for k in range(8):  # 40 Hz scans, a wall coming nearer by 0.1 m each scan
        t = 0.025 * k
        beams = check_scan(-math.pi / 2, math.pi / 180, 0.05, 5.6, np.full(181, 3.0 - 0.1 * k),
                           math.pi / 2)
        v, w = d.command(t, beams, t, (0, 0, 0), t, (5, 0))
        assert math.isfinite(v) and math.isfinite(w)
    last = d.actor.seen[-1]
    # Now 2.3 m, and 0.1 s (4 scans) before 2.7 m; bins are range / range_cap (5 m).
    assert abs(last[10] - 2.3 / 5.0) < 1e-6 and abs(last[30] - 2.7 / 5.0) < 1e-6


def test_a_goal_behind_the_robots_side_is_turned_to_on_the_spot_then_the_actor_drives():
    d = PolicyDriver(ConstantActor([1.0, -1.0]), DriverParams(a_max=100.0, alpha_max=100.0))
    yaw, t = 0.0, 0.0
    turns = []
    while True:  # goal at (-3, 2): 146 deg to the left
        v, w = d.command(t, BEAMS, t, (0, 0, yaw), t, (-3.0, 2.0))
        if not d.turning:
            break
        turns.append((v, w))
        yaw += 0.1 * w
        t += 0.1
    assert turns and all(v == 0.0 and w == ObservationParams().w_max for v, w in turns)
    bearing = math.atan2(2.0, -3.0) - yaw
    assert abs(bearing) <= DriverParams().turn_in_place_until  # turned until within it
    assert (v, w) == (ObservationParams().v_max, -ObservationParams().w_max)  # the actor's
    # Hysteresis: the actor keeps driving until the bearing is past turn_in_place_above.
    t += 0.1
    assert d.command(t, BEAMS, t, (0, 0, yaw + 1.0), t, (-3.0, 2.0)) == (0.5, -1.0)
    t += 0.1
    v, w = d.command(t, BEAMS, t, (0, 0, yaw + 2.5), t, (-3.0, 2.0))
    assert d.turning and v == 0.0 and w == -ObservationParams().w_max  # the nearer way round


def test_turning_on_the_spot_can_be_switched_off_and_its_bearings_are_checked():
    d = PolicyDriver(ConstantActor([1.0, 0.0]), DriverParams(turn_in_place_above=math.pi))
    assert d.command(0.0, BEAMS, 0.0, (0, 0, 0), 0.0, (-3.0, 0.1))[0] > 0.0  # the actor's
    for bad in (dict(turn_in_place_above=0.0), dict(turn_in_place_above=4.0),
                dict(turn_in_place_until=2.0)):
        with pytest.raises(ParameterError, match="turn_in_place"):
            DriverParams(**bad)


def test_no_turn_on_the_spot_toward_a_goal_whose_way_the_scan_shows_blocked():
    """Goal 100 deg to the left, in a 270 deg scan: turned to with the way open; with a
    wall 1 m off in its direction the actor drives on (round it, as it chooses)."""
    angles = np.arange(-3 * math.pi / 4, 3 * math.pi / 4, math.pi / 180)
    bearing = math.radians(100)
    goal = (6.0 * math.cos(bearing), 6.0 * math.sin(bearing))
    open_ranges = np.full(len(angles), 20.0)
    blocked = np.where(np.abs(angles - bearing) < 0.5, 1.0, 20.0)  # a wall 1 m that way
    for ranges, turns in ((open_ranges, True), (blocked, False)):
        beams = check_scan(angles[0], math.pi / 180, 0.05, 30.0, ranges, angles[-1])
        d = PolicyDriver(ConstantActor([1.0, -1.0]))
        d.command(0.0, beams, 0.0, (0, 0, 0), 0.0, goal)
        assert d.turning is turns


def test_a_robot_standing_before_an_open_way_is_driven_on_then_handed_back_to_the_actor():
    d = PolicyDriver(ConstantActor([-1.0, 0.0]), DriverParams(a_max=100.0, alpha_max=100.0))
    goal, t = (3.0, 0.3), 0.0
    while t < DriverParams().stuck_after - 0.05:  # the actor's own stop, for stuck_after s
        assert d.command(t, BEAMS, t, (0, 0, 0), t, goal) == (0.0, 0.0)
        t += 0.1
    t += 0.1
    v, w = d.command(t, BEAMS, t, (0, 0, 0), t, goal)
    assert d.unsticking is not None and v > 0.4 and 0.0 < w < 0.5  # on toward the goal
    t += 0.1
    assert d.command(t, BEAMS, t, (0.5, 0, 0), t, goal)[0] > 0.4  # 0.5 m on: still
    t += 0.1
    assert d.command(t, BEAMS, t, (0.9, 0, 0), t, goal) == (0.0, 0.0)  # 0.9 m: the actor's
    assert d.unsticking is None


def test_no_take_over_when_switched_off_or_with_the_way_to_the_goal_blocked():
    ranges = np.where(np.abs(np.radians(np.arange(-90, 91))) < 0.3, 0.6, 3.0)  # a box ahead
    boxed = check_scan(-math.pi / 2, math.pi / 180, 0.05, 5.6, ranges, math.pi / 2)
    for params, beams in ((DriverParams(stuck_after=0.0), BEAMS), (DriverParams(), boxed)):
        d = PolicyDriver(ConstantActor([-1.0, 0.0]), params)
        for k in range(60):
            assert d.command(0.1 * k, beams, 0.1 * k, (0, 0, 0), 0.1 * k, (3.0, 0.3)) == (0, 0)
        assert d.unsticking is None
    for bad in (dict(stuck_speed=-0.1), dict(stuck_after=-1.0), dict(stuck_clear=-1.0)):
        with pytest.raises(ParameterError, match="stuck"):
            DriverParams(**bad)


def test_a_new_goal_gives_the_actor_its_own_try_first():
    d = PolicyDriver(ConstantActor([-1.0, 0.0]))
    for k in range(25):  # 2.5 s before one goal, then another 2 m away for 2.5 s more
        d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (3.0, 0.3))
    for k in range(25, 50):
        assert d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (3.0, 2.3)) == (0, 0)
    for k in range(50, 62):  # stuck_after s before the new goal: taken over
        d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (3.0, 2.3))
    assert d.unsticking is not None
