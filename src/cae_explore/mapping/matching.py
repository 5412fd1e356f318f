"""Scan-to-map matching: the robot's pose in the map frame from its scan and the map so far.

Odometry drifts (a gyro bias of 0.03 deg/s turns a goal 46 m ahead metres to the side in a
few minutes), so the explorer keeps the correction ``map -> odom`` (REP 105) and refines
it with every scan that goes into the map: point-to-line ICP against the map's occupied
cells. The scan's hits, placed at the pose odometry predicts (``correction * odom``), are
paired with the wall seen in their nearest occupied cell (the mean of the hits that fell
in it), and Gauss-Newton steps move the pose to shrink each pair's distance along the wall's normal,
estimated from the hit's neighbours in the scan. Only the distance across a wall counts:
the likelihood field tried first also pulled along walls, toward the dots a far, sparse
wall leaves in the map and toward the unseen end of a mapped wall, and held the pose back
by the robot's whole motion along a corridor. A prior keeps the pose near the odometry's
prediction where the scan says little (along a featureless corridor).

The heading and the odometry's heading drift (a gyro's bias) are estimated with the
position, as an extended Kalman filter would: the prediction's covariance is that of the
last match kept (its position taken as exact), carried along by the odometry's motion
since, plus the odometry's noise over it;
Gauss-Newton then finds the most likely ``(x, y, yaw, drift)`` given the prediction and
the scan, and its inverse Hessian is the new covariance. A straight corridor shows the
heading only through walls mapped seconds before, so the drift must be known well: the
ad hoc estimate this replaced (a share of each heading correction) left the corridor's
map pose 0.11-0.17 m off in some seeds (``experiments/scan_matching/``).

A match is refused, and the odometry's prediction kept (the correction unchanged), when it
is not to be trusted; each refusal is counted by its reason:

* ``few_points``: fewer than ``min_points`` hits with a normal fall in cells the map has
  seen, within ``max_distance`` of an occupied cell (an empty map at the start, open space,
  a laser blinded);
* ``low_score``: after matching, fewer than ``min_inlier_fraction`` of those hits lie
  within ``inlier_distance`` of an occupied cell: the scan does not fit the map;
* ``jump``: the match moves the pose more than ``max_jump`` / ``max_turn`` from the
  prediction: a wrong local optimum, not drift (drift grows by millimetres per scan).

The constants are our choice (the paper's robot built its map with its own SLAM and gives
none); they were set with the TurtleBot2 odometry profile
(:data:`cae_explore.sim.robot.TURTLEBOT2_ODOMETRY`) on the corridor and cafeteria worlds,
seeds 0-4, and last on the corridor's seeds 100-104 (``experiments/scan_matching/``).
"""
import functools
import math
from dataclasses import dataclass

import numpy as np

from ..frames import compose, inverse, to_parent, wrap_angle
from ..params import check_bool, check_int, check_number

REASONS = ("few_points", "low_score", "jump")


