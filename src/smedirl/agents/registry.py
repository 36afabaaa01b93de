"""Policies by name, so that a spec ("orca", "irl-sample:RUN?horizon=20", "my_rules:wait") travels to workers."""

from __future__ import annotations

from collections.abc import Callable

from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy
from smedirl.agents.expert import ExpertConfig, ExpertPolicy
from smedirl.agents.plugins import entry_point_names, make_plugin, plugin_factory
from smedirl.agents.spec import PolicySpec
from smedirl.errors import InputError
from smedirl.sim import Policy


def _plain(make: Callable[[], Policy]) -> Callable[[PolicySpec], Policy]:
    """A factory for a policy that takes neither a target nor options."""

    def factory(spec: PolicySpec) -> Policy:
        if spec.target or spec.options:
            raise InputError(None, "policy", f"{spec.name} takes no target or options, got {str(spec)!r}")
        return make()

    return factory


def _irl(sample: bool) -> Callable[[PolicySpec], Policy]:
    """irl:RUN or irl:RUN?horizon=H&step=K&goal_radius=R (see `smedirl.agents.irl.DeployConfig`)."""

    def factory(spec: PolicySpec) -> Policy:
        from smedirl.agents.irl import IRLPolicy  # torch only when a learned policy is asked for

        return IRLPolicy.from_spec(spec, sample=sample)

    return factory


#: name -> factory taking the parsed spec
POLICIES: dict[str, Callable[[PolicySpec], Policy]] = {
    "orca": _plain(OrcaPolicy),
    "orca-backoff": _plain(OrcaBackoffPolicy),
    "expert": lambda spec: ExpertPolicy(ExpertConfig.from_spec(spec)),  # expert?starts=now&...
    "irl": _irl(sample=False),  # most likely path
    "irl-sample": _irl(sample=True),  # a path sampled with the run's seed
}

#: the registry names of learned policies (their spec's target is a training run folder)
LEARNED = ("irl", "irl-sample")


def make_policy(spec: str | PolicySpec) -> Policy:
    """A fresh policy from its spec: a name, optionally ":target" and "?key=value&..." options.

    A registry name wins; else an entry point of the group `smedirl.policies` or a
    `module.path:factory` spec (see `smedirl.agents.plugins`).
    """
    parsed = PolicySpec.parse(spec)
    if parsed.name in POLICIES:
        return POLICIES[parsed.name](parsed)
    factory = plugin_factory(parsed)
    if factory is None:
        known = ", ".join(sorted({*POLICIES, *entry_point_names()}))
        raise InputError(None, "policy", f"unknown policy {str(spec)!r} (known: {known}; or module.path:factory)")
    return make_plugin(parsed, factory)


def as_policy(policy: str | PolicySpec | Policy) -> Policy:
    """A policy object as it is, else a fresh policy from its spec (`make_policy`)."""
    if isinstance(policy, (str, PolicySpec)):
        return make_policy(policy)
    if not isinstance(policy, Policy):
        raise InputError(None, "policy", f"a {type(policy).__qualname__} is neither a policy spec nor a policy")
    return policy


def policy_name(policy: str | PolicySpec | Policy) -> str:
    """How tables and log folders name a policy: a spec's label, or a policy object's `name`."""
    return PolicySpec.parse(policy).label if isinstance(policy, (str, PolicySpec)) else as_policy(policy).name
