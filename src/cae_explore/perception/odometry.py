"""Odometry fields to a planar pose, refusing what cannot be a pose.

A nav_msgs/Odometry pose is a position and a unit quaternion. The explorer and the policy
need ``(x, y, yaw)``: yaw is the heading of the quaternion's rotation (its z-y-x Euler
angle), which for the planar quaternions of a wheeled base is ``2 atan2(z, w)``. A
non-finite field or a quaternion far from unit length (a zero quaternion from an
uninitialised driver, say) raises :class:`OdometryError` instead of becoming yaw 0.
"""
import math

from ..errors import CaeError

NORM_TOLERANCE = 0.1  # |q| may differ from 1 by this much (float32 drivers, rounding)


class OdometryError(CaeError, ValueError):
    """Odometry that cannot be used as a pose (non-finite, or not a rotation)."""


def pose_from_fields(x, y, qx, qy, qz, qw):
    """``(x, y, yaw)`` in m and rad (yaw in [-pi, pi]) from a position and a quaternion."""
    values = (x, y, qx, qy, qz, qw)
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
        raise OdometryError(f"odometry pose has a non-finite or non-numeric field: {values}")
    norm = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    if abs(norm - 1.0) > NORM_TOLERANCE:
        raise OdometryError(f"odometry orientation is not a unit quaternion (norm {norm:.3g})")
    qx, qy, qz, qw = qx / norm, qy / norm, qz / norm, qw / norm
    yaw = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return float(x), float(y), yaw
