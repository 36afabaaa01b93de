"""Output folders: ours are marked, a user's files are never removed, foreign folders are refused."""

from __future__ import annotations

import json
import os

import pytest

from smedirl import io_utils
from smedirl.errors import InputError
from smedirl.io_utils import MARKER, staged_output


def _write(folder, files: dict[str, str]) -> None:
    """Write `files` (relative path -> text) under `folder`."""
    for name, text in files.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def _run(out, files: dict[str, str], command="simulate", **options) -> None:
    """One staged run that writes `files`."""
    with staged_output(out, command, **options) as tmp:
        _write(tmp, files)


def _marker(out) -> dict:
    return json.loads((out / MARKER).read_text())


def _beside(out) -> list[str]:
    """What is left beside `out` (staging folders, lock files)."""
    return sorted(p.name for p in out.parent.iterdir() if p.name != out.name)


def test_a_run_marks_its_folder_and_leaves_nothing_beside_it(tmp_path):
    out = tmp_path / "out"
    _run(out, {"metrics.csv": "a", "logs/orca/x.npz": "b"})
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "logs", "metrics.csv"])
    assert _marker(out)["entries"] == ["logs", "metrics.csv"] and _marker(out)["command"] == "simulate"
    assert _beside(out) == []


def test_a_users_files_survive_and_our_stale_entries_go(tmp_path):
    out = tmp_path / "out"
    _run(out, {"metrics.csv": "old", "figures/a.png": "f"}, command="evaluate")
    _write(out, {"notes.txt": "mine", "mine/data.csv": "mine"})
    _run(out, {"metrics.csv": "new", "logs/x.npz": "l"})
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([MARKER, "logs", "metrics.csv", "mine", "notes.txt"])  # no stale figures/
    assert (out / "metrics.csv").read_text() == "new"
    assert (out / "notes.txt").read_text() == "mine" and (out / "mine" / "data.csv").read_text() == "mine"
    assert _marker(out)["entries"] == ["logs", "metrics.csv"] and _marker(out)["command"] == "simulate"


def test_a_foreign_folder_is_refused_before_any_work_unless_overwrite(tmp_path):
    out = tmp_path / "results"
    _write(out, {"thesis.tex": "mine", "figures/plot.png": "mine", "metrics.csv": "mine"})
    ran = []
    with pytest.raises(InputError, match="not written by smedirl.*--overwrite") as err:
        with staged_output(out, "simulate"):
            ran.append(True)
    assert not ran and err.value.source == str(out) and _beside(out) == []
    _run(out, {"metrics.csv": "ours", "logs/x": "l"}, overwrite=True)
    assert (out / "thesis.tex").read_text() == "mine" and (out / "figures" / "plot.png").read_text() == "mine"
    assert (out / "metrics.csv").read_text() == "ours"  # same-named: replaced, as asked
    assert _marker(out)["entries"] == ["logs", "metrics.csv"]
    _run(out, {"summary.md": "s"})  # now ours: previous entries replaced, the user's kept
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "figures", "summary.md", "thesis.tex"])


