"""Rewards for the static pretraining and the transfer to moving people.

* Static (DRL-robot-navigation's form): +goal_reward at the goal, -collision_penalty on
  contact, else ``v / 2 - |w| / 2 - r3(d_min) / 2`` with ``r3(x) = 1 - x`` below 1 m.
* Transfer: the static step terms, plus
  1. an artificial potential field as a potential difference per step: attraction
     ``k_att (d_goal_before - d_goal_after)`` and repulsion ``-(U_after - U_before)`` with
     ``U = eta / 2 (1 / rho - 1 / rho0)^2`` inside ``rho0`` of the nearest obstacle, with
     rho no smaller than ``rho_min`` and U no larger than ``u_max`` (so a step's reward
     stays bounded next to a wall);
  2. time-to-collision danger regions: a danger zone of radius ``R + v t_danger`` and a
     warning zone of radius ``R + v t_warning`` round the robot (R its radius, v its speed);
     a pedestrian or obstacle inside a zone costs ``c_danger (1 - ttc / t_danger)`` or
     ``c_warning (1 - ttc / t_warning)``, with the time to collision of the two discs from
     their relative velocity (closed form, :func:`time_to_collision`). With
     ``ttc_zone_speed = "relative"`` v is each other's speed relative to the robot instead
     (the zones then only ask ttc below t_zone, which implies being inside them): with the
     robot's own speed a robot that stops shrinks both zones to its footprint, so a person
     about to walk into it costs nothing, and stopping in a person's way looks safe;
  3. the delayed attributed reward: the terminal reward is also credited to the last
     ``attribution_steps`` transitions, discounted (applied by the trainer's buffer);
  4. optionally, ``time_penalty`` per step (0 by default, as the shipped models were
     trained): without it, standing still among people (no progress, no collision risk
     of its own making) earns about as much as trying, and long transfers learn to freeze.
* Shaped (our design, against freezing by a time and a time-out cost): +goal_reward and
  -collision_penalty as above, and per step
  ``k_att (d_goal - gamma d_goal') + (U - gamma U')`` (the attraction and the repulsion as
  potential differences, ``gamma Phi(s') - Phi(s)`` with ``Phi = -k_att d_goal - U`` and
  ``Phi = 0`` at a terminal state: Ng et al. 1999, which cannot change the optimal policy,
  so that what is best is decided by the goal, the collision, the TTC zones and time
  alone), minus the TTC zones' cost (sized as ``ttc_zone_speed`` says: ``relative`` for
  this reward, see 2.), minus ``time_penalty``, and ``timeout_penalty`` on the step an episode runs
  out of time. The static step terms are left out: ``v / 2`` paid for speed whatever its
  direction and ``|w| / 2`` charged for the turns that dodge a person. ``gamma`` should be
  TD3's (the trainer passes its own).
The paper's region sizes and its equation (5) are lost: every constant is a documented
parameter and our choice. The rewards may use the simulator's ground truth; the policy
sees only the laser, the goal and its previous action.
"""
from dataclasses import dataclass

import numpy as np

from ..params import check_choice, check_int, check_number

TTC_ZONE_SPEEDS = ("robot", "relative")  # RewardParams.ttc_zone_speed: see 2. above
REWARD_KINDS = ("static", "transfer", "shaped")  # NavigationEnv reward, TrainConfig.reward


