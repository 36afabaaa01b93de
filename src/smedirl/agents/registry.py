"""Policies by name, so that a spec string ("orca", "orca-backoff", ...) travels to workers."""

from __future__ import annotations

from typing import Callable

from smedirl.agents.base import Policy
from smedirl.errors import InputError
from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy
from smedirl.agents.expert import ExpertPolicy

#: name -> factory taking the text after "name:" (empty when absent)
POLICIES: dict[str, Callable[[str], Policy]] = {
    "orca": lambda arg: OrcaPolicy(),
    "orca-backoff": lambda arg: OrcaBackoffPolicy(),
    "expert": lambda arg: ExpertPolicy(),
}


def make_policy(spec: str) -> Policy:
    """A fresh policy from its spec: a name, optionally followed by ":argument"."""
    name, _, arg = spec.partition(":")
    if name not in POLICIES:
        raise InputError(None, "policy", f"unknown policy {spec!r} (known: {', '.join(sorted(POLICIES))})")
    return POLICIES[name](arg)
