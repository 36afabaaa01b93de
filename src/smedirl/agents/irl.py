"""The learned robot: a reward map from a trained net, a plan on it, a waypoint for ORCA.

Every policy period (0.2 s) it builds the feature stack of the moment (the robot's and every
human's history so far, `Observation.human_history` [S, N, 2]) with the same
`smedirl.features.rasterize` the training samples came from, predicts the reward map,
extracts a T-step path on the grid of the IRL window the robot is in (`Scene.window_at`: the
window of the passage or lookout nearest to it) from the robot's cell (the most likely path of
the finite-horizon MaxEnt policy by default; a path sampled with a seeded generator as an option)
and hands ORCA the path's cell `waypoint_step` actions ahead. A plan that stays there holds the
robot exactly where it is. Within `goal_radius` of its goal it heads straight for it; outside
every IRL window, off its free cells, or within `goal_radius` of the window's exit toward a goal
that lies outside it (`smedirl.features.window_goal`, where the goal channel shows such a goal)
it follows the shortest path to its goal. With `log_plans=1` it records every replan (time,
path in world metres, reward map and its window) for the trajectory log (`logged_plans`,
`smedirl.sim.log.Plans`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from smedirl.agents.spec import PolicySpec, options_config
from smedirl.configs import check_settings, setting
from smedirl.errors import InputError
from smedirl.features import FeatureSet, irl_free, rasterize, window_goal
from smedirl.irl.inference import RewardModel, load_reward_model, predict_reward, soft_policy
from smedirl.irl.paths import most_likely_path, sample_path
from smedirl.scene import Grid, path_field
from smedirl.sim import Observation, Task
from smedirl.sim.log import Plans


@dataclass(frozen=True)
class DeployConfig:
    """How a reward model is deployed: the options of its spec (irl:RUN?horizon=20&step=3)."""

    horizon: int | None = setting(None, "planning steps per replan; none: the training windows'", within="[1, 200]")
    step: int = setting(3, "the waypoint is the plan's cell this many actions ahead", within="[1, 200]")
    goal_radius: float = setting(0.4, "m; within it the robot heads straight for its goal", within="[0, 10]")
    log_plans: int = setting(0, "1: record every replan's time, path and reward map in the log", within="[0, 1]")

    def __post_init__(self) -> None:
        check_settings(self)

    @classmethod
    def from_options(cls, options: tuple[tuple[str, str], ...], where: str) -> DeployConfig:
        """The config of a spec's options (text values); a bad one names the option and the spec."""
        return options_config(cls, options, where)


