"""The IRL policy's plans in the trajectory log: recorded with log_plans=1, saved, read back,
optional (old logs load) and validated like every other array."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest

from smedirl.agents import make_policy
from smedirl.errors import InputError
from smedirl.sim import SimConfig, load_log, run_episode, save_log
from smedirl.sim.log import ARRAYS, PLAN_ARRAYS


def test_plans_are_the_replans_of_the_run(irl_log_path, scene):
    log = load_log(irl_log_path)
    plans = log.plans
    assert plans is not None and plans.grid == scene.window
    p = len(plans.time)
    assert p > 5 and plans.path.shape == (p, 5, 2) and plans.reward.shape == (p, 60, 60)
    assert plans.reward.dtype == np.float32
    rows = np.searchsorted(log.time, plans.time)
    assert np.array_equal(log.time[rows], plans.time)  # at row times, every policy period
    assert np.allclose(np.diff(plans.time), 0.2)
    here = scene.window.to_world(scene.window.to_cell(log.robot_position[rows]))
    assert np.array_equal(plans.path[:, 0], here)  # each plan starts in the robot's cell
    steps = np.abs(np.diff(scene.window.to_cell(plans.path), axis=1)).max()
    assert steps <= 1  # one cell a step (8-connected or stay)


def test_no_plans_without_the_option(irl_run, scene, two_episodes):
    config = SimConfig(timeout=1.0)
    assert run_episode(scene, two_episodes[1], make_policy(f"irl:{irl_run}"), config).plans is None
    with_plans = run_episode(scene, two_episodes[1], make_policy(f"irl:{irl_run}?log_plans=1"), config)
    assert with_plans.plans is not None and len(with_plans.plans.time) == 5


def test_bad_option_value_names_it(irl_run):
    with pytest.raises(InputError, match=r"option log_plans: must be in \[0, 1\], got 2"):
        make_policy(f"irl:{irl_run}?log_plans=2")


def test_save_load_round_trip_and_old_logs(irl_log_path, sim_folder, tmp_path):
    log = load_log(irl_log_path)
    save_log(log, tmp_path / "again.npz")
    again = load_log(tmp_path / "again.npz")
    for name in ("time", "path", "reward"):
        assert np.array_equal(getattr(again.plans, name), getattr(log.plans, name))
    assert again.plans.grid == log.plans.grid
    old = sim_folder / "logs" / "orca" / "test-01_run0.npz"
    with np.load(old) as data:
        assert not set(PLAN_ARRAYS) & set(data.files)  # a log as version 1 always wrote them
    assert load_log(old).plans is None


def _rewrite(source, target, **changes):
    """`source`'s npz with arrays replaced (None: removed)."""
    with np.load(source) as data:
        arrays = {k: data[k] for k in data.files}
    for key, value in changes.items():
        if value is None:
            arrays.pop(key)
        else:
            arrays[key] = value
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    target.write_bytes(buffer.getvalue())
    return target


def _per_replan(arrays: dict, resolutions: list[float]) -> np.ndarray:
    """A per-replan plan_grid [P, 3] whose first replans have these resolutions."""
    grid = np.tile(arrays["plan_grid"], (len(arrays["plan_time"]), 1))
    grid[: len(resolutions), 2] = resolutions
    return grid


@pytest.mark.parametrize(
    ("change", "field", "message"),
    [
        (lambda a: {"plan_grid": None}, "plan_grid", "missing"),
        (lambda a: {"plan_path": a["plan_path"][:, :, :1]}, "plan_path", r"expected shape \[\d+, K, 2\]"),
        (lambda a: {"plan_reward": a["plan_reward"][:-1]}, "plan_reward", "expected shape"),
        (lambda a: {"plan_reward": np.full_like(a["plan_reward"], np.nan)}, "plan_reward", "NaN or inf"),
        (lambda a: {"plan_time": a["plan_time"][::-1].copy()}, "plan_time", "must not decrease"),
        (lambda a: {"plan_grid": np.array([0.0, 0.0, 0.0])}, "plan_grid", "resolution > 0"),
        (lambda a: {"plan_grid": np.tile(a["plan_grid"], (2, 1))}, "plan_grid", "one per replan"),
        (lambda a: {"plan_grid": _per_replan(a, [0.1, 0.2])}, "plan_grid", "the same resolution"),
        (lambda a: {"plan_grid": _per_replan(a, [0.1, np.inf])}, "plan_grid", "finite"),
        (lambda a: {"plan_time": np.array(["x"] * len(a["plan_time"]))}, "plan_time", "expected numbers"),
        (lambda a: {"plan_time": np.float64(0.0)}, "plan_time", r"expected shape \[P\], got \[\]"),
    ],
)
def test_bad_plan_arrays_name_file_and_field(irl_log_path, tmp_path, change, field, message):
    with np.load(irl_log_path) as data:
        arrays = {k: data[k] for k in PLAN_ARRAYS}
    bad = _rewrite(irl_log_path, tmp_path / "bad.npz", **change(arrays))
    with pytest.raises(InputError, match=message) as err:
        load_log(bad)
    assert err.value.source == str(bad) and err.value.field == field


def test_log_arrays_unchanged(irl_log_path):
    with zipfile.ZipFile(irl_log_path) as z:
        names = {n.removesuffix(".npy") for n in z.namelist()}
    assert names == {"format", "version", "meta", *ARRAYS, *PLAN_ARRAYS}
