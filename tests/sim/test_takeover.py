"""Another policy taking over mid-run: the learner's prefix is kept, then the other drives."""

import numpy as np
import pytest

from smedirl.agents import ExpertPolicy, OrcaPolicy
from smedirl.episodes import load_suite
from smedirl.scene import load_scene
from smedirl.sim import Takeover, run_episode


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_takeover_keeps_the_prefix_and_then_follows_the_expert(scene):
    ep = load_suite("test", scene)[0]
    plain = run_episode(scene, ep, OrcaPolicy(), seed=0, run=0)
    calls = []
    took = run_episode(
        scene,
        ep,
        OrcaPolicy(),
        seed=0,
        run=0,
        takeover=Takeover(ExpertPolicy(), 1.0),
        watch=lambda obs, policy, waypoint: calls.append((obs.time, policy.name)),
    )
    assert took.meta["takeover"] == {"policy": "expert", "time": 1.0}
    assert "takeover" not in plain.meta
    k = 10  # the 1.0 s prefix (0.1 s steps) is the same run
    assert np.array_equal(took.robot_position[: k + 1], plain.robot_position[: k + 1])
    assert not np.array_equal(took.waypoint, plain.waypoint)
    assert {name for t, name in calls if t < 1.0 - 1e-9} == {"orca"}
    assert {name for t, name in calls if t >= 1.0 - 1e-9} == {"expert"}
    assert np.allclose(np.diff([t for t, _ in calls]), 0.2)
