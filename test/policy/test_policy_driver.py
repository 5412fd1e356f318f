"""The policy driver: stops on stale input or no goal, limits, never a non-finite command."""
import math

import numpy as np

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
    d = PolicyDriver(ConstantActor([1.0, 1.0]), DriverParams(v_max=0.2, w_max=0.5))
    for k in range(40):  # the model asks for its full 0.5 m/s and 1 rad/s
        v, w = d.command(0.1 * k, BEAMS, 0.1 * k, (0, 0, 0), 0.1 * k, (5, 0))
    assert (v, w) == (0.2, 0.5)
    d = PolicyDriver(ConstantActor([-1.0, -1.0]), DriverParams(v_max=0.2, w_max=0.5))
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
