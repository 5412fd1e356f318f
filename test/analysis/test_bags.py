"""Bags: a headless run's bag analyses to the run's own numbers; bad bags are named."""
import json
from pathlib import Path

import numpy as np
import pytest

from cae_explore.analysis.bags import BagError, analyze_bag, analyze_bags, read_bag, status_series
from cae_explore.runner import run_trial

from repo_paths import REPO


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    result, explorer, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="cae",
                                    seed=0, time_limit=200, bag=out / "u.bag")
    return result, out / "u.bag", explorer


def test_bag_gives_the_runs_row(run):
    result, bag, _ = run
    row = analyze_bag(bag)
    assert (row["world"], row["method"], row["outcome"], row["reached"]) == \
        ("u_trap", "cae", "reached", 1)
    assert row["distance_m"] == pytest.approx(result.distance_m, rel=0.02)
    assert row["candidates"] == result.candidates
    assert row["time_s"] == pytest.approx(result.time_s, abs=0.11)


def test_the_picture_draws_the_map_frame_path_not_the_drifting_odometry(run):
    _, bag, explorer = run
    drawn = read_bag(bag).trajectory
    path = np.array([(x, y) for _, x, y in explorer.trajectory])
    assert drawn.shape == path.shape and np.allclose(drawn, path)


def test_the_status_series_runs_to_the_outcome(run, tmp_path):
    result, bag, _ = run
    series, outcome = status_series(bag)
    assert outcome == "reached" and series.shape[1] == 2 and len(series) > 10
    assert np.all(np.diff(series[:, 0]) > 0)  # elapsed s, rising
    assert series[-1, 0] == pytest.approx(result.time_s, abs=0.11)
    assert series[-1, 1] == pytest.approx(result.map_area_m2, rel=0.01)
    with pytest.raises(BagError, match="no such bag"):
        status_series(tmp_path / "none.bag")


