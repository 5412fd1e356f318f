"""Progress toward the goal, whatever the robot is doing: the explorer's stall watch.

The robot makes progress while any of four measures beats its best so far by more than
its step: its distance to the goal over the built map (m), the map's known area (m^2),
the best open candidate's heuristic cost without its robot-distance term (m), and, while
it follows a path to a frontier, what is left of that path (m; a best per frontier, so
that going back to one already approached is no progress). A robot driving to and fro
along a corridor, or turning round a dead end it has mapped, beats none of them, however
far it drives; one exploring grows the area, one on its way shortens a distance, one
driving back across the known map to a far frontier shortens its path. The measures
come when the explorer has them at hand (the map distances and the costs on the scans
that rank the candidates, the area while the map's export is current), so watching
costs no extra Dijkstra. Stalled: no measure has improved for ``window`` s. The measures,
steps and window are our choice: the paper only watches for a frozen robot.
"""
import math
from dataclasses import dataclass

from ..params import check_number

MEASURES = ("goal_distance", "known_area", "best_cost", "frontier")


@dataclass(frozen=True)
class ProgressParams:
    """Attributes:
        window: stalled after this long without progress, s. Longer than a drive back
            across the known map to a far frontier (60 s is 30 m at the policy's
            0.5 m/s), shorter than the time-outs of the worlds (600 s).
        distance_step: the map distance to the goal improves when it falls this much
            below its best so far, m.
        area_step: the known area improves when it grows this much beyond its best, m^2
            (a 2 m stretch of a 1 m wide corridor).
        cost_step: the best open candidate's cost improves when it falls this much below
            its best so far, m.
        (A frontier's path improves by ``distance_step``, as the distance to the goal.)
    """

    window: float = 60.0
    distance_step: float = 0.5
    area_step: float = 2.0
    cost_step: float = 0.5

    def __post_init__(self):
        check_number("progress.window", self.window, 1.0, 1e5, "s")
        for name in ("distance_step", "cost_step"):
            check_number(f"progress.{name}", getattr(self, name), 0.0, 100.0, "m", low_open=True)
        check_number("progress.area_step", self.area_step, 0.0, 1e4, "m^2", low_open=True)

    def step(self, measure):
        """How much ``measure`` (one of :data:`MEASURES`) must beat its best by."""
        return {"goal_distance": self.distance_step, "known_area": self.area_step,
                "best_cost": self.cost_step, "frontier": self.distance_step}[measure]


class ProgressMonitor:
    """The best of each measure so far and when any last improved.

    Attributes:
        best: dict measure -> best value so far (distances and costs least, the area
            most); a measure not seen yet is absent. ``frontier_best``: dict frontier
            key -> the least path left to it so far, m.
        last_progress: time of the last improvement (or of the start / restart), s.
        longest_gap: the longest time between improvements so far, s (up to the last
            :meth:`observe`).
    """

    def __init__(self, params=ProgressParams(), time=0.0):
        self.params = params
        self.best = {}
        self.frontier_best = {}
        self.last_progress = float(time)
        self.longest_gap = 0.0

    def observe(self, time, goal_distance=None, known_area=None, best_cost=None,
                frontier=None):
        """Take the measures at hand (None: not measured now; ``inf`` distances and costs
        count as not measured); ``frontier``: ``(key, m left)`` of the path followed, the
        key naming its frontier (hashable). Returns whether any improved."""
        values = {"goal_distance": goal_distance, "known_area": known_area,
                  "best_cost": best_cost}
        improved = False
        for measure, value in values.items():
            improved |= self._beats(self.best, measure, measure, value)
        if frontier is not None:
            improved |= self._beats(self.frontier_best, frontier[0], "frontier", frontier[1])
        self.longest_gap = max(self.longest_gap, time - self.last_progress)
        if improved:
            self.last_progress = float(time)
        return improved

    def _beats(self, bests, key, measure, value):
        """Whether ``value`` of ``measure`` beats ``bests[key]`` by its step, which it then
        replaces (the first value of a key only sets its best)."""
        if value is None or not math.isfinite(value):
            return False
        best = bests.get(key)
        if best is None:
            bests[key] = float(value)
            return False
        # The area grows with progress, distances and costs shrink.
        gain = value - best if measure == "known_area" else best - value
        if gain > self.params.step(measure):
            bests[key] = float(value)
            return True
        return False

    def since_progress(self, time):
        """s since the last improvement."""
        return time - self.last_progress

    def stalled(self, time, since=-math.inf):
        """Whether no measure has improved for the window, counted from ``since`` (s)
        when that is later than the last improvement (a recovery step's start: its way
        may first lead away, and it has a window of its own)."""
        return time - max(self.last_progress, since) > self.params.window
