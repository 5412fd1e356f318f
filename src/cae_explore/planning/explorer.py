"""The exploration loop (the paper's Algorithm 2, reconstructed) as an explicit state machine.

Every scan: update the map (when the robot has moved or turned enough since the last map
update: ``map_update_*``), generate candidates (CAE clusters or GDAE POIs), update the
store (merge, prune, visit), then act on the state. A scan that ranks the candidates (a
selection, or the periodic check for a cheaper one) is neither matched nor mapped: a
selection that falls due on a mapped scan waits for the next one, driving on meanwhile.

* ``select``: the goal in sight becomes the waypoint; else the cheapest open candidate;
  with none open, turn on the spot once to look round; still none: ``frontier``.
* ``frontier``: follow a path over the built map to its best reachable frontier
  (:mod:`.frontier`), re-planned every ``frontier.replan_period``; back to ``select`` when
  the scan shows the goal, or when the periodic check (every ``reselect_period``) finds an
  open candidate clearly cheaper than the frontier by the same heuristic, or when no
  frontier is left and a candidate is open; no reachable frontier for
  ``frontier.give_up_after`` (turning on the spot, re-planning), or frontiers only through
  once-free occupied cells for ``frontier.vacated_give_up``: ``unreachable``.
* ``drive``: the local controller drives to the waypoint. Re-select when it is reached,
  becomes invalid (deleted), after ``reselect_period``, or when a clearly cheaper
  candidate appears.
* local optimum: no progress toward the goal for ``progress_timeout`` or a frozen robot
  (spread of recent positions below ``frozen_spread``): the area round the robot is
  blacklisted, the waypoint fails, and the robot follows a path over the built map to the
  frontier that best leads to the goal (``frontier`` state, candidates ignored until it
  is reached or given up on), or, with no frontier, backtracks to the best stored
  candidate.

The run ends with an outcome: ``reached`` (within ``goal_tolerance``), ``unreachable``
(nothing left to try), ``map_limit`` (the map would outgrow ``GridParams.max_size``),
``timeout`` or ``collision`` (the last two decided by the caller, which owns time limits
and contact, through :meth:`Explorer.finish`).
Poses come in the odom frame; everything else is in the map frame (REP 105): each scan that
goes into the map is first matched to it (:mod:`cae_explore.mapping.matching`), which keeps
the correction ``map -> odom`` (:attr:`Explorer.matcher`); the map frame starts as the odom
frame, and the goal is given in it. With ``matching.enabled`` false the two frames stay one;
with a SLAM node's map and ``map -> odom`` (:meth:`Explorer.use_slam`) the explorer uses
those and builds no map of its own.
Thresholds are our choice unless said (GDAE's published values are the starting points).
"""
import functools
import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..frames import to_local, to_parent, wrap_angle
from ..mapping import GridParams, MapBoundsError, OccupancyGrid
from ..mapping.matching import MatchParams, ScanMatcher
from ..params import check_choice, check_number
from ..perception import ClusterParams, PoiParams, cluster_candidates, gdae_points
from ..perception.people import PeopleParams, detect_people
from .frontier import (FrontierParams, carrot, plan_to_frontier, plan_to_frontier_through,
                       plan_to_goal)
from .position_window import PositionWindow
from .selection import SelectionParams, candidate_costs, point_costs
from .progress import ProgressMonitor, ProgressParams
from .store import FAILED, OPEN, VISITED, CandidateStore, StoreParams

SELECT, DRIVE, LOOK_AROUND, FRONTIER, DONE = "select", "drive", "look_around", "frontier", "done"
# The recovery ladder from a stall (see Explorer._recover), one rung per stall in a row.
RECOVERY_STEPS = ("switch", "frontier", "back_off", "blacklist")
EXPLORER_METHODS = ("cae", "gdae", "frontier")
MATCH_PEOPLE = PeopleParams()  # person-sized segments, as the tracker finds them


