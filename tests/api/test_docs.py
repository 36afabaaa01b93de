"""The worked examples of docs/api.md and docs/policies.md, run as a user would."""

from __future__ import annotations

import csv
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

from smedirl.episodes import load_suite, write_suite
from smedirl.fields import safe_name
from smedirl.scene import load_scene
from smedirl.sim import load_log

ROOT = Path(__file__).resolve().parents[2]


def python_blocks(doc: str) -> list[str]:
    """The ```python code blocks of a file under docs/."""
    return re.findall(r"```python\n(.*?)```", (ROOT / "docs" / doc).read_text(), re.S)


def test_the_api_example_runs_from_demonstrations_to_metrics(tmp_path):
    """docs/api.md's script, on a tiny configuration: 2 demos, 1 epoch, 1 test episode x 1 run,
    in this process (the policies example below runs worker processes)."""
    example: dict = {"__name__": "api_example"}  # not "__main__": the test calls main itself
    exec(compile(python_blocks("api.md")[0], "docs/api.md", "exec"), example)
    summary = example["main"](tmp_path, demos=2, epochs=1, test_episodes=1, runs=1, workers=1)
    learned = "irl-sample:run?horizon=20"
    assert list(summary) == ["expert", learned, "late"]
    assert all(s["runs"] == 1 for s in summary.values()) and summary["expert"]["success_rate"] == 1.0
    assert len(list((tmp_path / "demos").glob("demo_*.npz"))) == 2 and (tmp_path / "demos" / "manifest.json").exists()
    rows = list(csv.DictReader(open(tmp_path / "eval" / "metrics.csv")))
    assert [r["policy"] for r in rows] == ["expert", learned, "late"]


def test_the_policies_example_runs_through_smedirl_evaluate_from_its_folder(tmp_path):
    """examples/wait_for_door.py beside the user, `smedirl evaluate` as the console script runs
    it (`-I`: no current directory on sys.path), two worker processes."""
    shutil.copy(ROOT / "examples" / "wait_for_door.py", tmp_path)
    scene = load_scene("doorway")
    write_suite(tmp_path / "two.yaml", scene, load_suite("test", scene)[:2])
    spec = "wait_for_door:wait_for_door?clearance=1.5"
    cli = "import sys; from smedirl.cli import main; sys.exit(main(sys.argv[1:]))"
    args = ["evaluate", "--episodes", "two.yaml", "--runs", "1", "--workers", "2", "--policy", spec]
    done = subprocess.run(
        [sys.executable, "-I", "-c", cli, *args, "--out", "out"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    rows = list(csv.DictReader(open(tmp_path / "out" / "metrics.csv")))
    assert [(r["policy"], r["episode"]) for r in rows] == [(spec, "test-01"), (spec, "test-02")]
    assert all(r["success"] == "True" for r in rows) and (tmp_path / "out" / "figures" / "timelapse.png").exists()
    log = load_log(tmp_path / "out" / "logs" / safe_name(spec) / "test-01_run0.npz")
    door = scene.door
    far = np.array([door.side(h) != door.side(log.robot_position[0]) for h in log.human_position[:, 0]])
    assert far[0] and not far[-1]  # test-01 is a conflict: the human crosses to the robot's side
    moved = np.linalg.norm(log.robot_position - log.robot_position[0], axis=1)
    assert moved[far].max() < 0.05 < moved.max()  # it stood still until the human was through, then went


def test_the_factory_shown_in_policies_md_is_the_examples():
    shown = python_blocks("policies.md")[0].splitlines()[0]
    assert shown in (ROOT / "examples" / "wait_for_door.py").read_text()
