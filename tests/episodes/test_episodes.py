"""Episode files, shipped suites, validation, jitter and the random-episode distribution."""

import numpy as np
import pytest

from smedirl.episodes import (
    Episode,
    EpisodeDistribution,
    Human,
    jittered,
    load_suite,
    run_rng,
    sample_episode,
    validate_episode,
    write_suite,
)
from smedirl.errors import InputError
from smedirl.scene import load_scene, path_field


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_shipped_suites_mirror_the_paper(scene):
    """The paper's train/val/test sizes, and the larger val-like `tune` and `sel` (selection) suites,
    none sharing an episode."""
    suites = {name: load_suite(name, scene) for name in ("train", "val", "test", "tune", "sel")}
    assert [len(s) for s in suites.values()] == [7, 10, 13, 40, 40]
    assert sum(e.conflict for e in suites["test"]) == 10
    assert sum(e.conflict for e in suites["val"]) >= 6
    for name in ("tune", "sel"):
        assert sum(e.conflict for e in suites[name]) == 32  # val's share of conflicts, 4x its size
    starts = [tuple(e.robot_start) for s in suites.values() for e in s]
    assert len(set(starts)) == len(starts)  # no episode repeated across suites


def test_conflict_episodes_meet_at_the_door(scene):
    """Conflicts: the human reaches the door at about the robot's time; non-conflicts much later."""
    door = scene.door.center
    for ep in load_suite("test", scene):
        tr = path_field(scene, 0.3, door).distance_at(ep.robot_start) / 1.3
        th = ep.humans[0].delay + path_field(scene, 0.3, door).distance_at(ep.humans[0].start) / ep.humans[0].speed
        assert scene.door.side(ep.robot_start) != scene.door.side(ep.humans[0].start)
        if ep.conflict:
            assert -0.3 < th - tr < 0.6
        else:
            assert th - tr > 3.5


def test_run_jitter_is_seeded_and_small(scene):
    ep = load_suite("test", scene)[0]
    a = jittered(ep, scene, run_rng(0, 1, ep.id))
    b = jittered(ep, scene, run_rng(0, 1, ep.id))
    c = jittered(ep, scene, run_rng(0, 2, ep.id))
    assert np.array_equal(a.robot_start, b.robot_start) and a.humans[0].delay == b.humans[0].delay
    assert not np.array_equal(a.humans[0].start, c.humans[0].start)
    assert np.linalg.norm(a.humans[0].start - ep.humans[0].start) <= 0.05
    assert abs(a.humans[0].delay - ep.humans[0].delay) <= 0.3
    assert jittered(ep, scene, run_rng(0, 1, ep.id), scale=0) is ep


def _episode(human_start=(2.5, 0.8), human_goal=(-2.5, 0.8), **kw):
    """A one-human episode on the doorway, with the fields given changed."""
    base = dict(id="x", robot_start=[-2.5, 0.0], robot_goal=[2.5, 0.0], humans=(Human(human_start, human_goal),))
    base.update(kw)
    return Episode(**base)


@pytest.mark.parametrize(
    "kw, field",
    [
        (dict(robot_start=[-9.0, 0.0]), "robot.start"),  # outside the world
        (dict(robot_goal=[0.0, 2.0]), "robot.goal"),  # inside the wall
        (dict(human_start=[-0.35, 1.5]), "humans[0].start"),  # inside the bookshelf
        (dict(human_start=[-2.2, 0.2]), "humans[0].start"),  # overlapping the robot
        (
            dict(humans=(Human([2.5, 0.8], [-2.5, 0.8]), Human([2.6, -0.8], [0.0, 2.0]))),
            "humans[1].goal",
        ),  # in the wall
        (
            dict(humans=(Human([2.5, 0.8], [-2.5, 0.8]), Human([2.7, 1.0], [-2.5, -0.8]))),
            "humans[1].start",
        ),  # on human 0
    ],
)
def test_impossible_episodes_are_rejected(scene, kw, field):
    with pytest.raises(InputError) as err:
        validate_episode(_episode(**kw), scene, "suite.yaml", "episodes[0]")
    assert err.value.field == f"episodes[0].{field}"


def test_unreachable_goal_is_rejected(tmp_path):
    (tmp_path / "closed.yaml").write_text(
        "format: smedirl-scene\nversion: 1\nname: closed\nresolution: 0.1\n"
        "bounds: [-3, 3, -3, 3]\nrobot_radius: 0.3\nhuman_radius: 0.3\n"
        "door: {center: [-2, 0], width: 1.0, wall_direction: [0, 1]}\nobstacles:\n"
        "  - {name: wall, polygon: [[-0.1, -3], [0.1, -3], [0.1, 3], [-0.1, 3]]}\n"
    )
    closed = load_scene(tmp_path / "closed.yaml")
    ep = _episode(robot_start=[-2, 0], robot_goal=[2, 0], human_start=[2, 1], human_goal=[-2, 1])
    with pytest.raises(InputError, match="unreachable") as err:
        validate_episode(ep, closed)
    assert err.value.field == "robot.goal"


