"""A periodic callback on the wall clock, for what must run whatever ROS time does.

rospy.Timer runs on ROS time: under ``/use_sim_time`` it stops when ``/clock`` stops (a
killed simulator), and it dies with ROSTimeMovedBackwardsException when the clock moves
back (a simulator or bag restarting). The nodes' watchdogs and publishing timers must
outlive both, so they run here on ``time.monotonic``.
"""
import threading
import time

import rospy


class WallTimer:
    """Calls ``callback()`` every ``period`` s of wall time on a daemon thread, until ROS
    shuts down. An exception in the callback is logged (once per kind) and the timer goes on."""

    def __init__(self, period, callback, name):
        self.period, self.callback, self.name = float(period), callback, name
        self._logged = set()
        self.thread = threading.Thread(target=self._run, name=name, daemon=True)
        self.thread.start()

    def _run(self):
        due = time.monotonic()
        while not rospy.is_shutdown():
            due += self.period
            delay = due - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                due = time.monotonic()  # late (a busy machine): no burst to catch up
            if rospy.is_shutdown():
                return
            try:
                self.callback()
            except Exception as exc:  # the timer must keep running: log, go on
                kind = type(exc).__name__
                if kind not in self._logged:
                    self._logged.add(kind)
                    rospy.logerr("%s: %s: %s" % (self.name, kind, exc))
