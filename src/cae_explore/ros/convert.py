"""Conversions between the core's plain data and ROS messages."""
import math
from dataclasses import replace

import numpy as np
import rospy
from geometry_msgs.msg import Point, PoseStamped, Quaternion, TransformStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from sensor_msgs.msg import LaserScan
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from cae_explore.msg import (Candidate, CandidateArray, Pedestrian, PedestrianArray, People,
                             TrackedPerson)
from cae_explore.errors import CaeError
from cae_explore.frames import to_local, yaw_of_quaternion
from cae_explore.mapping import OccupancyGrid as MappingGrid
from cae_explore.perception import check_scan

# RViz colours of candidate states: open green, visited blue, failed red, deleted grey.
STATE_COLOURS = {0: (0.1, 0.8, 0.2), 1: (0.2, 0.4, 1.0), 2: (1.0, 0.1, 0.1), 3: (0.6, 0.6, 0.6)}
STATE_NAMESPACES = {0: "open", 1: "visited", 2: "failed", 3: "deleted"}


def beams_from_msg(msg, mount):
    """sensor_msgs/LaserScan -> checked Beams; raises ScanError naming what is wrong."""
    return check_scan(msg.angle_min, msg.angle_increment, msg.range_min, msg.range_max,
                      msg.ranges, msg.angle_max, mount)


def odometry_fields(msg):
    """nav_msgs/Odometry -> ``(x, y, qx, qy, qz, qw)`` for an OdometryGate."""
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    return p.x, p.y, q.x, q.y, q.z, q.w


def yaw_to_quaternion(yaw):
    """A z-axis rotation as a geometry_msgs/Quaternion."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def scan_to_msg(scan, frame_id, stamp):
    """:class:`cae_explore.sim.Scan` -> sensor_msgs/LaserScan."""
    msg = LaserScan()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.angle_min, msg.angle_max = scan.angle_min, scan.angle_max
    msg.angle_increment = scan.angle_increment
    msg.time_increment, msg.scan_time = scan.time_increment, scan.scan_time
    msg.range_min, msg.range_max = scan.range_min, scan.range_max
    msg.ranges = scan.ranges.tolist()
    return msg


def odometry_msg(pose, frame_id, child_frame_id, stamp):
    """:class:`cae_explore.sim.Pose2D` -> nav_msgs/Odometry (twist in the child frame)."""
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.child_frame_id = child_frame_id
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose.x, pose.y
    msg.pose.pose.orientation = yaw_to_quaternion(pose.yaw)
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = pose.v, pose.w
    return msg


def transform_msg(x, y, yaw, frame_id, child_frame_id, stamp, z=0.0):
    """A planar pose as a geometry_msgs/TransformStamped."""
    msg = TransformStamped()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.child_frame_id = child_frame_id
    msg.transform.translation.x, msg.transform.translation.y = x, y
    msg.transform.translation.z = z
    msg.transform.rotation = yaw_to_quaternion(yaw)
    return msg


def pedestrians_msg(states, frame_id, stamp):
    """``(N, 5)`` pedestrian states -> cae_explore/PedestrianArray."""
    msg = PedestrianArray()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    for i, (x, y, vx, vy, r) in enumerate(states):
        p = Pedestrian(id=i, radius=float(r))
        p.position.x, p.position.y = float(x), float(y)
        p.velocity.x, p.velocity.y = float(vx), float(vy)
        msg.pedestrians.append(p)
    return msg


def pedestrian_markers(states, frame_id, stamp):
    """``(N, 5)`` pedestrian states -> a MarkerArray of green cylinders for RViz."""
    markers = MarkerArray()
    for i, (x, y, _, _, r) in enumerate(states):
        m = Marker()
        m.header.stamp, m.header.frame_id = stamp, frame_id
        m.ns, m.id, m.type, m.action = "pedestrians", i, Marker.CYLINDER, Marker.ADD
        m.pose.position.x, m.pose.position.y, m.pose.position.z = float(x), float(y), 0.85
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = 2 * float(r)
        m.scale.z = 1.7
        m.color.r, m.color.g, m.color.b, m.color.a = 0.1, 0.7, 0.3, 0.8
        m.lifetime = rospy.Duration(1.0)
        markers.markers.append(m)
    return markers


def people_msg(tracks, frame_id, stamp):
    """Tracker tracks (:class:`~cae_explore.perception.people.Track`) -> cae_explore/People;
    each person's age is counted to ``stamp``."""
    msg = People()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    now = stamp.to_sec()
    for t in tracks:
        person = TrackedPerson(id=int(t.id), radius=float(t.radius),
                               covariance=[float(c) for c in t.covariance.reshape(-1)],
                               age=max(now - t.born, 0.0))
        person.position.x, person.position.y = float(t.position[0]), float(t.position[1])
        person.velocity.x, person.velocity.y = float(t.velocity[0]), float(t.velocity[1])
        msg.people.append(person)
    return msg