@dataclass(frozen=True)
class MatchParams:
    """Scan matching constants (m, rad unless said).

    Attributes:
        enabled: match scans to the map (False: the map frame is the odom frame).
        max_points: hits used per match, evenly thinned from the scan (cost grows with it).
        max_distance: a hit is paired with an occupied cell at most this far, m.
        max_slide: a pair whose hit lies farther than this from its cell along the wall
            is dropped, m (about a cell: the wall does not reach there in the map).
        normal_span: a hit's normal is that of the line fitted through it and its four
            neighbours on either side in the scan, all within this distance of it, m; a
            hit without (a corner, clutter, a sparse far wall) takes no part.
        iterations: Gauss-Newton steps per match, at most (it stops when a step is below
            1 mm and 0.001 rad).
        range_noise: standard deviation of one hit's distance to its wall, laser and
            map together, m: weighs the scan against the odometry.
        odom_distance_noise, odom_turn_noise: standard deviation of the odometry's
            motion since the last match, relative to the distance driven and the angle
            turned; heading_noise: of its heading's random walk beyond that, rad per
            square root of s; min_position_noise: m, the least position uncertainty a
            prediction adds. The prediction is weighed by these (and the last match's
            covariance) against the scan: along a corridor only it holds the pose, and
            where odometry is better than one scan's match (driving straight) it keeps
            the match's noise out of the map. Our choice: the profile's turn-rate noise,
            2.5 times its speed noise; heading_noise set on the corridor's validation
            seeds (100-119).
        min_points: a match needs this many paired hits.
        inlier_distance: a paired hit this near its cell counts as fitting, m.
        min_inlier_fraction: a match is kept when at least this fraction of the paired
            hits fit after matching.
        drift_noise: standard deviation of the odometry's heading drift (its gyro's
            bias) before the first match, rad/s (four times the TurtleBot2 profile's).
            The drift is estimated with the pose, and each prediction is turned by it:
            without it the prediction the scan is weighed against keeps the bias, the
            map takes a little of it with every scan, and the heading followed a
            0.03 deg/s bias at a third of its rate.
        drift_walk: how fast the drift itself may change, rad/s per square root of s
            (a gyro's bias wanders with temperature; our choice).
        max_drift: the drift estimate is kept within +-this, rad/s.
        max_jump, max_turn: a match moving the pose farther than this from the odometry's
            prediction is refused, m and rad.
    """

    enabled: bool = True
    max_points: int = 200
    max_distance: float = 0.3
    max_slide: float = 0.12
    normal_span: float = 0.3
    iterations: int = 8
    range_noise: float = 0.02
    odom_distance_noise: float = 0.05
    odom_turn_noise: float = 0.03
    heading_noise: float = 0.001
    min_position_noise: float = 0.002
    min_points: int = 30
    inlier_distance: float = 0.1
    min_inlier_fraction: float = 0.5
    drift_noise: float = 0.002
    drift_walk: float = 1e-5
    max_drift: float = 0.02
    max_jump: float = 0.3
    max_turn: float = 0.15

    def __post_init__(self):
        check_bool("matching.enabled", self.enabled)
        check_int("matching.max_points", self.max_points, 10, 100000)
        check_number("matching.max_distance", self.max_distance, 0.0, 5.0, "m", low_open=True)
        check_number("matching.max_slide", self.max_slide, 0.0, 5.0, "m", low_open=True)
        check_number("matching.normal_span", self.normal_span, 0.0, 5.0, "m", low_open=True)
        check_int("matching.iterations", self.iterations, 1, 100)
        check_number("matching.range_noise", self.range_noise, 0.0, 1.0, "m", low_open=True)
        check_number("matching.odom_distance_noise", self.odom_distance_noise, 0.0, 10.0)
        check_number("matching.odom_turn_noise", self.odom_turn_noise, 0.0, 10.0)
        check_number("matching.heading_noise", self.heading_noise, 0.0, 1.0, "rad/s^0.5",
                     low_open=True)
        check_number("matching.min_position_noise", self.min_position_noise, 0.0, 1.0, "m",
                     low_open=True)
        check_int("matching.min_points", self.min_points, 3, 100000)
        check_number("matching.inlier_distance", self.inlier_distance, 0.0, 2.0, "m",
                     low_open=True)
        check_number("matching.min_inlier_fraction", self.min_inlier_fraction, 0.0, 1.0)
        check_number("matching.drift_noise", self.drift_noise, 0.0, 1.0, "rad/s", low_open=True)
        check_number("matching.drift_walk", self.drift_walk, 0.0, 1.0, "rad/s^1.5")
        check_number("matching.max_drift", self.max_drift, 0.0, 1.0, "rad/s")
        check_number("matching.max_jump", self.max_jump, 0.0, 10.0, "m", low_open=True)
        check_number("matching.max_turn", self.max_turn, 0.0, math.pi, "rad", low_open=True)


