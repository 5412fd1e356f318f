"""The simulator as a ROS node, mirroring stage_ros.

Publishes ``scan`` (LaserScan in ``base_laser_link``), ``odom`` (odom -> base_footprint),
``base_pose_ground_truth``, ``/clock``, TF odom -> base_footprint -> base_link ->
base_laser_link, ``pedestrians`` (cae_explore/PedestrianArray) and ``pedestrian_markers``
(MarkerArray). Subscribes ``cmd_vel``; a command older than ``~cmd_vel_timeout`` (sim time)
is replaced by zero. Services ``~reset`` and ``reset_positions`` (std_srvs/Empty) restart
the run. ``/use_sim_time`` must be true (sim.launch sets it).

Private parameters (defaults in params/sim.yaml):
    ~world (str, required): world YAML or map_server YAML.
    ~start ([x, y, yaw], m, m, rad), ~goal ([x, y], m): override the world's.
    ~laser (str or dict): laser profile name or overrides; default: the world's.
    ~seed (int, default 0): random seed of the run.
    ~pedestrians_react (bool, default: per pedestrian as the world says).
    ~update_rate (Hz, default 40, (0, 1000]): simulation steps per simulated second.
    ~odom_rate (Hz, default 20, (0, update_rate]): odometry and TF publishing rate.
    ~real_time_factor (default 1.0, [0, 1000]): simulated seconds per wall second;
        0 runs as fast as the machine allows.
    ~cmd_vel_timeout (s, default 0.2, (0, 10]): commands older than this are zeroed.
    ~odom_frame, ~base_frame, ~robot_frame, ~laser_frame, ~world_frame: frame ids
        (odom, base_footprint, base_link, base_laser_link, map).
"""
import math
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty, EmptyResponse
from visualization_msgs.msg import MarkerArray

from cae_explore.errors import CaeError
from cae_explore.msg import PedestrianArray
from cae_explore.params import check_int, check_number
from cae_explore.sim import Simulator, laser_from_spec, load_world
from cae_explore.ros import convert


class SimNode:
    """Holds the simulator, the latest command and the publishers."""

    def __init__(self):
        p = self.params = read_params()
        world = load_world(p["world"], start=p["start"], goal=p["goal"])
        laser = laser_from_spec(p["laser"]) if p["laser"] is not None else None
        self.sim = Simulator(world, laser=laser, pedestrians_react=p["pedestrians_react"])
        self.dt = 1.0 / p["update_rate"]
        self.scan_every = max(1, int(round(p["update_rate"] / self.sim.laser.rate_hz)))
        self.odom_every = max(1, int(round(p["update_rate"] / p["odom_rate"])))
        self.lock = threading.Lock()
        self.command = (0.0, 0.0, -math.inf)  # v, w, sim time received
        self.clock_offset = 0.0  # s: ROS time at the start of the current run
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=2)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=5)
        self.pub_truth = rospy.Publisher("base_pose_ground_truth", Odometry, queue_size=5)
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_peds = rospy.Publisher("pedestrians", PedestrianArray, queue_size=2)
        self.pub_markers = rospy.Publisher("pedestrian_markers", MarkerArray, queue_size=2)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd_vel, queue_size=1)
        rospy.Service("~reset", Empty, self.on_reset)
        rospy.Service("reset_positions", Empty, self.on_reset)
        self.reset()

    def reset(self):
        with self.lock:
            # ROS time never runs backwards: a reset restarts the run, not the clock.
            self.clock_offset += self.sim.time
            self.sim.reset(seed=self.params["seed"])
            self.command = (0.0, 0.0, -math.inf)
            self.steps = 0  # (the clock keeps running across resets)
        lp = self.sim.laser
        stamp = rospy.Time(0)
        p = self.params
        self.static_tf.sendTransform([
            convert.transform_msg(0, 0, 0, p["base_frame"], p["robot_frame"], stamp, z=0.01),
            convert.transform_msg(lp.mount_x, lp.mount_y, lp.mount_yaw, p["robot_frame"],
                                  p["laser_frame"], stamp, z=0.3)])

    def on_reset(self, _request):
        self.reset()
        rospy.loginfo("simulator reset (seed %d)", self.params["seed"])
        return EmptyResponse()

    def on_cmd_vel(self, msg):
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            rospy.logwarn_throttle(5.0, "cmd_vel ignored: non-finite values v=%s w=%s" % (v, w))
            return
        with self.lock:
            self.command = (v, w, self.sim.time)  # run time, not ROS time

    def step(self):
        with self.lock:
            v, w, received = self.command
            if self.sim.time - received > self.params["cmd_vel_timeout"]:
                v, w = 0.0, 0.0
            self.steps += 1
            with_scan = self.steps % self.scan_every == 0
            result = self.sim.step(v, w, self.dt, scan=with_scan)
        stamp = rospy.Time.from_sec(self.clock_offset + result.time)
        self.pub_clock.publish(Clock(clock=stamp))
        p = self.params
        if result.collision is not None:
            rospy.logwarn_throttle(2.0, "robot touches %s %d" % (result.collision.kind,
                                                                  result.collision.index))
        if with_scan:
            self.pub_scan.publish(convert.scan_to_msg(result.scan, p["laser_frame"], stamp))
        if self.steps % self.odom_every == 0:
            o = result.odom
            self.pub_odom.publish(convert.odometry_msg(o, p["odom_frame"], p["base_frame"], stamp))
            self.tf.sendTransform(convert.transform_msg(o.x, o.y, o.yaw, p["odom_frame"],
                                                        p["base_frame"], stamp))
            self.pub_truth.publish(convert.odometry_msg(result.ground_truth, p["world_frame"],
                                                        p["base_frame"], stamp))
            self.pub_peds.publish(convert.pedestrians_msg(result.pedestrians, p["world_frame"], stamp))
            if self.steps % (self.odom_every * 4) == 0:
                self.pub_markers.publish(convert.pedestrian_markers(result.pedestrians,
                                                                    p["world_frame"], stamp))

    def now(self):
        """ROS time, s: keeps running across resets."""
        return self.clock_offset + self.sim.time

    def spin(self):
        """Step in sim time, paced against the wall clock by the real-time factor."""
        rtf = self.params["real_time_factor"]
        wall0, sim0 = time.monotonic(), self.now()
        while not rospy.is_shutdown():
            self.step()
            if rtf > 0:
                ahead = (self.now() - sim0) / rtf - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
                elif ahead < -1.0:  # fell far behind (machine busy): do not try to catch up
                    wall0, sim0 = time.monotonic(), self.now()


