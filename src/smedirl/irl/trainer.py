"""Training a reward net with (S-)MEDIRL: a thin loop around the pure math of `smedirl.irl.mdp`.

Once per run, S-MEDIRL's targets are built from the dataset (`smedirl.irl.augment`,
deterministically from the seed): counter-stops cut target 0, extrapolated demonstrations
are appended as extra targets of the same frame. Per batch: reward = net(features), once per
frame; with no gradient, soft value iteration on the reward, the expected visitation from
every target's start cell and the targets' demonstrated visitation, so K targets cost value
iterations, not network passes; then the MEDIRL surrogate loss (gradient (E[mu] - mu_D) /
(T + 1), paper eq. gradient) plus the bilateral smoothing loss (paper eq. new_loss) when on,
and an Adam step whose weight decay is the prior term L_theta. Per epoch: held-out metrics
(on the frames' real demonstrations, whatever the augmentation), RUN/metrics.csv, a
checkpoint in RUN that `resume` continues bit-identically (same seed, same data, same
machine), and a copy of the weights in RUN/epochs/epoch_XXX/ (a checkpoint directory without
optimizer state, loadable by `load_checkpoint`) for later selection by closed-loop success
and stay accuracy on held-out episodes, not by NLL (models that memorise their demonstrations
have the lowest NLL; whether a seed learned to wait at all is what decides closed-loop success).
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import torch
from tqdm import tqdm

from smedirl.errors import InputError
from smedirl.io_utils import atomic_write_text
from smedirl.irl.augment import augment_samples
from smedirl.irl.checkpoint import (
    CONFIG_FILE,
    Checkpoint,
    has_checkpoint,
    load_checkpoint,
    recover_checkpoint,
    restore_optimizer,
    save_checkpoint,
)
from smedirl.irl.config import METHODS, TrainConfig
from smedirl.irl.data import SAMPLES_FILE, STOP_TENSORS, Dataset, Samples
from smedirl.irl.evaluate import evaluate
from smedirl.irl.mdp import Action, SoftPolicy, expected_visitation, maxent_loss, soft_value_iteration
from smedirl.irl.net import RewardNet, count_parameters
from smedirl.irl.paths import demo_visitation, path_log_likelihood
from smedirl.irl.smoothing import bilateral_loss

METRICS_FILE = "metrics.csv"
#: Subdirectory of the run with one checkpoint (weights and config, no optimizer) per epoch.
EPOCHS_DIR = "epochs"


@dataclass(frozen=True)
class Batch:
    """One training batch on the training device; what extra loss terms may look at."""

    features: torch.Tensor  # [B, C, H, W]
    paths: torch.Tensor  # [B, K, T + 1, 2]
    weight: torch.Tensor  # [B, K]
    free: torch.Tensor  # [B, H, W] bool


@dataclass(frozen=True)
class LossTerm:
    """An extra loss added to the MEDIRL loss: weight * fn(reward [B, H, W], batch)."""

    name: str
    weight: float
    fn: Callable[[torch.Tensor, Batch], torch.Tensor]


#: TrainConfig fields a resumed run may change.
_RESUMABLE = {"epochs", "device"}


def loss_terms(config: TrainConfig) -> tuple[LossTerm, ...]:
    """The terms added to the MEDIRL loss: the bilateral loss when smoothing is on."""
    if not config.pieces().smoothing:
        return ()

    def bilateral(reward: torch.Tensor, batch: Batch) -> torch.Tensor:
        return bilateral_loss(reward, batch.free, config.smoothing_radius, config.sigma_s, config.sigma_c)

    return (LossTerm("bilateral", config.smoothing_weight, bilateral),)


def training_samples(dataset: Dataset, config: TrainConfig) -> Samples:
    """The dataset's frames with the run's targets: counter-stops and extrapolated
    demonstrations applied as `config` asks, from a generator seeded by config.seed."""
    pieces, samples = config.pieces(), dataset.samples
    if not (pieces.extrapolate or pieces.counter_stops):
        return samples
    aware = ("human_path",) if config.extrapolate_clearance > 0 else ()
    needs = {
        "counter-stops": STOP_TENSORS if pieces.counter_stops else (),
        "extrapolate": (*STOP_TENSORS, "goal_cell", *aware) if pieces.extrapolate else (),
    }
    for name in (*STOP_TENSORS, "goal_cell", "human_path"):
        users = [piece for piece, names in needs.items() if name in names]
        if users and getattr(samples, name) is None:
            raise InputError(
                dataset.path / SAMPLES_FILE,
                name,
                f"missing tensor: {config.method} "
                f"with {' and '.join(users)} needs it (rebuild the dataset with it, "
                f"or pass {' '.join('--no-' + piece for piece in users)})",
            )
    return augment_samples(
        samples,
        counter_stops=pieces.counter_stops,
        extrapolate_n=config.extrapolate_n if pieces.extrapolate else 0,
        radius_cells=config.extrapolate_radius,
        stop_threshold=config.stop_threshold,
        generator=torch.Generator().manual_seed(config.seed + 2),
        human_clearance=config.extrapolate_clearance,
    )


def targets_summary(original: Samples, targets: Samples) -> dict:
    """What the augmentation did, for the checkpoint: K, frames whose target 0 changed,
    extrapolated targets used, and a sha256 of the targets (checked on resume)."""
    digest = hashlib.sha256(targets.paths.numpy().tobytes() + targets.path_weight.numpy().tobytes())
    k = original.paths.shape[1]
    return {
        "targets": targets.paths.shape[1],
        "counter_stop_frames": int((targets.paths[:, 0] != original.paths[:, 0]).any(-1).any(-1).sum()),
        "extrapolated_targets": int((targets.path_weight[:, k:] > 0).sum()),
        "sha256": digest.hexdigest(),
    }


def split_by_demo(demo: torch.Tensor, config: TrainConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """(train, held-out) frame indices, holding out whole demonstrations."""
    ids = demo.unique()
    if config.val_demos is not None:
        chosen = torch.tensor(config.val_demos, dtype=torch.int64)
        if not torch.isin(chosen, ids).all():
            raise ValueError(f"val_demos {list(config.val_demos)} not all among the demos {ids.tolist()}")
    else:
        n_val = round(config.val_fraction * len(ids))
        if config.val_fraction > 0 and len(ids) >= 2:
            n_val = min(max(n_val, 1), len(ids) - 1)
        order = torch.randperm(len(ids), generator=torch.Generator().manual_seed(config.seed))
        chosen = ids[order[:n_val]]
    held = torch.isin(demo, chosen)
    return (~held).nonzero()[:, 0], held.nonzero()[:, 0]


def write_metrics(path: Path, history: list[dict]) -> None:
    """Write the per-epoch history as CSV (one row per epoch; empty cell = not measured)."""
    keys = list(dict.fromkeys(k for row in history for k in row))
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=keys, lineterminator="\n")
    writer.writeheader()
    for row in history:
        writer.writerow({k: "" if v is None else v for k, v in row.items()})
    atomic_write_text(path, out.getvalue())


class Trainer:
    """Trains a RewardNet on a Dataset into a run directory; `fit()` runs the epochs."""

    def __init__(
        self, dataset: Dataset, config: TrainConfig, run_dir: str | Path, *, resume: bool = False, progress: bool = True
    ):
        if config.method not in METHODS:
            raise ValueError(f"unknown method {config.method!r} (known: {sorted(METHODS)})")
        self.samples: Samples = dataset.samples
        if self.samples.features.shape[1] != config.net.in_channels:
            raise InputError(
                dataset.path,
                "channels",
                f"{self.samples.features.shape[1]} channels but the net takes {config.net.in_channels}",
            )
        self.dataset, self.config, self.run_dir = dataset, config, Path(run_dir)
        if not resume and has_checkpoint(self.run_dir):  # refuse before any heavy setup
            raise InputError(
                self.run_dir / CONFIG_FILE,
                None,
                "a checkpoint is already there: resume it or train into another directory",
            )
        self.progress, self.device = progress, torch.device(config.device)
        self.terms = loss_terms(config)
        self.targets = training_samples(dataset, config)  # indexed like self.samples
        self.targets_summary = targets_summary(self.samples, self.targets)
        self.train_index, self.val_index = split_by_demo(self.samples.demo, config)
        self.val_samples = self.samples.select(self.val_index) if len(self.val_index) else None
        init = torch.Generator().manual_seed(config.seed)
        self.net = RewardNet(config.net, generator=init).to(self.device)
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=config.lr, weight_decay=config.weight_decay)
        self.generator = torch.Generator().manual_seed(config.seed + 1)  # batch order
        self.history: list[dict] = []
        self._workspace: dict[int, SoftPolicy] = {}
        if resume:
            self._resume()

    @property
    def epoch(self) -> int:
        """Epochs completed."""
        return len(self.history)

    def _resume(self) -> None:
        recover_checkpoint(self.run_dir)
        ckpt = load_resumable(self.run_dir, self.device)
        path = self.run_dir / CONFIG_FILE
        saved = ckpt.config.get("train")
        if not isinstance(saved, dict):
            raise InputError(path, "train", "missing: not a checkpoint written by the trainer")
        mine = self.config.to_dict()
        for key in mine.keys() - _RESUMABLE:
            if saved.get(key) != mine[key]:
                raise InputError(path, f"train.{key}", f"is {saved.get(key)!r} but this run asks for {mine[key]!r}")
        if ckpt.config.get("data_sha256") != self.dataset.sha256:
            raise InputError(path, "data_sha256", f"was trained on other data than {self.dataset.path}")
        saved_targets = ckpt.config.get("augment", {}).get("sha256")
        if saved_targets != self.targets_summary["sha256"]:
            raise InputError(
                path,
                "augment.sha256",
                "the training targets rebuilt from the seed differ from the checkpoint's (augmentation code changed?)",
            )
        self.net.load_state_dict(ckpt.net.state_dict())
        restore_optimizer(self.optimizer, ckpt)
        if ckpt.generator_state is None:
            raise InputError(ckpt.path / "model.safetensors", "rng.train", "missing tensor")
        self.generator.set_state(ckpt.generator_state)
        self.history = list(ckpt.config.get("history", []))
        if len(self.history) != ckpt.epoch:
            raise InputError(path, "history", f"has {len(self.history)} rows for epoch {ckpt.epoch}")

    def _batch(self, index: torch.Tensor) -> Batch:
        s, d = self.targets, self.device
        return Batch(
            features=s.features[index].to(d),
            paths=s.paths[index].to(d),
            weight=s.path_weight[index].to(d),
            free=s.free[index].to(d),
        )

    def _signal(self, reward: torch.Tensor, batch: Batch) -> tuple[torch.Tensor, ...]:
        """E[mu] and mu_D [B, K, H, W] and the targets' log-likelihoods [B, K]; no gradient."""
        b = reward.shape[0]
        horizon = self.samples.horizon
        if b not in self._workspace:
            self._workspace[b] = SoftPolicy(
                policy=reward.new_empty((b, horizon, len(Action), *reward.shape[1:])),
                value=reward.new_empty((b, horizon + 1, *reward.shape[1:])),
            )
        with torch.no_grad():
            policy = soft_value_iteration(reward.detach(), batch.free, horizon, out=self._workspace[b])
            expected = expected_visitation(policy, batch.paths[:, :, 0])
            demo = demo_visitation(batch.paths, self.samples.grid)
            loglik = path_log_likelihood(reward.detach(), policy.value, batch.paths)
        return expected, demo, loglik

    def train_step(self, index: torch.Tensor) -> dict[str, float]:
        """One optimiser step on the frames at `index`; returns its weighted NLL per step
        and each extra term's value."""
        batch = self._batch(index)
        reward = self.net(batch.features)
        expected, demo, loglik = self._signal(reward, batch)
        loss = maxent_loss(reward, expected, demo, batch.weight)
        logs = {}
        for term in self.terms:
            value = term.fn(reward, batch)
            loss = loss + term.weight * value
            logs[term.name] = value.item()
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        self.optimizer.step()
        w = batch.weight
        logs["nll"] = (-(loglik * w).sum(1) / w.sum(1)).mean().item() / self.samples.horizon
        return logs

    def fit(self, on_epoch: Callable[[list[dict]], None] | None = None) -> list[dict]:
        """Train up to config.epochs; after each epoch evaluate, write metrics.csv, the
        checkpoint and its copy in RUN/epochs/epoch_XXX, then call `on_epoch(history)`.
        Returns the history."""
        bs = self.config.batch_size
        n = len(self.train_index)
        steps = math.ceil(n / bs)
        bar = tqdm(
            total=steps * max(self.config.epochs - self.epoch, 0), disable=not self.progress, desc="train", unit="batch"
        )
        while self.epoch < self.config.epochs:
            start = time.perf_counter()
            sums: dict[str, float] = {}
            self.net.train()
            order = torch.randperm(n, generator=self.generator)
            for i in range(0, n, bs):
                logs = self.train_step(self.train_index[order[i : i + bs]])
                for k, v in logs.items():
                    sums[k] = sums.get(k, 0.0) + v * min(bs, n - i) / n
                bar.update()
                bar.set_postfix(epoch=self.epoch + 1, nll=f"{logs['nll']:.3f}")
            self.history.append(self._epoch_row(sums, time.perf_counter() - start))
            self._save()
            if on_epoch is not None:
                on_epoch(self.history)
        bar.close()
        return self.history

    def _epoch_row(self, sums: dict[str, float], seconds: float) -> dict:
        row: dict[str, float | None] = {"epoch": self.epoch + 1, "train_nll": sums["nll"]}
        row.update({f"train_{k}": v for k, v in sums.items() if k != "nll"})
        if self.val_samples is not None:
            val = evaluate(self.net, self.val_samples, device=self.device)
            row.update({f"val_{k}": (None if math.isnan(v) else v) for k, v in val.items()})
        row["seconds"] = seconds
        return row

    def _save(self) -> None:
        write_metrics(self.run_dir / METRICS_FILE, self.history)
        val_demos = self.samples.demo[self.val_index].unique().tolist()
        config = {
            "method": self.config.method,
            "epoch": self.epoch,
            "data_sha256": self.dataset.sha256,
            "data_path": str(self.dataset.path),
            "channels": list(self.dataset.meta.channels),
            "horizon": self.samples.horizon,
            "parameters": count_parameters(self.net),
            "train": self.config.to_dict(),
            "pieces": asdict(self.config.pieces()),
            "augment": self.targets_summary,
            "split": {"val_demos": val_demos},
            "history": self.history,
        }
        save_checkpoint(self.run_dir / EPOCHS_DIR / f"epoch_{self.epoch:03d}", self.net, config)
        save_checkpoint(self.run_dir, self.net, config, self.optimizer, self.generator)


