"""Animations and time-lapses of real runs with one to four humans, and `smedirl render` end to end."""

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
from smedirl.episodes import MAX_HUMANS, Episode, Human, validate_episode
from smedirl.errors import InputError, SmedirlError
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, load_log, run_episode, save_log
from smedirl.sim.log import ARRAYS
from smedirl.viz import HUMAN_COLOR, ROBOT_COLOR, frame_rows, plot_timelapse, render_log
from smedirl.viz.animate import HUMAN_COLORS, _FramePainter, render_frame
from smedirl.viz.timelapse import snapshot_rows, timelapse_figure

#: The human walks from the start (no delay) while the robot crosses: both move in every frame.
CROSSING = Episode("crossing", [-3.5, -0.8], [3.5, 0.8], (Human([3.5, -1.0], [-3.5, 0.8], 4.0, 1.0),), False)
#: Four humans crossing the robot's way: through the door, from the north east, and north-south
#: on either side of the wall.
CROWD = Episode(
    "crowd",
    [-3.5, -0.8],
    [3.5, 0.8],
    (
        Human([3.5, -1.0], [-3.5, 0.8], 0.0, 1.0),
        Human([3.5, 2.5], [-3.0, -1.5], 0.5, 1.1),
        Human([-1.0, 3.0], [-1.0, -3.0], 0.0, 0.9),
        Human([2.0, -3.0], [2.0, 3.0], 0.0, 1.0),
    ),
)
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
        robot, human = log.robot_position[i], log.human_position[i, 0]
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
    human_goal = np.array(log.meta["episode"]["humans"][0]["goal"])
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


@pytest.fixture(scope="module")
def crowd_log(scene):
    """A real 5 s ORCA run among the four humans of CROWD (51 rows)."""
    validate_episode(CROWD, scene)
    return run_episode(scene, CROWD, OrcaPolicy(), SimConfig(timeout=5.0), seed=1)


def _apart(log, i: int, k: int) -> bool:
    """Whether human k's disc at row i touches no other agent's (its centre shows its colour)."""
    others = [log.robot_position[i], *(log.human_position[i, m] for m in range(log.humans) if m != k)]
    return all(np.linalg.norm(log.human_position[i, k] - p) > 0.7 for p in others)


def test_human_colors_are_distinct_and_enough():
    assert len(HUMAN_COLORS) == MAX_HUMANS and HUMAN_COLORS[0] == HUMAN_COLOR
    colors = np.array([ROBOT_COLOR, *HUMAN_COLORS]) * 255
    gaps = np.abs(colors[:, None] - colors[None]).max(axis=-1) + 1000 * np.eye(len(colors))
    assert gaps.min() > 60  # far beyond the drawing's rounding


def test_every_human_is_drawn_in_its_colour_with_its_goal(tmp_path, scene, crowd_log):
    log = crowd_log
    frames = iio.imread(render_log(log, scene, tmp_path / "crowd.gif", stride=10), index=None)
    rows = frame_rows(len(log.time), 10)
    checked = 0
    for frame, i in zip(frames, rows):
        assert is_color(pixel(frame, scene, log.robot_position[i]), ROBOT_COLOR), i
        for k in range(log.humans):
            if _apart(log, i, k):
                assert is_color(pixel(frame, scene, log.human_position[i, k]), HUMAN_COLORS[k]), (i, k)
                checked += 1
    assert checked >= 3 * len(rows)
    for k, human in enumerate(CROWD.humans):  # the goals' stars, in the human's colour
        assert is_color(pixel(frames[0], scene, human.goal), HUMAN_COLORS[k]), k
    legend = _FramePainter(log, scene).ax.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == [
        "robot",
        "human 0",
        "human 1",
        "human 2",
        "human 3",
        "goals",
        "robot's waypoint",
    ]
    assert [h.get_color() for h in legend.legend_handles[1:5]] == list(HUMAN_COLORS)


def test_every_human_moves_along_its_own_path(scene, crowd_log):
    log = crowd_log
    first, last = render_frame(log, scene, 0), render_frame(log, scene, -1)
    for k in range(log.humans):
        start, end = log.human_position[0, k], log.human_position[-1, k]
        assert np.linalg.norm(end - start) > 1.0, k
        if _apart(log, 0, k):
            assert is_color(pixel(first, scene, start), HUMAN_COLORS[k]), k
        if _apart(log, len(log.time) - 1, k):
            assert not is_color(pixel(last, scene, start), HUMAN_COLORS[k]), k  # only its trail is left there


def test_a_version_1_episode_meta_draws_alike(scene, log, tmp_path):
    meta = dict(log.meta)
    episode = dict(meta["episode"])
    (episode["human"],) = episode.pop("humans")  # as a version 1 log holds it
    old = dataclasses.replace(log, meta=meta | {"episode": episode})
    np.testing.assert_array_equal(render_frame(old, scene, 30), render_frame(log, scene, 30))
    save_log(dataclasses.replace(log, meta=meta | {"episode": CROWD.to_dict()}), tmp_path / "wrong.npz")
    with pytest.raises(InputError, match=r"meta.episode.humans.*4 humans, but the log's arrays have 1"):
        load_log(tmp_path / "wrong.npz")


def test_timelapse_of_several_humans_names_each_and_fits(tmp_path, scene, log, crowd_log):
    fig = timelapse_figure({"crowd": crowd_log, "single": log}, scene, FIFTHS, dpi=100)
    fig.canvas.draw()
    (legend,) = fig.legends
    names = ["robot", "human 0", "human 1", "human 2", "human 3", "goals", "robot's waypoint"]
    assert [t.get_text() for t in legend.get_texts()] == names
    renderer = fig.canvas.get_renderer()
    box = legend.get_window_extent(renderer)
    assert fig.bbox.containsy(box.y1) and fig.bbox.containsy(box.y0)
    panels = [ax.title.get_window_extent(renderer) for ax in fig.axes] + [ax.get_window_extent() for ax in fig.axes]
    assert not any(box.overlaps(other) for other in panels)  # both legend lines above the panels
    image = iio.imread(plot_timelapse({"crowd": crowd_log}, scene, FIFTHS, tmp_path / "crowd.png"))[..., :3]
    near = lambda color: np.all(np.abs(image.astype(int) - np.round(np.array(color) * 255)) <= 3, axis=-1)  # noqa: E731
    assert all(near(color).sum() > 200 for color in HUMAN_COLORS)


def test_cli_render_of_a_crowd(tmp_path, crowd_log):
    save_log(crowd_log, tmp_path / "crowd.npz")
    out = tmp_path / "crowd.gif"
    assert main(["render", str(tmp_path / "crowd.npz"), "--out", str(out), "--stride", "25"]) == 0
    first = iio.imread(out, index=0)
    scene = load_scene("doorway")
    for k in range(crowd_log.humans):  # every human at its start, in its colour
        assert is_color(pixel(first, scene, crowd_log.human_position[0, k]), HUMAN_COLORS[k]), k
