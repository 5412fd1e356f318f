"""The safety layer: stale sensors, bad numbers, obstacles in the driving direction, limits."""
import math

import numpy as np
import pytest

from cae_explore.errors import ParameterError
from cae_explore.safety import SafetyLayer, SafetyParams

WALL_AHEAD = np.array([[0.5, y] for y in np.linspace(-1, 1, 41)])  # 0.5 m in front


def fresh(layer, v, w, points, now=10.0):
    return layer.filter(now, v, w, points, now - 0.05, now - 0.05)


def test_inputs_from_the_future_are_stale():
    """After a clock moved back, the last stamps lie ahead of now: stop, never drive."""
    layer = SafetyLayer()
    assert layer.filter(10.0, 0.3, 0.2, np.zeros((0, 2)), 19.0, 10.0) == (0.0, 0.0)
    assert layer.last_reason == "stale"
    assert layer.filter(10.0, 0.3, 0.2, np.zeros((0, 2)), 10.0, 10.01) == (0.0, 0.0)


def test_stale_scan_or_odometry_stops_the_robot():
    layer = SafetyLayer()
    assert layer.filter(10.0, 0.3, 0.2, np.zeros((0, 2)), 9.75, 9.95) == (0.0, 0.0)
    assert layer.last_reason == "stale"
    assert layer.filter(10.0, 0.3, 0.2, np.zeros((0, 2)), 9.95, 9.75) == (0.0, 0.0)
    assert layer.filter(10.0, 0.3, 0.2, None, 9.95, 9.95) == (0.0, 0.0)
    assert layer.filter(10.0, 0.3, 0.2, np.zeros((0, 2)), None, 9.95) == (0.0, 0.0)
    # Within 0.15 s: passes (a first command: no rate limit yet).
    assert SafetyLayer().filter(10.0, 0.3, 0.2, np.zeros((0, 2)), 9.9, 9.9) == (0.3, 0.2)
    # After the stop, speed comes back at the acceleration limit: 1 m/s^2 over 0.1 s.
    assert layer.filter(10.1, 0.3, 0.2, np.zeros((0, 2)), 10.05, 10.05)[0] == \
        pytest.approx(0.1)


@pytest.mark.parametrize("v, w", [(math.nan, 0.0), (0.2, math.inf), (-math.inf, 1.0)])
def test_non_finite_commands_become_zero(v, w):
    layer = SafetyLayer()
    assert fresh(layer, v, w, np.zeros((0, 2))) == (0.0, 0.0)
    assert layer.last_reason == "not finite"


def test_wall_inside_the_braking_path_stops_forward_motion_and_turns_away():
    layer = SafetyLayer()
    # At 0.5 m/s the robot needs 0.25 s to brake plus 0.2 s reaction: 0.225 m of travel,
    # so its 0.177 m disc plus 0.05 m reaches 0.452 m < 0.5 m: free.
    assert fresh(layer, 0.5, 0.0, WALL_AHEAD) == (0.5, 0.0)
    closer = WALL_AHEAD - [0.1, 0.0]  # now at 0.4 m: inside the swept path
    v, w = fresh(SafetyLayer(), 0.5, 0.0, closer)
    assert v == 0.0 and abs(w) == pytest.approx(SafetyParams().escape_turn)
    # Turning already: the turn is kept, only the forward speed is cut.
    assert fresh(SafetyLayer(), 0.5, -1.0, closer) == (0.0, -1.0)


def test_escape_turn_goes_to_the_freer_side():
    points = np.array([[0.3, 0.1], [0.3, -0.05], [0.25, -0.3]])  # the right is nearer
    assert fresh(SafetyLayer(), 0.4, 0.0, points)[1] > 0
    assert fresh(SafetyLayer(), 0.4, 0.0, points * [1, -1])[1] < 0


