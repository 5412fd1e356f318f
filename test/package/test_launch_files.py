"""The launch files end when a node they cannot run without dies (a node refusing to start
on a bad model or parameter would otherwise leave the robot without commands)."""
import xml.etree.ElementTree as ET

import pytest


def nodes(path):
    return {n.get("type"): n for n in ET.parse(path).getroot().iter("node")}


@pytest.mark.parametrize("launch, types", [
    ("explore.launch", ["explorer_node"]),
    ("policy.launch", ["policy_node"]),
    ("robot.launch", ["explorer_node", "policy_node"]),
    ("sim.launch", ["sim_node"]),
])
def test_the_nodes_the_run_needs_are_required(repo, launch, types):
    found = nodes(repo / "launch" / launch)
    for node_type in types:
        assert node_type in found, f"{launch} has no {node_type}"
        assert found[node_type].get("required") == "true", f"{launch}: {node_type}"


@pytest.mark.parametrize("launch", ["explore.launch", "explorer.launch", "policy.launch",
                                    "robot.launch"])
def test_explorer_and_policy_load_one_robot_description(repo, launch):
    for node_type, node in nodes(repo / "launch" / launch).items():
        if node_type not in ("explorer_node", "policy_node"):
            continue
        robot_files = [r.get("file") for r in node.iter("rosparam")
                       if r.get("command") == "load" and r.get("ns") == "robot"]
        assert robot_files and robot_files[0].endswith("/params/robot.yaml"), (launch, node_type)
        if launch == "robot.launch":  # then the profile's overrides
            assert robot_files[1:] == [
                "$(find cae_explore)/params/profiles/$(arg profile)/robot.yaml"], robot_files
