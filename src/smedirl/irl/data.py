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

Optional tensors, written by the dataset builder so that training can switch S-MEDIRL's
augmentations (`smedirl.irl.augment`) on and off without a rebuild; a dataset may lack them
(older ones do) and still load, but a method that needs one names it when it is missing:

- ``stop_cell`` [N, 2] int64, ``stop_step`` [N] int64, ``stop_duration`` [N] float32, all
  three or none: the robot's stop that is under way or comes next in the frame's
  demonstration (`augment.detect_stops` / `augment.next_stops`): its cell in the window
  (where it begins, clipped to the window), the ticks from this frame until it begins (0
  inside a stop) and how long it lasts in seconds. Without a next stop: (-1, -1), -1, 0.
- ``goal_cell`` [N, 2] int64: the fallback goal of extrapolated demonstrations when no stop
  follows: the window cell the robot is in 10 or more ticks later (along the demonstration's
  direction), clipped to the window.
- ``human_path`` [N, T + 1, M, 2] float32: where each of the frame's humans is at the frame's
  tick and the T ticks after it (held at the last tick), in window cell coordinates (row, col;
  cell centres at integers, may lie off the window): what human-aware extrapolated
  demonstrations keep clear of. M (1 to MAX_HUMANS) is the dataset's largest human count; a
  frame with fewer humans fills the slots after its own with NaN (a slot is wholly finite or
  wholly NaN, and the first is always finite).

Version 1 datasets (one human: ``human_path`` [N, T + 1, 2]) load as version 2 with M = 1.

