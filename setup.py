"""Python packaging for catkin: `catkin_python_setup()` reads this file."""
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["cae_explore", "cae_explore.sim", "cae_explore.ros"],
                                 package_dir={"": "src"}))
