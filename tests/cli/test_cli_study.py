"""`smedirl study`: the cross-scene study's models, their selection and evaluation per scene."""

import csv
import json
from dataclasses import replace

import pytest

from smedirl.cli import main
from smedirl.crossscene import CROSS_SCENE, study_models
from smedirl.irl.data import read_dataset


def test_every_scene_gets_a_model_that_never_saw_it():
    models = study_models(("doorway", "hallway"), CROSS_SCENE)
    assert models["s-medirl_s2"] == ("s-medirl", 2, "all") and models["medirl_s0"] == ("medirl", 0, "all")
    assert models["s-medirl-without-hallway_s1"] == ("s-medirl", 1, "without-hallway")
    assert len(models) == 2 * 3 + 2 * 3  # MEDIRL is trained on all scenes only
    assert set(study_models(("doorway",), CROSS_SCENE)) == {
        f"{m}_s{k}" for m in ("medirl", "s-medirl") for k in range(3)
    }
    assert set(study_models(("doorway", "hallway"), CROSS_SCENE, held_out=False)) == set(
        study_models(("doorway",), CROSS_SCENE)
    )
    # a study's seeds split over two runs: the second trains seeds 1 and 2 under their own names
    later = study_models(("doorway", "hallway"), replace(CROSS_SCENE, train_seeds=2, first_seed=1), held_out=False)
    assert set(later) == {f"{m}_s{k}" for m in ("medirl", "s-medirl") for k in (1, 2)}
    assert later["s-medirl_s2"] == models["s-medirl_s2"]


@pytest.mark.parametrize(
    ("args", "field", "why"),
    [
        (["--scenes", "doorway,doorway"], "--scenes", "distinct"),
        (["--corrections", "11"], "--corrections", "[0, 10]"),
        (["--scenes", "doorway,nowhere"], "nowhere", "no such scene"),
    ],
)
def test_a_study_that_cannot_run_stops_with_one_error_and_writes_nothing(tmp_path, capsys, args, field, why):
    assert main(["study", "--out", str(tmp_path / "st"), "--quick", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field in err[0] and why in err[0]
    assert not (tmp_path / "st").exists() and not list(tmp_path.iterdir())


@pytest.mark.slow
def test_the_quick_study_trains_selects_and_reports_per_scene(tmp_path):
    out = tmp_path / "st"
    assert main(["study", "--scenes", "doorway,hallway", "--quick", "--out", str(out)]) == 0
    assert read_dataset(out / "data" / "all").meta.provenance["scenes"] == ["doorway", "hallway"]
    assert read_dataset(out / "data" / "without-doorway").meta.provenance["scenes"] == ["hallway"]
    assert {p.name for p in (out / "models").iterdir()} == {
        "s-medirl_s0",
        "s-medirl-without-doorway_s0",
        "s-medirl-without-hallway_s0",
    }
    # a held-out model is selected on the other scenes' val only, and reported on its held-out scene
    selected_on = {p.relative_to(out / "selection").parts[0] for p in (out / "selection").rglob("metrics.csv")}
    assert selected_on == {"doorway-hallway", "hallway", "doorway"}
    for scene, other in (("doorway", "hallway"), ("hallway", "doorway")):
        for folder in ("evaluation", "social-force"):
            policies = {r["policy"] for r in csv.DictReader(open(out / folder / scene / "metrics.csv"))}
            assert policies == {
                "expert",
                "irl-sample:s-medirl_s0?horizon=20",
                f"irl-sample:s-medirl-without-{scene}_s0?horizon=20",
            }
            assert f"without-{other}" not in str(policies)
    report = (out / "report.md").read_text()
    for needle in (
        "## Summary",
        "| doorway | ",
        "## hallway",
        "### hallway with social-force humans",
        "| s-medirl (without this scene) | 0 |",
        "| expert | 100 % |",
        "Checkpoint selection on val",
    ):
        assert needle in report
    timings = json.loads((out / "study.json").read_text())["timings"]
    assert set(timings) >= {"expert demonstrations", "datasets", "evaluation with social-force humans"}
