"""The IRL training dataset: frames of features, their target paths, and the on-disk format.

On disk a dataset is a directory with two files, written atomically:

- ``samples.safetensors``: the tensors of `Samples` (names and shapes below). N frames, each
  with C feature maps of H x W cells and K target paths of T + 1 cells. Target 0 is the
  frame's own demonstration window (the one validation metrics score); targets 1..K-1 are
  extra targets that share the frame's input (e.g. extrapolated demonstrations), and
  ``path_weight`` 0 marks a padding target.
- ``dataset.json``: ``format`` ("smedirl-irl-dataset"), ``version`` (integer, `VERSION`),
  ``channels`` (the C channel names, in order), ``horizon`` (T), ``grid`` ([H, W]),
  ``counts`` ({"samples": N, "targets": K, "demos": distinct demo ids}), ``input_hash`` (a
  string identifying the inputs it was built from), ``provenance`` (free-form dict) and
  ``samples_sha256`` (checked on read, so a corrupt or swapped tensor file is caught).

Reading validates everything (shapes, dtypes, missing or unknown tensors, version, paths
inside the grid, 4-connected and on free cells) and every error names the file and field.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import torch

from smedirl.errors import InputError
from smedirl.irl._io import read_json, read_tensors, require, save_json_atomic, save_tensors_atomic

FORMAT = "smedirl-irl-dataset"
VERSION = 1
SAMPLES_FILE = "samples.safetensors"
META_FILE = "dataset.json"

#: tensor name -> (dtype, rank) of every tensor in samples.safetensors.
_TENSORS = {
    "features": (torch.float32, 4),
    "paths": (torch.int64, 4),
    "path_weight": (torch.float32, 2),
    "free": (torch.bool, 3),
    "demo": (torch.int64, 1),
    "frame": (torch.int64, 1),
}


@dataclass(frozen=True)
class Samples:
    """N training frames; the fields are exactly the tensors of samples.safetensors."""

    features: torch.Tensor  # [N, C, H, W] float32, the network's input maps
    paths: torch.Tensor  # [N, K, T + 1, 2] int64 (row, col) cells at steps 0..T; step 0 = robot
    path_weight: torch.Tensor  # [N, K] float32 >= 0; 0 = padding target; target 0 must be > 0
    free: torch.Tensor  # [N, H, W] bool, cells the robot may occupy (moves elsewhere masked)
    demo: torch.Tensor  # [N] int64, the demonstration each frame comes from (held-out splits)
    frame: torch.Tensor  # [N] int64, the frame's index within its demonstration

    def __post_init__(self) -> None:
        check_samples(self.tensors(), source=None)

    def tensors(self) -> dict[str, torch.Tensor]:
        """The fields as a name -> tensor dict."""
        return {name: getattr(self, name) for name in _TENSORS}

    def __len__(self) -> int:
        return self.features.shape[0]

    @property
    def horizon(self) -> int:
        """Steps T of every target path."""
        return self.paths.shape[2] - 1

    @property
    def grid(self) -> tuple[int, int]:
        """(H, W)."""
        return tuple(self.features.shape[-2:])

    def select(self, index: torch.Tensor) -> Samples:
        """The frames at `index` (an int64 index or bool mask over N)."""
        return Samples(**{k: v[index] for k, v in self.tensors().items()})


@dataclass(frozen=True)
class DatasetMeta:
    """What dataset.json says beside the tensors."""

    channels: tuple[str, ...]  # C channel names, in the order of features' channel axis
    horizon: int  # T
    input_hash: str  # identifies the inputs the dataset was built from
    provenance: dict = field(default_factory=dict)  # free-form: who built it, from what, how


@dataclass(frozen=True)
class Dataset:
    """A dataset read from disk."""

    samples: Samples
    meta: DatasetMeta
    sha256: str  # of samples.safetensors: identifies the data in checkpoints
    path: Path  # the dataset directory


def _fail(source, name: str, message: str):
    if source is None:
        raise ValueError(f"{name}: {message}")
    raise InputError(source, name, message)


def _check_layout(t: dict[str, torch.Tensor], source) -> None:
    for name in t:
        if name not in _TENSORS:
            _fail(source, name, f"unknown tensor (expected {sorted(_TENSORS)})")
    for name, (dtype, rank) in _TENSORS.items():
        if name not in t:
            _fail(source, name, "missing tensor")
        if t[name].dtype != dtype or t[name].dim() != rank:
            _fail(source, name, f"must be {dtype} with {rank} dims, got {t[name].dtype} "
                  f"{list(t[name].shape)}")
    n, _, h, w = t["features"].shape
    _, k, steps, two = t["paths"].shape
    if n == 0 or k == 0:
        _fail(source, "features" if n == 0 else "paths", "holds no samples")
    expect = {"paths": (n, k, steps, 2), "path_weight": (n, k), "free": (n, h, w),
              "demo": (n,), "frame": (n,)}
    for name, shape in expect.items():
        if tuple(t[name].shape) != shape or two != 2 or steps < 2:
            _fail(source, name, f"shape {list(t[name].shape)} does not fit features "
                  f"{list(t['features'].shape)} and paths [N, K, T + 1 >= 2, 2]")


def check_samples(t: dict[str, torch.Tensor], source: Path | None) -> None:
    """Validate sample tensors; raise InputError naming `source` and the tensor (ValueError if
    `source` is None). Checks names, dtypes, shapes, finite features, weights >= 0 with target
    0 weighted, and paths inside the grid, on free cells, moving one 4-neighbour at most."""
    _check_layout(t, source)
    n, _, h, w = t["features"].shape
    if not torch.isfinite(t["features"]).all():
        _fail(source, "features", "holds NaN or inf")
    weight = t["path_weight"]
    if not torch.isfinite(weight).all() or (weight < 0).any() or (weight[:, 0] <= 0).any():
        _fail(source, "path_weight", "must be finite and >= 0, with target 0 > 0 in every frame")
    paths = t["paths"]
    rows, cols = paths[..., 0], paths[..., 1]
    if (rows < 0).any() or (rows >= h).any() or (cols < 0).any() or (cols >= w).any():
        _fail(source, "paths", f"cells must lie inside the {h}x{w} grid")
    used = weight > 0  # padding targets may hold anything inside the grid
    jumps = (paths[:, :, 1:] - paths[:, :, :-1]).abs().sum(dim=-1) > 1  # [N, K, T]
    if (jumps & used.unsqueeze(-1)).any():
        i, j, s = (jumps & used.unsqueeze(-1)).nonzero()[0].tolist()
        _fail(source, "paths", f"sample {i} target {j} jumps between steps {s} and {s + 1}: "
              "steps must stay or move to a 4-adjacent cell")
    frame_index = torch.arange(n).view(n, 1, 1).expand_as(rows)
    on_free = t["free"][frame_index, rows, cols]  # [N, K, T + 1]
    if (~on_free & used.unsqueeze(-1)).any():
        i, j, s = (~on_free & used.unsqueeze(-1)).nonzero()[0].tolist()
        _fail(source, "paths", f"sample {i} target {j} step {s} is on a cell that is not free")


def write_dataset(directory: str | Path, samples: Samples, meta: DatasetMeta) -> Path:
    """Write `samples` and `meta` into `directory` (created if needed); returns it.

    Each file is written to a temporary file in the same directory and renamed into place.
    """
    directory = Path(directory)
    if len(meta.channels) != samples.features.shape[1]:
        raise ValueError(f"meta has {len(meta.channels)} channels, features {samples.features.shape[1]}")
    if meta.horizon != samples.horizon:
        raise ValueError(f"meta.horizon {meta.horizon} != paths' horizon {samples.horizon}")
    try:  # fail before writing anything rather than leave tensors without their JSON
        json.dumps(meta.provenance)
    except (TypeError, ValueError) as err:
        raise ValueError(f"meta.provenance must be JSON-serialisable: {err}") from None
    sha = save_tensors_atomic(directory / SAMPLES_FILE, samples.tensors())
    save_json_atomic(directory / META_FILE, {
        "format": FORMAT,
        "version": VERSION,
        "channels": list(meta.channels),
        "horizon": meta.horizon,
        "grid": list(samples.grid),
        "counts": {"samples": len(samples), "targets": samples.paths.shape[1],
                   "demos": int(samples.demo.unique().numel())},
        "input_hash": meta.input_hash,
        "provenance": meta.provenance,
        "samples_sha256": sha,
    })
    return directory


def _read_meta(path: Path) -> tuple[DatasetMeta, dict]:
    obj = read_json(path)
    if require(obj, path, "format", str) != FORMAT:
        raise InputError(path, "format", f"is {obj['format']!r}, expected {FORMAT!r}")
    if require(obj, path, "version", int) != VERSION:
        raise InputError(path, "version", f"{obj['version']} is not supported (this smedirl "
                         f"reads version {VERSION})")
    channels = require(obj, path, "channels", list)
    if not channels or not all(isinstance(c, str) for c in channels) or len(set(channels)) < len(channels):
        raise InputError(path, "channels", "must be a non-empty list of distinct names")
    horizon = require(obj, path, "horizon", int)
    grid = require(obj, path, "grid", list)
    if len(grid) != 2 or not all(isinstance(g, int) and g > 0 for g in grid):
        raise InputError(path, "grid", f"must be [H, W], got {grid}")
    counts = require(obj, path, "counts", dict)
    for name in ("samples", "targets", "demos"):
        if not isinstance(counts.get(name), int) or isinstance(counts.get(name), bool):
            raise InputError(path, f"counts.{name}", "missing or not an integer")
    meta = DatasetMeta(channels=tuple(channels), horizon=horizon,
                       input_hash=require(obj, path, "input_hash", str),
                       provenance=require(obj, path, "provenance", dict))
    require(obj, path, "samples_sha256", str)
    return meta, obj


def read_dataset(directory: str | Path) -> Dataset:
    """Read and validate a dataset directory written by `write_dataset`."""
    directory = Path(directory)
    meta_path, samples_path = directory / META_FILE, directory / SAMPLES_FILE
    meta, obj = _read_meta(meta_path)
    tensors = read_tensors(samples_path, sha256=obj["samples_sha256"])
    check_samples(tensors, samples_path)
    n, c, h, w = tensors["features"].shape
    k, steps = tensors["paths"].shape[1:3]
    found = {"channels": c, "horizon": steps - 1, "grid": [h, w], "counts.samples": n,
             "counts.targets": k, "counts.demos": int(tensors["demo"].unique().numel())}
    stated = {"channels": len(meta.channels), "horizon": meta.horizon, "grid": obj["grid"],
              **{f"counts.{key}": value for key, value in obj["counts"].items()}}
    for key, value in found.items():
        if stated[key] != value:
            raise InputError(meta_path, key, f"says {stated[key]} but {SAMPLES_FILE} holds {value}")
    return Dataset(samples=Samples(**tensors), meta=meta, sha256=obj["samples_sha256"], path=directory)
