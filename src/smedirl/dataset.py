"""Building the IRL training dataset from demo folders, cached by a hash of its inputs.

The demos of one folder, or of several in order (`smedirl dataset --demos A --demos B`: one
per scene, say; each demo's frames are rasterized in its own log's scene), numbered in that
order. One sample per demo frame (every 0.1 s, within the demo's labelled span) whose robot stands in
a free window cell: the feature stack of that moment (`smedirl.features.rasterize`, the same
function the online policy uses), the robot's next `horizon` grid actions (`smedirl.targets`),
the IRL grid's free mask and the frame's demo index; plus what S-MEDIRL's augmentations need
at training time: the robot's next stop (detected from the log, lasting at least
`STOP_DETECT_SECONDS`; the trainer's `--stop-threshold` selects the longer ones), a fallback
goal cell `horizon` ticks ahead and every human's path over the same `horizon` ticks
(`human_path` [N, T + 1, M, 2]: M is the largest human count of the demos, and a frame
of an episode with fewer humans holds NaN in the slots after its own, so that one dataset can mix
episodes with 1 to MAX_HUMANS humans; a one-human folder gives M = 1, no NaN).
The on-disk format is `smedirl.irl.data`'s. Torch is imported by the functions that build
tensors, so that `DatasetOptions` (which parsing the command line needs) comes without it.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.configs import check_settings, setting
from smedirl.demos import MANIFEST, read_demos
from smedirl.errors import InputError
from smedirl.features import FeatureSet, irl_free, rasterize
from smedirl.fields import is_file
from smedirl.scene import Grid, Scene, load_scene
from smedirl.sim import TrajectoryLog
from smedirl.targets import TARGET_MODES, demo_targets

#: Bump when the builder's output changes for the same inputs (invalidates caches).
#: 4: human_path holds every human ([N, T + 1, M, 2], NaN-padded).
BUILDER_VERSION = 4
#: Stops shorter than this (s) are not recorded; training can only raise the threshold.
STOP_DETECT_SECONDS = 0.5


@dataclass(frozen=True)
class DatasetOptions:
    """How samples are built from demos."""

    features: str = setting("paper", "feature channels of each frame", choices=tuple(f.value for f in FeatureSet))
    targets: str = setting("actions", "how a frame's target path is read from the demo", choices=TARGET_MODES)
    horizon: int = setting(10, "actions per target path (the IRL window's time steps)", within="[1, 100]")

    def __post_init__(self) -> None:
        check_settings(self)

    @property
    def feature_set(self) -> FeatureSet:
        """The FeatureSet named by `features`."""
        return FeatureSet(self.features)


def input_hash(demos_dirs: Sequence[Path], options: DatasetOptions) -> str:
    """sha256 over the options, the builder version and each folder's manifest and demo logs'
    bytes, in order (one folder: the hash datasets of one folder always had)."""
    h = hashlib.sha256()
    h.update(json.dumps({"builder": BUILDER_VERSION, **options.__dict__}, sort_keys=True).encode())
    if len(demos_dirs) > 1:
        h.update(f"folders:{len(demos_dirs)}".encode())
    for folder in demos_dirs:
        manifest = (folder / MANIFEST).read_bytes()
        h.update(manifest)
        for demo in json.loads(manifest).get("demos", []):
            h.update((folder / demo["file"]).read_bytes())
    return h.hexdigest()


def cached_hash(out: Path) -> str | None:
    """The input hash of the dataset already in `out`, if there is one that reads back intact
    (`read_dataset`: its samples file present and matching the sha256 recorded beside it)."""
    from smedirl.irl.data import read_dataset

    try:
        return read_dataset(out).meta.input_hash
    except InputError:
        return None


def build_dataset(demos_dirs: Path | Sequence[Path], out: Path, options: DatasetOptions = DatasetOptions()) -> bool:
    """Build the dataset of one demo folder, or of several (their demos in order, each in its
    own scene), into `out` unless it is already built from the same inputs.

    Returns True when it (re)built, False when the cached dataset was up to date.
    """
    import torch

    from smedirl.irl.data import DatasetMeta, Samples, write_dataset

    folders = [Path(demos_dirs)] if isinstance(demos_dirs, (str, Path)) else [Path(d) for d in demos_dirs]
    twice = next((f for k, f in enumerate(folders) if f.resolve() in {g.resolve() for g in folders[:k]}), None)
    if twice is not None:
        raise InputError(twice, "--demos", "this demo folder is given twice")
    per_folder = [read_demos(folder) for folder in folders]  # validates the folders before hashing
    demos = [d for part in per_folder for d in part]
    digest = input_hash(folders, options)
    out = Path(out)
    if cached_hash(out) == digest:
        return False
    scenes: dict[str, Scene] = {}
    parts = []
    for index, (demo, log) in enumerate(demos):
        source = log.meta["scene"]["source"] or log.meta["scene"]["name"]
        if source not in scenes:
            scenes[source] = log_scene(log)
            _check_window(scenes[source], next(iter(scenes.values())))
        parts.append(demo_samples(scenes[source], log, index, options, demo.labelled(log.time)))
    if not any(len(p["frame"]) for p in parts):
        raise InputError(
            folders[0] / MANIFEST if len(folders) == 1 else None,
            "demos",
            "no demonstration has a frame with its robot in a free cell of an IRL window (within its labelled span)",
        )
    parts = pad_humans(parts)
    samples = Samples(**{k: torch.cat([p[k] for p in parts]) for k in parts[0]})
    meta = DatasetMeta(
        tuple(c.value for c in options.feature_set.channels),
        options.horizon,
        digest,
        {
            "demos": [{"folder": str(f), "files": [d.file for d, _ in part]} for f, part in zip(folders, per_folder)],
            "options": options.__dict__,
            "builder_version": BUILDER_VERSION,
            "scenes": sorted({s.name for s in scenes.values()}),
        },
    )
    write_dataset(out, samples, meta)
    return True


def _check_window(scene: Scene, first: Scene) -> None:
    """Samples of one dataset share one window size: refuse a scene whose window differs."""
    if scene.window.shape != first.window.shape:
        raise InputError(
            scene.source,
            "window_cells",
            f"{scene.window_cells}, but {first.name}'s is {first.window_cells}: one dataset needs one window size",
        )


def pad_humans(parts: list[dict]) -> list[dict]:
    """The demos' sample tensors with every `human_path` [n, T + 1, M_k, 2] padded with NaN humans
    to the largest M_k, so that demos of episodes with different human counts concatenate."""
    import torch

    most = max(p["human_path"].shape[2] for p in parts)
    out = []
    for p in parts:
        path = p["human_path"]
        pad = torch.full((*path.shape[:2], most - path.shape[2], 2), torch.nan, dtype=path.dtype)
        out.append(p | {"human_path": torch.cat([path, pad], dim=2)})
    return out


def log_scene(log: TrajectoryLog) -> Scene:
    """The scene a demo's log names: its source file where that still exists, else the
    shipped scene of its name."""
    source, name = log.meta["scene"]["source"], log.meta["scene"]["name"]
    return load_scene(source if source and is_file(source) else name)


def demo_samples(
    scene: Scene, log: TrajectoryLog, index: int, options: DatasetOptions, labelled: np.ndarray | None = None
) -> dict:
    """The tensors of one demo's samples (dict of Samples' fields), frames in order, each on the
    window its robot plans in (`Scene.window_at`); with `labelled` ([S] bool over the log's
    steps) only the frames it marks."""
    import torch

    parts = [_window_samples(scene, w, log, index, options, labelled) for w in scene.windows]
    if len(parts) == 1:
        return parts[0]
    order = torch.argsort(torch.cat([p["frame"] for p in parts]), stable=True)
    return {k: torch.cat([p[k] for p in parts])[order] for k in parts[0]}


def _window_samples(
    scene: Scene, w: Grid, log: TrajectoryLog, index: int, options: DatasetOptions, labelled: np.ndarray | None
) -> dict:
    """demo_samples' tensors of the frames whose robot plans in window `w`."""
    import torch

    free = irl_free(scene, w)
    frames, paths = demo_targets(log.robot_position, w, free, options.horizon, options.targets)
    keep = np.ones(len(frames), bool) if labelled is None else labelled[frames]
    if len(scene.windows) > 1:
        keep &= np.array([scene.window_at(log.robot_position[t]) == w for t in frames], bool)
    frames, paths = frames[keep], paths[keep]
    goal = np.asarray(log.meta["episode"]["robot"]["goal"], dtype=np.float64)
    feats = (
        np.stack(
            [
                rasterize(
                    scene,
                    log.robot_position[: t + 1],
                    log.human_position[: t + 1],
                    goal,
                    log.dt,
                    options.feature_set,
                    w,
                    log.human_heading[t],
                )
                for t in frames
            ]
        )
        if len(frames)
        else np.zeros((0, len(options.feature_set.channels)) + free.shape, np.float32)
    )
    n = len(frames)
    return {
        "features": torch.from_numpy(feats),
        "paths": torch.from_numpy(paths[:, None]),
        "path_weight": torch.ones(n, 1),
        "free": torch.from_numpy(np.broadcast_to(free, (n,) + free.shape).copy()),
        "demo": torch.full((n,), index, dtype=torch.int64),
        "frame": torch.from_numpy(frames),
        **augmentation_tensors(w, log, frames, options.horizon),
    }


