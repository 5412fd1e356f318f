"""Planar rigid transforms (SE(2)), REP 103: x forward, y left, yaw counter-clockwise, rad.

A pose ``(x, y, yaw)`` is a frame's origin and heading in its parent frame. Points are
``(2,)`` or ``(N, 2)`` arrays, m. The arithmetic is written out (not a rotation-matrix
product) so that every caller gets the same floating-point result bit for bit.
"""
import math

import numpy as np


def to_local(pose, points):
    """Parent-frame points in the frame whose origin and heading are ``pose``."""
    x0, y0, yaw0 = pose
    p = np.asarray(points, np.float64)
    dx, dy = p[..., 0] - x0, p[..., 1] - y0
    c, s = math.cos(yaw0), math.sin(yaw0)
    out = np.empty(p.shape)  # (filled, not np.stack-ed: half the cost on a few points)
    out[..., 0] = c * dx + s * dy
    out[..., 1] = -s * dx + c * dy
    return out


def to_parent(pose, points):
    """Points given in the frame of ``pose`` expressed in its parent frame."""
    x0, y0, yaw0 = pose
    p = np.asarray(points, np.float64)
    c, s = math.cos(yaw0), math.sin(yaw0)
    px, py = p[..., 0], p[..., 1]
    out = np.empty(p.shape)
    out[..., 0] = x0 + c * px - s * py
    out[..., 1] = y0 + s * px + c * py
    return out


def yaw_of_quaternion(qz, qw):
    """The yaw, rad, of a rotation about z given by its quaternion's z and w."""
    return 2.0 * math.atan2(qz, qw)


def compose(a, b):
    """The pose ``b`` (given in the frame of ``a``) in ``a``'s parent frame: ``a * b``."""
    x, y = to_parent(a, (b[0], b[1]))
    return (float(x), float(y), wrap_angle(a[2] + b[2]))


def inverse(a):
    """The pose of ``a``'s parent frame in the frame of ``a``: ``a^-1``."""
    x, y = to_local(a, (0.0, 0.0))
    return (float(x), float(y), wrap_angle(-a[2]))


def wrap_angle(angle):
    """Angle wrapped into [-pi, pi), rad."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
