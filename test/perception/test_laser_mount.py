"""A laser mount from a 3D transform, as tf gives it."""
import math

import numpy as np
import pytest

from cae_explore.perception import check_scan
from cae_explore.perception.mount import MountError, mount_from_transform


def quaternion(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def test_level_mount_gives_position_and_yaw():
    x, y, yaw, upside = mount_from_transform(0.12, -0.05, 0.3, *quaternion(0, 0, 0.4))
    assert (x, y, upside) == (0.12, -0.05, False)
    assert yaw == pytest.approx(0.4)


def test_upside_down_mount_mirrors_beams_like_the_parameter():
    """Rolled over about its x axis and yawed by 0.4: a wall 2 m to the robot's left
    (+y) is seen by the laser at -(pi/2 - 0.4), which check_scan maps back to +pi/2."""
    mount = mount_from_transform(0.0, 0.0, 0.3, *quaternion(math.pi, 0, 0.4))
    assert mount[3] is True and mount[2] == pytest.approx(0.4)
    n = 361
    ranges = np.full(n, np.inf)
    laser_angle = -(math.pi / 2 - 0.4)   # where the laser itself sees the robot's +y
    ranges[int(round((laser_angle + math.pi) / (2 * math.pi / (n - 1))))] = 2.0
    beams = check_scan(-math.pi, 2 * math.pi / (n - 1), 0.05, 10.0, ranges, math.pi, mount)
    hit = beams.points()
    assert len(hit) == 1 and hit[0] == pytest.approx([0.0, 2.0], abs=0.03)


@pytest.mark.parametrize("rpy", [(0.3, 0, 0), (0, 0.3, 0), (math.pi - 0.3, 0, 1.0)])
def test_tilted_scan_planes_are_refused(rpy):
    with pytest.raises(MountError, match="leans"):
        mount_from_transform(0, 0, 0, *quaternion(*rpy))


def test_small_tilts_pass_and_bad_numbers_are_named():
    assert mount_from_transform(0, 0, 0, *quaternion(0.1, 0.05, 0))[3] is False
    with pytest.raises(MountError, match="zero quaternion"):
        mount_from_transform(0, 0, 0, 0, 0, 0, 0)
    with pytest.raises(MountError, match="non-finite"):
        mount_from_transform(math.nan, 0, 0, 0, 0, 0, 1)
