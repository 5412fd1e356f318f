"""The laser people tracker: person-sized segments, constant-velocity tracks, people only."""
import math

import numpy as np
import pytest

from cae_explore.errors import CaeError
from cae_explore.mapping import GridParams, OccupancyGrid
from cae_explore.perception import check_scan
from cae_explore.perception.people import (Detections, PeopleParams, PeopleTracker,
                                           detect_people)

N = 541  # beams over 270 degrees: 0.5 degree apart


def scan_of(circles, room=6.0):
    """A square room of half-side ``room`` (m) and circles ``[(x, y, r)]`` seen from the
    origin, robot frame."""
    angles = np.linspace(-0.75 * math.pi, 0.75 * math.pi, N)
    c, s = np.cos(angles), np.sin(angles)
    ranges = room / np.maximum(np.abs(c), np.abs(s))
    for x, y, r in circles:
        b = c * x + s * y
        disc = b * b - (x * x + y * y - r * r)
        t = b - np.sqrt(np.maximum(disc, 0.0))
        ranges = np.where((disc > 0) & (t > 0) & (t < ranges), t, ranges)
    return check_scan(angles[0], angles[1] - angles[0], 0.05, 30.0, ranges, angles[-1])


def test_a_body_is_detected_at_its_centre_and_the_walls_are_not():
    found = detect_people(scan_of([(3.0, 1.0, 0.25)]), (0.0, 0.0, 0.0))
    assert len(found.xy) == 1
    assert np.hypot(*(found.xy[0] - [3.0, 1.0])) < 0.1 and 0.15 < found.radius[0] < 0.3
    assert len(detect_people(scan_of([]), (0.0, 0.0, 0.0)).xy) == 0


def test_detections_are_in_the_odom_frame():
    found = detect_people(scan_of([(3.0, 0.0, 0.25)]), (1.0, 2.0, math.pi / 2))
    assert np.hypot(*(found.xy[0] - [1.0, 5.0])) < 0.1


def test_too_wide_and_too_far_segments_are_not_people():
    assert len(detect_people(scan_of([(3.0, 0.0, 0.8)]), (0, 0, 0)).xy) == 0  # 1.6 m wide
    far = PeopleParams(max_range=2.0)
    assert len(detect_people(scan_of([(3.0, 0.0, 0.25)]), (0, 0, 0), far).xy) == 0


def detections(*xy, static=False, dynamic=False, mapped=False):
    xy = np.array(xy, np.float64).reshape(-1, 2)
    return Detections(xy, np.full(len(xy), 0.25), np.full(len(xy), dynamic),
                      np.full(len(xy), static), mapped=mapped)


def test_a_walking_person_becomes_one_track_with_its_velocity():
    tracker = PeopleTracker()
    for k in range(21):  # 1 m/s along x, 0.5 m/s along y, 10 Hz, 2 s
        t = 0.1 * k
        people = tracker.update(t, detections((1.0 + t, 0.5 * t)))
    assert len(people) == 1 and people[0].id == 0
    assert np.allclose(people[0].velocity, [1.0, 0.5], atol=0.1)
    assert np.allclose(people[0].position, [3.0, 1.0], atol=0.05)


def test_something_that_never_moves_is_not_a_person():
    tracker = PeopleTracker()
    for k in range(30):
        people = tracker.update(0.1 * k, detections((2.0, 0.0)))
    assert people == [] and len(tracker.tracks) == 1


def test_a_segment_sliding_along_structure_is_not_a_person():
    # An occlusion edge slides along a wall as the robot moves: it moves, but on cells the
    # map has hit scan after scan.
    tracker = PeopleTracker()
    for k in range(21):
        people = tracker.update(0.1 * k, detections((1.0 + 0.1 * k, 0.0), static=True))
    assert people == [] and len(tracker.tracks) == 1


def test_a_standing_person_on_free_floor_is_a_person():
    tracker = PeopleTracker(PeopleParams(dynamic_hits=3))
    people = [tracker.update(0.1 * k, detections((2.0, 0.0), dynamic=True)) for k in range(4)]
    assert [len(p) for p in people] == [0, 0, 1, 1]  # reported at its third detection


