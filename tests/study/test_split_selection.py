"""scripts/split_selection.py: the study's rule applied on random splits of pooled episodes."""

import dataclasses
import importlib.util
from pathlib import Path

import numpy as np
import pytest

from smedirl.errors import InputError
from smedirl.io_utils import write_csv
from smedirl.metrics import METRIC_NAMES, EpisodeMetrics

SCRIPT = Path(__file__).parents[2] / "scripts" / "split_selection.py"
spec = importlib.util.spec_from_file_location("split_selection", SCRIPT)
split_selection = importlib.util.module_from_spec(spec)
spec.loader.exec_module(split_selection)

EPISODES = [f"sel-{k:02d}" for k in range(1, 9)]  # sel-08 is the one non-conflict among them
DEFAULTS = {"bool": False, "int": 0, "float": 0.0, "str": ""}


def _row(policy, episode, success=True, contact=False):
    kinds = {f.name: str(f.type) for f in dataclasses.fields(EpisodeMetrics)}
    row = {name: DEFAULTS[kinds[name]] for name in METRIC_NAMES}
    return row | {"policy": policy, "episode": episode, "success": success, "contact": contact}


def _folder(tmp_path, rows):
    write_csv(tmp_path / "metrics.csv", rows, METRIC_NAMES)
    return str(tmp_path)


@pytest.fixture
def folder(tmp_path):
    """Model a: epochs 1-2 touch, epoch 3 is polite everywhere. Model b: epoch 1 times out in
    sel-02, epoch 2 touches the late human of sel-08."""
    rows = []
    for e in EPISODES:
        rows.append(_row("irl:a@epoch_001", e, contact=e in ("sel-01", "sel-08")))
        rows.append(_row("irl:a@epoch_002", e, contact=True))
        rows.append(_row("irl:a@epoch_003", e))
        rows.append(_row("irl:b@epoch_001", e, success=e != "sel-02"))
        rows.append(_row("irl:b@epoch_002", e, contact=e == "sel-08"))
    return _folder(tmp_path, rows)


def test_the_polite_epoch_is_always_picked_and_counted_on_held_out_episodes_only(folder):
    runs = split_selection.load_recipe([folder], split_selection.PATTERN)
    conflicts = split_selection.conflict_labels(runs, "doorway")
    assert conflicts["sel-01"] and not conflicts["sel-08"]
    pick = split_selection.split_picks(runs["a"], conflicts, np.random.default_rng(0), 50, 0.5)
    assert pick.tolist() == [0, 0, 0, 4]  # 4 held-out runs of 8, none touching or failing


def test_the_pick_follows_the_study_rule_on_the_selection_half(folder):
    # b's epoch 1 wins only with sel-08 selected on and sel-02 held out (then it fails there);
    # otherwise epoch 2 (ties: the higher success, then the later epoch), touching when sel-08 is held out
    runs = split_selection.load_recipe([folder], split_selection.PATTERN)
    conflicts = split_selection.conflict_labels(runs, "doorway")
    late, conflict, fail, n = split_selection.split_picks(runs["b"], conflicts, np.random.default_rng(0), 4000, 0.5)
    assert conflict == 0 and n == 4
    assert late == pytest.approx(1 / 2, abs=0.03)
    assert fail == pytest.approx(4 / 8 * 4 / 7, abs=0.03)


def test_epochs_run_on_different_runs_are_refused(tmp_path):
    rows = [_row("irl:a@epoch_001", e) for e in EPISODES] + [_row("irl:a@epoch_002", e) for e in EPISODES[:-1]]
    with pytest.raises(InputError, match="a: its epochs were not run on the same runs"):
        split_selection.load_recipe([_folder(tmp_path, rows)], split_selection.PATTERN)


def test_the_command_prints_a_row_per_model_and_the_recipe(folder, capsys):
    assert split_selection.main(["--splits", "20", f"r={folder}"]) == 0
    out = capsys.readouterr().out
    assert "| r | a | 0.0 % (0.0 / 0.0) | 0.0 % |" in out
    assert "| r | all 2 |" in out and "| r | worst model |" in out


@pytest.mark.parametrize("pattern", ["(?P<model>x", r"(?P<model>\w+)@epoch_\d+"])
def test_a_pattern_without_both_groups_is_one_clear_error(folder, pattern, capsys):
    with pytest.raises(SystemExit):
        split_selection.main(["--pattern", pattern, f"r={folder}"])
    assert "--pattern" in capsys.readouterr().err