def read_params():
    """The node's private parameters, checked; raises CaeError naming the bad one."""
    world = rospy.get_param("~world", None)
    if not world:
        raise CaeError("~world: required: the path of a world YAML or map_server YAML")
    update_rate = check_number("~update_rate", rospy.get_param("~update_rate", 40.0), 0, 1000,
                               "Hz", low_open=True)
    react = rospy.get_param("~pedestrians_react", None)
    if react is not None and not isinstance(react, bool):
        raise CaeError(f"~pedestrians_react: expected true or false, got {react!r}")
    return {
        "world": str(world),
        "start": rospy.get_param("~start", None),
        "goal": rospy.get_param("~goal", None),
        "laser": rospy.get_param("~laser", None) or None,
        "seed": check_int("~seed", rospy.get_param("~seed", 0), 0, 2 ** 32 - 1),
        "pedestrians_react": react,
        "update_rate": update_rate,
        "odom_rate": check_number("~odom_rate", rospy.get_param("~odom_rate", 20.0), 0,
                                  update_rate, "Hz", low_open=True),
        "real_time_factor": check_number("~real_time_factor",
                                         rospy.get_param("~real_time_factor", 1.0), 0, 1000),
        "cmd_vel_timeout": check_number("~cmd_vel_timeout",
                                        rospy.get_param("~cmd_vel_timeout", 0.2), 0, 10, "s",
                                        low_open=True),
        "odom_frame": rospy.get_param("~odom_frame", "odom"),
        "base_frame": rospy.get_param("~base_frame", "base_footprint"),
        "robot_frame": rospy.get_param("~robot_frame", "base_link"),
        "laser_frame": rospy.get_param("~laser_frame", "base_laser_link"),
        "world_frame": rospy.get_param("~world_frame", "map"),
    }


def main():
    rospy.init_node("cae_sim")
    try:
        node = SimNode()
    except CaeError as exc:
        rospy.logfatal("cae_sim cannot start: %s", exc)
        raise SystemExit(1)
    rospy.loginfo("cae_sim: world %s, laser %d beams at %g Hz, real-time factor %g",
                  node.sim.world.name, node.sim.laser.beams, node.sim.laser.rate_hz,
                  node.params["real_time_factor"])
    node.spin()
