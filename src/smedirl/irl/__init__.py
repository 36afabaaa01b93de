"""Maximum Entropy Deep IRL on the door grid: the math, the reward net, data, training.

Data flows datasets -> `Trainer` -> checkpoint -> `load_reward_model` -> `predict_reward`
-> `soft_policy` / `most_likely_path` / `sample_path`. The math is pure batched torch
functions (`smedirl.irl.mdp`, `smedirl.irl.paths`, S-MEDIRL's `smedirl.irl.smoothing` and
`smedirl.irl.augment`); the trainer only loops.
"""

from smedirl.irl.augment import (
    augment_samples,
    counter_stop_paths,
    detect_stops,
    extrapolate,
    geodesic_distance,
    next_stops,
)
from smedirl.irl.checkpoint import Checkpoint, load_checkpoint, save_checkpoint
from smedirl.irl.config import METHODS, Pieces, TrainConfig
from smedirl.irl.data import Dataset, DatasetMeta, Samples, read_dataset, write_dataset
from smedirl.irl.evaluate import evaluate
from smedirl.irl.inference import load_reward_model, predict_reward, soft_policy
from smedirl.irl.mdp import (
    MOVES,
    Action,
    SoftPolicy,
    expected_visitation,
    maxent_loss,
    soft_value_iteration,
    valid_moves,
)
from smedirl.irl.net import RewardNet, RewardNetConfig, count_parameters, fuse_for_inference
from smedirl.irl.paths import (
    demo_visitation,
    first_action_correct,
    most_likely_path,
    path_actions,
    path_log_likelihood,
    sample_path,
    step_policy,
)
from smedirl.irl.smoothing import bilateral_loss, count_local_maxima, total_variation
from smedirl.irl.trainer import LossTerm, Trainer, resume_config

__all__ = [
    "Action",
    "Checkpoint",
    "Dataset",
    "DatasetMeta",
    "LossTerm",
    "METHODS",
    "MOVES",
    "Pieces",
    "RewardNet",
    "RewardNetConfig",
    "Samples",
    "SoftPolicy",
    "TrainConfig",
    "Trainer",
    "augment_samples",
    "bilateral_loss",
    "count_local_maxima",
    "count_parameters",
    "counter_stop_paths",
    "demo_visitation",
    "detect_stops",
    "evaluate",
    "expected_visitation",
    "extrapolate",
    "first_action_correct",
    "fuse_for_inference",
    "geodesic_distance",
    "load_checkpoint",
    "load_reward_model",
    "maxent_loss",
    "most_likely_path",
    "next_stops",
    "path_actions",
    "path_log_likelihood",
    "predict_reward",
    "read_dataset",
    "resume_config",
    "sample_path",
    "save_checkpoint",
    "soft_policy",
    "soft_value_iteration",
    "step_policy",
    "total_variation",
    "valid_moves",
    "write_dataset",
]