class IRLPolicy:
    """S-MEDIRL / MEDIRL in the loop, planning on a `RewardModel` (see `from_spec`)."""

    privileged = False

    def __init__(
        self, model: RewardModel, name: str = "irl", sample: bool = False, deploy: DeployConfig = DeployConfig()
    ):
        if model.feature_set is None:
            raise ValueError("IRLPolicy needs a reward model whose channels are a feature set (model.feature_set)")
        self.name = name
        self.model = model
        self.feature_set: FeatureSet = model.feature_set  # the features `plan_path` rasterizes
        self.horizon = deploy.horizon or model.horizon  # planning horizon; the training one by default
        self.sample = sample
        self.waypoint_step = deploy.step
        self.goal_radius = deploy.goal_radius
        self.log_plans = bool(deploy.log_plans)
        self.recorded: list[tuple[float, np.ndarray, np.ndarray, Grid]] = []  # (time, world path, reward, window)
        self.plan: np.ndarray | None = None  # the last plan's cells [T + 1, 2], for inspection
        self.reward: np.ndarray | None = None  # the last reward map [H, W], for inspection

    @classmethod
    def from_spec(cls, spec: str | PolicySpec, sample: bool = False) -> IRLPolicy:
        """The policy of a spec whose target is a trained run folder (`smedirl train --out RUN`)."""
        spec = PolicySpec.parse(spec)
        if not spec.target:
            raise InputError(None, "policy", f"{spec.name} needs a run folder: {spec.name}:RUN")
        deploy = DeployConfig.from_options(spec.options, str(spec))
        model = load_reward_model(spec.target)
        if model.feature_set is None:
            raise InputError(
                Path(spec.target) / "config.json",
                "channels",
                f"no feature set has the channels {model.config.get('channels')}: the policy cannot build its features",
            )
        return cls(model, spec.label, sample, deploy)

    def reset(self, task: Task) -> None:
        """Forget the last episode's windows and plans; precompute the fallback path; seed the sampler."""
        self.task = task
        self.scene = task.scene
        self.window: Grid | None = None  # the window of the last replan
        self.free_masks: dict[Grid, torch.Tensor] = {}  # [1, H, W] per window planned in
        self.fallback = path_field(task.scene, task.robot_radius, task.robot_goal)
        self.generator = torch.Generator().manual_seed(task.seed)
        self.recorded = []

    def act(self, obs: Observation) -> tuple[float, float]:
        """The waypoint from the plan on the predicted reward, in the window the robot is in
        (`Scene.window_at`)."""
        x, y = obs.robot_position
        goal = self.task.robot_goal
        if math.hypot(goal[0] - x, goal[1] - y) <= self.goal_radius:
            return float(goal[0]), float(goal[1])
        window = self.scene.window_at(obs.robot_position)
        if window is None:
            return self.fallback.waypoint(x, y)
        cell = window.to_cell(obs.robot_position)
        # where the goal channel shows the goal: the goal itself, or the window's exit toward it
        exit_x, exit_y = window_goal(self.scene, window, goal, obs.robot_position)
        if not irl_free(self.scene, window)[cell[0], cell[1]] or math.hypot(exit_x - x, exit_y - y) <= self.goal_radius:
            return self.fallback.waypoint(x, y)
        self.window = window
        path = self.plan_path(obs, cell, window)
        self.plan = path
        if self.log_plans:
            world = window.to_world(path)
            self.recorded.append((obs.time, world, np.asarray(self.reward, dtype=np.float32), window))
        target = path[min(self.waypoint_step, len(path) - 1)]
        if (target == cell).all():
            return float(x), float(y)  # a stay plan holds the robot where it is
        wx, wy = window.to_world(target)
        return float(wx), float(wy)

    def plan_path(self, obs: Observation, cell: np.ndarray, window: Grid) -> np.ndarray:
        """The T-step plan [T + 1, 2] from `cell` of `window` on the reward of this moment
        (features of every human of the observation, on that window)."""
        m = self.model
        if window not in self.free_masks:
            self.free_masks[window] = torch.from_numpy(irl_free(self.scene, window))[None]
        free = self.free_masks[window]
        feats = rasterize(
            self.scene,
            obs.robot_history,
            obs.human_history,
            self.task.robot_goal,
            self.task.dt,
            self.feature_set,
            window,
            obs.human_heading,
        )
        reward = predict_reward(m.net, torch.from_numpy(feats)[None])
        self.reward = reward[0].numpy()
        start = torch.from_numpy(cell)[None]
        with torch.inference_mode():
            if self.sample:
                path = sample_path(soft_policy(reward, free, self.horizon), start, self.generator)
            else:
                path = most_likely_path(reward, free, start, self.horizon)
        return path[0].numpy()

    def logged_plans(self) -> Plans | None:
        """The replans of the episode so far (`log_plans=1`), else None: for the trajectory log."""
        if not self.log_plans:
            return None
        windows = [w for *_, w in self.recorded] or [self.scene.window]
        w = windows[0]
        return Plans(
            time=np.array([t for t, *_ in self.recorded], dtype=np.float64),
            path=np.array([p for _, p, *_ in self.recorded], dtype=np.float64).reshape(-1, self.horizon + 1, 2),
            reward=np.array([r for _, _, r, _ in self.recorded], dtype=np.float32).reshape(-1, w.rows, w.cols),
            grid=w,
            origin=None if len(set(windows)) == 1 else np.array([(g.x0, g.y0) for g in windows], dtype=np.float64),
        )
