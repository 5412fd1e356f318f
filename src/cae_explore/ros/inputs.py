"""The one input path of the explorer and the policy nodes: scans, odometry and the clock.

Each odometry message passes the :class:`~cae_explore.perception.odometry.OdometryGate`
(stamps in order, a real pose, no jump beyond ``~max_odom_jump`` until a new stream has
held for ``~odom_settle_time``); each scan passes the
:class:`~cae_explore.perception.stamps.StampOrder`, the laser mount
(:class:`~cae_explore.ros.laser_mount.LaserMount`, which also refuses a frame other than
the laser's), the scan checks (:func:`~cae_explore.perception.check_scan`) and the blind
laser check (:class:`~cae_explore.perception.scan_health.ScanHealth`). What is refused
never reaches the core, and each fault is logged once when it starts (naming the node and
the cause) and once when the input is good again (:class:`~cae_explore.faults.FaultLatch`).

Arrival times are on the wall clock (``time.monotonic``), so that input ages mean the
same at any real-time factor and a stopped ``/clock`` cannot make old inputs look fresh.
A jump back of ROS time (a simulator, Gazebo world or looping bag restarting) clears the
checks' histories, logged once, as amcl and move_base do.
"""
import time

import rospy

from cae_explore.faults import FaultLatch
from cae_explore.perception import ScanError
from cae_explore.perception.odometry import OdometryGate
from cae_explore.perception.scan_health import ScanHealth, ScanHealthParams
from cae_explore.perception.stamps import ClockWatch, StampOrder
from cae_explore.ros import convert
from cae_explore.ros.laser_mount import LaserMount, MountUnavailable

SAME_JUMP = 2.0  # s of wall time: a jump back seen again this soon (by the other clue) is one


