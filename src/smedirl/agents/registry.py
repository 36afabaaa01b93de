"""Policies by name, so that a spec string ("orca", "orca-backoff", ...) travels to workers."""

from __future__ import annotations

from typing import Callable

from smedirl.agents.base import Policy
from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy
from smedirl.agents.expert import ExpertPolicy
from smedirl.errors import InputError


def _irl(arg: str, sample: bool) -> Policy:
    """irl:RUN or irl:RUN?horizon=H&step=K (planning horizon, waypoint step along the plan)."""
    run_dir, _, query = arg.partition("?")
    if not run_dir:
        raise InputError(None, "policy", "irl needs a run folder: irl:RUN")
    options = {}
    for item in filter(None, query.split("&")):
        key, _, value = item.partition("=")
        if key not in ("horizon", "step") or not value.isdigit() or int(value) < 1:
            raise InputError(None, "policy", f"bad option {item!r} in irl:{arg} (horizon=H, step=K)")
        options[key] = int(value)
    from smedirl.agents.irl import IRLPolicy  # torch only when a learned policy is asked for

    return IRLPolicy.from_run(run_dir, sample=sample, **options)


#: name -> factory taking the text after "name:" (empty when absent)
POLICIES: dict[str, Callable[[str], Policy]] = {
    "orca": lambda arg: OrcaPolicy(),
    "orca-backoff": lambda arg: OrcaBackoffPolicy(),
    "expert": lambda arg: ExpertPolicy(),
    "irl": lambda arg: _irl(arg, sample=False),  # most likely path
    "irl-sample": lambda arg: _irl(arg, sample=True),  # a path sampled with the run's seed
}


def make_policy(spec: str) -> Policy:
    """A fresh policy from its spec: a name, optionally followed by ":argument"."""
    name, _, arg = spec.partition(":")
    if name not in POLICIES:
        raise InputError(None, "policy", f"unknown policy {spec!r} (known: {', '.join(sorted(POLICIES))})")
    return POLICIES[name](arg)
