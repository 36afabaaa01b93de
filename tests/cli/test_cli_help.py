"""Every command's help: its defaults, an example that parses, the policy specs; --version;
`smedirl train`'s defaults being the study's recipe."""

from __future__ import annotations

import argparse
import importlib.metadata
import shlex
from dataclasses import replace

import pytest

from smedirl.agents import POLICIES
from smedirl.cli import build_parser, main
from smedirl.cli.bench import TARGETS
from smedirl.cli.train import build_config
from smedirl.study import StudyConfig


def parsers(parser: argparse.ArgumentParser, name: str = "smedirl"):
    """(command, parser) of `parser` and of every sub-command below it."""
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for child, sub in action.choices.items():
                yield from parsers(sub, f"{name} {child}")


ALL = dict(parsers(build_parser()))


@pytest.mark.parametrize("command", sorted(ALL))
def test_help_shows_defaults_and_an_example_that_parses(command):
    parser = ALL[command]
    text = parser.format_help()
    options = text.split("\noptions:\n", 1)[1]
    optional = [
        a
        for a in parser._actions
        if a.option_strings and not a.required and a.default is not argparse.SUPPRESS and a.help != argparse.SUPPRESS
    ]
    for action in optional:
        entry = options.split("\n  " + action.option_strings[0], 1)[1].split("\n  -", 1)[0]
        assert "default" in entry, (command, action.option_strings)
    assert "\nexample:\n  smedirl " in text
    example = text.split("\nexample:\n", 1)[1].splitlines()[0].strip()
    assert example.startswith(command + " ")
    build_parser().parse_args(shlex.split(example)[1:])  # the example is a real command line


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"smedirl {importlib.metadata.version('smedirl')}\n"


def test_train_defaults_are_what_reproduce_trains_s_medirl_with(tmp_path):
    args = build_parser().parse_args(["train", "--data", str(tmp_path), "--out", str(tmp_path / "run")])
    study = StudyConfig().train
    assert build_config(args, study.net.in_channels) == replace(study, method="s-medirl", seed=0)
    config = build_config(args, study.net.in_channels)
    assert (config.method, config.stop_threshold) == ("s-medirl", 1.0)  # the README's 1 s threshold
    assert config.extrapolate_radius * 0.1 == pytest.approx(1.5)  # 1.5 m in 0.1 m cells
    text = ALL["smedirl train"].format_help()
    assert "(default s-medirl)" in text and "1.5 m" in text and "1 s counter-stop threshold" in text


@pytest.mark.parametrize("command", ["simulate", "evaluate", "diagnose", "demos"])
def test_policy_help_lists_every_spec_and_the_learned_options(command):
    text = " ".join(ALL[f"smedirl {command}"].format_help().split())
    for name in POLICIES:
        assert f" {name}:RUN" in text if name in ("irl", "irl-sample") else f" {name}," in text, name
    assert "?horizon=H&step=K&goal_radius=R" in text


def test_bench_targets_are_the_benchmarks():
    from smedirl.bench import BENCHMARKS

    assert set(TARGETS) == set(BENCHMARKS)
