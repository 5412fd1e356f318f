"""Local navigation: observations, the numpy actor the robot runs, rewards.

Training code (torch networks, TD3, the gymnasium environment) lives in modules that import
torch or gymnasium themselves and are not imported here, so the robot side stays on
numpy, scikit-learn and pyyaml.
"""
from .actor import NumpyActor, PolicyModelError
from .observation import ObservationParams, observe, scale_action

__all__ = ["NumpyActor", "PolicyModelError", "ObservationParams", "observe", "scale_action"]
