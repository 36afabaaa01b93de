"""`DoorCrossingEnv`: the crossing simulator as a Gymnasium env (`smedirl/DoorCrossing-v0`).

Any scene (default the doorway) and any episodes, each with 1 to `MAX_HUMANS` humans. Each
`reset` draws an episode from a suite (or takes `options["episode_index"]`), jitters it with
the env's generator (seeded by `reset(seed=...)`) and builds a fresh `Simulation`. Each `step`
takes a waypoint and runs one policy period (0.2 s, two simulator steps) with the robot
heading for it, exactly like a policy in `run_episode`.

Action: Box(2,) float32, the waypoint (x, y) in world metres inside the scene's bounds
(Gymnasium's checker recommends [-1, 1] actions; metres keep the policy protocol's meaning).

Observation (a `spaces.Dict`, every Box float32). The space is fixed per env: H =
`max_humans`, by default the most humans of any of the env's episodes. Row k of the human
arrays is human k of the episode; an episode with fewer humans pads the rows after its last
with zeros (clipped into the box) and marks them absent in `human_present`:
    robot_position, robot_goal  [2] m, inside the scene bounds
    robot_velocity              [2] m/s, within +-MAX_SPEED
    human_position              [H, 2] m, inside the scene bounds
    human_velocity              [H, 2] m/s, within +-MAX_SPEED
    human_present               [H] 1 for the episode's humans, 0 for padding
    time                        [1] s since the start, in [0, timeout]
    free      [N, N]    1 where the robot's disc fits, in the IRL window (N = window_cells)
    costmap   [N, N]    the inflated costmap in the window (1 = lethal), outside counts 1
    rgb       [N, N, 3] the top-down image in the window, outside black
Rows of the window maps grow with y, as everywhere in `smedirl.scene`. (Before episodes had
several humans, `human_position` and `human_velocity` were [2]: a one-human env's are now
[1, 2] with the same values, and `human_present` is [1.0].)

Reward, a simple shaping for RL experiments (the paper's reward is learnt, not this one):
    -policy_period per step (time), + the step's progress along the robot's shortest path to
    its goal (m), and COLLISION_PENALTY on collision (the robot touching any human or a wall).
Terminated on success (the robot and every human at their goals) or collision; truncated on
timeout. `info` holds status, time, episode_id, robot_goal_time, human_goal_times (each of the
episode's humans' first arrival, s, None until reached; not padded), human_goal_time (the last
human's arrival, None until every one has arrived) and distance_to_goal (m). Each human moves
by its own model: its episode's, or `config.human_model` for all (any of `HUMAN_MODELS`).

Rendering: `render_mode="rgb_array"` makes `render()` return the scene now as an [H, W, 3]
uint8 frame (the robot, every human, their paths so far, the waypoint, every goal, the time),
drawn by the animations' painter (`smedirl.viz.animate`), at `render_fps` = 1 / policy period.

Importing this module registers `smedirl/DoorCrossing-v0` with Gymnasium, so that
`gymnasium.make` and Stable-Baselines3's `make_vec_env` find it by name.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from scipy import ndimage

from smedirl.episodes import MAX_HUMANS, Episode, jittered, load_suite, validate_episode
from smedirl.scene import Scene, load_scene, path_field
from smedirl.sim.core import POSITION, VELOCITY, SimConfig, Simulation
from smedirl.sim.log import TrajectoryLog
from smedirl.sim.run import finite_or_none, make_log

ENV_ID = "smedirl/DoorCrossing-v0"
ENTRY_POINT = "smedirl.sim.env:DoorCrossingEnv"
#: Bound of the velocity observations (m/s); agents are far slower (robot 1.3 m/s).
MAX_SPEED = 3.0
COLLISION_PENALTY = -10.0


def register_env() -> None:
    """Register `smedirl/DoorCrossing-v0` with Gymnasium (idempotent)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point=ENTRY_POINT)


