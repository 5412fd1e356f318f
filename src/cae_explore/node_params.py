"""The ROS nodes' own parameters, one dataclass per node: the one source of their defaults.

``params/{explorer,policy,sim}.yaml`` hold these defaults (a test keeps them equal) and
``params/robot.yaml`` the :class:`~cae_explore.robot.RobotDescription` both the explorer
and the policy load. Each node reads its private namespace with :func:`split_params`:
every key is the node's, the robot's, or (explorer only) the exploration's
(:class:`~cae_explore.planning.ExplorerParams`); any other key is refused by name.
ROS-free, so the defaults are testable without a master.
"""
import math
from dataclasses import dataclass, fields, replace
from typing import Optional

from .errors import ParameterError
from .params import check_bool, check_choice, check_int, check_number
from .policy.driver import DriverParams
from .robot import TURTLEBOT2, RobotDescription
from .perception.scan_health import ScanHealthParams
from .safety import SafetyParams, ShieldParams

LASER_MOUNTS = ("parameters", "tf")  # the mount from robot.laser_* or from TF


def _check_input_times(p):
    """The input checks' times both nodes share (s, wall clock)."""
    check_number("~odom_settle_time", p.odom_settle_time, 0, 60, "s")
    ScanHealthParams(p.max_no_return_time)  # its own range check, named


def _check_text(name, value):
    if not isinstance(value, str):
        raise ParameterError(f"{name}: expected a string, got {value!r}")


def _check_frame(name, value):
    """A TF frame id: a string that is not empty."""
    _check_text(name, value)
    if not value.strip():
        raise ParameterError(f"{name}: a frame id cannot be empty")


@dataclass(frozen=True)
class ExplorerNodeParams:
    """The explorer node (cae_explorer) itself.

    Attributes:
        goal: ``[x, y]`` in ``map_frame``, m; None: wait for ``/move_base_simple/goal``.
        controller: ``simple`` (this node drives with the go-to-point controller) or
            ``external`` (the policy node drives; this node publishes only the decision).
        odom_frame: the frame of odometry (and of ``~waypoint`` and ``~people``, for a
            driver that follows them by odometry).
        map_frame: the frame of the map, the goal, ``~status``, ``~candidates`` and
            ``~trajectory`` (REP 105); it starts as the odom frame.
        map_source: ``internal`` (this node matches each scan to its own map and publishes
            ``map`` and the TF ``map_frame -> odom_frame``) or ``external`` (a SLAM node on
            the robot publishes both: this node reads ``map`` and the transform, and
            builds no map).
        transform_tolerance: s the published ``map -> odom`` is dated past its scan (as
            amcl's), so that TF can look up the robot in the map up to then.
        status_rate, candidates_rate, map_rate: Hz of ~status, ~candidates (with the
            markers and ~trajectory) and the map.
        time_limit: s of ROS time after the goal before outcome ``timeout``; 0: none.
        max_odom_jump: m; odometry moving farther in one message is refused.
        odom_settle_time: s (wall clock) the odometry after a refused jump must agree with
            itself before it is accepted as the new stream.
        max_no_return_time: s (wall clock) scans with no hit at all may last before the
            laser counts as blind (:class:`~cae_explore.perception.scan_health.ScanHealthParams`).
        max_goal_distance: m; a goal farther than this from the robot (or from the odom
            origin before the first odometry) is refused with a warning. Our choice: 200 m,
            half the map's ``max_size``.
        end_on_contact: a contact event on ``contacts`` (the simulator's) ends the run
            with outcome ``collision``, as headless trials end; false: log it and go on.
        scan_odom_tolerance: s a scan's stamp may lie past the newest odometry (its pose
            is extrapolated); farther scans are skipped with a warning.
        shutdown_on_done: end the node (and a launch that requires it) with the outcome.
        laser_mount: ``parameters`` (the robot description's laser_*) or ``tf``.
        world, seed: recorded on /cae_explore/run_info for bags (a run name and its seed).
        shield: with ``controller: simple``, pass its commands through the time-to-collision
            shield (:class:`~cae_explore.safety.Shield`) before the safety layer.
    """

    goal: Optional[list] = None
    controller: str = "simple"
    odom_frame: str = "odom"
    map_frame: str = "map"
    map_source: str = "internal"
    transform_tolerance: float = 0.1
    status_rate: float = 2.0
    candidates_rate: float = 2.0
    map_rate: float = 1.0
    time_limit: float = 0.0
    max_odom_jump: float = 1.0
    odom_settle_time: float = 1.0
    max_no_return_time: float = ScanHealthParams.max_no_return_time
    max_goal_distance: float = 200.0
    end_on_contact: bool = True
    scan_odom_tolerance: float = 0.1
    shutdown_on_done: bool = False
    laser_mount: str = "parameters"
    world: str = ""
    seed: int = 0
    shield: bool = True

    def __post_init__(self):
        if self.goal is not None:
            if not isinstance(self.goal, (list, tuple)) or len(self.goal) != 2:
                raise ParameterError(f"~goal: expected [x, y] in m, got {self.goal!r}")
            object.__setattr__(self, "goal", [check_number("~goal", v, unit="m")
                                              for v in self.goal])
        check_choice("~controller", self.controller, {"simple", "external"})
        _check_frame("~odom_frame", self.odom_frame)
        _check_frame("~map_frame", self.map_frame)
        if self.map_frame == self.odom_frame:
            raise ParameterError(f"~map_frame: must differ from ~odom_frame "
                                 f"({self.odom_frame!r}): map -> odom is a transform")
        check_choice("~map_source", self.map_source, {"internal", "external"})
        check_number("~transform_tolerance", self.transform_tolerance, 0, 10, "s")
        for name in ("status_rate", "candidates_rate", "map_rate"):
            check_number(f"~{name}", getattr(self, name), 0, 100, "Hz", low_open=True)
        check_number("~time_limit", self.time_limit, 0, 1e7, "s")
        check_number("~max_odom_jump", self.max_odom_jump, 0, 1000, "m", low_open=True)
        _check_input_times(self)
        check_number("~max_goal_distance", self.max_goal_distance, 0, 5000, "m", low_open=True)
        check_bool("~end_on_contact", self.end_on_contact)
        if self.goal is not None and math.hypot(*self.goal) > self.max_goal_distance:
            raise ParameterError(f"~goal: {self.goal} is {math.hypot(*self.goal):.4g} m from the "
                                 f"map origin, more than ~max_goal_distance "
                                 f"{self.max_goal_distance:g} m")
        check_number("~scan_odom_tolerance", self.scan_odom_tolerance, 0, 1, "s")
        check_bool("~shutdown_on_done", self.shutdown_on_done)
        check_bool("~shield", self.shield)
        check_choice("~laser_mount", self.laser_mount, set(LASER_MOUNTS))
        if isinstance(self.world, (int, float)) and not isinstance(self.world, bool):
            object.__setattr__(self, "world", str(self.world))  # roslaunch typed a name as a number
        _check_text("~world", self.world)
        check_int("~seed", self.seed, 0, 2 ** 31)


