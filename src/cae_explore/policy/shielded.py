"""Driving a :class:`~.env.NavigationEnv` as the policy node drives the robot: the actor's
action through the time-to-collision shield (on the laser tracker's people and its
hypotheses of people out of view) and then the safety layer. ``eval-avoid --shield on``
scores a model so, and ``train --shield`` trains one so."""
from ..safety import SafetyLayer, SafetyParams, Shield, ShieldParams, people_now
from .observation import scale_action, unscale_action


class ShieldedDrive:
    """The layers between an actor and ``env`` (whose tracker must run: ``people=`` given
    to the env, for the shield). ``shield`` False: the safety layer alone. Call
    :meth:`reset` with every episode."""

    def __init__(self, env, shield=True):
        limits = env.obs_params  # the layers' defaults, within the model's speed limits
        self.env = env
        self.safety_params = SafetyParams(v_max=limits.v_max, w_max=limits.w_max)
        self.shield_params = (ShieldParams(v_max=limits.v_max, w_max=limits.w_max)
                              if shield else None)
        if shield and env.tracker is None:
            raise ValueError("a shielded drive needs the environment's people tracker "
                             "(NavigationEnv(..., people=PeopleParams()))")
        self.reset()

    def reset(self):
        self.layer = SafetyLayer(self.safety_params)
        self.shield = None if self.shield_params is None else Shield(self.shield_params)

    def command(self, action):
        """``(v, w)`` m/s and rad/s: what the layers send for the actor's ``action`` (its
        tanh units) in the env's state now, without driving."""
        env = self.env
        now = env.steps * env.dt  # the scan and odometry are this step's: never stale
        v, w = scale_action(action, env.obs_params)
        points = env.beams.points()
        if self.shield is not None:
            v, w = self.shield.command(v, w, env.odom_pose, points,
                                       people_now(env.hazards, env.result.time),
                                       self.layer.previous)
        return self.layer.filter(now, v, w, points, now, now)

    def sent(self, v, w):
        """``(2,)`` float32 the command ``(v, w)`` in the actor's units (a back-off as
        standing: the actor's speeds start at 0)."""
        return unscale_action(max(v, 0.0), w, self.env.obs_params).clip(-1.0, 1.0)

    def step(self, action):
        """One step: ``(sent, (obs, reward, terminated, truncated, info))``, ``sent`` the
        action the robot was driven by (:meth:`sent`)."""
        v, w = self.command(action)
        return self.sent(v, w), self.env.drive(v, w)
