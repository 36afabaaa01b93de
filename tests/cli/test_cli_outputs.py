"""--out through the CLI: a user's files survive, foreign folders and files are refused before
any work, one writer per folder, and Ctrl-C / SIGTERM end cleanly."""

from __future__ import annotations

import csv
import json
import os
import signal

import numpy as np
import pytest
from cliproc import start_cli, wait_for

from smedirl.cli import main
from smedirl.episodes import EpisodeDistribution, sample_episode, write_suite
from smedirl.io_utils import MARKER
from smedirl.metrics import HUMAN_METRIC_NAMES
from smedirl.scene import load_scene


def _simulate(suite, out, *extra):
    return [
        "simulate",
        "--episodes",
        str(suite),
        "--policy",
        "orca",
        "--runs",
        "1",
        "--workers",
        "1",
        "--out",
        str(out),
        *extra,
    ]


def _staging(out) -> list[str]:
    """Staging folders and lock files beside `out`."""
    return [p.name for p in out.parent.iterdir() if p.name.startswith(f".{out.name}.")]


@pytest.fixture
def no_work(monkeypatch):
    """Replaces the simulation: the list of its calls stays empty if nothing started."""
    calls = []
    monkeypatch.setattr("smedirl.cli.simulate.evaluate", lambda *a, **k: calls.append(a))
    return calls


def test_a_users_files_survive_and_a_former_evaluate_folder_loses_its_figures(tmp_path, small_suite):
    out = tmp_path / "out"
    assert main(["evaluate", *_simulate(small_suite, out)[1:]]) == 0
    assert (out / "figures").is_dir()
    (out / "notes.txt").write_text("mine")
    (out / "mine").mkdir()
    assert main(_simulate(small_suite, out)) == 0
    names = {p.name for p in out.iterdir()}
    assert names == {MARKER, "logs", "metrics.csv", "humans.csv", "summary.json", "summary.md", "notes.txt", "mine"}
    assert json.loads((out / MARKER).read_text())["command"] == "simulate"
    assert (out / "notes.txt").read_text() == "mine" and _staging(out) == []


def test_a_foreign_folder_is_refused_before_any_work(tmp_path, small_suite, capsys, no_work):
    out = tmp_path / "results"
    (out / "logs").mkdir(parents=True)
    (out / "logs" / "my.log").write_text("mine")
    assert main(_simulate(small_suite, out)) == 2 and not no_work
    err = capsys.readouterr().err
    assert err.startswith(f"smedirl: error: {out}: exists, is not empty and was not written by smedirl")
    assert "--overwrite" in err and err.count("\n") == 1
    assert [p.name for p in out.iterdir()] == ["logs"] and _staging(out) == []


def test_overwrite_replaces_only_what_smedirl_writes(tmp_path, small_suite):
    out = tmp_path / "results"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    (out / "metrics.csv").write_text("mine")
    (out / "figures").mkdir()
    assert main(_simulate(small_suite, out, "--overwrite")) == 0
    assert (out / "thesis.tex").read_text() == "mine" and (out / "figures").is_dir()
    assert len(list(csv.DictReader(open(out / "metrics.csv")))) == 2
    entries = ["humans.csv", "logs", "metrics.csv", "summary.json", "summary.md"]
    assert json.loads((out / MARKER).read_text())["entries"] == entries


def test_humans_csv_has_a_row_per_human_of_every_run(tmp_path, capsys):
    """Two episodes of two and three humans, two runs each: 10 rows, in the order of metrics.csv."""
    scene, rng = load_scene("doorway"), np.random.default_rng(1)
    episodes = [sample_episode(scene, rng, f"crowd-{n}", True, dist=EpisodeDistribution(humans=(n, n))) for n in (2, 3)]
    suite = tmp_path / "crowds.yaml"
    write_suite(suite, scene, episodes)
    out = tmp_path / "out"
    assert main(_simulate(suite, out, "--runs", "2")) == 0  # the last --runs counts
    assert "humans.csv" in capsys.readouterr().out
    runs = list(csv.DictReader(open(out / "metrics.csv")))
    rows = list(csv.DictReader(open(out / "humans.csv")))
    assert list(rows[0]) == HUMAN_METRIC_NAMES
    keys = [(r["episode"], r["run"]) for r in runs]
    assert [(r["episode"], r["run"], r["human"]) for r in rows] == [
        (e, k, str(h)) for e, k in keys for h in range(2 if e == "crowd-2" else 3)
    ]
    for run in runs:
        mine = [r for r in rows if (r["episode"], r["run"]) == (run["episode"], run["run"])]
        assert float(run["min_distance"]) == min(float(r["min_distance"]) for r in mine)
        assert float(run["human_path"]) == pytest.approx(sum(float(r["human_path"]) for r in mine))


