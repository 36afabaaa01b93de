"""Maximum Entropy Deep IRL on the door grid: the math, the reward net, data, training.

Data flows datasets -> `Trainer` -> checkpoint -> `load_reward_model` -> `predict_reward`
-> `soft_policy` / `most_likely_path` / `sample_path`. The math is pure batched torch
functions (`smedirl.irl.mdp`, `smedirl.irl.paths`, S-MEDIRL's `smedirl.irl.smoothing` and
`smedirl.irl.augment`); the trainer only loops.

The names below are imported from their modules on first use, so that importing
`smedirl.irl.config` (the torch-free `TrainConfig` that parsing the command line needs) does
not import torch.
"""

from __future__ import annotations

import importlib
from typing import Any

#: public name -> the module that defines it
_HOME = {
    **dict.fromkeys(
        ("augment_samples", "counter_stop_paths", "detect_stops", "extrapolate", "geodesic_distance", "next_stops"),
        "augment",
    ),
    **dict.fromkeys(("Checkpoint", "load_checkpoint", "save_checkpoint"), "checkpoint"),
    **dict.fromkeys(("METHODS", "Pieces", "RewardNetConfig", "TrainConfig"), "config"),
    **dict.fromkeys(("Dataset", "DatasetMeta", "Samples", "read_dataset", "write_dataset"), "data"),
    "evaluate": "evaluate",
    **dict.fromkeys(("load_reward_model", "predict_reward", "soft_policy"), "inference"),
    **dict.fromkeys(
        (
            "MOVES",
            "Action",
            "SoftPolicy",
            "expected_visitation",
            "maxent_loss",
            "soft_value_iteration",
            "valid_moves",
        ),
        "mdp",
    ),
    **dict.fromkeys(("RewardNet", "count_parameters", "fuse_for_inference"), "net"),
    **dict.fromkeys(
        (
            "demo_visitation",
            "first_action_correct",
            "most_likely_path",
            "path_actions",
            "path_log_likelihood",
            "sample_path",
            "step_policy",
        ),
        "paths",
    ),
    **dict.fromkeys(("bilateral_loss", "count_local_maxima", "total_variation"), "smoothing"),
    **dict.fromkeys(("LossTerm", "Trainer", "resume_config"), "trainer"),
}

__all__ = sorted(_HOME)


def __getattr__(name: str) -> Any:
    """`smedirl.irl.NAME`: imported from its module on first use (PEP 562)."""
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_HOME[name]}"), name)
    globals()[name] = value
    return value
