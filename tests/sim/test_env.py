"""The Gymnasium env: API conformance with every human model and with several humans, seeded
determinism, termination, observation contents (the humans' rows padded to the env's most),
rendering, vector envs and Stable-Baselines3 training through its id."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from smedirl.episodes import Episode, Human
from smedirl.scene import load_scene
from smedirl.sim import HUMAN_MODELS, SimConfig
from smedirl.sim.core import POSITION, VELOCITY
from smedirl.sim.env import ENV_ID, DoorCrossingEnv, register_env  # importing it registers the env
from smedirl.viz import HUMAN_COLOR, ROBOT_COLOR
from smedirl.viz.animate import HUMAN_COLORS

#: The robot crosses first and parks out of the way; the human starts 8 s later.
FREE = Episode("free", [-3.5, -0.8], [3.5, 0.8], (Human([3.5, -1.0], [-3.5, 0.8], 8.0, 1.0),), False)
HEAD_ON = Episode("head-on", [-2.5, 0.0], [2.5, 0.0], (Human([2.5, 0.0], [-2.5, 0.0], 0.0, 1.0),), True)
#: Two humans cross against the robot, one through the door at once, one later from the north east.
PAIR = Episode(
    "pair",
    [-3.5, -0.8],
    [3.5, 0.8],
    (Human([3.5, -1.0], [-3.5, 0.8], 0.0, 1.0), Human([3.5, 2.5], [-3.0, -1.5], 1.0, 1.1)),
)
#: Three humans, the third walking south on the robot's side of the wall.
TRIO = Episode("trio", [-3.5, -0.8], [3.5, 0.8], (*PAIR.humans, Human([-1.0, 3.0], [-1.0, -3.0], 0.5, 0.9)))
#: The only checker warning tolerated: waypoints are metres, not a normalised [-1, 1] box.
ADVISORY = "recommend using a symmetric and normalized space"


@pytest.fixture(scope="module")
def scene():
    """The shipped doorway scene, shared so its derived maps are computed once."""
    return load_scene("doorway")


def make(scene, **kwargs) -> gym.Env:
    """The env through Gymnasium's registry, on the two test episodes."""
    kwargs = {"scene": scene, "episodes": [FREE, HEAD_ON], "config": SimConfig(timeout=40.0), **kwargs}
    return gym.make(ENV_ID, **kwargs)


@pytest.mark.parametrize("human_model", HUMAN_MODELS)
def test_env_checker_passes(scene, human_model):
    env = make(scene, config=SimConfig(timeout=40.0, human_model=human_model), render_mode="rgb_array")
    _check(env)


def _check(env) -> None:
    """Gymnasium's checker passes with only the advisory warning."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    messages = [str(w.message) for w in caught]
    assert all(ADVISORY in m for m in messages), messages


def test_registration_is_idempotent():
    register_env()
    register_env()
    assert gym.registry[ENV_ID].entry_point == "smedirl.sim.env:DoorCrossingEnv"


def rollout(env, seed: int, waypoints: np.ndarray):
    """Reset with `seed`, step the waypoints: (positions, rewards, last info)."""
    obs, info = env.reset(seed=seed)
    trace = [obs["robot_position"], *obs["human_position"]]
    rewards = []
    for w in waypoints:
        obs, reward, terminated, truncated, info = env.step(w)
        trace += [obs["robot_position"], *obs["human_position"]]
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(trace), np.array(rewards), info


def test_same_seed_same_trajectory(scene):
    env = make(scene)
    waypoints = np.random.default_rng(3).uniform([-4, -3], [4, 3], (40, 2)).astype(np.float32)
    a = rollout(env, 11, waypoints)
    b = rollout(env, 11, waypoints)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert a[2] == b[2]
    starts = {tuple(env.reset(seed=s)[0]["human_position"].ravel()) for s in range(6)}
    assert len(starts) > 1  # other seeds jitter the starts (or pick the other episode)


def test_episode_index_and_jitter(scene):
    env = make(scene, jitter=0.0)
    obs, info = env.reset(seed=0, options={"episode_index": 1})
    assert info["episode_id"] == "head-on"
    np.testing.assert_allclose(obs["robot_position"], HEAD_ON.robot_start)
    with pytest.raises(ValueError, match="episode_index"):
        env.reset(options={"episode_index": 2})


def test_heading_for_the_goal_succeeds_on_a_free_episode(scene):
    env = make(scene)
    obs, info = env.reset(seed=5, options={"episode_index": 0})
    start_distance = info["distance_to_goal"]
    total, steps = 0.0, 0
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(obs["robot_goal"])
        total += reward
        steps += 1
    assert terminated and not truncated
    assert info["status"] == "success" and info["robot_goal_time"] < info["human_goal_time"]
    assert steps * 0.2 == pytest.approx(info["time"])
    # the shaping telescopes: -0.2 s per step plus the distance covered along the path
    assert total == pytest.approx(-0.2 * steps + start_distance - info["distance_to_goal"])
    with pytest.raises(RuntimeError, match="reset"):
        env.step(obs["robot_goal"])


def test_standing_still_times_out(scene):
    env = make(scene, config=SimConfig(timeout=3.0), jitter=0.0)
    obs, _ = env.reset(seed=0, options={"episode_index": 0})
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(obs["robot_position"])
        done = terminated or truncated
    assert truncated and not terminated and info["status"] == "timeout"
    assert obs["time"][0] == pytest.approx(3.0)


def test_window_maps_show_the_door(scene):
    env = DoorCrossingEnv(scene, [FREE])
    obs, _ = env.reset(seed=0)
    n = scene.window_cells
    assert obs["free"].shape == obs["costmap"].shape == (n, n) and obs["rgb"].shape == (n, n, 3)
    # the window is centred on the door at (0, 0): cell (row, col) centre = (-3 + 0.1 col + 0.05, ...)
    door, wall = (n // 2, n // 2), (n // 2 + 20, n // 2)  # (0.05, 0.05) and (0.05, 2.05)
    assert obs["free"][door] == 1.0 and obs["free"][wall] == 0.0
    assert obs["costmap"][wall] == 1.0 and obs["costmap"][door] < 1.0
    np.testing.assert_allclose(obs["rgb"][wall], [0.30, 0.30, 0.32], atol=1e-6)
    np.testing.assert_allclose(obs["rgb"][door], scene.floor_color, atol=1e-6)


def test_trajectory_log_of_a_run(scene):
    env = DoorCrossingEnv(scene, [FREE], SimConfig(timeout=2.0))
    env.reset(seed=4)
    for _ in range(3):
        env.step(np.array(FREE.robot_goal, np.float32))
    log = env.trajectory_log("scripted")
    assert len(log.time) == 7 and log.meta["policy"] == "scripted" and log.meta["seed"] == 4
    np.testing.assert_allclose(log.waypoint[-1], FREE.robot_goal, atol=1e-6)


def pixel(frame: np.ndarray, scene, point) -> np.ndarray:
    """The frame's pixel at a world point (the drawing fills the frame)."""
    xmin, xmax, ymin, ymax = scene.bounds
    h, w = frame.shape[:2]
    return frame[int((ymax - point[1]) / (ymax - ymin) * h), int((point[0] - xmin) / (xmax - xmin) * w)].astype(int)


