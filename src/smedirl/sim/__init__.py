"""The simulator: its interface to policies, the RVO2 world, human models, episode runs,
trajectory logs and the Gymnasium env.

The Gymnasium env (`ENV_ID`, `DoorCrossingEnv`, `register_env`) is imported on first use, so
that the simulator comes without Gymnasium; importing `smedirl.sim.env`, or using any of
those names, registers `smedirl/DoorCrossing-v0` with Gymnasium (once).
"""

from typing import Any

from smedirl.sim.core import HUMAN_MODELS, SimConfig, Simulation, human_solo_times
from smedirl.sim.interface import Observation, Policy, Privileged, Task
from smedirl.sim.log import TrajectoryLog, load_log, save_log
from smedirl.sim.run import Takeover, WaypointReplay, make_log, run_episode

_ENV_NAMES = ("ENV_ID", "DoorCrossingEnv", "register_env")


def __getattr__(name: str) -> Any:
    """`ENV_ID`, `DoorCrossingEnv` and `register_env`, from `smedirl.sim.env` on first use (PEP 562)."""
    if name not in _ENV_NAMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from smedirl.sim import env

    return getattr(env, name)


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
    "WaypointReplay",
    "Task",
    "TrajectoryLog",
    "human_solo_times",
    "load_log",
    "make_log",
    "register_env",
    "run_episode",
    "save_log",
]
