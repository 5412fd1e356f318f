"""Message stamps that go backwards: drop the stale message, or follow a clock reset.

A driver that reorders messages, or two publishers on one topic, can deliver a message
older than the last one used; acting on it would step the robot's state back in time.
:class:`StampOrder` drops such a message. A jump back by more than ``reset_after`` s is
a clock reset (a simulator or a bag restarting), which is followed. A zero stamp (unset
by the driver) is accepted without ordering. Our choice of policy.
"""
import math


class StampOrder:
    """Accept or drop stamps (s) in arrival order; ``reason`` says why the last was dropped."""

    def __init__(self, reset_after=1.0):
        self.reset_after = float(reset_after)
        self.last = None
        self.reason = None

    def accept(self, stamp):
        """True when a message stamped ``stamp`` (s) may be used."""
        self.reason = None
        if not math.isfinite(stamp):
            self.reason = f"stamp is not finite ({stamp})"
            return False
        if stamp == 0.0:
            return True
        if self.last is not None and stamp < self.last:
            if self.last - stamp <= self.reset_after:
                self.reason = f"stamp {stamp:.3f} s is older than the last one ({self.last:.3f} s)"
                return False
        self.last = stamp
        return True


class ClockWatch:
    """Notice the ROS clock moving backwards (a simulator, Gazebo world or looping bag
    restarting) so a node can clear its histories, as amcl and move_base do.

    ``moved_back(now)`` is True once for each jump back of more than ``tolerance`` s;
    ``jump`` then holds its size (s). Our choice: 0.0 s tolerance, since ROS time from
    ``/clock`` or the wall clock never runs backwards in normal operation.
    """

    def __init__(self, tolerance=0.0):
        self.tolerance = float(tolerance)
        self.last = None
        self.jump = 0.0

    def moved_back(self, now):
        """Whether ROS time ``now`` (s) lies before the last time seen."""
        back = self.last is not None and now < self.last - self.tolerance
        self.jump = self.last - now if back else 0.0
        self.last = now
        return back
