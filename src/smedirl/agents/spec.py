"""Policy specs: the one text form of a policy, e.g. "orca" or "irl-sample:RUN?horizon=20".

A spec is a registry name, optionally ":" and a target (a learned policy's run folder), and
optionally "?" and URL-style options (`urllib.parse`). It travels as text to worker processes
and names the policy in tables and folders (its `label`: the target shortened to its last
part, which is also the policy's `name`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar
from urllib.parse import parse_qsl, urlencode

from smedirl.configs import config_from_text
from smedirl.errors import InputError

C = TypeVar("C")


@dataclass(frozen=True)
class PolicySpec:
    """A parsed policy spec: `name[:target][?key=value&...]`."""

    name: str
    target: str = ""
    options: tuple[tuple[str, str], ...] = ()

    @classmethod
    def parse(cls, text: str | PolicySpec) -> PolicySpec:
        """The spec of `text` (a PolicySpec is returned as it is)."""
        if isinstance(text, PolicySpec):
            return text
        head, _, query = text.partition("?")
        name, _, target = head.partition(":")
        try:
            options = parse_qsl(query, keep_blank_values=True, strict_parsing=bool(query))
        except ValueError:
            raise InputError(None, "policy", f"bad options {query!r} in {text!r} (key=value&...)") from None
        if not name:
            raise InputError(None, "policy", f"empty policy name in {text!r}")
        return cls(name, target, tuple(options))

    def __str__(self) -> str:
        text = f"{self.name}:{self.target}" if self.target else self.name
        return f"{text}?{urlencode(self.options)}" if self.options else text

    @property
    def label(self) -> str:
        """How tables, folders and the policy itself name it: the target shortened to its last
        part ("irl:out/models/s-medirl_s0" -> "irl:s-medirl_s0")."""
        return str(PolicySpec(self.name, Path(self.target).name if self.target else "", self.options))

    def with_options(self, **options: object) -> PolicySpec:
        """A copy with `options` set (replacing those of the same key, in place)."""
        kept = [(k, v) for k, v in self.options if k not in options]
        return PolicySpec(self.name, self.target, (*kept, *((k, str(v)) for k, v in options.items())))


def options_config(cls: type[C], options: tuple[tuple[str, str], ...], where: str) -> C:
    """The `cls` config of a spec's options (text values, read as `config_from_text` reads them);
    a bad one raises InputError naming the option and `where` (the spec)."""
    try:
        return config_from_text(cls, options)
    except ValueError as err:
        raise InputError(None, "policy", f"{err} in {where}") from None
