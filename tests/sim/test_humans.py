"""The simulator with several humans: each with its own model, timing and goal; what the
policy observes; when a run ends; the logs (version 2, and version 1 files read as one human)."""

import io
import json

import numpy as np
import pytest

from smedirl.agents import ExpertPolicy
from smedirl.episodes import Episode, Human
from smedirl.errors import InputError
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation, load_log, run_episode, save_log
from smedirl.sim.log import ARRAYS
from standing import Stand

#: Three humans in the open room west of the door, the robot standing out of their way.
THREE = Episode(
    "three",
    [-2.0, 2.2],
    [-2.0, 2.2],
    (
        Human([-3.5, -1.5], [-1.0, -1.5], 0.0, 1.0),
        Human([-1.0, -0.5], [-3.5, -0.5], 0.5, 1.2, "social-force"),
        Human([-3.5, 0.5], [-1.0, 0.5], 1.0, 0.8, "invisible"),
    ),
)


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_every_human_walks_to_its_goal_by_its_own_model_and_timing(scene):
    log = run_episode(scene, THREE, Stand(), jitter=0)
    assert log.status == "success" and log.humans == 3
    assert log.human_position.shape == (len(log.time), 3, 2) and log.human_heading.shape == (len(log.time), 3)
    assert log.meta["human_model"] == ["orca", "social-force", "invisible"]
    arrivals = log.meta["human_goal_time"]
    assert all(np.linalg.norm(log.human_position[-1] - [h.goal for h in THREE.humans], axis=1) <= 0.2)
    for k, human in enumerate(THREE.humans):  # each stands (social force: is barely pushed) until its delay
        waiting = log.time < human.delay - 1e-9
        assert np.all(np.linalg.norm(log.human_position[waiting, k] - human.start, axis=1) < 0.05)
        assert human.delay + (2.5 - 0.2) / human.speed < arrivals[k] < human.delay + 2 * 2.5 / human.speed
    assert log.meta["outcome"]["duration"] == pytest.approx(max(arrivals))  # the last arrival ends it
    assert log.meta["human_solo_time"] == pytest.approx(arrivals)  # the robot was never in the way


def test_the_run_models_override_every_human(scene):
    log = run_episode(scene, THREE, Stand(), SimConfig(human_model="orca"), jitter=0)
    assert log.meta["human_model"] == ["orca"] * 3
    assert not np.array_equal(log.human_position, run_episode(scene, THREE, Stand(), jitter=0).human_position)


def test_the_policy_observes_every_human_and_the_expert_its_privileged_facts(scene):
    sim = Simulation(scene, THREE)
    for _ in range(3):
        sim.advance(tuple(THREE.robot_start))
    obs = sim.observation(privileged=True)
    assert obs.human_position.shape == (3, 2) and obs.human_history.shape == (sim.step_index + 1, 3, 2)
    assert np.array_equal(obs.human_position, sim.human_states[sim.step_index, :, :2])
    assert np.array_equal(obs.human_history[0], [h.start for h in THREE.humans])
    assert [p.start_time for p in obs.privileged] == [0.0, 0.5, 1.0]
    assert [p.speed for p in obs.privileged] == [1.0, 1.2, 0.8]
    assert sim.observation().privileged is None
    waiting = THREE.humans[2]  # sets off at 1.0 s: it faces its goal meanwhile
    assert sim.time < waiting.delay and np.array_equal(obs.human_velocity[2], [0.0, 0.0])
    d = np.asarray(waiting.goal) - np.asarray(waiting.start)
    assert obs.human_heading[2] == pytest.approx(np.arctan2(d[1], d[0]))
    walking = obs.human_velocity[0]
    assert obs.human_heading[0] == pytest.approx(np.arctan2(walking[1], walking[0]))


def test_the_robot_touching_any_human_is_a_collision(scene):
    """The second human ignores the robot standing in the door and walks into it."""
    ep = Episode(
        "bump",
        [0.7, 0.0],
        [0.7, 0.0],
        (Human([-3.5, -1.5], [-1.0, -1.5], 0.0, 1.0), Human([2.5, 0.0], [-2.5, 0.0], 0.0, 1.0, "invisible")),
    )
    log = run_episode(scene, ep, Stand(), jitter=0)
    gap = np.linalg.norm(log.human_position[-1, 1] - log.robot_position[-1]) - 0.6
    assert log.status == "collision" and gap < -0.05
    assert log.meta["human_goal_time"] == [None, None]


