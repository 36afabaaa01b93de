"""Settings: config dataclass fields that carry their own help text, bounds and choices.

A field declared with `setting` is the single source of its default, its documentation, its
check (`check_settings`, called by the config's `__post_init__`) and the command-line flag that
`smedirl.cli.config_flags` generates for it:

    @dataclass(frozen=True)
    class TrainConfig:
        lr: float = setting(5e-4, "Adam learning rate", within="(0, 1]")
"""

from __future__ import annotations

import dataclasses
import math
import re
import types
import typing
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, field
from typing import Any

_INTERVAL = re.compile(r"^([\[(])\s*(\S+)\s*,\s*(\S+)\s*([\])])$")


@dataclass(frozen=True)
class Interval:
    """A closed, open or half-open range of numbers, written as in maths: "(0, 1]", "[1, inf)"."""

    low: float
    high: float
    low_open: bool
    high_open: bool

    @classmethod
    def parse(cls, text: str) -> Interval:
        """The interval of `text`, e.g. "[0, inf)"."""
        m = _INTERVAL.match(text)
        if not m:
            raise ValueError(f"not an interval: {text!r}")
        return cls(float(m[2]), float(m[3]), m[1] == "(", m[4] == ")")

    def __contains__(self, x: object) -> bool:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or math.isnan(x):
            return False
        above = x > self.low if self.low_open else x >= self.low
        below = x < self.high if self.high_open else x <= self.high
        return above and below

    def __str__(self) -> str:
        def num(v: float) -> str:
            return "inf" if v == math.inf else "-inf" if v == -math.inf else f"{v:g}"

        return f"{'(' if self.low_open else '['}{num(self.low)}, {num(self.high)}{')' if self.high_open else ']'}"


def setting(
    default: Any = MISSING,
    help: str = "",
    *,
    within: str | None = None,
    choices: tuple[str, ...] | None = None,
    pattern: tuple[str, str] | None = None,
    flag: bool = True,
    default_factory: Any = MISSING,
) -> Any:
    """A dataclass field with its help text, bounds (`within`, an `Interval`; every element of a
    tuple value), allowed values (`choices`, or `pattern`: (regular expression a text must
    match whole, how to say it)) and whether the command line offers it (`flag`)."""
    meta = {
        "help": help,
        "within": Interval.parse(within) if within else None,
        "choices": choices,
        "pattern": pattern,
        "flag": flag,
    }
    return field(default=default, default_factory=default_factory, metadata=meta)


def field_types(cls: type) -> dict[str, Any]:
    """Each field's resolved type annotation (string annotations evaluated)."""
    return typing.get_type_hints(cls)


def problem(meta: Mapping[str, Any], value: Any) -> str | None:
    """Why `value` is not allowed by a field's metadata `meta` (None when it is)."""
    within, choices = meta.get("within"), meta.get("choices")
    values = value if isinstance(value, tuple) else (value,)
    if value is None:
        return None
    if within is not None and any(v not in within for v in values):
        return f"must be in {within}, got {_show(value)}"
    if choices is not None and any(v not in choices for v in values):
        return f"must be one of {', '.join(map(str, choices))}, got {_show(value)}"
    pattern = meta.get("pattern")
    if pattern is not None and any(not re.fullmatch(pattern[0], str(v)) for v in values):
        return f"must be {pattern[1]}, got {_show(value)}"
    return None


def value_kind(annotation: Any) -> tuple[type, bool]:
    """(scalar type, is a tuple of them) of a field annotation: (int, False) for `int | None`,
    (int, True) for `tuple[int, ...]`."""
    if isinstance(annotation, types.UnionType) or typing.get_origin(annotation) is typing.Union:
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        annotation = args[0] if len(args) == 1 else annotation
    if typing.get_origin(annotation) is tuple:
        return typing.get_args(annotation)[0], True
    return annotation, False


def read_value(meta: Mapping[str, Any], scalar: type, many: bool, text: str) -> Any:
    """The value of `text` for a field (comma-separated when `many`), checked against its
    metadata `meta`; ValueError says what was expected. Only ASCII digits count as numbers."""
    what = f"comma-separated {scalar.__name__}s" if many else f"a{'n' if scalar is int else ''} {scalar.__name__}"
    try:
        if not text.isascii():
            raise ValueError(text)
        value = tuple(scalar(t) for t in text.split(",")) if many else scalar(text)
    except ValueError:
        raise ValueError(f"expected {what}, got {text!r}") from None
    why = problem(meta, value)
    if why:
        raise ValueError(why)
    return value


def config_from_text(cls: type, items: tuple[tuple[str, str], ...]) -> Any:
    """A `cls` config from (field, text) pairs, each read and checked as `read_value` does;
    ValueError names an unknown, repeated or bad field."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = field_types(cls)
    values: dict[str, Any] = {}
    for key, text in items:
        if key not in fields or key in values:
            raise ValueError(f"unknown or repeated option {key!r} (known: {', '.join(fields)})")
        try:
            values[key] = read_value(fields[key].metadata, *value_kind(hints[key]), text)
        except ValueError as err:
            raise ValueError(f"option {key}: {err}") from None
    return cls(**values)


def _show(value: Any) -> str:
    return ",".join(map(str, value)) if isinstance(value, tuple) else str(value)


def check_settings(config: Any) -> None:
    """Raise ValueError naming the first field of `config` outside its bounds or choices."""
    for f in dataclasses.fields(config):
        why = problem(f.metadata, getattr(config, f.name))
        if why:
            raise ValueError(f"{f.name} {why}")


def updated(config: Any, changes: dict[str, Any]) -> Any:
    """`config` with `changes` applied; a dict for a nested config field updates that config."""
    nested = {
        k: updated(getattr(config, k), v)
        for k, v in changes.items()
        if isinstance(v, dict) and dataclasses.is_dataclass(getattr(config, k))
    }
    return dataclasses.replace(config, **(changes | nested))
