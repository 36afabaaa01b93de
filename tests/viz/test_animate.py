"""Animations and time-lapses of real runs, and `smedirl render` end to end."""

from __future__ import annotations

import dataclasses
import importlib.util

import imageio.v2 as imageio_v2
import imageio.v3 as iio
import numpy as np
import pytest

from smedirl.agents import OrcaPolicy
from smedirl.cli import main
from smedirl.cli.render import MAX_AUTO_FRAMES, auto_stride
from smedirl.episodes import Episode
from smedirl.errors import InputError, SmedirlError
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, run_episode, save_log
from smedirl.sim.log import ARRAYS
from smedirl.viz import HUMAN_COLOR, ROBOT_COLOR, frame_rows, plot_timelapse, render_log
from smedirl.viz.timelapse import snapshot_rows, timelapse_figure

#: The human walks from the start (no delay) while the robot crosses: both move in every frame.
CROSSING = Episode("crossing", [-3.5, -0.8], [3.5, 0.8], [3.5, -1.0], [-3.5, 0.8], 4.0, 1.0, False)
TOLERANCE = 8  # uint8 levels: Agg's rounding plus the GIF palette
FIFTHS = (0.0, 0.25, 0.5, 0.75, 1.0)


@pytest.fixture(scope="module")
def scene():
    """The shipped doorway scene."""
    return load_scene("doorway")


@pytest.fixture(scope="module")
def log(scene):
    """A real 6 s ORCA run (61 rows)."""
    return run_episode(scene, CROSSING, OrcaPolicy(), SimConfig(timeout=6.0), seed=1)


def pixel(frame: np.ndarray, scene, point) -> np.ndarray:
    """The frame's pixel at a world point (the axes fill the frame)."""
    xmin, xmax, ymin, ymax = scene.bounds
    h, w = frame.shape[:2]
    row = int((ymax - point[1]) / (ymax - ymin) * h)
    col = int((point[0] - xmin) / (xmax - xmin) * w)
    return frame[row, col].astype(int)


def is_color(rgb: np.ndarray, color) -> bool:
    """Whether a pixel shows `color` (RGB in [0, 1]) up to Agg and palette rounding."""
    return bool(np.all(np.abs(rgb - np.round(np.array(color) * 255)) <= TOLERANCE))


def test_frame_rows_cover_the_run():
    np.testing.assert_array_equal(frame_rows(10, 4), [0, 4, 8, 9])
    np.testing.assert_array_equal(frame_rows(9, 4), [0, 4, 8])
    np.testing.assert_array_equal(frame_rows(3, 1), [0, 1, 2])


