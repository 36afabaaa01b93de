"""The command line end to end: simulate, episodes, bench, reproduce; bad input fails cleanly."""

import csv
import json

import pytest

from smedirl.cli import main
from smedirl.episodes import load_suite
from smedirl.scene import load_scene


def test_simulate_writes_metrics_summary_and_logs(tmp_path, small_suite, capsys):
    out = tmp_path / "out"
    rc = main(
        [
            "simulate",
            "--episodes",
            str(small_suite),
            "--policy",
            "orca",
            "--policy",
            "orca-backoff",
            "--runs",
            "2",
            "--seed",
            "0",
            "--workers",
            "1",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    rows = list(csv.DictReader(open(out / "metrics.csv")))
    assert len(rows) == 2 * 2 * 2
    assert {"episode", "run", "policy", "success", "human_delay", "deadlock_end"} <= set(rows[0])
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary) == {"orca", "orca-backoff"} and summary["orca"]["runs"] == 4
    assert len(list((out / "logs" / "orca").glob("*.npz"))) == 4
    assert "| orca |" in (out / "summary.md").read_text()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no staging left


def test_parallel_workers_give_the_same_metrics(tmp_path, small_suite):
    args = ["simulate", "--episodes", str(small_suite), "--policy", "orca", "--runs", "2"]
    assert main(args + ["--workers", "1", "--out", str(tmp_path / "a")]) == 0
    assert main(args + ["--workers", "2", "--out", str(tmp_path / "b")]) == 0
    assert (tmp_path / "a" / "metrics.csv").read_text() == (tmp_path / "b" / "metrics.csv").read_text()


@pytest.mark.parametrize(
    "extra, needle",
    [
        (["--policy", "teleport"], "unknown policy"),
        (["--policy", "orca", "--episodes", "nonexistent"], "nonexistent"),
        (["--policy", "orca", "--scene", "nowhere.yaml"], "nowhere.yaml"),
        (["--policy", "orca", "--runs", "0"], "--runs"),
    ],
)
def test_bad_input_fails_cleanly_and_writes_nothing(tmp_path, capsys, extra, needle):
    out = tmp_path / "out"
    rc = main(["simulate", *extra, "--out", str(out)])
    assert rc == 2
    assert needle in capsys.readouterr().err
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_bad_suite_file_names_file_and_field(tmp_path, small_suite, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(small_suite.read_text().replace("speed: ", "speed: -", 1))
    rc = main(["simulate", "--episodes", str(bad), "--policy", "orca", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert rc == 2 and str(bad) in err and "episodes[0].humans[0].speed" in err
    assert not (tmp_path / "o").exists()


def test_episodes_command_draws_a_valid_suite(tmp_path):
    out = tmp_path / "mine.yaml"
    assert main(["episodes", "--count", "4", "--conflicts", "3", "--seed", "1", "--out", str(out)]) == 0
    eps = load_suite(out, load_scene("doorway"))
    assert len(eps) == 4 and sum(e.conflict for e in eps) == 3


def test_episodes_command_gives_up_when_the_distribution_has_no_room(tmp_path, capsys):
    args = ["episodes", "--count", "3", "--seed", "0", "--start-along", "2,2", "--start-lateral", "0"]
    assert main([*args, "--out", str(tmp_path / "x.yaml")]) == 2  # every draw repeats a robot start
    err = capsys.readouterr().err
    assert "distinct robot starts" in err and err.count("\n") == 1 and not (tmp_path / "x.yaml").exists()


def test_evaluate_draws_the_figures(tmp_path, small_suite):
    out = tmp_path / "ev"
    assert (
        main(
            [
                "evaluate",
                "--episodes",
                str(small_suite),
                "--policy",
                "orca",
                "--policy",
                "orca-backoff",
                "--runs",
                "1",
                "--workers",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    names = {p.name for p in (out / "figures").iterdir()}
    assert {"success_per_episode.png", "conflict_times.png", "timelapse.png"} <= names
    assert sum(n.endswith(".gif") for n in names) == 2


@pytest.mark.parametrize("teacher", ["expert?starts=later", "teleport"])
def test_reproduce_refuses_a_bad_teacher_before_it_starts(tmp_path, capsys, teacher):
    out = tmp_path / "out"
    assert main(["reproduce", "--teacher", teacher, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "teacher" in err and teacher in err
    assert list(tmp_path.iterdir()) == []
