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
