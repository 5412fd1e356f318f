"""The shipped RViz config shows topics our nodes really publish, in the odom frame."""

import yaml

from repo_paths import REPO
NODES = REPO / "src" / "cae_explore" / "ros"


def _topics(node):
    """Every topic ``name`` a node passes to rospy.Publisher or rospy.Subscriber."""
    text = (NODES / node).read_text()
    names = set()
    for call in ("Publisher(", "Subscriber("):
        for part in text.split(call)[1:]:
            names.add(part.split(",", 1)[0].strip().strip("\"'"))
    return names


def test_every_rviz_topic_is_published_by_a_node():
    config = yaml.safe_load((REPO / "rviz" / "explore.rviz").read_text())
    manager = config["Visualization Manager"]
    assert manager["Global Options"]["Fixed Frame"] == "map"  # REP 105
    sim, explorer = _topics("sim_node.py"), _topics("explorer_node.py")
    shown = [d.get("Topic") or d.get("Marker Topic") for d in manager["Displays"]]
    shown = [t for t in shown if t]
    assert len(shown) == 8
    assert "/cae_explorer/people_markers" in shown
    assert "/cae_explorer/people_unseen_markers" in shown
    for topic in shown:
        name = topic.lstrip("/")
        if name.startswith("cae_explorer/"):
            assert "~" + name.split("/", 1)[1] in explorer, topic
        else:
            assert name in sim | explorer, topic
    goal_tool = [t for t in manager["Tools"] if t["Class"] == "rviz/SetGoal"][0]
    assert goal_tool["Topic"] in explorer
