"""Hostile CSV demonstrations: one error, or an imported log that is physical and of its episode."""

from __future__ import annotations

import numpy as np
from fuzzkit import assert_one_error, byte_mutations, fuzz, only_touching
from hypothesis import event, given
from hypothesis import strategies as st

from recordings import FREE, free_recording
from smedirl.demos import HUMAN_SPEED_JITTER, MATCH_TOLERANCE, MAX_DEMO_SECONDS, SPEED_SLACK, csv_columns, import_csv
from smedirl.episodes import Episode, Human
from smedirl.errors import InputError
from smedirl.features import irl_free
from smedirl.scene import load_scene
from smedirl.sim import SimConfig

SCENE = load_scene("doorway")
COLUMNS = ["time", "robot_x", "robot_y", "human_x", "human_y"]
#: FREE with a second human walking south in the west room (0-3 s), and its columns.
PAIR = Episode("pair", FREE.robot_start, FREE.robot_goal, (*FREE.humans, Human([-1.5, 2.8], [-1.5, 1.6])), False)
PAIR_COLUMNS = list(csv_columns(2))


def pair_recording(step: float) -> np.ndarray:
    """A physical recording of PAIR every `step` s: FREE's, then the second human's x, y."""
    rows = free_recording(step)
    walk = np.clip(rows[:, 0] / 3.0, 0.0, 1.0)
    return np.column_stack([rows, np.full_like(walk, -1.5), 2.8 - 1.2 * walk])


def to_csv(header: list[str], rows) -> bytes:
    return ("\n".join([",".join(header)] + [",".join(str(v) for v in r) for r in rows]) + "\n").encode()


@st.composite
def perturbed(draw, recording=free_recording) -> np.ndarray:
    """The recording with some of: noise, a jump, a shift, a time stretch, rows dropped,
    non-finite cells."""
    rows = recording(draw(st.sampled_from([0.1, 0.5, 1.0])))
    with np.errstate(over="ignore", invalid="ignore"):  # 1e300 cells, stretched: the test's own data
        return _perturbations(draw, rows)


def _perturbations(draw, rows: np.ndarray) -> np.ndarray:
    width = rows.shape[1]
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["noise", "jump", "shift", "stretch", "drop", "cell"]))
        if kind == "noise":
            rows[:, 1:] += np.random.default_rng(draw(st.integers(0, 99))).normal(
                0, draw(st.sampled_from([0.01, 0.1, 1])), rows[:, 1:].shape
            )
        elif kind == "jump":
            rows[draw(st.integers(1, len(rows) - 1)) :, draw(st.integers(1, width - 1))] += draw(st.floats(-3, 3))
        elif kind == "shift":
            rows[:, draw(st.sampled_from(range(1, width, 2))) + draw(st.integers(0, 1))] += draw(st.floats(-1, 1))
        elif kind == "stretch":
            rows[:, 0] *= draw(st.sampled_from([0.01, 0.3, 3.0, 1e9]))
        elif kind == "drop" and len(rows) > 2:
            rows = np.delete(rows, draw(st.integers(0, len(rows) - 1)), axis=0)
        else:
            rows[draw(st.integers(0, len(rows) - 1)), draw(st.integers(0, width - 1))] = draw(
                st.sampled_from([np.nan, np.inf, 1e300])
            )
    return rows


def headers(columns: list[str]):
    """Mostly the right columns, some permuted, some a jumble of them and others."""
    return st.one_of(
        st.just(columns),
        st.just(columns),
        st.just(columns),
        st.permutations(columns),
        st.lists(st.sampled_from(columns + ["extra", "Time", "", "human_x", "human2_x"]), min_size=0, max_size=9),
    )


def import_or_error(path, episode=FREE):
    """import_csv(path): a checked log, or one InputError naming the file."""
    try:
        log = import_csv(path, SCENE, episode)
    except InputError as err:
        assert_one_error(err, path)
        event(f"rejected: {err.field}")
        return None
    event("accepted")
    check_physical(log, episode)
    return log


def check_physical(log, episode) -> None:
    """What an accepted import promises (docs/formats.md, demonstration folder), for the robot
    and every human."""
    config = SimConfig()
    assert np.allclose(np.diff(log.time), 0.1) and log.time[-1] <= MAX_DEMO_SECONDS + 1e-6
    assert log.humans == len(episode.humans)
    agents = [(log.robot_position, config.robot_max_speed, SCENE.robot_radius, episode.robot_start, episode.robot_goal)]
    agents += [
        (log.human_position[:, k], HUMAN_SPEED_JITTER * h.speed, SCENE.human_radius, h.start, h.goal)
        for k, h in enumerate(episode.humans)
    ]
    for pos, top, radius, start, goal in agents:
        assert np.isfinite(pos).all()
        assert (np.linalg.norm(np.diff(pos, axis=0), axis=1) / 0.1 <= SPEED_SLACK * top + 1e-9).all()
        assert (SCENE.clearance_at(pos) >= radius - config.collision_tolerance).all()
        assert np.linalg.norm(pos[0] - start) <= MATCH_TOLERANCE and np.linalg.norm(pos[-1] - goal) <= MATCH_TOLERANCE
    centres = np.linalg.norm(log.robot_position[:, None] - log.human_position, axis=-1)
    gap = centres - SCENE.robot_radius - SCENE.human_radius
    assert gap.min() >= -config.collision_tolerance and log.status in ("success", "timeout")
    cells = SCENE.window.to_cell(log.robot_position)
    inside = SCENE.window.contains(cells)
    assert irl_free(SCENE)[cells[inside, 0], cells[inside, 1]].any()


def _fit(rows: np.ndarray, width: int) -> np.ndarray:
    """The first `width` columns of `rows`, padded with copies of the time column."""
    return (
        rows[:, :width] if width <= rows.shape[1] else np.column_stack([rows] + [rows[:, :1]] * (width - rows.shape[1]))
    )


@fuzz(200)
@given(rows=perturbed(), header=headers(COLUMNS))
def test_structured_csv(tmp_path, rows, header):
    path = tmp_path / "demo.csv"
    path.write_bytes(to_csv(header, _fit(rows, len(header))))
    with only_touching(tmp_path):
        import_or_error(path)


@fuzz(100)
@given(rows=perturbed(pair_recording), header=headers(PAIR_COLUMNS))
def test_structured_csv_of_two_humans(tmp_path, rows, header):
    path = tmp_path / "demo.csv"
    path.write_bytes(to_csv(header, _fit(rows, len(header))))
    with only_touching(tmp_path):
        import_or_error(path, PAIR)


def test_the_unperturbed_recordings_are_accepted(tmp_path):
    """The fuzzed recordings start physical: a rejection is the perturbation's doing."""
    (tmp_path / "one.csv").write_bytes(to_csv(COLUMNS, free_recording(0.5)))
    (tmp_path / "two.csv").write_bytes(to_csv(PAIR_COLUMNS, pair_recording(0.5)))
    for name, episode in (("one.csv", FREE), ("two.csv", PAIR)):
        check_physical(import_csv(tmp_path / name, SCENE, episode), episode)


@fuzz(120)
@given(data=byte_mutations(to_csv(COLUMNS, free_recording(1.0))))
def test_mutated_csv_bytes(tmp_path, data):
    path = tmp_path / "demo.csv"
    path.write_bytes(data)
    with only_touching(tmp_path):
        import_or_error(path)