def test_a_person_who_stood_long_is_found_again_when_walking():
    tracker = PeopleTracker()
    for k in range(50):  # 5 s standing: the map holds its cells occupied
        people = tracker.update(0.1 * k, detections((2.0, 0.0), static=True))
    assert people == []
    for k in range(50, 80):  # then walks off at 1 m/s over floor that is not yet static
        people = tracker.update(0.1 * k, detections((2.0 + 0.1 * (k - 50), 0.0)))
    assert len(people) == 1 and people[0].velocity[0] > 0.8


def test_two_people_crossing_keep_their_ids():
    tracker = PeopleTracker()
    for k in range(41):  # they pass 0.6 m apart at t = 2 s
        t = 0.1 * k
        tracker.update(t, detections((t, 0.3), (4.0 - t, -0.3)))
    by_id = {p.id: p for p in tracker.people()}
    assert sorted(by_id) == [0, 1]
    assert by_id[0].velocity[0] > 0.8 and by_id[1].velocity[0] < -0.8


def test_a_track_dies_after_the_coast_time():
    tracker = PeopleTracker(PeopleParams(max_coast=0.5))
    for k in range(10):
        tracker.update(0.1 * k, detections((0.1 * k, 0.0)))
    tracker.update(1.3, detections())  # 0.4 s since the last: still there
    assert len(tracker.tracks) == 1
    tracker.update(1.5, detections())  # 0.6 s
    assert tracker.tracks == []


def test_parameters_are_checked():
    with pytest.raises(CaeError, match="people.max_width"):
        PeopleParams(min_width=0.5, max_width=0.4)
    with pytest.raises(CaeError, match="people.gate"):
        PeopleParams(gate=0.0)


def test_a_person_out_of_the_lasers_view_is_kept_longer():
    view = scan_of([])  # 270 degrees: nothing seen right behind the robot
    tracker = PeopleTracker(PeopleParams(max_coast=0.5, max_coast_unseen=2.0))
    for k in range(10):  # walks away behind the robot at 1 m/s, seen
        tracker.update(0.1 * k, detections((-1.0 - 0.1 * k, 0.0)))
    assert len(tracker.people()) == 1

    def unseen():  # an empty scan of the same view
        return Detections(np.zeros((0, 2)), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                          view, (0.0, 0.0, 0.0))
    tracker.update(2.0, unseen())  # 1.1 s unseen, predicted behind the robot: kept
    assert len(tracker.people()) == 1
    tracker.update(3.0, unseen())  # 2.1 s
    assert tracker.tracks == []
    ahead = PeopleTracker(PeopleParams(max_coast=0.5, max_coast_unseen=2.0))
    for k in range(10):  # the same ahead of the robot, where the laser looks
        ahead.update(0.1 * k, detections((1.0 + 0.1 * k, 0.0)))
    ahead.update(1.6, unseen())
    assert ahead.tracks == []


def test_a_segment_cut_by_the_edge_of_the_view_or_by_a_nearer_hit_is_partial():
    edge = math.radians(134)  # the scan's last beam is at 135 degrees
    found = detect_people(scan_of([(3 * math.cos(edge), 3 * math.sin(edge), 0.25),
                                   (3.0, 0.0, 0.25)]), (0.0, 0.0, 0.0))
    by_bearing = np.degrees(np.arctan2(found.xy[:, 1], found.xy[:, 0]))
    assert len(found.xy) == 2
    assert list(found.partial[np.argsort(by_bearing)]) == [False, True]
    # a pole in front of one side of a body hides part of it
    hidden = detect_people(scan_of([(3.0, 0.0, 0.25), (1.5, 0.16, 0.05)]), (0.0, 0.0, 0.0))
    body = np.flatnonzero(np.hypot(*(hidden.xy - [3.0, 0.0]).T) < 0.4)
    assert len(body) == 1 and hidden.partial[body[0]]