class ScanMatcher:
    """The correction ``map -> odom`` as a pose ``(x, y, yaw)`` (m, rad); identity at start,
    so the map frame starts as the odom frame.

    Attributes:
        correction: the current ``map -> odom`` pose.
        drift: the odometry's heading drift estimated, rad/s.
        covariance: ``(4, 4)`` of the map pose ``(x, y, yaw)`` at the last match kept and
            of ``drift`` (m, rad, rad/s); the position's rows are 0 (taken as exact at
            each match); the pose is exact at the start.
        matched: matches kept; ``refused``: dict reason -> count (see the module doc).
    """

    def __init__(self, params=MatchParams()):
        self.params = params
        self.correction = (0.0, 0.0, 0.0)
        self.matched = 0
        self.refused = {reason: 0 for reason in REASONS}
        self._since = None  # (odom pose, time) of the last match kept (None: none yet)
        self.drift = 0.0
        self.covariance = np.diag([0.0, 0.0, 0.0, params.drift_noise ** 2])

    def to_map(self, odom_pose):
        """The map-frame pose of an odom-frame pose ``(x, y, yaw)``, with the current
        correction."""
        return compose(self.correction, odom_pose)

    def match(self, odom_pose, points, grid, time):
        """Match one scan; returns the map-frame pose (the prediction when refused).

        Args:
            odom_pose: the robot's ``(x, y, yaw)`` by odometry at the scan.
            time: the scan's time, s (the odometry's heading drifts with it).
            points: ``(H, 2)`` hits in the robot frame in scan order, m.
            grid: the :class:`~cae_explore.mapping.OccupancyGrid` built so far (before
                this scan goes in).
        """
        predicted = self.to_map(odom_pose)
        if not self.params.enabled:
            return predicted
        p = self.params
        distance, turned, elapsed = self._motion(odom_pose, time)
        # The heading the odometry would have without its drift (the estimate of it).
        predicted = (predicted[0], predicted[1], wrap_angle(predicted[2] - self.drift * elapsed))
        points = np.asarray(points, np.float64).reshape(-1, 2)
        # What the map could have marked (nearer than its max_clear_range), evenly
        # thinned in scan order; then those with a normal.
        index = np.flatnonzero(np.hypot(points[:, 0], points[:, 1])
                               < grid.params.max_clear_range)
        if len(index) > p.max_points:
            index = index[np.linspace(0, len(index) - 1, p.max_points).astype(np.int64)]
        normals, valid = scan_normals(points, index, p.normal_span)
        used, normals = points[index[valid]], normals[valid]
        if len(used) < p.min_points:
            return self._refuse("few_points", predicted)
        prior = np.array([*predicted, self.drift])
        information = self._information(predicted, distance, turned, elapsed)
        state = prior.copy()
        # Pairs are made once and kept through the Gauss-Newton steps (a match moves the
        # pose by millimetres), made again if it moved more than half a cell.
        for _ in range(2):
            start = state.copy()
            placed = to_parent(state[:3], used)
            walls, found = nearest_walls(grid, placed, p.max_distance)
            # Only hits in cells the map has seen: a wall's unseen continuation beyond
            # the mapped part is not a wall of the map's.
            found &= grid.observed_at(placed)
            if np.count_nonzero(found) < p.min_points:
                return self._refuse("few_points", predicted)
            state, hessian = self._solve(state, prior, information, used[found],
                                         normals[found], walls[found])
            if math.hypot(*(state[:2] - start[:2])) <= 0.5 * grid.resolution:
                break
        pose = state[:3]
        jump = pose - np.asarray(predicted)
        if math.hypot(jump[0], jump[1]) > p.max_jump or abs(wrap_angle(jump[2])) > p.max_turn:
            return self._refuse("jump", predicted)
        gap = np.hypot(*(to_parent(pose, used[found]) - walls[found]).T)
        if np.count_nonzero(gap <= p.inlier_distance) < p.min_inlier_fraction * len(gap):
            return self._refuse("low_score", predicted)
        matched = (float(pose[0]), float(pose[1]), wrap_angle(float(pose[2])))
        self.correction = compose(matched, inverse(odom_pose))
        self.matched += 1
        self.drift = min(max(float(state[3]), -p.max_drift), p.max_drift)
        self.covariance = p.range_noise ** 2 * np.linalg.inv(hessian)
        # The position is taken as exact at each match, its prior only the odometry's
        # motion since (the heading and the drift keep theirs): with the position's
        # uncertainty carried on, a few pairs at walls' ends slid the pose along a
        # maze's corridors by a metre (ATE 0.33 m against 0.075 m).
        self.covariance[:2, :] = self.covariance[:, :2] = 0.0
        self._since = (odom_pose, time)
        return matched

    def _solve(self, state, prior, information, points, normals, walls):
        """Gauss-Newton from ``state`` ``(4,)`` (x, y, yaw, drift): the state minimising the
        hits' squared distances across their walls (``points``, ``normals`` robot frame,
        ``walls`` map frame, ``(K, 2)`` each) plus the prior's ``(d^T information d)``,
        ``d`` the offset from ``prior`` ``(4,)``. Returns ``(state, hessian (4, 4))``, both
        in units of one hit's squared distance."""
        p = self.params
        state = state.copy()
        for _ in range(p.iterations):
            placed = to_parent(state[:3], points)
            c, s = math.cos(state[2]), math.sin(state[2])
            n = normals @ np.array([[c, s], [-s, c]])  # robot -> map frame
            gap = placed - walls
            across = np.einsum("ij,ij->i", n, gap)
            along = n[:, 0] * gap[:, 1] - n[:, 1] * gap[:, 0]
            # A pair far along the wall is not the same wall: the hit lies beyond the
            # mapped part (its nearest cell is the part's end, behind the robot along a
            # corridor), and with a normal a little off it would pull the pose back.
            near = (np.abs(across) <= p.max_distance) & (np.abs(along) <= p.max_slide)
            n, residual = n[near], across[near]
            lever = placed[near] - state[:2]
            jac = np.column_stack([n[:, 0], n[:, 1],
                                   n[:, 1] * lever[:, 0] - n[:, 0] * lever[:, 1]])
            offset = state - prior
            offset[2] = wrap_angle(offset[2])
            hessian = information.copy()
            hessian[:3, :3] += jac.T @ jac  # the scan says nothing of the drift directly
            gradient = information @ offset
            gradient[:3] += jac.T @ residual
            step = -np.linalg.solve(hessian, gradient)
            state += step
            if math.hypot(step[0], step[1]) < 1e-3 and abs(step[2]) < 1e-3:
                break
        return state, hessian

    def _motion(self, odom_pose, time):
        """``(distance m, turn rad, elapsed s)`` of the odometry since the last match kept
        (all 0 before the first)."""
        if self._since is None:
            return 0.0, 0.0, 0.0
        (x0, y0, yaw0), t0 = self._since
        return (math.hypot(odom_pose[0] - x0, odom_pose[1] - y0),
                abs(wrap_angle(odom_pose[2] - yaw0)), max(time - t0, 0.0))

    def _information(self, predicted, distance, turn, elapsed):
        """``(4, 4)`` information of the prediction ``(x, y, yaw, drift)``, in units of one
        hit's squared distance (``range_noise^2`` times the inverse covariance): the last
        match's covariance carried to ``predicted`` by the odometry's motion since (a
        heading error there swings the motion round it; the drift turns the heading by
        ``elapsed`` s of it), plus the odometry's noise over that motion."""
        p = self.params
        last = predicted if self._since is None else self.to_map(self._since[0])
        carry = np.eye(4)
        carry[0, 2] = -(predicted[1] - last[1])
        carry[1, 2] = predicted[0] - last[0]
        carry[2, 3] = -elapsed
        sigma_xy = max(p.odom_distance_noise * distance, p.min_position_noise)
        # (At least a 10 Hz scan's heading noise, so that the first match has a prior.)
        noise = np.diag([sigma_xy ** 2, sigma_xy ** 2,
                         (p.odom_turn_noise * turn) ** 2 + p.heading_noise ** 2 * max(elapsed, 0.1),
                         p.drift_walk ** 2 * elapsed])
        covariance = carry @ self.covariance @ carry.T + noise
        return p.range_noise ** 2 * np.linalg.inv(covariance)

    def _refuse(self, reason, predicted):
        self.refused[reason] += 1
        return predicted


