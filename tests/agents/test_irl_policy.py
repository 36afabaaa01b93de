"""The IRL policy on hand-made rewards: "stay" optimal holds still, a corridor is followed."""

import numpy as np
import pytest
import torch

from smedirl.agents.irl import IRLPolicy
from smedirl.episodes import Episode, Human
from smedirl.features import Channel, FeatureSet, irl_free
from smedirl.irl.inference import RewardModel
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation
from smedirl.sim.core import POSITION


class FixedReward(torch.nn.Module):
    """A "net" that ignores its input and returns one hand-made reward map."""

    def __init__(self, reward: np.ndarray):
        super().__init__()
        self.reward = torch.nn.Parameter(torch.from_numpy(reward.astype(np.float32)), requires_grad=False)
        self.seen: list[torch.Tensor] = []  # every feature stack it was given

    def forward(self, features):
        self.seen.append(features.clone())
        return self.reward.expand(features.shape[0], -1, -1)


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


EP = Episode("e", [-2.7, -0.5], [2.5, -0.5], (Human([2.5, 2.5], [2.4, 2.9], 100.0, 1.0),))


def _run(scene, reward, periods=15, episode=EP):
    policy = IRLPolicy(RewardModel(FixedReward(reward).eval(), FeatureSet.PAPER, 10))
    sim = Simulation(scene, episode, SimConfig())
    policy.reset(sim.task())
    for _ in range(periods):
        sim.advance(policy.act(sim.observation()))
    return sim.robot_states[: sim.step_index + 1, POSITION], policy


def test_stay_optimal_reward_holds_still(scene):
    reward = np.full((60, 60), -1.0)
    cell = scene.window.to_cell(EP.robot_start)
    reward[cell[0], cell[1]] = 1.0  # the robot's own cell is the only good one
    path, policy = _run(scene, reward)
    assert np.abs(path - EP.robot_start).max() < 1e-6
    assert (policy.plan == cell).all()


def test_corridor_reward_is_followed(scene):
    free = irl_free(scene)
    reward = np.full((60, 60), -1.0)
    row = scene.window.to_cell(EP.robot_start)[0]
    reward[row, :] = np.linspace(0.0, 1.0, 60)  # a corridor along y = -0.5, rising eastwards
    path, _ = _run(scene, reward, periods=6)
    assert path[-1, 0] > EP.robot_start[0] + 1.0  # went east along the corridor
    assert np.abs(path[:, 1] - EP.robot_start[1]).max() < 0.15  # and stayed in it (ORCA eyes the wall ahead)
    assert free[tuple(scene.window.to_cell(path[-1]))]


def test_the_policy_sees_every_human(scene):
    """The features it plans on mark the trails of all three humans of the observation."""
    crowd = Episode(
        "crowd",
        EP.robot_start,
        EP.robot_goal,
        (Human([1.5, -2.0], [1.5, -1.0], 0.0, 1.0), Human([-1.5, 2.0], [-1.5, 1.0], 0.0, 1.0), EP.humans[0]),
    )
    policy = IRLPolicy(RewardModel(FixedReward(np.zeros((60, 60))).eval(), FeatureSet.PAPER, 10))
    sim = Simulation(scene, crowd, SimConfig())
    policy.reset(sim.task())
    for _ in range(3):
        obs = sim.observation()
        sim.advance(policy.act(obs))
    past = policy.model.net.seen[-1][0, FeatureSet.PAPER.channels.index(Channel.HUMAN_PAST)].numpy()
    trails = [{tuple(scene.window.to_cell(p)) for p in obs.human_history[:, k]} for k in range(3)]
    assert obs.human_history.shape == (obs.step + 1, 3, 2) and all(trails)
    assert {tuple(c) for c in np.argwhere(past == 1)} == set().union(*trails)
    assert len({min(t) for t in trails}) == 3  # three separate trails
