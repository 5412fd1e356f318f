"""OdometryGate: what both nodes refuse in an odometry stream, and why."""
import math

from cae_explore.perception import OdometryGate

UNIT = (0.0, 0.0, 0.0, 1.0)  # qx, qy, qz, qw: yaw 0


def test_a_good_stream_passes_with_its_yaw():
    gate = OdometryGate(max_jump=1.0)
    assert gate.accept(1.0, 0.0, 0.0, *UNIT) == (0.0, 0.0, 0.0)
    half = math.sqrt(0.5)
    x, y, yaw = gate.accept(1.1, 0.3, 0.1, 0.0, 0.0, half, half)
    assert (x, y) == (0.3, 0.1) and abs(yaw - math.pi / 2) < 1e-12 and gate.reason is None


def test_a_jump_is_refused_and_the_last_pose_kept():
    gate = OdometryGate(max_jump=0.5)
    gate.accept(1.0, 0.0, 0.0, *UNIT)
    assert gate.accept(1.1, 3.0, 4.0, *UNIT) is None
    assert gate.reason == "jumped 5.00 m in one message (more than 0.5 m)" and gate.jumped
    assert gate.pose == (0.0, 0.0, 0.0)
    assert gate.accept(1.2, 0.4, 0.0, *UNIT) == (0.4, 0.0, 0.0)  # measured from the last good


def test_old_stamps_and_bad_fields_are_refused_with_the_reason():
    gate = OdometryGate(max_jump=1.0)
    gate.accept(2.0, 0.0, 0.0, *UNIT)
    assert gate.accept(1.5, 0.1, 0.0, *UNIT) is None and "older than the last" in gate.reason
    assert gate.accept(2.1, math.nan, 0.0, *UNIT) is None and "non-finite" in gate.reason
    assert not gate.jumped  # a bad pose is not blamed on the jump limit
    assert gate.accept(2.2, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0) is None
    assert "unit quaternion" in gate.reason
    assert gate.accept(math.inf, 0.1, 0.0, *UNIT) is None and "not finite" in gate.reason
    assert gate.accept(2.3, 0.1, 0.0, *UNIT) == (0.1, 0.0, 0.0)
