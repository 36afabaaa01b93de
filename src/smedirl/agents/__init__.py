"""Robot agents: the baselines, the expert and the registry of policies by name.

The interface they implement (`Task`, `Observation`, `Policy`) is the simulator's: `smedirl.sim`.
"""

from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy, both_still
from smedirl.agents.expert import ExpertConfig, ExpertPolicy
from smedirl.agents.registry import LEARNED, POLICIES, make_policy
from smedirl.agents.spec import PolicySpec

__all__ = [
    "LEARNED",
    "POLICIES",
    "ExpertConfig",
    "ExpertPolicy",
    "OrcaBackoffPolicy",
    "OrcaPolicy",
    "PolicySpec",
    "both_still",
    "make_policy",
]
