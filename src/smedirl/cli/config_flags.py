"""Command-line flags generated from config dataclasses (`smedirl.configs.setting` fields).

Every `setting` field with `flag=True` becomes `--field-name` with its help text, its default
(that of the command's base config) and its check: a value outside the field's bounds or
choices is refused by argparse (exit 2, one line naming the flag). A nested config field
(`TrainConfig.net`) contributes its own fields' flags. Flags left out keep the base config's
value, so a command can apply them over defaults or over a checkpoint's settings alike.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Mapping
from typing import Any

from smedirl.configs import Interval, field_types, read_value, updated, value_kind


def add_config_flags(p: argparse.ArgumentParser, base: Any, *, skip: tuple[str, ...] = (), prefix: str = "") -> None:
    """Add one flag per flagged `setting` field of the config instance `base`, minus those whose
    dotted path (e.g. "train.seed") is in `skip`."""
    hints = field_types(type(base))
    for f in dataclasses.fields(base):
        if prefix + f.name in skip or not f.metadata.get("flag", False):
            continue
        kind, default = hints[f.name], getattr(base, f.name)
        if dataclasses.is_dataclass(kind):
            add_config_flags(p, default, skip=skip, prefix=f"{prefix}{f.name}.")
            continue
        shown = ",".join(map(str, default)) if isinstance(default, tuple) else default
        p.add_argument(
            "--" + f.name.replace("_", "-"),
            dest=prefix + f.name,
            default=argparse.SUPPRESS,
            help=f"{f.metadata['help']} (default {shown})",
            **_parsing(f, kind),
        )


def _parsing(f: dataclasses.Field, kind: Any) -> dict[str, Any]:
    """argparse keywords reading field `f` of type `kind`."""
    scalar, many = value_kind(kind)
    if scalar is bool:
        return {"action": argparse.BooleanOptionalAction}
    choices = f.metadata.get("choices")
    metavar = "{" + ",".join(choices) + "}" if choices else scalar.__name__.upper()
    return {"type": _converter(f.metadata, scalar, many), "metavar": f"{metavar},..." if many else metavar}


def bounded(kind: type, within: str, many: bool = False):
    """An argparse `type` reading a `kind` number (comma-separated ones when `many`) inside the
    interval `within`, e.g. "[1, 256]"."""
    return _converter({"within": Interval.parse(within)}, kind, many)


def _converter(meta: Mapping[str, Any], scalar: type, many: bool):
    """The argparse `type` of a field with metadata `meta` (`smedirl.configs.read_value`)."""

    def convert(text: str):
        try:
            return read_value(meta, scalar, many, text)
        except ValueError as err:
            raise argparse.ArgumentTypeError(str(err)) from None

    return convert


def given_settings(args: argparse.Namespace, config_type: type, prefix: str = "") -> dict[str, Any]:
    """The fields of `config_type` given on the command line (nested configs as dicts)."""
    values = vars(args)
    out: dict[str, Any] = {}
    for name, kind in field_types(config_type).items():
        if isinstance(kind, type) and dataclasses.is_dataclass(kind):
            nested = given_settings(args, kind, f"{prefix}{name}.")
            if nested:
                out[name] = nested
        elif prefix + name in values:
            out[name] = values[prefix + name]
    return out


def config_from_args(args: argparse.Namespace, base: Any) -> Any:
    """`base` with the settings given on the command line applied."""
    return updated(base, given_settings(args, type(base)))
