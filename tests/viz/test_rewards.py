"""The reward-map figure's top-down panel shows the scene's real colours; its reward panels stay."""

from __future__ import annotations

import dataclasses

import imageio.v3 as iio
import numpy as np
import pytest
import torch

from smedirl.agents import ExpertPolicy
from smedirl.dataset import DatasetOptions, build_dataset, demo_samples
from smedirl.demos import record_demos
from smedirl.episodes import Episode, Human, load_suite
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import Samples, read_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.scene import load_scene
from smedirl.sim import run_episode
from smedirl.viz.rewards import plot_reward_maps_from_log, reward_figure, window_image

OPTIONS = DatasetOptions()
CHANNELS = tuple(c.value for c in OPTIONS.feature_set.channels)
WALL, SOFA, FLOOR = (0.0, 2.0), (2.0, 1.7), (-1.5, 0.5)  # world points in the doorway's window


@pytest.fixture(scope="module")
def scene():
    """The shipped doorway scene."""
    return load_scene("doorway")


@pytest.fixture(scope="module")
def log(scene):
    """An expert run of the first test episode."""
    return run_episode(scene, load_suite("test", scene)[0], ExpertPolicy(), seed=0)


@pytest.fixture(scope="module")
def frame(scene, log):
    """One frame of that run, built as the dataset builder builds it."""
    return Samples(**demo_samples(scene, log, 0, OPTIONS)).select(torch.tensor([3]))


def _colour(scene, name: str) -> np.ndarray:
    return np.array(next(o.color for o in scene.obstacles if o.name == name))


def _cell(scene, point) -> tuple[int, int]:
    row, col = scene.window.to_cell(np.array(point))
    return int(row), int(col)


def _pixel(fig, ax, cell) -> np.ndarray:
    """The rendered RGB (0..255) at a window cell's centre of panel `ax`."""
    fig.canvas.draw()
    x, y = ax.transData.transform((cell[1], cell[0]))  # imshow: x = column, y = row
    buffer = np.asarray(fig.canvas.buffer_rgba())
    return buffer[buffer.shape[0] - 1 - int(y), int(x), :3].astype(int)


def test_top_down_panel_shows_the_scenes_colours(scene, frame):
    reward = torch.randn(frame.free.shape[1:], generator=torch.Generator().manual_seed(0))
    fig = reward_figure(frame, CHANNELS, [("model", reward)], scene)
    context, panel = fig.axes[0], fig.axes[1]
    np.testing.assert_allclose(context.images[0].get_array(), window_image(scene))
    expected = {WALL: _colour(scene, "wall_north"), SOFA: _colour(scene, "sofa"), FLOOR: np.array(scene.floor_color)}
    for point, colour in expected.items():
        cell = _cell(scene, point)
        np.testing.assert_allclose(context.images[0].get_array()[cell], colour, atol=1e-6)
        assert np.all(np.abs(_pixel(fig, context, cell) - np.round(colour * 255)) <= 2), point
    free = frame.free[0].numpy()
    shown = panel.images[0].get_array()  # the reward panel is unchanged
    assert (shown.mask == ~free).all() and np.allclose(shown.data[free], reward.numpy()[free])


def test_a_scene_that_is_not_the_frames_is_refused(scene, frame):
    other = dataclasses.replace(scene, window_cells=40)
    with pytest.raises(ValueError, match="not the frame's scene"):
        reward_figure(frame, CHANNELS, [("model", torch.zeros(frame.free.shape[1:]))], other)


def test_reward_maps_from_a_log_use_the_scenes_colours(scene, log, tmp_path):
    episodes = load_suite("train", scene)[:2]
    record_demos(scene, episodes, 2, 0, tmp_path / "demos")
    build_dataset(tmp_path / "demos", tmp_path / "data", OPTIONS)
    tiny = TrainConfig(epochs=1, batch_size=8, lr=1e-2, net=RewardNetConfig(channels=(4, 8)))
    Trainer(read_dataset(tmp_path / "data"), tiny, tmp_path / "run", progress=False).fit()
    out = tmp_path / "maps.png"
    assert plot_reward_maps_from_log(log, scene, [tmp_path / "run"], out)
    image = iio.imread(out)[..., :3].astype(int)
    floor = np.all(np.abs(image - np.round(np.array(scene.floor_color) * 255)) <= 2, axis=-1)
    assert floor.sum() > 0.2 * image.shape[0] * image.shape[1] / 3  # the floor fills the first panel


def test_every_human_of_the_frame_is_drawn_and_padding_is_not(scene):
    """A two-human frame padded to three slots: two humans on every panel, each at its cell."""
    ep = load_suite("test", scene)[0]
    crowd = Episode("crowd", ep.robot_start, ep.robot_goal, (*ep.humans, Human([-1.5, 2.8], [-1.5, 1.6])))
    tensors = demo_samples(scene, run_episode(scene, crowd, ExpertPolicy(), seed=0), 0, OPTIONS)
    path = tensors["human_path"]
    tensors["human_path"] = torch.cat([path, torch.full_like(path[:, :, :1], torch.nan)], dim=2)
    frame = Samples(**tensors).select(torch.tensor([3]))
    fig = reward_figure(
        frame, CHANNELS, [("a", torch.zeros(frame.free.shape[1:])), ("b", torch.ones(frame.free.shape[1:]))], scene
    )
    now = frame.human_path[0, 0, :2].numpy()  # (row, col) of the two humans
    for ax in fig.axes[:3]:
        dots = [line for line in ax.lines if line.get_marker() == "o" and line.get_color() == "tab:red"]
        drawn = sorted((float(d.get_ydata()[0]), float(d.get_xdata()[0])) for d in dots)
        assert np.allclose(drawn, sorted(map(tuple, now)))
