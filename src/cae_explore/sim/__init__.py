"""The ROS-free 2D simulator: worlds, robot, laser, pedestrians, collisions, pictures."""
from .laser import PROFILES, LaserParams, laser_from_spec
from .robot import RobotParams
from .simulator import Collision, Pose2D, Scan, Simulator, StepResult
from .world import World, build_world, load_world

__all__ = ["PROFILES", "LaserParams", "laser_from_spec", "RobotParams", "Collision", "Pose2D",
           "Scan", "Simulator", "StepResult", "World", "build_world", "load_world"]
