"""Settings as the single source of a config's checks and its command-line flags."""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import pytest

from smedirl.cli.config_flags import add_config_flags, bounded, config_from_args
from smedirl.configs import Interval, check_settings, config_from_text, read_value, setting, updated
from smedirl.irl.config import TrainConfig
from smedirl.study import STUDY_FLAGS_SKIP, StudyConfig


@dataclass(frozen=True)
class Inner:
    width: int = setting(4, "a width", within="[1, 8]")
    hidden: int = setting(0, "not a flag", flag=False)

    def __post_init__(self) -> None:
        check_settings(self)


@dataclass(frozen=True)
class Outer:
    rate: float = setting(0.5, "a rate", within="(0, 1]")
    mode: str = setting("a", "a mode", choices=("a", "b"))
    sizes: tuple[int, ...] = setting((1, 2), "sizes", within="[1, 100]")
    maybe: int | None = setting(None, "optional", within="[0, 9]")
    on: bool | None = setting(None, "tri-state switch")
    inner: Inner = setting(help="nested", default_factory=Inner)

    def __post_init__(self) -> None:
        check_settings(self)


def test_intervals_parse_print_and_refuse_nan_and_bools():
    unit = Interval.parse("(0, 1]")
    assert 1 in unit and 0.5 in unit and 0 not in unit and math.nan not in unit and True not in unit
    assert str(unit) == "(0, 1]" and str(Interval.parse("[1, inf)")) == "[1, inf)"
    assert math.inf not in Interval.parse("[1, inf)") and math.inf in Interval.parse("[1, inf]")
    with pytest.raises(ValueError, match="not an interval"):
        Interval.parse("0..1")


def test_configs_check_themselves_and_update_nested_fields():
    with pytest.raises(ValueError, match=r"rate must be in \(0, 1\], got 0"):
        Outer(rate=0)
    with pytest.raises(ValueError, match="mode must be one of a, b, got c"):
        Outer(mode="c")
    with pytest.raises(ValueError, match=r"sizes must be in \[1, 100\], got 1,0"):
        Outer(sizes=(1, 0))
    with pytest.raises(ValueError, match=r"width must be in \[1, 8\], got 9"):
        updated(Outer(), {"inner": {"width": 9}})
    assert updated(Outer(), {"rate": 1.0, "inner": {"width": 2}}) == Outer(rate=1.0, inner=Inner(width=2))
    assert config_from_text(Inner, (("width", "3"),)) == Inner(width=3)
    with pytest.raises(ValueError, match="unknown or repeated option 'depth'"):
        config_from_text(Inner, (("depth", "3"),))
    with pytest.raises(ValueError, match="expected an int, got '٣'"):
        read_value({}, int, False, "٣")  # Arabic-Indic digit: int() would take it


def _parser(base, **kw) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(exit_on_error=False)
    add_config_flags(p, base, **kw)
    return p


def test_flags_are_generated_typed_checked_and_applied_over_a_base():
    p = _parser(Outer(), skip=("inner.hidden",))
    args = p.parse_args(["--rate", "0.25", "--sizes", "3,4", "--no-on", "--width", "8", "--maybe", "2"])
    assert config_from_args(args, Outer()) == Outer(0.25, "a", (3, 4), 2, False, Inner(8))
    assert config_from_args(p.parse_args([]), Outer(rate=0.9)) == Outer(rate=0.9)  # absent: the base's
    for bad in (
        ["--rate", "nan"],
        ["--rate", "2"],
        ["--mode", "c"],
        ["--sizes", "1,x"],
        ["--width", "0"],
        ["--hidden", "1"],
    ):
        with pytest.raises((argparse.ArgumentError, SystemExit)):
            p.parse_args(bad)
    assert "(default 0.5)" in p.format_help() and "--hidden" not in p.format_help()
    assert "--rate" not in _parser(Outer(), skip=("rate",)).format_help()


def test_text_settings_can_be_held_to_a_pattern():
    with pytest.raises(ValueError, match="device must be cpu, cuda, cuda:N or mps, got foo"):
        TrainConfig(device="foo")
    assert TrainConfig(device="cuda:1").device == "cuda:1"
    with pytest.raises(ValueError, match="device must be"):
        TrainConfig(device="cuda:x")


def test_bounded_numbers_for_plain_flags():
    convert = bounded(int, "[1, 256]")
    assert convert("3") == 3
    for bad in ("0", "257", "2.5", "x"):
        with pytest.raises(argparse.ArgumentTypeError):
            convert(bad)
    assert bounded(int, "[1, 9]", many=True)("1,9") == (1, 9)


def test_the_study_and_training_flags_come_from_their_configs():
    p = _parser(StudyConfig(), skip=STUDY_FLAGS_SKIP)
    cfg = config_from_args(p.parse_args(["--lr", "0.001", "--features", "paper", "--train-seeds", "2"]), StudyConfig())
    assert cfg.train.lr == 0.001 and cfg.dataset.features == "paper" and list(cfg.seeds) == [0, 1]
    assert cfg.train.epochs == StudyConfig().train.epochs == 8  # the study's recipe, not TrainConfig's 16
    later = config_from_args(p.parse_args(["--train-seeds", "2", "--first-seed", "3"]), StudyConfig())
    assert list(later.seeds) == [3, 4]
    help_text = p.format_help()
    assert "--method " not in help_text and "--in-channels" not in help_text and "--plan-horizon" in help_text
    assert "(default 8)" in _parser(StudyConfig().train).format_help()  # defaults shown are the base's
    assert TrainConfig().epochs == 16