def test_only_the_driving_direction_counts():
    behind = -WALL_AHEAD + [0.2, 0.0]  # 0.3 m behind
    assert fresh(SafetyLayer(), 0.5, 0.0, behind) == (0.5, 0.0)
    assert fresh(SafetyLayer(), -0.5, 0.0, behind)[0] == 0.0  # backing into it
    beside = np.array([[0.0, 0.5], [0.1, 0.5], [-0.1, -0.5]])  # 0.5 m left and right
    assert fresh(SafetyLayer(), 0.5, 0.0, beside) == (0.5, 0.0)


def test_the_arc_decides_which_side_is_dangerous():
    # A post ahead-left: turning left at 0.5 m/s and 2 rad/s sweeps into it, right does not.
    post = np.array([[0.2, 0.25]])
    assert fresh(SafetyLayer(), 0.5, 2.0, post)[0] == 0.0
    assert fresh(SafetyLayer(), 0.5, -2.0, post)[0] == 0.5


def test_speed_and_acceleration_limits():
    p = SafetyParams(v_max=0.5, w_max=1.0, a_max=1.0, alpha_max=2.0)
    layer = SafetyLayer(p)
    assert fresh(layer, 3.0, -5.0, np.zeros((0, 2)), now=1.0) == (0.5, -1.0)
    # 0.1 s later: v may drop by at most 0.1 m/s, w rise by at most 0.2 rad/s.
    v, w = fresh(layer, 0.0, 1.0, np.zeros((0, 2)), now=1.1)
    assert v == pytest.approx(0.4) and w == pytest.approx(-0.8)
    # A stop is never delayed by the limits.
    assert layer.filter(1.2, 0.4, 0.0, None, None, None) == (0.0, 0.0)


def test_parameters_are_checked():
    with pytest.raises(ParameterError, match="safety.stale_after"):
        SafetyParams(stale_after=0.0)
    with pytest.raises(ParameterError, match="safety.margin"):
        SafetyParams(margin=-0.1)


def test_a_robot_wedged_against_a_wall_backs_off_then_the_controller_has_it_again():
    """Asked to drive and blocked for back_off_after s with no drive between (creeping and
    turning do not count), the layer backs the robot straight off for back_off_time."""
    layer = SafetyLayer()
    tip = np.array([[0.2, 0.05], [0.22, -0.05]])  # a wall's tip right in front
    commands = [(0.01 if k % 2 else 0.3, 1.0 if k % 2 else 0.0) for k in range(40)]
    out = [layer.filter(10.0 + 0.1 * k, v, w, tip, 10.0 + 0.1 * k, 10.0 + 0.1 * k)
           for k, (v, w) in enumerate(commands)]
    backing = [k for k, (v, _) in enumerate(out) if v < -1e-9]
    p = SafetyParams()
    assert backing and backing[0] * 0.1 >= p.back_off_after - 1e-9
    assert all(out[k] == (-p.back_off_speed, 0.0) for k in backing)
    assert layer.last_reason in ("blocked", "backing off")
    assert len(backing) == pytest.approx(p.back_off_time / 0.1, abs=1)
    assert out[-1][0] >= -1e-9  # after the back-off: the controller's (blocked) command again


def test_no_back_off_when_behind_is_blocked_or_the_robot_drove_meanwhile():
    p = SafetyParams()
    boxed = np.array([[0.2, 0.0], [-0.2, 0.0]])  # a wall in front and one behind
    layer = SafetyLayer()
    out = [layer.filter(10.0 + 0.1 * k, 0.3, 0.0, boxed, 10.0 + 0.1 * k, 10.0 + 0.1 * k)
           for k in range(40)]
    assert all(v == 0.0 for v, _ in out)
    # Blocked now and then, driving freely between: never wedged.
    layer, tip = SafetyLayer(), np.array([[0.2, 0.0]])
    for k in range(40):
        points = tip if k % 10 < 5 else np.zeros((0, 2))
        v, _ = layer.filter(10.0 + 0.1 * k, 0.3, 0.0, points, 10.0 + 0.1 * k, 10.0 + 0.1 * k)
        assert v >= 0.0
    with pytest.raises(ParameterError, match="safety.back_off_after"):
        SafetyParams(back_off_after=0.0)
    assert p.back_off_speed * p.back_off_time <= 0.3  # at most nav2's BackUp distance
