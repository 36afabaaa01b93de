"""Publishing an export atomically: written beside `--out` under a temporary name, then renamed."""

from __future__ import annotations

import contextlib
import os
import shutil
from collections.abc import Iterator
from pathlib import Path

from smedirl.errors import InputError
from smedirl.io_utils import _temporary, move_into_place


@contextlib.contextmanager
def published(out: Path, overwrite: bool, folder: bool) -> Iterator[Path]:
    """Yield a path named like `out` in a fresh temporary folder beside it; once the block has
    written it (a file, or a folder when `folder`), it replaces `out`. On any error nothing is
    left. An existing `out` is refused unless `overwrite`, and even then only one of the kind
    written (a file; a folder only if it holds a rosbag2 ``metadata.yaml``)."""
    out = Path(os.path.abspath(out))
    _check(out, overwrite, folder)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        temporary = _temporary(out.parent, out.name, directory=True)
    except OSError as err:
        raise InputError(out.parent, None, f"cannot be written ({err.strerror})") from None
    try:
        staged = temporary / out.name
        yield staged
        if os.path.lexists(out):
            move_into_place(out, temporary / ".replaced")
        move_into_place(staged, out)
    finally:
        shutil.rmtree(temporary, ignore_errors=True)


def _check(out: Path, overwrite: bool, folder: bool) -> None:
    if not out.name:
        raise InputError(out, "--out", "the file system's root cannot be an output")
    if not os.path.lexists(out):
        return
    if not overwrite:
        raise InputError(out, "--out", "exists: choose another --out, or pass --overwrite")
    if folder and not (out.is_dir() and not out.is_symlink() and (out / "metadata.yaml").is_file()):
        raise InputError(out, "--out", "exists and is not a rosbag2 folder (no metadata.yaml): not replaced")
    if not folder and (out.is_dir() or not out.is_file()):
        raise InputError(out, "--out", "exists and is not a file: not replaced")
