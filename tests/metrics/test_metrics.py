"""Metrics from hand-made logs, where every figure is known in advance."""

import math
from dataclasses import replace

import numpy as np
import pytest

from smedirl.metrics import episode_metrics, summarize
from smedirl.report import contact_table, method_table, summary_table
from smedirl.sim import SimConfig
from smedirl.sim.log import TrajectoryLog


def _log(robot, human, status="success", robot_time=None, human_time=None, solo=2.0, delay=0.0, goals=None):
    """A version 2 log of a hand-made run: `human` [S, 2] (one human) or [S, N, 2]; `human_time`,
    `solo` and `delay` a value for every human or a list with one per human; `goals` (the
    robot's, the human's or a list of the humans') default to the last positions."""
    robot, human = np.asarray(robot, float), np.asarray(human, float)
    human = human[:, None] if human.ndim == 2 else human
    n, k = len(robot), human.shape[1]
    rg, hg = goals if goals is not None else (robot[-1].tolist(), human[-1].tolist())
    hg = hg if np.ndim(hg) == 2 else [hg] * k
    each = lambda x: list(x) if isinstance(x, (list, tuple)) else [x] * k  # noqa: E731
    humans = [
        {"start": human[0, j].tolist(), "goal": list(hg[j]), "delay": d, "speed": 1.0}
        for j, d in zip(range(k), each(delay))
    ]
    meta = {
        "episode": {"id": "e", "robot": {"start": robot[0].tolist(), "goal": rg}, "humans": humans},
        "seed": 0,
        "run": 0,
        "scene": {"name": "doorway", "source": ""},
        "policy": "p",
        "human_model": ["orca"] * k,
        "config": SimConfig().__dict__,
        "radii": {"robot": 0.3, "human": 0.3},
        "outcome": {"status": status, "steps": n - 1, "duration": (n - 1) * 0.1},
        "robot_goal_time": robot_time,
        "human_goal_time": each(human_time),
        "human_solo_time": each(solo),
    }
    zeros = np.zeros((n, 2))
    return TrajectoryLog(
        np.arange(n) * 0.1, robot, zeros, np.zeros(n), human, np.zeros((n, k, 2)), np.zeros((n, k)), robot.copy(), meta
    )


def test_straight_walk_figures():
    t = np.arange(31) * 0.1
    robot = np.stack([t, np.zeros_like(t)], 1)  # 1 m/s along x for 3 s
    human = np.stack([t, np.full_like(t, 2.0)], 1)  # 2 m away, parallel
    m = episode_metrics(_log(robot, human, robot_time=3.0, human_time=3.5, solo=3.0))
    assert m.success and not m.collision and not m.deadlock_ever
    assert m.robot_path == pytest.approx(3.0)
    assert m.min_distance == pytest.approx(2.0 - 0.6)
    assert m.intrusion == 0.0
    assert m.human_delay == pytest.approx(0.5)
    assert m.robot_jerk == pytest.approx(0.0, abs=1e-6)


def test_intrusion_share_zone_times_and_min_distance():
    robot = np.zeros((10, 2))
    human = np.stack([np.linspace(2.0, 0.7, 10), np.zeros(10)], 1)
    m = episode_metrics(_log(robot, human))
    d = np.linspace(2.0, 0.7, 10) - 0.6
    assert m.intrusion == pytest.approx(np.mean(d < 0.45))
    assert m.intimate_time == pytest.approx(0.1 * np.sum(d < 0.45))
    assert m.personal_time == pytest.approx(0.1 * np.sum(d < 1.2))
    assert 0 < m.intimate_time < m.personal_time
    assert m.min_distance == pytest.approx(0.1)


def test_contact_below_ten_centimetres():
    robot = np.zeros((10, 2))
    human = np.stack([np.linspace(2.0, 0.69, 10), np.zeros(10)], 1)
    assert episode_metrics(_log(robot, human)).contact
    near = np.stack([np.linspace(2.0, 0.71, 10), np.zeros(10)], 1)
    assert not episode_metrics(_log(robot, near)).contact
    far = np.stack([np.linspace(2.0, 1.5, 10), np.zeros(10)], 1)
    m = episode_metrics(_log(robot, far))
    assert not m.contact and m.intimate_time == 0.0