def resume_config(run_dir: str | Path, **changes) -> TrainConfig:
    """The TrainConfig of the checkpoint in `run_dir`, with `changes` (e.g. epochs) applied."""
    ckpt_config = load_resumable(run_dir).config
    try:
        return replace(TrainConfig.from_dict(ckpt_config["train"]), **changes)
    except (KeyError, TypeError, ValueError) as err:
        raise InputError(Path(run_dir) / CONFIG_FILE, "train", f"not a valid train config ({err})") from None


def load_resumable(run_dir: str | Path, device: str | torch.device = "cpu") -> Checkpoint:
    """The checkpoint in `run_dir`, to resume; if it cannot be read, the error says what is left."""
    try:
        return load_checkpoint(run_dir, device)
    except InputError as err:
        raise InputError(err.source, err.field, f"{err.reason}; {_what_is_left(Path(run_dir))}") from None


def _what_is_left(run_dir: Path) -> str:
    """What a run whose checkpoint is unreadable still holds: its last intact epoch copy, which
    cannot be resumed exactly (it has no optimizer or generator state)."""
    for folder in sorted((run_dir / EPOCHS_DIR).glob("epoch_*"), key=lambda p: (len(p.name), p.name), reverse=True):
        try:
            epoch = load_checkpoint(folder).epoch
        except InputError:
            continue
        return (
            f"the run cannot be resumed exactly: its last intact copy, {folder} (epoch {epoch}), holds "
            f"weights only, without the optimizer and generator state; use it as a model (irl:{folder}) "
            "or train anew into another folder"
        )
    return f"no intact epoch copy in {run_dir / EPOCHS_DIR} either"
