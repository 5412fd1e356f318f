"""The simulator as a ROS node, mirroring stage_ros.

Publishes ``scan`` (LaserScan in ``base_laser_link``), ``odom`` (odom -> base_footprint),
``base_pose_ground_truth``, ``/clock``, TF odom -> base_footprint -> base_link ->
base_laser_link, ``pedestrians`` (cae_explore/PedestrianArray), ``pedestrian_markers``
(MarkerArray) and ``contacts`` (cae_explore/Contact, once when each contact starts: the
explorer ends the run on it, ``cae-explore analyze`` counts them). Subscribes
``cmd_vel``; a command older than ``~cmd_vel_timeout`` (sim time) is replaced by zero.
With ``~lockstep`` it waits after each scan for the next ``cmd_vel`` and for the
explorer's ``decided`` (std_msgs/Header) of that scan, once either has come.
Services ``~reset`` and ``reset_positions`` (std_srvs/Empty) restart the run.
``/use_sim_time`` must be true (sim.launch sets it).

Private parameters: :class:`~cae_explore.node_params.SimNodeParams` (defaults in
params/sim.yaml); ``~world`` is required.
"""
import dataclasses
import math
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Header
from std_srvs.srv import Empty, EmptyResponse
from visualization_msgs.msg import MarkerArray

from cae_explore.errors import CaeError
from cae_explore.msg import Contact, PedestrianArray
from cae_explore.node_params import SimNodeParams, from_mapping
from cae_explore.sim import Simulator, laser_from_spec, load_world
from cae_explore.ros import convert


