"""rosbag2 export read back with rosbags' reader and typestore: every value is the log's."""

from __future__ import annotations

import json

import numpy as np
import pytest
from exportread import agent_arrays, angle_gap, read_bag, yaw
from test_export_mcap import SIM_RUNS

from smedirl.export import export_logs
from smedirl.sim import load_log

PER_RUN = {
    "map": "nav_msgs/msg/OccupancyGrid",
    "episode": "std_msgs/msg/String",
    "robot/pose": "geometry_msgs/msg/PoseStamped",
    "human0/pose": "geometry_msgs/msg/PoseStamped",
    "robot/velocity": "geometry_msgs/msg/TwistStamped",
    "human0/velocity": "geometry_msgs/msg/TwistStamped",
    "waypoint": "geometry_msgs/msg/PointStamped",
}
PLAN_TOPICS = {
    "plan": "nav_msgs/msg/Path",
    "reward": "nav_msgs/msg/OccupancyGrid",
    "reward/values": "std_msgs/msg/Float32MultiArray",
}


@pytest.fixture(scope="module")
def sim_bag(sim_folder, tmp_path_factory):
    """The simulate folder exported to rosbag2, read back."""
    out = tmp_path_factory.mktemp("bag") / "sim_bag"
    assert export_logs(sim_folder, "rosbag2", out) == 2
    assert sorted(p.name for p in out.iterdir()) == ["metadata.yaml", "sim_bag.db3"]
    return read_bag(out)


def _ns(header) -> int:
    return header.stamp.sec * 10**9 + header.stamp.nanosec


def test_topics_and_types(sim_bag):
    topics, types, custom = sim_bag
    expected = {f"/{ns}/{name}": kind for ns in SIM_RUNS for name, kind in PER_RUN.items()}
    assert types == expected | {"/tf": "tf2_msgs/msg/TFMessage"}
    runs = json.loads(custom["smedirl.runs"])
    assert sorted(runs) == sorted(SIM_RUNS) and runs["orca/test_01_run0"]["log"] == SIM_RUNS["orca/test_01_run0"]


def test_poses_velocities_transforms_and_times_match_the_log(sim_folder, sim_bag):
    topics, _, _ = sim_bag
    logs = {ns: load_log(sim_folder / file) for ns, file in SIM_RUNS.items()}
    for ns, log in logs.items():
        stamps = [round(t * 1e9) for t in log.time]
        for agent, (position, velocity, heading) in agent_arrays(log).items():
            poses, twists = topics[f"/{ns}/{agent}/pose"], topics[f"/{ns}/{agent}/velocity"]
            assert [t for t, _ in poses] == [_ns(m.header) for _, m in poses] == stamps
            assert [t for t, _ in twists] == stamps
            assert np.array_equal([(m.pose.position.x, m.pose.position.y) for _, m in poses], position)
            assert max(angle_gap(yaw(m.pose.orientation), h) for (_, m), h in zip(poses, heading)) < 1e-12
            assert np.array_equal([(m.twist.linear.x, m.twist.linear.y) for _, m in twists], velocity)
            assert all(m.header.frame_id == "map" for _, m in poses + twists)
        waypoints = np.array([(m.point.x, m.point.y) for _, m in topics[f"/{ns}/waypoint"]])
        assert np.array_equal(waypoints, log.waypoint)
    tf = topics["/tf"]
    assert len(tf) == sum(len(log.time) for log in logs.values())
    for ns, log in logs.items():
        mine = [(t, m) for t, m in tf if m.transforms[0].child_frame_id.startswith(f"{ns}/")]
        assert [t for t, _ in mine] == [round(t * 1e9) for t in log.time]
        for (_, m), robot, human in zip(mine, log.robot_position, log.human_position):
            frames = {x.child_frame_id: x.transform.translation for x in m.transforms}
            assert (frames[f"{ns}/robot"].x, frames[f"{ns}/robot"].y) == tuple(robot)
            assert (frames[f"{ns}/human0"].x, frames[f"{ns}/human0"].y) == tuple(human[0])
            assert {x.header.frame_id for x in m.transforms} == {"map"}


def test_map_and_episode(sim_folder, sim_bag, scene):
    topics, _, _ = sim_bag
    ns = "expert/test_01_run0"
    ((t, grid),) = topics[f"/{ns}/map"]
    info = grid.info
    assert t == 0 and (info.width, info.height) == (scene.grid.cols, scene.grid.rows)
    assert (info.origin.position.x, info.origin.position.y) == (scene.grid.x0, scene.grid.y0)
    assert info.resolution == pytest.approx(scene.grid.resolution)  # float32 in the message
    assert np.array_equal(grid.data.reshape(scene.grid.shape), np.where(scene.occupancy, 100, 0))
    ((_, text),) = topics[f"/{ns}/episode"]
    doc = json.loads(text.data)
    log = load_log(sim_folder / SIM_RUNS[ns])
    assert doc["meta"] == log.meta and doc["policy"] == "expert" and doc["outcome"]["status"] == log.status


def test_plans_and_rewards(irl_log_path, tmp_path):
    out = tmp_path / "irl_bag"
    export_logs(irl_log_path, "rosbag2", out)
    topics, types, _ = read_bag(out)
    plans, ns = load_log(irl_log_path).plans, "test_02_run0"
    assert plans is not None
    assert {k: types[f"/{ns}/{k}"] for k in PLAN_TOPICS} == PLAN_TOPICS
    stamps = [round(t * 1e9) for t in plans.time]
    for name in PLAN_TOPICS:
        assert [t for t, _ in topics[f"/{ns}/{name}"]] == stamps
    for k, ((_, path), (_, scaled), (_, values)) in enumerate(zip(*(topics[f"/{ns}/{name}"] for name in PLAN_TOPICS))):
        assert np.array_equal([(p.pose.position.x, p.pose.position.y) for p in path.poses], plans.path[k])
        reward = plans.reward[k]
        assert [(d.label, d.size) for d in values.layout.dim] == [("rows", reward.shape[0]), ("cols", reward.shape[1])]
        assert np.array_equal(values.data.reshape(reward.shape), reward)
        cells = scaled.data.reshape(reward.shape)
        assert cells.flat[reward.argmax()] == 100 and cells.flat[reward.argmin()] == 0
        assert (scaled.info.origin.position.x, scaled.info.origin.position.y) == (plans.grid.x0, plans.grid.y0)


def test_same_input_same_bytes(sim_folder, tmp_path):
    for name in ("a", "b"):
        export_logs(sim_folder, "rosbag2", tmp_path / name / "bag")
    for file in ("metadata.yaml", "bag.db3"):
        assert (tmp_path / "a" / "bag" / file).read_bytes() == (tmp_path / "b" / "bag" / file).read_bytes()
