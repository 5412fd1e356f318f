"""Planners that see the simulator's ground truth: the avoidance scenes' yardsticks.

They know what the policy never does (every person's position and velocity, or their whole
future), so they are not methods for the robot: the reward audit (``bench/reward_audit.py``)
scores them to check that a reward ranks safe driving first, and experiments compare the
policies with them.

* :class:`HorizonTeacher` (the constant-velocity planner): each 0.1 s step it tries
  ``speeds x turns`` constant commands held for ``horizon`` s, predicts the robot's arc and
  every person's straight walk from the ground truth, and takes the command with the most
  progress toward the goal among those keeping ``margin`` m from people and walls all
  along, less ``smoothness`` per m/s and rad/s it differs from the command now driven (its
  labels then follow from what a student sees, its previous action), plus ``keep_right`` m
  for a full right turn (scaled by the turn rate: like people passing each other it dodges
  to its right when both sides would do); with none safe, the one with the most clearance.
* :func:`line_plan` (the line planner), for scenes whose people all ignore the robot (their
  walks then do not depend on it): it knows every person's whole future (a copy of the
  crowd stepped ahead) and searches, over the 0.1 s steps, every speed profile along the
  straight line from the start to the goal (speeds 0 to v_max in steps of a_max x 0.1 s,
  the robot facing the goal) for the earliest arrival that keeps ``margin`` m from everyone
  at every step. Turning is never used: a lower bound of what a scene allows.

Our design: the paper has neither.
"""
import copy
import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..params import check_int, check_number
from .observation import ObservationParams, unscale_action


@dataclass(frozen=True)
class TeacherParams:
    """Attributes: horizon (s) each command is held in the prediction; margin (m) the
    clearance a command must keep from people and walls; speeds and turns: how many
    evenly spaced values of v in [0, v_max] and w in [-w_max, w_max] are tried;
    smoothness: m of progress a change of 1 m/s or 1 rad/s from the command now driven
    costs (0: none); keep_right: m of progress a full right turn (w = -w_max) is worth,
    less for slower right turns, nothing for left ones (0: no side preferred)."""

    horizon: float = 3.0
    margin: float = 0.3
    speeds: int = 5
    turns: int = 9
    smoothness: float = 0.0
    keep_right: float = 0.0

    def __post_init__(self):
        check_number("teacher.horizon", self.horizon, 0.1, 30.0, "s")
        check_number("teacher.margin", self.margin, 0.0, 5.0, "m")
        check_int("teacher.speeds", self.speeds, 2, 100)
        check_int("teacher.turns", self.turns, 1, 101)
        check_number("teacher.smoothness", self.smoothness, 0.0, 100.0, "m per m/s or rad/s")
        check_number("teacher.keep_right", self.keep_right, 0.0, 100.0, "m")


class HorizonTeacher:
    """``teacher(env) -> action (2,)`` in the policy's tanh units, for the env's state now;
    the limits v_max, w_max are the observation's (the student's action scaling)."""

    def __init__(self, observation=ObservationParams(), params=TeacherParams(), dt=0.1):
        self.params, self.observation = params, observation
        v_max, w_max = observation.v_max, observation.w_max
        v, w = np.meshgrid(np.linspace(0.0, v_max, params.speeds),
                           np.linspace(-w_max, w_max, params.turns), indexing="ij")
        self.v, self.w = v.ravel(), w.ravel()                     # (C,) m/s, rad/s
        self.times = np.arange(dt, params.horizon + 1e-9, dt)     # (T,) s

    def command(self, env):
        """The chosen ``(v, w)`` in m/s and rad/s."""
        gt, (gx, gy) = env.result.ground_truth, env.sim.goal
        x, y = self._arcs(gt.x, gt.y, gt.yaw)                     # (C, T)
        clear = self._clearances(env, x, y).min(axis=1)           # (C,)
        progress = np.hypot(gx - gt.x, gy - gt.y) - np.hypot(gx - x[:, -1], gy - y[:, -1])
        v_now, w_now = env.action_prev
        progress = progress - self.params.smoothness * (np.abs(self.v - v_now)
                                                        + np.abs(self.w - w_now))
        progress = progress + self.params.keep_right * np.maximum(-self.w, 0.0) \
            / self.observation.w_max
        safe = clear >= self.params.margin
        best = int(np.argmax(np.where(safe, progress, -np.inf))) if safe.any() \
            else int(np.argmax(clear))
        return float(self.v[best]), float(self.w[best])

    def _clearances(self, env, x, y):
        """m (the shape of ``x``) between the robot's body at positions ``x``, ``y`` (any
        shape whose last axis is the prediction's times ``(T,)``) and the nearest wall or
        person, each person walking straight on from the ground truth now."""
        radius = env.sim.robot.radius
        clear = env.sim.world.clearance(np.stack([x.ravel(), y.ravel()], 1),
                                        reach=1.0).reshape(x.shape) - radius
        people = env.result.pedestrians
        if len(people):
            px = people[:, 0] + people[:, 2] * self.times[:, None]  # (T, N) straight walks
            py = people[:, 1] + people[:, 3] * self.times[:, None]
            gap = np.hypot(px - x[..., None], py - y[..., None]) - people[:, 4]
            clear = np.minimum(clear, gap.min(axis=-1) - radius)
        return clear

    def __call__(self, env):
        return unscale_action(*self.command(env), self.observation)

    def _arcs(self, x0, y0, yaw0):
        """Positions ``(C, T)`` along each command's arc (exact, as the simulator drives)."""
        w, t = self.w[:, None], self.times[None]
        v = self.v[:, None]
        yaw = yaw0 + w * t
        straight = np.abs(w) < 1e-9
        w_safe = np.where(straight, 1.0, w)
        x = np.where(straight, x0 + v * t * np.cos(yaw0),
                     x0 + v / w_safe * (np.sin(yaw) - np.sin(yaw0)))
        y = np.where(straight, y0 + v * t * np.sin(yaw0),
                     y0 - v / w_safe * (np.cos(yaw) - np.cos(yaw0)))
        return x, y


