"""The simulator: determinism, baselines on known cases, human model, collisions, logs."""

import numpy as np
import pytest

from smedirl.agents import OrcaBackoffPolicy, OrcaPolicy
from smedirl.episodes import Episode, Human, load_suite
from smedirl.errors import InputError
from smedirl.metrics import episode_metrics
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation, WaypointReplay, load_log, run_episode, save_log
from smedirl.sim.rvo import AgentParams, RVOWorld
from standing import Stand

HEAD_ON = Episode("head-on", [-2.5, 0.0], [2.5, 0.0], (Human([2.5, 0.0], [-2.5, 0.0], 0.0, 1.0),))
FREE = Episode("free", [-2.5, 1.0], [2.5, 0.5], (Human([2.5, -0.6], [-2.5, -0.6], 6.0, 1.0),))


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def _same(a, b):
    return (
        all(np.array_equal(getattr(a, k), getattr(b, k)) for k in ("robot_position", "human_position", "waypoint"))
        and a.meta == b.meta
    )


def test_same_seed_same_log_different_seed_different_log(scene):
    ep = load_suite("test", scene)[0]
    a = run_episode(scene, ep, OrcaPolicy(), seed=3, run=1)
    b = run_episode(scene, ep, OrcaPolicy(), seed=3, run=1)
    c = run_episode(scene, ep, OrcaPolicy(), seed=3, run=2)
    assert _same(a, b)
    assert not np.array_equal(a.human_position[:20], c.human_position[:20])


def test_orca_succeeds_without_conflict(scene):
    m = episode_metrics(run_episode(scene, FREE, OrcaPolicy(), jitter=0))
    assert m.success and not m.deadlock_ever
    assert m.robot_time < 6.0 and m.human_delay <= 0.3


def test_orca_deadlocks_head_on_and_backoff_resolves_it(scene):
    orca = episode_metrics(run_episode(scene, HEAD_ON, OrcaPolicy(), jitter=0))
    assert orca.status == "timeout" and orca.deadlock_ever and orca.deadlock_end
    backoff = episode_metrics(run_episode(scene, HEAD_ON, OrcaBackoffPolicy(), jitter=0))
    assert backoff.success and backoff.deadlock_ever and not backoff.deadlock_end
    assert backoff.min_distance > -0.05


def test_human_never_gives_ground(scene):
    """Against its preferred direction (towards the west) the human never moves east."""
    log = run_episode(scene, HEAD_ON, OrcaPolicy(), SimConfig(timeout=20), jitter=0)
    assert np.all(np.diff(log.human_position[:, 0, 0]) <= 1e-6)


def test_invisible_human_walks_into_the_robot(scene):
    """A human that ignores the robot collides with a robot standing in its way."""

    ep = Episode("block", [0.7, 0.0], [2.5, 0.0], (Human([2.5, 0.0], [-2.5, 0.0], 0.0, 1.0),))
    log = run_episode(scene, ep, Stand(), SimConfig(human_model="invisible"), jitter=0)
    m = episode_metrics(log)
    assert m.collision and m.min_distance < -0.05


def test_policy_waypoint_at_own_position_holds_still(scene):
    sim = Simulation(scene, FREE, SimConfig())
    start = tuple(FREE.robot_start)
    for _ in range(10):
        sim.advance(start)
    assert np.linalg.norm(sim.robot_states[sim.step_index, 0:2] - FREE.robot_start) < 1e-6


def test_log_round_trip_and_errors(scene, tmp_path):
    log = run_episode(scene, FREE, OrcaPolicy(), jitter=0)
    path = tmp_path / "run.npz"
    save_log(log, path)
    back = load_log(path)
    assert _same(log, back) and back.status == "success"
    assert list(tmp_path.iterdir()) == [path]  # nothing but the log
    np.savez(tmp_path / "bad.npz", format=np.array("smedirl-trajectory"), version=np.array(1))
    with pytest.raises(InputError, match="field 'meta'"):
        load_log(tmp_path / "bad.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(InputError, match="junk.npz"):
        load_log(tmp_path / "junk.npz")


def test_log_records_the_documented_fields(scene):
    log = run_episode(scene, FREE, OrcaPolicy(), seed=4, run=2)
    assert log.meta["seed"] == 4 and log.meta["run"] == 2 and log.meta["policy"] == "orca"
    assert log.meta["outcome"]["status"] == "success"
    assert np.allclose(np.diff(log.time), 0.1)
    moving = np.linalg.norm(log.robot_velocity, axis=1) > 0.5
    heading = np.arctan2(log.robot_velocity[moving, 1], log.robot_velocity[moving, 0])
    assert np.allclose(log.robot_heading[moving], heading)


def test_rvo_wrapper_guards_indices():
    world = RVOWorld(0.1, [])
    i = world.add_agent((0, 0), AgentParams(0.3, 1.0))
    world.set_pref_velocity(i, 1.0, 0.0)
    world.step()
    assert world.state(i)[0] == pytest.approx(0.1)
    with pytest.raises(Exception, match="out of range"):
        world.state(5)


def test_the_robots_safety_layer_stops_it_closing_in_on_a_human(scene):
    """Driven straight at a standing human, the robot comes within contact without the safety
    layer; with it, it never moves towards the human once within its gap (the human, stepping
    aside, may)."""
    ep = Episode("at-human", [-2.5, 1.0], [2.5, 1.0], (Human([-1.0, 1.0], [2.5, -1.0], 60.0, 1.0),))
    drive = WaypointReplay("at-human", [(-1.0, 1.0)] * 50)
    gaps = {}
    for gap in (0.0, 0.3):
        log = run_episode(scene, ep, drive, SimConfig(timeout=10.0, robot_stop_gap=gap), jitter=0)
        gaps[gap] = episode_metrics(log).min_distance
        robot, human = log.robot_position, log.human_position[:, 0]
        away = human[:-1] - robot[:-1]
        near = np.linalg.norm(away, axis=1) - scene.robot_radius - scene.human_radius < 0.3
        closing = np.einsum("ij,ij->i", np.diff(robot, axis=0), away)
        assert (closing[near] > 1e-6).any() == (gap == 0)
    assert gaps[0.0] < 0.10 and gaps[0.3] > 0.29
