"""The simulator: RVO2 world, human models, episode runs and trajectory logs."""

from smedirl.sim.core import HUMAN_MODELS, SimConfig, Simulation, human_solo_time
from smedirl.sim.log import TrajectoryLog, load_log, save_log
from smedirl.sim.run import make_log, run_episode

__all__ = ["HUMAN_MODELS", "SimConfig", "Simulation", "TrajectoryLog", "human_solo_time",
           "load_log", "make_log", "run_episode", "save_log"]
