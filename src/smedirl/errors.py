"""The one error type that bad input raises: it names the file and the field."""

from __future__ import annotations

from pathlib import Path


class SmedirlError(Exception):
    """Base class of every error smedirl raises on purpose."""


class InputError(SmedirlError):
    """Bad input: a malformed file, a missing or wrong field, an impossible episode.

    The message always names the file (when there is one) and the field.
    """

    def __init__(self, source: str | Path | None, field: str | None, message: str):
        self.source = str(source) if source is not None else None
        self.field = field
        self.reason = message
        where = self.source or "<input>"
        if field:
            where += f": field '{field}'"
        super().__init__(f"{where}: {message}")
