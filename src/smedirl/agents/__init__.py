"""Robot agents: the policy protocol and the baselines."""

from smedirl.agents.base import Observation, Policy, Privileged, Task
from smedirl.agents.baselines import OrcaBackoffPolicy, OrcaPolicy, both_still

__all__ = ["Observation", "OrcaBackoffPolicy", "OrcaPolicy", "Policy", "Privileged", "Task",
           "both_still"]
