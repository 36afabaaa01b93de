"""Hostile CSV demonstrations: one error, or an imported log that is physical and of its episode."""

from __future__ import annotations

import numpy as np
from fuzzkit import assert_one_error, byte_mutations, fuzz, only_touching
from hypothesis import event, given
from hypothesis import strategies as st

from recordings import FREE, free_recording
from smedirl.demos import MATCH_TOLERANCE, MAX_DEMO_SECONDS, SPEED_SLACK, import_csv
from smedirl.errors import InputError
from smedirl.features import irl_free
from smedirl.scene import load_scene
from smedirl.sim import SimConfig

SCENE = load_scene("doorway")
COLUMNS = ["time", "robot_x", "robot_y", "human_x", "human_y"]


def to_csv(header: list[str], rows) -> bytes:
    return ("\n".join([",".join(header)] + [",".join(str(v) for v in r) for r in rows]) + "\n").encode()


@st.composite
def perturbed(draw) -> np.ndarray:
    """The recording with some of: noise, a jump, a shift, a time stretch, rows dropped,
    non-finite cells."""
    rows = free_recording(draw(st.sampled_from([0.1, 0.5, 1.0])))
    with np.errstate(over="ignore", invalid="ignore"):  # 1e300 cells, stretched: the test's own data
        return _perturbations(draw, rows)


def _perturbations(draw, rows: np.ndarray) -> np.ndarray:
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["noise", "jump", "shift", "stretch", "drop", "cell"]))
        if kind == "noise":
            rows[:, 1:] += np.random.default_rng(draw(st.integers(0, 99))).normal(
                0, draw(st.sampled_from([0.01, 0.1, 1])), rows[:, 1:].shape
            )
        elif kind == "jump":
            rows[draw(st.integers(1, len(rows) - 1)) :, draw(st.integers(1, 4))] += draw(st.floats(-3, 3))
        elif kind == "shift":
            rows[:, draw(st.sampled_from([1, 3])) + draw(st.integers(0, 1))] += draw(st.floats(-1, 1))
        elif kind == "stretch":
            rows[:, 0] *= draw(st.sampled_from([0.01, 0.3, 3.0, 1e9]))
        elif kind == "drop" and len(rows) > 2:
            rows = np.delete(rows, draw(st.integers(0, len(rows) - 1)), axis=0)
        else:
            rows[draw(st.integers(0, len(rows) - 1)), draw(st.integers(0, 4))] = draw(
                st.sampled_from([np.nan, np.inf, 1e300])
            )
    return rows


headers = st.one_of(
    st.just(COLUMNS),
    st.just(COLUMNS),
    st.just(COLUMNS),
    st.permutations(COLUMNS),
    st.lists(st.sampled_from(COLUMNS + ["extra", "Time", ""]), min_size=0, max_size=7),
)


def import_or_error(path):
    """import_csv(path): a checked log, or one InputError naming the file."""
    try:
        log = import_csv(path, SCENE, FREE)
    except InputError as err:
        assert_one_error(err, path)
        event(f"rejected: {err.field}")
        return None
    event("accepted")
    check_physical(log)
    return log


def check_physical(log) -> None:
    """What an accepted import promises (docs/formats.md, demonstration folder)."""
    config = SimConfig()
    assert np.allclose(np.diff(log.time), 0.1) and log.time[-1] <= MAX_DEMO_SECONDS + 1e-6
    tops = {"robot": config.robot_max_speed, "human": 1.2 * FREE.human_speed}
    for who, pos, radius, start, goal in (
        ("robot", log.robot_position, SCENE.robot_radius, FREE.robot_start, FREE.robot_goal),
        ("human", log.human_position, SCENE.human_radius, FREE.human_start, FREE.human_goal),
    ):
        assert np.isfinite(pos).all()
        assert (np.linalg.norm(np.diff(pos, axis=0), axis=1) / 0.1 <= SPEED_SLACK * tops[who] + 1e-9).all(), who
        assert (SCENE.clearance_at(pos) >= radius - config.collision_tolerance).all(), who
        assert np.linalg.norm(pos[0] - start) <= MATCH_TOLERANCE and np.linalg.norm(pos[-1] - goal) <= MATCH_TOLERANCE
    gap = np.linalg.norm(log.robot_position - log.human_position, axis=1) - SCENE.robot_radius - SCENE.human_radius
    assert gap.min() >= -config.collision_tolerance and log.status in ("success", "timeout")
    cells = SCENE.window.to_cell(log.robot_position)
    inside = SCENE.window.contains(cells)
    assert irl_free(SCENE)[cells[inside, 0], cells[inside, 1]].any()


@fuzz(200)
@given(rows=perturbed(), header=headers)
def test_structured_csv(tmp_path, rows, header):
    path = tmp_path / "demo.csv"
    width = len(header)
    path.write_bytes(
        to_csv(header, rows[:, :width] if width <= 5 else np.column_stack([rows] + [rows[:, :1]] * (width - 5)))
    )
    with only_touching(tmp_path):
        import_or_error(path)


@fuzz(120)
@given(data=byte_mutations(to_csv(COLUMNS, free_recording(1.0))))
def test_mutated_csv_bytes(tmp_path, data):
    path = tmp_path / "demo.csv"
    path.write_bytes(data)
    with only_touching(tmp_path):
        import_or_error(path)