Reading validates everything (shapes, dtypes, missing or unknown tensors, version, paths
inside the grid, 4-connected and on free cells, the optional tensors' ranges) and every error
names the file and field.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import torch

from smedirl.episodes import MAX_HUMANS
from smedirl.errors import InputError
from smedirl.fields import read_json
from smedirl.irl._io import read_tensors, require, save_json_atomic, save_tensors_atomic

FORMAT = "smedirl-irl-dataset"
VERSION = 2
#: The versions read; version 1's human_path is upgraded (module docstring).
READ_VERSIONS = (1, 2)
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
#: The optional tensors (module docstring): name -> (dtype, rank).
OPTIONAL = {
    "stop_cell": (torch.int64, 2),
    "stop_step": (torch.int64, 1),
    "stop_duration": (torch.float32, 1),
    "goal_cell": (torch.int64, 2),
    "human_path": (torch.float32, 4),
}
#: Optional tensors that only come together.
STOP_TENSORS = ("stop_cell", "stop_step", "stop_duration")


@dataclass(frozen=True)
class Samples:
    """N training frames; the fields are exactly the tensors of samples.safetensors."""

    features: torch.Tensor  # [N, C, H, W] float32, the network's input maps
    paths: torch.Tensor  # [N, K, T + 1, 2] int64 (row, col) cells at steps 0..T; step 0 = robot
    path_weight: torch.Tensor  # [N, K] float32 >= 0; 0 = padding target; target 0 must be > 0
    free: torch.Tensor  # [N, H, W] bool, cells the robot may occupy (moves elsewhere masked)
    demo: torch.Tensor  # [N] int64, the demonstration each frame comes from (held-out splits)
    frame: torch.Tensor  # [N] int64, the frame's index within its demonstration
    stop_cell: torch.Tensor | None = None  # [N, 2] int64 (row, col) of the next stop; -1 none
    stop_step: torch.Tensor | None = None  # [N] int64 ticks until it begins; 0 inside; -1 none
    stop_duration: torch.Tensor | None = None  # [N] float32 seconds it lasts; 0 none
    goal_cell: torch.Tensor | None = None  # [N, 2] int64 (row, col) fallback extrapolation goal
    human_path: torch.Tensor | None = None  # [N, T + 1, M, 2] float32 each human's cells over the window; NaN pads

    def __post_init__(self) -> None:
        check_samples(self.tensors(), source=None)

    def tensors(self) -> dict[str, torch.Tensor]:
        """The fields that are present as a name -> tensor dict."""
        names = [*_TENSORS, *(name for name in OPTIONAL if getattr(self, name) is not None)]
        return {name: getattr(self, name) for name in names}

    def __len__(self) -> int:
        return self.features.shape[0]

    @property
    def horizon(self) -> int:
        """Steps T of every target path."""
        return self.paths.shape[2] - 1

    @property
    def grid(self) -> tuple[int, int]:
        """(H, W)."""
        h, w = self.features.shape[-2:]
        return h, w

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
        if name not in _TENSORS and name not in OPTIONAL:
            _fail(source, name, f"unknown tensor (expected {sorted(_TENSORS)}, optionally {sorted(OPTIONAL)})")
    given = {**_TENSORS, **{k: v for k, v in OPTIONAL.items() if k in t}}
    for name, (dtype, rank) in given.items():
        if name not in t:
            _fail(source, name, "missing tensor")
        if t[name].dtype != dtype or t[name].dim() != rank:
            _fail(source, name, f"must be {dtype} with {rank} dims, got {t[name].dtype} {list(t[name].shape)}")
    n, _, h, w = t["features"].shape
    _, k, steps, two = t["paths"].shape
    if n == 0 or k == 0:
        _fail(source, "features" if n == 0 else "paths", "holds no samples")
    expect = {
        "paths": (n, k, steps, 2),
        "path_weight": (n, k),
        "free": (n, h, w),
        "demo": (n,),
        "frame": (n,),
        "stop_cell": (n, 2),
        "stop_step": (n,),
        "stop_duration": (n,),
        "goal_cell": (n, 2),
        "human_path": (n, steps, t["human_path"].shape[2] if "human_path" in t else 0, 2),
    }
    expect = {name: shape for name, shape in expect.items() if name in t}
    for name, shape in expect.items():
        if tuple(t[name].shape) != shape or two != 2 or steps < 2:
            _fail(
                source,
                name,
                f"shape {list(t[name].shape)} does not fit features "
                f"{list(t['features'].shape)} and paths [N, K, T + 1 >= 2, 2]",
            )


def _inside(cells: torch.Tensor, h: int, w: int) -> torch.Tensor:
    """bool [...]: are cells [..., 2] inside the h x w grid?"""
    return (cells >= 0).all(dim=-1) & (cells[..., 0] < h) & (cells[..., 1] < w)


def _check_optional(t: dict[str, torch.Tensor], source) -> None:
    """The optional tensors' grouping and ranges (module docstring)."""
    h, w = t["features"].shape[-2:]
    present = [name for name in STOP_TENSORS if name in t]
    if present and len(present) < len(STOP_TENSORS):
        missing = next(name for name in STOP_TENSORS if name not in t)
        _fail(source, missing, f"missing tensor ({', '.join(STOP_TENSORS)} come together)")
    if "goal_cell" in t and not _inside(t["goal_cell"], h, w).all():
        _fail(source, "goal_cell", f"cells must lie inside the {h}x{w} grid")
    if "human_path" in t:
        _check_human_path(t["human_path"], source)
    if not present:
        return
    cell, step, duration = (t[name] for name in STOP_TENSORS)
    none = step == -1
    if (step < -1).any():
        _fail(source, "stop_step", "must be >= 0, or -1 where no stop follows")
    if not torch.where(none, (cell == -1).all(dim=-1), _inside(cell, h, w)).all():
        _fail(
            source, "stop_cell", f"cells must lie inside the {h}x{w} grid, or be (-1, -1) exactly where stop_step is -1"
        )
    if not torch.isfinite(duration).all() or (duration[none] != 0).any() or (duration[~none] <= 0).any():
        _fail(source, "stop_duration", "must be > 0 where a stop follows and 0 where stop_step is -1")


def _check_human_path(path: torch.Tensor, source) -> None:
    """Each (frame, human) slot of human_path [N, T + 1, M, 2] wholly finite or wholly NaN
    (padding), the first slot of every frame finite."""
    if not 1 <= path.shape[2] <= MAX_HUMANS:
        _fail(source, "human_path", f"holds {path.shape[2]} humans per frame, expected 1 to {MAX_HUMANS}")
    finite, nan = torch.isfinite(path).all(dim=(1, 3)), torch.isnan(path).all(dim=(1, 3))  # [N, M]
    if not (finite | nan).all() or not finite[:, 0].all():
        _fail(source, "human_path", "each human's slot must be all finite or all NaN (padding), the first finite")


def check_samples(t: dict[str, torch.Tensor], source: Path | None) -> None:
    """Validate sample tensors; raise InputError naming `source` and the tensor (ValueError if
    `source` is None). Checks names, dtypes, shapes, finite features, weights >= 0 with target
    0 weighted, paths inside the grid, on free cells, moving one 4-neighbour at most, and the
    optional tensors' grouping and ranges."""
    _check_layout(t, source)
    _check_optional(t, source)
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
        _fail(
            source,
            "paths",
            f"sample {i} target {j} jumps between steps {s} and {s + 1}: steps must stay or move to a 4-adjacent cell",
        )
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
    save_json_atomic(
        directory / META_FILE,
        {
            "format": FORMAT,
            "version": VERSION,
            "channels": list(meta.channels),
            "horizon": meta.horizon,
            "grid": list(samples.grid),
            "counts": {
                "samples": len(samples),
                "targets": samples.paths.shape[1],
                "demos": int(samples.demo.unique().numel()),
            },
            "input_hash": meta.input_hash,
            "provenance": meta.provenance,
            "samples_sha256": sha,
        },
    )
    return directory


def _read_meta(path: Path) -> tuple[DatasetMeta, dict]:
    obj = read_json(path)
    if not isinstance(obj, dict):
        raise InputError(path, None, "must hold a JSON object")
    if require(obj, path, "format", str) != FORMAT:
        raise InputError(path, "format", f"is {obj['format']!r}, expected {FORMAT!r}")
    if require(obj, path, "version", int) not in READ_VERSIONS:
        raise InputError(path, "version", f"{obj['version']} is not supported (this smedirl reads versions 1 and 2)")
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
    meta = DatasetMeta(
        channels=tuple(channels),
        horizon=horizon,
        input_hash=require(obj, path, "input_hash", str),
        provenance=require(obj, path, "provenance", dict),
    )
    require(obj, path, "samples_sha256", str)
    return meta, obj


def read_dataset(directory: str | Path) -> Dataset:
    """Read and validate a dataset directory written by `write_dataset`."""
    directory = Path(directory)
    meta_path, samples_path = directory / META_FILE, directory / SAMPLES_FILE
    meta, obj = _read_meta(meta_path)
    tensors = read_tensors(samples_path, sha256=obj["samples_sha256"])
    if obj["version"] == 1 and "human_path" in tensors:
        tensors["human_path"] = tensors["human_path"].unsqueeze(2)  # one human
    check_samples(tensors, samples_path)
    n, c, h, w = tensors["features"].shape
    k, steps = tensors["paths"].shape[1:3]
    found = {
        "channels": c,
        "horizon": steps - 1,
        "grid": [h, w],
        "counts.samples": n,
        "counts.targets": k,
        "counts.demos": int(tensors["demo"].unique().numel()),
    }
    stated = {
        "channels": len(meta.channels),
        "horizon": meta.horizon,
        "grid": obj["grid"],
        **{f"counts.{key}": value for key, value in obj["counts"].items()},
    }
    for key, value in found.items():
        if stated[key] != value:
            raise InputError(meta_path, key, f"says {stated[key]} but {SAMPLES_FILE} holds {value}")
    return Dataset(samples=Samples(**tensors), meta=meta, sha256=obj["samples_sha256"], path=directory)
