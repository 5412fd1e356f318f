"""The robot: one description of its footprint, limits and laser mount.

Every dataclass that needs the robot's radius or limits takes its defaults from
:data:`TURTLEBOT2`, and both ROS nodes read one ``~robot``-level set of keys into a
:class:`RobotDescription` (``params/robot.yaml``, or a profile's ``robot.yaml``), so that
the explorer, the policy, the safety layer and the simulator cannot disagree on the robot.
"""
import math
from dataclasses import dataclass

from .params import check_bool, check_number


@dataclass(frozen=True)
class RobotDescription:
    """A differential-drive base with a planar laser. Defaults: TurtleBot2 (Kobuki).

    Attributes:
        radius: footprint radius, m (Kobuki: 0.354 m across).
        v_max: largest forward or backward speed, m/s (Kobuki: 0.7).
        w_max: largest turn rate, rad/s (Kobuki: 180 deg/s).
        a_max: linear acceleration limit, m/s^2 (Kobuki velocity smoother: 1.0).
        alpha_max: angular acceleration limit, rad/s^2 (Kobuki velocity smoother: 2.0).
        laser_x, laser_y: the laser's position on base_link, m.
        laser_yaw: its heading on base_link, rad.
        laser_upside_down: mounted rolled over, so that its beam angles are mirrored.
    """

    radius: float = 0.177
    v_max: float = 0.7
    w_max: float = math.pi
    a_max: float = 1.0
    alpha_max: float = 2.0
    laser_x: float = 0.0
    laser_y: float = 0.0
    laser_yaw: float = 0.0
    laser_upside_down: bool = False

    def __post_init__(self):
        check_number("robot.radius", self.radius, 0.0, 5.0, "m", low_open=True)
        check_number("robot.v_max", self.v_max, 0.0, 10.0, "m/s", low_open=True)
        check_number("robot.w_max", self.w_max, 0.0, 20.0, "rad/s", low_open=True)
        check_number("robot.a_max", self.a_max, 0.0, math.inf, "m/s^2", low_open=True)
        check_number("robot.alpha_max", self.alpha_max, 0.0, math.inf, "rad/s^2",
                     low_open=True)
        check_number("robot.laser_x", self.laser_x, -5.0, 5.0, "m")
        check_number("robot.laser_y", self.laser_y, -5.0, 5.0, "m")
        check_number("robot.laser_yaw", self.laser_yaw, -7.0, 7.0, "rad")
        check_bool("robot.laser_upside_down", self.laser_upside_down)

    @property
    def mount(self):
        """The laser mount as :func:`~cae_explore.perception.check_scan` takes it:
        ``(x, y, yaw, upside_down)``."""
        return (self.laser_x, self.laser_y, self.laser_yaw, self.laser_upside_down)


TURTLEBOT2 = RobotDescription()
