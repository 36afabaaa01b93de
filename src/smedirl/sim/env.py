"""`DoorCrossingEnv`: the doorway simulator as a Gymnasium env (`smedirl/DoorCrossing-v0`).

Each `reset` draws an episode from a suite (or takes `options["episode_index"]`), jitters it
with the env's generator (seeded by `reset(seed=...)`) and builds a fresh `Simulation`. Each
`step` takes a waypoint and runs one policy period (0.2 s, two simulator steps) with the
robot heading for it, exactly like a policy in `run_episode`.

Action: Box(2,) float32, the waypoint (x, y) in world metres inside the scene's bounds
(Gymnasium's checker recommends [-1, 1] actions; metres keep the policy protocol's meaning).

Observation (a `spaces.Dict`, every Box float32):
    robot_position, human_position, robot_goal  [2] m, inside the scene bounds
    robot_velocity, human_velocity              [2] m/s, within +-MAX_SPEED
    time                                        [1] s since the start, in [0, timeout]
    free      [N, N]    1 where the robot's disc fits, in the IRL window (N = window_cells)
    costmap   [N, N]    the inflated costmap in the window (1 = lethal), outside counts 1
    rgb       [N, N, 3] the top-down image in the window, outside black
Rows of the window maps grow with y, as everywhere in `smedirl.scene`.

Reward, a simple shaping for RL experiments (the paper's reward is learnt, not this one):
    -policy_period per step (time), + the step's progress along the robot's shortest path to
    its goal (m), and COLLISION_PENALTY on collision.
Terminated on success or collision; truncated on timeout. `info` holds status, time,
episode_id, robot_goal_time / human_goal_time (s, None until reached), distance_to_goal (m).
The human moves as `config.human_model` says (any of `HUMAN_MODELS`).

Rendering: `render_mode="rgb_array"` makes `render()` return the scene now as an [H, W, 3]
uint8 frame (robot, human, their paths so far, the waypoint, both goals, the time), drawn by
the animations' painter (`smedirl.viz.animate`), at `render_fps` = 1 / policy period.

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

from smedirl.episodes import Episode, jittered, load_suite, validate_episode
from smedirl.scene import Scene, load_scene, path_field
from smedirl.sim.core import HUMAN_POSITION, HUMAN_VELOCITY, ROBOT_POSITION, ROBOT_VELOCITY, SimConfig, Simulation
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
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        self.episodes = self._episodes(episodes)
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
        box = {k: spaces.Box(lo, hi, dtype=np.float32) for k in ("robot_position", "human_position", "robot_goal")}
        box |= {k: spaces.Box(-v, v, dtype=np.float32) for k in ("robot_velocity", "human_velocity")}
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
        i, j = grid.to_cell(sim.states[sim.step_index, ROBOT_POSITION])
        return float(self._distances[key][np.clip(i, 0, grid.rows - 1), np.clip(j, 0, grid.cols - 1)])

    def _observation(self) -> dict[str, np.ndarray]:
        sim, space = self._current, self._boxes
        row = sim.states[sim.step_index]
        values = {
            "robot_position": row[ROBOT_POSITION],
            "robot_velocity": row[ROBOT_VELOCITY],
            "human_position": row[HUMAN_POSITION],
            "human_velocity": row[HUMAN_VELOCITY],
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