@dataclass(frozen=True)
class PolicyNodeParams:
    """The policy node (cae_policy). The robot's limits come from the robot description.

    Attributes:
        model: path of the actor ``.npz`` (required; the launch files set it).
        stale_after: s (wall clock); scan or odometry older than this: the driver sends zero.
        goal_tolerance: m; the driver stops this near the local goal.
        turn_in_place_above, turn_in_place_until: rad; a goal beyond the first bearing is
            turned to on the spot until within the second (:class:`DriverParams`).
        turn_in_place_clear: m; ... only with no laser hit nearer in the robot-wide lane
            toward it.
        stuck_speed, stuck_after, stuck_clear: m/s, s, m; an actor slower than the first
            for the second is taken over (the goal pursued) while the robot-wide lane
            toward the goal is free for the third (0 s: never).
        max_odom_jump: m; odometry moving farther in one message is refused.
        odom_settle_time, max_no_return_time: s (wall clock), as the explorer's.
        laser_mount: ``parameters`` (the robot description's laser_*) or ``tf``.
        safety_margin: m the safety layer's swept braking path keeps from any laser hit.
        safety_reaction_time: s of motion before braking starts.
        safety_stale_after: s (wall clock); scan or odometry older than this zeroes cmd_vel within one
            20 ms watchdog tick; must exceed the laser's scan period.
        safety_escape_turn: rad/s turned toward the freer side when blocked.
        safety_back_off_after, safety_back_off_speed, safety_back_off_time: s blocked
            before a wedged robot backs off, m/s and s of its backing (0 m/s: never).
        shield: pass the policy's commands through the time-to-collision shield
            (:class:`~cae_explore.safety.Shield`, on the explorer's ``people``) first.
        shield_horizon: s people are predicted ahead at constant velocity.
        shield_person_margin: m kept from a person beyond both radii.
        shield_static_margin: m an evasion from a person keeps from any laser hit.
        shield_turn_at_walls: also predict that a person walking into a wall turns back.
        shield_wall_clearance: m before a laser hit at which such a person turns.
        shield_back_off_speed: m/s of the shield's backing-off (0: never back).
        shield_walking_speed: m/s a slower walking person may speed up to (0: never).
        shield_speed_up_reach: m; only people this near the robot are predicted to.
        shield_min_person_radius: m a person's body is taken at least.
        shield_people_max_age: s (ROS time); people messages older than this are not used
            (the tracker stopped: the shield then passes commands unchanged).
    """

    model: str = ""
    stale_after: float = DriverParams.stale_after
    goal_tolerance: float = DriverParams.goal_tolerance
    turn_in_place_above: float = DriverParams.turn_in_place_above
    turn_in_place_until: float = DriverParams.turn_in_place_until
    turn_in_place_clear: float = DriverParams.turn_in_place_clear
    stuck_speed: float = DriverParams.stuck_speed
    stuck_after: float = DriverParams.stuck_after
    stuck_clear: float = DriverParams.stuck_clear
    max_odom_jump: float = 1.0
    odom_settle_time: float = 1.0
    max_no_return_time: float = ScanHealthParams.max_no_return_time
    laser_mount: str = "parameters"
    safety_margin: float = SafetyParams.margin
    safety_reaction_time: float = SafetyParams.reaction_time
    safety_stale_after: float = SafetyParams.stale_after
    safety_escape_turn: float = SafetyParams.escape_turn
    safety_back_off_after: float = SafetyParams.back_off_after
    safety_back_off_speed: float = SafetyParams.back_off_speed
    safety_back_off_time: float = SafetyParams.back_off_time
    shield: bool = True
    shield_horizon: float = ShieldParams.horizon
    shield_person_margin: float = ShieldParams.person_margin
    shield_static_margin: float = ShieldParams.static_margin
    shield_turn_at_walls: bool = ShieldParams.turn_at_walls
    shield_wall_clearance: float = ShieldParams.wall_clearance
    shield_back_off_speed: float = ShieldParams.back_off_speed
    shield_walking_speed: float = ShieldParams.walking_speed
    shield_speed_up_reach: float = ShieldParams.speed_up_reach
    shield_min_person_radius: float = ShieldParams.min_person_radius
    shield_people_max_age: float = 1.0

    def __post_init__(self):
        _check_text("~model", self.model)
        check_number("~max_odom_jump", self.max_odom_jump, 0, 1000, "m", low_open=True)
        _check_input_times(self)
        check_choice("~laser_mount", self.laser_mount, set(LASER_MOUNTS))
        check_bool("~shield", self.shield)
        check_number("~shield_people_max_age", self.shield_people_max_age, 0, 60, "s",
                     low_open=True)
        self.driver(TURTLEBOT2)  # the ranges are the driver's and the layers'
        self.safety(TURTLEBOT2)
        self.shield_params(TURTLEBOT2)

    def driver(self, robot):
        """The :class:`DriverParams` for ``robot``."""
        return DriverParams.for_robot(robot, **self._settings_of(DriverParams, ""))

    def safety(self, robot):
        """The :class:`SafetyParams` for ``robot``."""
        return SafetyParams.for_robot(robot, **self._settings_of(SafetyParams, "safety_"))

    def shield_params(self, robot, v_max=math.inf, w_max=math.inf):
        """The :class:`ShieldParams` for ``robot`` and a controller of these limits (m/s,
        rad/s)."""
        return ShieldParams.for_controller(robot, v_max, w_max,
                                           **self._settings_of(ShieldParams, "shield_"))

    def _settings_of(self, params_class, prefix):
        """``{field: value}``: each field of ``params_class`` this node has a parameter
        for, named ``prefix + field``."""
        return {f.name: getattr(self, prefix + f.name) for f in fields(params_class)
                if hasattr(self, prefix + f.name)}


