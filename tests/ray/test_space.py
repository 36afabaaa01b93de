"""Tune space files and `--config` files: read as the flags read them, one clear error otherwise
(no Ray needed)."""

from __future__ import annotations

import pytest

from smedirl.cli import main
from smedirl.cli.reproduce import study_config
from smedirl.config_file import read_overrides, write_overrides
from smedirl.errors import InputError
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig
from smedirl.tune import Dimension, differences, read_space, trial_config, trial_score


def _space(tmp_path, text):
    path = tmp_path / "space.yaml"
    path.write_text(text)
    return path


def test_a_space_file_reads_every_distribution_nested_or_dotted(tmp_path):
    path = _space(
        tmp_path,
        "train:\n  extrapolate_radius: {uniform: [8, 20]}\n  lr: {loguniform: [1.0e-4, 1.0e-3]}\n"
        "plan_horizon: {randint: [10, 30]}\ntrain.net.channels: {choice: [[8, 16], [16, 32]]}\n",
    )
    assert read_space(path) == [
        Dimension("train.extrapolate_radius", "uniform", (8.0, 20.0)),
        Dimension("train.lr", "loguniform", (1e-4, 1e-3)),
        Dimension("plan_horizon", "randint", (10, 30)),
        Dimension("train.net.channels", "choice", ((8, 16), (16, 32))),
    ]


@pytest.mark.parametrize(
    "text, field, words",
    [
        ("train.extrapolate_radiu: {uniform: [1, 2]}\n", "train.extrapolate_radiu", "no such setting"),
        ("episodes: {choice: [test]}\n", "episodes", "no such setting"),  # never tuned on the reported suite
        ("train.seed: {randint: [0, 5]}\n", "train.seed", "no such setting"),
        ("seed: {randint: [0, 9]}\n", "seed", "no such setting"),  # no search over luck
        ("val_runs: {choice: [1, 3]}\n", "val_runs", "no such setting"),
        ("train.lr: {uniform: [0.1, 2]}\n", "train.lr", "must be in (0, 1]"),
        ("train.lr: {uniform: [0.01, 0.001]}\n", "train.lr", "low < high"),
        ("train.lr: {loguniform: [0, 0.1]}\n", "train.lr", "must be in (0, 1]"),
        ("plan_horizon: {uniform: [5, 10]}\n", "plan_horizon", "needs a setting of floats"),
        ("plan_horizon: {randint: [5]}\n", "plan_horizon", "takes [low, high]"),
        ("plan_horizon: {normal: [5, 1]}\n", "plan_horizon", "expected one of"),
        ("plan_horizon: {choice: [10, 2.5]}\n", "plan_horizon", "expected an int"),
        ("sample_plan: {choice: [true, 1]}\n", "sample_plan", "expected true or false"),
        ("dataset.features: {choice: [social, colour]}\n", "dataset.features", "must be one of"),
    ],
)
def test_a_bad_space_names_the_file_and_the_field(tmp_path, text, field, words):
    path = _space(tmp_path, text)
    with pytest.raises(InputError) as caught:
        read_space(path)
    assert caught.value.source == str(path) and caught.value.field == field
    assert words in str(caught.value) and "\n" not in str(caught.value)


def test_tune_refuses_a_bad_space_with_one_line_before_starting_ray(tmp_path, capsys):
    path = _space(tmp_path, "train.lr: {uniform: [0.1, 2]}\n")
    assert main(["tune", "--space", str(path), "--out", str(tmp_path / "t")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "field 'train.lr'" in err and str(path) in err
    assert not (tmp_path / "t").exists()


def test_a_trials_settings_apply_as_values_and_the_worst_seed_scores():
    cfg = trial_config(StudyConfig(), {"train.extrapolate_radius": 9.5, "train.net.channels": [8, 16]})
    assert cfg.train.extrapolate_radius == 9.5 and cfg.train.net.channels == (8, 16)
    assert differences(cfg, StudyConfig()) == {"train.extrapolate_radius": 9.5, "train.net.channels": (8, 16)}
    seeds = [
        {"success": 0.9, "contact": 0.0, "min_distance": 0.5},
        {"success": 0.7, "contact": 0.2, "min_distance": 0.4},
        {"success": 0.7, "contact": 0.1, "min_distance": 0.4},
    ]
    score = trial_score(seeds)
    assert (score["worst_success"], score["worst_contact"], score["seeds_done"]) == (0.7, 0.2, 3)
    ranks = [trial_score(s)["score"] for s in (seeds[2:], seeds[1:2], [{**seeds[1], "success": 0.6}])]
    assert ranks == sorted(ranks, reverse=True) and len(set(ranks)) == 3  # lower contact, then success


def test_a_config_file_round_trips_and_flags_beside_it_win(tmp_path):
    path = tmp_path / "best.yaml"
    write_overrides(path, {"train.extrapolate_radius": 12.5, "plan_horizon": 25, "train.net.channels": (8, 16)})
    cfg = read_overrides(path, StudyConfig(), STUDY_FLAGS_SKIP)
    assert (cfg.train.extrapolate_radius, cfg.plan_horizon, cfg.train.net.channels) == (12.5, 25, (8, 16))
    assert cfg.train.epochs == StudyConfig().train.epochs
    from smedirl.cli import build_parser

    args = build_parser().parse_args(["reproduce", "--out", "x", "--config", str(path), "--plan-horizon", "30"])
    cfg = study_config(args, StudyConfig())
    assert (cfg.train.extrapolate_radius, cfg.plan_horizon) == (12.5, 30)


@pytest.mark.parametrize(
    "text, field",
    [("train:\n  epoch: 3\n", "train.epoch"), ("train.epochs: 0\n", "train.epochs"), ("train.seed: 2\n", "train.seed")],
)
def test_reproduce_refuses_a_bad_config_file_with_one_line(tmp_path, capsys, text, field):
    path = tmp_path / "cfg.yaml"
    path.write_text(text)
    assert main(["reproduce", "--out", str(tmp_path / "r"), "--config", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"field '{field}'" in err and str(path) in err
    assert not (tmp_path / "r").exists()