def augmentation_tensors(w: Grid, log: TrajectoryLog, frames: np.ndarray, horizon: int) -> dict:
    """stop_cell, stop_step, stop_duration, goal_cell and human_path (every human of the log:
    [F, T + 1, N, 2]) of the given frames, in cells of window `w` (see smedirl.irl.data)."""
    import torch

    from smedirl.irl.augment import detect_stops, next_stops

    positions = log.robot_position
    stops = detect_stops(positions, log.dt, min_duration=STOP_DETECT_SECONDS)
    ticks, start, duration = next_stops(stops, len(positions), log.dt)
    cells = np.clip(w.to_cell(positions), 0, [w.rows - 1, w.cols - 1])
    first = start[frames]
    stop_cell = np.where((first >= 0)[:, None], cells[np.maximum(first, 0)], -1)
    goal_cell = cells[np.minimum(frames + horizon, len(positions) - 1)]
    ticks_ahead = np.minimum(frames[:, None] + np.arange(horizon + 1), len(positions) - 1)
    human = log.human_position[ticks_ahead]  # [F, T + 1, N, 2] metres
    human_path = np.stack(
        [(human[..., 1] - w.y0) / w.resolution - 0.5, (human[..., 0] - w.x0) / w.resolution - 0.5], axis=-1
    )
    return {
        "stop_cell": torch.from_numpy(stop_cell.astype(np.int64)),
        "stop_step": torch.from_numpy(ticks[frames].astype(np.int64)),
        "stop_duration": torch.from_numpy(duration[frames].astype(np.float32)),
        "goal_cell": torch.from_numpy(goal_cell.astype(np.int64)),
        "human_path": torch.from_numpy(human_path.astype(np.float32)),
    }