def test_a_body_on_free_cells_of_the_map_is_dynamic():
    params = GridParams()
    free = np.ones((100, 100), bool)  # 10 m x 10 m of free floor round the robot
    grid = OccupancyGrid.from_cells(free, ~free, (-5.0, -5.0), params)
    scan = scan_of([(3.0, 1.0, 0.25)])
    mapped = detect_people(scan, (0.0, 0.0, 0.0), grid=grid)
    assert mapped.mapped and list(mapped.dynamic) == [True] and list(mapped.static) == [False]
    plain = detect_people(scan, (0.0, 0.0, 0.0))
    assert not plain.mapped and list(plain.dynamic) == [False]


def test_a_partial_detection_moves_a_track_less_than_a_whole_one():
    def walked(partial):
        tracker = PeopleTracker()
        for k in range(20):  # 1 m/s along x, then the centre slides 0.2 m sideways
            t = 0.1 * k
            xy = np.array([[1.0 + t, 0.0 if k < 15 else 0.2]])
            found = Detections(xy, np.full(1, 0.25), np.zeros(1, bool), np.zeros(1, bool),
                               partial=np.full(1, partial and k >= 15))
            tracker.update(t, found)
        return tracker.tracks[0]
    # the whole detections are followed sideways; the partial ones less
    assert walked(False).position[1] > 0.15
    assert walked(True).position[1] < 0.8 * walked(False).position[1]
    assert walked(True).radius == pytest.approx(0.25)


def empty_view(pose=(0.0, 0.0, 0.0)):
    """An empty 270-degree scan from ``pose``: nothing behind the robot is seen."""
    return Detections(np.zeros((0, 2)), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                      scan_of([]), pose)


def lost_behind(params, speed=1.0, **seen):
    """A tracker that saw a person walk away behind the robot at ``speed`` m/s (their
    detections made with ``seen``: dynamic, mapped) and lost them."""
    tracker = PeopleTracker(params)
    for k in range(10):
        tracker.update(0.1 * k, detections((-1.0 - speed * 0.1 * k, 0.0), **seen))
    tracker.update(3.0, empty_view())  # past max_coast_unseen: the track is gone
    return tracker


def test_a_person_lost_out_of_view_may_have_turned_back():
    params = PeopleParams(max_coast=0.5, max_coast_unseen=2.0, remember_unseen=6.0,
                          unseen_step=0.5, unseen_spread=0.0)
    tracker = lost_behind(params)
    assert tracker.tracks == [] and len(tracker.lost) == 1
    hypotheses = tracker.unseen(3.0)  # last seen at (-1.9, 0) at 0.9 s
    assert hypotheses and all(h.velocity[0] == pytest.approx(1.0, abs=0.1) for h in hypotheses)
    # turned 0.5 s after: back at -1.9 - 0.5 + 1.6; never turned: at -1.9 - 2.1; all on the
    # line between (turned at once, they would be 0.2 m in front of the robot, in view: gone)
    xs = sorted(h.position[0] for h in hypotheses)
    assert xs[-1] == pytest.approx(-0.8, abs=0.1) and xs[0] > -4.1
    assert all(abs(h.position[1]) < 0.1 for h in hypotheses)
    assert [h.position[0] for h in tracker.hazards(3.0)] == [
        h.position[0] for h in tracker.people() + hypotheses]
    assert tracker.unseen(0.9 + 6.1) != [] and tracker.update(7.1, empty_view()) == []
    assert tracker.lost == []  # remembered for remember_unseen only


def test_hypotheses_the_laser_sees_through_are_dropped():
    params = PeopleParams(max_coast=0.5, max_coast_unseen=2.0, remember_unseen=6.0)
    tracker = lost_behind(params)
    # the robot turns round: the line behind it is in view and empty
    tracker.update(3.1, empty_view((0.0, 0.0, math.pi)))
    assert tracker.lost == [] and tracker.unseen(3.1) == []
    # a person found again where a hypothesis was ends that person's hypotheses
    again = lost_behind(params)
    for k in range(5):
        again.update(3.1 + 0.1 * k, detections((-0.5 + 0.1 * k, 0.0), dynamic=True))
    assert again.people() and again.lost == []