def test_gif_shows_agents_with_their_radii(tmp_path, scene, log):
    out = render_log(log, scene, tmp_path / "run.gif", fps=10, stride=2)
    frames = iio.imread(out, index=None)
    rows = frame_rows(len(log.time), 2)
    assert frames.shape == (len(rows), 512, 640, 3)  # the scene is 10 m x 8 m
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.gif"]
    r = log.meta["radii"]["robot"]
    for k in (0, len(rows) // 2, len(rows) - 1):
        i = rows[k]
        robot, human = log.robot_position[i], log.human_position[i]
        assert is_color(pixel(frames[k], scene, robot), ROBOT_COLOR), k
        assert is_color(pixel(frames[k], scene, human), HUMAN_COLOR), k
        # the disc's true radius: inside at 0.8 r across the heading, floor beyond 1.3 r
        h = log.robot_heading[i]
        across = np.array([-np.sin(h), np.cos(h)])
        assert is_color(pixel(frames[k], scene, robot + 0.8 * r * across), ROBOT_COLOR)
        assert not is_color(pixel(frames[k], scene, robot + 1.3 * r * across), ROBOT_COLOR)
    # the robot moved on: where it started, the last frame shows only its path over the floor
    start = log.robot_position[0]
    assert np.linalg.norm(log.robot_position[-1] - start) > 2 * r
    assert not is_color(pixel(frames[-1], scene, start), ROBOT_COLOR)


def test_waypoint_and_goals_are_drawn(tmp_path, scene, log):
    frames = iio.imread(render_log(log, scene, tmp_path / "run.gif", stride=30), index=None)
    robot_goal = np.array(log.meta["episode"]["robot"]["goal"])
    human_goal = np.array(log.meta["episode"]["human"]["goal"])
    assert is_color(pixel(frames[0], scene, robot_goal), ROBOT_COLOR)  # star centres
    assert is_color(pixel(frames[0], scene, human_goal), HUMAN_COLOR)
    k = 1  # row 30: the waypoint lies ahead of the robot, outside its disc
    w = log.waypoint[30]
    assert np.linalg.norm(w - log.robot_position[30]) > 0.5
    assert is_color(pixel(frames[k], scene, w), ROBOT_COLOR)
    assert not is_color(pixel(frames[0], scene, w), ROBOT_COLOR)


def test_bad_output_leaves_nothing(tmp_path, scene, log):
    with pytest.raises(InputError, match="use .gif or .mp4"):
        render_log(log, scene, tmp_path / "run.avi")
    (tmp_path / "taken.gif").mkdir()  # the final rename fails after the frames are written
    with pytest.raises(OSError):
        render_log(log, scene, tmp_path / "taken.gif", stride=20)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken.gif"]
    assert not any((tmp_path / "taken.gif").iterdir())


@pytest.mark.skipif(
    importlib.util.find_spec("imageio_ffmpeg") is not None, reason="imageio-ffmpeg is installed: .mp4 works"
)
def test_mp4_without_ffmpeg_suggests_gif(tmp_path, scene, log):
    with pytest.raises(SmedirlError, match=r"imageio-ffmpeg.*\.gif"):
        render_log(log, scene, tmp_path / "run.mp4")
    assert not any(tmp_path.iterdir())


@pytest.mark.skipif(
    importlib.util.find_spec("imageio_ffmpeg") is None, reason="imageio-ffmpeg (optional) is not installed"
)
def test_mp4_with_ffmpeg(tmp_path, scene, log):
    out = render_log(log, scene, tmp_path / "run.mp4", stride=3)
    with imageio_v2.get_reader(out) as reader:
        frames = [f for f in reader]  # list() asks len(), which is inf for a video stream
    assert len(frames) == len(frame_rows(len(log.time), 3)) and frames[0].shape == (512, 640, 3)


def test_auto_stride_caps_frames():
    for rows in (1, 2, 61, 400, 401, 1201, 5000):
        stride = auto_stride(rows)
        assert len(frame_rows(rows, stride)) <= MAX_AUTO_FRAMES
        assert stride == 1 or len(frame_rows(rows, stride - 1)) > MAX_AUTO_FRAMES


def test_timelapse_grid(tmp_path, scene, log):
    other = run_episode(scene, CROSSING, OrcaPolicy(), SimConfig(timeout=3.0), seed=2)
    out = plot_timelapse(
        {"orca": log, "short": other}, scene, [0.0, 0.4, 1.0], tmp_path / "tl.png", view=(-4.0, 4.0, -3.0, 3.0)
    )
    image = iio.imread(out)[..., :3].astype(int)
    assert image.shape[1] > 1.5 * image.shape[0]  # 3 columns, 2 rows of 4:3 panels
    near = lambda color: np.all(np.abs(image - np.round(np.array(color) * 255)) <= 3, axis=-1)  # noqa: E731
    assert near(ROBOT_COLOR).sum() > 500 and near(HUMAN_COLOR).sum() > 500
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tl.png"]
    with pytest.raises(InputError, match="figure type"):
        plot_timelapse({"orca": log}, scene, [1.0], tmp_path / "tl.gif")
    with pytest.raises(SmedirlError, match=r"fractions must lie in \[0, 1\]"):  # seconds, not fractions
        plot_timelapse({"orca": log}, scene, [0.0, 2.0, 5.0], tmp_path / "tl.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tl.png"]


def test_snapshot_rows_are_fractions_of_the_own_run():
    np.testing.assert_array_equal(snapshot_rows(61, FIFTHS), [0, 15, 30, 45, 60])
    np.testing.assert_array_equal(snapshot_rows(31, FIFTHS), [0, 8, 15, 22, 30])
    np.testing.assert_array_equal(snapshot_rows(3, FIFTHS), [0, 1, 2])  # no row twice
    np.testing.assert_array_equal(snapshot_rows(1, FIFTHS), [0])


def _grid(fig, rows: int) -> np.ndarray:
    """The figure's panels as [rows, cols] (subplots adds them row by row)."""
    return np.array(fig.axes, dtype=object).reshape(rows, -1)


def test_timelapse_rows_span_their_own_runs(scene, log):
    other = run_episode(scene, CROSSING, OrcaPolicy(), SimConfig(timeout=3.0), seed=2)
    tiny = dataclasses.replace(other, **{k: getattr(other, k)[:3] for k in ARRAYS})  # 0.2 s
    logs = {"orca": log, "short": other, "tiny": tiny}
    fig = timelapse_figure(logs, scene, FIFTHS)
    for panels, run in zip(_grid(fig, 3), logs.values()):
        titles = [ax.get_title() for ax in panels if ax.axison]
        times = [float(t.split()[2]) for t in titles]
        assert all(0 <= t <= run.time[-1] + 1e-9 for t in times), titles
        assert np.all(np.diff(times) > 0), titles  # distinct moments, in order
        assert titles[-1] == f"t = {run.time[-1]:.1f} s (end: {run.status})"
        assert not any("end" in t for t in titles[:-1])
    assert [len([a for a in p if a.axison]) for p in _grid(fig, 3)] == [5, 5, 3]  # tiny: 3 rows only


def test_timelapse_labels_and_titles_do_not_overlap(scene, log):
    names = ["orca", "irl:s-medirl_social_s0?sample", "orca-backoff"]
    fig = timelapse_figure({name: log for name in names}, scene, FIFTHS, dpi=100)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    labels = [t for ax in fig.axes for t in ax.texts if t.get_gid() == "row-label"]
    assert [t.get_text().replace("\n", "") for t in labels] == names
    texts = labels + [ax.title for ax in fig.axes]
    boxes = [t.get_window_extent(renderer) for t in texts]
    panels = [ax.get_window_extent(renderer) for ax in fig.axes]
    for k, box in enumerate(boxes):
        assert fig.bbox.containsx(box.x0) and fig.bbox.containsx(box.x1), texts[k].get_text()
        assert fig.bbox.containsy(box.y0) and fig.bbox.containsy(box.y1), texts[k].get_text()
        assert not any(box.overlaps(other) for other in boxes[k + 1 :]), texts[k].get_text()
        assert not any(box.overlaps(panel) for panel in panels), texts[k].get_text()


def test_cli_render_end_to_end(tmp_path, capsys, log):
    save_log(log, tmp_path / "run.npz")
    out = tmp_path / "anim" / "run.gif"
    assert main(["render", str(tmp_path / "run.npz"), "--out", str(out), "--stride", "5"]) == 0
    frames = iio.imread(out, index=None)
    assert len(frames) == len(frame_rows(len(log.time), 5))
    assert "run.gif" in capsys.readouterr().out
    assert sorted(p.name for p in out.parent.iterdir()) == ["run.gif"]


def test_cli_render_uses_scene_name_when_file_is_gone(tmp_path, log):
    meta = {**log.meta, "scene": {"name": "doorway", "source": str(tmp_path / "gone.yaml")}}
    moved = dataclasses.replace(log, meta=meta)
    save_log(moved, tmp_path / "run.npz")
    assert main(["render", str(tmp_path / "run.npz"), "--out", str(tmp_path / "a.gif"), "--stride", "30"]) == 0
    assert (tmp_path / "a.gif").is_file()


def test_cli_render_corrupt_log(tmp_path, capsys, log):
    bad = tmp_path / "broken.npz"
    save_log(log, bad)
    bad.write_bytes(bad.read_bytes()[:200])  # a log cut short, as by a full disk
    out = tmp_path / "out.gif"
    assert main(["render", str(bad), "--out", str(out)]) != 0
    err = capsys.readouterr().err
    assert "broken.npz" in err and "trajectory log" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.npz"]


def test_cli_render_bad_scene_option(tmp_path, capsys, log):
    save_log(log, tmp_path / "run.npz")
    assert (
        main(
            [
                "render",
                str(tmp_path / "run.npz"),
                "--out",
                str(tmp_path / "a.gif"),
                "--scene",
                str(tmp_path / "missing.yaml"),
            ]
        )
        == 2
    )
    assert "missing.yaml" in capsys.readouterr().err
    assert not (tmp_path / "a.gif").exists()


def test_frames_and_timelapses_say_which_disc_is_the_robot(scene, log):
    from smedirl.viz.animate import _FramePainter

    names = ["robot", "human", "goals", "robot's waypoint"]
    legend = _FramePainter(log, scene).ax.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == names
    assert [h.get_color() for h in legend.legend_handles[:2]] == [ROBOT_COLOR, HUMAN_COLOR]
    fig = timelapse_figure({"orca": log, "orca-backoff": log}, scene, FIFTHS, dpi=100)
    fig.canvas.draw()
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == names
    box = legend.get_window_extent(fig.canvas.get_renderer())
    assert fig.bbox.containsy(box.y1)
    titles = [ax.title.get_window_extent() for ax in fig.axes] + [ax.get_window_extent() for ax in fig.axes]
    assert not any(box.overlaps(other) for other in titles)  # above the panels and their titles
