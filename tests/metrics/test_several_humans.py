"""Metrics of runs with two and three humans, from hand-made logs where every figure is known,
and from simulated runs (the per-human rows against the run's row)."""

import math

import numpy as np
import pytest
from test_metrics import _log

from smedirl import motion_metrics as mm
from smedirl.agents import OrcaPolicy
from smedirl.episodes import Episode, Human
from smedirl.errors import InputError
from smedirl.metrics import episode_metrics, human_metrics, surface_gaps
from smedirl.scene import load_scene
from smedirl.sim import run_episode


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def _approach_and_stand():
    """The robot stands at the origin; human 0 walks from (2, 0) to (0.75, 0) in 10 steps (surface
    gap 1.4 -> 0.15 m), human 1 stands at (0, -1.5) (gap 0.9 m throughout)."""
    walker = np.stack([np.linspace(2.0, 0.75, 10), np.zeros(10)], 1)
    stander = np.tile([0.0, -1.5], (10, 1))
    return np.zeros((10, 2)), np.stack([walker, stander], 1)


def test_distance_terms_take_the_nearest_human_at_each_step():
    robot, humans = _approach_and_stand()
    m = episode_metrics(_log(robot, humans))
    near = np.minimum(np.linspace(2.0, 0.75, 10) - 0.6, 0.9)
    assert m.min_distance == pytest.approx(0.15) and not m.contact
    assert m.intimate_time == pytest.approx(0.1 * np.sum(near < 0.45))
    assert m.personal_time == pytest.approx(1.0)  # human 1 is inside 1.2 m at every step
    assert m.intrusion == pytest.approx(np.mean(near < 0.45))
    assert m.space_compliance == pytest.approx(np.mean(near >= 0.5))
    assert surface_gaps(_log(robot, humans))[:, 1] == pytest.approx(np.full(10, 0.9))


def test_times_are_the_last_arrival_and_the_largest_delay_paths_the_total():
    robot, humans = _approach_and_stand()
    m = episode_metrics(_log(robot, humans, robot_time=0.5, human_time=[3.0, 4.5], solo=[2.0, 4.0]))
    assert m.human_time == 4.5 and m.aggregated_time == 5.0
    assert m.human_delay == pytest.approx(1.0)  # human 0's 3.0 - 2.0, not 4.5 - 2.0
    assert m.human_path == pytest.approx(1.25)
    rows = human_metrics(_log(robot, humans, human_time=[3.0, 4.5], solo=[2.0, 4.0]))
    assert [h.human for h in rows] == [0, 1] and [h.human_time for h in rows] == [3.0, 4.5]
    assert [h.human_delay for h in rows] == pytest.approx([1.0, 0.5])
    assert [h.human_path for h in rows] == pytest.approx([1.25, 0.0])
    assert [h.min_distance for h in rows] == pytest.approx([0.15, 0.9])
    assert [h.human_model for h in rows] == ["orca", "orca"] and rows[1].first_through == ""


def test_a_human_that_never_arrives_leaves_the_times_nan():
    robot, humans = _approach_and_stand()
    m = episode_metrics(_log(robot, humans, status="timeout", human_time=[3.0, None], solo=[2.0, 4.0]))
    assert math.isnan(m.human_time) and math.isnan(m.human_delay) and math.isnan(m.aggregated_time)
    rows = human_metrics(_log(robot, humans, human_time=[3.0, None], solo=[2.0, 4.0]))
    assert rows[0].human_delay == pytest.approx(1.0) and math.isnan(rows[1].human_delay)


def test_time_to_collision_is_the_soonest_over_the_humans():
    """The robot heads east at 1 m/s; human 0 comes from 3 m ahead at 1 m/s (gap 2.4 m closed at
    2 m/s: 1.2 s), human 1 from 4 m behind at 5 m/s (3.4 m at 4 m/s: 0.85 s), the farther one."""
    robot = np.zeros((5, 2))
    humans = np.stack([np.tile([3.0, 0.0], (5, 1)), np.tile([-4.0, 0.0], (5, 1))], 1)
    log = _log(robot, humans)
    log.robot_velocity[:] = [1.0, 0.0]
    log.human_velocity[:, 0] = [-1.0, 0.0]
    log.human_velocity[:, 1] = [5.0, 0.0]
    assert episode_metrics(log).min_ttc == pytest.approx(0.85)
    log.human_velocity[:, 1] = [0.0, 0.0]  # human 1 stands: only human 0 closes in
    assert episode_metrics(log).min_ttc == pytest.approx(1.2)


def test_a_deadlock_needs_the_robot_and_one_walking_human_stuck():
    """80 steps: the robot stands face to face with human 0 (both away from their goals) while
    human 1 walks away east the whole run."""
    robot = np.tile([-1.0, 0.0], (80, 1))
    walker = np.stack([np.linspace(3.0, 4.0, 80), np.full(80, 2.0)], 1)
    humans = np.stack([np.tile([1.0, 0.0], (80, 1)), walker], 1)
    goals = ([5.0, 0.0], [[-5.0, 0.0], [4.0, 2.0]])
    m = episode_metrics(_log(robot, humans, status="timeout", goals=goals))
    assert m.deadlock_ever and m.deadlock_end and m.deadlocks == 1
    # human 0 has not started walking yet (delay 20 s), human 1 moves: no deadlock
    m = episode_metrics(_log(robot, humans, status="timeout", goals=goals, delay=[20.0, 0.0]))
    assert not m.deadlock_ever
    # human 0 stands at its goal, human 1 stands (not at its goal) too: the robot is stuck with human 1
    humans[:, 1] = [4.0, 2.0]
    stuck = episode_metrics(_log(robot, humans, status="timeout", goals=([5.0, 0.0], [[1.0, 0.0], [6.0, 2.0]])))
    assert stuck.deadlock_ever
    free = episode_metrics(_log(robot, humans, status="timeout", goals=([5.0, 0.0], [[1.0, 0.0], [4.0, 2.0]])))
    assert not free.deadlock_ever  # both humans at their goals


