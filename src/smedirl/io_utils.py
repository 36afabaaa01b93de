"""Atomic file writing, output folders and their locks.

Nothing half-written is ever left behind, nothing smedirl did not write is ever removed, and
one process at a time writes a folder. Every file or folder is put in place by a rename in
`move_into_place`, the one step a kill can fall between: tests replace it to simulate a kill
after any number of writes. Temporaries are named ``.NAME.smedirl-XXXXXXXX.tmp`` beside NAME,
so that a later run can tell the ones a killed run left (`remove_temporaries`).
"""

from __future__ import annotations

import contextlib
import csv
import fcntl
import io
import json
import os
import re
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from smedirl.errors import InputError

#: The file that marks a folder as written by smedirl and lists the entries it wrote there.
MARKER = ".smedirl-output.json"
MARKER_FORMAT = "smedirl-output"
_TEMPORARY = re.compile(r"\.(?P<of>.+)\.smedirl-[A-Za-z0-9_]+\.tmp")


def move_into_place(src: str | Path, dst: str | Path) -> None:
    """Rename `src` over `dst` (atomic on one file system): how every write is published."""
    os.replace(src, dst)


def _temporary(folder: Path, name: str, *, directory: bool = False) -> Path:
    """A fresh temporary file (or folder) in `folder`, named after the entry `name` it stands for."""
    prefix, suffix = f".{name}.smedirl-", ".tmp"
    if directory:
        return Path(tempfile.mkdtemp(dir=folder, prefix=prefix, suffix=suffix))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=prefix, suffix=suffix)
    os.close(fd)
    return Path(tmp)


def remove_temporaries(folder: str | Path, of: str | None = None) -> None:
    """Remove the temporaries (files or folders) that killed writes left in `folder`: all of
    them, or those standing for the entry named `of`."""
    try:
        entries = list(Path(folder).iterdir())
    except (FileNotFoundError, NotADirectoryError):
        return
    for entry in entries:
        match = _TEMPORARY.fullmatch(entry.name)
        if match and (of is None or match["of"] == of):
            if entry.is_dir() and not entry.is_symlink():
                shutil.rmtree(entry, ignore_errors=True)
            else:
                entry.unlink(missing_ok=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | Path, data: bytes) -> None:
    """Write `data` to a temporary file beside `path`, then rename it over `path`.

    Readers see the old file or the new one, never half of one. The file gets the usual
    permissions (0666 less the umask), not mkstemp's private 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _temporary(path.parent, path.name)
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        move_into_place(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def pending_path(path: str | Path) -> Path:
    """Where the next version of `path` waits (``.NAME.pending``) until `commit_pending`."""
    path = Path(path)
    return path.with_name(f".{path.name}.pending")


def commit_pending(path: str | Path) -> None:
    """Move the pending version of `path` (`pending_path`) over it, durably."""
    path = Path(path)
    move_into_place(pending_path(path), path)
    fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write `text` to `path` atomically (see `write_atomic`)."""
    write_atomic(path, text.encode())


def write_csv(path: str | Path, rows: list[dict], fieldnames: list[str] | None = None) -> None:
    """Write `rows` (dicts) as a CSV file with a header, atomically; the columns are
    `fieldnames`, else the first row's keys."""
    buffer = io.StringIO(newline="")
    writer = csv.DictWriter(buffer, fieldnames=fieldnames or list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, buffer.getvalue())


