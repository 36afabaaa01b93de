"""Demo folders, CSV import, random demo episodes and the cached dataset build."""

import dataclasses
import json

import numpy as np
import pytest
import torch

from recordings import FREE, free_recording
from smedirl.agents import OrcaPolicy
from smedirl.cli import main
from smedirl.dataset import DatasetOptions, build_dataset, demo_samples
from smedirl.demos import _same_configuration, import_csv, random_episodes, read_demos, record_demos, write_manifest
from smedirl.episodes import Episode, Human, episode_from_dict, jittered, load_suite, run_rng, write_suite
from smedirl.errors import InputError
from smedirl.features import Channel, FeatureSet, rasterize
from smedirl.irl.data import read_dataset
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation, load_log, save_log

#: FREE with two more humans in the IRL window: one walks south in the west room (0-3 s), one
#: north in the east room.
CROWD = Episode(
    "crowd",
    FREE.robot_start,
    FREE.robot_goal,
    (FREE.humans[0], Human([-1.5, 2.8], [-1.5, 1.6], 0.0, 1.0), Human([1.5, -2.8], [1.5, -1.3], 0.0, 1.0)),
    False,
)
CROWD_HEADER = "time,robot_x,robot_y,human1_x,human1_y,human2_x,human2_y,human3_x,human3_y"


def crowd_recording(step: float = 0.5) -> np.ndarray:
    """A physical recording of CROWD every `step` s: FREE's, then humans 2 and 3 (x, y)."""
    free = free_recording(step)
    t = free[:, 0]
    walk = np.clip(t / 3.0, 0.0, 1.0)  # over 3 s, then standing
    second = np.column_stack([np.full_like(t, -1.5), 2.8 - 1.2 * walk])
    third = np.column_stack([np.full_like(t, 1.5), -2.8 + 1.5 * walk])
    return np.column_stack([free, second, third])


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


def test_random_episodes_draw_the_asked_share_of_conflicts(scene):
    assert not any(e.conflict for e in random_episodes(scene, 8, seed=3, conflict_share=0.0))
    assert all(e.conflict for e in random_episodes(scene, 8, seed=3, conflict_share=1.0))
    default = [e.conflict for e in random_episodes(scene, 40, seed=3)]
    assert 24 <= sum(default) <= 38  # about the suites' 80 %


def _csv(path, rows, header="time,robot_x,robot_y,human_x,human_y"):
    path.write_text(header + "\n" + "\n".join(",".join(f"{v}" for v in r) for r in rows) + "\n")
    return path


def test_import_csv_resamples_to_the_sim_step(scene, tmp_path):
    log = import_csv(_csv(tmp_path / "ok.csv", free_recording()), scene, FREE)  # every 0.5 s
    assert np.allclose(np.diff(log.time), 0.1) and len(log.time) == 111
    assert np.allclose(log.robot_position[10], [-1.5, 0.5])
    assert log.meta["policy"] == "import:ok.csv" and log.meta["human_solo_time"][0] > 0
    assert log.status == "success" and log.humans == 1 and log.meta["human_model"] == ["recorded"]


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
            (log.human_position[k : k + 11, :, 1] - w.y0) / w.resolution - 0.5,
            (log.human_position[k : k + 11, :, 0] - w.x0) / w.resolution - 0.5,
        ],
        -1,
    )
    assert s.human_path.shape[1:] == (11, 1, 2)  # one human: no padding
    assert np.allclose(s.human_path[s.demo == 1][0].numpy(), expected, atol=1e-4)
    bad = json.loads((folder / "manifest.json").read_text())
    bad["demos"][0]["label_from"] = "soon"
    (folder / "manifest.json").write_text(json.dumps(bad))
    with pytest.raises(InputError, match="label_from"):
        read_demos(folder)


