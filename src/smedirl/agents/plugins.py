"""Policies from outside the package: `module.path:factory` specs and `smedirl.policies` entry points.

How `make_policy` reads a spec's name (the first rule that applies wins):

1. a registry name (`smedirl.agents.POLICIES`: orca, orca-backoff, expert, irl, irl-sample and
   whatever a module registered there): its factory gets the parsed spec;
2. the name of an entry point in the group `smedirl.policies` (an installed package's
   `[project.entry-points."smedirl.policies"] my-rule = "my_pkg.rules:make"`): spec
   `my-rule[?options]`;
3. `module.path:factory[?options]`, where `module.path` is a dotted Python module path and
   `factory` an attribute path in it (identifiers joined by "."; so a target with a "/" is a
   run folder, never a factory).

For 2 and 3 the factory is called with the spec's options as keyword arguments, their values
as text (`my_rules:wait_for_door?patience=2` calls `wait_for_door(patience="2")`), and must
return a `smedirl.sim.Policy`; the policy's `name` is then set to the spec's label, so that
tables, log folders and the policy agree. A module path is imported like `python -m` would,
with the current directory searched too (after sys.path); worker processes start with the
parent's sys.path, so a module found in the parent's directory imports there as well.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import inspect
import os
import re
import sys
from collections.abc import Callable

from smedirl.agents.spec import PolicySpec
from smedirl.errors import InputError
from smedirl.sim import Policy

#: The entry-point group that installed packages register policy factories in.
ENTRY_POINT_GROUP = "smedirl.policies"
_DOTTED = re.compile(r"[A-Za-z_]\w*(\.[A-Za-z_]\w*)*")


def entry_point_names() -> list[str]:
    """The policy names that installed packages register (group `smedirl.policies`)."""
    return sorted({ep.name for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)})


def is_module_spec(spec: PolicySpec) -> bool:
    """Whether a spec (not a registry name) reads as `module.path:factory`."""
    return bool(spec.target) and all(_DOTTED.fullmatch(part) for part in (spec.name, spec.target))


def plugin_factory(spec: PolicySpec) -> Callable[..., object] | None:
    """The factory an entry point or a `module.path:factory` spec names; None if it names none."""
    found = [ep for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP) if ep.name == spec.name]
    if found:
        if spec.target:
            raise InputError(None, "policy", f"{str(spec)!r}: entry-point policies take options only, not a target")
        try:
            return found[0].load()
        except (ImportError, AttributeError) as err:
            raise InputError(
                None, "policy", f"{str(spec)!r}: entry point {found[0].value!r} does not load ({err})"
            ) from None
    if not is_module_spec(spec):
        return None
    module = _import(spec)
    factory: object = module
    for part in spec.target.split("."):
        if not hasattr(factory, part):
            where = getattr(module, "__file__", None) or spec.name
            raise InputError(None, "policy", f"{str(spec)!r}: module {spec.name!r} ({where}) has no {spec.target!r}")
        factory = getattr(factory, part)
    if not callable(factory):
        raise InputError(None, "policy", f"{str(spec)!r}: {spec.target!r} is not callable")
    return factory


def _import(spec: PolicySpec):
    """The module of a `module.path:factory` spec, the current directory searched after sys.path."""
    cwd = os.getcwd()
    if cwd not in sys.path:
        sys.path.append(cwd)  # worker processes start with this sys.path (multiprocessing's preparation data)
    try:
        return importlib.import_module(spec.name)
    except ModuleNotFoundError as err:
        if err.name is None or not (spec.name == err.name or spec.name.startswith(err.name + ".")):
            raise  # the module exists but one of its own imports is missing: its traceback says which
        raise InputError(
            None, "policy", f"{str(spec)!r}: no module named {err.name!r} (on sys.path or in {cwd})"
        ) from None


def make_plugin(spec: PolicySpec, factory: Callable[..., object]) -> Policy:
    """Call a plug-in factory with the spec's options (text) and check that it made a policy."""
    options = dict(spec.options)
    if len(options) < len(spec.options):
        raise InputError(None, "policy", f"{str(spec)!r}: an option is given twice")
    try:
        inspect.signature(factory).bind(**options)
    except TypeError as err:
        raise InputError(None, "policy", f"{str(spec)!r}: the factory does not take these options ({err})") from None
    except ValueError:  # no signature to inspect (some built-ins): let the call decide
        pass
    policy = factory(**options)
    if not (isinstance(policy, Policy) and callable(policy.reset) and callable(policy.act)):
        raise InputError(
            None,
            "policy",
            f"{str(spec)!r} made a {type(policy).__qualname__}, not a policy "
            "(one needs `name`, `privileged`, `reset(task)` and `act(observation)`: see smedirl.sim.Policy)",
        )
    try:
        policy.name = spec.label
    except AttributeError:
        raise InputError(None, "policy", f"{str(spec)!r}: the policy's `name` cannot be set") from None
    return policy