def test_only_a_person_who_walked_off_is_remembered():
    params = PeopleParams(max_coast=0.5, max_coast_unseen=2.0)
    # standing when lost (a person found by their detections on free cells): not remembered
    assert lost_behind(params, speed=0.0, dynamic=True).lost == []
    assert len(lost_behind(PeopleParams(max_coast=0.5, max_coast_unseen=2.0,
                                        remember_min_speed=0.0),
                           speed=0.0, dynamic=True).lost) == 1
    # seen with a map, a track never on free cells (a sliding wall edge) is not remembered
    assert lost_behind(params, mapped=True).lost == []
    assert len(lost_behind(params, mapped=True, dynamic=True).lost) == 1
    assert len(lost_behind(PeopleParams(max_coast=0.5, max_coast_unseen=2.0,
                                        remember_dynamic_only=False), mapped=True).lost) == 1
    with pytest.raises(CaeError, match="people.remember_min_speed"):
        PeopleParams(remember_min_speed=-0.1)


def open_view(range_max):
    """An empty 270-degree scan from the origin whose beams all run out of range."""
    angles = np.linspace(-0.75 * math.pi, 0.75 * math.pi, N)
    scan = check_scan(angles[0], angles[1] - angles[0], 0.05, range_max, np.full(N, np.inf),
                      angles[-1])
    return Detections(np.zeros((0, 2)), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                      scan, (0.0, 0.0, 0.0))


def test_a_person_lost_beyond_the_range_ahead_is_not_waited_for():
    def walked_out_of_range(params):
        tracker = PeopleTracker(params)
        for k in range(15):  # 1 m/s straight ahead, out past the laser's 5 m
            tracker.update(0.1 * k, detections((4.0 + 0.1 * k, 0.0)))
        tracker.update(4.0, open_view(5.0))
        return tracker
    view = open_view(5.0)
    assert list(view.beyond_range([[6.0, 0.0], [4.0, 0.0], [-6.0, 0.0]])) == [
        True, False, False]  # (behind the robot is out of view, not beyond range)
    assert walked_out_of_range(PeopleParams(max_coast=0.5, max_coast_unseen=2.0)).lost == []
    kept = walked_out_of_range(PeopleParams(max_coast=0.5, max_coast_unseen=2.0,
                                            forget_beyond_range=False))
    # without the rule the hypotheses of them walking back sit out there, beyond 5 m
    assert kept.unseen(4.0) and all(h.position[0] > 5.0 for h in kept.unseen(4.0))


def test_a_static_detection_does_not_keep_a_hypothesis_alive():
    def turned_round_by_a_chair(static):
        tracker = lost_behind(PeopleParams(max_coast=0.5, max_coast_unseen=2.0,
                                           remember_unseen=6.0))
        # the robot turns round: the line behind it is in view; a small thing 0.3 m off it
        view = Detections(np.array([[-1.5, -0.3]]), np.full(1, 0.1), np.zeros(1, bool),
                          np.full(1, static), scan_of([(1.5, 0.3, 0.05)]),
                          (0.0, 0.0, math.pi))
        tracker.update(3.1, view)
        return tracker
    assert turned_round_by_a_chair(static=False).lost != []  # it could be the person
    assert turned_round_by_a_chair(static=True).lost == []  # furniture in the map: not


def test_the_hypotheses_spread_with_time_and_are_off_by_default_zero():
    tracker = lost_behind(PeopleParams(max_coast=0.5, max_coast_unseen=2.0,
                                       unseen_spread=0.05))
    early, late = tracker.unseen(3.0)[0].radius, tracker.unseen(5.0)[0].radius
    assert late - early == pytest.approx(0.1)
    assert lost_behind(PeopleParams(remember_unseen=0.0)).lost == []
    with pytest.raises(CaeError, match="people.unseen_step"):
        PeopleParams(unseen_step=0.0)


def test_a_point_hidden_behind_a_nearer_hit_is_not_visible():
    view = Detections(np.zeros((0, 2)), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                      scan_of([(2.0, 0.0, 0.3)]), (0.0, 0.0, 0.0))
    assert list(view.visible([[1.0, 0.0], [4.0, 0.0], [0.0, 4.0], [-4.0, 0.0]])) == [
        True, False, True, False]