def test_success_waits_for_the_last_human(scene):
    ep = Episode(
        "late",
        [-2.0, 2.2],
        [-2.0, 2.2],
        (Human([-3.5, -1.5], [-1.0, -1.5], 0.0, 1.0), Human([-3.5, 0.5], [-1.0, 0.5], 30.0, 1.0)),
    )
    log = run_episode(scene, ep, Stand(), SimConfig(timeout=20), jitter=0)
    first, second = log.meta["human_goal_time"]
    assert log.status == "timeout" and 2.5 < first < 5.0 and second is None


def test_orca_humans_pass_each_other_head_on(scene):
    ep = Episode(
        "meet",
        [-2.0, 2.2],
        [-2.0, 2.2],
        (Human([-3.8, -0.5], [-0.8, -0.5], 0.0, 1.0), Human([-0.8, -0.5], [-3.8, -0.5], 0.0, 1.0)),
    )
    log = run_episode(scene, ep, Stand(), jitter=0)
    between = np.linalg.norm(log.human_position[:, 0] - log.human_position[:, 1], axis=1) - 0.6
    assert log.status == "success" and between.min() > -0.05


def test_the_expert_keeps_clear_of_two_humans_through_the_door(scene):
    ep = Episode(
        "two",
        [-2.5, 0.0],
        [2.5, 0.0],
        (Human([2.5, 0.8], [-2.5, 0.8], 0.0, 1.0), Human([2.8, -0.6], [-2.5, -0.8], 1.0, 1.0)),
        True,
    )
    log = run_episode(scene, ep, ExpertPolicy(), jitter=0)
    gap = np.linalg.norm(log.human_position - log.robot_position[:, None], axis=2) - 0.6
    assert log.status == "success" and gap.min() > 0.3


def test_logs_round_trip_and_version_1_files_load_as_one_human(scene, tmp_path):
    log = run_episode(scene, THREE, Stand(), jitter=0)
    save_log(log, tmp_path / "three.npz")
    back = load_log(tmp_path / "three.npz")
    assert back.meta == log.meta and np.array_equal(back.human_position, log.human_position)
    one = run_episode(scene, Episode("one", [-2.0, 2.2], [-2.0, 2.2], THREE.humans[:1]), Stand(), jitter=0)
    arrays = {name: getattr(one, name)[:, 0] if name.startswith("human") else getattr(one, name) for name in ARRAYS}
    meta = dict(one.meta) | {k: one.meta[k][0] for k in ("human_model", "human_goal_time", "human_solo_time")}
    meta["episode"] = {k: v for k, v in one.meta["episode"].items() if k != "humans"} | {
        "human": one.meta["episode"]["humans"][0]
    }
    buffer = io.BytesIO()
    np.savez(
        buffer, format=np.array("smedirl-trajectory"), version=np.array(1), meta=np.array(json.dumps(meta)), **arrays
    )
    (tmp_path / "v1.npz").write_bytes(buffer.getvalue())
    old = load_log(tmp_path / "v1.npz")
    assert old.meta == one.meta and np.array_equal(old.human_position, one.human_position) and old.humans == 1
    meta["human_goal_time"] = [1.0, 2.0]  # a list in a version 1 log: wrapped, then one too many
    arrays["human_position"] = arrays["human_position"][:, None]
    buffer = io.BytesIO()
    np.savez(
        buffer, format=np.array("smedirl-trajectory"), version=np.array(1), meta=np.array(json.dumps(meta)), **arrays
    )
    (tmp_path / "bad.npz").write_bytes(buffer.getvalue())
    with pytest.raises(InputError, match="field 'human_position': expected 2 axes in a version 1 log") as err:
        load_log(tmp_path / "bad.npz")
    assert str(tmp_path / "bad.npz") in str(err.value)


def test_a_human_meta_list_of_the_wrong_length_is_one_error(scene, tmp_path):
    log = run_episode(scene, THREE, Stand(), SimConfig(timeout=1), jitter=0)
    path = tmp_path / "run.npz"
    save_log(log, path)
    with np.load(path) as data:
        files = {k: data[k] for k in data.files}
    meta = json.loads(str(files["meta"]))
    meta["human_solo_time"] = meta["human_solo_time"][:2]
    files["meta"] = np.array(json.dumps(meta))
    np.savez(path, **files)
    with pytest.raises(InputError, match=r"field 'meta.human_solo_time': expected one entry per human \(3\)"):
        load_log(path)