def line_plan(env, margin):
    """Speeds (m/s, one per 0.1 s step) for the earliest safe arrival along the start-goal
    line, or None. Exhaustive over the grid of reachable (position, speed) states."""
    sim, dt = env.sim, env.dt
    if sim.crowd.reacts.any():
        raise ParameterError("line_plan: every person must ignore the robot (reacts_to_robot: false)")
    gt, (gx, gy) = env.result.ground_truth, sim.goal
    length = math.hypot(gx - gt.x, gy - gt.y)
    ux, uy = (gx - gt.x) / length, (gy - gt.y) / length
    if abs(math.remainder(math.atan2(uy, ux) - gt.yaw, math.tau)) > 1e-6:
        raise ParameterError("line_plan: the robot must start facing the goal")
    dv = sim.robot.a_max * dt
    speeds = np.arange(0.0, env.obs_params.v_max + 1e-9, dv)  # (V,)
    ds = dv * dt                                                 # position grid, m
    shifts = [int(round(v * dt / ds)) for v in speeds]           # cells moved per step
    cells = int(math.ceil(length / ds)) + 1
    crowd = copy.deepcopy(sim.crowd)
    reach = sim.robot.radius + crowd.radius + margin             # (N,)
    along = np.arange(cells) * ds                                # (S,)
    alive = np.zeros((cells, len(speeds)), bool)
    alive[0, 0] = True
    history = []
    goal_cell = int(math.ceil((length - env.goal_tolerance) / ds))
    for _ in range(env.max_steps):
        crowd.step(dt)
        # Which positions along the line are clear of everyone at the end of this step.
        px = gt.x + ux * along[:, None] - crowd.pos[:, 0]
        py = gt.y + uy * along[:, None] - crowd.pos[:, 1]
        clear = (np.hypot(px, py) > reach).all(axis=1)           # (S,)
        nxt = np.zeros_like(alive)
        parent = np.full(alive.shape, -1, np.int64)
        for j, shift in enumerate(shifts):   # the speed held over this step
            for i in (j - 1, j, j + 1):      # the speed before it
                if 0 <= i < len(speeds):
                    moved = np.zeros(cells, bool)
                    moved[shift:] = alive[:cells - shift, i]
                    new = moved & clear & ~nxt[:, j]
                    nxt[:, j] |= new
                    parent[new, j] = i
        history.append(parent)
        alive = nxt
        done = np.flatnonzero(alive[goal_cell:].any(axis=1))
        if len(done):
            cell, j = goal_cell + done[0], int(np.flatnonzero(alive[goal_cell + done[0]])[0])
            profile = []
            for parent in reversed(history):  # walk back: cell and speed of every step
                profile.append(speeds[j])
                cell, j = cell - shifts[j], parent[cell, j]
            return profile[::-1]
        if not alive.any():
            return None
    return None
