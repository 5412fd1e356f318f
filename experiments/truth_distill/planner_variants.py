"""Two variants of the constant-velocity planner (``HorizonTeacher``), tried as teachers.

* :class:`LatestContactTeacher`: with no command safe over the horizon, the one whose first
  loss of the margin comes latest (a time-to-collision fallback) instead of the one with the
  most clearance.
* :class:`TwoSegmentTeacher`: plans pairs of commands (the first held ``split`` s, the second
  for the rest of the horizon) and sends the first of the best safe pair.
"""
import numpy as np
from cae_explore.policy.privileged import HorizonTeacher


class LatestContactTeacher(HorizonTeacher):
    """The plain planner's safe set; with none safe, the latest first contact."""

    def command(self, env):
        gt, (gx, gy) = env.result.ground_truth, env.sim.goal
        radius = env.sim.robot.radius
        x, y = self._arcs(gt.x, gt.y, gt.yaw)
        points = np.stack([x.ravel(), y.ravel()], 1)
        gap = env.sim.world.clearance(points, reach=1.0).reshape(x.shape) - radius  # (C, T)
        people = env.result.pedestrians
        if len(people):
            px = people[:, 0] + people[:, 2] * self.times[:, None]
            py = people[:, 1] + people[:, 3] * self.times[:, None]
            g = np.hypot(px[None] - x[:, :, None], py[None] - y[:, :, None]) - people[:, 4]
            g = g.min(axis=2) - radius
            gap = np.minimum(gap, g)
        m = self.params.margin
        unsafe = gap < m  # (C, T)
        first = np.where(unsafe.any(1), unsafe.argmax(1), len(self.times))
        progress = np.hypot(gx - gt.x, gy - gt.y) - np.hypot(gx - x[:, -1], gy - y[:, -1])
        safe = first == len(self.times)
        if safe.any():
            best = int(np.argmax(np.where(safe, progress, -np.inf)))
        else:  # latest first contact, then most progress
            best = int(np.lexsort((-progress, -first))[0])
        return float(self.v[best]), float(self.w[best])


class TwoSegmentTeacher(HorizonTeacher):
    """Command c1 for ``split`` s, then c2 for the rest; sends c1 of the best safe pair."""
    split = 1.0  # s

    def command(self, env):
        gt, (gx, gy) = env.result.ground_truth, env.sim.goal
        radius = env.sim.robot.radius
        T = self.times
        k = int(round(self.split / (T[1] - T[0])))
        x1, y1 = self._arcs(gt.x, gt.y, gt.yaw)            # (C,T)
        C = len(self.v)
        yaw1 = gt.yaw + self.w * T[k - 1]                    # (C,)
        # second arcs from each first arc's end, over the remaining times
        t2 = T[:len(T) - k]
        v, w = self.v[None, :, None], self.w[None, :, None]  # c2 over axis 1
        yaw0 = yaw1[:, None, None]
        x0, y0 = x1[:, k - 1][:, None, None], y1[:, k - 1][:, None, None]
        straight = np.abs(w) < 1e-9
        ws = np.where(straight, 1.0, w)
        yaw = yaw0 + w * t2
        x2 = np.where(straight, x0 + v * t2 * np.cos(yaw0), x0 + v / ws * (np.sin(yaw) - np.sin(yaw0)))
        y2 = np.where(straight, y0 + v * t2 * np.sin(yaw0), y0 - v / ws * (np.cos(yaw) - np.cos(yaw0)))
        X = np.concatenate([np.broadcast_to(x1[:, None, :k], (C, C, k)), x2], 2)  # (C,C,T)
        Y = np.concatenate([np.broadcast_to(y1[:, None, :k], (C, C, k)), y2], 2)
        wall = env.sim.world.clearance(np.stack([X.ravel(), Y.ravel()], 1), reach=1.0).reshape(X.shape).min(2)
        clear = wall - radius
        people = env.result.pedestrians
        if len(people):
            px = people[:, 0] + people[:, 2] * T[:, None]
            py = people[:, 1] + people[:, 3] * T[:, None]
            g = np.full((C, C), np.inf)
            for j in range(len(people)):
                d = np.hypot(px[None, None, :, j] - X, py[None, None, :, j] - Y) - people[j, 4]
                g = np.minimum(g, d.min(2))
            clear = np.minimum(clear, g - radius)
        progress = np.hypot(gx - gt.x, gy - gt.y) - np.hypot(gx - X[:, :, -1], gy - Y[:, :, -1])
        safe = clear >= self.params.margin
        if safe.any():
            best = np.unravel_index(np.argmax(np.where(safe, progress, -np.inf)), safe.shape)[0]
        else:
            best = np.unravel_index(np.argmax(clear), clear.shape)[0]
        return float(self.v[best]), float(self.w[best])
