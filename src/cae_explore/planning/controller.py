"""A simple go-to-point controller with reactive avoidance, for static tests and baselines.

It looks at a fan of headings, keeps those along which a corridor as wide as the robot is
free far enough (from the current scan), and steers along the free heading closest to the
waypoint's bearing; forward speed falls with the turn and with the free distance. With no
free heading it turns on the spot toward the waypoint. In the real system the TD3 policy
takes this role; this controller is our choice of a minimal, predictable stand-in (not in
the paper).
"""
import math
from dataclasses import dataclass

import numpy as np

from ..params import check_number
from ..robot import TURTLEBOT2


@dataclass(frozen=True)
class GoToPointParams:
    """Attributes:
        v_max: m/s. w_max: rad/s. k_turn: turn rate per rad of heading error, 1/s.
        lookahead: a heading counts as free when its corridor is clear this far, m.
        robot_radius: m. margin: extra corridor half-width, m.
        heading_step_deg: spacing of the headings tried, deg.
    """

    v_max: float = 0.5
    w_max: float = 1.5
    k_turn: float = 2.0
    lookahead: float = 0.8
    robot_radius: float = TURTLEBOT2.radius
    margin: float = 0.08
    heading_step_deg: float = 5.0

    def __post_init__(self):
        for name in ("v_max", "w_max", "k_turn", "lookahead", "robot_radius",
                     "heading_step_deg"):
            check_number(f"controller.{name}", getattr(self, name), 0, 100, low_open=True)
        check_number("controller.margin", self.margin, 0, 10, "m")


def go_to_point(params, pose, waypoint, beams):
    """``(v, w)`` toward ``waypoint`` (odom xy) from ``pose`` (odom), given the scan."""
    x, y, yaw = pose
    dx, dy = waypoint[0] - x, waypoint[1] - y
    dist = math.hypot(dx, dy)
    bearing = (math.atan2(dy, dx) - yaw + math.pi) % (2 * math.pi) - math.pi
    headings = np.radians(np.arange(-180.0, 180.0, params.heading_step_deg))
    free = free_distance(beams.points(), headings, params.robot_radius + params.margin)
    need = min(params.lookahead, dist)
    ok = free >= need
    if not ok.any():
        return 0.0, math.copysign(params.w_max, bearing if bearing else 1.0)
    diff = np.abs((headings - bearing + math.pi) % (2 * math.pi) - math.pi)
    best = int(np.argmin(np.where(ok, diff, np.inf)))
    heading = float(headings[best])
    if abs(bearing) < math.radians(params.heading_step_deg) and ok[int(np.argmin(diff))]:
        heading = bearing  # straight at it: no quantisation wobble
    w = max(-params.w_max, min(params.w_max, params.k_turn * heading))
    v = params.v_max * max(0.0, math.cos(heading)) ** 4 * min(1.0, dist / 0.8, free[best] / 1.0)
    return v, w


def free_distance(points, headings, half_width):
    """How far a corridor of ``half_width`` is free along each heading (robot frame), m.

    ``points`` ``(H, 2)`` obstacles, ``headings`` ``(K,)`` rad. ``inf`` where nothing blocks;
    negative where a point ahead is already nearer than ``half_width``.
    """
    if len(points) == 0:
        return np.full(len(headings), np.inf)
    c, s = np.cos(headings), np.sin(headings)
    along = points[:, 0, None] * c + points[:, 1, None] * s          # (H, K)
    across = -points[:, 0, None] * s + points[:, 1, None] * c
    # Only points ahead can be driven into: moving along the heading takes the robot away
    # from one with along <= 0, even one already nearer than half_width (a robot pressed
    # against a corner must be able to leave it, not find every heading blocked).
    blocks = (np.abs(across) < half_width) & (along > 0.0)
    # The robot's front touches the point when its centre is this far along the heading
    # (negative: it already overlaps the corridor's disc, so the heading is blocked).
    reach = along - np.sqrt(np.maximum(half_width ** 2 - across ** 2, 0.0))
    return np.where(blocks, reach, np.inf).min(axis=0)


def pursue(params, pose, target):
    """Pure pursuit of ``target`` (odom xy) from ``pose``: ``(v, w)``, no obstacle checks.

    For the Dijkstra baseline, whose path is collision-free by construction (planned on
    the inflated full map): turn toward the carrot, drive when facing it. The obstacle
    check of :func:`go_to_point` would stall it in doorways the path threads exactly.
    """
    x, y, yaw = pose
    dx, dy = target[0] - x, target[1] - y
    heading = (math.atan2(dy, dx) - yaw + math.pi) % (2 * math.pi) - math.pi
    w = max(-params.w_max, min(params.w_max, params.k_turn * heading))
    v = params.v_max * max(0.0, math.cos(heading)) ** 2 * min(1.0, math.hypot(dx, dy) / 0.5)
    return v, w
