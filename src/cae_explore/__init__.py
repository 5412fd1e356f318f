"""cae_explore: Cluster Autonomous Exploration for a 2D-laser, differential-drive robot.

The core (everything here except :mod:`cae_explore.ros`) is ROS-free and runs on
Python 3.8 with numpy, scipy and pyyaml only.
"""
__version__ = "0.3.0"