def test_deadlock_ever_and_at_the_end():
    still = np.zeros((80, 2))
    human = np.full((80, 2), 0.8)
    away = ([5.0, 0.0], [-5.0, 0.0])
    m = episode_metrics(_log(still + [[-1, 0]], human + [[1, 0]], status="timeout", goals=away))
    assert m.deadlock_ever and m.deadlock_end and m.timeout and math.isnan(m.robot_time)
    # stuck for 6 s, then both walk away: ever, but not at the end
    moving = np.concatenate([np.zeros((60, 2)), np.stack([np.linspace(0, 3, 40), np.zeros(40)], 1)])
    m = episode_metrics(_log(moving + [[-1, 0]], moving[:, ::-1] + [[1, 0]], goals=away))
    assert m.deadlock_ever and not m.deadlock_end
    # standing still at the goal is no deadlock
    assert not episode_metrics(_log(still, human, status="timeout")).deadlock_ever
    # standing still while the human has not started yet is no deadlock
    m = episode_metrics(_log(still + [[-1, 0]], human + [[1, 0]], status="timeout", delay=20.0, goals=away))
    assert not m.deadlock_ever


def test_summary_rates_and_medians():
    t = np.arange(31) * 0.1
    ok = _log(np.stack([t, 0 * t], 1), np.stack([t, 0 * t + 2], 1), robot_time=3.0, human_time=3.0, solo=3.0)
    bad = _log(np.zeros((60, 2)), np.full((60, 2), 0.35), status="collision")
    ms = [episode_metrics(ok), episode_metrics(ok), episode_metrics(bad)]
    s = summarize(ms)["p"]
    assert s["runs"] == 3 and s["success_rate"] == pytest.approx(2 / 3)
    assert s["collision_rate"] == pytest.approx(1 / 3)
    assert s["robot_time"]["median"] == pytest.approx(3.0)
    assert s["contact_rate"] == pytest.approx(1 / 3)  # the colliding run overlaps the human
    assert s["intrusion"]["mean"] == pytest.approx(1 / 3)
    assert "| p | 3 | 67 % | 33 % | 33 % |" in summary_table(summarize(ms))


def test_plan_deviation_is_zero_when_followed_and_the_reach_when_blocked():
    t = np.arange(21) * 0.1
    robot = np.stack([t, np.zeros_like(t)], 1)  # 1 m/s east
    human = np.stack([t, np.full_like(t, 3.0)], 1)
    log = _log(robot, human)
    # waypoint in force during each step: exactly where the robot is 0.2 s later
    log.waypoint[1:] = np.stack([t[:-1] + 0.2, np.zeros(20)], 1)
    assert episode_metrics(log).plan_deviation == pytest.approx(0.0, abs=1e-9)
    still = _log(np.zeros((21, 2)), human)
    still.waypoint[:] = [5.0, 0.0]  # far ahead: the plan wanted the full 1.3 m/s x 0.2 s
    assert episode_metrics(still).plan_deviation == pytest.approx(0.26)


def test_contact_table_splits_the_conflicts_from_the_late_humans_and_names_the_episodes():
    t = np.arange(31) * 0.1
    base = episode_metrics(_log(np.stack([t, 0 * t], 1), np.stack([t, 0 * t + 2], 1), robot_time=3.0, human_time=3.0))
    runs = [("a", "c1", True, False), ("a", "c1", False, True), ("a", "f1", True, True), ("a", "f1", True, True)]
    runs += [("a", "u", True, True), ("b", "c1", True, False)]
    ms = [replace(base, policy=p, episode=e, success=ok, contact=touch) for p, e, ok, touch in runs]
    table = contact_table(ms, {"m": ["a", "b"]}, {"c1": True, "f1": False, "u": None})
    assert "| a | 50 % of 2 | 1 of 2 | 100 % of 2 | 2 of 2 | f1 (2), c1 (1), u (1) |" in table
    assert "| b | 100 % of 1 | 0 of 1 | - | - | none |" in table


def test_method_table_names_each_row_by_its_training_seed():
    t = np.arange(31) * 0.1
    base = episode_metrics(_log(np.stack([t, 0 * t], 1), np.stack([t, 0 * t + 2], 1), robot_time=3.0, human_time=3.0))
    ms = [replace(base, policy="p3", success=True), replace(base, policy="p4", success=False)]
    table = method_table(ms, {"s-medirl": ["p3", "p4"]}, range(3, 5))
    assert "| s-medirl | 3 | 100 % |" in table and "| s-medirl | 4 | 0 % |" in table
    assert "| s-medirl | 0 |" in method_table(ms, {"s-medirl": ["p3", "p4"]})  # no seeds given: 0, 1, ...