@dataclass(frozen=True)
class ExplorerParams:
    """Attributes (m, s unless said):
        method: ``cae`` (clusters + our heuristic), ``gdae`` (POIs + GDAE's heuristic) or
            ``frontier`` (no scan candidates: from frontier to frontier of the built map,
            as explore_lite explores, each chosen by the frontier planner's cost, until
            the goal is in sight or no frontier is left; a baseline, and the measure of
            how long driving to every reachable frontier takes).
        goal_tolerance: the goal counts as reached this near (GDAE 1.5 m).
        reach_radius: a waypoint counts as reached this near (GDAE 1.0 m).
        goal_sight_range: the goal becomes the waypoint when in line of sight this near.
        reselect_period: re-run the selection this often while driving.
        progress_timeout, progress_delta: no progress = the best distance to the goal has
            not shrunk by progress_delta within progress_timeout.
        frozen_window, frozen_spread: frozen = the std of the last frozen_window seconds
            of x and y both below frozen_spread (GDAE: 400 steps, 0.16 m).
        blacklist_radius: radius of the area given up on at a local optimum.
        look_around_time: how long to turn on the spot when no candidate is open.
        waypoint_timeout: give up on one waypoint after this long (GDAE: 700 steps).
        progress: the stall watch (:class:`~.progress.ProgressParams`): no progress in the
            map distance to the goal, the known area or the best candidate's cost for its
            window, whatever the robot does, takes the next step of the recovery ladder.
        back_off_distance: the ladder's ``back_off`` drives back along the robot's own
            track to its last point this far from the robot, m (our choice).
        map_update_distance, map_update_angle (rad), map_update_period: a scan goes into
            the map only when the robot has moved or turned this much, or this long has
            passed, since the last one that did (gmapping's linearUpdate, angularUpdate
            and temporalUpdate). Candidates come from every scan. All 0 (the default):
            every scan updates the map. 0.25 m / 0.25 rad / 1 s made the headless
            cafeteria trial ~25% faster but changed the exploration (the selection reads
            the map), for the worse in 2 of 5 cafeteria runs; for lasers much faster
            than 10 Hz.
        known_way_ratio: CAE drives the goal's own way over the known free cells of the
            built map (the frontier planner's traversable cells) once the goal's cell is
            known free and that way is at most this times the map distance to the goal
            with unknown cells passable (0: never), instead of choosing among the
            candidates: in the TurtleBot3 world, all of it mapped, the candidates left had
            led the robot round the pillars away from a goal 2.5 m off (our choice).
    """

    method: str = "cae"
    goal_tolerance: float = 1.0
    reach_radius: float = 0.75
    goal_sight_range: float = 5.0
    reselect_period: float = 2.0
    progress_timeout: float = 40.0
    progress_delta: float = 0.5
    frozen_window: float = 20.0
    frozen_spread: float = 0.16
    blacklist_radius: float = 1.5
    look_around_time: float = 8.0
    waypoint_timeout: float = 60.0
    back_off_distance: float = 2.0
    map_update_distance: float = 0.0
    map_update_angle: float = 0.0
    map_update_period: float = 0.0
    known_way_ratio: float = 1.5
    clusters: ClusterParams = field(default_factory=ClusterParams)
    poi: PoiParams = field(default_factory=PoiParams)
    store: StoreParams = field(default_factory=StoreParams)
    selection: SelectionParams = None
    grid: GridParams = field(default_factory=GridParams)
    matching: MatchParams = field(default_factory=MatchParams)
    frontier: FrontierParams = field(default_factory=FrontierParams)
    progress: ProgressParams = field(default_factory=ProgressParams)

    def __post_init__(self):
        check_choice("explorer.method", self.method, set(EXPLORER_METHODS))
        for name in ("goal_tolerance", "reach_radius", "goal_sight_range", "reselect_period",
                     "progress_timeout", "progress_delta", "frozen_window", "frozen_spread",
                     "blacklist_radius", "look_around_time", "waypoint_timeout",
                     "back_off_distance"):
            check_number(f"explorer.{name}", getattr(self, name), 0, 1e6, low_open=True)
        check_number("explorer.map_update_distance", self.map_update_distance, 0, 10, "m")
        check_number("explorer.map_update_angle", self.map_update_angle, 0, math.pi, "rad")
        check_number("explorer.map_update_period", self.map_update_period, 0, 60, "s")
        check_number("explorer.known_way_ratio", self.known_way_ratio, 0, 100)
        if self.selection is None:  # each method uses its own heuristic unless told
            heuristic = "gdae" if self.method == "gdae" else "cae"  # (frontier: unused)
            object.__setattr__(self, "selection", SelectionParams(heuristic=heuristic))

    def for_robot(self, radius):
        """These parameters for a robot of footprint ``radius``, m (the candidates'
        clearance and the frontier planner's inflation start from it)."""
        return replace(self, clusters=replace(self.clusters, robot_radius=radius),
                       frontier=replace(self.frontier, robot_radius=radius))


@dataclass
class Decision:
    """What the explorer wants now: drive to ``waypoint`` (map xy), turn on the spot
    (``turn`` rad/s), or stop (``done`` with ``outcome``)."""

    state: str
    waypoint: object = None
    turn: float = 0.0
    outcome: str = None


def path_left(path, xy):
    """m of the path ``(K, 2)`` left from its vertex nearest ``xy`` ``(2,)`` to its end."""
    path = np.asarray(path, np.float64)
    nearest = int(np.argmin(np.hypot(*(path - xy).T)))
    return float(np.hypot(*np.diff(path[nearest:], axis=0).T).sum())


