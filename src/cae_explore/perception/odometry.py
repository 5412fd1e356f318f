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

    A jump is not a lock-out: when the messages after it agree with each other (each
    within ``max_jump`` of the one before) for ``settle_time`` s, the new stream is
    accepted (``resettled`` then holds the size of the jump, m, for the node's log and
    its pose history). A lone corrupt message is still refused. Our choice of policy.

    ``accept(...)`` returns ``(x, y, yaw)`` or None; ``reason`` then says why.
    """

    def __init__(self, max_jump, settle_time=1.0):
        self.max_jump = float(max_jump)
        self.settle_time = float(settle_time)
        self.stamps = StampOrder()
        self.pose = None  # the last accepted
        self.reason = None
        self.jumped = False  # the last refusal was a jump (not a stamp or a bad pose)
        self.resettled = None  # m: the last accepted pose ended a jump this large
        self._candidate = None  # (pose, since): the stream after a jump, not yet accepted

    def accept(self, stamp, x, y, qx, qy, qz, qw, now=None):
        """The pose of a message stamped ``stamp`` (s) with these fields, or None.

        ``now``: s when it arrived (the settle time is measured on it); default the stamp.
        """
        now = stamp if now is None else now
        self.reason, self.jumped, self.resettled = None, False, None
        if not self.stamps.accept(stamp):
            self.reason = self.stamps.reason
            return None
        try:
            pose = pose_from_fields(x, y, qx, qy, qz, qw)
        except OdometryError as exc:
            self.reason = str(exc)
            return None
        if self.pose is not None:
            jump = _distance(pose, self.pose)
            if jump > self.max_jump:
                return self._after_jump(pose, jump, now)
        self.pose, self._candidate = pose, None
        return pose

    def reset(self):
        """Forget every earlier message (the clock moved back: a new run)."""
        self.stamps = StampOrder()
        self.pose = self._candidate = None

    def _after_jump(self, pose, jump, now):
        candidate = self._candidate
        if candidate is not None and _distance(pose, candidate[0]) <= self.max_jump:
            self._candidate = (pose, candidate[1])
            if now - candidate[1] >= self.settle_time:
                self.pose, self._candidate, self.resettled = pose, None, jump
                return pose
        else:
            self._candidate = (pose, now)
        self.reason = (f"jumped {jump:.2f} m in one message (more than {self.max_jump:g} m); "
                       f"a new stream is accepted once it holds for {self.settle_time:g} s")
        self.jumped = True
        return None


def _distance(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])
