"""Bad scene, suite and CSV inputs through the command line: exit code 2 and one line on stderr."""

from __future__ import annotations

import pytest
import yaml
from fuzzkit import fuzz, only_touching
from hypothesis import given
from hypothesis import strategies as st
from test_fuzz_scenes import BASE

from smedirl.cli import build_parser, main

build_parser()  # imports every command's modules now: matplotlib makes its cache folders on import

BAD_SCENES = [
    b"\xff\xfe not yaml",
    yaml.safe_dump(dict(BASE, obstacles=[{"name": "bow", "polygon": [[1, 1], [2, 2], [2, 1], [1, 2]]}])).encode(),
    yaml.safe_dump(dict(BASE, resolution=1e-4)).encode(),
    yaml.safe_dump(BASE).encode() + b"name: again\n",
]
BAD_SUITES = [
    b"format: smedirl-episodes\nversion: 1\nscene: other\nepisodes: [{id: a}]\n",
    b"\x00\x01\x02",
    b"format: smedirl-episodes\nversion: 1\nscene: doorway\nepisodes:\n  - {id: '../../x'}\n",
]
BAD_CSVS = [
    b"time,robot_x\n0,1\n",
    b"time,robot_x,robot_y,human_x,human_y\n0,-2.5,1,2.5,-0.6\n1000000000,2.5,0.5,-2.5,-0.6\n",
    b"\x89PNG\r\n\x1a\n",
]


def run(capsys, args: list[str], path) -> None:
    """`smedirl ARGS` exits 2 with one line on stderr that names `path`."""
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("smedirl: error: ") and str(path) in err, err


@pytest.mark.parametrize("data", BAD_SCENES)
def test_cli_bad_scene(tmp_path, capsys, data):
    path = tmp_path / "scene.yaml"
    path.write_bytes(data)
    with only_touching(tmp_path):
        run(
            capsys,
            ["episodes", "--scene", str(path), "--count", "1", "--seed", "0", "--out", str(tmp_path / "o.yaml")],
            path,
        )
    assert not (tmp_path / "o.yaml").exists()


@pytest.mark.parametrize("data", BAD_SUITES)
def test_cli_bad_suite(tmp_path, capsys, data):
    path = tmp_path / "suite.yaml"
    path.write_bytes(data)
    with only_touching(tmp_path):
        run(capsys, ["simulate", "--episodes", str(path), "--policy", "orca", "--out", str(tmp_path / "sim")], path)


@pytest.mark.parametrize("data", BAD_CSVS)
def test_cli_bad_csv(tmp_path, capsys, data):
    path = tmp_path / "demo.csv"
    path.write_bytes(data)
    args = ["demos", "import", str(path), "--episodes", "train", "--episode", "train-01", "--out", str(tmp_path / "d")]
    with only_touching(tmp_path):
        run(capsys, args, path)
    assert not (tmp_path / "d").exists()


@fuzz(25)
@given(data=st.binary(max_size=40).map(lambda b: b"\xff" + b))
def test_cli_binary_inputs(tmp_path, capsys, data):
    for name, args in [
        ("scene.yaml", ["episodes", "--count", "1", "--seed", "0", "--out", str(tmp_path / "o.yaml"), "--scene"]),
        ("suite.yaml", ["simulate", "--policy", "orca", "--out", str(tmp_path / "sim"), "--episodes"]),
        ("demo.csv", ["demos", "import", "--episodes", "train", "--episode", "train-01", "--out", str(tmp_path / "d")]),
    ]:
        path = tmp_path / name
        path.write_bytes(data)
        with only_touching(tmp_path):
            run(capsys, args + [str(path)], path)
