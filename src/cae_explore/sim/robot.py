"""Differential-drive kinematics with exact arc integration, and odometry with noise."""
import math
from dataclasses import dataclass

from ..frames import wrap_angle
from ..params import check_choice, check_number
from ..robot import TURTLEBOT2, RobotDescription


# Odometry error profiles: relative speed noise, relative turn-rate noise (standard
# deviations, drawn every step) and a constant turn-rate bias, rad/s. ``turtlebot2``: the
# Kobuki base reports speed from wheel encoders (11.7 ticks per mm, kobuki_driver's
# parameters: quantisation is negligible; the error is slip and wheel wear, 2 % here) and
# heading from its factory-calibrated one-axis gyro (the turn-rate noise, 3 %, and a bias
# of 0.0005 rad/s = 0.03 deg/s = 108 deg/h, the order of an uncompensated MEMS gyro's bias;
# far below the motion noise amcl and gmapping assume by default). Our choice within those
# bounds: the base's data sheet gives no error figures.
ODOMETRY_PROFILES = {
    "exact": {"odom_noise_v": 0.0, "odom_noise_w": 0.0, "odom_drift_w": 0.0},
    "turtlebot2": {"odom_noise_v": 0.02, "odom_noise_w": 0.03, "odom_drift_w": 0.0005},
}
TURTLEBOT2_ODOMETRY = ODOMETRY_PROFILES["turtlebot2"]


@dataclass(frozen=True)
class RobotParams:
    """The simulated differential-drive base.

    Attributes:
        radius (m), v_max (m/s), w_max (rad/s), a_max (m/s^2), alpha_max (rad/s^2): the
            footprint and limits, as in :class:`cae_explore.robot.RobotDescription`
            (defaults: :data:`~cae_explore.robot.TURTLEBOT2`; the same checks).
        odometry: the odometry's error profile, a key of :data:`ODOMETRY_PROFILES`
            (``turtlebot2``, the default, or ``exact``); it sets the three values below
            that are not given.
        odom_noise_v: relative standard deviation of the odometry's linear speed (0 = exact).
        odom_noise_w: relative standard deviation of the odometry's turn rate (0 = exact).
        odom_drift_w: constant bias added to the odometry's turn rate, rad/s (gyro drift).
    """

    radius: float = TURTLEBOT2.radius
    v_max: float = TURTLEBOT2.v_max
    w_max: float = TURTLEBOT2.w_max
    a_max: float = TURTLEBOT2.a_max
    alpha_max: float = TURTLEBOT2.alpha_max
    odometry: str = "turtlebot2"
    odom_noise_v: float = None
    odom_noise_w: float = None
    odom_drift_w: float = None

    def __post_init__(self):
        RobotDescription(radius=self.radius, v_max=self.v_max, w_max=self.w_max,
                         a_max=self.a_max, alpha_max=self.alpha_max)
        check_choice("robot.odometry", self.odometry, set(ODOMETRY_PROFILES))
        for name, value in ODOMETRY_PROFILES[self.odometry].items():
            if getattr(self, name) is None:
                object.__setattr__(self, name, value)
        check_number("robot.odom_noise_v", self.odom_noise_v, 0.0, 1.0)
        check_number("robot.odom_noise_w", self.odom_noise_w, 0.0, 1.0)
        check_number("robot.odom_drift_w", self.odom_drift_w, -1.0, 1.0, "rad/s")


def integrate_arc(x, y, yaw, v, w, dt):
    """Pose after driving at constant (v, w) for dt, exactly (a circular arc or a line).

    Args: pose (m, m, rad), v (m/s), w (rad/s), dt (s). Returns ``(x, y, yaw)``, yaw wrapped
    into [-pi, pi).
    """
    if abs(w) < 1e-9:
        x += v * dt * math.cos(yaw)
        y += v * dt * math.sin(yaw)
    else:
        new_yaw = yaw + w * dt
        x += v / w * (math.sin(new_yaw) - math.sin(yaw))
        y -= v / w * (math.cos(new_yaw) - math.cos(yaw))
        yaw = new_yaw
    return x, y, wrap_angle(yaw)


def limit_velocity(params, v_now, w_now, v_cmd, w_cmd, dt):
    """The (v, w) the base reaches from (v_now, w_now) toward a command in dt.

    The command is clipped to the speed limits, then approached within the acceleration
    limits (the base's velocity smoother). Returns ``(v, w)`` in m/s and rad/s.
    """
    v_cmd = min(max(v_cmd, -params.v_max), params.v_max)
    w_cmd = min(max(w_cmd, -params.w_max), params.w_max)
    dv = params.a_max * dt
    dw = params.alpha_max * dt
    v = v_now + min(max(v_cmd - v_now, -dv), dv)
    w = w_now + min(max(w_cmd - w_now, -dw), dw)
    return v, w


def odometry_twist(params, v, w, rng):
    """What the wheel encoders and gyro report for a true twist (v, w): noise and drift."""
    if params.odom_noise_v > 0:
        v = v * (1.0 + rng.normal(0.0, params.odom_noise_v))
    if params.odom_noise_w > 0:
        w = w * (1.0 + rng.normal(0.0, params.odom_noise_w))
    return v, w + params.odom_drift_w
