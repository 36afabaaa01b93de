"""Strict reading of YAML documents: every bad field raises one `InputError` naming it."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from smedirl.errors import InputError


def read_yaml(path: str | Path) -> Any:
    """Parse a YAML file; a missing file or a syntax error names the file (and the line)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as err:
        raise InputError(path, None, f"cannot read file ({err.strerror})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise InputError(path, None, f"malformed YAML{where}") from None


class Fields:
    """A view of one YAML mapping that hands out typed fields and rejects unknown ones.

    `prefix` is the dotted path of this mapping inside the document, used in error messages.
    """

    def __init__(self, data: Any, source: str | Path, prefix: str = ""):
        self.source = source
        self.prefix = prefix
        if not isinstance(data, dict):
            raise InputError(source, prefix or None, "expected a mapping")
        self.data = data
        self._used: set[str] = set()

    def name(self, key: str) -> str:
        """The dotted field name of `key` inside the document."""
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, key: str, message: str) -> InputError:
        """An `InputError` for field `key`."""
        return InputError(self.source, self.name(key), message)

    def raw(self, key: str, default: Any = ...) -> Any:
        """The field's value as parsed; missing without a default is an error."""
        self._used.add(key)
        if key not in self.data:
            if default is ...:
                raise self.error(key, "missing")
            return default
        return self.data[key]

    def sub(self, key: str) -> Fields:
        """The nested mapping at `key`."""
        return Fields(self.raw(key), self.source, self.name(key))

    def number(self, key: str, default: Any = ..., minimum: float | None = None, positive: bool = False) -> float:
        """A finite real number, optionally >= minimum or > 0."""
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise self.error(key, f"expected a finite number, got {value!r}")
        if positive and value <= 0:
            raise self.error(key, f"must be positive, got {value}")
        if minimum is not None and value < minimum:
            raise self.error(key, f"must be >= {minimum}, got {value}")
        return float(value)

    def integer(self, key: str, default: Any = ..., minimum: int | None = None) -> int:
        """An integer, optionally >= minimum."""
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f"expected an integer, got {value!r}")
        if minimum is not None and value < minimum:
            raise self.error(key, f"must be >= {minimum}, got {value}")
        return value

    def text(self, key: str, default: Any = ...) -> str:
        """A string."""
        value = self.raw(key, default)
        if not isinstance(value, str):
            raise self.error(key, f"expected a string, got {value!r}")
        return value

    def boolean(self, key: str, default: Any = ...) -> bool:
        """A boolean."""
        value = self.raw(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f"expected true or false, got {value!r}")
        return value

    def array(self, key: str, shape: tuple[int | None, ...], default: Any = ...) -> np.ndarray:
        """A numeric array of the given shape (None = any length along that axis)."""
        value = self.raw(key, default)
        try:
            arr = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            raise self.error(key, f"expected numbers of shape {_shape(shape)}") from None
        ok = arr.ndim == len(shape) and all(s is None or s == n for s, n in zip(shape, arr.shape))
        if not ok or not np.all(np.isfinite(arr)):
            raise self.error(key, f"expected finite numbers of shape {_shape(shape)}, got {value!r}")
        return arr

    def items(self, key: str) -> list[Any]:
        """A non-empty list."""
        value = self.raw(key)
        if not isinstance(value, list) or not value:
            raise self.error(key, "expected a non-empty list")
        return value

    def check_format(self, name: str, versions: tuple[int, ...]) -> int:
        """Check the document's `format` and `version` fields; returns the version."""
        if self.text("format") != name:
            raise self.error("format", f"expected '{name}', got {self.data.get('format')!r}")
        version = self.integer("version")
        if version not in versions:
            raise self.error("version", f"unsupported version {version} (known: {versions})")
        return version

    def done(self) -> None:
        """Reject any field that was never asked for (a typo or an unsupported option)."""
        unknown = sorted(set(self.data) - self._used)
        if unknown:
            raise self.error(unknown[0], "unknown field")


def _shape(shape: tuple[int | None, ...]) -> str:
    return "[" + ", ".join("N" if s is None else str(s) for s in shape) + "]"
