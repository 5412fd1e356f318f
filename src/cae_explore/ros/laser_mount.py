"""Where the laser sits on the robot: from parameters, or from tf (``~laser_mount``).

``parameters`` (default): the robot description's ``~robot/laser_x``, ``laser_y``,
``laser_yaw`` (m, rad, base frame) and ``laser_upside_down``. ``tf``: the transform from
the odometry's child frame (the robot's base) to each scan's ``header.frame_id``, looked
up once per laser frame and kept (a mount does not move); until tf has it, scans are
skipped. In both modes the laser's frame is the first scan's ``header.frame_id``: a scan
from another frame (a second laser, a misconfigured driver) is refused, since its
readings would be placed with the wrong mount.
"""
import rospy
import tf2_ros

from cae_explore.perception.mount import MountError, mount_from_transform


class MountUnavailable(Exception):
    """No mount for this scan (yet); the message says why (for the node's warning)."""


class LaserMount:
    def __init__(self, node_name, mode, fixed, tf_buffer=None):
        """``mode``: ``parameters`` or ``tf``; ``fixed``: the robot description's mount
        ``(x, y, yaw, upside_down)``, used in mode ``parameters``."""
        self.node_name = node_name
        self.mode = mode
        self.fixed = tuple(fixed)
        self.buffer = tf_buffer
        if self.mode == "tf" and self.buffer is None:
            self.buffer = tf2_ros.Buffer()
            self._listener = tf2_ros.TransformListener(self.buffer)
        self._from_tf = {}  # (base frame, laser frame) -> mount
        self.laser_frame = None  # the first scan's frame: the laser's

    def for_scan(self, laser_frame, base_frame):
        """The mount ``(x, y, yaw, upside_down)`` for a scan in ``laser_frame``; raises
        :class:`MountUnavailable` saying why there is none (a frame other than the
        laser's; in mode ``tf``: ``base_frame`` None, no odometry yet, or no transform)."""
        if self.laser_frame is None:
            self.laser_frame = laser_frame
        elif laser_frame != self.laser_frame:
            raise MountUnavailable("scan from frame %r, but the laser's is %r (its first scan's)"
                                   % (laser_frame, self.laser_frame))
        if self.mode == "parameters":
            return self.fixed
        if base_frame is None:
            raise MountUnavailable("no odometry yet to look the laser up from (~laser_mount tf)")
        key = (base_frame, laser_frame)
        if key not in self._from_tf:
            if not base_frame or not laser_frame:
                raise MountUnavailable("~laser_mount tf needs the odometry's child_frame_id and "
                                       "the scan's frame_id (got %r, %r)" % (base_frame,
                                                                             laser_frame))
            try:
                t = self.buffer.lookup_transform(base_frame, laser_frame, rospy.Time(0))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                    tf2_ros.ExtrapolationException) as exc:
                raise MountUnavailable("no transform %s -> %s yet (%s)"
                                       % (base_frame, laser_frame, exc)) from None
            tr, q = t.transform.translation, t.transform.rotation
            try:
                mount = mount_from_transform(tr.x, tr.y, tr.z, q.x, q.y, q.z, q.w)
            except MountError as exc:  # a set-up error: stop, as for a bad parameter
                rospy.logfatal("%s: ~laser_mount tf: %s -> %s: %s" % (
                    self.node_name, base_frame, laser_frame, exc))
                rospy.signal_shutdown("laser mount unusable")
                raise MountUnavailable("laser mount unusable: %s" % exc) from None
            rospy.loginfo("%s: laser %s on %s at x %.3f m, y %.3f m, yaw %.3f rad%s (from tf)"
                          % (self.node_name, laser_frame, base_frame, mount[0], mount[1],
                             mount[2], ", upside down" if mount[3] else ""))
            self._from_tf[key] = mount
        return self._from_tf[key]