def shows(rgb: np.ndarray, color) -> bool:
    """Whether a pixel shows `color` (RGB in [0, 1]) up to Agg's rounding."""
    return bool(np.all(np.abs(rgb - np.round(np.array(color) * 255)) <= 8))


def test_rgb_array_render_draws_both_agents_and_the_goals(scene):
    env = make(scene, render_mode="rgb_array", jitter=0.0)
    obs, _ = env.reset(seed=0, options={"episode_index": 0})
    for _ in range(5):
        obs, *_ = env.step(obs["robot_goal"])
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.shape == (512, 640, 3)
    assert shows(pixel(frame, scene, obs["robot_position"]), ROBOT_COLOR)
    assert shows(pixel(frame, scene, obs["human_position"][0]), HUMAN_COLOR)
    assert shows(pixel(frame, scene, FREE.robot_goal), ROBOT_COLOR)  # the goals' stars
    assert shows(pixel(frame, scene, FREE.humans[0].goal), HUMAN_COLOR)
    assert not shows(pixel(frame, scene, FREE.robot_start), ROBOT_COLOR)  # the robot moved on
    assert env.metadata["render_fps"] == 5 and env.metadata["render_modes"] == ["rgb_array"]


def test_one_human_observation_keeps_its_values_with_a_row_axis(scene):
    env = DoorCrossingEnv(scene, [FREE], jitter=0.0)
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(np.array(FREE.robot_goal, np.float32))
    space = env.observation_space
    assert space["human_position"].shape == space["human_velocity"].shape == (1, 2)
    assert space["human_present"].shape == (1,) and obs["human_present"].tolist() == [1.0]
    state = env.sim.human_states[env.sim.step_index]  # the simulator's own numbers, as float32
    np.testing.assert_array_equal(obs["human_position"], state[None, 0, POSITION].astype(np.float32))
    np.testing.assert_array_equal(obs["robot_velocity"], env.sim.robot_states[2, VELOCITY].astype(np.float32))


def test_several_humans_pass_the_checker_and_pad_to_the_most(scene):
    _check(make(scene, episodes=[FREE, PAIR, TRIO], render_mode="rgb_array"))
    env = DoorCrossingEnv(scene, [FREE, PAIR, TRIO], SimConfig(timeout=20.0))
    assert env.max_humans == 3 and env.observation_space["human_position"].shape == (3, 2)
    for index, episode in enumerate((FREE, PAIR, TRIO)):
        obs, info = env.reset(seed=1, options={"episode_index": index})
        for _ in range(8):
            obs, _, _, _, info = env.step(obs["robot_goal"])
        n = len(episode.humans)
        assert obs["human_present"].tolist() == [1.0] * n + [0.0] * (3 - n)
        state = env.sim.human_states[env.sim.step_index]
        np.testing.assert_array_equal(obs["human_position"][:n], state[:, POSITION].astype(np.float32))
        np.testing.assert_array_equal(obs["human_velocity"][:n], state[:, VELOCITY].astype(np.float32))
        assert np.all(obs["human_position"][n:] == 0) and np.all(obs["human_velocity"][n:] == 0)  # (0, 0): in the box
        assert len(info["human_goal_times"]) == n and obs in env.observation_space
    moved = np.linalg.norm(obs["human_position"][:3] - np.array([h.start for h in TRIO.humans]), axis=1)
    assert np.all(moved > 0.2)  # every human walks (the second from about 1 s on)


