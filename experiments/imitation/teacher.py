"""A privileged teacher for the avoidance scenes: it sees what the policy never does.

Each 0.1 s step it tries ``speeds x turns`` constant commands held for ``horizon`` s,
predicts the robot's arc and every person's straight walk from the simulator's ground
truth (positions and velocities), and takes the command with the most progress toward the
goal among those keeping ``margin`` m from people and walls all along, less
``smoothness`` per m/s and rad/s it differs from the command now driven (so that its
labels follow from what the student sees, its previous action, and do not flip from one
side to the other), and plus ``keep_right`` m for a full right turn (scaled by the turn
rate; so that, like people passing each other, it dodges to its right when both sides
would do, and its student is not taught left and right in the same state, which a mean
squared error averages into straight on); with none, the one with the most clearance. It drives in
:class:`~cae_explore.policy.env.NavigationEnv` and
labels the states a student visits (:mod:`~cae_explore.policy.imitation`); it is not a
method for the robot, which has no ground truth. Our design: the paper has no teacher.
"""
from dataclasses import dataclass

import numpy as np

from cae_explore.params import check_int, check_number
from cae_explore.policy.observation import ObservationParams, unscale_action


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
        radius = env.sim.robot.radius
        x, y = self._arcs(gt.x, gt.y, gt.yaw)                     # (C, T)
        wall = env.sim.world.clearance(np.stack([x.ravel(), y.ravel()], 1),
                                       reach=1.0).reshape(x.shape).min(axis=1)
        clear = wall - radius                                     # (C,)
        people = env.result.pedestrians
        if len(people):
            px = people[:, 0] + people[:, 2] * self.times[:, None]  # (T, N) straight walks
            py = people[:, 1] + people[:, 3] * self.times[:, None]
            gap = np.hypot(px[None] - x[:, :, None], py[None] - y[:, :, None]) - people[:, 4]
            clear = np.minimum(clear, gap.min(axis=(1, 2)) - radius)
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
