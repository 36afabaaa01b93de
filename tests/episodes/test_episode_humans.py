"""Episodes with several humans: the version 2 suite format, version 1 files, their errors,
the per-run jitter and the random crowd distribution."""

import math

import numpy as np
import pytest

from smedirl.cli import main
from smedirl.episodes import (
    MAX_HUMANS,
    Episode,
    EpisodeDistribution,
    Human,
    builtin_suite_path,
    episode_from_dict,
    jittered,
    load_suite,
    run_rng,
    sample_episode,
    write_suite,
)
from smedirl.errors import InputError
from smedirl.scene import load_scene
from smedirl.sim import human_solo_times

CROWD = Episode(
    "crowd",
    [-2.5, 0.0],
    [2.5, 0.0],
    (
        Human([2.5, 0.8], [-2.5, 0.8], 0.5, 1.1, "social-force"),
        Human([2.5, -0.8], [-2.5, -0.8], 1.5, 0.9),
        Human([-2.5, 1.2], [2.5, -0.4], 0.0, 1.0, "invisible"),
    ),
    True,
)


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_a_crowd_round_trips_through_a_version_2_file(scene, tmp_path):
    path = tmp_path / "crowd.yaml"
    write_suite(path, scene, [CROWD])
    assert "version: 2" in path.read_text() and "humans:" in path.read_text()
    (back,) = load_suite(path, scene)
    assert back.to_dict() == CROWD.to_dict()
    assert [h.model for h in back.humans] == ["social-force", None, "invisible"]
    assert back.human_models() == ("social-force", "orca", "invisible")
    assert back.human_models("orca") == ("orca",) * 3  # --human-model overrides every human


def test_version_1_files_still_load_as_one_human(scene):
    text = builtin_suite_path("doorway", "test").read_text()
    assert "version: 1" in text and "humans:" not in text
    for ep in load_suite("test", scene):
        assert len(ep.humans) == 1 and ep.humans[0].model is None


def test_a_log_meta_episode_of_either_version_is_read():
    one = {"id": "a", "robot": {"start": [0, 0], "goal": [1, 0]}, "human": {"start": [2, 0], "goal": [0, 1]}}
    one["human"] |= {"speed": 1.0}
    assert episode_from_dict(one, "meta").humans[0].goal.tolist() == [0.0, 1.0]
    assert episode_from_dict(CROWD.to_dict(), "meta").to_dict() == CROWD.to_dict()


@pytest.mark.parametrize(
    "change, field, match",
    [
        (("model: invisible", "model: zombie"), "episodes[0].humans[2].model", "unknown human model 'zombie'"),
        (("model: invisible", "model: 3"), "episodes[0].humans[2].model", "expected a string"),
        (("speed: 0.9", "speed: 0"), "episodes[0].humans[1].speed", "must be positive"),
        (("speed: 0.9", "speed: 0.9\n    mood: calm"), "episodes[0].humans[1].mood", "unknown field"),
        (("start: [2.5, -0.8]", "start: [-0.35, 1.5]"), "episodes[0].humans[1].start", "obstacle"),
        (("start: [-2.5, 1.2]", "start: [-2.6, 0.3]"), "episodes[0].humans[2].start", "overlaps robot"),
        (("humans:", "human:"), "episodes[0].humans", "missing"),  # version 2 needs the list
        (("version: 2", "version: 1"), "episodes[0].human", "missing"),  # version 1 needs the mapping
        (("version: 2", "version: 3"), "version", "unsupported version"),
    ],
)
def test_bad_crowd_files_name_the_field(scene, tmp_path, change, field, match):
    path = tmp_path / "crowd.yaml"
    write_suite(path, scene, [CROWD])
    text = path.read_text()
    assert change[0] in text, change
    path.write_text(text.replace(*change, 1))
    with pytest.raises(InputError, match=match) as err:
        load_suite(path, scene)
    assert err.value.field == field and str(path) in str(err.value)


def test_more_than_the_most_humans_is_refused(scene, tmp_path):
    path = tmp_path / "crowd.yaml"
    write_suite(path, scene, [CROWD])
    lines = path.read_text().splitlines(keepends=True)
    start = next(k for k, line in enumerate(lines) if line.strip() == "humans:") + 1
    human = lines[start : start + 4]  # one human: start, goal, delay, speed
    path.write_text("".join(lines[:start] + human * (MAX_HUMANS + 1)))
    with pytest.raises(InputError, match=f"at most {MAX_HUMANS} entries") as err:
        load_suite(path, scene)
    assert err.value.field == "episodes[0].humans"
    with pytest.raises(ValueError, match="1 to 4 humans"):
        Episode("none", [0, 0], [1, 0], ())


def test_every_human_gets_its_own_jitter_and_one_human_draws_as_before(scene):
    a = jittered(CROWD, scene, run_rng(0, 1, CROWD.id))
    assert len({h.speed for h in a.humans}) == 3 and all(h.model == c.model for h, c in zip(a.humans, CROWD.humans))
    for h, c in zip(a.humans, CROWD.humans):
        assert np.linalg.norm(h.start - c.start) <= 0.05 and abs(h.delay - c.delay) <= 0.3 and h.speed != c.speed
    # the draws of one human come in the order the one-human simulator used: speed, delay, robot, human
    one = Episode("one", [-2.5, 0.0], [2.5, 0.0], (Human([2.5, 0.8], [-2.5, 0.8], 0.5, 1.1),))
    b, rng = jittered(one, scene, run_rng(0, 1, "one")), run_rng(0, 1, "one")
    speed = 1.1 * float(np.clip(1 + 0.05 * rng.standard_normal(), 0.8, 1.2))
    delay = max(0.0, 0.5 + 0.3 * rng.uniform(-1, 1))
    assert (b.humans[0].speed, b.humans[0].delay) == (speed, delay)


def test_crowds_are_drawn_with_between_min_and_max_humans(scene):
    rng = np.random.default_rng(3)
    dist = EpisodeDistribution(humans=(2, 4))
    counts = set()
    for k in range(12):
        ep = sample_episode(scene, rng, f"c{k}", conflict=True, dist=dist)
        counts.add(len(ep.humans))
        assert all(0.0 <= h.delay for h in ep.humans[1:])
    assert counts == {2, 3, 4}
    same = [sample_episode(scene, np.random.default_rng(9), "x", True, dist=dist).to_dict() for _ in range(2)]
    assert same[0] == same[1]
    for bad in [(0, 2), (3, 2), (1, 5), (1.0, 2)]:
        with pytest.raises(InputError, match="1 <= MIN <= MAX <= 4"):
            EpisodeDistribution(humans=bad)


def test_a_refused_draw_is_drawn_again(scene):
    seen = []

    def accept(ep):
        seen.append(ep)
        return len(seen) >= 3

    ep = sample_episode(scene, np.random.default_rng(4), "x", True, accept=accept)
    assert len(seen) == 3 and ep is seen[-1] and seen[0].to_dict() != seen[2].to_dict()


def test_smedirl_episodes_draws_crowds_whose_humans_all_arrive(scene, tmp_path):
    out = tmp_path / "crowd.yaml"
    assert main(["episodes", "--count", "3", "--seed", "11", "--humans", "2,3", "--out", str(out)]) == 0
    crowd = load_suite(out, scene)
    assert all(2 <= len(ep.humans) <= 3 for ep in crowd)
    assert all(math.isfinite(t) for ep in crowd for t in human_solo_times(scene, ep))
    assert main(["episodes", "--count", "3", "--seed", "11", "--humans", "2.5,3", "--out", str(out)]) == 2
