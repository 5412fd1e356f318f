"""The robot's odometry pose at a scan's own stamp, not at the newest odometry message.

A scan and the newest odometry are rarely from the same instant: the laser and the base
publish at their own rates, and a scan may wait in the subscriber queue while the robot
turns on. Marking a scan into the map with the newest pose smears every wall by
``turn rate x lag x range`` (1 rad/s x 50 ms x 10 m = 0.5 m), enough to close a corridor
on the map. :class:`PoseHistory` keeps the last ``keep`` seconds of odometry and gives the
pose at any stamp inside them by linear interpolation (yaw the short way round), or a
little past the newest one by extrapolating the last motion, as tf does with its buffer.
Stamps too old or too far ahead return None with ``reason`` set. Our design; the paper
says nothing about timing.
"""
import math
from collections import deque

from ..params import check_number


class PoseHistory:
    """Odometry poses ``(x, y, yaw)`` (m, rad) by stamp (s), oldest first.

    Args:
        keep: s of history kept behind the newest pose, (0, 60].
        max_extrapolation: s a stamp may lie past the newest pose (or before the oldest),
            [0, 1]; beyond it :meth:`at` returns None.
    """

    def __init__(self, keep=2.0, max_extrapolation=0.1):
        self.keep = check_number("pose_history.keep", keep, 0, 60, "s", low_open=True)
        self.max_extrapolation = check_number("pose_history.max_extrapolation",
                                              max_extrapolation, 0, 1, "s")
        self._poses = deque()  # (stamp, x, y, yaw)
        self.reason = None

    def __len__(self):
        return len(self._poses)

    def add(self, stamp, pose):
        """Append the pose at ``stamp``. The same stamp again replaces the newest pose; an
        older one clears the history first (a clock reset: the caller has already refused
        stamps merely out of order)."""
        if self._poses and stamp < self._poses[-1][0]:
            self._poses.clear()
        elif self._poses and stamp == self._poses[-1][0]:
            self._poses.pop()
        yaw = math.remainder(float(pose[2]), math.tau)  # [-pi, pi], as at() returns it
        self._poses.append((float(stamp), float(pose[0]), float(pose[1]), yaw))
        while self._poses[-1][0] - self._poses[0][0] > self.keep:
            self._poses.popleft()

    def at(self, stamp):
        """The ``(x, y, yaw)`` at ``stamp`` (s), or None (``reason`` says why)."""
        self.reason = None
        if not self._poses:
            self.reason = "no odometry yet"
            return None
        newest, oldest = self._poses[-1], self._poses[0]
        if stamp > newest[0] + self.max_extrapolation:
            self.reason = (f"stamp {stamp:.3f} s is {stamp - newest[0]:.3f} s past the newest "
                           f"odometry (limit {self.max_extrapolation:g} s)")
            return None
        if stamp < oldest[0] - self.max_extrapolation:
            self.reason = (f"stamp {stamp:.3f} s is older than the odometry kept "
                           f"({oldest[0]:.3f} s onwards)")
            return None
        if len(self._poses) == 1:
            return newest[1:]
        # The pair whose earlier sample is the newest at or before the stamp, searched newest
        # first (scans are a few odometry periods old at most); past either end, the end
        # pair extrapolates.
        for i in range(len(self._poses) - 1, 1, -1):
            if self._poses[i - 1][0] <= stamp:
                return _blend(self._poses[i - 1], self._poses[i], stamp)
        return _blend(oldest, self._poses[1], stamp)


def _blend(a, b, stamp):
    """The pose at ``stamp`` on the straight motion from sample a to sample b (either side)."""
    span = b[0] - a[0]
    f = (stamp - a[0]) / span if span > 0 else 1.0
    turn = math.remainder(b[3] - a[3], math.tau)
    yaw = math.remainder(a[3] + f * turn, math.tau)
    return a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), yaw
