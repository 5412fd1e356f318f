"""One log line per fault: when it starts and when it ends, never a stream.

A node watching its inputs (scans, odometry, the clock) reports each problem under a
source name. :class:`FaultLatch` says when a line is due: when a source's fault starts or
its cause changes, and once when the source is good again. A robot integrator reading the
log sees ``laser blind: ...`` and later ``scan: good again``, not one line per message.
"""


class FaultLatch:
    """The active fault of each source (``"scan"``, ``"odom"``, ``"clock"``...)."""

    def __init__(self):
        self.active = {}  # source -> cause (text)

    def report(self, source, cause):
        """Record ``cause`` for ``source``; True when it is new (a line is due)."""
        new = self.active.get(source) != cause
        self.active[source] = cause
        return new

    def clear(self, source):
        """The source is good again: the cause that ended (a line is due), or None."""
        return self.active.pop(source, None)

    def any(self):
        """Whether any source has a fault now."""
        return bool(self.active)
