"""The simulator: its interface to policies, the RVO2 world, human models, episode runs,
trajectory logs and the Gymnasium env.

Importing it registers `smedirl/DoorCrossing-v0` with Gymnasium (once).
"""

from smedirl.sim.core import HUMAN_MODELS, SimConfig, Simulation, human_solo_time
from smedirl.sim.env import ENV_ID, DoorCrossingEnv, register_env
from smedirl.sim.interface import Observation, Policy, Privileged, Task
from smedirl.sim.log import TrajectoryLog, load_log, save_log
from smedirl.sim.run import Takeover, make_log, run_episode

register_env()

__all__ = [
    "ENV_ID",
    "HUMAN_MODELS",
    "DoorCrossingEnv",
    "Observation",
    "Policy",
    "Privileged",
    "SimConfig",
    "Simulation",
    "Takeover",
    "Task",
    "TrajectoryLog",
    "human_solo_time",
    "load_log",
    "make_log",
    "register_env",
    "run_episode",
    "save_log",
]
