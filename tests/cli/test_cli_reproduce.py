"""`smedirl reproduce` end to end on a tiny budget: every output exists and parses."""

import csv
import json

import pytest

from smedirl.cli import main
from smedirl.episodes import load_suite, write_suite
from smedirl.irl.checkpoint import load_checkpoint
from smedirl.irl.data import read_dataset
from smedirl.scene import load_scene
from smedirl.sim import load_log
from smedirl.study import StudyConfig


@pytest.mark.slow
def test_reproduce_tiny(tmp_path):
    scene = load_scene("doorway")
    val = load_suite("val", scene)
    suite = tmp_path / "two.yaml"
    write_suite(suite, scene, [next(e for e in val if e.conflict), next(e for e in val if not e.conflict)])
    out = tmp_path / "rep"
    assert (
        main(
            [
                "reproduce",
                "--out",
                str(out),
                "--demos",
                "2",
                "--epochs",
                "1",
                "--train-seeds",
                "1",
                "--runs",
                "1",
                "--episodes",
                str(suite),
                "--val-episodes",
                str(suite),
                "--corrections",
                "0",
            ]
        )
        == 0
    )
    report = (out / "report.md").read_text()
    for needle in (
        "human-aware",
        "| polite |",
        "Learned methods",
        "| s-medirl | 0 |",
        "| s-medirl | pooled |",
        "Where the contacts fall",
        "contact",
        "| irl-sample:medirl_s0?horizon=20 |",
        "| orca-backoff |",
        "## Checkpoint selection on",
        "Stage timings",
        "2 `expert?starts=now` demonstrations",  # the teacher
        "| expert?starts=now |",  # evaluated beside the privileged expert
    ):
        assert needle in report
    study = json.loads((out / "study.json").read_text())
    assert set(study["timings"]) >= {"expert demonstrations", "dataset", "figures"}
    assert len(read_dataset(out / "data").samples) > 10
    for model in ("medirl_s0", "s-medirl_s0"):
        assert load_checkpoint(out / "models" / model).epoch == 1
    config = load_checkpoint(out / "models" / "s-medirl_s0").config
    assert config["train"]["extrapolate_radius"] == StudyConfig().train.extrapolate_radius
    assert config["train"]["extrapolate_clearance"] == StudyConfig().train.extrapolate_clearance > 0
    channels = read_dataset(out / "data").meta.channels
    assert len(channels) == 9 and channels[-1] == "human_contact"  # the contact features
    rows = list(csv.DictReader(open(out / "evaluation" / "metrics.csv")))
    assert len(rows) == 2 * 6 and {r["policy"] for r in rows} >= {"expert", "irl-sample:s-medirl_s0?horizon=20"}
    assert json.loads((out / "evaluation" / "summary.json").read_text())["expert"]["runs"] == 2
    for log in (out / "evaluation" / "logs").rglob("*.npz"):
        load_log(log)
    figures = {p.name for p in (out / "evaluation" / "figures").iterdir()}
    assert {"success_per_episode.png", "conflict_times.png", "timelapse.png", "reward_maps.png"} <= figures
    assert sum(n.endswith(".gif") for n in figures) == 6
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


@pytest.mark.slow
def test_scaling_tiny(tmp_path):
    scene = load_scene("doorway")
    val = load_suite("val", scene)
    suite = tmp_path / "one.yaml"
    write_suite(suite, scene, [next(e for e in val if not e.conflict)])
    out = tmp_path / "scaling"
    assert (
        main(
            [
                "scaling",
                "--out",
                str(out),
                "--sizes",
                "2,3",
                "--epochs",
                "1",
                "--train-seeds",
                "1",
                "--features",
                "improved",
                "--corrections",
                "0",
                "--runs",
                "1",
                "--episodes",
                str(suite),
                "--val-episodes",
                str(suite),
            ]
        )
        == 0
    )
    rows = list(csv.DictReader(open(out / "scaling.csv")))
    assert [int(r["demos"]) for r in rows] == [2, 3]
    assert all(0 <= float(r["test_success"]) <= 1 for r in rows)
    assert (out / "scaling.png").stat().st_size > 5_000 and "| 3 | s-medirl_s0 |" in (out / "scaling.md").read_text()
    for n in (2, 3):
        assert len(_manifest_demos(out / f"n{n}" / "demos")) == n
        assert read_dataset(out / f"n{n}" / "data").samples.features.shape[1] == 10  # improved


def _manifest_demos(folder):
    """The demo entries of a demo folder's manifest."""
    return json.loads((folder / "manifest.json").read_text())["demos"]