def test_info_has_every_humans_goal_time(scene):
    env = DoorCrossingEnv(scene, [PAIR], SimConfig(timeout=40.0), jitter=0.0)
    obs, info = env.reset(seed=0)
    assert info["human_goal_times"] == [None, None] and info["human_goal_time"] is None
    arrivals: list[list] = []
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(np.array(PAIR.robot_start, np.float32))  # stay out of the way
        arrivals.append(info["human_goal_times"])
        done = terminated or truncated
    first = next(k for k, times in enumerate(arrivals) if any(t is not None for t in times))
    assert sum(t is not None for t in arrivals[first]) == 1  # one arrives before the other
    times = info["human_goal_times"]
    assert all(t is not None for t in times) and info["human_goal_time"] == max(times)
    assert times == pytest.approx(env.sim.human_goal_times)


def test_max_humans_fixes_the_space(scene):
    env = DoorCrossingEnv(scene, [FREE], max_humans=4)
    obs, _ = env.reset(seed=0)
    assert obs["human_position"].shape == (4, 2) and obs["human_present"].tolist() == [1.0, 0.0, 0.0, 0.0]
    for bad in (0, 5, 1.5, True):
        with pytest.raises(ValueError, match="max_humans"):
            DoorCrossingEnv(scene, [FREE], max_humans=bad)
    with pytest.raises(ValueError, match=r"max_humans must be in \[2, 4\]"):
        DoorCrossingEnv(scene, [PAIR], max_humans=1)


def test_render_draws_every_human(scene):
    env = DoorCrossingEnv(scene, [PAIR], jitter=0.0, render_mode="rgb_array")
    obs, _ = env.reset(seed=0)
    for _ in range(10):
        obs, *_ = env.step(np.array(PAIR.robot_start, np.float32))
    frame = env.render()
    positions = obs["human_position"]
    assert np.linalg.norm(positions[0] - positions[1]) > 1.0
    for k, human in enumerate(PAIR.humans):
        assert shows(pixel(frame, scene, positions[k]), HUMAN_COLORS[k]), k
        assert shows(pixel(frame, scene, human.goal), HUMAN_COLORS[k]), k  # its goal's star


def test_render_modes(scene):
    assert DoorCrossingEnv(scene, [FREE]).render() is None
    with pytest.raises(ValueError, match="rgb_array"):
        DoorCrossingEnv(scene, [FREE], render_mode="human")


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_envs_match_single_envs(scene, mode):
    config = SimConfig(timeout=3.0)
    episodes = [HEAD_ON, PAIR]  # one human or two: the sub-envs' spaces are alike all the same
    vec = gym.make_vec(ENV_ID, num_envs=2, vectorization_mode=mode, episodes=episodes, config=config)
    try:
        obs, info = vec.reset(seed=[3, 6])  # seed 3 draws the pair, seed 6 head-on
        goals = obs["robot_goal"]
        for _ in range(4):
            obs, reward, terminated, truncated, info = vec.step(goals)
    finally:
        vec.close()
    assert obs["robot_position"].shape == (2, 2) and obs["free"].shape == (2, scene.window_cells, scene.window_cells)
    assert obs["human_position"].shape == (2, 2, 2)
    shown = set()
    for k, seed in enumerate((3, 6)):  # each sub-env runs exactly as a single env seeded alike
        single = DoorCrossingEnv(scene, episodes, config)
        single.reset(seed=seed)
        shown.add(single.sim.episode.id)
        for _ in range(4):
            expected, single_reward, *_ = single.step(goals[k])
        np.testing.assert_array_equal(obs["robot_position"][k], expected["robot_position"])
        np.testing.assert_array_equal(obs["human_position"][k], expected["human_position"])
        np.testing.assert_array_equal(obs["human_present"][k], expected["human_present"])
        assert reward[k] == pytest.approx(single_reward)
    assert shown == {"head-on", "pair"}


def test_stable_baselines3_ppo_trains_through_the_env_id():
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    env = make_vec_env(ENV_ID, n_envs=1, seed=0)  # SB3 asks for render_mode="rgb_array" itself
    model = PPO("MultiInputPolicy", env, n_steps=64, batch_size=32, n_epochs=1, policy_kwargs={"net_arch": [8]}, seed=0)
    model.learn(total_timesteps=192)
    assert model.num_timesteps >= 192
    obs = env.reset()
    action, _ = model.predict(obs, deterministic=True)
    space = env.action_space
    assert action.shape == (1, 2) and np.all((space.low <= action) & (action <= space.high))
    (frame,) = env.get_images()
    assert frame.dtype == np.uint8 and frame.shape == (512, 640, 3)
    env.close()