def filled_distance(scene: Scene, radius: float, goal) -> np.ndarray:
    """[rows, cols] geodesic distance to `goal` (m), finite everywhere.

    Cells the disc does not fit in (next to walls) take their nearest reachable cell's
    distance plus the straight way to it, so an agent grazing a wall still sees progress.
    """
    dist = path_field(scene, radius, goal).distance
    reachable = np.isfinite(dist)
    if reachable.all() or not reachable.any():
        return np.where(reachable, dist, 0.0)
    gap, (ni, nj) = ndimage.distance_transform_edt(~reachable, return_indices=True)
    return np.where(reachable, dist, dist[ni, nj] + gap * scene.resolution)


class DoorCrossingEnv(gym.Env):
    """The door crossing, one policy period per step; see the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}

    def __init__(
        self,
        scene: str | Path | Scene = "doorway",
        episodes: str | Path | Sequence[Episode] = "train",
        config: SimConfig = SimConfig(),
        jitter: float = 1.0,
        render_mode: str | None = None,
        max_humans: int | None = None,
    ):
        """The env on `scene` and `episodes` (a suite name or file, or episodes); `max_humans`
        fixes H of the human arrays (default: the most humans of any episode)."""
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        self.episodes = self._episodes(episodes)
        self.max_humans = self._max_humans(max_humans)
        self.config, self.jitter = config, float(jitter)
        self.render_mode = render_mode
        self._maps = self._window_maps()
        self._boxes = self._observation_boxes()
        self.observation_space = spaces.Dict(dict(self._boxes))
        xmin, xmax, ymin, ymax = self.scene.bounds
        self.action_space = spaces.Box(
            np.array([xmin, ymin], np.float32), np.array([xmax, ymax], np.float32), dtype=np.float32
        )
        self.sim: Simulation | None = None
        self._seed: int | None = None
        self._distances: dict[tuple[float, float], np.ndarray] = {}

    @property
    def _current(self) -> Simulation:
        """The current run's simulation; a clear error before the first `reset`."""
        if self.sim is None:
            raise RuntimeError("call reset() first")
        return self.sim

    def _episodes(self, episodes) -> list[Episode]:
        if isinstance(episodes, (str, Path)):
            return load_suite(episodes, self.scene)
        episodes = list(episodes)
        if not episodes:
            raise ValueError("DoorCrossingEnv needs at least one episode")
        for ep in episodes:
            validate_episode(ep, self.scene, prefix=f"episode {ep.id}")
        return episodes

    def _max_humans(self, max_humans: int | None) -> int:
        """H, the rows of the human arrays: `max_humans`, else the most humans of an episode."""
        most = max(len(ep.humans) for ep in self.episodes)
        if max_humans is None:
            return most
        if isinstance(max_humans, bool) or not isinstance(max_humans, (int, np.integer)):
            raise ValueError(f"max_humans must be an integer, got {max_humans!r}")
        if not most <= max_humans <= MAX_HUMANS:
            raise ValueError(f"max_humans must be in [{most}, {MAX_HUMANS}] (an episode has {most}), got {max_humans}")
        return int(max_humans)

    def _window_maps(self) -> dict[str, np.ndarray]:
        s = self.scene
        return {
            "free": s.window_view(s.free(s.robot_radius).astype(np.float32), 0.0),
            "costmap": s.window_view(s.costmap.astype(np.float32), 1.0),
            "rgb": np.clip(s.window_view(s.image.astype(np.float32), 0.0), 0.0, 1.0),
        }

    def _observation_boxes(self) -> dict[str, spaces.Box[np.float32]]:
        """The observation space's Box of every key."""
        xmin, xmax, ymin, ymax = self.scene.bounds
        lo, hi = np.array([xmin, ymin], np.float32), np.array([xmax, ymax], np.float32)
        v = np.full(2, MAX_SPEED, np.float32)
        rows = (self.max_humans, 1)
        box = {k: spaces.Box(lo, hi, dtype=np.float32) for k in ("robot_position", "robot_goal")}
        box["human_position"] = spaces.Box(np.tile(lo, rows), np.tile(hi, rows), dtype=np.float32)
        box["robot_velocity"] = spaces.Box(-v, v, dtype=np.float32)
        box["human_velocity"] = spaces.Box(np.tile(-v, rows), np.tile(v, rows), dtype=np.float32)
        box["human_present"] = spaces.Box(0.0, 1.0, (self.max_humans,), np.float32)
        box["time"] = spaces.Box(0.0, np.float32(self.config.timeout), (1,), np.float32)
        for name, m in self._maps.items():
            box[name] = spaces.Box(0.0, 1.0, m.shape, np.float32)
        return box

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start a new run: pick an episode (or `options["episode_index"]`), jitter, simulate."""
        super().reset(seed=seed)
        self._seed = seed
        options = options or {}
        if "episode_index" in options:
            index = int(options["episode_index"])
            if not 0 <= index < len(self.episodes):
                raise ValueError(f"episode_index {index} out of range (have {len(self.episodes)})")
        else:
            index = int(self.np_random.integers(len(self.episodes)))
        episode = jittered(self.episodes[index], self.scene, self.np_random, self.jitter)
        self.sim = Simulation(self.scene, episode, self.config)
        self._distance_now = self._distance()
        return self._observation(), self._info()

    def step(self, action):
        """Head for the waypoint `action` (m) for one policy period; see the module docstring."""
        sim = self.sim
        if sim is None or sim.done:
            raise RuntimeError("call reset() first: the episode has not started or is over")
        waypoint = np.asarray(action, dtype=np.float64).reshape(2)
        if not np.all(np.isfinite(waypoint)):
            raise ValueError(f"waypoint must be finite, got {action!r}")
        waypoint = np.clip(waypoint, self.action_space.low, self.action_space.high)
        sim.advance((float(waypoint[0]), float(waypoint[1])))
        before, self._distance_now = self._distance_now, self._distance()
        reward = -self.config.policy_period + (before - self._distance_now)
        if sim.status == "collision":
            reward += COLLISION_PENALTY
        terminated = sim.status in ("success", "collision")
        truncated = sim.status == "timeout"
        return self._observation(), float(reward), terminated, truncated, self._info()

    def _distance(self) -> float:
        sim, grid = self._current, self.scene.grid
        ep = sim.episode
        key = (float(ep.robot_goal[0]), float(ep.robot_goal[1]))
        if key not in self._distances:
            self._distances[key] = filled_distance(self.scene, self.scene.robot_radius, ep.robot_goal)
        i, j = grid.to_cell(sim.robot_states[sim.step_index, POSITION])
        return float(self._distances[key][np.clip(i, 0, grid.rows - 1), np.clip(j, 0, grid.cols - 1)])

    def _observation(self) -> dict[str, np.ndarray]:
        """The observation now (see the module docstring): the humans' rows padded to H."""
        sim, space = self._current, self._boxes
        k = sim.step_index
        humans = np.zeros((self.max_humans, 4))
        present = np.zeros(self.max_humans)
        n = sim.human_states.shape[1]
        humans[:n], present[:n] = sim.human_states[k], 1.0
        values = {
            "robot_position": sim.robot_states[k, POSITION],
            "robot_velocity": sim.robot_states[k, VELOCITY],
            "human_position": humans[:, POSITION],
            "human_velocity": humans[:, VELOCITY],
            "human_present": present,
            "robot_goal": sim.episode.robot_goal,
            "time": np.array([sim.time]),
        }
        obs = {k: np.clip(np.asarray(v, np.float32), space[k].low, space[k].high) for k, v in values.items()}
        obs |= {k: m.copy() for k, m in self._maps.items()}
        return obs

    def _info(self) -> dict:
        sim = self._current
        return {
            "status": sim.status,
            "time": float(sim.time),
            "episode_id": sim.episode.id,
            "robot_goal_time": finite_or_none(sim.robot_goal_time),
            "human_goal_times": [finite_or_none(t) for t in sim.human_goal_times],
            "human_goal_time": finite_or_none(sim.human_goal_time),
            "distance_to_goal": self._distance_now,
        }

    def trajectory_log(self, policy_name: str = "env") -> TrajectoryLog:
        """The current run so far as a `TrajectoryLog` (to render it or compute metrics)."""
        return make_log(self._current, policy_name, -1 if self._seed is None else self._seed, 0)

    def render(self) -> np.ndarray | None:
        """With render_mode="rgb_array", the scene now as an [H, W, 3] uint8 frame (see the
        module docstring); None without a render mode."""
        if self.render_mode is None:
            return None
        from smedirl.viz.animate import render_frame  # Matplotlib only when rendering

        return render_frame(self.trajectory_log(), self.scene)


register_env()
