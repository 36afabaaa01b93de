"""Strict reading of text documents: every bad file or field raises one `InputError` naming it.

`read_bytes` / `read_text` are how the input loaders (scenes, ROS maps, suites, demo
manifests, CSV demos, dataset metadata) read a file: a missing, special, oversized or non-UTF-8
file is an error naming it. `read_yaml` parses with `StrictLoader` (a duplicate key is an
error), `read_json` likewise, and `Fields` hands out typed, bounded fields.
"""

from __future__ import annotations

import json
import math
import numbers
import re
import reprlib
import stat
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from smedirl.errors import InputError

#: Largest text file read (bytes): far above any smedirl document, far below memory.
MAX_TEXT_BYTES = 16 * 2**20
#: Largest YAML document (bytes): parsing takes seconds per MiB, and scenes and suites are KiB.
MAX_YAML_BYTES = 4 * 2**20
#: Longest identifier (episode id, scene name, file name in a folder); see `is_identifier`.
MAX_IDENTIFIER = 64
#: Longest list that an array field of open length takes unless it names its own bound.
MAX_ARRAY_LENGTH = 1000
_IDENTIFIER = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
_BRIEF = reprlib.Repr()
_BRIEF.maxstring, _BRIEF.maxother, _BRIEF.maxlist, _BRIEF.maxdict, _BRIEF.maxlevel = 60, 60, 6, 6, 3


def brief(value: Any) -> str:
    """A short repr of a parsed value, for error messages (bounded however big the value)."""
    return _BRIEF.repr(value)


def is_identifier(text: Any, max_length: int = MAX_IDENTIFIER) -> bool:
    """Whether `text` is a safe name: 1-`max_length` letters, digits, '_', '.', '-', starting with
    a letter or digit, so that it can name a file on every system as it is."""
    return isinstance(text, str) and len(text) <= max_length and _IDENTIFIER.fullmatch(text) is not None


def identifier_rule(max_length: int = MAX_IDENTIFIER) -> str:
    """What `is_identifier` asks for, in words."""
    return f"must be 1-{max_length} letters, digits, '_', '.' or '-', starting with a letter or digit"


