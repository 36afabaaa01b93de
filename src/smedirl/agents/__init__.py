"""Robot agents: the policy protocol, the baselines and the registry of policies by name."""

from smedirl.agents.base import Observation, Policy, Privileged, Task
from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy, both_still
from smedirl.agents.expert import ExpertConfig, ExpertPolicy
from smedirl.agents.registry import POLICIES, make_policy

__all__ = ["POLICIES", "ExpertConfig", "ExpertPolicy", "Observation", "OrcaBackoffPolicy",
           "OrcaPolicy", "Policy", "Privileged", "Task", "both_still", "make_policy"]
