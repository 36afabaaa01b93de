"""Policy specs: one parser and formatter for "name:target?options", and their errors."""

import pytest

from smedirl.agents import PolicySpec, make_policy
from smedirl.agents.irl import DeployConfig
from smedirl.errors import InputError


def test_parse_format_round_trip_and_label():
    spec = PolicySpec.parse("irl-sample:out/models/s-medirl_s0?horizon=20&step=2")
    assert spec == PolicySpec("irl-sample", "out/models/s-medirl_s0", (("horizon", "20"), ("step", "2")))
    assert str(spec) == "irl-sample:out/models/s-medirl_s0?horizon=20&step=2"
    assert spec.label == "irl-sample:s-medirl_s0?horizon=20&step=2"
    assert PolicySpec.parse("orca") == PolicySpec("orca") and str(PolicySpec("orca")) == "orca"
    assert PolicySpec.parse(spec) is spec
    assert str(spec.with_options(horizon=30, goal_radius=0.3)) == (
        "irl-sample:out/models/s-medirl_s0?step=2&horizon=30&goal_radius=0.3"
    )


def test_deploy_config_from_options():
    assert DeployConfig.from_options((("horizon", "20"), ("goal_radius", "0.3")), "w") == DeployConfig(20, 3, 0.3)
    assert DeployConfig.from_options((), "w") == DeployConfig()


@pytest.mark.parametrize(
    "spec, message",
    [
        ("nope", "unknown policy"),
        ("", "empty policy name"),
        ("orca:runs/x", "takes no target or options"),
        ("orca-backoff?horizon=3", "takes no target or options"),
        ("expert?starts=soon", "option starts: must be one of known, now"),
        ("irl", "needs a run folder"),
        ("irl:run?horizon=0", r"option horizon: must be in \[1, 200\], got 0 in irl:run\?horizon=0"),
        ("irl:run?horizon=１２", "expected an int"),
        ("irl:run?horizon=x", "expected an int"),
        ("irl:run?step=2&step=3", "unknown or repeated option 'step'"),
        ("irl:run?speed=2", "unknown or repeated option 'speed'"),
        ("irl:run?horizon", "bad options"),
        ("irl:run?goal_radius=nan", r"goal_radius: must be in \[0, 10\], got nan"),
    ],
)
def test_bad_specs_fail_with_one_clear_error(spec, message):
    with pytest.raises(InputError, match=message):
        make_policy(spec)
