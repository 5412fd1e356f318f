"""A bag recorder node for the run's topics (``explore.launch record:=true``).

Why not ``rosbag record``: it is a C++ node, and roscpp's XML-RPC server listens on every
interface whatever ``ROS_IP`` says, so a recorded simulation would be reachable from the
network. rospy honours ``ROS_IP=127.0.0.1`` (tools/env.sh). The bag is what rosbag
writes (rosbag's Python writer): messages are stored as they arrived, serialized, at
their ROS receive time.

Private parameters: ``~bag`` (path, required), ``~topics`` (list of topic names). The bag is
written to ``BAG.active`` and renamed to ``BAG`` when the node shuts down (as rosbag does),
so a reader never sees a half-written file under the final name.
"""
import os
import threading

import roslib.message
import rosbag
import rospy

from cae_explore.errors import CaeError


class Recorder:
    def __init__(self, path, topics):
        if not path:
            raise CaeError("~bag: required: the path of the bag to write")
        if not topics or not all(isinstance(t, str) and t for t in topics):
            raise CaeError("~topics: expected a list of topic names, got %r" % (topics,))
        folder = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(folder):
            raise CaeError("~bag: %s: no such folder" % folder)
        self.path, self.active = path, path + ".active"
        self.lock = threading.Lock()
        self.bag = rosbag.Bag(self.active, "w")
        self.types = {}  # topic -> (type, md5sum, class)
        for topic in topics:
            rospy.Subscriber(topic, rospy.AnyMsg, self.on_message, callback_args=topic,
                             queue_size=100, buff_size=2 ** 22)
        rospy.on_shutdown(self.close)
        rospy.loginfo("cae_record: recording %d topics to %s", len(topics), path)

    def on_message(self, msg, topic):
        header = msg._connection_header
        kind = self.types.get(topic)
        if kind is None:
            cls = roslib.message.get_message_class(header["type"])
            kind = self.types[topic] = (header["type"], header["md5sum"], cls)
        raw = (kind[0], msg._buff, kind[1], kind[2])
        with self.lock:
            if self.bag is not None:
                self.bag.write(topic, raw, rospy.Time.now(), raw=True)

    def close(self):
        with self.lock:
            if self.bag is None:
                return
            self.bag.close()
            self.bag = None
        os.replace(self.active, self.path)


def main():
    rospy.init_node("record")
    try:
        Recorder(rospy.get_param("~bag", ""), rospy.get_param("~topics", []))
    except CaeError as exc:
        rospy.logfatal("cae_record cannot start: %s", exc)
        raise SystemExit(1)
    rospy.spin()
