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
        x, y = self._arcs(gt.x, gt.y, gt.yaw)                          # (C, T)
        unsafe = self._clearances(env, x, y) < self.params.margin      # (C, T)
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
        T = len(self.times)
        k = int(round(self.split / (self.times[1] - self.times[0])))
        x1, y1 = self._arcs(gt.x, gt.y, gt.yaw)                        # (C, T)
        C = len(self.v)
        # Every second command's arc from each first arc's end: (C, C, T), first command on
        # axis 0; kept for the times left after the first segment.
        yaw1 = (gt.yaw + self.w * self.times[k - 1])[:, None, None]
        x2, y2 = self._arcs(x1[:, k - 1, None, None], y1[:, k - 1, None, None], yaw1)
        X = np.concatenate([np.broadcast_to(x1[:, None, :k], (C, C, k)), x2[..., :T - k]], 2)
        Y = np.concatenate([np.broadcast_to(y1[:, None, :k], (C, C, k)), y2[..., :T - k]], 2)
        clear = self._clearances(env, X, Y).min(axis=2)                # (C, C)
        progress = np.hypot(gx - gt.x, gy - gt.y) - np.hypot(gx - X[:, :, -1], gy - Y[:, :, -1])
        safe = clear >= self.params.margin
        best = np.argmax(np.where(safe, progress, -np.inf)) if safe.any() else np.argmax(clear)
        first = np.unravel_index(best, safe.shape)[0]
        return float(self.v[first]), float(self.w[first])
