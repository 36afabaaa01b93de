"""smedirl: Smooth Maximum Entropy Deep IRL for implicit social navigation.

A robot and a human cross a narrow door from opposite sides; the robot learns from a few
demonstrations, with S-MEDIRL, a reward map per time step and plans on it.

The names below script what the commands do (docs/api.md): load a scene and episodes, run
policies, record demonstrations, build a dataset, train, evaluate and read the metrics. Each is
imported on first use, so `import smedirl` itself is light (torch comes with the IRL parts).
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

#: public name -> the module that defines it
_EXPORTS = {
    "InputError": "smedirl.errors",
    "Scene": "smedirl.scene",
    "load_scene": "smedirl.scene",
    "Episode": "smedirl.episodes",
    "EpisodeDistribution": "smedirl.episodes",
    "load_suite": "smedirl.episodes",
    "sample_episode": "smedirl.episodes",
    "write_suite": "smedirl.episodes",
    "random_episodes": "smedirl.demos",
    "Observation": "smedirl.sim",
    "Policy": "smedirl.sim",
    "SimConfig": "smedirl.sim",
    "Task": "smedirl.sim",
    "TrajectoryLog": "smedirl.sim",
    "load_log": "smedirl.sim",
    "run_episode": "smedirl.sim",
    "save_log": "smedirl.sim",
    "POLICIES": "smedirl.agents.registry",
    "make_policy": "smedirl.agents.registry",
    "PolicySpec": "smedirl.agents.spec",
    "Demo": "smedirl.demos",
    "import_csv": "smedirl.demos",
    "read_demos": "smedirl.demos",
    "record_demos": "smedirl.demos",
    "DatasetOptions": "smedirl.dataset",
    "build_dataset": "smedirl.dataset",
    "TrainConfig": "smedirl.irl.config",
    "train": "smedirl.api",
    "load_reward_model": "smedirl.irl.inference",
    "EpisodeMetrics": "smedirl.metrics",
    "summarize": "smedirl.metrics",
    "evaluate": "smedirl.evaluation",
    "read_metrics": "smedirl.evaluation",
    "StudyConfig": "smedirl.study",
    "run_study": "smedirl.study",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    """A public name, imported from its module on first use (PEP 562) and kept."""
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    """The module's names, the lazy ones included."""
    return sorted({*globals(), *__all__})
