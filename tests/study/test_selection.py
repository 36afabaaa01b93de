"""Checkpoint selection: which epochs compete, and the tie-break toward the later epoch."""

import csv

import numpy as np
import pytest

from irl.conftest import synthetic_samples
from smedirl.episodes import load_suite, write_suite
from smedirl.features import FeatureSet
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import DatasetMeta, read_dataset, write_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.scene import load_scene
from smedirl.sim import SimConfig
from smedirl.study import StudyConfig, select_models, selection_key

TINY = TrainConfig(epochs=3, net=RewardNetConfig(channels=(4, 8)))


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """A three-epoch tiny net on the paper's channels."""
    root = tmp_path_factory.mktemp("selection")
    samples = synthetic_samples(np.random.default_rng(0), demos=2, frames=3)
    channels = tuple(c.value for c in FeatureSet.PAPER.channels)
    data = write_dataset(root / "data", samples, DatasetMeta(channels, samples.horizon, "selection-tests"))
    Trainer(read_dataset(data), TINY, root / "run", progress=False).fit()
    return root / "run"


def _select(run, tmp_path, candidates):
    scene = load_scene("doorway")
    suite = tmp_path / "one.yaml"
    write_suite(suite, scene, load_suite("val", scene)[:1])
    cfg = StudyConfig(val_episodes=str(suite), val_runs=1, candidates=candidates, workers=1)
    # 3 s runs: no candidate reaches the goal, so every score ties
    return select_models(scene, {"m": run}, tmp_path / "models", tmp_path / "sel", cfg, sim=SimConfig(timeout=3.0))


def test_every_epoch_competes_and_a_tie_goes_to_the_later_epoch(run, tmp_path):
    chosen, table = _select(run, tmp_path, "every")
    assert [r["checkpoint"] for r in table] == ["epoch_001", "epoch_002", "epoch_003"]
    assert all(r["polite"] == r["success"] == 0 for r in table)
    assert [r["checkpoint"] for r in table if r.get("selected")] == ["epoch_003"]
    assert (chosen["m"] / "model.safetensors").read_bytes() == (run / "epochs/epoch_003/model.safetensors").read_bytes()
    assert not (tmp_path / "models" / ".candidates").exists()


def test_final_and_best_offers_the_final_epoch_and_the_best_stay_epoch(run, tmp_path):
    stay = {int(r["epoch"]): float(r["val_stay_accuracy"]) for r in csv.DictReader(open(run / "metrics.csv"))}
    best = max(stay, key=lambda e: (stay[e], e))
    _, table = _select(run, tmp_path, "final-and-best")
    assert [r["epoch"] for r in table] == list(dict.fromkeys([3, best]))
    assert [r["epoch"] for r in table if r.get("selected")] == [max(3, best)]


def _runs(*outcomes):
    """EpisodeMetrics-like runs with the given (success, contact) pairs."""
    return [type("Run", (), {"success": s, "contact": c})() for s, c in outcomes]


def test_selection_key_ranks_polite_successes_then_success_then_the_later_epoch():
    polite = selection_key(_runs((True, False), (False, False)), 1)
    touching = selection_key(_runs((True, True), (True, True)), 2)
    assert polite == (0.5, 0.5, 1) and touching == (0.0, 1.0, 2)
    assert max([touching, polite]) == polite
    assert max(selection_key(_runs((True, False)), 1), selection_key(_runs((True, False)), 3))[2] == 3
    assert selection_key([], 4) == (0.0, 0.0, 4)
