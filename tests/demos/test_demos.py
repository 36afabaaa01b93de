"""Demo folders, CSV import, random demo episodes and the cached dataset build."""

import json

import numpy as np
import pytest

from smedirl.agents import OrcaPolicy
from smedirl.cli import main
from smedirl.dataset import DatasetOptions, build_dataset, demo_samples
from smedirl.demos import import_csv, random_episodes, read_demos, record_demos, write_manifest
from smedirl.episodes import Episode, jittered, load_suite, run_rng, write_suite
from smedirl.errors import InputError
from smedirl.features import FeatureSet, rasterize
from smedirl.irl.data import read_dataset
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation

FREE = Episode("free", [-2.5, 1.0], [2.5, 0.5], [2.5, -0.6], [-2.5, -0.6], 6.0, 1.0, False)


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


@pytest.fixture(scope="module")
def demo_dir(scene, tmp_path_factory):
    out = tmp_path_factory.mktemp("demos")
    demos = record_demos(scene, [FREE], 2, 0, out, policy="orca")
    write_manifest(out, scene, demos)
    return out


def test_record_and_read_demos(demo_dir):
    demos = read_demos(demo_dir)
    assert [d.run for d, _ in demos] == [0, 1] and all(log.status == "success" for _, log in demos)
    assert json.loads((demo_dir / "manifest.json").read_text())["format"] == "smedirl-demos"


def test_random_episodes_are_distinct_and_not_held_out(scene):
    eps = random_episodes(scene, 6, seed=3)
    held = load_suite("val", scene) + load_suite("test", scene)
    assert len({tuple(e.robot_start) for e in eps}) == 6
    assert not any(np.allclose(e.robot_start, h.robot_start, atol=0.05) for e in eps for h in held)
    assert [e.id for e in random_episodes(scene, 6, seed=3)] == [e.id for e in eps]


def _csv(path, rows, header="time,robot_x,robot_y,human_x,human_y"):
    path.write_text(header + "\n" + "\n".join(",".join(f"{v}" for v in r) for r in rows) + "\n")
    return path


def test_import_csv_resamples_to_the_sim_step(scene, tmp_path):
    t = np.linspace(0, 5.0, 11)  # every 0.5 s
    rows = np.stack([t, -2.5 + t, 0 * t, 2.5 + 0 * t, -0.6 + 0 * t], 1)
    log = import_csv(_csv(tmp_path / "ok.csv", rows), scene, FREE)
    assert np.allclose(np.diff(log.time), 0.1) and len(log.time) == 51
    assert np.allclose(log.robot_position[10], [-1.5, 0.0])
    assert log.meta["policy"] == "import:ok.csv" and log.meta["human_solo_time"] > 0


@pytest.mark.parametrize(
    "rows, header, field",
    [
        ([[0, -2, 1, 2, -0.6], [1, -1, 1, 1, -0.6]], "time,robot_x,robot_y,human_x", "human_y"),
        ([[0, -2, 1, 2, -0.6], [0, -1, 1, 1, -0.6]], None, "time"),
        ([[0, -2, 1, 2, -0.6], [1, 0.0, 2.0, 1, -0.6]], None, "robot_x/robot_y"),
    ],
)
def test_import_rejects_bad_csv(scene, tmp_path, rows, header, field):
    path = _csv(tmp_path / "bad.csv", rows, header or "time,robot_x,robot_y,human_x,human_y")
    with pytest.raises(InputError) as err:
        import_csv(path, scene, FREE)
    assert err.value.field == field and "bad.csv" in str(err.value)


def test_import_rejects_non_numbers(scene, tmp_path):
    path = tmp_path / "nan.csv"
    path.write_text("time,robot_x,robot_y,human_x,human_y\n0,a,1,2,3\n")
    with pytest.raises(InputError, match="not a number"):
        import_csv(path, scene, FREE)


