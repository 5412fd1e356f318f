"""TF into a tf2 buffer, for a node that handles jumps of ROS time itself.

tf2_ros.TransformListener also watches the clock: on a jump back it clears its buffer and
logs a warning of its own. The explorer node already reports a jump back once, with what
it does about it, and clears the buffer there; once it publishes TF itself (``map ->
odom``) the listener would receive it and add a second warning for the same fault. This
feeds ``/tf`` and ``/tf_static`` into the buffer and leaves the clock to the node.
"""
import rospy
from tf2_msgs.msg import TFMessage


class TfInput:
    """Subscribes ``/tf`` and ``/tf_static`` and stores every transform in ``buffer`` (a
    tf2_ros.Buffer); :meth:`clear` empties it (after a jump back of ROS time)."""

    def __init__(self, buffer):
        self.buffer = buffer
        rospy.Subscriber("/tf", TFMessage, self._on_tf, callback_args=False, queue_size=100)
        rospy.Subscriber("/tf_static", TFMessage, self._on_tf, callback_args=True,
                         queue_size=100)

    def _on_tf(self, msg, static):
        for transform in msg.transforms:
            if static:
                self.buffer.set_transform_static(transform, "default_authority")
            else:
                self.buffer.set_transform(transform, "default_authority")

    def clear(self):
        self.buffer.clear()
