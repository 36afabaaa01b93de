"""Hostile episode suites (ids, numbers, missing fields, duplicate keys, bytes) and episode
distributions: one error, or episodes that are valid for the scene."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from fuzzkit import assert_one_error, byte_mutations, fuzz, junk, numbers, only_touching
from hypothesis import event, given
from hypothesis import strategies as st

from smedirl.episodes import (
    HUMAN_MODELS,
    MAX_DELAY,
    MAX_HUMAN_SPEED,
    MAX_HUMANS,
    EpisodeDistribution,
    load_suite,
    sample_episode,
    validate_episode,
)
from smedirl.errors import InputError
from smedirl.fields import is_identifier, safe_name
from smedirl.scene import load_scene

SCENE = load_scene("doorway")
SHIPPED = [e.to_dict() for e in load_suite("test", SCENE)]
ids = st.one_of(
    st.from_regex(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,70}", fullmatch=True),
    st.sampled_from([e["id"] for e in SHIPPED] + ["TEST-01", "test-01_", "a/b", "..", "", " x", "x\n"]),
    st.text(max_size=20),
    junk,
)
point = st.one_of(st.lists(st.floats(-6, 6), min_size=2, max_size=2), st.lists(numbers, min_size=2, max_size=2), junk)


@st.composite
def episode(draw) -> dict:
    """A shipped episode with 0 to 5 humans (copies of shipped ones, some with a model), some
    fields replaced, nudged or removed."""
    ep = draw(st.sampled_from(SHIPPED))
    humans = [dict(draw(st.sampled_from(SHIPPED))["humans"][0]) for _ in range(draw(st.integers(0, 5)))]
    for h in humans:
        if draw(st.integers(0, 3)) == 0:
            h["model"] = draw(st.one_of(st.sampled_from(["orca", "invisible", "social-force", "zombie"]), junk))
    ep = {
        "id": ep["id"],
        "robot": dict(ep["robot"]),
        "humans": [dict(ep["humans"][0]), *humans][: draw(st.integers(0, 6))],
        **({"conflict": ep["conflict"]} if "conflict" in ep else {}),
    }
    for _ in range(draw(st.integers(0, 2))):
        where = draw(st.sampled_from(["id", "robot", "humans", "conflict", "extra"]))
        agent = ep["robot"] if where == "robot" else draw(st.sampled_from(ep["humans"] or [{}]))
        if where == "id":
            ep["id"] = draw(ids)
        elif where in ("robot", "humans"):
            key = draw(st.sampled_from(["start", "goal", "delay", "speed", "gaol"]))
            if draw(st.integers(0, 4)) == 0:
                agent.pop(key, None)
            elif key in ("delay", "speed"):
                agent[key] = draw(st.one_of(numbers, st.floats(0, 5000), junk))
            else:
                nudge = draw(st.floats(-0.5, 0.5))
                base = agent.get(key, [0.0, 0.0])
                base = base if isinstance(base, list) and len(base) == 2 else [0.0, 0.0]
                agent[key] = draw(st.one_of(st.just([base[0] + nudge, base[1] - nudge]), point))
        else:
            ep[where] = draw(junk)
    return ep


@st.composite
def suites(draw) -> dict:
    """A suite of hostile episodes; now and then a top-level field replaced or removed."""
    doc = {"format": "smedirl-episodes", "version": 2, "scene": "doorway"}
    doc["episodes"] = draw(st.lists(episode(), min_size=1, max_size=6))
    if draw(st.integers(0, 3)) == 0:
        key = draw(st.sampled_from(["format", "version", "scene", "episodes", "extra"]))
        doc[key] = draw(st.one_of(st.just("other"), junk))
    return doc


def load_or_error(path):
    """load_suite(path, SCENE): valid episodes, or one InputError naming the file."""
    try:
        episodes = load_suite(path, SCENE)
    except InputError as err:
        assert_one_error(err, path)
        event(f"rejected: {err.field}")
        return None
    event("accepted")
    names = {safe_name(e.id).lower() for e in episodes}
    assert len(names) == len(episodes) and all(is_identifier(e.id) for e in episodes)
    for e in episodes:
        validate_episode(e, SCENE)
        assert 1 <= len(e.humans) <= MAX_HUMANS and all(m in HUMAN_MODELS for m in e.human_models())
        assert all(0 <= h.delay <= MAX_DELAY and 0 < h.speed <= MAX_HUMAN_SPEED for h in e.humans)
    return episodes


@fuzz(200)
@given(doc=suites())
def test_structured_suite(tmp_path, doc):
    path = tmp_path / "suite.yaml"
    path.write_text(yaml.safe_dump(doc))
    with only_touching(tmp_path):
        episodes = load_or_error(path)
    assert episodes is None or doc["scene"] == "doorway"


@fuzz(150)
@given(
    data=byte_mutations(
        yaml.safe_dump(
            {"format": "smedirl-episodes", "version": 2, "scene": "doorway", "episodes": SHIPPED[:3]}
        ).encode()
    )
)
def test_mutated_suite_bytes(tmp_path, data):
    path = tmp_path / "suite.yaml"
    path.write_bytes(data)
    with only_touching(tmp_path):
        load_or_error(path)


distribution_fields = st.fixed_dictionaries(
    {},
    optional={
        "start_along": st.tuples(numbers, numbers),
        "start_lateral": numbers,
        "human_speed": st.one_of(st.tuples(numbers, numbers), junk),
        "conflict_lag": st.tuples(numbers, numbers),
        "margin": st.one_of(numbers, junk),
        "humans": st.one_of(st.tuples(st.integers(-1, 6), st.integers(-1, 6)), junk),
        "goal_gap": st.one_of(numbers, junk),
    },
)


@fuzz(100)
@given(fields=distribution_fields, conflict=st.booleans())
def test_episode_distribution_and_sampling(fields, conflict):
    """Any distribution either fails to build (naming its field) or yields a valid episode or one
    error about the scene, within the draw cap (no hang)."""
    try:
        dist = EpisodeDistribution(**fields)
    except InputError as err:
        assert err.source is None and err.field in fields and "\n" not in str(err)
        return
    try:
        ep = sample_episode(SCENE, np.random.default_rng(0), "x", conflict, dist=dist)
    except InputError as err:
        assert_one_error(err, SCENE.source)
        return
    validate_episode(ep, SCENE)
    assert dist.humans[0] <= len(ep.humans) <= dist.humans[1]
    assert all(0 <= h.delay <= MAX_DELAY for h in ep.humans)


def test_duplicate_keys_and_colliding_ids_are_never_accepted(tmp_path):
    path = tmp_path / "suite.yaml"
    two = [dict(SHIPPED[0]), dict(SHIPPED[1], id=SHIPPED[0]["id"].upper() + "_")]
    path.write_text(yaml.safe_dump({"format": "smedirl-episodes", "version": 2, "scene": "doorway", "episodes": two}))
    with pytest.raises(InputError, match="name the same log"):
        load_suite(path, SCENE)
    path.write_text("format: smedirl-episodes\nversion: 1\nversion: 1\nscene: doorway\nepisodes: []\n")
    with pytest.raises(InputError, match="duplicate key 'version'"):
        load_suite(path, SCENE)
