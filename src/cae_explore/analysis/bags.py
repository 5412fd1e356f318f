"""Bags: the headless runner writes ROS 1 bags like ``rosbag record`` would, and
:func:`analyze_bag` turns any such bag (headless or recorded from ROS) into a results row.

Topics used: ``/odom`` (nav_msgs/Odometry: the distance travelled), and
``/cae_explorer/status`` (cae_explore/ExplorationStatus: outcome, elapsed time, candidates,
map area; the first status with an outcome ends the run, later ones are not read).
``/cae_explore/run_info`` (std_msgs/String, JSON ``{"world", "method", "seed",
"robot_radius"}``) names the run when present; ``/map`` (nav_msgs/OccupancyGrid) and
``/cae_explorer/candidates`` (cae_explore/CandidateArray) and ``/cae_explorer/trajectory``
(nav_msgs/Path, the map-frame poses), when present, give the pictures (their last message
counts; without the path the picture draws the odometry, which drifts from the map).
Contacts are counted up to the end of the run from ``/contacts`` (cae_explore/Contact, the
simulator's events, which the headless runner writes too); a bag without them but with
``/base_pose_ground_truth`` and ``/pedestrians`` has its pedestrian contacts counted from
those (walls are then not seen); a bag with neither counts the outcome ``collision`` as
one. Offline analysis needs rosbags (Python >= 3.10); the robot side never imports this
module.
"""
import json
import math
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.rosbag1 import Writer
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

from ..errors import CaeError
from ..robot import TURTLEBOT2

MSG_DIR = Path(__file__).resolve().parents[3] / "msg"
STATUS_TOPIC, ODOM_TOPIC, INFO_TOPIC = "/cae_explorer/status", "/odom", "/cae_explore/run_info"
MAP_TOPIC, CANDIDATES_TOPIC = "/map", "/cae_explorer/candidates"
TRAJECTORY_TOPIC = "/cae_explorer/trajectory"
CONTACTS_TOPIC, TRUTH_TOPIC, PEDESTRIANS_TOPIC = ("/contacts", "/base_pose_ground_truth",
                                                  "/pedestrians")


class BagError(CaeError, ValueError):
    """A bag cannot be analysed: unreadable, truncated, or without the needed topics."""


def typestore():
    """ROS 1 Noetic types plus cae_explore's own messages."""
    store = get_typestore(Stores.ROS1_NOETIC)
    types = {}
    for path in sorted(MSG_DIR.glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(), f"cae_explore/msg/{path.stem}"))
    store.register(types)
    return store


def stall_fields(explorer, time_s):
    """The ExplorationStatus fields of the explorer's stall watch at ``time_s``, as a dict."""
    since, longest, stalls, recovery, outcome = explorer.stall_report(time_s)
    return {"since_progress": float(since), "longest_no_progress": float(longest),
            "stalls": int(stalls), "recovery": recovery, "recovery_outcome": outcome}


