"""IRL windows per passage and lookout: which window a frame plans in, and every user of it
(features, dataset, the IRL policy and its logged plans, the viewer's reward maps)."""

from dataclasses import replace

import numpy as np
import pytest
import torch

from smedirl.agents import ExpertPolicy
from smedirl.agents.irl import DeployConfig, IRLPolicy
from smedirl.dataset import DatasetOptions, demo_samples
from smedirl.episodes import load_suite
from smedirl.features import Channel, FeatureSet, _free_regions, irl_free, rasterize, window_goal
from smedirl.irl.inference import RewardModel
from smedirl.irl.net import RewardNet, RewardNetConfig, fuse_for_inference
from smedirl.scene import load_scene, path_field
from smedirl.sim import SimConfig, Simulation, load_log, run_episode, save_log
from smedirl.web.replay import reward_payload


@pytest.fixture(scope="module")
def office():
    return load_scene("office")


@pytest.fixture(scope="module")
def crossing(office):
    """The expert's run of office train-01: through the south4 door, then the north3 door."""
    episode = load_suite("train", office)[0]
    return episode, run_episode(office, episode, ExpertPolicy(), seed=0)


def _index(scene, position):
    w = scene.window_at(position)
    return None if w is None else scene.windows.index(w)


def test_each_passage_has_a_window_and_a_frame_gets_the_nearest_holding_it(office):
    assert len(office.windows) == len(office.passages) == 7 and office.window == office.windows[0]
    for passage, w in zip(office.passages, office.windows):
        assert np.allclose(w.to_world(np.array([w.rows // 2, w.cols // 2])), passage.center + 0.05)
        assert office.window_at(passage.center) == w
    point = np.array([5.0, 6.4])  # on the south wall, between the south1 and south2 doors
    holding = [k for k, w in enumerate(office.windows) if w.contains(w.to_cell(point))]
    assert holding == [0, 1, 4]  # 2.45 m, 2.50 m and 2.23 m from their doors' centres
    assert office.window_at(point) == office.windows[4]
    assert office.window_at(point - [1.0, 0.0]) == office.windows[0]
    assert office.window_at(np.array([10.0, 1.0])) is None  # far from every door
    doorway = load_scene("doorway")
    assert doorway.windows == (doorway.window,) and doorway.window_at(np.array([2.9, -2.9])) == doorway.window
    assert doorway.window_at(np.array([3.1, 0.0])) is None


def test_lookouts_add_windows_after_the_passages_and_are_no_passages():
    corner = load_scene("corner")
    assert [p.name for p in corner.passages] == ["corner"]
    assert [k.name for k in corner.lookouts] == ["west_mouth", "north_mouth"] and len(corner.windows) == 3
    for center, w in zip(corner.window_centers, corner.windows):
        assert np.allclose(w.to_world(np.array([w.rows // 2, w.cols // 2])), center + 0.05)
    assert _index(corner, np.array([-4.8, 0.0])) == 1  # the west room, outside the corner's window
    assert _index(corner, np.array([0.0, 4.5])) == 2  # the north room
    assert _index(corner, np.array([-1.4, 0.0])) == 0  # nearer the corner (1.4 m) than the mouth (1.6 m)
    assert _index(corner, np.array([-1.6, 0.0])) == 1


def test_features_are_drawn_on_the_window_asked_for(office, crossing):
    _, log = crossing
    t = len(log.time) // 2
    goal = np.asarray(log.meta["episode"]["robot"]["goal"])
    stacks = [
        rasterize(office, log.robot_position[: t + 1], log.human_position[: t + 1], goal, log.dt, FeatureSet.SOCIAL, w)
        for w in office.windows
    ]
    past = FeatureSet.SOCIAL.channels.index(Channel.ROBOT_PAST)
    for w, stack in zip(office.windows, stacks):
        cells = w.to_cell(log.robot_position[: t + 1])
        inside = w.contains(cells)
        expected = np.zeros(w.shape, np.float32)
        expected[cells[inside, 0], cells[inside, 1]] = 1.0
        assert np.array_equal(stack[past], expected)  # the robot's trail where it crossed this window
    assert np.array_equal(
        stacks[0],
        rasterize(office, log.robot_position[: t + 1], log.human_position[: t + 1], goal, log.dt, FeatureSet.SOCIAL),
    )
    assert not np.array_equal(irl_free(office, office.windows[3]), irl_free(office, office.windows[6]))


def test_a_demo_through_two_doors_gives_samples_on_both_windows(office, crossing):
    _, log = crossing
    samples = demo_samples(office, log, 0, DatasetOptions(features="social"))
    frames = samples["frame"].numpy()
    assert np.all(np.diff(frames) > 0)  # in order, each frame once
    windows = [office.window_at(log.robot_position[t]) for t in frames]
    assert {office.windows.index(w) for w in windows} == {3, 6}
    for k, (t, w) in enumerate(zip(frames, windows)):
        assert torch.equal(samples["free"][k], torch.from_numpy(irl_free(office, w)))
        start = w.to_cell(log.robot_position[t])
        assert samples["paths"][k, 0, 0].tolist() == start.tolist()  # the target starts at its robot's cell


def test_the_policy_plans_in_each_window_it_passes_and_logs_where(office, crossing, tmp_path):
    episode, _ = crossing
    net = fuse_for_inference(RewardNet(RewardNetConfig(in_channels=9), generator=torch.Generator().manual_seed(0)))
    policy = IRLPolicy(RewardModel(net, FeatureSet.SOCIAL, 10), sample=True, deploy=DeployConfig(log_plans=1))
    sim = Simulation(office, episode, SimConfig())
    expert = ExpertPolicy()
    task = sim.task()
    expert.reset(task)
    policy.reset(task)
    seen = []
    while not sim.done:  # the expert drives; the learner replans beside it at every period
        obs = sim.observation(True)
        policy.act(obs)
        seen.append(_index(office, obs.robot_position) if policy.window is not None else None)
        sim.advance(expert.act(obs))
    plans = policy.logged_plans()
    assert plans is not None and plans.origin is not None and len(plans.origin) == len(plans.time)
    origins = {tuple(o) for o in plans.origin}
    assert origins == {(office.windows[k].x0, office.windows[k].y0) for k in (3, 6)}
    for k in range(len(plans.time)):
        g = plans.grid_at(k)
        first = g.to_cell(plans.path[k, 0])
        assert g.contains(first) and irl_free(office, g)[first[0], first[1]]  # each plan in its own window
    log = run_episode(office, episode, ExpertPolicy(), seed=0)
    log = type(log)(**{**log.__dict__, "plans": plans})
    save_log(log, tmp_path / "run.npz")
    back = load_log(tmp_path / "run.npz").plans
    assert np.array_equal(back.origin, plans.origin) and back.grid == plans.grid
    last = reward_payload(log, len(plans.time) - 1)
    assert (last["x0"], last["y0"]) == (plans.grid_at(len(plans.time) - 1).x0, plans.grid_at(len(plans.time) - 1).y0)


def _goal_channel(scene, episode):
    """The ROBOT_GOAL channel of an episode's first moment, on the scene's (only) window."""
    frame = rasterize(scene, episode.robot_start[None], episode.humans[0].start[None, None], episode.robot_goal, 0.1)
    return frame[FeatureSet.PAPER.channels.index(Channel.ROBOT_GOAL)]


def test_a_goal_outside_the_window_is_shown_at_the_windows_exit_toward_it():
    hallway = load_scene("hallway")
    w = hallway.window
    episode = load_suite("val", hallway)[0]  # from the west room to the east room
    assert not w.contains(w.to_cell(episode.robot_goal))
    exit_point = window_goal(hallway, w, episode.robot_goal, episode.robot_start)
    cell = w.to_cell(exit_point)
    assert cell[1] == w.cols - 1 and irl_free(hallway, w)[cell[0], cell[1]]  # the east edge, in the corridor
    distance = hallway.window_view(path_field(hallway, hallway.robot_radius, episode.robot_goal).distance, np.inf, w)
    assert distance[cell[0], cell[1]] == np.where(irl_free(hallway, w), distance, np.inf).min()
    goal = _goal_channel(hallway, episode)
    rows, cols = np.nonzero(goal)
    assert goal[cell[0], cell[1]] == 1.0 and np.all(np.hypot(rows - cell[0], cols - cell[1]) <= 2.5)
    doorway = load_scene("doorway")  # a goal in the window: the goal itself, its disk as before
    episode = load_suite("val", doorway)[0]
    assert np.array_equal(
        window_goal(doorway, doorway.window, episode.robot_goal, episode.robot_start), episode.robot_goal
    )
    i, j = doorway.window.to_cell(episode.robot_goal)
    assert _goal_channel(doorway, episode)[i, j] == 1.0


def test_the_policy_takes_the_shortest_path_from_the_windows_exit():
    hallway = replace(load_scene("hallway"), lookouts=())  # the waist's window alone
    net = fuse_for_inference(RewardNet(RewardNetConfig(in_channels=9), generator=torch.Generator().manual_seed(0)))
    episode = load_suite("val", hallway)[0]
    exit_point = window_goal(hallway, hallway.window, episode.robot_goal, episode.robot_start)
    for start, plans in ((exit_point - [0.1, 0.0], False), (exit_point - [1.0, 0.0], True)):
        policy = IRLPolicy(RewardModel(net, FeatureSet.SOCIAL, 10))
        sim = Simulation(hallway, replace(episode, robot_start=start), SimConfig())
        policy.reset(sim.task())
        obs = sim.observation(True)
        waypoint = policy.act(obs)
        assert (policy.plan is not None) == plans
        if not plans:
            assert waypoint == policy.fallback.waypoint(*obs.robot_position)


def test_the_exit_is_one_the_robot_reaches_inside_the_window(office):
    episode = load_suite("test", office)[8]  # from the south1 room to the south2 room
    w = office.windows[0]  # the south1 door's, which also holds a corner of the south2 room
    robot = np.array([2.8, 6.8])  # just out of the south1 door
    assert office.window_at(robot) == w and not w.contains(w.to_cell(episode.robot_goal))
    regions = _free_regions(office, w)
    exit_cell = w.to_cell(window_goal(office, w, episode.robot_goal, robot))
    assert regions[exit_cell[0], exit_cell[1]] == regions[tuple(w.to_cell(robot))]
    assert exit_cell[1] == w.cols - 1  # the corridor's east end, toward the south2 door
    distance = office.window_view(path_field(office, office.robot_radius, episode.robot_goal).distance, np.inf, w)
    nearest = np.unravel_index(np.argmin(np.where(regions > 0, distance, np.inf)), distance.shape)
    assert regions[nearest] != regions[exit_cell[0], exit_cell[1]]  # the nearest free cell lies beyond a wall
