"""The robot's positions over the last few seconds and their spread, in O(1) per step.

The explorer asks every scan whether the robot is frozen (the spread of its recent
positions small); at 40 Hz and a 20 s window that is 800 positions, too many to turn into
an array each time. Running sums of the offsets from a reference point (the first
position after a clear, so that the sums stay small and exact enough) give the same
standard deviations to ~1e-12 m.
"""
import math
from collections import deque


class PositionWindow:
    """Positions ``(t, x, y)`` (s, m, m) newer than ``seconds`` before the latest one."""

    def __init__(self, seconds):
        self.seconds = float(seconds)
        self.clear()

    def clear(self):
        self._items = deque()
        self._ref = None
        self._sx = self._sy = self._sxx = self._syy = 0.0

    def __len__(self):
        return len(self._items)

    def add(self, t, x, y):
        if self._ref is None:
            self._ref = (x, y)
        dx, dy = x - self._ref[0], y - self._ref[1]
        self._items.append((t, dx, dy))
        self._sx, self._sy = self._sx + dx, self._sy + dy
        self._sxx, self._syy = self._sxx + dx * dx, self._syy + dy * dy
        while self._items[0][0] < t - self.seconds:
            _, ox, oy = self._items.popleft()
            self._sx, self._sy = self._sx - ox, self._sy - oy
            self._sxx, self._syy = self._sxx - ox * ox, self._syy - oy * oy

    def span(self):
        """Time from the oldest to the newest position held, s (0 when empty)."""
        return self._items[-1][0] - self._items[0][0] if self._items else 0.0

    def std(self):
        """Population standard deviations ``(x, y)`` of the positions held, m."""
        n = len(self._items)
        if n == 0:
            return 0.0, 0.0
        mx, my = self._sx / n, self._sy / n
        return (math.sqrt(max(self._sxx / n - mx * mx, 0.0)),
                math.sqrt(max(self._syy / n - my * my, 0.0)))