def scan_normals(points, index, span, neighbours=4, max_flatness=0.5):
    """Unit normals ``(M, 2)`` of the hits ``points[index]`` (``points`` ``(N, 2)`` in scan
    order, ``index`` ``(M,)``), and ``(M,)`` whether each has one: the perpendicular to the
    line fitted (principal axis) through the hit and its ``neighbours`` on either side in
    the scan, when all lie within ``span`` m of it and form a line (the spread across at
    most ``max_flatness`` times the spread along). Fitted, not taken from the two next
    hits: a centimetre of range noise at beams a centimetre apart turns those by tens of
    degrees. Hits within ``neighbours`` of either end of the scan have none."""
    n, k = len(points), neighbours
    index = np.asarray(index, np.int64)
    normals = np.zeros((len(index), 2))
    valid = (index >= k) & (index < n - k)
    if not valid.any():
        return normals, valid
    # Window sums of x, y, xx, xy, yy over [i - k, i + k] from cumulative sums.
    x, y = points[:, 0], points[:, 1]
    cum = np.empty((5, n + 1))  # (rows: one cumulative sum each, filled in place)
    cum[:, 0] = 0.0
    for row, values in enumerate((x, y, x * x, x * y, y * y)):
        np.cumsum(values, out=cum[row, 1:])
    cum = cum.T
    i = index[valid]
    sums = (cum[i + k + 1] - cum[i - k]) / (2 * k + 1)
    mx, my = sums[:, 0], sums[:, 1]
    sxx, sxy, syy = sums[:, 2] - mx * mx, sums[:, 3] - mx * my, sums[:, 4] - my * my
    angle = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)  # of the principal axis
    half = np.sqrt(0.25 * (sxx - syy) ** 2 + sxy ** 2)
    along, across = 0.5 * (sxx + syy) + half, 0.5 * (sxx + syy) - half
    centre = points[i]
    reach = np.maximum(np.hypot(*(points[i - k] - centre).T),
                       np.hypot(*(points[i + k] - centre).T))
    ok = (reach <= span) & (along > 0) & (across <= max_flatness ** 2 * along)
    normals[valid] = np.column_stack([-np.sin(angle), np.cos(angle)])
    valid[valid] = ok
    return normals, valid