class TrackedFromMsg:
    """One cae_explore/TrackedPerson as the shield reads tracks: ``position``,
    ``velocity`` ``(2,)``, ``radius`` m, ``time`` s (the message's stamp)."""

    def __init__(self, person, time):
        self.position = np.array([person.position.x, person.position.y])
        self.velocity = np.array([person.velocity.x, person.velocity.y])
        self.radius, self.time = person.radius, time


def people_markers(tracks, frame_id, stamp):
    """Tracker tracks -> RViz markers: an orange cylinder per person, an arrow of its
    velocity (the arrow's end: where it will be in 1 s) and its id."""
    markers = MarkerArray()
    for t in tracks:
        x, y = float(t.position[0]), float(t.position[1])
        body = _body(frame_id, stamp, "people", 3 * t.id, t, (1.0, 0.5, 0.0), 0.7)
        arrow = _marker(frame_id, stamp, "people_velocity", 3 * t.id + 1, Marker.ARROW, 0.08,
                        (1.0, 0.2, 0.0))
        arrow.points = [Point(x=x, y=y, z=0.1),
                        Point(x=x + float(t.velocity[0]), y=y + float(t.velocity[1]), z=0.1)]
        arrow.scale.y, arrow.scale.z = 0.16, 0.16  # shaft diameter, head width and length
        label = _marker(frame_id, stamp, "people_id", 3 * t.id + 2, Marker.TEXT_VIEW_FACING,
                        0.3, (1.0, 1.0, 1.0))
        label.pose.position.x, label.pose.position.y, label.pose.position.z = x, y, 1.9
        label.text = str(t.id)
        for m in (body, arrow, label):
            m.lifetime = rospy.Duration(0.5)  # a lost track's markers go with it
            markers.markers.append(m)
    return markers


def unseen_markers(hypotheses, frame_id, stamp):
    """The tracker's hypotheses of people out of view -> RViz markers: a faint grey
    cylinder each, as wide as the hypothesis (it widens with the time since the person was
    seen), in namespace ``people_unseen``."""
    markers = MarkerArray()
    for k, h in enumerate(hypotheses):
        body = _body(frame_id, stamp, "people_unseen", k, h, (0.6, 0.6, 0.6), 0.25)
        body.lifetime = rospy.Duration(0.5)  # a dropped hypothesis's marker goes with it
        markers.markers.append(body)
    return markers


def _body(frame_id, stamp, ns, marker_id, person, rgb, alpha):
    """A person's body as an RViz cylinder 1.7 m tall, as wide as ``person.radius``."""
    body = _marker(frame_id, stamp, ns, marker_id, Marker.CYLINDER, 1.0, rgb)
    body.pose.position.x, body.pose.position.y = (float(person.position[0]),
                                                  float(person.position[1]))
    body.pose.position.z = 0.85
    body.scale.x = body.scale.y = 2 * float(person.radius)
    body.scale.z = 1.7
    body.color.a = alpha
    return body


def pose_stamped(xy, frame_id, stamp):
    """An ``(x, y)`` point as a geometry_msgs/PoseStamped (identity orientation)."""
    msg = PoseStamped()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.pose.position.x, msg.pose.position.y = float(xy[0]), float(xy[1])
    msg.pose.orientation.w = 1.0
    return msg


def candidates_msg(store, costs, frame_id, stamp):
    """A :class:`CandidateStore` -> cae_explore/CandidateArray."""
    msg = CandidateArray(generated=store.generated)
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    for cid, (x, y), state, kind, cost in zip(store.ids, store.xy, store.state, store.kind, costs):
        c = Candidate(id=int(cid), state=int(state), kind=int(kind), cost=float(cost))
        c.position.x, c.position.y = float(x), float(y)
        msg.candidates.append(c)
    return msg