@dataclass(frozen=True)
class SimNodeParams:
    """The simulator node (cae_sim).

    Attributes:
        world: world YAML or map_server YAML (required; the launch files set it).
        start: ``[x, y, yaw]`` (m, m, rad) and goal ``[x, y]`` (m): override the world's.
        laser: a laser profile name or a mapping of overrides; None: the world's.
        seed: random seed of the run (noise, pedestrians, training layouts).
        pedestrians_react: override every pedestrian's reaction to the robot; None: as
            the world says.
        pedestrians: false: the world without its pedestrians (its static version).
        update_rate: Hz of simulated time: physics steps per simulated second.
        odom_rate: Hz of odometry, TF and ground truth, at most update_rate.
        real_time_factor: simulated s per wall s; 0 runs as fast as possible.
        cmd_vel_timeout: s of sim time after which a command is replaced by zero.
        lockstep: after each scan, wait for the next cmd_vel and, once the explorer has
            sent one, its ``decided`` of that scan (at most ``lockstep_timeout`` s of wall
            time) before simulating on, once a controller has answered one: a busy machine
            then slows the simulation down instead of making the nodes drop scans, so a run
            at real_time_factor 4 drives as at 1 (Gazebo's lockstep idea; our choice).
            Until the first cmd_vel and the first ``decided`` the world holds at its start
            (time stands still), so nodes that start slowly find it as a headless run
            starts: for the whole system (explore.launch), not the simulator alone. Off: the simulator
            never waits (as stage_ros).
        lockstep_timeout: s of wall time waited for a command after a scan.
        odom_frame, base_frame, robot_frame, laser_frame: frame ids; world_frame: that of the
            ground truth and the pedestrians (the world file's coordinates; no TF joins it
            to the robot's frames, and the explorer's map frame is another).
    """

    world: str = ""
    start: Optional[list] = None
    goal: Optional[list] = None
    laser: object = None
    seed: int = 0
    pedestrians_react: Optional[bool] = None
    pedestrians: bool = True
    update_rate: float = 40.0
    odom_rate: float = 20.0
    real_time_factor: float = 1.0
    cmd_vel_timeout: float = 0.2
    lockstep: bool = False
    lockstep_timeout: float = 0.5
    odom_frame: str = "odom"
    base_frame: str = "base_footprint"
    robot_frame: str = "base_link"
    laser_frame: str = "base_laser_link"
    world_frame: str = "world"

    def __post_init__(self):
        _check_text("~world", self.world)
        check_int("~seed", self.seed, 0, 2 ** 32 - 1)
        if self.pedestrians_react is not None:
            check_bool("~pedestrians_react", self.pedestrians_react)
        check_bool("~pedestrians", self.pedestrians)
        check_number("~update_rate", self.update_rate, 0, 1000, "Hz", low_open=True)
        check_number("~odom_rate", self.odom_rate, 0, self.update_rate, "Hz", low_open=True)
        check_number("~real_time_factor", self.real_time_factor, 0, 1000)
        check_number("~cmd_vel_timeout", self.cmd_vel_timeout, 0, 10, "s", low_open=True)
        check_bool("~lockstep", self.lockstep)
        check_number("~lockstep_timeout", self.lockstep_timeout, 0, 10, "s", low_open=True)
        for name in ("odom_frame", "base_frame", "robot_frame", "laser_frame", "world_frame"):
            _check_frame(f"~{name}", getattr(self, name))