def safe_name(text: str) -> str:
    """Text as a file or folder name (e.g. "irl:s-medirl_s0" -> "irl_s-medirl_s0")."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_")


def is_file(path: str | Path) -> bool:
    """Whether `path` names an existing regular file; False, not an error, for a name the
    system cannot look up (too long, a NUL byte)."""
    try:
        return Path(path).is_file()
    except (OSError, ValueError):
        return False


def read_bytes(path: str | Path, max_bytes: int = MAX_TEXT_BYTES) -> bytes:
    """A file's bytes. A missing, unreadable or non-regular file (a folder, a pipe that would
    block) or one over `max_bytes` raises an `InputError` naming the file."""
    path = Path(path)
    try:
        if not stat.S_ISREG(path.stat().st_mode):
            raise InputError(path, None, "not a regular file")
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except FileNotFoundError:
        raise InputError(path, None, "file not found") from None
    except OSError as err:
        raise InputError(path, None, f"cannot read file ({err.strerror or err})") from None
    except ValueError:  # a NUL byte in the name
        raise InputError(path, None, "not a valid file name") from None
    if len(data) > max_bytes:
        raise InputError(path, None, f"larger than {max_bytes / 2**20:g} MiB: too big for this format")
    return data


def read_text(path: str | Path, max_bytes: int = MAX_TEXT_BYTES) -> str:
    """A UTF-8 text file's contents (a leading byte-order mark dropped), read by `read_bytes`;
    bytes that are not UTF-8 (a binary file) raise an `InputError` naming the file."""
    data = read_bytes(path, max_bytes)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise InputError(path, None, f"not UTF-8 text (invalid byte at offset {err.start}): a binary file?") from None
    if "\x00" in text:
        raise InputError(path, None, f"not a text file (a NUL byte at offset {text.index(chr(0))})")
    return text


class StrictLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """PyYAML's safe loader (libyaml's when installed), but a key given twice in one mapping is
    an error: PyYAML would silently keep the last value. Merge keys (`<<`) still override."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        """Construct a mapping after checking its explicit keys are distinct."""
        seen: set = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                repeated = key in seen
                seen.add(key)
            except TypeError:  # unhashable: the base class reports it
                continue
            if repeated:
                raise yaml.constructor.ConstructorError(
                    "while constructing a mapping", node.start_mark, f"duplicate key {brief(key)}", key_node.start_mark
                )
        return super().construct_mapping(node, deep)


def read_yaml(path: str | Path) -> Any:
    """Parse a YAML file strictly; any problem names the file (and the line where known)."""
    path = Path(path)
    text = read_text(path, MAX_YAML_BYTES)
    try:
        return yaml.load(text, Loader=StrictLoader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = getattr(err, "problem", None)
        raise InputError(path, None, f"malformed YAML{where}" + (f": {problem}" if problem else "")) from None
    except RecursionError:
        raise InputError(path, None, "malformed YAML: nested too deeply") from None
    except (ValueError, OverflowError) as err:  # e.g. an integer of 5000 digits, a date 2024-13-45
        raise InputError(path, None, f"malformed YAML: a value cannot be read ({brief(str(err))})") from None


def read_json(path: str | Path) -> Any:
    """Parse a JSON file; any problem names the file (and the line where known)."""
    path = Path(path)
    text = read_text(path)
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        raise InputError(path, None, f"not valid JSON (line {err.lineno}: {err.msg})") from None
    except RecursionError:
        raise InputError(path, None, "not valid JSON: nested too deeply") from None
    except ValueError as err:  # e.g. an integer of 5000 digits
        raise InputError(path, None, f"not valid JSON: a value cannot be read ({brief(str(err))})") from None


def finite_number(value: Any) -> float | None:
    """`value` as a finite float when it is a real number (not a bool), else None."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        return None
    try:
        x = float(value)
    except OverflowError:  # an integer beyond float range
        return None
    return x if math.isfinite(x) else None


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

    def number(
        self,
        key: str,
        default: Any = ...,
        minimum: float | None = None,
        positive: bool = False,
        maximum: float | None = None,
    ) -> float:
        """A finite real number, optionally >= minimum, > 0 or <= maximum."""
        value = self.raw(key, default)
        x = finite_number(value)
        if x is None:
            raise self.error(key, f"expected a finite number, got {brief(value)}")
        if positive and x <= 0:
            raise self.error(key, f"must be positive, got {x:g}")
        if minimum is not None and x < minimum:
            raise self.error(key, f"must be >= {minimum:g}, got {x:g}")
        if maximum is not None and x > maximum:
            raise self.error(key, f"must be <= {maximum:g}, got {x:g}")
        return x

    def integer(self, key: str, default: Any = ..., minimum: int | None = None, maximum: int | None = None) -> int:
        """An integer, optionally >= minimum and <= maximum."""
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f"expected an integer, got {brief(value)}")
        if minimum is not None and value < minimum:
            raise self.error(key, f"must be >= {minimum}, got {brief(value)}")
        if maximum is not None and value > maximum:
            raise self.error(key, f"must be <= {maximum}, got {brief(value)}")
        return value

    def text(self, key: str, default: Any = ...) -> str:
        """A string."""
        value = self.raw(key, default)
        if not isinstance(value, str):
            raise self.error(key, f"expected a string, got {brief(value)}")
        return value

    def identifier(self, key: str, default: Any = ..., max_length: int = MAX_IDENTIFIER) -> str:
        """A safe name (`is_identifier`): an episode id, a scene name, a file in a folder."""
        value = self.text(key, default)
        if not is_identifier(value, max_length):
            raise self.error(key, f"{identifier_rule(max_length)}, got {brief(value)}")
        return value

    def boolean(self, key: str, default: Any = ...) -> bool:
        """A boolean."""
        value = self.raw(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f"expected true or false, got {brief(value)}")
        return value

    def array(
        self, key: str, shape: tuple[int | None, ...], default: Any = ..., max_length: int = MAX_ARRAY_LENGTH
    ) -> np.ndarray:
        """A finite numeric array of the given shape; None (first axis only) = any length up to
        `max_length`. Nested lists are checked before any array is built, so a huge value
        (a YAML alias bomb) costs nothing."""
        value = self.raw(key, default)
        try:
            nested = _nested_floats(value, shape, max_length)
        except _TooLong as err:
            raise self.error(key, f"at most {max_length} entries, got {err.length}") from None
        except ValueError:
            raise self.error(key, f"expected finite numbers of shape {_shape(shape)}, got {brief(value)}") from None
        return np.array(nested, dtype=np.float64).reshape([-1 if s is None else s for s in shape])

    def items(self, key: str, max_length: int | None = None) -> list[Any]:
        """A non-empty list, of at most `max_length` entries when given."""
        value = self.raw(key)
        if not isinstance(value, list) or not value:
            raise self.error(key, "expected a non-empty list")
        if max_length is not None and len(value) > max_length:
            raise self.error(key, f"at most {max_length} entries, got {len(value)}")
        return value

    def check_format(self, name: str, versions: tuple[int, ...]) -> int:
        """Check the document's `format` and `version` fields; returns the version."""
        if self.text("format") != name:
            raise self.error("format", f"expected '{name}', got {brief(self.data.get('format'))}")
        version = self.integer("version")
        if version not in versions:
            raise self.error("version", f"unsupported version {brief(version)} (known: {versions})")
        return version

    def done(self) -> None:
        """Reject any field that was never asked for (a typo or an unsupported option)."""
        unknown = sorted(set(self.data) - self._used, key=str)
        if unknown:
            key = unknown[0]
            raise self.error(key if isinstance(key, str) else brief(key), "unknown field")


class _TooLong(ValueError):
    def __init__(self, length: int):
        super().__init__(length)
        self.length = length


def _nested_floats(value: Any, shape: tuple[int | None, ...], max_length: int) -> Any:
    """`value` as nested lists of finite floats of `shape`; ValueError (or _TooLong) if not."""
    if not shape:
        x = finite_number(value)
        if x is None:
            raise ValueError(value)
        return x
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)):
        raise ValueError(value)
    if shape[0] is None and len(value) > max_length:
        raise _TooLong(len(value))
    if shape[0] is not None and len(value) != shape[0]:
        raise ValueError(value)
    return [_nested_floats(v, shape[1:], max_length) for v in value]


def _shape(shape: tuple[int | None, ...]) -> str:
    return "[" + ", ".join("N" if s is None else str(s) for s in shape) + "]"