class SensorInputs:
    """The last accepted odometry and the checks for the next scan.

    ``params``: the node's parameters (``max_odom_jump``, ``odom_settle_time``,
    ``max_no_return_time``, ``laser_mount``). Attributes (read under the node's lock):
    ``pose`` ``(x, y, yaw)`` (m, rad, odom frame) of the last accepted odometry,
    ``odom_stamp`` (s, its header stamp), ``base_frame`` (its child frame), and on the
    wall clock (s, ``time.monotonic``): ``odom_wall`` and ``scan_wall`` when the last
    accepted odometry and scan arrived, ``odom_arrived`` and ``scan_arrived`` when any
    did; all None before the first.
    """

    def __init__(self, node_name, params, robot, tf_buffer=None):
        self.node_name = node_name
        self.params = params
        self.mount = LaserMount(node_name, params.laser_mount, robot.mount, tf_buffer)
        self.clock = ClockWatch()  # ROS time
        self.stamp_clock = ClockWatch(tolerance=1.0)  # the messages' stamps
        self.cleared_at = -float("inf")  # wall time of the last clear
        self.faults = FaultLatch()
        self._clear()

    def _clear(self):
        p = self.params
        self.odom_gate = OdometryGate(p.max_odom_jump, p.odom_settle_time)
        self.scan_order = StampOrder()
        self.health = ScanHealth(ScanHealthParams(p.max_no_return_time))
        self.pose = self.odom_stamp = self.base_frame = None
        self.odom_wall = self.scan_wall = self.odom_arrived = self.scan_arrived = None

    def clock_moved_back(self, stamp, then=""):
        """True (once per jump, logged in one line ending with ``then``) when ROS time now,
        or the stamp of the message just received (s), lies before the last one seen (a
        stamp by more than 1 s: the message may come before ``/clock`` says so); every
        history is then cleared and the node must clear its own."""
        back = self.clock.moved_back(rospy.get_time())
        if stamp != 0.0:  # (0: unset by the driver)
            back |= self.stamp_clock.moved_back(stamp)
        wall = time.monotonic()
        if not back or wall - self.cleared_at < SAME_JUMP:
            return False
        self.cleared_at = wall
        jump = max(self.clock.jump, self.stamp_clock.jump)
        self._clear()
        rospy.logwarn("%s: ROS time moved back %.2f s (a simulator, world or bag restarted): "
                      "stopping, input histories cleared%s" % (self.node_name, jump, then))
        return True

    def odometry(self, msg):
        """Accept an Odometry message: its pose, or None (a fault) when refused."""
        wall = self.odom_arrived = time.monotonic()
        gate = self.odom_gate
        pose = gate.accept(msg.header.stamp.to_sec(), *convert.odometry_fields(msg), now=wall)
        if pose is None:
            kind = "jump" if gate.jumped else ("stamp" if gate.stamps.reason else "pose")
            self.fault("odom", kind, "odometry ignored: %s" % gate.reason)
            return None
        if gate.resettled is not None:
            rospy.loginfo("%s: odometry accepted again after a jump of %.2f m: the new stream "
                          "held for %g s" % (self.node_name, gate.resettled, gate.settle_time))
        self.good("odom", "odometry")
        self.pose, self.odom_wall, self.odom_stamp = pose, wall, msg.header.stamp.to_sec()
        self.base_frame = msg.child_frame_id
        return pose

    def scan(self, msg):
        """A LaserScan's checked :class:`~cae_explore.perception.Beams`, or None (a fault)."""
        wall = self.scan_arrived = time.monotonic()
        if not self.scan_order.accept(msg.header.stamp.to_sec()):
            self.fault("scan", "stamp", "scan ignored: %s" % self.scan_order.reason)
            return None
        try:
            mount = self.mount.for_scan(msg.header.frame_id, self.base_frame)
            beams = convert.beams_from_msg(msg, mount)
        except MountUnavailable as exc:
            self.fault("scan", "mount", "scan ignored: %s" % exc)
            return None
        except ScanError as exc:  # (its text is the kind: each broken field is named once)
            self.fault("scan", str(exc), "scan ignored: %s" % exc)
            return None
        blind = self.health.check(beams, wall)
        if blind is not None:
            self.fault("scan", "blind", blind)
            return None
        self.good("scan", "laser")
        self.scan_wall = wall
        return beams

    def fault(self, source, kind, text):
        """Log ``text`` once when ``source``'s fault of this ``kind`` starts."""
        if self.faults.report(source, kind):
            rospy.logwarn("%s: %s: stopping" % (self.node_name, text))

    def good(self, source, what):
        """``source`` works again: log it once if it had a fault."""
        if self.faults.clear(source) is not None:
            rospy.loginfo("%s: %s good again" % (self.node_name, what))

    def stale(self, limit):
        """Whether the accepted scan or odometry is older than ``limit`` s of wall time
        (or missing): the robot must stop. Streams that stopped arriving, once both had
        started, are reported in one line (a refused stream is reported where it is
        refused, a node still waiting for its first messages is not)."""
        wall = time.monotonic()
        if self.scan_arrived is not None and self.odom_arrived is not None:
            stopped = [what for what, arrived in (("scan", self.scan_arrived),
                                                  ("odometry", self.odom_arrived))
                       if wall - arrived > limit]
            if stopped:
                self.fault("streams", "stopped", "no %s for more than %g s (wall clock)"
                           % (" and no ".join(stopped), limit))
            else:
                self.good("streams", "scan and odometry streams")
        return (self.scan_wall is None or wall - self.scan_wall > limit
                or self.odom_wall is None or wall - self.odom_wall > limit)

    def odom_time(self, now):
        """When the last accepted odometry arrived, on the clock of ``now`` (s, ROS time):
        ``now`` less its age on the wall clock, so that the core's stale checks hold at
        any real-time factor and a stopped ``/clock`` cannot make it look fresh (None:
        none yet)."""
        return None if self.odom_wall is None else now - (time.monotonic() - self.odom_wall)
