"""The shipped params YAML files equal the dataclass defaults, the profiles override only
known keys with valid values, and the nodes' readers name any bad or unknown key."""
from dataclasses import asdict

import pytest
import yaml

from repo_paths import REPO
from cae_explore.errors import ParameterError
from cae_explore.node_params import (ExplorerNodeParams, PolicyNodeParams, SimNodeParams,
                                     explorer_node_params, field_names, from_mapping,
                                     split_params)
from cae_explore.planning import ExplorerParams
from cae_explore.robot import TURTLEBOT2

PARAMS = REPO / "params"
PROFILES = sorted((PARAMS / "profiles").iterdir())


def load(path):
    return yaml.safe_load(path.read_text())


def set_defaults(dataclass_instance):
    """The dataclass's defaults as a YAML file holds them: None means "not set"."""
    return {k: v for k, v in asdict(dataclass_instance).items() if v is not None}


def test_robot_yaml_is_the_robot_description():
    assert load(PARAMS / "robot.yaml") == asdict(TURTLEBOT2)


def test_policy_yaml_is_its_dataclass():
    assert load(PARAMS / "policy.yaml") == set_defaults(PolicyNodeParams())


def test_sim_yaml_is_its_dataclass():
    assert load(PARAMS / "sim.yaml") == set_defaults(SimNodeParams())


def test_explorer_yaml_is_its_dataclasses():
    values = load(PARAMS / "explorer.yaml")
    node_keys = field_names(ExplorerNodeParams)
    assert {k: v for k, v in values.items() if k in node_keys} == \
        set_defaults(ExplorerNodeParams())
    exploration = asdict(ExplorerParams())
    del exploration["selection"]  # each method brings its own heuristic unless told
    del exploration["clusters"]["robot_radius"], exploration["frontier"]["robot_radius"]
    assert {k: v for k, v in values.items() if k not in node_keys} == exploration
    node, robot, params = explorer_node_params({**values, "robot": load(PARAMS / "robot.yaml")})
    assert (node, robot, params) == (ExplorerNodeParams(), TURTLEBOT2, ExplorerParams())


@pytest.mark.parametrize("profile", PROFILES, ids=lambda p: p.name)
def test_profiles_override_known_keys_with_valid_values(profile):
    assert sorted(p.name for p in profile.iterdir()) == \
        ["explorer.yaml", "policy.yaml", "robot.yaml"]
    robot = {**load(PARAMS / "robot.yaml"), **load(profile / "robot.yaml")}
    for node in ("explorer", "policy"):
        assert set(load(profile / f"{node}.yaml")) <= set(load(PARAMS / f"{node}.yaml"))
    explorer = {**load(PARAMS / "explorer.yaml"), **load(profile / "explorer.yaml")}
    _, description, params = explorer_node_params({**explorer, "robot": robot})
    assert params.clusters.robot_radius == params.frontier.robot_radius == description.radius
    policy = {**load(PARAMS / "policy.yaml"), **load(profile / "policy.yaml")}
    node, description, _ = split_params({**policy, "robot": robot}, PolicyNodeParams)
    safety = node.safety(description)
    # The stale limit must leave room for at least two scan periods of the profile's laser.
    rate = 40.0 if "utm30lx" in profile.name else 10.0
    assert safety.stale_after >= 2.0 / rate
    assert node.driver(description).v_max == description.v_max


@pytest.mark.parametrize("private, match", [
    ({"speed": 1.0}, r"~speed: unknown parameter"),
    ({"robot": {"radius": -1.0}}, r"robot\.radius: -1 m is out of range"),
    ({"robot": {"wheel_base": 0.3}}, r"~robot/wheel_base: unknown parameter"),
    ({"robot": 0.2}, r"~robot: expected a mapping"),
    ({"stale_after": 0.0}, r"policy\.stale_after"),
    ({"laser_mount": "urdf"}, r"~laser_mount: 'urdf' is not one of"),
    ({"model": 3}, r"~model: expected a string"),
    ({"odom_settle_time": -1.0}, r"~odom_settle_time"),
    ({"max_no_return_time": 100.0}, r"scan_health\.max_no_return_time"),
])
def test_policy_node_names_bad_parameters(private, match):
    with pytest.raises(ParameterError, match=match):
        split_params(private, PolicyNodeParams)


@pytest.mark.parametrize("private, match", [
    ({"shutdown_on_done": "false"}, r"~shutdown_on_done: expected true or false"),
    ({"goal": [1.0]}, r"~goal: expected \[x, y\]"),
    ({"clusters": {"robot_radius": 0.3}}, r"~clusters/robot_radius: set by the robot"),
    ({"metod": "cae"}, r"explorer\.metod: unknown"),
    ({"status_rate": 0}, r"~status_rate"),
    ({"odom_frame": ""}, r"~odom_frame: a frame id cannot be empty"),
    ({"seed": 1.5}, r"~seed: expected a whole number"),
    ({"goal": [300.0, 0.0]}, r"~goal: \[300.0, 0.0\] is 300 m from the map origin, more than "
                             r"~max_goal_distance 200 m"),
    ({"max_goal_distance": 0.0}, r"~max_goal_distance"),
    ({"end_on_contact": "no"}, r"~end_on_contact: expected true or false"),
    ({"grid": {"max_size": 0.5}}, r"map\.max_size"),
])
def test_explorer_node_names_bad_parameters(private, match):
    with pytest.raises(ParameterError, match=match):
        explorer_node_params(private)


def test_sim_node_refuses_unknown_keys_and_bad_rates():
    with pytest.raises(ParameterError, match=r"~wrold: unknown parameter"):
        from_mapping(SimNodeParams, {"wrold": "x.yaml"})
    with pytest.raises(ParameterError, match=r"~odom_rate: 50 Hz is out of range"):
        from_mapping(SimNodeParams, {"odom_rate": 50.0})


def test_the_robot_radius_reaches_every_part():
    _, robot, params = explorer_node_params({"robot": {"radius": 0.25}})
    assert params.clusters.robot_radius == params.frontier.robot_radius == 0.25
    node, robot, _ = split_params({"robot": {"radius": 0.25, "v_max": 0.4}}, PolicyNodeParams)
    assert node.safety(robot).robot_radius == 0.25 and node.safety(robot).v_max == 0.4


def test_a_run_name_roslaunch_typed_as_a_number_stays_a_name():
    node, _, _ = explorer_node_params({"world": 2024})
    assert node.world == "2024"
