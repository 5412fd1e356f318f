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
    assert gate.reason.startswith("jumped 5.00 m in one message (more than 0.5 m)") and gate.jumped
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


def test_a_new_stream_after_a_jump_is_accepted_once_it_has_held_for_the_settle_time():
    gate = OdometryGate(max_jump=0.5, settle_time=1.0)
    gate.accept(1.0, 0.0, 0.0, *UNIT)
    # The driver relocalised 9 m away and carries on from there, 0.1 m per 0.2 s.
    refused = [gate.accept(1.0 + 0.2 * k, 9.0 + 0.1 * k, 0.0, *UNIT) for k in range(1, 6)]
    assert refused == [None] * 5 and gate.jumped and "1 s" in gate.reason
    pose = gate.accept(2.2, 9.6, 0.0, *UNIT)  # 1.0 s after the first of the new stream
    assert pose == (9.6, 0.0, 0.0) and gate.resettled > 8.9 and gate.pose == pose
    assert gate.accept(2.4, 9.7, 0.0, *UNIT) == (9.7, 0.0, 0.0) and gate.resettled is None


def test_a_lone_bad_message_never_starts_a_new_stream():
    gate = OdometryGate(max_jump=0.5, settle_time=0.5)
    gate.accept(0.0, 0.0, 0.0, *UNIT)
    for k in range(1, 20):  # every other message is corrupt, each far from the last
        bad = gate.accept(0.1 * k, 50.0 * (k % 2) * k, 0.0, *UNIT) if k % 2 else None
        good = gate.accept(0.1 * k + 0.05, 0.01 * k, 0.0, *UNIT)
        assert bad is None and good == (0.01 * k, 0.0, 0.0)


def test_the_settle_time_is_measured_on_arrival_when_given():
    gate = OdometryGate(max_jump=0.5, settle_time=1.0)
    gate.accept(0.0, 0.0, 0.0, *UNIT, now=100.0)
    assert gate.accept(0.0, 5.0, 0.0, *UNIT, now=100.1) is None  # zero stamps (unset)
    assert gate.accept(0.0, 5.0, 0.0, *UNIT, now=100.6) is None
    assert gate.accept(0.0, 5.0, 0.0, *UNIT, now=101.2) == (5.0, 0.0, 0.0)


def test_reset_forgets_the_stream_and_its_stamps():
    gate = OdometryGate(max_jump=0.5)
    gate.accept(50.0, 0.0, 0.0, *UNIT)
    gate.reset()
    assert gate.accept(1.0, 9.0, 0.0, *UNIT) == (9.0, 0.0, 0.0)  # older stamp, far away