@dataclass(frozen=True)
class RewardParams:
    goal_reward: float = 100.0
    collision_penalty: float = 100.0
    near_distance: float = 1.0     # m: r3 starts below this
    k_att: float = 2.0             # per m of progress toward the goal
    eta: float = 0.05              # repulsion strength, m
    rho0: float = 0.8              # m: repulsion reach
    rho_min: float = 0.05          # m: closer counts as this close
    u_max: float = 2.0             # cap of the repulsive potential
    t_danger: float = 1.0          # s
    t_warning: float = 2.5         # s
    c_danger: float = 3.0
    c_warning: float = 1.0
    attribution_steps: int = 10
    attribution_decay: float = 0.8
    time_penalty: float = 0.0      # per step of the transfer reward (see 4. above)
    ttc_zone_speed: str = "robot"  # zone size from the robot's speed or the relative one (2.)
    timeout_penalty: float = 0.0   # on the step an episode times out (shaped only)
    gamma: float = 0.99            # discount of the shaped reward's potential differences

    def __post_init__(self):
        for name in ("goal_reward", "collision_penalty", "k_att", "eta", "c_danger",
                     "c_warning", "time_penalty", "timeout_penalty"):
            check_number(f"reward.{name}", getattr(self, name), 0, 1e4)
        for name in ("near_distance", "rho0", "rho_min", "u_max", "t_danger", "t_warning"):
            check_number(f"reward.{name}", getattr(self, name), 0, 100, low_open=True)
        if self.t_warning < self.t_danger:
            from ..errors import ParameterError
            raise ParameterError("reward.t_warning must not be below reward.t_danger")
        check_choice("reward.ttc_zone_speed", self.ttc_zone_speed, set(TTC_ZONE_SPEEDS))
        check_int("reward.attribution_steps", self.attribution_steps, 0, 1000)
        check_number("reward.attribution_decay", self.attribution_decay, 0, 1)
        check_number("reward.gamma", self.gamma, 0, 1, high_open=True)


def time_to_collision(p, v, radius):
    """Smallest t >= 0 with |p + v t| = radius, for relative position p and velocity v.

    Args: p, v: ``(..., 2)`` (m, m/s); radius: sum of the two radii, m. Returns ``(...)``
    seconds: 0 when already touching, ``inf`` when the discs never meet.
    """
    p, v = np.asarray(p, np.float64), np.asarray(v, np.float64)
    a = np.sum(v * v, axis=-1)
    b = 2 * np.sum(p * v, axis=-1)
    c = np.sum(p * p, axis=-1) - radius ** 2
    disc = b * b - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (-b - np.sqrt(np.maximum(disc, 0.0))) / (2 * a)
    t = np.where((disc < 0) | (a == 0) | (t < 0), np.inf, t)
    return np.where(c <= 0, 0.0, t)


def static_step_reward(v, w, d_min, params=RewardParams()):
    """DRL-robot-navigation's step reward for speed v (m/s), turn w (rad/s), d_min (m)."""
    r3 = params.near_distance - d_min if d_min < params.near_distance else 0.0
    return v / 2 - abs(w) / 2 - r3 / 2


def repulsive_potential(rho, params=RewardParams()):
    """``eta / 2 (1 / rho - 1 / rho0)^2`` inside rho0 of an obstacle (rho >= rho_min, capped
    at u_max), else 0."""
    if rho >= params.rho0:
        return 0.0
    rho = max(rho, params.rho_min)
    return min(params.u_max, 0.5 * params.eta * (1.0 / rho - 1.0 / params.rho0) ** 2)


def ttc_penalty(robot_xy, robot_vel, robot_radius, others, params=RewardParams()):
    """TTC danger-region penalty (>= 0) against ``others`` ``(N, 5)``: x, y, vx, vy, r.

    A zone is a disc round the robot of radius ``R + speed x t_zone``, speed the robot's
    or (``params.ttc_zone_speed == "relative"``) each other's relative to it; an other
    whose edge lies inside it and whose time to collision is below t_zone costs the
    zone's amount.
    """
    if len(others) == 0:
        return 0.0
    rel_p = others[:, :2] - robot_xy
    rel_v = others[:, 2:4] - robot_vel
    if params.ttc_zone_speed == "relative":
        speed = np.hypot(rel_v[:, 0], rel_v[:, 1])
    else:
        speed = np.full(len(others), float(np.hypot(*robot_vel)))
    gap = np.hypot(rel_p[:, 0], rel_p[:, 1]) - others[:, 4]
    ttc = time_to_collision(rel_p, rel_v, robot_radius + others[:, 4])
    penalty = 0.0
    for i in range(len(others)):
        if gap[i] <= robot_radius + speed[i] * params.t_danger and ttc[i] < params.t_danger:
            penalty = max(penalty, params.c_danger * (1 - ttc[i] / params.t_danger))
        elif gap[i] <= robot_radius + speed[i] * params.t_warning and ttc[i] < params.t_warning:
            penalty = max(penalty, params.c_warning * (1 - ttc[i] / params.t_warning))
    return penalty
