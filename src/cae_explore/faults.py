"""One log line per fault: when it starts and when it ends, never a stream.

A node watching its inputs (scans, odometry, the clock) reports each problem under a
source name and a kind. :class:`FaultLatch` says when a line is due: the first time a kind
of fault is seen for a source since the source was last good (so a driver flapping
between two errors gives two lines, not one per message), and once when the source is
good again. A robot integrator reading the log sees ``laser blind: ...`` and later
``laser good again``.
"""


class FaultLatch:
    """The kinds of fault each source (``"scan"``, ``"odom"``...) has had since it was good."""

    def __init__(self):
        self.active = {}  # source -> set of kinds (text)

    def report(self, source, kind):
        """Record a fault of ``kind`` for ``source``; True when it is new (a line is due)."""
        kinds = self.active.setdefault(source, set())
        new = kind not in kinds
        kinds.add(kind)
        return new

    def clear(self, source):
        """The source is good again: the kinds of fault that ended (a line is due), or None."""
        return self.active.pop(source, None)

    def any(self):
        """Whether any source has a fault now."""
        return bool(self.active)
