"""Between any controller and ``cmd_vel``: the time-to-collision shield (people and a margin
from static obstacles, :mod:`.shield`) and the safety layer (stale sensors, bad numbers,
braking before obstacles, limits, :mod:`.layer`). A controller's command passes the shield
first, then the layer."""
from .layer import SafetyLayer, SafetyParams
from .shield import Shield, ShieldParams, people_now

__all__ = ["SafetyLayer", "SafetyParams", "Shield", "ShieldParams", "people_now"]