def save_figure(fig: Any, path: str | Path, dpi: int) -> None:
    """Save a matplotlib figure atomically, in the format its suffix names (.png, .svg, ...)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, dpi=dpi, format=Path(path).suffix.lstrip(".") or "png")
    write_atomic(path, buffer.getvalue())


@contextlib.contextmanager
def atomic_path(out: str | Path) -> Iterator[Path]:
    """Yield a file path in a fresh temporary folder beside `out`, for writers that need a file
    name (video encoders); on success that file replaces `out`, on any error nothing is left."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    folder = _temporary(out.parent, out.name, directory=True)
    try:
        tmp = folder / f"partial{out.suffix}"
        yield tmp
        move_into_place(tmp, out)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def output_folder(out: str | Path) -> Path:
    """`out` made absolute, if it can be an output folder; else an InputError naming it (a file,
    the file system's root, a folder that cannot be written)."""
    path = Path(os.path.abspath(out))
    if not path.name:
        raise InputError(path, None, "the file system's root cannot be an output folder")
    if path.exists() and not path.is_dir():
        raise InputError(path, None, "exists and is not a folder")
    probe = path
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise InputError(probe, None, "exists and is not a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise InputError(probe, None, "cannot be written")
    return path


def _acquire(lock: Path, folder: Path) -> int:
    """An open descriptor of `lock` holding its exclusive flock; refused if another holds it."""
    while True:
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as err:
            raise InputError(lock.parent, None, f"cannot be written ({err.strerror})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            raise InputError(
                folder, None, "in use by another smedirl process (wait for it, or choose another --out)"
            ) from None
        try:
            if os.stat(lock).st_ino == os.fstat(fd).st_ino:
                return fd
        except FileNotFoundError:
            pass
        os.close(fd)  # its holder removed it as we opened it: lock the new one


@contextlib.contextmanager
def folder_lock(out: str | Path) -> Iterator[Path]:
    """Hold the OS lock of the folder `out` (a flock on ``.NAME.lock`` beside it) while the block
    runs; yields the folder as an absolute path (`output_folder`).

    A second process asking for the same folder gets an InputError at once ("in use"). Once the
    lock is held, the temporaries that a killed run left beside the folder are removed.
    """
    folder = output_folder(out)
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(folder.parent, None, f"cannot be created ({err.strerror})") from None
    lock = folder.parent / f".{folder.name}.lock"
    fd = _acquire(lock, folder)
    try:
        remove_temporaries(folder.parent, of=folder.name)
        yield folder
    finally:
        lock.unlink(missing_ok=True)  # still holding it: a waiting opener sees another inode
        os.close(fd)


def _read_marker(folder: Path) -> list[str]:
    """The entries smedirl wrote in `folder`, from its marker; an InputError if it is unreadable."""
    path = folder / MARKER
    try:
        doc = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise InputError(path, None, f"not a readable smedirl output marker ({err}); pass --overwrite") from None
    entries = doc.get("entries") if isinstance(doc, dict) else None
    if not isinstance(entries, list) or doc.get("format") != MARKER_FORMAT:
        raise InputError(path, "entries", "not a smedirl output marker; pass --overwrite")
    for name in entries:
        if not isinstance(name, str) or name in ("", ".", "..", MARKER) or "/" in name or "\0" in name:
            raise InputError(path, "entries", f"{name!r} is not an entry name; pass --overwrite")
    return entries


def _write_marker(folder: Path, command: str, entries: list[str]) -> None:
    doc = {"format": MARKER_FORMAT, "version": 1, "command": command, "entries": sorted(set(entries))}
    atomic_write_text(folder / MARKER, json.dumps(doc, indent=2) + "\n")


def _previous_entries(folder: Path, overwrite: bool) -> list[str]:
    """What smedirl wrote in `folder` before; a non-empty folder it did not write is refused
    unless `overwrite`."""
    if not folder.is_dir():
        return []
    if (folder / MARKER).exists():
        try:
            return _read_marker(folder)
        except InputError:
            if overwrite:
                return []
            raise
    if overwrite or not any(folder.iterdir()):
        return []
    raise InputError(
        folder,
        None,
        "exists, is not empty and was not written by smedirl: choose another --out, or pass --overwrite "
        "(it replaces only what smedirl writes there and keeps every other file)",
    )


def _publish(staged: Path, folder: Path, previous: list[str], command: str, overwrite: bool, merge: bool) -> None:
    """Move the staged entries into `folder`; its previous entries (of ours) go unless `merge`.

    Replaced entries are moved into the staging folder, removed with it. The marker lists a
    superset of our entries at every moment, so a run killed half way is cleaned up by the next.
    """
    new = sorted(p.name for p in staged.iterdir())
    foreign = [n for n in new if n not in previous and os.path.lexists(folder / n)]
    if foreign and not overwrite:
        raise InputError(
            folder / foreign[0], None, "exists and was not written by smedirl: move it, or pass --overwrite"
        )
    gone = [] if merge else [n for n in previous if n not in new]
    kept = [n for n in previous if n not in gone]
    folder.mkdir(exist_ok=True)
    _write_marker(folder, command, previous + new)
    trash = staged / ".smedirl-replaced"
    trash.mkdir()
    for name in new + gone:
        if os.path.lexists(folder / name):
            move_into_place(folder / name, trash / name)
        if name in new:
            move_into_place(staged / name, folder / name)
    _write_marker(folder, command, kept + new)


@contextlib.contextmanager
def staged_output(out: str | Path, command: str, *, overwrite: bool = False, merge: bool = False) -> Iterator[Path]:
    """Yield a temporary folder beside `out` to write into; on success its entries move into `out`.

    `out` is locked for the whole block (`folder_lock`) and marked as ours (`MARKER`, naming
    `command` and the entries written). Before any work: a non-empty `out` without our marker is
    refused unless `overwrite`. On success the entries of our previous run there are replaced
    (kept, but for those rewritten, with `merge`); nothing else in `out` is ever touched, but for
    same-named entries with `overwrite`. On any error the temporary folder is removed and `out`
    is left as it was.
    """
    with folder_lock(out) as folder:
        previous = _previous_entries(folder, overwrite)
        staged = _temporary(folder.parent, folder.name, directory=True)
        try:
            yield staged
            _publish(staged, folder, previous, command, overwrite, merge)
        finally:
            shutil.rmtree(staged, ignore_errors=True)
