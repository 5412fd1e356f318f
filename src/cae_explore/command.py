"""From an explorer decision to a velocity command: the one rule every front end follows.

The headless runner, the explorer node (``~controller: simple``) and the policy node
(``~controller: external``, told the decision by the explorer's waypoint and status) all
call :func:`decision_command`, so that "drive to the waypoint" and "look around" mean the
same thing on every path. The result still passes the safety layer before it is sent.
"""


def decision_command(waypoint, turn, drive_to):
    """``(v, w)`` for one decision, m/s and rad/s.

    Args:
        waypoint: the local goal, ``(2,)`` in the odom frame, m; None when there is none.
        turn: rad/s to turn on the spot when there is no waypoint (looking around; 0 when
            the explorer wants the robot to stand).
        drive_to: the local controller, ``f(waypoint) -> (v, w)`` (the TD3 policy, the
            go-to-point controller or the baseline's path follower).
    """
    if waypoint is not None:
        return drive_to(waypoint)
    return 0.0, float(turn)
