"""The learned robot: a reward map from a trained net, a plan on it, a waypoint for ORCA.

Every policy period (0.2 s) it builds the feature stack of the moment with the same
`smedirl.features.rasterize` the training samples came from, predicts the reward map,
extracts a T-step path on the window grid from the robot's cell (the most likely path of the
finite-horizon MaxEnt policy by default; a path sampled with a seeded generator as an option)
and hands ORCA the path's cell `waypoint_step` actions ahead. A plan that stays there holds the
robot exactly where it is. Within `goal_radius` of its goal it heads straight for it, and
outside the IRL window (or off its free cells) it falls back to the shortest path to its goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from smedirl.agents.base import Observation, Task
from smedirl.errors import InputError
from smedirl.features import FeatureSet, irl_free, rasterize
from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.inference import predict_reward, soft_policy
from smedirl.irl.net import fuse_for_inference
from smedirl.irl.paths import most_likely_path, sample_path
from smedirl.scene import path_field

@dataclass(frozen=True)
class RewardModel:
    """What the policy plans with: a reward net, the features it reads, its planning horizon."""

    net: torch.nn.Module  # [B, C, H, W] features -> [B, H, W] reward, in eval mode
    feature_set: FeatureSet
    horizon: int


_MODELS: dict[str, RewardModel] = {}  # run dir -> model, loaded once per process


def load_model(run_dir: str | Path) -> RewardModel:
    """The reward model of a training run (cached per process)."""
    key = str(Path(run_dir).resolve())
    if key not in _MODELS:
        checkpoint = load_checkpoint(run_dir)
        config = checkpoint.config
        channels = tuple(config.get("channels", ()))
        matches = [fs for fs in FeatureSet if tuple(c.value for c in fs.channels) == channels]
        if not matches:
            raise InputError(Path(run_dir) / "config.json", "channels",
                             f"no feature set has the channels {list(channels)}")
        horizon = int(config.get("horizon", 10))
        _MODELS[key] = RewardModel(fuse_for_inference(checkpoint.net), matches[0], horizon)
    return _MODELS[key]


class IRLPolicy:
    """S-MEDIRL / MEDIRL in the loop, planning on a `RewardModel` (see `from_run`)."""

    privileged = False

    def __init__(self, model: RewardModel, name: str = "irl", sample: bool = False,
                 waypoint_step: int = 3, goal_radius: float = 0.4, horizon: int | None = None):
        self.name = name
        self.model = model
        self.horizon = horizon or model.horizon  # planning horizon; the training one by default
        self.sample = sample
        self.waypoint_step = waypoint_step
        self.goal_radius = goal_radius
        self.plan: np.ndarray | None = None  # the last plan's cells [T + 1, 2], for inspection
        self.reward: np.ndarray | None = None  # the last reward map [H, W], for inspection

    @classmethod
    def from_run(cls, run_dir: str | Path, sample: bool = False, horizon: int | None = None,
                 step: int | None = None) -> "IRLPolicy":
        """The policy of a trained run folder (`smedirl train --out RUN`)."""
        name = f"irl{'-sample' if sample else ''}:{Path(run_dir).name}"
        options = [f"{k}={v}" for k, v in (("horizon", horizon), ("step", step)) if v is not None]
        if options:
            name += "?" + "&".join(options)
        return cls(load_model(run_dir), name, sample, waypoint_step=step or 3, horizon=horizon)

    def reset(self, task: Task) -> None:
        """Precompute the window's free mask and the fallback path; seed the sampler."""
        torch.set_num_threads(1)
        self.task = task
        self.scene = task.scene
        self.window = task.scene.window
        free = irl_free(task.scene)
        self.free_np = free
        self.free = torch.from_numpy(free)[None]
        self.fallback = path_field(task.scene, task.robot_radius, task.robot_goal)
        self.generator = torch.Generator().manual_seed(task.seed)

    def act(self, obs: Observation) -> tuple[float, float]:
        """The waypoint from the plan on the predicted reward."""
        x, y = obs.robot_position
        goal = self.task.robot_goal
        if math.hypot(goal[0] - x, goal[1] - y) <= self.goal_radius:
            return float(goal[0]), float(goal[1])
        cell = self.window.to_cell(obs.robot_position)
        if not (self.window.contains(cell) and self.free_np[cell[0], cell[1]]):
            return self.fallback.waypoint(x, y)
        path = self.plan_path(obs, cell)
        self.plan = path
        target = path[min(self.waypoint_step, len(path) - 1)]
        if (target == cell).all():
            return float(x), float(y)  # a stay plan holds the robot where it is
        wx, wy = self.window.to_world(target)
        return float(wx), float(wy)

    def plan_path(self, obs: Observation, cell: np.ndarray) -> np.ndarray:
        """The T-step plan [T + 1, 2] from `cell` on the reward of this moment."""
        m = self.model
        feats = rasterize(self.scene, obs.robot_history, obs.human_history, self.task.robot_goal,
                          self.task.dt, m.feature_set)
        reward = predict_reward(m.net, torch.from_numpy(feats)[None])
        self.reward = reward[0].numpy()
        start = torch.from_numpy(cell)[None]
        with torch.inference_mode():
            if self.sample:
                path = sample_path(soft_policy(reward, self.free, self.horizon), start, self.generator)
            else:
                path = most_likely_path(reward, self.free, start, self.horizon)
        return path[0].numpy()
