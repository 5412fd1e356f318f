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