class SimNode:
    """Holds the simulator, the latest command and the publishers."""

    def __init__(self):
        p = self.params = read_params()
        world = load_world(p.world, start=p.start, goal=p.goal)
        if not p.pedestrians:
            world = dataclasses.replace(world, pedestrians=[])
        laser = laser_from_spec(p.laser) if p.laser else None  # "": the world's
        self.sim = Simulator(world, laser=laser, pedestrians_react=p.pedestrians_react)
        self.dt = 1.0 / p.update_rate
        self.scan_every = max(1, int(round(p.update_rate / self.sim.laser.rate_hz)))
        self.odom_every = max(1, int(round(p.update_rate / p.odom_rate)))
        self.lock = threading.Lock()
        self.command = (0.0, 0.0, -math.inf)  # v, w, sim time received
        self.clock_offset = 0.0  # s: ROS time at the start of the current run
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=2)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=5)
        self.pub_truth = rospy.Publisher("base_pose_ground_truth", Odometry, queue_size=5)
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_peds = rospy.Publisher("pedestrians", PedestrianArray, queue_size=2)
        self.pub_markers = rospy.Publisher("pedestrian_markers", MarkerArray, queue_size=2)
        self.pub_contacts = rospy.Publisher("contacts", Contact, queue_size=10)
        self.touching = None  # (kind, index) of the current contact
        self.bad_command = False
        self.scans_sent = 0      # (lockstep) scans published
        self.commands_seen = 0   # (lockstep) scans answered by a later cmd_vel
        self.answered = threading.Event()
        self.scan_stamp = 0.0      # (lockstep) s: the last scan's stamp
        self.decided_stamp = None  # (lockstep) s: the explorer's last decided scan, if any
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd_vel, queue_size=1)
        rospy.Subscriber("decided", Header, self.on_decided, queue_size=5)
        rospy.Service("~reset", Empty, self.on_reset)
        rospy.Service("reset_positions", Empty, self.on_reset)
        self.reset()

    def reset(self):
        with self.lock:
            # ROS time never runs backwards: a reset restarts the run, not the clock.
            self.clock_offset += self.sim.time
            self.result = self.sim.reset(seed=self.params.seed)
            self.command = (0.0, 0.0, -math.inf)
            self.steps = 0  # (the clock keeps running across resets)
            self.touching = None
        lp = self.sim.laser
        stamp = rospy.Time(0)
        p = self.params
        self.static_tf.sendTransform([
            convert.transform_msg(0, 0, 0, p.base_frame, p.robot_frame, stamp, z=0.01),
            convert.transform_msg(lp.mount_x, lp.mount_y, lp.mount_yaw, p.robot_frame,
                                  p.laser_frame, stamp, z=0.3)])

    def on_reset(self, _request):
        self.reset()
        rospy.loginfo("simulator reset (seed %d)", self.params.seed)
        return EmptyResponse()

    def on_cmd_vel(self, msg):
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            if not self.bad_command:  # once per run of bad commands
                rospy.logwarn("cae_sim: cmd_vel ignored: non-finite values v=%s w=%s" % (v, w))
            self.bad_command = True
            return
        self.bad_command = False
        with self.lock:
            self.command = (v, w, self.sim.time)  # run time, not ROS time
            self.commands_seen = self.scans_sent
        self.answered.set()

    def on_decided(self, msg):
        with self.lock:
            self.decided_stamp = msg.stamp.to_sec()
        self.answered.set()

    def waiting(self):
        """(lockstep) Whether the last scan still waits for its command or, once the
        explorer has said it decides on scans, for its decision."""
        with self.lock:
            no_command = self.commands_seen < self.scans_sent
            no_decision = (self.decided_stamp is not None
                           and self.decided_stamp < self.scan_stamp - 1e-6)
            if no_command or no_decision:
                self.answered.clear()
            return no_command or no_decision

    def step(self):
        with self.lock:
            v, w, received = self.command
            if self.sim.time - received > self.params.cmd_vel_timeout:
                v, w = 0.0, 0.0
            self.steps += 1
            with_scan = self.steps % self.scan_every == 0
            result = self.result = self.sim.step(v, w, self.dt, scan=with_scan)
        self.publish(result, with_scan, self.steps % self.odom_every == 0,
                     self.steps % (self.odom_every * 4) == 0)

    def publish(self, result, with_scan, with_odom, with_markers):
        """The clock and, as due, the scan, odometry, TF, ground truth and pedestrians."""
        stamp = rospy.Time.from_sec(self.clock_offset + result.time)
        self.pub_clock.publish(Clock(clock=stamp))
        p = self.params
        self.report_contact(result, stamp)
        if with_scan:
            with self.lock:
                self.scans_sent += 1
                self.scan_stamp = stamp.to_sec()
                self.answered.clear()
            self.pub_scan.publish(convert.scan_to_msg(result.scan, p.laser_frame, stamp))
        if with_odom:
            o = result.odom
            self.pub_odom.publish(convert.odometry_msg(o, p.odom_frame, p.base_frame, stamp))
            self.tf.sendTransform(convert.transform_msg(o.x, o.y, o.yaw, p.odom_frame,
                                                        p.base_frame, stamp))
            self.pub_truth.publish(convert.odometry_msg(result.ground_truth, p.world_frame,
                                                        p.base_frame, stamp))
            self.pub_peds.publish(convert.pedestrians_msg(result.pedestrians, p.world_frame, stamp))
        if with_markers:
            self.pub_markers.publish(convert.pedestrian_markers(result.pedestrians,
                                                                p.world_frame, stamp))

    def report_contact(self, result, stamp):
        """Publish (and log) a contact when it starts; a contact held over steps is one."""
        c = result.collision
        touching = None if c is None else (c.kind, c.index)
        if touching is not None and touching != self.touching:
            gt = result.ground_truth
            msg = Contact(kind=c.kind, index=c.index)
            msg.header.stamp, msg.header.frame_id = stamp, self.params.world_frame
            msg.position.x, msg.position.y = gt.x, gt.y
            self.pub_contacts.publish(msg)
            rospy.logwarn("cae_sim: robot touches %s %d at (%.2f, %.2f)"
                          % (c.kind, c.index, gt.x, gt.y))
        self.touching = touching

    def now(self):
        """ROS time, s: keeps running across resets."""
        return self.clock_offset + self.sim.time

    def wait_for_answers(self):
        """(lockstep) Wait for the last scan's command and decision, at most
        ``lockstep_timeout`` s; returns the wall time waited, s."""
        start = time.monotonic()
        deadline = start + self.params.lockstep_timeout
        while self.waiting() and not rospy.is_shutdown():
            left = deadline - time.monotonic()
            if left <= 0 or not self.answered.wait(left):
                break  # no answer: go on at the normal pace
        return time.monotonic() - start

    def spin(self):
        """Step in sim time, paced against the wall clock by the real-time factor."""
        rtf = self.params.real_time_factor
        wall0, sim0 = time.monotonic(), self.now()
        while not rospy.is_shutdown():
            if self.params.lockstep and (self.commands_seen == 0 or self.decided_stamp is None):
                # No controller and explorer yet: the world waits at its start (time
                # stands still, the start is published once a scan period), so a slow
                # start changes nothing.
                self.publish(self.result, True, True, True)
                time.sleep(1.0 / self.sim.laser.rate_hz)
                wall0, sim0 = time.monotonic(), self.now()
                continue
            self.step()
            if self.params.lockstep:
                wall0 += self.wait_for_answers()  # the time waited does not count
            if rtf > 0:
                ahead = (self.now() - sim0) / rtf - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
                elif ahead < -1.0:  # fell far behind (machine busy): do not try to catch up
                    wall0, sim0 = time.monotonic(), self.now()


def read_params():
    """The node's private parameters (:class:`~cae_explore.node_params.SimNodeParams`),
    checked; raises CaeError naming the bad or unknown one."""
    p = from_mapping(SimNodeParams, rospy.get_param("~", {}))
    if not p.world:
        raise CaeError("~world: required: the path of a world YAML or map_server YAML")
    return p


def main():
    rospy.init_node("cae_sim")
    try:
        node = SimNode()
    except CaeError as exc:
        rospy.logfatal("cae_sim cannot start: %s", exc)
        raise SystemExit(1)
    rospy.loginfo("cae_sim: world %s, laser %d beams at %g Hz, real-time factor %g",
                  node.sim.world.name, node.sim.laser.beams, node.sim.laser.rate_hz,
                  node.params.real_time_factor)
    node.spin()