@pytest.mark.parametrize("features", [FeatureSet.PAPER, FeatureSet.FACING])
def test_training_and_online_features_agree(demo_dir, scene, features):
    """A sample's features equal what the online path (rasterize on a live observation) gives,
    where the humans face included (the log's headings against the observation's)."""

    demo, log = read_demos(demo_dir)[0]
    samples = demo_samples(scene, log, 0, DatasetOptions(features=features.value))
    k = int(np.flatnonzero((samples["frame"].numpy() % 2 == 0) & (samples["frame"].numpy() >= 20))[0])
    frame = int(samples["frame"][k])  # the online policy is asked every other step
    sim = Simulation(scene, jittered(FREE, scene, run_rng(demo.seed, demo.run, FREE.id)), SimConfig())
    policy = OrcaPolicy()
    policy.reset(sim.task())
    while sim.step_index < frame:
        sim.advance(policy.act(sim.observation()))
    obs = sim.observation()
    online = rasterize(
        scene, obs.robot_history, obs.human_history, FREE.robot_goal, 0.1, features, None, obs.human_heading
    )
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
    other = dataclasses.replace(FREE, id="other", robot_start=np.array([-2.5, 1.6]))
    with pytest.raises(InputError, match="starts 0.60 m from episode other's robot start") as err:
        import_csv(_csv(tmp_path / "free.csv", free_recording()), scene, other)
    assert err.value.field == "robot_x/robot_y"


def test_import_rejects_a_demo_outside_the_irl_window(scene, tmp_path):
    far = Episode("far", [-4.2, 3.0], [-4.2, 2.0], (Human([4.2, -3.0], [4.2, -2.0], 0.0, 1.0),), False)
    t = np.linspace(0, 2, 5)
    rows = np.column_stack([t, -4.2 + 0 * t, 3.0 - t / 2, 4.2 + 0 * t, -3.0 + t / 2])
    with pytest.raises(InputError, match="never enters a free cell of an IRL window"):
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
    import shutil

    folder = tmp_path / "late"
    shutil.copytree(demo_dir, folder)
    demos = [dataclasses.replace(d, label_from=500.0) for d, _ in read_demos(folder)]  # after the run
    write_manifest(folder, scene, demos)
    with pytest.raises(InputError, match="no demonstration has a frame") as err:
        build_dataset(folder, tmp_path / "data")
    assert err.value.source == str(folder / "manifest.json")


def test_import_csv_of_three_humans(scene, tmp_path):
    path = _csv(tmp_path / "crowd.csv", crowd_recording(), CROWD_HEADER)
    log = import_csv(path, scene, CROWD)
    assert log.humans == 3 and log.human_position.shape == (111, 3, 2) and log.human_heading.shape == (111, 3)
    assert np.allclose(log.human_position[30, 1], [-1.5, 1.6]) and np.allclose(log.human_position[15, 2], [1.5, -2.05])
    assert np.allclose(
        log.human_position[:, 0],
        import_csv(_csv(tmp_path / "one.csv", free_recording()), scene, FREE).human_position[:, 0],
    )
    assert np.allclose(log.human_velocity[10, 1], [0.0, -0.4]) and np.allclose(log.human_velocity[10, 2], [0.0, 0.5])
    meta = log.meta
    assert meta["human_model"] == ["recorded"] * 3 and len(meta["human_solo_time"]) == 3
    assert meta["human_goal_time"][1] == pytest.approx(2.5) and meta["human_goal_time"][2] == pytest.approx(2.6)
    assert log.status == "success" and len(episode_from_dict(meta["episode"], path).humans) == 3
    save_log(log, tmp_path / "crowd.npz")
    again = load_log(tmp_path / "crowd.npz")
    assert np.array_equal(again.human_position, log.human_position) and again.meta["human_model"] == ["recorded"] * 3


def _human2_jumps(r):
    r[30:, 5:7] += 1.5


def _human3_in_the_armchair(r):
    r[:, 7:9] = np.column_stack([np.full(len(r), 2.55), np.linspace(-2.8, -1.3, len(r))])


def _human2_tailgates(r):
    walk = np.clip(r[:, 0] / 3.0, 0.0, 1.0)
    r[:, 5:7] = np.column_stack([-2.5 + walk, 1.4 + 0.2 * walk])  # starts 0.4 m north of the robot


def _human3_stays(r):
    r[:, 7:9] = [1.5, -2.8]