def candidate_markers(store, waypoint, frame_id, stamp):
    """Candidates as RViz sphere lists, one per state, and the chosen waypoint as a sphere."""
    markers = MarkerArray()
    for marker_id, state in enumerate(sorted(STATE_COLOURS)):
        m = _marker(frame_id, stamp, STATE_NAMESPACES[state], marker_id, Marker.SPHERE_LIST,
                    0.2, STATE_COLOURS[state])
        m.points = [Point(x=float(x), y=float(y), z=0.1) for x, y in store.xy[store.state == state]]
        if not m.points:
            m.action = Marker.DELETE
        markers.markers.append(m)
    m = _marker(frame_id, stamp, "chosen", 10, Marker.SPHERE, 0.4, (1.0, 0.9, 0.0))
    if waypoint is None:
        m.action = Marker.DELETE
    else:
        m.pose.position.x, m.pose.position.y, m.pose.position.z = float(waypoint[0]), float(
            waypoint[1]), 0.2
    markers.markers.append(m)
    return markers


def _marker(frame_id, stamp, ns, marker_id, kind, size, rgb):
    m = Marker()
    m.header.stamp, m.header.frame_id = stamp, frame_id
    m.ns, m.id, m.type, m.action = ns, marker_id, kind, Marker.ADD
    m.pose.orientation.w = 1.0
    m.scale.x = m.scale.y = m.scale.z = size
    m.color = ColorRGBA(r=rgb[0], g=rgb[1], b=rgb[2], a=1.0)
    return m


def path_msg(trajectory, frame_id, stamp):
    """``[(t, x, y), ...]`` -> nav_msgs/Path (every 5th point, to keep messages small)."""
    msg = Path()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    for t, x, y in trajectory[::5]:
        pose = pose_stamped((x, y), frame_id, rospy.Time.from_sec(t))
        msg.poses.append(pose)
    return msg


def grid_msg(grid, frame_id, stamp):
    """:class:`cae_explore.mapping.OccupancyGrid` -> nav_msgs/OccupancyGrid."""
    data = grid.to_msg_data()
    msg = OccupancyGrid()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.info.map_load_time = stamp
    msg.info.resolution = grid.resolution
    msg.info.height, msg.info.width = data.shape
    msg.info.origin.position.x, msg.info.origin.position.y = float(grid.origin[0]), float(
        grid.origin[1])
    msg.info.origin.orientation.w = 1.0
    msg.data = np.ascontiguousarray(data).ravel().tolist()
    return msg


class MapMessageError(CaeError, ValueError):
    """A nav_msgs/OccupancyGrid that cannot be used as the explorer's map."""


def grid_from_msg(msg, params):
    """nav_msgs/OccupancyGrid (a SLAM node's ``/map``) -> :class:`cae_explore.mapping.
    OccupancyGrid` with ``params`` (a GridParams; its resolution becomes the message's).
    Raises :class:`MapMessageError` for a rotated origin, a bad resolution or size."""
    info = msg.info
    q = info.origin.orientation
    yaw = yaw_of_quaternion(q.z, q.w) if (q.z or q.w) else 0.0
    if abs(yaw) > 1e-6 or abs(q.x) > 1e-6 or abs(q.y) > 1e-6:
        raise MapMessageError("the map's origin is rotated (yaw %.4g rad): not supported"
                              % yaw)
    if not (np.isfinite(info.resolution) and info.resolution > 0):
        raise MapMessageError("the map's resolution is %r" % info.resolution)
    if info.width * info.height != len(msg.data) or len(msg.data) == 0:
        raise MapMessageError("the map has %d cells, not %d x %d" % (
            len(msg.data), info.width, info.height))
    values = np.asarray(msg.data, np.int8).reshape(info.height, info.width)
    return MappingGrid.from_values(values, (info.origin.position.x, info.origin.position.y),
                                   replace(params, resolution=float(info.resolution)))


def transform_people(tracks, correction):
    """Tracks in the map frame as seen in the odom frame (``correction``: ``map -> odom``
    ``(x, y, yaw)``): light copies with ``position``, ``velocity``, ``covariance`` turned
    and moved, the other attributes as they are."""
    c, s = math.cos(correction[2]), math.sin(correction[2])
    rot = np.array([[c, s], [-s, c]])  # map -> odom for vectors
    block = np.zeros((4, 4))
    block[:2, :2] = block[2:, 2:] = rot
    out = []
    for t in tracks:
        copy = _MovedTrack(t)
        copy.position = to_local(correction, t.position)
        copy.velocity = rot @ t.velocity
        copy.covariance = block @ t.covariance @ block.T
        out.append(copy)
    return out


class _MovedTrack:
    """A track's fields, to be given in another frame (see :func:`transform_people`)."""

    def __init__(self, track):
        self.id, self.radius, self.born = track.id, track.radius, track.born
