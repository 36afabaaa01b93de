"""Several humans in the export, read back with the writers' libraries: each human has its own
topics and frame (`humanK`), and every value is the log's, in a folder of a two-human and a
one-human run."""

from __future__ import annotations

import json

import numpy as np
import pytest
from exportread import agent_arrays, read_bag, read_mcap
from test_export_rosbag import PER_RUN

from smedirl.export import export_logs
from smedirl.sim import load_log

PAIR_NS, ONE_NS = "orca/pair_run0", "orca/test_02_run0"


@pytest.fixture(scope="module")
def logs(pair_folder):
    """The folder's logs by namespace."""
    return {
        PAIR_NS: load_log(pair_folder / "logs/orca/pair_run0.npz"),
        ONE_NS: load_log(pair_folder / "logs/orca/test-02_run0.npz"),
    }


def test_the_logs_have_two_and_one_humans(logs):
    assert (logs[PAIR_NS].humans, logs[ONE_NS].humans) == (2, 1)
    walked = np.linalg.norm(logs[PAIR_NS].human_position[-1] - logs[PAIR_NS].human_position[0], axis=1)
    assert np.all(walked > 1.0)  # both humans move: their topics are not constant


def test_mcap_has_each_humans_topics_and_values(pair_folder, logs, tmp_path):
    assert export_logs(pair_folder, "mcap", tmp_path / "pair.mcap") == 2
    topics, metadata = read_mcap(tmp_path / "pair.mcap")
    per_agent = ("pose", "odometry")
    for ns, log in logs.items():
        agents = ["robot", *(f"human{k}" for k in range(log.humans))]
        mine = {t for t in topics if t.startswith(f"/{ns}/")}
        assert mine == {f"/{ns}/{a}/{k}" for a in agents for k in per_agent} | {
            f"/{ns}/{k}" for k in ("tf", "waypoint", "map", "scene", "episode")
        }
        for agent, (position, _, _) in agent_arrays(log).items():
            poses = [(m.pose.position.x, m.pose.position.y) for _, m in topics[f"/{ns}/{agent}/pose"]]
            assert np.array_equal(poses, position), agent
            odometry = [(m.pose.position.x, m.pose.position.y) for _, m in topics[f"/{ns}/{agent}/odometry"]]
            assert np.array_equal(odometry, position) and {
                m.body_frame_id for _, m in topics[f"/{ns}/{agent}/odometry"]
            } == {f"{ns}/{agent}"}
        for i, (_, tf) in enumerate(topics[f"/{ns}/tf"]):
            frames = {t.child_frame_id: (t.translation.x, t.translation.y) for t in tf.transforms}
            assert frames == {f"{ns}/{a}": tuple(p[i]) for a, (p, _, _) in agent_arrays(log).items()}
        ((_, update),) = topics[f"/{ns}/scene"]
        entities = {e.id: e for e in update.entities}
        assert set(entities) == {*agents, *(f"{a}_goal" for a in agents)}
        episode = log.meta["episode"]
        for k, human in enumerate(episode["humans"]):
            goal = entities[f"human{k}_goal"].spheres[0].pose.position
            assert (goal.x, goal.y) == tuple(human["goal"]) and entities[f"human{k}"].frame_id == f"{ns}/human{k}"
        assert json.loads(metadata[f"smedirl.run/{ns}"]["humans"]) == log.humans
    ((_, update),) = topics[f"/{PAIR_NS}/scene"]
    colors = {e.id: e.cylinders[0].color for e in update.entities if e.cylinders}
    assert colors["human0"] != colors["human1"]  # each human its own colour


def test_rosbag_has_each_humans_topics_and_values(pair_folder, logs, tmp_path):
    assert export_logs(pair_folder, "rosbag2", tmp_path / "bag") == 2
    topics, types, custom = read_bag(tmp_path / "bag")
    expected = {f"/{ONE_NS}/{name}": kind for name, kind in PER_RUN.items()}
    pair = {name.replace("human0", "human1"): kind for name, kind in PER_RUN.items()}
    expected |= {f"/{PAIR_NS}/{name}": kind for name, kind in (PER_RUN | pair).items()}
    assert types == expected | {"/tf": "tf2_msgs/msg/TFMessage"}
    assert {ns: run["humans"] for ns, run in json.loads(custom["smedirl.runs"]).items()} == {PAIR_NS: 2, ONE_NS: 1}
    for ns, log in logs.items():
        for agent, (position, velocity, _) in agent_arrays(log).items():
            poses = topics[f"/{ns}/{agent}/pose"]
            assert np.array_equal([(m.pose.position.x, m.pose.position.y) for _, m in poses], position), agent
            twists = topics[f"/{ns}/{agent}/velocity"]
            assert np.array_equal([(m.twist.linear.x, m.twist.linear.y) for _, m in twists], velocity), agent
        mine = [m for _, m in topics["/tf"] if m.transforms[0].child_frame_id.startswith(f"{ns}/")]
        assert len(mine) == len(log.time)
        for i, m in enumerate(mine):
            frames = {x.child_frame_id: (x.transform.translation.x, x.transform.translation.y) for x in m.transforms}
            assert frames == {f"{ns}/{a}": tuple(p[i]) for a, (p, _, _) in agent_arrays(log).items()}
