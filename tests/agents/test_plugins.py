"""Policy plug-ins: `module.path:factory` specs, `smedirl.policies` entry points, their errors."""

from __future__ import annotations

import sys
import textwrap

import pytest

from smedirl.agents import POLICIES, make_policy
from smedirl.agents.baselines import OrcaPolicy
from smedirl.errors import InputError

RULES = """
from smedirl.agents.baselines import OrcaPolicy


class Slow(OrcaPolicy):
    name = "slow"

    def __init__(self, factor):
        self.factor = factor


def make(factor="1.0"):
    return Slow(float(factor))


def not_a_policy():
    return 42


VALUE = 3
"""


@pytest.fixture
def rules_dir(tmp_path, monkeypatch):
    """A folder holding `my_rules.py`, made the current directory; sys.path and the module
    cache are restored afterwards."""
    (tmp_path / "my_rules.py").write_text(RULES)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(tmp_path))])
    yield tmp_path
    sys.modules.pop("my_rules", None)


def test_a_module_path_spec_calls_the_factory_with_its_options_as_text(rules_dir):
    policy = make_policy("my_rules:make?factor=2.5")
    assert type(policy).__name__ == "Slow" and policy.factor == 2.5
    assert policy.name == "my_rules:make?factor=2.5"  # the spec's label, as tables name it
    assert str(rules_dir) in sys.path  # found in the current directory, which workers inherit
    assert make_policy("my_rules:make").factor == 1.0


def test_registry_names_win_over_a_module_of_the_same_name(rules_dir):
    (rules_dir / "expert.py").write_text("def make():\n    raise AssertionError('imported')\n")
    with pytest.raises(InputError, match="expert takes no target"):
        make_policy("expert:make")
    assert "expert" not in sys.modules or not hasattr(sys.modules["expert"], "make")


@pytest.mark.parametrize(
    "spec, message",
    [
        ("no_such_rules:make", r"'no_such_rules:make': no module named 'no_such_rules'"),
        ("my_rules.sub:make", r"'my_rules.sub:make': no module named 'my_rules.sub'"),
        ("my_rules:mkae", r"'my_rules:mkae': module 'my_rules' \(.*my_rules.py\) has no 'mkae'"),
        ("my_rules:VALUE", r"'my_rules:VALUE': 'VALUE' is not callable"),
        ("my_rules:not_a_policy", r"'my_rules:not_a_policy' made a int, not a policy"),
        ("my_rules:make?speed=2", r"'my_rules:make\?speed=2': the factory does not take these options"),
        ("my_rules:make?factor=1&factor=2", "an option is given twice"),
        ("my_rules:runs/x", r"unknown policy 'my_rules:runs/x' \(known: .*orca.*; or module.path:factory\)"),
        ("my_rules", "unknown policy 'my_rules'"),
    ],
)
def test_bad_plugin_specs_fail_with_one_error_naming_the_spec(rules_dir, spec, message):
    with pytest.raises(InputError, match=message) as err:
        make_policy(spec)
    assert err.value.field == "policy" and "\n" not in str(err.value)


def test_a_missing_import_inside_the_module_is_not_mistaken_for_a_missing_module(rules_dir):
    (rules_dir / "broken_rules.py").write_text("import no_such_dependency_here\n")
    with pytest.raises(ModuleNotFoundError, match="no_such_dependency_here"):
        make_policy("broken_rules:make")
    sys.modules.pop("broken_rules", None)


def test_entry_points_name_policies_of_installed_packages(rules_dir, monkeypatch):
    """A distribution on sys.path (its dist-info read by importlib.metadata) registers `slow-rule`."""
    info = rules_dir / "my_rules_pkg-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: my-rules-pkg\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(
        textwrap.dedent(
            """\
            [smedirl.policies]
            slow-rule = my_rules:make
            broken-rule = my_rules:nothing_here
            """
        )
    )
    monkeypatch.syspath_prepend(str(rules_dir))
    policy = make_policy("slow-rule?factor=3")
    assert policy.factor == 3.0 and policy.name == "slow-rule?factor=3"
    with pytest.raises(InputError, match="'slow-rule:x': entry-point policies take options only"):
        make_policy("slow-rule:x")
    with pytest.raises(InputError, match="'broken-rule': entry point 'my_rules:nothing_here' does not load"):
        make_policy("broken-rule")
    with pytest.raises(InputError, match=r"known: broken-rule, expert, .*slow-rule"):
        make_policy("nope")


def test_a_policy_registered_in_POLICIES_wins_and_gets_the_parsed_spec(monkeypatch):
    monkeypatch.setitem(POLICIES, "mine", lambda spec: OrcaPolicy())
    assert isinstance(make_policy("mine"), OrcaPolicy)
