"""Demo folders, CSV import, random demo episodes and the cached dataset build."""

import json

import numpy as np
import pytest

from recordings import FREE, free_recording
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


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


@pytest.fixture(scope="module")
def demo_dir(scene, tmp_path_factory):
    out = tmp_path_factory.mktemp("demos")
    record_demos(scene, [FREE], 2, 0, out, policy="orca")  # the logs and their manifest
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
    log = import_csv(_csv(tmp_path / "ok.csv", free_recording()), scene, FREE)  # every 0.5 s
    assert np.allclose(np.diff(log.time), 0.1) and len(log.time) == 111
    assert np.allclose(log.robot_position[10], [-1.5, 0.5])
    assert log.meta["policy"] == "import:ok.csv" and log.meta["human_solo_time"] > 0
    assert log.status == "success"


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
    csv_path = _csv(tmp_path / "rec.csv", free_recording())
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


def _jump(r):
    r[30:, 1:3] += 1.5  # the robot teleports 1.5 m between 2.9 and 3.0 s


def _scrape(r):
    r[:, 2] += 0.3  # the robot's disk cuts into the door jamb


def _tailgate(r):
    r[:, 3:5] = r[:, 1:3] + [0.4, 0.0]  # the human walks inside the robot


def _stays(r):
    r[:, 3:5] = [2.5, -0.6]  # the human never leaves


def _stretch(r):
    r[:, 0] *= 1e8  # a 1.1e9 s span


@pytest.mark.parametrize(
    "change, field, match",
    [
        (_jump, "robot_x/robot_y", "m/s between t = 2.9 and 3.0"),
        (_scrape, "robot_x/robot_y", "inside an obstacle"),
        (_tailgate, "human_x/human_y", "overlap"),
        (_stays, "human_x/human_y", "ends 5.00 m from"),
        (_stretch, "time", "spans 1.1e"),
    ],
)
def test_import_rejects_unphysical_or_foreign_recordings(scene, tmp_path, change, field, match):
    rows = free_recording(0.1)
    change(rows)
    path = _csv(tmp_path / "bad.csv", rows)
    with pytest.raises(InputError, match=match) as err:
        import_csv(path, scene, FREE)
    assert err.value.field == field and str(err.value).startswith(str(path))


def test_import_rejects_a_recording_of_another_episode(scene, tmp_path):
    import dataclasses

    other = dataclasses.replace(FREE, id="other", robot_start=np.array([-2.5, 1.6]))
    with pytest.raises(InputError, match="starts 0.60 m from episode other's robot start") as err:
        import_csv(_csv(tmp_path / "free.csv", free_recording()), scene, other)
    assert err.value.field == "robot_x/robot_y"


def test_import_rejects_a_demo_outside_the_irl_window(scene, tmp_path):
    far = Episode("far", [-4.2, 3.0], [-4.2, 2.0], [4.2, -3.0], [4.2, -2.0], 0.0, 1.0, False)
    t = np.linspace(0, 2, 5)
    rows = np.column_stack([t, -4.2 + 0 * t, 3.0 - t / 2, 4.2 + 0 * t, -3.0 + t / 2])
    with pytest.raises(InputError, match="never enters a free cell of the IRL window"):
        import_csv(_csv(tmp_path / "far.csv", rows), scene, far)


@pytest.mark.parametrize(
    "data, field, match",
    [
        (b"time,robot_x,robot_y,human_x,human_y\n0,\xff,1,2,3\n", None, "not UTF-8"),
        (b"time,time,robot_x,robot_y,human_x,human_y\n", "time", "given twice"),
        (b"", "time", "missing column"),
        (b"time,robot_x,robot_y,human_x,human_y\n0,1,2\n1,1,2\n", None, "row is short"),
        (b'time,robot_x,robot_y,human_x,human_y\n"0,1,2,3,4\n', None, "not a number|two rows|malformed CSV"),
    ],
)
def test_import_rejects_unreadable_csv(scene, tmp_path, data, field, match):
    path = tmp_path / "bad.csv"
    path.write_bytes(data)
    with pytest.raises(InputError, match=match) as err:
        import_csv(path, scene, FREE)
    assert err.value.field == field


def test_import_caps_rows(scene, tmp_path, monkeypatch):
    import smedirl.demos as demos

    monkeypatch.setattr(demos, "MAX_CSV_ROWS", 10)
    with pytest.raises(InputError, match="more than 10 rows"):
        import_csv(_csv(tmp_path / "long.csv", free_recording()), scene, FREE)


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda d: d["demos"][0].update(file="../../elsewhere.npz"), "demos[0].file"),
        (lambda d: d["demos"][0].update(run=-1), "demos[0].run"),
        (lambda d: d["demos"][0].update(seed=2**40), "demos[0].seed"),
        (lambda d: d["demos"][0].update(label_from=3.0, label_until=1.0), "demos[0].label_until"),
        (lambda d: d.update(demos=[]), "demos"),
    ],
)
def test_bad_manifest_entries_are_named(demo_dir, tmp_path, edit, field):
    import shutil

    folder = tmp_path / "d"
    shutil.copytree(demo_dir, folder)
    doc = json.loads((folder / "manifest.json").read_text())
    edit(doc)
    (folder / "manifest.json").write_text(json.dumps(doc))
    with pytest.raises(InputError) as err:
        read_demos(folder)
    assert err.value.field == field


def test_dataset_with_a_corrupt_or_missing_samples_file_is_rebuilt(demo_dir, tmp_path):
    out = tmp_path / "data"
    assert build_dataset(demo_dir, out) is True
    samples = out / "samples.safetensors"
    samples.write_bytes(samples.read_bytes()[:1000])  # dataset.json still intact
    assert build_dataset(demo_dir, out) is True
    samples.unlink()
    assert build_dataset(demo_dir, out) is True
    assert len(read_dataset(out).samples) > 40 and build_dataset(demo_dir, out) is False


def test_dataset_without_any_window_frame_is_an_error(demo_dir, scene, tmp_path):
    import dataclasses
    import shutil

    folder = tmp_path / "late"
    shutil.copytree(demo_dir, folder)
    demos = [dataclasses.replace(d, label_from=500.0) for d, _ in read_demos(folder)]  # after the run
    write_manifest(folder, scene, demos)
    with pytest.raises(InputError, match="no demonstration has a frame") as err:
        build_dataset(folder, tmp_path / "data")
    assert err.value.source == str(folder / "manifest.json")
