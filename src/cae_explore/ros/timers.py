"""Periodic callbacks that outlive what ROS time does.

rospy.Timer runs on ROS time: under ``/use_sim_time`` it stops when ``/clock`` stops (a
killed simulator), and it dies with ROSTimeMovedBackwardsException when the clock moves
back (a simulator or bag restarting), and with it whatever it published. Here, on a
daemon thread each:

* :class:`WallTimer` runs on the wall clock (``time.monotonic``): for watchdogs, which
  must fire when ROS time stands still.
* :class:`RosTimer` runs on ROS time (its rate is in simulated Hz, as rospy.Timer's) and
  starts again from the new time when the clock moves back: for publishing.

An exception in a callback is logged (once per kind) and the timer goes on.
"""
import threading
import time

import rospy

POLL = 0.005  # s of wall time between looks at ROS time (RosTimer)


class _Timer:
    def __init__(self, period, callback, name):
        self.period, self.callback, self.name = float(period), callback, name
        self._logged = set()
        self.thread = threading.Thread(target=self._run, name=name, daemon=True)
        self.thread.start()

    def _fire(self):
        try:
            self.callback()
        except Exception as exc:  # the timer must keep running: log, go on
            kind = type(exc).__name__
            if kind not in self._logged:
                self._logged.add(kind)
                rospy.logerr("%s: %s: %s" % (self.name, kind, exc))


class WallTimer(_Timer):
    """Calls ``callback()`` every ``period`` s of wall time until ROS shuts down."""

    def _run(self):
        due = time.monotonic()
        while not rospy.is_shutdown():
            due += self.period
            delay = due - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                due = time.monotonic()  # late (a busy machine): no burst to catch up
            if not rospy.is_shutdown():
                self._fire()


class RosTimer(_Timer):
    """Calls ``callback()`` every ``period`` s of ROS time until ROS shuts down; a jump
    back of ROS time starts the schedule again from the new time."""

    def _run(self):
        due = None
        while not rospy.is_shutdown():
            time.sleep(POLL)
            now = rospy.get_time()
            if due is None or now < due - self.period:  # the first look, or a jump back
                due = now + self.period
                continue
            if now >= due:
                due = max(due + self.period, now)  # late: no burst to catch up
                self._fire()