def test_cli_import_appends_to_a_demo_folder(scene, tmp_path, capsys):
    suite = tmp_path / "s.yaml"
    write_suite(suite, scene, [FREE])
    t = np.linspace(0, 5.0, 11)
    csv_path = _csv(tmp_path / "rec.csv", np.stack([t, -2.5 + t, 0 * t, 2.5 + 0 * t, -0.6 + 0 * t], 1))
    out = tmp_path / "demos"
    for _ in range(2):
        assert (
            main(["demos", "import", str(csv_path), "--episodes", str(suite), "--episode", "free", "--out", str(out)])
            == 0
        )
    assert [d.file for d, _ in read_demos(out)] == ["demo_000.npz", "demo_001.npz"]


def test_dataset_build_is_cached_and_rebuilds_on_change(demo_dir, tmp_path):
    out = tmp_path / "data"
    assert build_dataset(demo_dir, out) is True
    ds = read_dataset(out)
    n = len(ds.samples)
    assert n > 40 and ds.samples.features.shape[1:] == (8, 60, 60)
    assert ds.samples.demo.unique().tolist() == [0, 1]
    assert build_dataset(demo_dir, out) is False  # cached: nothing rebuilt
    assert build_dataset(demo_dir, out, DatasetOptions(targets="distinct")) is True
    assert read_dataset(out).meta.provenance["options"]["targets"] == "distinct"


def test_labelled_span_keeps_only_its_frames_and_human_path_follows_the_log(demo_dir, scene, tmp_path):
    import dataclasses
    import shutil

    folder = tmp_path / "labelled"
    shutil.copytree(demo_dir, folder)
    demos = [d for d, _ in read_demos(folder)]
    write_manifest(folder, scene, [dataclasses.replace(demos[0], label_from=1.0, label_until=2.0), demos[1]])
    build_dataset(folder, tmp_path / "data")
    s = read_dataset(tmp_path / "data").samples
    first = s.frame[s.demo == 0]
    assert len(first) > 0 and first.min() >= 10 and first.max() <= 20
    assert len(s.frame[s.demo == 1]) > 40  # the other demo keeps every frame
    log = read_demos(folder)[1][1]
    k = int(s.frame[s.demo == 1][0])
    w = scene.window
    expected = np.stack(
        [
            (log.human_position[k : k + 11, 1] - w.y0) / w.resolution - 0.5,
            (log.human_position[k : k + 11, 0] - w.x0) / w.resolution - 0.5,
        ],
        -1,
    )
    assert np.allclose(s.human_path[s.demo == 1][0].numpy(), expected, atol=1e-4)
    bad = json.loads((folder / "manifest.json").read_text())
    bad["demos"][0]["label_from"] = "soon"
    (folder / "manifest.json").write_text(json.dumps(bad))
    with pytest.raises(InputError, match="label_from"):
        read_demos(folder)


def test_training_and_online_features_agree(demo_dir, scene):
    """A sample's features equal what the online path (rasterize on a live observation) gives."""

    demo, log = read_demos(demo_dir)[0]
    samples = demo_samples(scene, log, 0, DatasetOptions())
    k = int(np.flatnonzero((samples["frame"].numpy() % 2 == 0) & (samples["frame"].numpy() >= 20))[0])
    frame = int(samples["frame"][k])  # the online policy is asked every other step
    sim = Simulation(scene, jittered(FREE, scene, run_rng(demo.seed, demo.run, FREE.id)), SimConfig())
    policy = OrcaPolicy()
    policy.reset(sim.task())
    while sim.step_index < frame:
        sim.advance(policy.act(sim.observation()))
    obs = sim.observation()
    online = rasterize(scene, obs.robot_history, obs.human_history, FREE.robot_goal, 0.1, FeatureSet.PAPER)
    assert np.array_equal(online, samples["features"][k].numpy())


def test_show_sample_writes_a_figure(demo_dir, tmp_path):
    data = tmp_path / "d"
    build_dataset(demo_dir, data)
    assert main(["show-sample", str(data), "--index", "3", "--out", str(tmp_path / "s.png")]) == 0
    assert (tmp_path / "s.png").stat().st_size > 10_000
    assert main(["show-sample", str(data), "--index", "99999", "--out", str(tmp_path / "t.png")]) == 2