def test_suite_file_errors(scene, tmp_path):
    good = [_episode(id="a"), _episode(id="b", human_start=[2.5, -0.6], human_goal=[-2.5, -0.6])]
    path = tmp_path / "suite.yaml"
    write_suite(path, scene, good)
    assert [e.id for e in load_suite(path, scene)] == ["a", "b"]
    text = path.read_text()
    for change, field in [
        (("speed: 1.0", "speed: -1.0"), "episodes[0].humans[0].speed"),
        (("delay: 0.0", "delay: soon"), "episodes[0].humans[0].delay"),
        (("id: b", "id: a"), "episodes.id"),
        (("goal: [2.5, 0.0]", "gaol: [2.5, 0.0]"), "episodes[0].robot.goal"),
    ]:
        path.write_text(text.replace(*change, 1))
        with pytest.raises(InputError) as err:
            load_suite(path, scene)
        assert err.value.field == field, change


def test_sampled_episodes_are_valid_and_seeded(scene):
    a = [sample_episode(scene, np.random.default_rng(5), f"r{k}", True) for k in range(3)]
    b = [sample_episode(scene, np.random.default_rng(5), f"r{k}", True) for k in range(3)]
    for x, y in zip(a, b):
        assert np.array_equal(x.robot_start, y.robot_start) and x.humans[0].delay == y.humans[0].delay
        validate_episode(x, scene)


def test_suite_ids_and_scene_are_checked(scene, tmp_path):
    path = tmp_path / "suite.yaml"
    write_suite(path, scene, [_episode(id="a"), _episode(id="b", human_start=[2.5, -0.6], human_goal=[-2.5, -0.6])])
    text = path.read_text()
    for change, field, match in [
        (("scene: doorway", "scene: other"), "scene", "not 'doorway'"),
        (("id: b", "id: A_"), "episodes.id", "name the same log"),  # safe_name, ignoring case
        (("id: b", "id: ../b"), "episodes[1].id", "letters, digits"),
        (("id: b", "id: " + "b" * 65), "episodes[1].id", "1-64"),
        (("id: b", "id: 7"), "episodes[1].id", "expected a string"),
        (("speed: 1.0", "speed: 1.0e+300"), "episodes[0].humans[0].speed", "<= 10"),
        (("delay: 0.0", "delay: 1.0e+9"), "episodes[0].humans[0].delay", "<= 3600"),
        (("- id: a", "- id: a\n  id: c"), None, "duplicate key 'id'"),
    ]:
        path.write_text(text.replace(*change, 1))
        with pytest.raises(InputError, match=match) as err:
            load_suite(path, scene)
        assert err.value.field == field and "\n" not in str(err.value), change


def test_write_suite_refuses_what_load_suite_would_reject(scene, tmp_path):
    with pytest.raises(InputError, match="same log"):
        write_suite(tmp_path / "s.yaml", scene, [_episode(id="x"), _episode(id="X")])
    assert not (tmp_path / "s.yaml").exists()


def test_sampling_gives_up_on_a_scene_without_room(tmp_path):
    (tmp_path / "tight.yaml").write_text(
        "format: smedirl-scene\nversion: 1\nname: tight\nresolution: 0.1\n"
        "bounds: [-1, 1, -1, 1]\nrobot_radius: 0.3\nhuman_radius: 0.3\n"
        "door: {center: [0, 0], width: 1.0, wall_direction: [0, 1]}\nobstacles:\n"
        "  - {name: post, polygon: [[0.9, 0.9], [1, 0.9], [1, 1]]}\n"
    )
    tight = load_scene(tmp_path / "tight.yaml")
    with pytest.raises(InputError, match=r"no valid conflict crossing of 1 human\(s\) in 10000 random draws") as err:
        sample_episode(tight, np.random.default_rng(0), "x", True)
    assert err.value.source == str(tmp_path / "tight.yaml")


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(start_lateral=float("nan")), "start_lateral"),
        (dict(start_along=(2.0, 1.0)), "start_along"),
        (dict(start_along=(-3.0, 1.0)), "start_along"),  # would put both agents on one side
        (dict(human_speed=(0.0, 1.0)), "human_speed"),
        (dict(margin=-1.0), "margin"),
    ],
)
def test_bad_episode_distribution_is_named(change, field):
    with pytest.raises(InputError) as err:
        EpisodeDistribution(**change)
    assert err.value.field == field
    EpisodeDistribution(conflict_lag=(-1.0, -0.5))  # lags may be negative


def test_a_zero_lateral_spread_samples(scene):
    dist = EpisodeDistribution(start_lateral=-0.0, goal_lateral=0)  # -0.0: numpy's uniform refused (0, -0)
    ep = sample_episode(scene, np.random.default_rng(1), "x", True, dist=dist)
    assert abs(float(np.dot(ep.robot_start - scene.door.center, scene.door.wall_direction))) < 1e-9