class RunBagWriter:
    """Writes a headless run's odometry and status as a ROS 1 bag."""

    def __init__(self, path, run_info):
        self.store = typestore()
        self.writer = Writer(Path(path))
        self.writer.open()
        t = self.store.types
        self._t = t
        self.odom = self.writer.add_connection(ODOM_TOPIC, "nav_msgs/msg/Odometry",
                                               typestore=self.store)
        self.status = self.writer.add_connection(STATUS_TOPIC, "cae_explore/msg/ExplorationStatus",
                                                 typestore=self.store)
        info = self.writer.add_connection(INFO_TOPIC, "std_msgs/msg/String", typestore=self.store)
        self._write(info, 0.0, t["std_msgs/msg/String"](data=json.dumps(run_info)))
        self.map = self.writer.add_connection(MAP_TOPIC, "nav_msgs/msg/OccupancyGrid",
                                              typestore=self.store)
        self.candidates = self.writer.add_connection(
            CANDIDATES_TOPIC, "cae_explore/msg/CandidateArray", typestore=self.store)
        self.trajectory = self.writer.add_connection(TRAJECTORY_TOPIC, "nav_msgs/msg/Path",
                                                     typestore=self.store)
        self.contacts = None  # added with the first contact

    def _write(self, conn, time_s, msg):
        ns = int(round(time_s * 1e9))
        self.writer.write(conn, ns, self.store.serialize_ros1(msg, conn.msgtype))

    def _header(self, time_s, frame):
        t = self._t
        sec = int(time_s)
        stamp = t["builtin_interfaces/msg/Time"](sec=sec, nanosec=int(round((time_s - sec) * 1e9)))
        return t["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id=frame)

    def write_odom(self, time_s, pose):
        t = self._t
        x, y, yaw = pose
        point = t["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=0.0)
        quat = t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=math.sin(yaw / 2),
                                                 w=math.cos(yaw / 2))
        cov = np.zeros(36)
        pose_msg = t["geometry_msgs/msg/PoseWithCovariance"](
            pose=t["geometry_msgs/msg/Pose"](position=point, orientation=quat), covariance=cov)
        zero = t["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
        twist = t["geometry_msgs/msg/TwistWithCovariance"](
            twist=t["geometry_msgs/msg/Twist"](linear=zero, angular=zero), covariance=cov)
        msg = t["nav_msgs/msg/Odometry"](header=self._header(time_s, "odom"),
                                         child_frame_id="base_footprint", pose=pose_msg,
                                         twist=twist)
        self._write(self.odom, time_s, msg)

    def write_status(self, time_s, explorer, method, turn=0.0):
        """One ExplorationStatus; ``turn``: rad/s turned on the spot (no waypoint)."""
        t = self._t
        point = lambda xy: t["geometry_msgs/msg/Point"](  # noqa: E731
            x=float(xy[0]), y=float(xy[1]), z=0.0)
        wp = explorer.waypoint
        msg = t["cae_explore/msg/ExplorationStatus"](
            header=self._header(time_s, "map"), method=method, state=explorer.state,
            outcome=explorer.outcome or "", goal=point(explorer.goal),
            has_waypoint=wp is not None, waypoint=point(wp if wp is not None else (0, 0)),
            distance_travelled=float(explorer.distance), elapsed=float(time_s),
            candidates_generated=int(explorer.store.generated),
            matches=int(explorer.matcher.matched),
            matches_refused=int(sum(explorer.matcher.refused.values())),
            candidates_open=int(len(explorer.store.open_indices())),
            map_area=float(explorer.grid.known_area()),
            turn=float(turn) if wp is None else 0.0, **stall_fields(explorer, time_s))
        self._write(self.status, time_s, msg)

    def write_contact(self, time_s, collision, position):
        """A contact's start (cae_explore/Contact), as the simulator node publishes it;
        ``collision``: the simulator's Collision; ``position``: the robot's, world frame, m."""
        t = self._t
        if self.contacts is None:
            self.contacts = self.writer.add_connection(CONTACTS_TOPIC, "cae_explore/msg/Contact",
                                                       typestore=self.store)
        msg = t["cae_explore/msg/Contact"](
            header=self._header(time_s, "world"), kind=collision.kind, index=int(collision.index),
            position=t["geometry_msgs/msg/Point"](x=float(position[0]), y=float(position[1]),
                                                  z=0.0))
        self._write(self.contacts, time_s, msg)

    def write_map(self, time_s, grid):
        """The explorer's map as nav_msgs/OccupancyGrid (the node publishes it on /map)."""
        t = self._t
        data = grid.to_msg_data()
        h, w = data.shape
        origin = t["geometry_msgs/msg/Pose"](
            position=t["geometry_msgs/msg/Point"](x=float(grid.origin[0]),
                                                  y=float(grid.origin[1]), z=0.0),
            orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0))
        stamp = self._header(time_s, "odom").stamp
        info = t["nav_msgs/msg/MapMetaData"](map_load_time=stamp,
                                             resolution=float(grid.resolution), width=w,
                                             height=h, origin=origin)
        msg = t["nav_msgs/msg/OccupancyGrid"](header=self._header(time_s, "map"), info=info,
                                              data=np.ascontiguousarray(data).ravel())
        self._write(self.map, time_s, msg)

    def write_candidates(self, time_s, store):
        """Every stored candidate (cae_explore/CandidateArray; cost NaN: not computed)."""
        t = self._t
        items = [t["cae_explore/msg/Candidate"](
            id=int(cid), position=t["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=0.0),
            state=int(state), kind=int(kind), cost=float("nan"))
            for cid, (x, y), state, kind in zip(store.ids, store.xy, store.state, store.kind)]
        msg = t["cae_explore/msg/CandidateArray"](header=self._header(time_s, "map"),
                                                  candidates=items,
                                                  generated=int(store.generated))
        self._write(self.candidates, time_s, msg)

    def write_trajectory(self, time_s, trajectory):
        """The explorer's map-frame path (nav_msgs/Path), ``trajectory`` its ``(t, x, y)``
        list, as the explorer node publishes ``~trajectory``."""
        t = self._t
        poses = [t["geometry_msgs/msg/PoseStamped"](
            header=self._header(when, "map"),
            pose=t["geometry_msgs/msg/Pose"](
                position=t["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=0.0),
                orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)))
            for when, x, y in trajectory]
        self._write(self.trajectory, time_s,
                    t["nav_msgs/msg/Path"](header=self._header(time_s, "map"), poses=poses))

    def close(self):
        self.writer.close()


@dataclass
class BagRun:
    """What one bag holds about a run (map frame, m).

    ``row``: the results row; ``trajectory`` ``(T, 2)`` (the map-frame path if the bag has
    it, else the odometry); ``goal`` ``(2,)``; ``map``: None
    or ``(data (H, W) int8, resolution, origin (x, y))``; ``candidates`` ``(K, 2)`` and
    ``candidate_states`` ``(K,)`` (empty without the topic).
    """

    path: Path
    row: dict
    trajectory: np.ndarray
    goal: np.ndarray
    map: object
    candidates: np.ndarray
    candidate_states: np.ndarray


@contextmanager
def _open_bag(path):
    """An ``AnyReader`` on the bag ``path``; any failure raised as :class:`BagError` naming
    the file (rosbags raises several types for truncated or corrupt files)."""
    if not path.is_file():
        raise BagError(f"{path}: no such bag")
    try:
        with AnyReader([path]) as reader:
            yield reader
    except BagError:
        raise
    except Exception as exc:
        raise BagError(f"{path}: unreadable or truncated bag ({type(exc).__name__}: {exc})") \
            from None


def status_series(path):
    """``(N, 2)`` the run's ``/cae_explorer/status`` as ``(elapsed s, map_area m^2)`` rows up
    to its first outcome, and that outcome (``""`` for none); raises :class:`BagError`."""
    path = Path(path)
    rows, outcome = [], ""
    with _open_bag(path) as reader:
        wanted = [c for c in reader.connections if c.topic == STATUS_TOPIC]
        if not wanted:
            raise BagError(f"{path}: lacks the topic {STATUS_TOPIC}")
        for conn, _, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, conn.msgtype)
            rows.append((float(msg.elapsed), float(msg.map_area)))
            if msg.outcome:
                outcome = msg.outcome
                break
    return np.array(rows, np.float64).reshape(-1, 2), outcome


def analyze_bag(path):
    """One results row from a bag; raises :class:`BagError` naming the file and the problem."""
    return read_bag(path).row


def read_bag(path):
    """A :class:`BagRun` from a bag; raises :class:`BagError` naming the file and the problem."""
    path = Path(path)
    with _open_bag(path) as reader:
        topics = {c.topic for c in reader.connections}
        missing = {ODOM_TOPIC, STATUS_TOPIC} - topics
        if missing:
            raise BagError(f"{path}: lacks the topics {sorted(missing)}")
        info, odom, status, grid, candidates, path_msg = {}, [], None, None, None, None
        contacts, truth, peds, end = [], {}, {}, None
        wanted = [c for c in reader.connections if c.topic in
                  (ODOM_TOPIC, STATUS_TOPIC, INFO_TOPIC, MAP_TOPIC, CANDIDATES_TOPIC,
                   CONTACTS_TOPIC, TRUTH_TOPIC, PEDESTRIANS_TOPIC, TRAJECTORY_TOPIC)]
        for conn, _, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, conn.msgtype)
            if conn.topic == ODOM_TOPIC:
                if end is None:  # (standing still after the end)
                    odom.append((msg.pose.pose.position.x, msg.pose.pose.position.y))
            elif conn.topic == STATUS_TOPIC:
                if end is None:  # the run ends at its first outcome
                    status = msg
                    end = _seconds(msg.header.stamp) if msg.outcome else None
            elif conn.topic == CONTACTS_TOPIC:
                contacts.append(_seconds(msg.header.stamp))
            elif conn.topic == TRUTH_TOPIC:
                p = msg.pose.pose.position
                truth[_seconds(msg.header.stamp)] = (p.x, p.y)
            elif conn.topic == PEDESTRIANS_TOPIC:
                peds[_seconds(msg.header.stamp)] = [
                    (q.position.x, q.position.y, q.radius) for q in msg.pedestrians]
            elif conn.topic == INFO_TOPIC:
                info = json.loads(msg.data)
            elif conn.topic == MAP_TOPIC:
                grid = msg
            elif conn.topic == CANDIDATES_TOPIC:
                candidates = msg
            elif conn.topic == TRAJECTORY_TOPIC:
                path_msg = msg
    if status is None or len(odom) < 2:
        raise BagError(f"{path}: no exploration status or too little odometry recorded")
    xy = np.array(odom)
    distance = float(np.sum(np.hypot(*np.diff(xy, axis=0).T)))
    outcome = status.outcome or "unfinished"
    row = {"world": info.get("world") or path.stem, "method": info.get("method", status.method),
           "seed": info.get("seed", 0), "outcome": outcome, "reached": int(outcome == "reached"),
           "time_s": round(float(status.elapsed), 3), "distance_m": round(distance, 3),
           "candidates": int(status.candidates_generated),
           "map_area_m2": round(float(status.map_area), 3),
           "collisions": _contacts(topics, contacts, truth, peds, end, outcome,
                                   float(info.get("robot_radius", TURTLEBOT2.radius))),
           "min_clearance_m": float("nan"),
           "wall_s": float("nan"), "pose_error_m": float("nan"),  # (no map pose in bags)
           # (A bag recorded before the stall watch has neither.)
           "stalls": int(getattr(status, "stalls", -1)),
           "longest_no_progress_s": round(float(getattr(status, "longest_no_progress", "nan")), 1)}
    built = None
    if grid is not None and grid.info.width * grid.info.height == len(grid.data) > 0:
        built = (np.asarray(grid.data, np.int8).reshape(grid.info.height, grid.info.width),
                 float(grid.info.resolution),
                 (grid.info.origin.position.x, grid.info.origin.position.y))
    cand_xy, cand_state = np.zeros((0, 2)), np.zeros(0, np.int64)
    if candidates is not None and len(candidates.candidates):
        cand_xy = np.array([(c.position.x, c.position.y) for c in candidates.candidates])
        cand_state = np.array([c.state for c in candidates.candidates], np.int64)
    drawn = xy
    if path_msg is not None and len(path_msg.poses) >= 2:
        drawn = np.array([(q.pose.position.x, q.pose.position.y) for q in path_msg.poses])
    return BagRun(path=path, row=row, trajectory=drawn,
                  goal=np.array([status.goal.x, status.goal.y]), map=built,
                  candidates=cand_xy, candidate_states=cand_state)


def _seconds(stamp):
    return stamp.sec + 1e-9 * stamp.nanosec


def _contacts(topics, events, truth, peds, end, outcome, robot_radius):
    """Contacts up to the run's end (``end``: s, the first status with an outcome)."""
    if CONTACTS_TOPIC in topics:
        return sum(1 for t in events if end is None or t <= end + 1e-6)
    if not (truth and peds):
        return int(outcome == "collision")
    count, touching = 0, False
    for t in sorted(set(truth) & set(peds)):
        if end is not None and t > end + 1e-6:
            break
        x, y = truth[t]
        now = any(math.hypot(px - x, py - y) <= r + robot_radius for px, py, r in peds[t])
        count += now and not touching
        touching = now
    return count


def analyze_bags(paths):
    """Rows for every readable bag, and ``(path, message)`` for every bag that was not."""
    rows, errors = [], []
    for p in paths:
        try:
            rows.append(analyze_bag(p))
        except BagError as exc:
            errors.append((str(p), str(exc)))
    return rows, errors
