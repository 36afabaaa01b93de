"""The Francis et al. 2023 terms and the yielding terms, from hand-made logs and the doorway scene."""

import math

import numpy as np
import pytest
from test_metrics import _log

from smedirl import motion_metrics as mm
from smedirl.metrics import episode_metrics
from smedirl.scene import load_scene


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_time_to_collision_head_on_apart_and_touching():
    rp, hp = np.array([[0.0, 0.0]]), np.array([[3.0, 0.0]])
    towards, away = np.array([[1.0, 0.0]]), np.array([[-1.0, 0.0]])
    # gap 3 - 0.6 = 2.4 m closed at 2 m/s
    assert mm.time_to_collision(rp, towards, hp, away, 0.6)[0] == pytest.approx(1.2)
    assert mm.time_to_collision(rp, away, hp, towards, 0.6)[0] == math.inf
    # passing 1 m apart sideways: never closer than 1 m > 0.6 m
    side = np.array([[3.0, 1.0]])
    assert mm.time_to_collision(rp, towards, side, away, 0.6)[0] == math.inf
    assert mm.time_to_collision(rp, towards, np.array([[0.5, 0.0]]), away, 0.6)[0] == 0.0


def test_kinematics_and_progress_of_a_straight_walk():
    t = np.arange(31) * 0.1
    robot = np.stack([t, np.zeros_like(t)], 1)  # 1 m/s along x for 3 s
    human = np.stack([t, np.full_like(t, 2.0)], 1)
    m = episode_metrics(_log(robot, human, robot_time=3.0, human_time=3.5))
    assert m.robot_speed_mean == pytest.approx(1.0) and m.robot_speed_max == pytest.approx(1.0)
    assert m.robot_accel_max == pytest.approx(0.0, abs=1e-6) and m.robot_jerk_max == pytest.approx(0.0, abs=1e-6)
    assert not m.failure_to_progress and m.stalled_time == 0.0
    assert m.space_compliance == 1.0 and m.aggregated_time == pytest.approx(6.5)
    assert math.isnan(m.spl) and m.first_through == ""  # no scene given


def test_a_robot_that_stands_fails_to_progress_and_stalls():
    robot = np.zeros((81, 2)) + [-1.0, 0.0]
    human = np.zeros((81, 2)) + [1.0, 2.0]
    m = episode_metrics(_log(robot, human, status="timeout", goals=([3.0, 0.0], [1.0, 2.0])))
    assert m.failure_to_progress and m.stalled_time == pytest.approx(8.0)


def test_space_compliance_share():
    robot = np.zeros((10, 2))
    human = np.stack([np.linspace(2.0, 0.7, 10), np.zeros(10)], 1)
    d = np.linspace(2.0, 0.7, 10) - 0.6
    assert episode_metrics(_log(robot, human)).space_compliance == pytest.approx(np.mean(d >= 0.5))


def test_count_runs_and_longest_run():
    mask = np.array([False, True, True, False, True, True, True, False])
    assert mm.count_runs(mask) == 2 and mm.longest_run(mask) == (4, 3)
    assert mm.count_runs(np.array([True])) == 1 and mm.longest_run(np.zeros(3, bool)) == (0, 0)


def test_the_robot_waits_then_goes_through_first(scene):
    """1 s standing at (-1, 0.3), then 1 m/s east: on the door's wall line x = 0 at t = 2 s (the
    line counts as the east side); the human crosses the other way later, west of it at 3.6 s."""
    wait = np.tile([-1.0, 0.3], (11, 1))
    walk = np.stack([np.linspace(-1.0, 2.0, 31), np.full(31, 0.3)], 1)[1:]
    robot = np.concatenate([wait, walk])
    human = np.stack([np.linspace(2.0, 1.0, 41), np.full(41, -2.5)], 1)  # stays east, never crosses
    human[30:] = np.stack([np.linspace(0.5, -0.5, 11), np.zeros(11)], 1)  # then west through the door
    m = episode_metrics(_log(robot, human, goals=([2.0, 0.3], [-0.5, 0.0])), scene)
    assert m.first_through == "robot"
    assert m.robot_crossing == pytest.approx(2.0) and m.human_crossing == pytest.approx(3.6)
    assert m.wait_time == pytest.approx(1.0) and (m.wait_x, m.wait_y) == pytest.approx((-1.0, 0.3))
    assert 0.8 < m.spl <= 1.0  # nearly the shortest path, a little longer for the grid's corners
    assert m.clearing_min == pytest.approx(0.5 - 0.3 - 0.3, abs=0.03)  # y = 0.3 in a door to 0.5


def test_a_detour_halves_spl(scene):
    t = np.linspace(0, 1, 41)
    out_and_back = np.stack([-3.0 + np.concatenate([t, 1 - t[1:], t[1:]]) * 2.0, np.full(121, -3.0)], 1)
    human = np.tile([3.0, 3.0], (121, 1))
    m = episode_metrics(_log(out_and_back, human, goals=([-1.0, -3.0], [3.0, 3.0])), scene)
    assert m.spl == pytest.approx(1 / 3, abs=0.03)


def test_the_shared_passage_is_where_the_crossings_were_closest():
    """Two doors on the line y = 0 (at x = 0 and x = 5): the robot goes north through the first
    (y >= 0 from t = 1.1), east, then south through the second (y < 0 from t = 3.6); the human
    south through the second only (from t = 2.6): they met at the second."""
    from types import SimpleNamespace

    from smedirl.scene import Door

    doors = tuple(Door(np.array([x, 0.0]), 1.0, np.array([1.0, 0.0]), f"d{x}") for x in (0.0, 5.0))
    t = np.arange(41) * 0.1
    knots = [0, 2, 3, 4.1]  # y = 0 at t = 1.02 and t = 3.55: between samples
    robot = np.stack([np.interp(t, knots, [0, 0, 5, 5]), np.interp(t, knots, [-1.05, 1, 1, -1])], 1)
    human = np.stack([np.full_like(t, 5.0), 1.55 - t * 0.6], 1)  # y = 0 at t = 2.58
    r, h = mm.shared_crossing(SimpleNamespace(passages=doors), robot, human, t)
    assert r == pytest.approx(3.6) and h == pytest.approx(2.6)
    alone = mm.shared_crossing(SimpleNamespace(passages=doors[:1]), robot, human, t)
    assert alone[0] == pytest.approx(1.1) and np.isnan(alone[1])