def _door_runs():
    """The robot stands 1 s at (-1, 0.3), then walks east through the door (wall line x = 0 at
    t = 2 s); human 0 goes west through it at 3.6 s, human 1 west through it at 0.9 s."""
    wait = np.tile([-1.0, 0.3], (11, 1))
    walk = np.stack([np.linspace(-1.0, 2.0, 31), np.full(31, 0.3)], 1)[1:]
    robot = np.concatenate([wait, walk])
    late = np.stack([np.linspace(2.0, 1.0, 41), np.full(41, -2.5)], 1)
    late[30:] = np.stack([np.linspace(0.5, -0.5, 11), np.zeros(11)], 1)
    early = np.stack([0.85 - 0.1 * np.arange(41), np.zeros(41)], 1)  # x < 0 from step 9
    return robot, np.stack([late, early], 1)


def test_the_run_yields_to_the_human_it_met_and_each_human_has_its_own_crossing(scene):
    robot, humans = _door_runs()
    goals = ([2.0, 0.3], [[-0.5, 0.0], [-3.15, 0.0]])
    m = episode_metrics(_log(robot, humans, goals=goals), scene)
    # human 1 crossed 1.1 s before the robot, human 0 1.6 s after: the robot met human 1
    assert m.first_through == "human" and m.human_crossing == pytest.approx(0.9)
    assert m.robot_crossing == pytest.approx(2.0) and m.wait_time == pytest.approx(1.0)
    rows = human_metrics(_log(robot, humans, goals=goals), scene)
    assert [h.first_through for h in rows] == ["robot", "human"]
    assert [h.human_crossing for h in rows] == pytest.approx([3.6, 0.9])
    assert [h.robot_crossing for h in rows] == pytest.approx([2.0, 2.0])
    alone = episode_metrics(_log(robot, humans[:, :1], goals=(goals[0], goals[1][0])), scene)
    assert alone.first_through == "robot" and alone.human_crossing == pytest.approx(3.6)


def test_without_a_shared_passage_the_first_one_anybody_crossed(scene):
    robot, humans = _door_runs()
    robot[:] = [-1.0, 0.3]  # never crosses
    humans[:, 0] = [2.0, -2.5]  # nor does human 0
    rc, hc = mm.met_crossing(scene, robot, humans, np.arange(41) * 0.1)
    assert math.isnan(rc) and hc == pytest.approx(0.9)
    assert mm.first_through(rc, hc) == "human" and mm.first_through(math.nan, math.nan) == ""


def test_a_version_1_episode_in_the_meta_gives_the_same_metrics():
    robot, humans = _approach_and_stand()
    v2 = _log(robot, humans[:, :1], human_time=3.0, solo=2.0, delay=0.5)
    v1 = _log(robot, humans[:, :1], human_time=3.0, solo=2.0, delay=0.5)
    v1.meta["episode"]["human"] = v1.meta["episode"].pop("humans")[0]
    assert repr(episode_metrics(v1)) == repr(episode_metrics(v2))  # repr: NaN equals NaN


def test_an_episode_with_other_humans_than_the_arrays_is_refused():
    robot, humans = _approach_and_stand()
    log = _log(robot, humans)
    log.meta["episode"]["humans"].pop()
    with pytest.raises(InputError, match="meta.episode.humans.*1 humans, but the log.s arrays have 2"):
        episode_metrics(log)


#: A free crossing of doorway that orca's robot finishes: one human against it, then a second
#: going its way and a third against it, later (each starts and goals in the open).
FIRST = Human([1.8, -0.1], [-1.6, -0.6], 5.4, 1.0)
CROWD = (FIRST, Human([-3.5, 3.0], [3.5, 3.0], 3.0, 1.1), Human([3.5, -3.0], [-3.5, -3.0], 12.0, 0.9))


@pytest.mark.parametrize("humans", [CROWD[:1], CROWD], ids=["one", "three"])
def test_simulated_runs_rows_per_human_agree_with_the_runs_row(scene, humans):
    episode = Episode("sim", [-1.9, 0.0], [2.5, 0.3], humans)
    log = run_episode(scene, episode, OrcaPolicy(), jitter=0.0)
    m, rows = episode_metrics(log, scene), human_metrics(log, scene)
    assert m.success and len(rows) == len(humans) and [h.human for h in rows] == list(range(len(humans)))
    assert m.min_distance == min(h.min_distance for h in rows)
    assert m.human_path == pytest.approx(sum(h.human_path for h in rows))
    assert m.human_time == max(h.human_time for h in rows)
    assert m.human_delay == max(h.human_delay for h in rows)
    if len(humans) == 1:  # one human: the row's columns are the run's
        for name in ("human_time", "human_delay", "human_path", "min_distance", "first_through", "robot_crossing"):
            assert getattr(rows[0], name) == getattr(m, name)
