"""Kinematics: exact arcs, limits, odometry apart from ground truth."""
import math

import pytest

from cae_explore.errors import ParameterError
from cae_explore.sim import RobotParams, Simulator, build_world
from cae_explore.sim.robot import integrate_arc, limit_velocity

OPEN = {"walls": [[[-50, -50], [50, -50], [50, 50], [-50, 50], [-50, -50]]], "start": [0, 0, 0]}
FAST = RobotParams(a_max=1e9, alpha_max=1e9, odometry="exact")  # no ramps: the command is the motion


def test_integrate_arc_matches_the_circle():
    v, w = 0.5, 0.25  # a circle of radius 2 m about (0, 2)
    for t in (0.1, 1.0, 3.7, 2 * math.pi / w):
        x, y, yaw = integrate_arc(0.0, 0.0, 0.0, v, w, t)
        assert x == pytest.approx(2.0 * math.sin(w * t), abs=1e-12)
        assert y == pytest.approx(2.0 - 2.0 * math.cos(w * t), abs=1e-12)
        assert math.cos(yaw) == pytest.approx(math.cos(w * t), abs=1e-12)
    x, y, _ = integrate_arc(1.0, 2.0, math.pi / 2, 0.3, 0.0, 2.0)
    assert (x, y) == (pytest.approx(1.0, abs=1e-12), pytest.approx(2.6, abs=1e-12))


def test_stepping_composes_to_the_same_arc():
    sim = Simulator(build_world(OPEN, "t.yaml", "."), robot=FAST)
    sim.reset(seed=0)
    for _ in range(50):
        result = sim.step(0.4, -0.3, 0.1)
    x, y, yaw = integrate_arc(0.0, 0.0, 0.0, 0.4, -0.3, 5.0)
    assert result.ground_truth.x == pytest.approx(x, abs=1e-9)
    assert result.ground_truth.y == pytest.approx(y, abs=1e-9)
    assert result.ground_truth.yaw == pytest.approx(yaw, abs=1e-9)
    assert result.time == pytest.approx(5.0)
    # Noise-free odometry starts at the origin of odom and follows the same arc.
    assert result.odom.x == pytest.approx(x, abs=1e-9)


def test_speed_and_acceleration_limits():
    params = RobotParams()
    assert limit_velocity(params, 0.0, 0.0, 5.0, -9.0, 10.0) == (params.v_max, -params.w_max)
    v, w = limit_velocity(params, 0.0, 0.0, 0.7, 1.0, 0.1)
    assert v == pytest.approx(params.a_max * 0.1) and w == pytest.approx(params.alpha_max * 0.1)


def test_odometry_drift_separates_odom_from_truth():
    robot = RobotParams(odom_drift_w=0.05)
    sim = Simulator(build_world(OPEN, "t.yaml", "."), robot=robot)
    sim.reset(seed=0)
    for _ in range(100):
        result = sim.step(0.3, 0.0, 0.1)
    assert result.ground_truth.yaw == pytest.approx(0.0, abs=1e-12)
    assert result.odom.yaw == pytest.approx(0.05 * 10.0, abs=0.02)
    assert abs(result.odom.y) > 0.1


def test_bad_commands_and_parameters_are_refused():
    sim = Simulator(build_world(OPEN, "t.yaml", "."))
    with pytest.raises(ParameterError, match="reset"):
        sim.step(0.1, 0.0)
    sim.reset(seed=0)
    for v, w in ((float("nan"), 0.0), (0.0, float("inf"))):
        with pytest.raises(ParameterError):
            sim.step(v, w)
    with pytest.raises(ParameterError, match="dt"):
        sim.step(0.1, 0.0, dt=0.0)
    assert sim.pose == [0.0, 0.0, 0.0]
    with pytest.raises(ParameterError, match="robot.radius"):
        RobotParams(radius=-0.1)
