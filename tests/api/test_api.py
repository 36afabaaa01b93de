"""The scripting API: `import smedirl` stays light, policy objects beside specs, demo folders
that build_dataset reads, metrics read back."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import smedirl
from recordings import FREE
from smedirl.agents import OrcaPolicy
from smedirl.errors import InputError

CONFLICT = "test-01"


@pytest.fixture(scope="module")
def scene():
    return smedirl.load_scene("doorway")


class Counting(OrcaPolicy):
    """`orca` under another name, counting its resets; the lambda makes it unpicklable."""

    def __init__(self, name: str):
        self.name = name
        self.resets = 0
        self.unpicklable = lambda: None

    def reset(self, task):
        self.resets += 1
        super().reset(task)


def rows(metrics, **change) -> list[str]:
    """Metrics as exact text (repr round-trips floats; NaN equals NaN), with fields changed."""
    return [repr({**m.row(), **change}) for m in metrics]


def test_import_smedirl_is_light_and_exports_the_api():
    code = (
        "import sys, smedirl\n"
        "assert 'torch' not in sys.modules and 'smedirl.sim' not in sys.modules\n"
        "from smedirl import evaluate, record_demos, run_episode, make_policy, read_metrics, load_suite\n"
        "assert 'torch' not in sys.modules, 'the simulation half pulled in torch'\n"
        "print(sorted(set(smedirl.__all__) - set(dir(smedirl))))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        smedirl.nope  # noqa: B018


def test_evaluate_runs_policy_objects_in_process_beside_specs_in_workers(scene, tmp_path):
    episodes = [FREE, next(e for e in smedirl.load_suite("test", scene) if e.id == CONFLICT)]
    mine = Counting("mine")
    metrics = smedirl.evaluate(scene, episodes, ["orca", mine], 2, 0, tmp_path, workers=2, progress=False)
    assert [(m.policy, m.episode, m.run) for m in metrics] == [
        (p, e.id, r) for p in ("orca", "mine") for e in episodes for r in range(2)
    ]
    assert mine.resets == 4  # the object itself drove every run, in this process
    spec_rows, object_rows = metrics[:4], metrics[4:]
    assert rows(spec_rows, policy="mine") == rows(object_rows)  # same policy, same seeds: the same runs
    assert len(list((tmp_path / "logs" / "mine").glob("*.npz"))) == 4
    assert rows(smedirl.read_metrics(tmp_path)) == rows(metrics)


def test_evaluate_refuses_what_is_not_a_policy(scene, tmp_path):
    with pytest.raises(InputError, match="a int is neither a policy spec nor a policy"):
        smedirl.evaluate(scene, [FREE], ["orca", 3], 1, 0, tmp_path, workers=1, progress=False)
    with pytest.raises(InputError, match="share a name"):
        smedirl.evaluate(scene, [FREE], ["orca", Counting("orca")], 1, 0, tmp_path, workers=1, progress=False)


def test_record_demos_writes_the_manifest_with_a_policy_object_or_a_spec(scene, tmp_path):
    mine = Counting("my-demonstrator")
    demos = smedirl.record_demos(scene, [FREE], 2, 0, tmp_path / "a", policy=mine)
    again = smedirl.read_demos(tmp_path / "a")  # the manifest build_dataset reads
    assert [d for d, _ in again] == demos and {d.policy for d in demos} == {"my-demonstrator"}
    assert mine.resets == 2
    smedirl.record_demos(scene, [FREE], 2, 0, tmp_path / "b", policy="orca")
    for (_, x), (_, y) in zip(again, smedirl.read_demos(tmp_path / "b")):
        np.testing.assert_array_equal(x.robot_position, y.robot_position)


def test_read_metrics_names_the_file_it_cannot_read(tmp_path):
    with pytest.raises(InputError, match="metrics.csv: no metrics here"):
        smedirl.read_metrics(tmp_path)
    (tmp_path / "metrics.csv").write_text("policy,episode\norca,x\n")
    with pytest.raises(InputError, match="metrics.csv: row 2: expected the columns"):
        smedirl.read_metrics(tmp_path)