def test_truncated_and_missing_bags_are_named_and_others_still_analysed(run, tmp_path):
    _, bag, _ = run
    cut = tmp_path / "cut.bag"
    cut.write_bytes(bag.read_bytes()[: bag.stat().st_size // 3])
    junk = tmp_path / "junk.bag"
    junk.write_bytes(b"not a bag at all")
    with pytest.raises(BagError, match="cut.bag"):
        analyze_bag(cut)
    rows, errors = analyze_bags([junk, bag, tmp_path / "none.bag", cut])
    assert len(rows) == 1 and rows[0]["reached"] == 1
    assert [Path(p).name for p, _ in errors] == ["junk.bag", "none.bag", "cut.bag"]


def test_report_writes_the_map_the_picture_and_the_summary(run, tmp_path):
    from cae_explore.analysis.report import write_run_report
    from cae_explore.mapping import OccupancyGrid
    result, bag, _ = run
    row = write_run_report(bag, tmp_path / "report")
    files = {p.name for p in (tmp_path / "report").iterdir()}
    assert files == {"map.pgm", "map.yaml", "trajectory.png", "summary.json"}
    assert (tmp_path / "report" / "trajectory.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    grid = OccupancyGrid.load(tmp_path / "report" / "map.yaml")
    # The saved map is the explorer's own: the same known area as the run reported.
    assert grid.known_area() == pytest.approx(result.map_area_m2, rel=1e-6)
    assert row["reached"] == 1
    # Strict JSON: what a bag does not hold (clearance, wall time) is null, not NaN.
    summary = json.loads((tmp_path / "report" / "summary.json").read_text(),
                         parse_constant=lambda name: pytest.fail(f"summary.json has {name}"))
    assert summary["min_clearance_m"] is None and summary["wall_s"] is None
    assert summary["distance_m"] == pytest.approx(result.distance_m, rel=0.02)


def test_world_figures_one_per_world_with_a_panel_per_method(run, tmp_path):
    from cae_explore.analysis.report import world_figures
    _, bag, _ = run
    other, _, _ = run_trial(REPO / "test" / "data" / "u_trap.yaml", method="gdae", seed=0,
                            time_limit=200, bag=tmp_path / "g.bag")
    paths = world_figures([bag, tmp_path / "g.bag", tmp_path / "missing.bag"], tmp_path / "f")
    assert [p.name for p in paths] == ["u_trap.png"]
    # Two panels of 6 in at 110 dpi side by side (one would be 660 px wide).
    width = int.from_bytes(paths[0].read_bytes()[16:20], "big")
    assert width == 1320


def test_a_contact_in_a_bag_is_counted_up_to_the_end_of_the_run(tmp_path):
    """The head-on walker touches the robot (no shield: with it, the robot keeps clear):
    the runner's bag has the contact event."""
    result, _, _ = run_trial(REPO / "test" / "data" / "head_on.yaml", method="cae", seed=0,
                             policy=REPO / "models" / "pretrained.npz", time_limit=60,
                             bag=tmp_path / "h.bag", shield=False)
    row = analyze_bag(tmp_path / "h.bag")
    assert (result.outcome, result.collisions) == ("collision", 1)
    assert (row["outcome"], row["collisions"]) == ("collision", 1)


def _bag_without_contact_events(path, ped_x):
    """Odometry, a final status (t = 2 s) and ground truth with one pedestrian at
    ``ped_x(t)``, as a recording of an older simulator would have them."""
    from cae_explore.analysis.bags import PEDESTRIANS_TOPIC, TRUTH_TOPIC, RunBagWriter
    from cae_explore.planning import Explorer
    writer = RunBagWriter(path, {"world": "w", "method": "cae", "seed": 0, "robot_radius": 0.2})
    t, store = writer._t, writer.store
    truth = writer.writer.add_connection(TRUTH_TOPIC, "nav_msgs/msg/Odometry", typestore=store)
    peds = writer.writer.add_connection(PEDESTRIANS_TOPIC, "cae_explore/msg/PedestrianArray",
                                        typestore=store)
    point = lambda x: t["geometry_msgs/msg/Point"](x=float(x), y=0.0, z=0.0)  # noqa: E731
    for k in range(31):
        time_s = 0.1 * k
        writer.write_odom(time_s, (0.1 * k, 0.0, 0.0))
        odom = t["nav_msgs/msg/Odometry"](
            header=writer._header(time_s, "map"), child_frame_id="base_footprint",
            pose=t["geometry_msgs/msg/PoseWithCovariance"](
                pose=t["geometry_msgs/msg/Pose"](
                    position=point(0.1 * k),
                    orientation=t["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)),
                covariance=np.zeros(36)),
            twist=t["geometry_msgs/msg/TwistWithCovariance"](
                twist=t["geometry_msgs/msg/Twist"](
                    linear=t["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0),
                    angular=t["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)),
                covariance=np.zeros(36)))
        writer._write(truth, time_s, odom)
        walker = t["cae_explore/msg/Pedestrian"](
            id=0, position=point(ped_x(time_s)),
            velocity=t["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0), radius=0.25)
        writer._write(peds, time_s, t["cae_explore/msg/PedestrianArray"](
            header=writer._header(time_s, "map"), pedestrians=[walker]))
        if k in (20, 30):  # the end, and a node still publishing its status after it
            explorer = Explorer(np.array([5.0, 0.0]))
            explorer.finish("timeout")
            writer.write_status(time_s, explorer, "cae")
    writer.close()


def test_without_contact_events_pedestrian_contacts_come_from_the_ground_truth(tmp_path):
    # The walker stands on the path at x = 1.3: touching while the robot is within 0.45 m.
    _bag_without_contact_events(tmp_path / "a.bag", lambda time_s: 1.0 + 0.3)
    row = analyze_bag(tmp_path / "a.bag")
    assert row["collisions"] == 1
    # The run is what came before its first outcome: 2 s and 2 m, not 3 s and 3 m.
    assert (row["time_s"], row["distance_m"]) == (pytest.approx(2.0), pytest.approx(2.0))
    # Touching only after the run ended (2 s) does not count.
    _bag_without_contact_events(tmp_path / "b.bag", lambda time_s: 2.6 if time_s > 2.2 else 9.0)
    assert analyze_bag(tmp_path / "b.bag")["collisions"] == 0
