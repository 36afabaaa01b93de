"""MCAP export read back with mcap + mcap-protobuf-support: every value is the log's."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from exportread import agent_arrays, angle_gap, read_mcap, yaw
from mcap.reader import make_reader

from smedirl.export import export_logs
from smedirl.sim import load_log

SIM_RUNS = {  # namespace -> log file below the folder (the documented naming rule)
    "expert/test_01_run0": "logs/expert/test-01_run0.npz",
    "orca/test_01_run0": "logs/orca/test-01_run0.npz",
}
PER_STEP = ("tf", "robot/pose", "human0/pose", "robot/odometry", "human0/odometry", "waypoint")


@pytest.fixture(scope="module")
def sim_mcap(sim_folder, tmp_path_factory):
    """The simulate folder exported to MCAP, read back."""
    out = tmp_path_factory.mktemp("mcap") / "sim.mcap"
    assert export_logs(sim_folder, "mcap", out) == 2
    return read_mcap(out)


def _stamp_ok(ns: int, t: float) -> bool:
    return ns == round(t * 1e9) and abs(ns / 1e9 - t) < 1e-9


def test_topics_are_one_namespace_per_run(sim_mcap):
    topics, metadata = sim_mcap
    static = ("map", "scene", "episode")
    expected = {f"/{ns}/{name}" for ns in SIM_RUNS for name in PER_STEP + static}
    assert set(topics) == expected  # no plan topics: these policies log none
    assert set(metadata) == {f"smedirl.run/{ns}" for ns in SIM_RUNS}


def test_poses_velocities_and_times_match_the_log(sim_folder, sim_mcap):
    topics, _ = sim_mcap
    for ns, file in SIM_RUNS.items():
        log = load_log(sim_folder / file)
        for name in PER_STEP:
            assert len(topics[f"/{ns}/{name}"]) == len(log.time)
        for agent, (position, velocity, heading) in agent_arrays(log).items():
            for i, (ns_time, pose) in enumerate(topics[f"/{ns}/{agent}/pose"]):
                assert _stamp_ok(ns_time, log.time[i]) and pose.frame_id == "map"
                assert (pose.pose.position.x, pose.pose.position.y) == tuple(position[i])
                assert angle_gap(yaw(pose.pose.orientation), heading[i]) < 1e-12
                assert pose.timestamp.seconds * 10**9 + pose.timestamp.nanos == ns_time
            for i, (_, odo) in enumerate(topics[f"/{ns}/{agent}/odometry"]):
                assert odo.body_frame_id == f"{ns}/{agent}" and odo.frame_id == "map"
                h = yaw(odo.pose.orientation)
                v = odo.linear_velocity  # in the body frame: turn it back into the world's
                world = (math.cos(h) * v.x - math.sin(h) * v.y, math.sin(h) * v.x + math.cos(h) * v.y)
                np.testing.assert_allclose(world, velocity[i], atol=1e-12)
        for i, (_, tf) in enumerate(topics[f"/{ns}/tf"]):
            frames = {t.child_frame_id: t for t in tf.transforms}
            assert set(frames) == {f"{ns}/robot", f"{ns}/human0"}
            assert all(t.parent_frame_id == "map" for t in tf.transforms)
            r, h = frames[f"{ns}/robot"].translation, frames[f"{ns}/human0"].translation
            assert (r.x, r.y, h.x, h.y) == (*log.robot_position[i], *log.human_position[i, 0])
        waypoints = [(p.pose.position.x, p.pose.position.y) for _, p in topics[f"/{ns}/waypoint"]]
        assert np.array_equal(waypoints, log.waypoint)


def test_map_scene_and_metadata(sim_folder, sim_mcap, scene):
    topics, metadata = sim_mcap
    ns, file = "orca/test_01_run0", SIM_RUNS["orca/test_01_run0"]
    log = load_log(sim_folder / file)
    ((t, grid),) = topics[f"/{ns}/map"]
    assert t == 0 and grid.column_count == scene.grid.cols and grid.cell_size.x == scene.grid.resolution
    assert (grid.pose.position.x, grid.pose.position.y) == (scene.grid.x0, scene.grid.y0)
    assert [f.name for f in grid.fields] == ["occupancy"] and grid.row_stride == scene.grid.cols
    cells = np.frombuffer(grid.data, np.uint8).reshape(scene.grid.shape)
    assert np.array_equal(cells == 100, scene.occupancy) and set(np.unique(cells)) == {0, 100}
    ((_, update),) = topics[f"/{ns}/scene"]
    entities = {e.id: e for e in update.entities}
    assert entities["robot"].frame_id == f"{ns}/robot" and entities["robot"].frame_locked
    assert entities["robot"].cylinders[0].size.x == 2 * log.meta["radii"]["robot"]
    assert set(entities) == {"robot", "human0", "robot_goal", "human0_goal"}
    assert entities["human0"].frame_id == f"{ns}/human0" and entities["human0"].frame_locked
    assert entities["human0_goal"].spheres[0].pose.position.x == log.meta["episode"]["humans"][0]["goal"][0]
    (start, start_log), (end, end_log) = topics[f"/{ns}/episode"]
    info = json.loads(start_log.message)
    assert (start, end) == (0, round(log.time[-1] * 1e9))
    assert info["episode"] == "test-01" and info["policy"] == "orca" and info["seed"] == 0 and info["humans"] == 1
    assert info["outcome"] == log.meta["outcome"] and log.status in end_log.message
    record = metadata[f"smedirl.run/{ns}"]
    assert json.loads(record["meta"]) == log.meta and json.loads(record["log"]) == file


def test_plans_and_rewards_match_the_log(irl_folder, irl_log_path, tmp_path):
    out = tmp_path / "irl.mcap"
    export_logs(irl_log_path, "mcap", out)
    topics, _ = read_mcap(out)
    log, ns = load_log(irl_log_path), "test_02_run0"  # the log's own name, a ROS name
    plans = log.plans
    assert plans is not None and len(plans.time) > 5
    lines, grids = topics[f"/{ns}/plan"], topics[f"/{ns}/reward"]
    assert [t for t, _ in lines] == [t for t, _ in grids] == [round(t * 1e9) for t in plans.time]
    for k, ((_, update), (_, grid)) in enumerate(zip(lines, grids)):
        (entity,) = update.entities
        assert entity.id == "plan" and entity.frame_id == "map"
        points = [(p.x, p.y) for p in entity.lines[0].points]
        assert np.array_equal(points, plans.path[k])
        assert grid.column_count == plans.grid.cols and grid.cell_stride == 4 and grid.fields[0].name == "reward"
        assert (grid.pose.position.x, grid.pose.position.y, grid.cell_size.y) == (
            plans.grid.x0,
            plans.grid.y0,
            plans.grid.resolution,
        )
        assert np.array_equal(np.frombuffer(grid.data, "<f4").reshape(plans.reward[k].shape), plans.reward[k])


def test_same_input_same_bytes(sim_folder, tmp_path):
    export_logs(sim_folder, "mcap", tmp_path / "a.mcap")
    export_logs(sim_folder, "mcap", tmp_path / "b.mcap")
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()


def test_runs_interleave_in_time_order_in_the_file(sim_folder, tmp_path):
    export_logs(sim_folder, "mcap", tmp_path / "x.mcap")
    with open(tmp_path / "x.mcap", "rb") as fh:
        times = [m.log_time for _, _, m in make_reader(fh).iter_messages(log_time_order=False)]
    assert times == sorted(times) and len(times) > 100  # as written: streaming readers need no index
