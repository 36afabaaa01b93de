"""Shared pieces of the property-based tests: settings, the one-error check, a write guard.

Every test here asserts the input promise: a hostile input either raises one `InputError` (one
line, naming the file) or is accepted and valid, and nothing outside the test's tmp folder is
written, moved or removed (`only_touching`, from Python's audit hooks).
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from pathlib import Path

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from smedirl.errors import InputError

#: SMEDIRL_FUZZ_SCALE=10 runs ten times the examples, drawn afresh (to explore locally); by
#: default every run draws the same ones, so that CI stays reproducible.
SCALE = float(os.environ.get("SMEDIRL_FUZZ_SCALE", "1"))
#: No example database (it would be written into the working tree), no deadline (shared CPUs).
FUZZ = dict(
    deadline=None,
    database=None,
    derandomize=SCALE == 1,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


def fuzz(max_examples: int):
    """The settings of one property: `max_examples` generated cases (times `SCALE`)."""
    return settings(max_examples=max(1, int(max_examples * SCALE)), **FUZZ)


def assert_one_error(err: InputError, *sources: str | Path) -> None:
    """The error is one line and names one of `sources` first."""
    text = str(err)
    assert "\n" not in text and "\r" not in text, text
    assert err.source in {str(s) for s in sources}, (err.source, sources)
    assert text.startswith(err.source), text


_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_TRUNC | os.O_APPEND
_CHANGES = {"os.rename", "os.remove", "os.rmdir", "os.mkdir", "os.chmod", "os.truncate", "shutil.rmtree", "os.link"}
_allowed: list[str] = []  # the root writes may go to, while a guard is active
_touched: list[str] = []


def _writes(event: str, args: tuple) -> list:
    """The paths an audited event writes to, changes or removes."""
    if event == "open":
        path, mode, flags = args
        writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or bool(flags & _WRITE_FLAGS)
        return [path] if writing else []
    if event == "os.rename":
        return list(args[:2])
    return [args[0]] if event in _CHANGES else []


def _audit(event: str, args: tuple) -> None:
    if not _allowed or (event != "open" and event not in _CHANGES and event != "os.rename"):
        return
    for path in _writes(event, args):
        if isinstance(path, int):
            continue  # an open file descriptor
        full = os.path.abspath(os.fsdecode(path))
        if not (full == _allowed[-1] or full.startswith(_allowed[-1] + os.sep)):
            _touched.append(f"{event} {full}")


sys.addaudithook(_audit)


@contextlib.contextmanager
def only_touching(root: Path) -> Iterator[None]:
    """Fail if the block writes, moves or removes anything outside `root`."""
    _touched.clear()
    bytecode, sys.dont_write_bytecode = sys.dont_write_bytecode, True  # late imports write no .pyc
    _allowed.append(os.path.realpath(root))
    try:
        yield
    finally:
        _allowed.pop()
        sys.dont_write_bytecode = bytecode
    assert not _touched, f"touched outside {root}: {_touched[:3]}"


#: Values a hostile document may hold where a number, string or list is expected.
junk = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**30), 10**30),
    st.integers(10**400, 10**401),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.lists(st.integers(-5, 5), max_size=5),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=3),
)
#: Numbers, mostly plausible, sometimes extreme.
numbers = st.one_of(
    st.floats(-10, 10, allow_nan=False),
    st.integers(-10, 10),
    st.sampled_from([0, -0.0, 1e-300, 1e-4, 1e6, 1e300, float("nan"), float("inf"), -float("inf")]),
)


@st.composite
def byte_mutations(draw, text: bytes) -> bytes:
    """`text` with a few random edits: bytes inserted (not UTF-8 ones too), spans deleted,
    lines duplicated (duplicate keys)."""
    data = bytearray(text)
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(data)))
        kind = draw(st.sampled_from(["insert", "delete", "duplicate", "replace"]))
        if kind == "insert":
            text = st.text(st.characters(codec="ascii"), min_size=1, max_size=8).map(str.encode)
            data[at:at] = draw(st.one_of(text, text, st.binary(min_size=1, max_size=8)))
        elif kind == "delete":
            del data[at : at + draw(st.integers(1, 20))]
        elif kind == "replace" and at < len(data):
            data[at] = draw(st.integers(0, 255))
        else:
            start = data.rfind(b"\n", 0, at) + 1
            end = data.find(b"\n", at)
            end = len(data) if end < 0 else end + 1
            data[end:end] = data[start:end]
    return bytes(data)
