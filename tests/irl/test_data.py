"""The dataset format: round trip, atomic writes, and errors that name file and field."""

from __future__ import annotations

import hashlib
import json
from dataclasses import replace

import pytest
import torch
from safetensors.torch import load_file, save_file

from smedirl.errors import InputError
from smedirl.irl.data import META_FILE, SAMPLES_FILE, DatasetMeta, Samples, read_dataset, write_dataset

from .conftest import CHANNELS, with_stops


def test_round_trip(dataset_dir, samples):
    ds = read_dataset(dataset_dir)
    for name, tensor in samples.tensors().items():
        assert torch.equal(getattr(ds.samples, name), tensor), name
    assert ds.meta.channels == CHANNELS and ds.meta.horizon == 4
    assert ds.meta.input_hash == "test-hash" and ds.meta.provenance["made_by"]
    meta = json.loads((dataset_dir / META_FILE).read_text())
    assert meta["counts"] == {"samples": 24, "targets": 2, "demos": 4}
    assert meta["grid"] == [10, 12] and meta["version"] == 2
    assert sorted(p.name for p in dataset_dir.iterdir()) == [META_FILE, SAMPLES_FILE]  # no temp left


def test_select_keeps_frames(samples):
    part = samples.select(samples.demo == 2)
    assert len(part) == 6 and (part.demo == 2).all()
    assert torch.equal(part.features, samples.features[samples.demo == 2])


def _rewrite(dataset_dir, **changes):
    """Replace or drop (None) tensors of a written dataset, keeping its sha256 consistent."""
    path = dataset_dir / SAMPLES_FILE
    tensors = load_file(path)
    for k, v in changes.items():
        if v is None:
            tensors.pop(k)
        else:
            tensors[k] = v
    save_file(tensors, path)
    meta = json.loads((dataset_dir / META_FILE).read_text())
    meta["samples_sha256"] = hashlib.sha256(path.read_bytes()).hexdigest()
    (dataset_dir / META_FILE).write_text(json.dumps(meta))


def _expect(dataset_dir, file, field, match):
    with pytest.raises(InputError, match=match) as err:
        read_dataset(dataset_dir)
    assert err.value.source == str(dataset_dir / file)
    assert err.value.field == field


def test_missing_tensor(dataset_dir):
    _rewrite(dataset_dir, free=None)
    _expect(dataset_dir, SAMPLES_FILE, "free", "missing tensor")


def test_wrong_dtype_and_shape(dataset_dir, samples):
    _rewrite(dataset_dir, features=samples.features.double())
    _expect(dataset_dir, SAMPLES_FILE, "features", "torch.float32")
    _rewrite(dataset_dir, features=samples.features, path_weight=samples.path_weight[:, :1].contiguous())
    _expect(dataset_dir, SAMPLES_FILE, "path_weight", "does not fit")


def test_unknown_tensor(dataset_dir):
    _rewrite(dataset_dir, extra=torch.zeros(3))
    _expect(dataset_dir, SAMPLES_FILE, "extra", "unknown tensor")


def test_path_that_jumps_or_enters_a_wall(dataset_dir, samples):
    paths = samples.paths.clone()
    paths[5, 0, 3] = paths[5, 0, 2] + torch.tensor([1, 1])
    _rewrite(dataset_dir, paths=paths)
    _expect(dataset_dir, SAMPLES_FILE, "paths", "sample 5 target 0 jumps")
    paths = samples.paths.clone()
    paths[2, 0, :] = torch.tensor([0, 6])  # the wall column, staying put
    _rewrite(dataset_dir, paths=paths)
    _expect(dataset_dir, SAMPLES_FILE, "paths", "not free")


def test_padding_targets_are_not_checked_for_walls(dataset_dir, samples):
    paths = samples.paths.clone()
    assert samples.path_weight[0, 1] == 0
    paths[0, 1, :] = torch.tensor([0, 6])  # in a wall, but weight 0
    _rewrite(dataset_dir, paths=paths)
    read_dataset(dataset_dir)


def test_meta_errors(dataset_dir):
    meta_path = dataset_dir / META_FILE
    original = json.loads(meta_path.read_text())
    for field, value, match in [
        ("version", 3, "not supported"),
        ("format", "other", "expected"),
        ("horizon", 5, "says 5"),
        ("channels", ["a"], "says 1"),
        ("input_hash", None, "missing"),
    ]:
        meta = dict(original)
        if value is None:
            meta.pop(field)
        else:
            meta[field] = value
        meta_path.write_text(json.dumps(meta))
        _expect(dataset_dir, META_FILE, field, match)
    meta_path.write_text("{not json")
    _expect(dataset_dir, META_FILE, None, "not valid JSON")


def test_corrupt_or_missing_samples_file(dataset_dir):
    path = dataset_dir / SAMPLES_FILE
    path.write_bytes(path.read_bytes()[:1000])
    _expect(dataset_dir, SAMPLES_FILE, None, "does not match the sha256")
    path.unlink()
    _expect(dataset_dir, SAMPLES_FILE, None, "file not found")


def test_in_memory_checks(samples):
    with pytest.raises(ValueError, match="paths"):
        replace(samples, paths=samples.paths[:, :, :1])
    with pytest.raises(ValueError, match="path_weight"):
        replace(samples, path_weight=torch.zeros_like(samples.path_weight))
    with pytest.raises(ValueError, match="features"):
        replace(samples, features=samples.features.clone().fill_(float("nan")))


def test_writer_checks_meta_against_samples(tmp_path, samples):
    with pytest.raises(ValueError, match="channels"):
        write_dataset(tmp_path, samples, DatasetMeta(channels=("a",), horizon=4, input_hash=""))
    with pytest.raises(ValueError, match="horizon"):
        write_dataset(tmp_path, samples, DatasetMeta(channels=CHANNELS, horizon=3, input_hash=""))
    assert not any(tmp_path.iterdir())


