"""Odometry fields to a planar pose, refusing what cannot be a pose.

A nav_msgs/Odometry pose is a position and a unit quaternion. The explorer and the policy
need ``(x, y, yaw)``: yaw is the heading of the quaternion's rotation (its z-y-x Euler
angle), which for the planar quaternions of a wheeled base is ``2 atan2(z, w)``. A
non-finite field or a quaternion far from unit length (a zero quaternion from an
uninitialised driver, say) raises :class:`OdometryError` instead of becoming yaw 0.
:class:`OdometryGate` is the whole check both nodes make on each message.
"""
import math

from ..errors import CaeError
from .stamps import StampOrder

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


class OdometryGate:
    """Each odometry message's checks before a node uses it, in order: its stamp is not
    older than the last one (:class:`~.stamps.StampOrder`), its fields make a pose, and
    the pose is at most ``max_jump`` m from the last accepted one (a relocalising driver
    or a corrupt message; the node keeps the last pose, which then goes stale).

    ``accept(...)`` returns ``(x, y, yaw)`` or None; ``reason`` then says why.
    """

    def __init__(self, max_jump):
        self.max_jump = float(max_jump)
        self.stamps = StampOrder()
        self.pose = None  # the last accepted
        self.reason = None
        self.jumped = False  # the last refusal was a jump (not a stamp or a bad pose)

    def accept(self, stamp, x, y, qx, qy, qz, qw):
        """The pose of a message stamped ``stamp`` (s) with these fields, or None."""
        self.reason, self.jumped = None, False
        if not self.stamps.accept(stamp):
            self.reason = self.stamps.reason
            return None
        try:
            pose = pose_from_fields(x, y, qx, qy, qz, qw)
        except OdometryError as exc:
            self.reason = str(exc)
            return None
        if self.pose is not None:
            jump = math.hypot(pose[0] - self.pose[0], pose[1] - self.pose[1])
            if jump > self.max_jump:
                self.reason = f"jumped {jump:.2f} m in one message (more than {self.max_jump:g} m)"
                self.jumped = True
                return None
        self.pose = pose
        return pose