@functools.lru_cache(maxsize=8)
def _disc(r):
    """``(dx, dy)`` ``(K,)`` int: the cell offsets within ``r + 0.5`` cells of a cell (made
    once per radius: a match asks every scan)."""
    dy, dx = np.mgrid[-r:r + 1, -r:r + 1]
    keep = np.hypot(dx, dy) <= r + 0.5
    return dx[keep], dy[keep]


def nearest_walls(grid, xy, radius):
    """``(walls (N, 2), found (N,))``: for each point ``xy`` ``(N, 2)`` (m), where the scans
    saw the wall (:meth:`OccupancyGrid.wall_points`) in the nearest occupied cell within
    ``radius`` m, looked for among the cells round the point's (a cell's centre is up to
    half a cell off the wall, the same way along a whole straight wall); found False
    with none. A search of the few cells round each point, not a distance transform of
    the map: a match pairs a hundred or two hits."""
    res = grid.resolution
    r = int(math.ceil(radius / res))
    dx, dy = _disc(r)
    h, w = grid.logodds.shape
    cell = np.floor((xy - grid.origin) / res).astype(np.int64)
    # (N, K) flat indices of the candidate cells; points whose disc crosses the grid's
    # edge (rare: the grid grows ahead of the scans) have their cells off it masked.
    flat = (cell[:, 1] * w + cell[:, 0])[:, None] + (dy * w + dx)[None, :]
    edge = ((cell[:, 0] < r) | (cell[:, 0] >= w - r) | (cell[:, 1] < r)
            | (cell[:, 1] >= h - r))
    any_edge = bool(edge.any())
    if any_edge:
        cx, cy = cell[edge, :1] + dx, cell[edge, 1:] + dy
        inside = (cx >= 0) & (cx < w) & (cy >= 0) & (cy < h)
        flat[edge] = np.where(inside, cy * w + cx, 0)
    occupied = grid.logodds.reshape(-1).take(flat) >= grid.params.occupied_logodds
    if any_edge:
        occupied[edge] &= inside
    owner, which = np.nonzero(occupied)  # owner ascending: one run per point
    walls = np.zeros_like(xy)
    found = np.zeros(len(xy), bool)
    if len(owner) == 0:
        return walls, found
    points = grid.wall_points_of(flat[owner, which])
    gap = points - xy.take(owner, axis=0)
    d2 = gap[:, 0] * gap[:, 0] + gap[:, 1] * gap[:, 1]
    # Each point's nearest: the least d2 of its run (a reduceat, not a sort, as the runs
    # are contiguous), the run's first entry at that least.
    new_run = np.concatenate(([True], owner[1:] != owner[:-1]))
    least = np.minimum.reduceat(d2, np.flatnonzero(new_run))
    best = np.flatnonzero(d2 == least[np.cumsum(new_run) - 1])
    first = owner.take(best)
    best = best[np.concatenate(([True], first[1:] != first[:-1]))]
    best = best[d2[best] <= radius * radius]
    walls[owner[best]] = points[best]
    found[owner[best]] = True
    return walls, found