@pytest.mark.parametrize(
    "change, field, match",
    [
        (_human2_jumps, "human2_x/human2_y", "m/s between t = 2.9 and 3.0"),
        (_human3_in_the_armchair, "human3_x/human3_y", "inside an obstacle"),
        (_human2_tailgates, "human2_x/human2_y", "overlap by 0.20 m at t = 0.0"),
        (_human3_stays, "human3_x/human3_y", "ends 1.50 m from episode crowd's human3 goal"),
    ],
)
def test_import_checks_every_human(scene, tmp_path, change, field, match):
    rows = crowd_recording(0.1)
    change(rows)
    path = _csv(tmp_path / "bad.csv", rows, CROWD_HEADER)
    with pytest.raises(InputError, match=match) as err:
        import_csv(path, scene, CROWD)
    assert err.value.field == field and str(err.value).startswith(str(path))


@pytest.mark.parametrize(
    "header, episode, field, match",
    [
        ("time,robot_x,robot_y,human_x,human_y", "crowd", "human1_x", "missing column .*crowd has 3 human"),
        (CROWD_HEADER.replace("human3", "human4"), "crowd", "human3_x", "missing column"),
        (CROWD_HEADER + ",human4_x,human4_y", "crowd", "human4_x", "a human the episode lacks"),
        (CROWD_HEADER + ",human_x", "crowd", "human_x", "a human the episode lacks"),
        ("time,robot_x,robot_y,human_x,human_y,human2_x", "free", "human2_x", "a human the episode lacks"),
        (CROWD_HEADER, "free", "human_x", "missing column .*free has 1 human"),
    ],
)
def test_import_columns_follow_the_episodes_human_count(scene, tmp_path, header, episode, field, match):
    rows = crowd_recording()
    path = _csv(tmp_path / "cols.csv", rows[:, : len(header.split(","))], header)
    with pytest.raises(InputError, match=match) as err:
        import_csv(path, scene, {"crowd": CROWD, "free": FREE}[episode])
    assert err.value.field == field and str(path) in str(err.value)


def test_same_configuration_matches_the_humans_in_any_order():
    a, b, c = CROWD.humans
    assert _same_configuration(CROWD, dataclasses.replace(CROWD, humans=(c, a, b)))
    assert not _same_configuration(CROWD, dataclasses.replace(CROWD, humans=(a, b)))
    moved = dataclasses.replace(c, goal=c.goal + [0.0, 0.1])
    assert not _same_configuration(CROWD, dataclasses.replace(CROWD, humans=(a, b, moved)))


def test_expert_demos_of_a_crowd_carry_every_human_into_the_dataset(scene, demo_dir, tmp_path):
    """Recorded logs hold all three humans; a folder mixing them with one-human demos builds,
    its human_path padded with NaN for the one-human frames, its features showing every human."""
    import shutil

    folder = tmp_path / "mixed"
    shutil.copytree(demo_dir, folder)
    crowd = record_demos(scene, [CROWD], 1, 0, tmp_path / "crowd")
    shutil.copy(tmp_path / "crowd" / crowd[0].file, folder / "demo_crowd.npz")
    one = [d for d, _ in read_demos(folder)]
    write_manifest(folder, scene, [*one, dataclasses.replace(crowd[0], file="demo_crowd.npz")])
    log = read_demos(folder)[2][1]
    assert log.humans == 3 and log.meta["policy"] == "expert?starts=now" and len(log.meta["human_goal_time"]) == 3
    build_dataset(folder, tmp_path / "data")
    s = read_dataset(tmp_path / "data").samples
    assert s.human_path.shape[1:] == (11, 3, 2)
    single, many = s.human_path[s.demo < 2], s.human_path[s.demo == 2]
    assert torch.isfinite(single[:, :, 0]).all() and torch.isnan(single[:, :, 1:]).all()
    assert len(many) > 0 and torch.isfinite(many).all()
    k = int(s.frame[s.demo == 2][0])
    w = scene.window
    cells = np.stack(
        [
            (log.human_position[k, :, 1] - w.y0) / w.resolution - 0.5,
            (log.human_position[k, :, 0] - w.x0) / w.resolution - 0.5,
        ],
        -1,
    )
    assert np.allclose(many[0, 0].numpy(), cells, atol=1e-4)
    past = s.features[s.demo == 2][0, FeatureSet.PAPER.channels.index(Channel.HUMAN_PAST)].numpy()
    for h in range(3):
        cell = w.to_cell(log.human_position[k, h])
        assert past[cell[0], cell[1]] == 1  # every human's trail is in the features


