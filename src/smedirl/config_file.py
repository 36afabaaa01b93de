"""Config overrides in a YAML file: settings named by dotted path ("train.epochs") or nested.

    train:
      epochs: 12
      extrapolate_radius: 12.5
    plan_horizon: 25

Every value is read and checked as its flag would be (`smedirl.configs.read_value`: bounds,
choices, patterns), so a bad file stops with one `InputError` naming the file and the field.
`smedirl reproduce --config FILE` takes such a file; `smedirl tune` writes its best config as one.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from smedirl.configs import field_types, read_value, updated, value_kind
from smedirl.errors import InputError
from smedirl.fields import read_yaml
from smedirl.io_utils import atomic_write_text


def leaf_settings(cls: type, skip: tuple[str, ...] = (), prefix: str = "") -> dict[str, tuple[dataclasses.Field, Any]]:
    """Every flagged setting of the config class `cls` that is no nested config, by dotted path
    (minus those in `skip`): path -> (its dataclass field, its type annotation)."""
    hints = field_types(cls)
    out: dict[str, tuple[dataclasses.Field, Any]] = {}
    for f in dataclasses.fields(cls):
        name, kind = prefix + f.name, hints[f.name]
        if name in skip or not f.metadata.get("flag", False):
            continue
        if isinstance(kind, type) and dataclasses.is_dataclass(kind):
            out |= leaf_settings(kind, skip, name + ".")
        else:
            out[name] = (f, kind)
    return out


def read_setting(source: str | Path, name: str, setting: tuple[dataclasses.Field, Any], value: Any) -> Any:
    """The YAML `value` of the setting `name` (a `leaf_settings` entry), checked as its flag is."""
    f, kind = setting
    scalar, many = value_kind(kind)
    if value is None and _optional(kind):
        return None
    if scalar is bool:
        if not isinstance(value, bool):
            raise InputError(source, name, f"expected true or false, got {value!r}")
        return value
    if many and not isinstance(value, list) or not many and isinstance(value, (list, dict, bool)):
        raise InputError(source, name, f"expected {'a list' if many else 'one value'}, got {value!r}")
    text = ",".join(map(str, value)) if many else str(value)
    try:
        return read_value(f.metadata, scalar, many, text)
    except ValueError as err:
        raise InputError(source, name, str(err)) from None


def _optional(kind: Any) -> bool:
    """Whether a type annotation admits None."""
    union = isinstance(kind, types.UnionType) or typing.get_origin(kind) is typing.Union
    return union and type(None) in typing.get_args(kind)


def flatten(
    data: Any, source: str | Path, prefix: str = "", nested: Callable[[Any], bool] = lambda v: isinstance(v, dict)
) -> dict[str, Any]:
    """A YAML mapping, nested or with dotted keys, as {dotted path: value}; `nested(value)` says
    which values are mappings of further settings (default: every mapping)."""
    if not isinstance(data, dict):
        raise InputError(source, prefix.rstrip(".") or None, "expected a mapping of settings")
    out: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if nested(value):
            out |= flatten(value, source, name + ".", nested)
        elif name in out:
            raise InputError(source, name, "given twice")
        else:
            out[name] = value
    return out


def nest(values: dict[str, Any]) -> dict[str, Any]:
    """{dotted path: value} as nested dicts, as `smedirl.configs.updated` takes them."""
    out: dict[str, Any] = {}
    for name, value in values.items():
        *parents, leaf = name.split(".")
        node = out
        for p in parents:
            node = node.setdefault(p, {})
        node[leaf] = value
    return out


def unknown(source: str | Path, name: str, known: dict[str, Any]) -> InputError:
    """The error for a setting `name` that is not among `known`."""
    return InputError(source, name, f"no such setting (known: {', '.join(known)})")


def read_overrides(path: str | Path, base: Any, skip: tuple[str, ...] = ()) -> Any:
    """`base` (a config instance) with the overrides of the YAML file `path` applied."""
    known = leaf_settings(type(base), skip)
    changes = {}
    for name, value in flatten(read_yaml(path) or {}, path).items():
        if name not in known:
            raise unknown(path, name, known)
        changes[name] = read_setting(path, name, known[name], value)
    try:
        return updated(base, nest(changes))
    except ValueError as err:
        raise InputError(path, None, str(err)) from None


def write_overrides(path: str | Path, values: dict[str, Any]) -> None:
    """Write {dotted path: value} as a nested override file that `read_overrides` reads back."""
    plain = {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()}
    atomic_write_text(path, yaml.safe_dump(nest(plain), sort_keys=True))