def test_an_empty_folder_needs_no_overwrite(tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    _run(out, {"a": "1"})
    assert (out / "a").read_text() == "1"


def test_a_users_entry_named_like_one_of_ours_is_never_replaced_without_overwrite(tmp_path):
    out = tmp_path / "out"
    _run(out, {"metrics.csv": "ours"})
    _write(out, {"figures/mine.png": "mine"})
    with pytest.raises(InputError, match="not written by smedirl") as err:
        _run(out, {"metrics.csv": "new", "figures/a.png": "ours"}, command="evaluate")
    assert err.value.source == str(out / "figures")
    assert (out / "figures" / "mine.png").read_text() == "mine" and (out / "metrics.csv").read_text() == "ours"
    assert _beside(out) == []


def test_out_as_a_file_the_root_or_an_unwritable_folder_fails_before_any_work(tmp_path):
    ran = []
    file = tmp_path / "file.txt"
    file.write_text("x")
    for out, source, match in [
        (file, file, "is not a folder"),
        (file / "sub", file, "is not a folder"),
        ("/", "/", "root"),
    ]:
        with pytest.raises(InputError, match=match) as err:
            with staged_output(out, "simulate"):
                ran.append(out)
        assert err.value.source == str(source)
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        if os.access(locked, os.W_OK):
            pytest.skip("running as root: permissions are not enforced")
        with pytest.raises(InputError, match="cannot be written") as err:
            with staged_output(locked / "out", "simulate"):
                ran.append(locked)
        assert err.value.source == str(locked)
    finally:
        locked.chmod(0o700)
    assert not ran and file.read_text() == "x"


@pytest.mark.parametrize("out", ["", "."])
def test_the_current_folder_is_refused_when_not_empty(tmp_path, monkeypatch, out):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.txt").write_text("mine")
    with pytest.raises(InputError, match="not written by smedirl") as err:
        _run(out, {"a": "1"})
    assert err.value.source == str(tmp_path) and sorted(os.listdir(tmp_path)) == ["mine.txt"]


def test_an_error_leaves_out_as_it_was(tmp_path):
    out = tmp_path / "out"
    _run(out, {"metrics.csv": "old"})
    before = (out / MARKER).read_text()
    with pytest.raises(RuntimeError):
        with staged_output(out, "evaluate") as tmp:
            _write(tmp, {"metrics.csv": "new"})
            raise RuntimeError("boom")
    assert (out / "metrics.csv").read_text() == "old" and (out / MARKER).read_text() == before
    assert _beside(out) == []


def test_leftovers_of_a_killed_run_are_removed_by_the_next_and_nothing_else(tmp_path):
    out = tmp_path / "out"
    staging = tmp_path / ".out.smedirl-k1ll3d_x.tmp"
    _write(staging, {"logs/a.npz": "half"})
    _write(tmp_path, {".out.lock": "", ".other.smedirl-abcdefgh.tmp": "not ours to clean", ".out.backup": "user"})
    _run(out, {"a": "1"})
    assert _beside(out) == [".other.smedirl-abcdefgh.tmp", ".out.backup"]


def test_a_tampered_marker_is_refused_and_never_followed_outside(tmp_path):
    out, victim = tmp_path / "out", tmp_path / "victim"
    victim.mkdir()
    _run(out, {"a": "1"})
    for entries in (["../victim"], ["/"], "a", [MARKER]):
        (out / MARKER).write_text(json.dumps({"format": "smedirl-output", "version": 1, "entries": entries}))
        with pytest.raises(InputError, match="--overwrite") as err:
            _run(out, {"a": "2"})
        assert err.value.source == str(out / MARKER)
    (out / MARKER).write_text("{not json")
    with pytest.raises(InputError, match="not a readable smedirl output marker"):
        _run(out, {"a": "2"})
    _run(out, {"b": "2"}, overwrite=True)  # untrusted marker: nothing of it is removed
    assert victim.is_dir() and sorted(p.name for p in out.iterdir()) == sorted([MARKER, "a", "b"])


def test_merge_keeps_the_previous_entries(tmp_path):
    out = tmp_path / "demos"
    _run(out, {"manifest.json": "1", "demo_000.npz": "d0"}, command="demos")
    _run(out, {"manifest.json": "2", "demo_001.npz": "d1"}, command="demos import", merge=True)
    assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "demo_000.npz", "demo_001.npz", "manifest.json"])
    assert (out / "manifest.json").read_text() == "2"
    assert _marker(out)["entries"] == ["demo_000.npz", "demo_001.npz", "manifest.json"]


class Killed(BaseException):
    """A simulated kill: raised by a rename, so no later step runs."""


def _killing_at(n: int, real):
    """A stand-in for `move_into_place` that raises `Killed` instead of its n-th rename."""
    calls = []

    def rename(src, dst):
        calls.append(dst)
        if len(calls) == n:
            raise Killed
        real(src, dst)

    return rename


def test_a_kill_at_any_rename_while_publishing_is_cleaned_up_by_the_next_run(tmp_path, monkeypatch):
    real = io_utils.move_into_place
    for n in range(1, 12):
        out = tmp_path / str(n) / "out"
        _run(out, {"metrics.csv": "1", "figures/a.png": "f", "old.txt": "o"}, command="evaluate")
        _write(out, {"mine.txt": "mine"})
        monkeypatch.setattr(io_utils, "move_into_place", _killing_at(n, real))
        try:
            _run(out, {"metrics.csv": "2", "logs/x.npz": "l"})
        except Killed:
            pass
        monkeypatch.setattr(io_utils, "move_into_place", real)
        _run(out, {"metrics.csv": "3", "summary.md": "s"})
        assert sorted(p.name for p in out.iterdir()) == sorted([MARKER, "metrics.csv", "mine.txt", "summary.md"])
        assert (out / "metrics.csv").read_text() == "3" and _beside(out) == []
