"""The one error type that bad input raises: it names the file and the field."""

from __future__ import annotations

import re
from pathlib import Path

_CONTROL = re.compile(r"[\x00-\x1f\x7f]")


class SmedirlError(Exception):
    """Base class of every error smedirl raises on purpose."""


class InputError(SmedirlError):
    """Bad input: a malformed file, a missing or wrong field, an impossible episode.

    The message always names the file (when there is one) and the field, on one line: control
    characters in either (a newline in a file name or a YAML key) are shown escaped.
    """

    def __init__(self, source: str | Path | None, field: str | None, message: str):
        self.source = str(source) if source is not None else None
        self.field = field
        self.reason = message
        where = self.source or "<input>"
        if field:
            where += f": field '{field}'"
        super().__init__(one_line(f"{where}: {message}"))

    def __reduce__(self):
        """Pickle by the constructor's arguments: Exception's default pickles the message alone,
        and unpickling then fails (in a worker pool's result thread, which then waits forever)."""
        return (type(self), (self.source, self.field, self.reason), self.__dict__)


def one_line(text: str) -> str:
    """`text` with every control character (newlines included) escaped, as repr shows it."""
    return _CONTROL.sub(lambda m: repr(m.group())[1:-1], text)
