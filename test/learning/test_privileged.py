"""The ground-truth planners (the reward audit's yardsticks)."""
import math
from pathlib import Path

import pytest

from cae_explore.errors import ParameterError
from cae_explore.policy.env import NavigationEnv
from cae_explore.policy.observation import scale_action, unscale_action
from cae_explore.policy.privileged import HorizonTeacher, TeacherParams, line_plan
from cae_explore.sim.robot import integrate_arc

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def test_the_planners_arcs_are_the_simulators_arcs():
    env = NavigationEnv(WORLDS / "env1.yaml")
    planner = HorizonTeacher(env.obs_params, TeacherParams(), env.dt)
    x, y = planner._arcs(1.0, 2.0, 0.7)
    for c in range(len(planner.v)):
        for k, t in enumerate(planner.times):
            ex, ey, _ = integrate_arc(1.0, 2.0, 0.7, planner.v[c], planner.w[c], t)
            assert math.isclose(x[c, k], ex, abs_tol=1e-9)
            assert math.isclose(y[c, k], ey, abs_tol=1e-9)


def test_unscale_action_inverts_scale_action():
    env = NavigationEnv(WORLDS / "env1.yaml")
    for v, w in [(0.0, 0.0), (0.5, -1.0), (0.25, 0.3)]:
        assert scale_action(unscale_action(v, w, env.obs_params), env.obs_params) == \
            pytest.approx((v, w))


def test_the_line_plan_drives_env2_to_the_goal_without_contact():
    env = NavigationEnv(WORLDS / "env2.yaml", max_steps=300)
    env.reset(seed=2 ** 31)
    profile = line_plan(env, 0.3)
    assert profile is not None and max(profile) <= env.obs_params.v_max + 1e-9
    while True:
        v = profile[env.steps] if env.steps < len(profile) else 0.0
        _, _, terminated, truncated, info = env.step(unscale_action(v, 0.0, env.obs_params))
        if terminated or truncated:
            break
    assert info["event"] == "goal"


def test_the_line_plan_refuses_people_who_react_to_the_robot():
    env = NavigationEnv(WORLDS / "train_dynamic.yaml")
    for seed in range(2 ** 31, 2 ** 31 + 20):
        env.reset(seed=seed)
        if env.sim.crowd.reacts.any():
            with pytest.raises(ParameterError, match="ignore the robot"):
                line_plan(env, 0.3)
            return
    pytest.fail("no training world with reacting people in 20 seeds")
