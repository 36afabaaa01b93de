"""`smedirl train` end to end on a tiny dataset file, through its own parser."""

from __future__ import annotations

import argparse
import csv

import pytest

from smedirl.bench import BENCHMARKS, format_figures
from smedirl.cli import train as train_cli
from smedirl.errors import InputError
from smedirl.irl.checkpoint import load_checkpoint


def _parse(argv):
    parser = argparse.ArgumentParser(prog="smedirl")
    train_cli.register(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(["train", *argv])


def test_train_end_to_end_then_resume(dataset_dir, tmp_path, capsys):
    run = tmp_path / "run"
    common = ["--data", str(dataset_dir), "--out", str(run), "--no-progress"]
    args = _parse(
        [
            *common,
            "--method",
            "medirl",
            "--epochs",
            "1",
            "--batch-size",
            "4",
            "--lr",
            "0.01",
            "--seed",
            "3",
            "--channels",
            "4,8",
            "--convs-per-block",
            "1",
        ]
    )
    assert args.func(args) == 0
    assert {p.name for p in run.iterdir()} == {
        "model.safetensors",
        "config.json",
        "metrics.csv",
        "curves.png",
        "epochs",
    }
    assert (run / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    ckpt = load_checkpoint(run)
    assert ckpt.epoch == 1 and ckpt.net.config.channels == (4, 8)
    assert ckpt.config["train"]["seed"] == 3 and ckpt.config["train"]["batch_size"] == 4
    assert "trained 1 epochs" in capsys.readouterr().out
    args = _parse([*common, "--resume", "--epochs", "2"])  # settings come from the checkpoint
    assert args.func(args) == 0
    assert load_checkpoint(run).epoch == 2
    with open(run / "metrics.csv") as f:
        assert [row["epoch"] for row in csv.DictReader(f)] == ["1", "2"]
    with pytest.raises(InputError, match="already there"):
        args = _parse([*common, "--epochs", "1"])
        args.func(args)


def test_bad_arguments_and_bench_target():
    with pytest.raises(SystemExit):
        _parse(["--data", "d", "--out", "o", "--method", "nope"])
    with pytest.raises(SystemExit):
        _parse(["--data", "d", "--out", "o", "--channels", "4,x"])
    assert set(BENCHMARKS) == {"sim", "expert", "replan", "irl", "teleop"}
    assert format_figures({"steps/s": 41523.4, "ms": 0.66321, "n": 7}).splitlines() == [
        "steps/s  41,523",
        "ms       0.6632",
        "n        7",
    ]


def test_cuda_refused_clearly_when_absent(dataset_dir, tmp_path):
    import torch

    if torch.cuda.is_available():
        pytest.skip("a CUDA device is present")
    args = _parse(["--data", str(dataset_dir), "--out", str(tmp_path / "run"), "--device", "cuda"])
    with pytest.raises(InputError, match="CUDA is not available") as err:
        args.func(args)
    assert err.value.field == "--device" and not (tmp_path / "run").exists()


def test_s_medirl_through_the_cli_with_its_flags(stop_dataset_dir, tmp_path, capsys):
    run = tmp_path / "run"
    args = _parse(
        [
            "--data",
            str(stop_dataset_dir),
            "--out",
            str(run),
            "--no-progress",
            "--method",
            "s-medirl",
            "--epochs",
            "1",
            "--batch-size",
            "4",
            "--channels",
            "4,8",
            "--extrapolate-n",
            "3",
            "--extrapolate-radius",
            "2.5",
            "--extrapolate-clearance",  # the default, human-aware, needs the human's path
            "0",
            "--stop-threshold",
            "1.5",
            "--smoothing-weight",
            "0.5",
            "--sigma-s",
            "0.8",
            "--sigma-c",
            "0.4",
            "--smoothing-radius",
            "1",
        ]
    )
    assert args.func(args) == 0
    config = load_checkpoint(run).config
    assert config["pieces"] == {"extrapolate": True, "counter_stops": True, "smoothing": True}
    assert config["augment"]["targets"] == 5 and config["augment"]["counter_stop_frames"] == 12
    train = config["train"]
    assert (train["extrapolate_n"], train["extrapolate_radius"], train["stop_threshold"]) == (3, 2.5, 1.5)
    smoothing = (train["smoothing_weight"], train["sigma_s"], train["sigma_c"], train["smoothing_radius"])
    assert smoothing == (0.5, 0.8, 0.4, 1)
    out = capsys.readouterr().out
    assert "train_bilateral=" in out and "val_local_maxima=" in out and "val_total_variation=" in out
    run2 = tmp_path / "ablation"
    args = _parse(
        [
            "--data",
            str(stop_dataset_dir),
            "--out",
            str(run2),
            "--no-progress",
            "--method",
            "s-medirl",
            "--no-smoothing",
            "--no-extrapolate",
            "--epochs",
            "1",
            "--channels",
            "4,8",
        ]
    )
    assert args.func(args) == 0
    config = load_checkpoint(run2).config
    assert config["pieces"] == {"extrapolate": False, "counter_stops": True, "smoothing": False}
    assert config["augment"]["targets"] == 2 and "train_bilateral" not in config["history"][0]
    with pytest.raises(SystemExit):  # refused while parsing, by the field's own bounds
        _parse(["--data", str(stop_dataset_dir), "--out", str(tmp_path / "bad"), "--extrapolate-n", "0"])
    assert "argument --extrapolate-n: must be in [1, 64], got 0" in capsys.readouterr().err