def test_optional_stop_and_goal_tensors_round_trip(stop_dataset_dir, samples):
    ds = read_dataset(stop_dataset_dir)
    for name, tensor in with_stops(samples).tensors().items():
        assert torch.equal(getattr(ds.samples, name), tensor), name
    assert ds.samples.stop_step.tolist()[:4] == [-1, 2, 7, 1]
    part = ds.samples.select(ds.samples.demo == 1)
    assert torch.equal(part.stop_cell, ds.samples.stop_cell[ds.samples.demo == 1])
    assert samples.stop_cell is None and "stop_cell" not in samples.tensors()  # older datasets


@pytest.mark.parametrize(
    "change, field, match",
    [
        ({"stop_duration": None}, "stop_duration", "come together"),
        ({"stop_step": torch.zeros(24, dtype=torch.int32)}, "stop_step", "torch.int64"),
        ({"goal_cell": torch.zeros((23, 2), dtype=torch.int64)}, "goal_cell", "does not fit"),
        ({"goal_cell": torch.full((24, 2), 12, dtype=torch.int64)}, "goal_cell", "inside the 10x12"),
        ({"stop_step": torch.full((24,), -2, dtype=torch.int64)}, "stop_step", ">= 0, or -1"),
        ({"stop_cell": torch.full((24, 2), -1, dtype=torch.int64)}, "stop_cell", "exactly where"),
        ({"stop_duration": torch.zeros(24)}, "stop_duration", "> 0 where a stop follows"),
    ],
)
def test_optional_tensor_errors_name_the_field(stop_dataset_dir, change, field, match):
    _rewrite(stop_dataset_dir, **change)
    _expect(stop_dataset_dir, SAMPLES_FILE, field, match)


@pytest.mark.parametrize(
    "data, match",
    [
        (b"[" * 100_000 + b"]" * 100_000, "nested too deeply|not valid JSON"),
        (b'{"version": ' + b"9" * 5000 + b"}", "cannot be read"),
        (b'{"format": "\xff"}', "not UTF-8"),
        (b"[1, 2]", "must hold a JSON object"),
    ],
)
def test_hostile_meta_file_is_one_error(dataset_dir, data, match):
    (dataset_dir / META_FILE).write_bytes(data)
    with pytest.raises(InputError, match=match) as err:
        read_dataset(dataset_dir)
    assert err.value.source == str(dataset_dir / META_FILE) and "\n" not in str(err.value)


def _human_path(n: int, steps: int, humans: int) -> torch.Tensor:
    """[n, steps, humans, 2]: human k of frame i at (i % 5 + k, k) for every tick."""
    i = torch.arange(n, dtype=torch.float32).view(n, 1, 1)
    k = torch.arange(humans, dtype=torch.float32).view(1, 1, humans)
    rows = (i % 5 + k).expand(n, steps, humans)
    return torch.stack([rows, k.expand(n, steps, humans)], dim=-1).contiguous()


def test_human_path_of_several_humans_round_trips_with_nan_padding(tmp_path, samples):
    path = _human_path(len(samples), samples.horizon + 1, 3)
    path[::2, :, 1:] = torch.nan  # even frames: one human, two padding slots
    crowd = Samples(**samples.tensors(), human_path=path)
    write_dataset(tmp_path / "d", crowd, DatasetMeta(CHANNELS, samples.horizon, "crowd"))
    back = read_dataset(tmp_path / "d").samples.human_path
    assert back.shape == (24, 5, 3, 2) and torch.equal(back.isnan(), path.isnan())
    assert torch.equal(back.nan_to_num(-1), path.nan_to_num(-1))


@pytest.mark.parametrize(
    "edit, match",
    [
        (lambda p: p.__setitem__((0, 2, 1, 0), torch.nan), "all finite or all NaN"),  # half a padding slot
        (lambda p: p.__setitem__((3, slice(None), 0), torch.nan), "the first finite"),  # no human at all
        (lambda p: p.__setitem__((1, 0, 2, 1), torch.inf), "all finite or all NaN"),
    ],
)
def test_bad_human_path_names_the_field(tmp_path, samples, edit, match):
    path = _human_path(len(samples), samples.horizon + 1, 3)
    edit(path)
    with pytest.raises(ValueError, match=f"human_path: .*{match}"):
        Samples(**samples.tensors(), human_path=path)


def test_human_path_holds_one_to_max_humans(samples):
    for humans in (0, 5):
        with pytest.raises(ValueError, match="human_path"):
            Samples(**samples.tensors(), human_path=_human_path(len(samples), samples.horizon + 1, humans))
    with pytest.raises(ValueError, match="human_path: must be torch.float32 with 4 dims"):
        Samples(**samples.tensors(), human_path=_human_path(len(samples), samples.horizon + 1, 1)[:, :, 0])


def test_a_version_1_dataset_loads_its_one_human_path(dataset_dir, samples):
    path = _human_path(len(samples), samples.horizon + 1, 1)
    _rewrite(dataset_dir, human_path=path[:, :, 0].contiguous())  # the version 1 layout [N, T + 1, 2]
    meta = json.loads((dataset_dir / META_FILE).read_text())
    meta["version"] = 1
    (dataset_dir / META_FILE).write_text(json.dumps(meta))
    assert torch.equal(read_dataset(dataset_dir).samples.human_path, path)
    meta["version"] = 2  # the same tensor in a version 2 file is refused
    (dataset_dir / META_FILE).write_text(json.dumps(meta))
    _expect(dataset_dir, SAMPLES_FILE, "human_path", "4 dims")
