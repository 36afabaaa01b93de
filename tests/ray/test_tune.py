"""`smedirl tune` on a local Ray: a tiny search finishes, ranks its trials on val and resumes."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from smedirl.cli import main
from smedirl.config_file import read_overrides
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig

pytest.importorskip("ray")

SPACE = "train.extrapolate_radius: {uniform: [8.0, 20.0]}\nplan_horizon: {choice: [10, 20]}\n"


def _argv(space: Path, out: Path, suite: Path) -> list[str]:
    """A tiny search: 2 trials x 2 seeds of 1 epoch on 2 demonstrations, scored on one episode."""
    tiny = ["--demos", "2", "--epochs", "1", "--corrections", "0", "--val-episodes", str(suite)]
    return ["tune", "--space", str(space), "--out", str(out), "--trials", "2", "--seeds", "2", *tiny]


@pytest.fixture
def one_episode(two_episodes, tmp_path) -> Path:
    """The conflict episode of `two_episodes` alone."""
    from smedirl.episodes import load_suite, write_suite
    from smedirl.scene import load_scene

    scene = load_scene("doorway")
    path = tmp_path / "one.yaml"
    write_suite(path, scene, load_suite(str(two_episodes), scene)[:1])
    return path


def _rows(out: Path) -> list[dict]:
    return list(csv.DictReader(open(out / "tune.csv")))


@pytest.mark.slow
def test_a_tiny_search_ranks_its_trials_on_val_and_a_rerun_resumes_it(local_ray, one_episode, tmp_path):
    space, out = tmp_path / "space.yaml", tmp_path / "tune"
    space.write_text(SPACE)
    assert main(_argv(space, out, one_episode)) == 0
    rows = _rows(out)
    assert len(rows) == 2 and len({r["trial"] for r in rows}) == 2
    first = rows[0]
    assert first["seeds_done"] == "2" and float(first["score"]) >= max(
        float(r["score"]) for r in rows if r["seeds_done"] == "2"
    )
    assert float(first["worst_success"]) == min(float(first["s0_success"]), float(first["s1_success"]))
    table = (out / "tune.md").read_text()
    assert "| 1 | " + first["trial"] in table and "seed 1" in table and "best.yaml" in table
    best = read_overrides(out / "best.yaml", StudyConfig(), STUDY_FLAGS_SKIP)
    assert best.train.extrapolate_radius == pytest.approx(float(first["train.extrapolate_radius"]))
    assert best.plan_horizon == int(first["plan_horizon"]) and best.train.epochs == 1 and best.demos == 2
    trained = sorted(out.glob("trials/*/seed*/runs/*/metrics.csv"))
    stamps = [p.stat().st_mtime_ns for p in trained]
    assert main(_argv(space, out, one_episode)) == 0  # finished: resumed, nothing retrained
    assert _rows(out) == rows and [p.stat().st_mtime_ns for p in trained] == stamps
    other = tmp_path / "other.yaml"
    other.write_text("plan_horizon: {choice: [10, 30]}\n")
    assert main(_argv(other, out, one_episode)) == 2  # another search in the same folder: refused


@pytest.mark.slow
def test_a_killed_search_resumes_without_retraining_finished_seeds(local_ray, one_episode, tmp_path):
    space, out = tmp_path / "space.yaml", tmp_path / "tune"
    space.write_text(SPACE)
    script = "import sys; from smedirl.cli import main; sys.exit(main(sys.argv[1:]))"
    argv = [sys.executable, "-c", script, *_argv(space, out, one_episode), "--workers", "2"]
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while not list(out.glob("trials/*/seeds.json")) and time.monotonic() < deadline:
            time.sleep(0.5)
        time.sleep(1)
        os.killpg(proc.pid, signal.SIGKILL)
    finally:
        proc.kill()
        proc.wait()
    journalled = {p.parent.name for p in out.glob("trials/*/seeds.json")}  # trials with seed 0 done
    seed0 = [p for p in sorted(out.glob("trials/*/seed0/runs/*/metrics.csv")) if p.parts[-5] in journalled]
    assert seed0 and not (out / "tune.md").exists()
    stamps = {p: p.stat().st_mtime_ns for p in seed0}
    assert main(_argv(space, out, one_episode)) == 0
    rows = _rows(out)
    assert len(rows) == 2 and any(r["seeds_done"] == "2" for r in rows)
    assert journalled <= {r["trial"] for r in rows}  # the same trials, resumed
    assert {p: p.stat().st_mtime_ns for p in seed0} == stamps
