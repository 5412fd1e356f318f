"""Where the package's data files (models/, worlds/) are: found through the package.

A built or installed catkin workspace is found through rospkg (``ROS_PACKAGE_PATH``, as
``roslaunch`` finds it); a Python without rospkg (the Python 3.8 runtime check) or a shell
without a sourced workspace uses the checkout this module was imported from, whose root
holds ``package.xml``.
"""
from pathlib import Path

PACKAGE = "cae_explore"


def share_dir():
    """The package's share directory (the one holding package.xml, models/, worlds/)."""
    try:
        import rospkg
    except ImportError:
        rospkg = None
    if rospkg is not None:
        try:
            return Path(rospkg.RosPack().get_path(PACKAGE))
        except rospkg.ResourceNotFound:  # not on ROS_PACKAGE_PATH: a plain checkout
            pass
    checkout = Path(__file__).resolve().parents[2]
    if (checkout / "package.xml").is_file():
        return checkout
    raise FileNotFoundError(f"{PACKAGE}: cannot find the package's share directory: source "
                            "its catkin workspace (ROS_PACKAGE_PATH)")


def data_file(*parts):
    """A file of the package, e.g. ``data_file("models", "pretrained.npz")``."""
    return share_dir().joinpath(*parts)
