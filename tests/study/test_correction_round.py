"""A correction round corrects each model in every scene it was trained on (with the study's
teacher), and retrains it on them all."""

import json

import numpy as np
import pytest

from irl.conftest import synthetic_samples
from smedirl.dataset import DatasetOptions
from smedirl.demos import read_demos, record_demos
from smedirl.episodes import load_suite
from smedirl.features import FeatureSet
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import DatasetMeta, read_dataset, write_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.scene import load_scene
from smedirl.sim import SimConfig
from smedirl.study import StudyConfig, correction_episodes, correction_round

TINY = TrainConfig(epochs=1, net=RewardNetConfig(channels=(4, 8)))


def _learner(root):
    """A one-epoch tiny net on the paper's channels: it wanders, stalls and gets corrected."""
    samples = synthetic_samples(np.random.default_rng(0), demos=2, frames=3)
    channels = tuple(c.value for c in FeatureSet.PAPER.channels)
    data = write_dataset(root / "data", samples, DatasetMeta(channels, samples.horizon, "correction-tests"))
    Trainer(read_dataset(data), TINY, root / "run", progress=False).fit()
    return root / "run"


@pytest.mark.slow
def test_a_round_corrects_each_model_in_each_of_its_scenes_and_trains_it_on_all(tmp_path):
    cfg = StudyConfig(
        dataset=DatasetOptions(features="paper"),
        train=TINY,
        workers=2,
        teacher="expert?starts=now",
        correction_label_seconds=3.0,
    )
    scenes = {name: load_scene(name) for name in ("doorway", "hallway")}
    drives, folders = {}, {}
    for name, scene in scenes.items():
        episode = next(e for e in load_suite("train", scene) if e.conflict)
        folders[name] = tmp_path / "demos" / name
        record_demos(scene, [episode], 1, 0, folders[name], workers=1)
        drives[name] = (scene, [episode])
    run = _learner(tmp_path)
    demos = {"both": dict(folders), "doorway-only": {"doorway": folders["doorway"]}}
    trained = {"both": ("s-medirl", 0), "doorway-only": ("s-medirl", 1)}
    out = tmp_path / "round"
    runs, new = correction_round(
        {"both": run, "doorway-only": run}, demos, drives, out, cfg, trained=trained, sim=SimConfig(timeout=20.0)
    )
    assert new == {
        "both": {"doorway": out / "demos" / "both" / "doorway", "hallway": out / "demos" / "both" / "hallway"},
        "doorway-only": {"doorway": out / "demos" / "doorway-only" / "doorway"},
    }
    for name, per_scene in new.items():
        for scene, folder in per_scene.items():
            entries = [d for d, _ in read_demos(folder)]
            assert entries[0] == read_demos(folders[scene])[0][0]  # the scene's demonstration first
            fixes = entries[1:]
            assert fixes and all(d.policy.startswith("expert?starts=now>") and d.label_from > 0 for d in fixes)
            assert all(d.label_until == pytest.approx(d.label_from + 3.0) for d in fixes)
            assert json.loads((folder / "manifest.json").read_text())["scene"]["name"] == scene
        provenance = read_dataset(out / "data" / name).meta.provenance
        assert provenance["scenes"] == sorted(per_scene)
        assert [d["folder"] for d in provenance["demos"]] == [str(f) for f in per_scene.values()]
        config = json.loads((runs[name] / "config.json").read_text())
        assert runs[name] == out / "runs" / name and config["data_path"] == str(out / "data" / name)
        assert config["train"]["seed"] == trained[name][1]


def test_the_round_drives_the_demonstrated_configurations_then_random_ones_with_the_asked_conflicts(tmp_path):
    scene = load_scene("doorway")
    train = load_suite("train", scene)
    record_demos(scene, train[:2], 2, 0, tmp_path / "demos", workers=1)
    for share in (0.0, 1.0):
        eps = correction_episodes(
            scene, tmp_path / "demos", StudyConfig(correction_episodes=5, correction_conflicts=share)
        )
        assert [e.id for e in eps[:2]] == [e.id for e in train[:2]]
        assert len(eps) == 7 and all(e.conflict == bool(share) for e in eps[2:])
