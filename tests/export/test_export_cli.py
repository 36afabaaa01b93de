"""`smedirl export` on the command line: folders of each kind, refusals, atomic writes, errors."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys

import pytest
from exportread import read_bag, read_mcap

from smedirl.cli import main
from smedirl.demos import Demo, write_manifest
from smedirl.errors import InputError
from smedirl.export import export_logs
from smedirl.export import target as export_target
from smedirl.sim import load_log, save_log


def _cli(capsys, *argv):
    code = main(["export", *map(str, argv)])
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_exports_a_log(capsys, sim_folder, tmp_path):
    log = sim_folder / "logs" / "orca" / "test-01_run0.npz"
    code, out, err = _cli(capsys, log, "--to", "mcap", "--out", tmp_path / "one.mcap")
    assert (code, err) == (0, "") and out == f"wrote {tmp_path / 'one.mcap'} (mcap, 1 run)\n"
    topics, _ = read_mcap(tmp_path / "one.mcap")
    assert "/test_01_run0/robot/pose" in topics and len(topics["/test_01_run0/tf"]) == len(load_log(log).time)


def test_demo_folder(sim_folder, scene, tmp_path):
    folder = tmp_path / "demos"
    demos = []
    for k, policy in enumerate(("expert", "orca")):
        log = load_log(sim_folder / "logs" / policy / "test-01_run0.npz")
        save_log(log, folder / f"demo_{k:03d}.npz")
        demos.append(Demo(f"demo_{k:03d}.npz", "test-01", 0, 0, policy, log.status))
    write_manifest(folder, scene, demos)
    assert export_logs(folder, "rosbag2", tmp_path / "bag") == 2
    topics, _, _ = read_bag(tmp_path / "bag")
    assert {"/demo_000/robot/pose", "/demo_001/robot/pose"} <= set(topics)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda p: p / "missing", "no such trajectory log or folder"),
        (lambda p: (p / "empty").mkdir() or p / "empty", r"no logs/\*\*/\*.npz and no manifest.json"),
        (lambda p: (p / "x.npz").write_text("hello") and p / "x.npz", "not a readable trajectory log"),
    ],
)
def test_not_a_log_or_folder(capsys, tmp_path, make, message):
    source = make(tmp_path)
    with pytest.raises(InputError, match=message) as err:
        export_logs(source, "mcap", tmp_path / "out.mcap")
    assert err.value.source == str(source)
    code, _, stderr = _cli(capsys, source, "--to", "mcap", "--out", tmp_path / "out.mcap")
    assert code == 2 and stderr.startswith(f"smedirl: error: {source}") and stderr.count("\n") == 1
    assert not (tmp_path / "out.mcap").exists()


def test_unknown_format(capsys, sim_folder, tmp_path):
    code, _, err = _cli(capsys, sim_folder, "--to", "bag", "--out", tmp_path / "x")
    assert code == 2 and "argument --to: invalid choice: 'bag'" in err
    with pytest.raises(InputError, match="unknown format 'bag'"):
        export_logs(sim_folder, "bag", tmp_path / "x")
    assert list(tmp_path.iterdir()) == []


def test_existing_out_refused_unless_overwrite(capsys, sim_folder, tmp_path):
    out = tmp_path / "x.mcap"
    out.write_text("mine")
    code, _, err = _cli(capsys, sim_folder, "--to", "mcap", "--out", out)
    assert (
        code == 2
        and err == f"smedirl: error: {out}: field '--out': exists: choose another --out, or pass --overwrite\n"
    )
    assert out.read_text() == "mine"
    assert _cli(capsys, sim_folder, "--to", "mcap", "--out", out, "--overwrite")[0] == 0
    assert len(read_mcap(out)[1]) == 2 and sorted(p.name for p in tmp_path.iterdir()) == ["x.mcap"]


def test_out_is_not_the_input(sim_folder, tmp_path):
    log = tmp_path / "run.npz"
    shutil.copy(sim_folder / "logs" / "orca" / "test-01_run0.npz", log)
    with pytest.raises(InputError, match="is the input PATH itself"):
        export_logs(log, "mcap", log, overwrite=True)
    assert load_log(log).meta["policy"] == "orca"


def test_rosbag_overwrite_replaces_only_a_bag(capsys, sim_folder, tmp_path):
    bag, other = tmp_path / "bag", tmp_path / "other"
    other.mkdir()
    (other / "keep.txt").write_text("keep")
    code, _, err = _cli(capsys, sim_folder, "--to", "rosbag2", "--out", other, "--overwrite")
    assert code == 2 and "is not a rosbag2 folder" in err and (other / "keep.txt").read_text() == "keep"
    assert export_logs(sim_folder / "logs" / "orca" / "test-01_run0.npz", "rosbag2", bag) == 1
    with pytest.raises(InputError, match="exists"):
        export_logs(sim_folder, "rosbag2", bag)
    assert export_logs(sim_folder, "rosbag2", bag, overwrite=True) == 2
    assert len([t for t in read_bag(bag)[0] if t.endswith("/robot/pose")]) == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bag", "other"]


@pytest.mark.parametrize("to", ["mcap", "rosbag2"])
def test_nothing_half_written(monkeypatch, sim_folder, tmp_path, to):
    """A failure at the publishing rename (as a kill there would) leaves neither the output
    nor a temporary; an existing output is kept as it was."""
    bad = tmp_path / "bad"
    shutil.copytree(sim_folder, bad)
    (bad / "logs" / "zz").mkdir()
    (bad / "logs" / "zz" / "broken.npz").write_bytes(b"PK\x03\x04 not a zip")
    with pytest.raises(InputError, match="broken.npz"):
        export_logs(bad, to, tmp_path / "out")

    def refuse(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(export_target, "move_into_place", refuse)
    with pytest.raises(OSError, match="disk full"):
        export_logs(sim_folder, to, tmp_path / "out")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad"]


def test_missing_extra_is_one_clear_error(sim_folder, tmp_path):
    code = (
        "import sys; sys.modules['rosbags'] = None; from smedirl.cli import main; "
        f"sys.exit(main(['export', {str(sim_folder)!r}, '--to', 'rosbag2', '--out', {str(tmp_path / 'b')!r}]))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr == (
        "smedirl: error: <input>: field '--to': the rosbag2 export needs the package rosbags: install smedirl[export]\n"
    )


def test_help_imports_no_export_library():
    code = (
        "import sys; from smedirl.cli import build_parser; build_parser(); "
        "print(sorted({m.split('.')[0] for m in sys.modules} & {'mcap', 'mcap_protobuf', 'rosbags', 'foxglove_schemas_protobuf'}))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and proc.stdout == "[]\n", proc.stderr


@pytest.mark.parametrize(
    ("key", "value", "field"),
    [
        ("radii", lambda meta: {"robot": "big", "human": 0.3}, "meta.radii.robot"),
        ("outcome", lambda meta: {"status": "success"}, "meta.outcome.duration"),
        # the episode's human twice: two humans, the arrays one
        ("episode", lambda meta: meta["episode"] | {"humans": meta["episode"]["humans"] * 2}, "meta.episode.humans"),
    ],
)
def test_bad_meta_names_the_field(sim_folder, tmp_path, key, value, field):
    log = load_log(sim_folder / "logs" / "orca" / "test-01_run0.npz")
    bad = tmp_path / "bad.npz"
    save_log(dataclasses.replace(log, meta=log.meta | {key: value(log.meta)}), bad)
    with pytest.raises(InputError) as err:
        export_logs(bad, "mcap", tmp_path / "out.mcap")
    assert (err.value.source, err.value.field) == (str(bad), field)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.npz"]
