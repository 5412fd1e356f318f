"""A laser's mount on the robot from a 3D transform (what tf gives), as :func:`check_scan`
takes it: ``(x, y, yaw, upside_down)``.

The explorer and the policy work in the plane, so the laser's scan plane must be
horizontal: its z axis straight up (mounted normally) or straight down (upside down,
which mirrors the beam angles). A laser tilted further than ``max_tilt_deg`` from either
cannot be used as a planar scanner and raises :class:`MountError`. The transform is the
laser frame's pose in the robot's base frame (``lookup_transform(base, laser)``).
"""
import math

from ..errors import CaeError


class MountError(CaeError, ValueError):
    """A laser mount that a planar scan cannot come from."""


def mount_from_transform(x, y, z, qx, qy, qz, qw, max_tilt_deg=10.0):
    """``(x, y, yaw, upside_down)`` (m, m, rad, bool) of the laser frame in the base frame.

    Args:
        x, y, z: the laser frame's origin in the base frame, m (z is not used).
        qx, qy, qz, qw: its orientation, a unit quaternion (normalised here).
        max_tilt_deg: how far the scan plane may lean from the horizontal, deg.
    Raises:
        MountError: a non-finite or zero quaternion, or a tilted scan plane.
    """
    values = (x, y, z, qx, qy, qz, qw)
    if not all(math.isfinite(v) for v in values):
        raise MountError(f"laser mount transform has a non-finite field: {values}")
    norm = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    if norm < 1e-9:
        raise MountError("laser mount transform has a zero quaternion")
    qx, qy, qz, qw = qx / norm, qy / norm, qz / norm, qw / norm
    # The laser's x axis and the z component of its z axis, in the base frame.
    x_axis = (1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + qw * qz))
    z_up = 1 - 2 * (qx * qx + qy * qy)
    tilt = math.degrees(math.acos(min(1.0, abs(z_up))))
    if tilt > max_tilt_deg:
        raise MountError(f"the laser's scan plane leans {tilt:.1f} deg from the horizontal "
                         f"(at most {max_tilt_deg:g} deg for a planar scanner)")
    yaw = math.atan2(x_axis[1], x_axis[0])
    return float(x), float(y), yaw, z_up < 0