def test_cli_imports_a_crowd_recording(scene, tmp_path):
    suite = tmp_path / "s.yaml"
    write_suite(suite, scene, [CROWD])
    csv_path = _csv(tmp_path / "crowd.csv", crowd_recording(), CROWD_HEADER)
    out = tmp_path / "demos"
    assert (
        main(["demos", "import", str(csv_path), "--episodes", str(suite), "--episode", "crowd", "--out", str(out)]) == 0
    )
    ((demo, log),) = read_demos(out)
    assert demo.status == "success" and log.humans == 3 and log.meta["human_model"] == ["recorded"] * 3
    one = _csv(tmp_path / "one.csv", free_recording())
    assert main(["demos", "import", str(one), "--episodes", str(suite), "--episode", "crowd", "--out", str(out)]) == 2
    assert len(read_demos(out)) == 1  # the refused import added nothing


def _folder_bytes(folder) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_demos_recorded_on_two_workers_are_the_files_of_one_process(scene, tmp_path):
    episodes = load_suite("train", scene)[:3]  # 5 demos over 3 episodes: 2, 2 and 1 each
    one = record_demos(scene, episodes, 5, 3, tmp_path / "one", workers=1)
    two = record_demos(scene, episodes, 5, 3, tmp_path / "two", workers=2)
    assert one == two and [d.episode for d in one] == [episodes[i % 3].id for i in range(5)]
    assert [d.run for d in one] == [0, 0, 0, 1, 1]
    assert _folder_bytes(tmp_path / "one") == _folder_bytes(tmp_path / "two")


def test_a_demonstrator_that_never_succeeds_stops_the_recording_with_one_error(scene, tmp_path):
    with pytest.raises(InputError, match="the orca failed 5 runs of free"):
        record_demos(scene, [FREE], 1, 0, tmp_path / "d", policy="orca", config=SimConfig(timeout=1.0), workers=2)


def test_a_dataset_of_two_scenes_folders_holds_both_in_order(scene, demo_dir, tmp_path):
    hallway = load_scene("hallway")
    other = tmp_path / "hallway_demos"
    record_demos(hallway, load_suite("train", hallway)[:1], 1, 0, other)
    for name, folders in (("a", [demo_dir]), ("b", [other]), ("ab", [demo_dir, other])):
        assert build_dataset(folders if name == "ab" else folders[0], tmp_path / name)
    a, b, ab = (read_dataset(tmp_path / n) for n in ("a", "b", "ab"))
    assert len(ab.samples.features) == len(a.samples.features) + len(b.samples.features) > len(a.samples.features)
    assert torch.equal(ab.samples.features, torch.cat([a.samples.features, b.samples.features]))
    assert torch.equal(ab.samples.free, torch.cat([a.samples.free, b.samples.free]))  # each scene's own window
    assert not torch.equal(a.samples.free[0], b.samples.free[0])
    assert torch.equal(ab.samples.demo, torch.cat([a.samples.demo, b.samples.demo + 2]))  # numbered in order
    assert ab.meta.provenance["scenes"] == ["doorway", "hallway"]
    assert len({a.meta.input_hash, b.meta.input_hash, ab.meta.input_hash}) == 3
    assert not build_dataset([demo_dir, other], tmp_path / "ab")  # cached
    with pytest.raises(InputError, match="given twice") as err:
        build_dataset([demo_dir, other, demo_dir], tmp_path / "bad")
    assert str(demo_dir) in str(err.value) and not (tmp_path / "bad").exists()
    assert main(["dataset", "--demos", str(demo_dir), "--demos", str(other), "--out", str(tmp_path / "ab")]) == 0


def test_folders_whose_scenes_have_other_window_sizes_are_refused_naming_the_scene(demo_dir, tmp_path):
    from smedirl.scene.io import builtin_scene_path

    small = tmp_path / "small.yaml"
    small.write_text(builtin_scene_path("doorway").read_text() + "window_cells: 40\n")
    record_demos(load_scene(small), [FREE], 1, 0, tmp_path / "small_demos", policy="orca")
    with pytest.raises(InputError, match="'window_cells': 40, but doorway's is 60") as err:
        build_dataset([demo_dir, tmp_path / "small_demos"], tmp_path / "bad")
    assert str(small) in str(err.value) and not (tmp_path / "bad").exists()
