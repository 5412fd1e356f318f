"""A gymnasium environment over the simulator: reach a goal without touching anything.

``reset(seed)`` draws a world layout (training worlds), start and goal; ``step(action)``
applies the scaled action for ``dt`` and returns the observation of
:mod:`~cae_explore.policy.observation`, the reward of :mod:`~cae_explore.policy.rewards`
(``static``, ``transfer`` or ``shaped``), ``terminated`` on goal or collision, ``truncated`` after
``max_steps``. A goal-distance curriculum (``set_goal_range``) limits how far the goal is.
Training only (gymnasium is not a robot-side dependency).
"""
import math

import gymnasium as gym
import numpy as np

from ..frames import to_local, to_parent
from ..params import check_choice, check_int, check_number
from ..perception import check_scan
from ..perception.people import PeopleParams, PeopleTracker, detect_people
from ..sim import Simulator, load_world
from .observation import MotionCue, ObservationParams, observe, scale_action
from .rewards import (REWARD_KINDS, RewardParams, repulsive_potential, static_step_reward,
                      ttc_penalty)


class NavigationEnv(gym.Env):
    """Local navigation among static obstacles (and, in dynamic worlds, people)."""

    metadata = {"render_modes": []}

    def __init__(self, world_path, reward="static", dt=0.1, max_steps=300, goal_tolerance=0.3,
                 observation=ObservationParams(), rewards=RewardParams(), start=None, goal=None,
                 people=None):
        check_choice("env.reward", reward, set(REWARD_KINDS))
        check_number("env.dt", dt, 0.01, 1.0, "s")
        check_int("env.max_steps", max_steps, 1, 10 ** 6)
        check_number("env.goal_tolerance", goal_tolerance, 0.01, 5.0, "m")
        self.world = load_world(world_path, start=start, goal=goal)
        self.sim = Simulator(self.world)
        self.reward_kind, self.dt, self.max_steps = reward, dt, max_steps
        self.goal_tolerance = goal_tolerance
        self.obs_params, self.reward_params = observation, rewards
        self.goal_range = (0.0, math.inf)
        self.motion = MotionCue(observation)  # earlier scans' bins (motion_cue only)
        self.observation_space = gym.spaces.Box(*observation.bounds(), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        lp = self.sim.laser
        self._mount = (lp.mount_x, lp.mount_y, lp.mount_yaw)
        # The laser people tracker on every scan (PeopleParams; None: not run, unless the
        # observation holds people), as the nodes run it: from the scans and odometry,
        # never the simulator's ground truth.
        if people is None and observation.people:
            people = PeopleParams()
        self.tracker = PeopleTracker(people) if people is not None else None

    def set_goal_range(self, low, high):
        """Curriculum: goals are drawn (re-drawn) until their distance is in [low, high] m."""
        self.goal_range = (float(low), float(high))

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        if seed is None:
            seed = int(self.np_random.integers(0, 2 ** 31 - 1))
        for attempt in range(50):
            result = self.sim.reset(seed=seed + attempt * 7919)
            d = self._goal_distance(result)
            if self.goal_range[0] <= d <= self.goal_range[1]:
                break
        self.steps, self.action_prev = 0, (0.0, 0.0)
        self.motion.reset()
        if self.tracker is not None:
            self.tracker.reset()
        self.result = result
        self.prev_goal_distance = self._goal_distance(result)
        self.prev_potential = repulsive_potential(self._nearest(result), self.reward_params)
        return self._observe(result), {"goal_distance": self.prev_goal_distance}

    def step(self, action):
        return self.drive(*scale_action(action, self.obs_params))

    def drive(self, v, w):
        """:meth:`step` with the command itself, ``v`` m/s (backwards too) and ``w`` rad/s:
        for a shield or safety layer between the actor and the robot."""
        result = self.sim.step(v, w, self.dt)
        self.steps += 1
        d_goal = self._goal_distance(result)
        d_min = self._nearest(result)
        reached = d_goal <= self.goal_tolerance
        collided = result.collision is not None
        p = self.reward_params
        if self.reward_kind == "shaped":
            reward, event = self._shaped_reward(result, v, w, d_goal, d_min, reached, collided)
        elif reached:
            reward, event = p.goal_reward, "goal"
        elif collided:
            reward, event = -p.collision_penalty, "collision"
        else:
            reward, event = static_step_reward(v, w, d_min, p), None
            if self.reward_kind == "transfer":
                potential = repulsive_potential(d_min, p)
                reward += p.k_att * (self.prev_goal_distance - d_goal)
                reward -= potential - self.prev_potential
                reward -= ttc_penalty(self._robot_xy(result), self._robot_velocity(result),
                                      self.sim.robot.radius, self._others(result), p)
                reward -= p.time_penalty
                self.prev_potential = potential
        self.prev_goal_distance = d_goal
        self.action_prev = (v, w)
        self.result = result
        truncated = self.steps >= self.max_steps and event is None
        if truncated and self.reward_kind == "shaped":
            reward -= p.timeout_penalty
        info = {"event": event or ("timeout" if truncated else None),
                "goal_distance": d_goal, "min_distance": d_min}
        return self._observe(result), float(reward), event is not None, truncated, info

    def _shaped_reward(self, result, v, w, d_goal, d_min, reached, collided):
        """The ``shaped`` reward of a step (:mod:`.rewards`) and its event: the potential
        differences, ``Phi(s') = 0`` when the step ends the episode."""
        p = self.reward_params
        repulsion = repulsive_potential(d_min, p)
        potential = 0.0 if reached or collided else -p.k_att * d_goal - repulsion
        before = -p.k_att * self.prev_goal_distance - self.prev_potential
        reward = p.gamma * potential - before
        self.prev_potential = repulsion
        if reached:
            return reward + p.goal_reward, "goal"
        if collided:
            return reward - p.collision_penalty, "collision"
        reward -= ttc_penalty(self._robot_xy(result), self._robot_velocity(result),
                              self.sim.robot.radius, self._others(result), p)
        return reward - p.time_penalty, None

    @property
    def beams(self):
        """:class:`~cae_explore.perception.Beams` of the scan behind the last observation."""
        return self._beams

    @property
    def odom_pose(self):
        """The robot's ``(x, y, yaw)`` by odometry at the last observation, m and rad."""
        odom = self.result.odom
        return (odom.x, odom.y, odom.yaw)

    @property
    def people(self):
        """The tracker's people after the last observation (``[]`` without a tracker)."""
        return self.tracker.people() if self.tracker is not None else []

    @property
    def hazards(self):
        """The tracker's people and its hypotheses of people out of view, for a shield
        (``[]`` without a tracker)."""
        return self.tracker.hazards(self.result.time) if self.tracker is not None else []

    # ---------------------------------------------------------------- internals

    def _observe(self, result):
        scan, gt = result.scan, result.ground_truth
        beams = check_scan(scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max,
                           scan.ranges, scan.angle_max, self._mount)
        self._beams = beams
        odom = result.odom
        pose = (odom.x, odom.y, odom.yaw)
        if self.tracker is not None:
            self.tracker.update(result.time, detect_people(beams, pose, self.tracker.params))
        return observe(beams, to_local((gt.x, gt.y, gt.yaw), self.sim.goal), self.action_prev,
                       self.obs_params, self.motion, result.time, self.people, pose)

    def _goal_distance(self, result):
        gx, gy = self.sim.goal
        return math.hypot(gx - result.ground_truth.x, gy - result.ground_truth.y)

    def _nearest(self, result):
        """Distance from the robot's edge to the nearest thing (ground truth), m."""
        gt = result.ground_truth
        d = float(self.world_clearance(gt.x, gt.y))
        if len(result.pedestrians):
            peds = result.pedestrians
            d = min(d, float(np.min(np.hypot(peds[:, 0] - gt.x, peds[:, 1] - gt.y) - peds[:, 4])))
        return max(d - self.sim.robot.radius, 0.0)

    def world_clearance(self, x, y):
        return self.sim.world.clearance([[x, y]], reach=3.0)[0]

    def _robot_xy(self, result):
        return np.array([result.ground_truth.x, result.ground_truth.y])

    def _robot_velocity(self, result):
        gt = result.ground_truth
        return np.array([gt.v * math.cos(gt.yaw), gt.v * math.sin(gt.yaw)])

    def _others(self, result):
        """Pedestrians and the nearest static surface point, as (x, y, vx, vy, r) discs."""
        others = [result.pedestrians] if len(result.pedestrians) else []
        pts = self._beams.points() if hasattr(self, "_beams") else np.zeros((0, 2))
        if len(pts):
            gt = result.ground_truth
            k = int(np.argmin(np.hypot(pts[:, 0], pts[:, 1])))
            x, y = to_parent((gt.x, gt.y, gt.yaw), pts[k])
            others.append(np.array([[x, y, 0.0, 0.0, 0.0]]))
        return np.vstack(others) if others else np.zeros((0, 5))