@pytest.mark.parametrize("command", ["simulate", "demos", "diagnose"])
def test_out_as_a_file_fails_before_any_work_with_one_line(tmp_path, small_suite, capsys, no_work, command):
    file = tmp_path / "a.txt"
    file.write_text("x")
    argv = {
        "simulate": _simulate(small_suite, file),
        "demos": ["demos", "--count", "1", "--out", str(file)],
        "diagnose": ["diagnose", "--episodes", str(small_suite), "--policy", "orca", "--out", str(file)],
    }[command]
    assert main(argv) == 2 and not no_work
    err = capsys.readouterr().err
    assert err == f"smedirl: error: {file}: exists and is not a folder\n"
    assert file.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_the_current_folder_is_refused_when_not_empty(tmp_path, small_suite, capsys, monkeypatch, no_work):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.txt").write_text("mine")
    for out in ("", "."):
        assert main(_simulate(small_suite, out)) == 2 and not no_work
        assert str(tmp_path) in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["mine.txt"]


def _long_simulation(suite, out):
    """40 runs in two workers: a few seconds."""
    return ["simulate", "--episodes", suite, "--policy", "orca", "--runs", "20", "--workers", "2", "--out", out]


def _staged_logs(out) -> bool:
    """Whether a staging folder beside `out` holds a log yet."""
    return any(p.name.endswith(".tmp") and any(p.rglob("*.npz")) for p in out.parent.glob(f".{out.name}.*"))


def test_two_simulations_on_one_out_one_wins_the_other_is_refused(tmp_path, small_suite):
    out = tmp_path / "out"
    first = start_cli(*_long_simulation(small_suite, out), group=True)
    try:
        wait_for(lambda: _staged_logs(out), first)
        os.killpg(first.pid, signal.SIGSTOP)  # it holds the folder while the second one tries
        second = start_cli("simulate", "--episodes", small_suite, "--policy", "orca-backoff", "--out", out)
        _, err = second.communicate(timeout=120)
        os.killpg(first.pid, signal.SIGCONT)
        assert second.returncode == 2 and err == f"smedirl: error: {out}: in use by another smedirl process " + (
            "(wait for it, or choose another --out)\n"
        )
        first.communicate(timeout=300)
    finally:
        os.killpg(first.pid, signal.SIGCONT)
        first.kill()
    assert first.returncode == 0
    assert set(json.loads((out / "summary.json").read_text())) == {"orca"}  # nothing of the second
    assert len(list(csv.DictReader(open(out / "metrics.csv")))) == 40
    assert len(list(csv.DictReader(open(out / "humans.csv")))) == 40  # one human per run, back from both workers
    assert [p.name for p in (out / "logs").iterdir()] == ["orca"] and _staging(out) == []


@pytest.mark.parametrize("signum, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_ctrl_c_and_sigterm_exit_with_one_line_and_remove_the_staging(tmp_path, small_suite, signum, code):
    out = tmp_path / "out"
    proc = start_cli(*_long_simulation(small_suite, out), group=True)
    try:
        wait_for(lambda: _staged_logs(out), proc)
        if signum == signal.SIGINT:
            os.killpg(proc.pid, signum)  # as Ctrl-C does: the whole group, workers included
        else:
            proc.send_signal(signum)  # as `kill` does: the parent alone
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == code and "Traceback" not in err
    lines = err.strip().splitlines()
    assert lines[-1] == "smedirl: interrupted" and all("simulating" in line for line in lines[:-1]), err
    assert not out.exists() and _staging(out) == []


def test_the_staging_of_a_killed_run_is_removed_by_the_next_run(tmp_path, small_suite):
    out = tmp_path / "out"
    proc = start_cli(*_long_simulation(small_suite, out), group=True)
    try:
        wait_for(lambda: _staged_logs(out), proc)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert any(name.endswith(".tmp") for name in _staging(out))  # what a SIGKILL leaves
    assert main(_simulate(small_suite, out)) == 0
    assert _staging(out) == [] and len(list(csv.DictReader(open(out / "metrics.csv")))) == 2