class Explorer:
    """Goal-directed exploration state; call :meth:`update` with every scan."""

    def __init__(self, goal_xy, params=ExplorerParams()):
        self.params = params
        self.goal = np.asarray(goal_xy, np.float64)
        self.store = CandidateStore(params.store)
        self.grid = OccupancyGrid(params.grid)
        self.matcher = ScanMatcher(params.matching)
        self.pose = None  # the robot's (x, y, yaw) in the map frame at the last update
        self.external = False  # the map and map -> odom come from a SLAM node (use_slam)
        self.state = SELECT
        self.waypoint = None
        self.waypoint_id = None  # store id, or None when the waypoint is the goal
        self.outcome = None
        self.blacklist = []
        self._goal_blocked = []  # (x, y, radius): areas where driving straight to the goal
        # ended in a local optimum (the goal is not taken as in sight there)
        self.trajectory = []
        self.distance = 0.0  # m driven, by odometry
        self._odom_xy = None  # the odometry's position at the last update
        self._history = PositionWindow(params.frozen_window)
        self._best_goal_distance = math.inf
        self._last_progress = 0.0
        self._selected_at = -math.inf
        self._checked_at = -math.inf
        self._look_started = None
        self._looked = False
        self._mapped_at = None         # (time, x, y, yaw) of the last scan put in the map
        self.frontier_path = None      # (K, 2) while following a path to a frontier
        self._frontier_excluded = []   # frontier targets reached or given up on
        self._frontier_arrived = []  # those of them reached: looked at from up close, and
        # still frontiers, they are no way on (never forgotten, see _forget_exclusions)
        self._frontier_failures = []  # [xy (2,), times given up on] per frontier given
        # up on (stalled or overdue), for _forget_exclusions
        self._forgot_at = None  # time the exclusions were last forgotten (None: never)
        self._path_to_goal = False  # the path followed leads to the goal, not a frontier
        self._sealed_since = None  # time since which no way over the map reaches the goal
        self._sealed_checked = -math.inf  # time of the last frontier plan checking that
        self._frontier_planned = self._frontier_since = -math.inf
        self._frontier_timed = np.zeros(2)  # the target when _frontier_since began
        self._frontier_committed = False  # escaping a local optimum: follow to the end
        self._frontier_failing_since = None  # time of the first of the plans in a row that
        # found no frontier (None: the last plan found one)
        self._vacated_since = None  # time of the first of the plans in a row that found
        # a frontier only through once-free occupied cells (None: the last plan did not)
        self._frontier_anchor, self._frontier_moved = np.zeros(2), -math.inf  # stall watch
        self._costs_memo = None  # (key, map data, Ranking) of the last open_costs call
        self._frontier_memo = None  # (key, map data, path) of the last best_frontier call
        self.progress = None  # ProgressMonitor, from the first update
        self._measured = {}  # progress measures taken since the last update's watch
        self.recoveries = []  # [time s, step, outcome]: each recovery step from a stall;
        # outcome None while it runs, then "progress" or "stalled" (the next step taken)

    # ------------------------------------------------------------------ public

    def update(self, time, odom_pose, beams):
        """One exploration step.

        Args:
            time: s (monotonic, the caller's clock).
            odom_pose: robot ``(x, y, yaw)`` in the odom frame.
            beams: :class:`~cae_explore.perception.Beams` of the latest scan.
        Returns:
            :class:`Decision` (its waypoint in the map frame; :meth:`to_odom` converts).
        """
        if self.state == DONE:
            return Decision(DONE, outcome=self.outcome)
        hits = beams.points()
        # The known area, for the stall watch, while the last scans' export is current
        # (before this scan goes into the map): then it costs nothing.
        area = self.grid.known_area(current_only=True)
        if area is not None:
            self._measured["known_area"] = area
        # One heavy job per scan: an update that ranks the candidates (the map distances,
        # about 2-4 ms), to check for a cheaper one or to select, uses its scan for nothing
        # else (no match, about 2 ms, no map update; a check takes no new candidates
        # either); the next scan does. All at once had put the update's p99 at 6-8 ms
        # (bench/bench_explorer.py).
        checking = ((self.state == DRIVE or self._frontier_weighable())
                    and time - self._checked_at >= self.params.reselect_period)
        selecting = self._mapped_at is not None and self._selection_due()
        mapped = (not self.external and not checking and not selecting
                  and self._map_due(time, odom_pose))
        # Matched only when the scan goes into the map: the map then takes the new pose.
        pose = (self._match(time, odom_pose, beams, hits) if mapped
                else self.matcher.to_map(odom_pose))
        self.pose = pose
        x, y, yaw = pose
        robot = np.array([x, y])
        self._track(time, robot, odom_pose)
        def to_odom(points):  # robot-frame points (K, 2) -> map frame
            return to_parent(pose, np.asarray(points, np.float64).reshape(-1, 2))
        if mapped:
            self._mapped_at = (time, *odom_pose)
            try:
                self.grid.update(pose, hits, beams.angle[beams.open], laser_xy=beams.origin,
                                 open_range=beams.range_max)
            except MapBoundsError:
                return self.finish("map_limit")
        if not checking and self.params.method != "frontier":
            found = (cluster_candidates(beams, self.params.clusters)
                     if self.params.method == "cae" else gdae_points(beams, self.params.poi))
            self.store.add(to_odom(found.xy), found.kind, time)
            self.store.prune(to_odom(hits))
        self.store.visit(robot)

        if np.hypot(*(self.goal - robot)) <= self.params.goal_tolerance:
            return self.finish("reached")
        # Worked out once per scan, when first asked (an escape, which changes it, comes
        # before any ask in the same scan).
        goal_in_sight = functools.lru_cache(maxsize=None)(
            lambda: self._goal_in_sight(robot, beams, pose))
        if self._watch_progress(time):
            self._recover(time, robot)
        if self._map_says_unreachable(time, robot):
            return self.finish("unreachable")
        if self.state == FRONTIER:
            if checking:
                self._checked_at = time
            if (goal_in_sight() and not self._path_to_goal) or self._leave_frontier(checking, robot):
                self._drop_path()
                self.state = SELECT
            else:
                decision = self._follow_frontier(time, robot)
                if decision is not None:
                    return decision
        if self._stuck(time, robot):
            self._escape(time, robot)
        if self.state == DRIVE and self._must_reselect(time, robot):
            self.state = SELECT
        if checking and self.state == DRIVE:  # (still driving: not stuck, nothing reached)
            self._checked_at = time
            # (with the goal cut off, a frontier replaces the candidate: _frontier_while_sealed)
            to_frontier = self.waypoint_id is not None and self._frontier_while_sealed(time, robot)
            if not to_frontier and self._cheaper_exists(robot):
                self.state = SELECT
        if mapped and self._selection_due() and not goal_in_sight():
            return self._deferred()  # the next scan ranks the candidates (see above)
        if self.state in (SELECT, LOOK_AROUND):
            self._select(time, robot, goal_in_sight())
        if self.state == FRONTIER:
            decision = self._follow_frontier(time, robot)
            if decision is not None:
                return decision
            if mapped and self._selection_due() and not goal_in_sight():
                return self._deferred()
            self._select(time, robot, goal_in_sight())
            if self.state == FRONTIER:  # nothing open: the last resort takes over
                return self._follow_frontier(time, robot)
        if self.state == LOOK_AROUND:
            if time - self._look_started > self.params.look_around_time:
                return self._follow_frontier(time, robot)
            return Decision(LOOK_AROUND, turn=1.0)
        if self.state == DONE:
            return Decision(DONE, outcome=self.outcome)
        return Decision(DRIVE, waypoint=self.waypoint.copy())

    def open_costs(self, robot):
        """``(indices, costs)``: the store's open candidates and their heuristic costs
        (:func:`~.selection.candidate_costs`) for the robot at ``robot`` (odom xy, m).

        Remembered until the robot, the store, the map or the blacklist change:
        the map distances cost a Dijkstra, and one update may ask twice (a cheaper
        candidate found, then the selection)."""
        idx = self.store.open_indices()
        data = self.grid.to_msg_data()  # replaced, not changed in place, when the map changes
        key = (float(robot[0]), float(robot[1]), self.store.ids.tobytes(),
               self.store.state.tobytes(), len(self.blacklist))
        memo = self._costs_memo
        if memo is None or memo[0] != key or memo[1] is not data:
            ranking = candidate_costs(self.params.selection, self.store, idx, robot,
                                      self.goal, self.grid, self.blacklist, detail=True)
            costs = ranking.costs
            self._costs_memo = memo = (key, data, ranking)
            # (The best candidate's cost without its robot distance: driving toward any
            # candidate is no progress.)
            self._measured.update(goal_distance=ranking.to_goal, best_cost=float(
                (costs - ranking.near).min()) if len(costs) else None)
        return idx, memo[2].costs

    def _best_frontier(self, robot):
        """:func:`~.frontier.plan_to_frontier` from ``robot`` past the frontiers excluded,
        remembered until the robot, the map or the exclusions change: a selection may
        ask twice (with the goal cut off, then against the best candidate)."""
        data = self.grid.to_msg_data()  # replaced, not changed in place, when the map changes
        key = (float(robot[0]), float(robot[1]),
               tuple(tuple(xy) for xy in self._frontier_excluded))
        memo = self._frontier_memo
        if memo is None or memo[0] != key or memo[1] is not data:
            path = plan_to_frontier(self.grid, robot, self.goal, self.params.frontier,
                                    self._frontier_excluded)
            self._frontier_memo = memo = (key, data, path)
        return memo[2]

    def stall_report(self, time):
        """``(since_progress s, longest_no_progress s, stalls, recovery, recovery_outcome)``
        for the status (zeros and "" before the first update and without stalls)."""
        if self.progress is None:
            return 0.0, 0.0, 0, "", ""
        since = self.progress.since_progress(time)
        last = self.recoveries[-1] if self.recoveries else ["", "", ""]
        return (since, max(self.progress.longest_gap, since), len(self.recoveries), last[1],
                "" if not self.recoveries else (last[2] or "running"))

    def _watch_progress(self, time):
        """Take the progress measures at hand (those of the last scans' rankings, and
        the known area of the last export); returns whether the robot is stalled (no
        measure improved for the window)."""
        if self.progress is None:
            self.progress = ProgressMonitor(self.params.progress, time)
        measures, self._measured = self._measured, {}
        to_goal = measures.get("goal_distance")
        if to_goal is not None and math.isfinite(to_goal):
            self._sealed_since = None
        elif to_goal is not None and self._sealed_since is None:
            self._sealed_since = time
        if self.state == FRONTIER and self.frontier_path is not None:
            path = self.frontier_path
            # (Keyed by the frontier's metre cell: a re-plan moves it by centimetres.)
            measures["frontier"] = (tuple(np.round(path[-1]).astype(int)),
                                    path_left(path, self.pose[:2]))
        last = self.recoveries[-1] if self.recoveries else None
        if self.progress.observe(time, **measures) and last is not None and last[2] is None:
            last[2] = "progress"
        return self.progress.stalled(time, since=-math.inf if last is None else last[0])

    def _recover(self, time, robot):
        """A stall: the next step of the ladder (the first after progress). A frontier
        being followed is given up on (excluded) whatever the step. ``switch``: the
        waypoint fails, and the robot follows a path over the known free cells to the goal
        if there is one (a small world all mapped, the goal behind pillars: 95-145 s
        without progress among used-up candidates), else selects anew; ``frontier``:
        blacklist round the robot and follow the map to the frontier that best leads to
        the goal (an escape); ``back_off``: drive back along the robot's own track
        (``back_off_distance``), then select; ``blacklist``: a twice as wide area round
        the robot is given up on, and select. (Frontiers given up on are tried again
        only before ``unreachable``: :meth:`_forget_exclusions`.)"""
        last = self.recoveries[-1] if self.recoveries else None
        if last is not None and last[2] is None:
            last[2] = "stalled"
        climb = last is not None and last[2] == "stalled"
        step = RECOVERY_STEPS[(RECOVERY_STEPS.index(last[1]) + 1) % len(RECOVERY_STEPS)
                              if climb else 0]
        self.recoveries.append([float(time), step, None])
        self._history.clear()
        if self.state == FRONTIER and self.frontier_path is not None:
            self._give_up_frontier(self.frontier_path[-1])
        self._drop_path()
        if step == "frontier":
            self._escape(time, robot)
            return
        if step == "back_off":
            self.waypoint, self.waypoint_id = self._track_back(robot), None
            self._begin_drive(time)
            return
        self._set_waypoint_state(FAILED)
        to_goal = self._plan_to_goal(robot) if step == "switch" else None
        if to_goal is not None and len(to_goal) >= 2:  # the goal over known free cells
            self.state = FRONTIER
            self._follow_path(time, robot, to_goal, to_goal=True)
            return
        if step == "blacklist":
            r = 2.0 * self.params.blacklist_radius
            self.blacklist.append((robot[0], robot[1], r))
            self.store.fail_area(robot, r)
        self.state = SELECT

    def _track_back(self, robot):
        """``(2,)`` the last point of the robot's track at least ``back_off_distance``
        from it (the first point when none is; the robot's own before any), m."""
        reach = self.params.back_off_distance
        for _, x, y in reversed(self.trajectory):
            if math.hypot(x - robot[0], y - robot[1]) >= reach:
                return np.array([x, y])
        return np.array(self.trajectory[0][1:]) if self.trajectory else np.array(robot)

    def _match(self, time, odom_pose, beams, hits):
        """The scan-matched map pose, from the hits that are not on people: a person
        walking with the robot, mapped a scan ago, dragged the match along with them."""
        if not self.params.matching.enabled:
            return self.matcher.to_map(odom_pose)
        people = detect_people(beams, self.matcher.to_map(odom_pose), MATCH_PEOPLE, self.grid)
        return self.matcher.match(odom_pose, hits[~people.person_hits], self.grid, time)

    def use_slam(self, correction, grid=None):
        """Take the pose and the map from a SLAM node from now on: its ``map -> odom``
        ``correction`` ``(x, y, yaw)`` (m, rad) and, when given, its map (an
        :class:`OccupancyGrid` in the map frame); the explorer then neither matches nor
        maps. Call it with every new transform and map."""
        self.external = True
        self.matcher.correction = tuple(float(v) for v in correction)
        if grid is not None:
            self.grid = grid

    def to_odom(self, xy):
        """Map-frame points ``(2,)`` or ``(N, 2)`` (m) in the odom frame, with the current
        correction (for a controller that drives by odometry)."""
        return to_local(self.matcher.correction, xy)

    def finish(self, outcome):
        """End the run with ``outcome`` (reached, unreachable, timeout, collision, map_limit)."""
        self.state, self.outcome = DONE, outcome
        return Decision(DONE, outcome=outcome)

    # ------------------------------------------------------------------ internals

    def _map_due(self, time, pose):
        """Whether this scan goes into the map (see map_update_*)."""
        if self._mapped_at is None:
            return True
        p = self.params
        t0, x0, y0, yaw0 = self._mapped_at
        return (time - t0 >= p.map_update_period
                or abs(math.remainder(pose[2] - yaw0, math.tau)) >= p.map_update_angle
                or math.hypot(pose[0] - x0, pose[1] - y0) >= p.map_update_distance)

    def _track(self, time, robot, odom_xy):
        x, y = robot[0], robot[1]
        # The distance driven by odometry (as a bag's /odom gives it): the map poses also
        # move by the matches' millimetres while the robot stands.
        if self._odom_xy is not None:
            self.distance += float(np.hypot(odom_xy[0] - self._odom_xy[0],
                                            odom_xy[1] - self._odom_xy[1]))
        self._odom_xy = (float(odom_xy[0]), float(odom_xy[1]))
        self.trajectory.append((time, x, y))
        self._history.add(float(time), float(x), float(y))
        d = float(np.hypot(self.goal[0] - x, self.goal[1] - y))
        if d < self._best_goal_distance - self.params.progress_delta:
            self._best_goal_distance, self._last_progress = d, time
        elif self._best_goal_distance == math.inf:
            self._best_goal_distance, self._last_progress = d, time

    def _stuck(self, time, robot):
        p = self.params
        if self.state != DRIVE:
            return False
        no_progress = time - self._last_progress > p.progress_timeout
        full = len(self._history) > 2 and self._history.span() >= 0.95 * p.frozen_window
        frozen = full and max(self._history.std()) < p.frozen_spread
        overdue = time - self._selected_at > p.waypoint_timeout and self.waypoint_id is not None
        return no_progress or frozen or overdue

    def _escape(self, time, robot):
        """Local optimum: blacklist this area, fail the waypoint, backtrack."""
        r = self.params.blacklist_radius
        self.blacklist.append((robot[0], robot[1], r))
        if self.waypoint is not None and np.array_equal(self.waypoint, self.goal):
            self._goal_blocked.append((robot[0], robot[1], r))
        self.store.fail_area(robot, r)
        self._set_waypoint_state(FAILED)
        self._last_progress = time
        self._best_goal_distance = float(np.hypot(*(self.goal - robot)))
        self._history.clear()
        self.state = SELECT
        # Out of the local optimum along the built map, to the frontier that best leads to
        # the goal, ignoring the candidates round here until it is reached (our choice).
        path = self._best_frontier(robot)
        if path is not None:
            self.state, self._frontier_committed = FRONTIER, True
            self._follow_path(time, robot, path)

    def _must_reselect(self, time, robot):
        if np.hypot(*(self.waypoint - robot)) < self.params.reach_radius:
            self._set_waypoint_state(VISITED)
            return True
        if self.waypoint_id is None:
            return False
        # Dropped, deleted (an obstacle appeared next to it) or failed meanwhile.
        index = self.store.index_of(self.waypoint_id)
        return index is None or self.store.state[index] != OPEN

    def _set_waypoint_state(self, state):
        index = None if self.waypoint_id is None else self.store.index_of(self.waypoint_id)
        if index is not None:
            self.store.state[index] = state

    def _frontier_weighable(self):
        """Following a path to a frontier (not an escape's) with a candidate open: the
        periodic check weighs the two."""
        return (self.state == FRONTIER and not self._frontier_committed
                and self.frontier_path is not None and len(self.store.open_indices()) > 0)

    def _leave_frontier(self, checking, robot):
        """Whether to leave a frontier for the candidates: at once when an open candidate
        appears and no path is being followed; while a path is followed, when the
        periodic check finds a candidate clearly cheaper (``switch_ratio``) than the
        frontier, both costed by the heuristic. Leaving at the first open candidate had
        taken the car park's robot from 2 m short of the goal room's door back across
        the hall for a candidate 8 m from the goal (our choice)."""
        idx = self.store.open_indices()
        if self._frontier_committed or self._path_to_goal or not len(idx):
            return False  # (on the goal's own way over the map: no candidate is better)
        if self._sealed_since is not None:  # (see _frontier_while_sealed)
            if checking:
                self.open_costs(robot)  # the ranking's map distance: still no way?
            return False
        if self.frontier_path is None:
            return True
        if not checking:
            return False
        points = np.vstack([self.store.xy[idx], self.frontier_path[-1]])
        costs = point_costs(self.params.selection, points, self.store, robot, self.goal,
                            self.grid, self.blacklist)
        return costs[:-1].min() < self.params.selection.switch_ratio * costs[-1]

    def _selection_due(self):
        """Whether the next :meth:`_select` ranks candidates: in ``select``, or looking
        round with a candidate open."""
        return self.state == SELECT or (self.state == LOOK_AROUND
                                        and len(self.store.open_indices()) > 0)

    def _deferred(self):
        """The motion for a scan whose selection waits for the next one (0.1 s at 10 Hz):
        on to the last waypoint, on turning while looking round, else standing."""
        if self.state == LOOK_AROUND:
            return Decision(LOOK_AROUND, turn=1.0)
        if self.waypoint is None:
            return Decision(LOOK_AROUND, turn=0.0)
        return Decision(DRIVE, waypoint=self.waypoint.copy())

    def _cheaper_exists(self, robot):
        index = None if self.waypoint_id is None else self.store.index_of(self.waypoint_id)
        if index is None:
            return False
        if len(self.store.open_indices()) < 2:
            return False
        idx, costs = self.open_costs(robot)
        mine = costs[idx == index]
        return len(mine) == 1 and costs.min() < self.params.selection.switch_ratio * mine[0]

    def _select(self, time, robot, goal_in_sight):
        if goal_in_sight:
            self.waypoint, self.waypoint_id = self.goal.copy(), None
            self._begin_drive(time)
            return
        if self._frontier_while_sealed(time, robot):
            return
        idx = self.store.open_indices()
        if len(idx) == 0:
            if self.state != LOOK_AROUND:
                if self._looked:
                    self.state = FRONTIER  # update() plans the path
                    return
                self.state, self._look_started, self._looked = LOOK_AROUND, time, True
            return
        idx, costs = self.open_costs(robot)
        if self._known_way_to_goal(time, robot):
            return
        k = int(np.argmin(costs))
        if self._frontier_instead(time, robot, k):
            return
        best = idx[k]
        self.waypoint, self.waypoint_id = self.store.xy[best].copy(), int(self.store.ids[best])
        self._begin_drive(time)

    def _known_way_to_goal(self, time, robot):
        """Whether the goal's way over the known free cells is followed from now on
        instead of a candidate (``known_way_ratio``; CAE only). Asked only with the
        goal's own cell known free, as the plan costs a Dijkstra over the map."""
        p = self.params
        if p.method != "cae" or p.known_way_ratio <= 0.0 or \
                self.grid.value_at(self.goal)[0] != 0:  # (the goal's cell: known free?)
            return False
        path = self._plan_to_goal(robot)
        if path is None or len(path) < 2:
            return False
        to_goal = self._costs_memo[2].to_goal  # (open_costs ranked them just before)
        if path_left(path, path[0]) > p.known_way_ratio * to_goal:
            return False
        self.state, self.waypoint_id = FRONTIER, None
        self._follow_path(time, robot, path, to_goal=True)
        return True

    def _frontier_instead(self, time, robot, best):
        """Whether the best frontier of the built map is followed instead of the best
        candidate (``best``, its index in the last ranking): when the heuristic costs the
        frontier below it. Back to the candidates takes one ``switch_ratio`` x cheaper
        (:meth:`_leave_frontier`), so the two do not alternate. A scan's candidates lie
        within the laser's range, and none may show the way on: at the corridor's bypass
        the robot had turned back 28 m for a dead end's candidate with the frontier in
        the bypass open, and in a corridor loop it drove the loop's first side twice.
        Weighed only for a candidate that turned the robot back (behind it, or farther
        from the goal than the robot), the suite's worst pair was 2.0x the Dijkstra
        baseline's distance; weighed at every selection, 1.4x (our choice). CAE's
        selection only: GDAE's chooses among its points of interest by its heuristic."""
        if self.params.method != "cae":
            return False
        path = self._best_frontier(robot)
        if path is None:
            return False
        cost = point_costs(self.params.selection, path[-1], self.store, robot, self.goal,
                           self.grid, self.blacklist)[0]
        if cost >= self._costs_memo[2].costs[best]:  # (open_costs ranked them just before)
            return False
        self.state = FRONTIER
        self._follow_path(time, robot, path)
        return True

    def _frontier_while_sealed(self, time, robot):
        """Whether a path to the best frontier is followed (from now on) because the
        rankings find no way to the goal over the map, unknown cells passable
        (``_sealed_since``): then no candidate can lead there, and only closing the
        frontiers can show a way or prove there is none. Candidates again once a ranking
        finds a way (checked each ``reselect_period`` on the way, :meth:`_leave_frontier`)
        or no frontier is reachable. Round a sealed room the candidates had taken the
        robot round it twice, to 2.1x the time the frontiers alone took (our choice)."""
        if self._sealed_since is None:
            return False
        path = self._best_frontier(robot)
        if path is None:
            return False
        self.state, self.waypoint_id = FRONTIER, None
        self._follow_path(time, robot, path)
        return True

    def _follow_frontier(self, time, robot):
        """Drive along a path to the best frontier of the built map (re-planned), or end
        ``unreachable`` when no frontier is reachable. Returns None (state ``select``) when
        an escape's frontier has been reached or given up on, or no longer exists: an
        escape never ends the run."""
        p, fp = self.params, self.params.frontier
        path = self.frontier_path
        if path is not None and not self._path_to_goal:
            target = path[-1]
            arrived = np.hypot(*(target - robot)) < p.reach_radius
            if np.hypot(*(robot - self._frontier_anchor)) > fp.stall_distance:
                self._frontier_anchor, self._frontier_moved = robot.copy(), time
            stalled = time - self._frontier_moved > fp.stall_time
            overdue = time - self._frontier_since > p.waypoint_timeout
            if arrived or overdue or stalled:  # mapped, or cannot be reached for now
                self._give_up_frontier(target, arrived)
                path = None
                if self._frontier_committed and not arrived:  # the escape failed: back
                    self._drop_path()  # to the candidates
                    self.state = SELECT
                    return None
                # An escape that arrived goes on from frontier to frontier while no
                # candidate is clearly cheaper (see _leave_frontier): at the car park's
                # goal room the candidates had led back across the hall.
                self._frontier_committed = False
        if path is None and self._frontier_failing_since is not None and \
                time - self._frontier_planned < fp.replan_period:
            return Decision(LOOK_AROUND, turn=1.0)  # turn and look while waiting to retry
        if path is None or time - self._frontier_planned >= fp.replan_period:
            if self._path_to_goal:  # (the goal's way found before unreachable: see _way_on)
                new, vacated = self._plan_to_goal(robot), False
            else:
                new, vacated = plan_to_frontier_through(self.grid, robot, self.goal, fp,
                                                        self._frontier_excluded)
            self._frontier_planned = time
            if not vacated:
                self._vacated_since = None
            elif self._vacated_since is None:
                self._vacated_since = time
            elif time - self._vacated_since >= fp.vacated_give_up:
                if not self._way_on(time, robot):
                    return self.finish("unreachable")  # only through walls, for too long
                new = self.frontier_path
            if new is None and (self._frontier_committed or len(self.store.open_indices())):
                # An escape with nowhere to go, or no frontier with a candidate open:
                # back to the candidates (never unreachable with one open).
                self._drop_path()
                self.state = SELECT
                return None
            if new is None:
                self.frontier_path = None
                if self._frontier_failing_since is None:
                    self._frontier_failing_since = time
                # Maybe transient (a person in a doorway, the robot too near a wall for a
                # start cell): keep turning on the spot, so the map can clear, and retry.
                if time - self._frontier_failing_since < fp.give_up_after:
                    self.state = FRONTIER
                    return Decision(LOOK_AROUND, turn=1.0)
                if not self._way_on(time, robot):
                    return self.finish("unreachable")
                new = self.frontier_path
            self._frontier_failing_since = None
            # A new target has its own time allowance: one farther than exclusion_radius
            # from where the allowance began. (From the last target instead, a frontier
            # moving on down a corridor as the map grew stayed one target, and was given
            # up on as overdue after waypoint_timeout with the robot on its way.)
            if path is None or np.hypot(*(new[-1] - self._frontier_timed)) > fp.exclusion_radius:
                self._frontier_since, self._frontier_timed = time, new[-1].copy()
                self._frontier_anchor, self._frontier_moved = robot.copy(), time
            path = new
        self.frontier_path = path
        self.state = FRONTIER
        self.waypoint = carrot(path, robot, fp.lookahead, self.grid, fp.robot_radius,
                               fp.carrot_min)
        self.waypoint_id = None
        return Decision(FRONTIER, waypoint=self.waypoint.copy())

    def _map_says_unreachable(self, time, robot):
        """Whether the built map shows the goal cut off: for ``frontier.give_up_after``
        every ranking found no way from the robot to the goal over the map (unknown cells
        passable, at the rankings' coarse cell), and at the frontier plans' finer cell
        neither a frontier (the frontiers given up on forgotten) nor the goal can be
        reached (checked each ``frontier.replan_period`` meanwhile; in a small world all
        mapped, a robot between pillars had no way at the coarse cell). In a sealed room
        the candidates inside had kept the robot circling it for up to 450 s."""
        fp = self.params.frontier
        if self._sealed_since is None or time - self._sealed_since < fp.give_up_after:
            return False
        if time - self._sealed_checked < fp.replan_period:
            return False
        self._sealed_checked = time
        return (plan_to_frontier(self.grid, robot, self.goal, fp, self._frontier_arrived) is None
                and plan_to_goal(self.grid, robot, self.goal, fp,
                                 self.params.goal_tolerance) is None)

    def _way_on(self, time, robot):
        """Before ``unreachable`` (no frontier left): whether the map still shows a way on,
        which is then taken: a frontier given up on, tried again
        (:meth:`_forget_exclusions`), or the goal itself over the known free cells (a
        small world all mapped, the goal in it: the candidates were used up before the
        robot got there)."""
        if not self._forget_exclusions(time, robot):
            path = self._plan_to_goal(robot)
            if path is None or len(path) < 2:
                return False
            self._follow_path(time, robot, path, to_goal=True)
        self._frontier_failing_since = self._vacated_since = None
        return True

    def _plan_to_goal(self, robot):
        """A path over the known free cells to within half the goal tolerance of the goal
        (the driver stops 0.3 m short of its carrot: still within the tolerance), or None."""
        return plan_to_goal(self.grid, robot, self.goal, self.params.frontier,
                            0.5 * self.params.goal_tolerance)

    def _drop_path(self):
        """No path followed any more (back to the candidates, or a new plan to come)."""
        self.frontier_path, self._frontier_committed, self._path_to_goal = None, False, False

    def _follow_path(self, time, robot, path, to_goal=False):
        """Follow ``path`` ``(K, 2)`` from now on (the frontier state's follower), to a
        frontier or, ``to_goal``, to the goal (re-planned so, and never excluded)."""
        self._path_to_goal = to_goal
        self.frontier_path = path
        self._frontier_since = self._frontier_planned = self._frontier_moved = time
        self._frontier_anchor, self._frontier_timed = robot.copy(), path[-1].copy()

    def _give_up_frontier(self, target, arrived=False):
        """Exclude the frontier ``target`` ``(2,)`` (m): reached, for good, or given up on,
        counted (the same frontier: within ``frontier.exclusion_radius`` of one given up
        on before, as the map grows it moves)."""
        target = np.array(target, np.float64)
        self._frontier_excluded.append(target)
        if arrived:
            self._frontier_arrived.append(target.copy())
            return
        for entry in self._frontier_failures:
            if np.hypot(*(entry[0] - target)) < self.params.frontier.exclusion_radius:
                entry[1] += 1
                return
        self._frontier_failures.append([target.copy(), 1])

    def _excluded_for_good(self):
        """The frontiers never tried again: those reached, and those given up on
        ``frontier.attempts`` times."""
        attempts = self.params.frontier.attempts
        return self._frontier_arrived + [xy for xy, n in self._frontier_failures
                                         if n >= attempts]

    def _forget_exclusions(self, time, robot):
        """Before ``unreachable``: whether the map still has a frontier once frontiers
        given up on are forgotten, which then are (and the path to it is taken). Given up
        on is not for good: a frontier stalled at a wall's tip on the way was the only
        way out of a maze, and people in a corridor had the robot give up on the only way
        on; both times the goal was declared unreachable with it open. With progress since
        the last forgetting, every frontier given up on is forgotten; without, those given
        up on fewer than ``frontier.attempts`` times (a bound on the retries, each of
        which costs at most ``waypoint_timeout``). A frontier reached and still one (a
        corner of a sealed box no beam reaches) stays excluded."""
        progressed = -math.inf if self.progress is None else self.progress.last_progress
        keep = (self._frontier_arrived if self._forgot_at is None or progressed > self._forgot_at
                else self._excluded_for_good())
        radius = self.params.frontier.exclusion_radius
        def kept(xy):
            return any(np.hypot(*(xy - k)) < radius for k in keep)
        if all(kept(xy) for xy in self._frontier_excluded):
            return False
        path = plan_to_frontier(self.grid, robot, self.goal, self.params.frontier, keep)
        if path is None:
            return False
        self._frontier_excluded = [xy.copy() for xy in keep]
        self._forgot_at = time
        self._follow_path(time, robot, path)
        return True

    def _begin_drive(self, time):
        if self.state == LOOK_AROUND:
            self._looked = False
        self.state = DRIVE
        self._selected_at = time
        self._checked_at = time  # every candidate was just ranked: check a period later

    def _goal_in_sight(self, robot, beams, pose):
        """The goal is near and the scan shows a free corridor to it: the beams toward
        the goal reach past it, and no hit lies within the robot's radius of the straight
        way there (a cone of beams alone let a pillar by the robot, 0.1 m off the way,
        hold the robot against it for 200 s)."""
        d = float(np.hypot(*(self.goal - robot)))
        if d > self.params.goal_sight_range:
            return False
        # Where driving straight at it already failed: the way looked free to the scan,
        # not to the robot (on the TurtleBot3 world, between two pillars, the robot stood
        # frozen and escaped about 30 times in 600 s, each escape undone by the goal in sight).
        if any(math.hypot(robot[0] - x, robot[1] - y) < r for x, y, r in self._goal_blocked):
            return False
        local = to_local(pose, self.goal) - beams.origin
        bearing = math.atan2(local[1], local[0])
        dist = max(math.hypot(*local), 1e-6)
        radius = self.params.clusters.robot_radius
        width = math.asin(min(1.0, radius / dist))
        near = np.abs(wrap_angle(beams.angle - bearing)) <= width
        if not near.any():
            return False
        seen = beams.hit[near] | beams.open[near]
        reach = np.where(beams.open[near], np.inf, beams.range[near])
        if not (seen.all() and np.all(reach > dist)):
            return False
        # Hits in the laser frame, along the way and across it, up to where the goal
        # counts as reached (a goal by a wall stays in sight).
        hits = beams.points() - beams.origin
        along = (hits[:, 0] * local[0] + hits[:, 1] * local[1]) / dist
        across = np.abs(hits[:, 0] * local[1] - hits[:, 1] * local[0]) / dist
        ahead = (along > 0.0) & (along < dist - self.params.goal_tolerance)
        return not np.any(ahead & (across < radius))