def field_names(cls):
    """The parameter names of a dataclass."""
    return {f.name for f in fields(cls)}


def from_mapping(cls, values, prefix="~"):
    """``cls`` with the defaults replaced by ``values``, whose keys must all be ``cls``'s
    fields (``prefix`` names where they were read, for the error message)."""
    if not isinstance(values, dict):
        raise ParameterError(f"{prefix.rstrip('/')}: expected a mapping, got {values!r}")
    unknown = set(values) - field_names(cls)
    if unknown:
        raise ParameterError(f"{prefix}{sorted(unknown)[0]}: unknown parameter; known: "
                             f"{sorted(field_names(cls))}")
    try:
        return replace(cls(), **values)
    except TypeError as exc:
        raise ParameterError(f"{prefix}: {exc}") from None


def split_params(private, node_cls, rest_allowed=False):
    """A node's private parameters as ``(node params, robot, rest)``.

    ``private["robot"]`` is the :class:`RobotDescription` (``~robot/radius`` ...); the
    node's own keys make ``node_cls``; ``rest`` holds the others, which must be none
    unless ``rest_allowed`` (the explorer's exploration parameters): otherwise the first
    is refused by name.
    """
    private = dict(private or {})
    robot = from_mapping(RobotDescription, private.pop("robot", {}), "~robot/")
    node_keys = field_names(node_cls)
    node = from_mapping(node_cls, {k: v for k, v in private.items() if k in node_keys})
    rest = {k: v for k, v in private.items() if k not in node_keys}
    if rest and not rest_allowed:
        raise ParameterError(f"~{sorted(rest)[0]}: unknown parameter; known: "
                             f"{sorted(node_keys | {'robot'})}")
    return node, robot, rest


def explorer_node_params(private):
    """The explorer node's private parameters as ``(ExplorerNodeParams, RobotDescription,
    ExplorerParams)``, checked; the exploration's robot radius is the robot's."""
    from .planning.config import explorer_params_from_dict  # planning imports perception
    node, robot, rest = split_params(private, ExplorerNodeParams, rest_allowed=True)
    for group in ("clusters", "frontier"):
        if isinstance(rest.get(group), dict) and "robot_radius" in rest[group]:
            raise ParameterError(f"~{group}/robot_radius: set by the robot description: "
                                 "use ~robot/radius")
    return node, robot, explorer_params_from_dict(rest).for_robot(robot.radius)
