"""Checkpoints of a reward net: RUN/model.safetensors plus RUN/config.json, never pickle.

``model.safetensors`` holds ``model.<name>`` (the net's state dict), and for resuming
``optim.<index>.<key>`` (Adam's per-parameter state, parameters numbered as in
``net.parameters()``) and ``rng.train`` (the training generator's state, uint8).
``config.json`` holds ``format`` ("smedirl-irl-checkpoint"), ``version``, ``net`` (the
`RewardNetConfig`), ``epoch``, ``model_sha256`` (so a corrupt or mismatched weights file is
caught) and whatever the trainer adds (method, data hash, train config, split, history).
Loading checks all of it; every error names the file and the field or tensor.

The pair is written as one unit, by a roll-forward journal: both new files are written in full
(``.model.safetensors.pending``, then ``.config.json.pending``: the commit point), then renamed
over the weights, then over config.json. A reader that finds a complete pending config whose
sha256 matches the pending or the renamed weights reads that pair, else the old one; the next
writer completes the commit or discards an incomplete one (`recover_checkpoint`). A kill at any
point leaves the old checkpoint or the new one, never a pair that does not match.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from smedirl.errors import InputError
from smedirl.io_utils import commit_pending, pending_path, remove_temporaries, write_atomic
from smedirl.irl._io import (
    HASH_MISMATCH,
    json_text,
    parse_tensors,
    read_bytes,
    read_json,
    require,
    require_format,
    sha256_hex,
    tensor_bytes,
)
from smedirl.irl.net import RewardNet, RewardNetConfig

FORMAT = "smedirl-irl-checkpoint"
VERSION = 1
MODEL_FILE = "model.safetensors"
CONFIG_FILE = "config.json"


@dataclass(frozen=True)
class Checkpoint:
    """A loaded checkpoint."""

    net: RewardNet  # in eval mode, on the requested device
    config: dict  # config.json as read
    optimizer_state: dict[int, dict[str, torch.Tensor]]  # parameter index -> Adam state
    generator_state: torch.Tensor | None  # uint8, for torch.Generator.set_state
    path: Path  # the run directory

    @property
    def epoch(self) -> int:
        """Epochs completed when it was written."""
        return self.config["epoch"]


def save_checkpoint(
    run_dir: str | Path,
    net: RewardNet,
    config: dict,
    optimizer: torch.optim.Optimizer | None = None,
    generator: torch.Generator | None = None,
) -> None:
    """Write `net` (and optionally optimizer and generator state) into `run_dir`.

    `config` must hold an integer ``epoch``. The weights and config.json (which records their
    sha256) replace the previous pair as one unit (see the module's notes); the caller must be
    the folder's only writer.
    """
    run_dir = Path(run_dir)
    if not isinstance(config.get("epoch"), int):
        raise ValueError("config must hold an integer 'epoch'")
    tensors = {f"model.{k}": v for k, v in net.state_dict().items()}
    if optimizer is not None:
        for index, state in optimizer.state_dict()["state"].items():
            for key, value in state.items():
                tensors[f"optim.{index}.{key}"] = torch.as_tensor(value)
    if generator is not None:
        tensors["rng.train"] = generator.get_state()
    recover_checkpoint(run_dir)
    data = tensor_bytes(tensors)
    doc = {
        "format": FORMAT,
        "version": VERSION,
        **config,
        "net": net.config.to_dict(),
        "model_sha256": sha256_hex(data),
    }
    write_atomic(pending_path(run_dir / MODEL_FILE), data)
    write_atomic(pending_path(run_dir / CONFIG_FILE), json_text(doc).encode())
    commit_pending(run_dir / MODEL_FILE)
    commit_pending(run_dir / CONFIG_FILE)


def has_checkpoint(run_dir: str | Path) -> bool:
    """Whether `run_dir` holds a checkpoint, committed or pending (readable or not)."""
    config = Path(run_dir) / CONFIG_FILE
    return config.exists() or pending_path(config).exists()


def recover_checkpoint(run_dir: str | Path) -> None:
    """Complete the commit that a kill interrupted in `run_dir`, or discard one that never
    reached its commit point, and remove the temporaries of killed writes. Only for the
    folder's one writer (who holds its lock)."""
    run_dir = Path(run_dir)
    remove_temporaries(run_dir)
    pair = _pending_pair(run_dir)
    if pair is None:
        for name in (MODEL_FILE, CONFIG_FILE):
            pending_path(run_dir / name).unlink(missing_ok=True)
        return
    if pair.weights == pending_path(run_dir / MODEL_FILE):
        commit_pending(run_dir / MODEL_FILE)
    commit_pending(run_dir / CONFIG_FILE)


@dataclass(frozen=True)
class _Pair:
    """A config and the weights file whose bytes match its sha256."""

    config: dict
    net_config: RewardNetConfig
    weights: Path
    data: bytes


def _pending_pair(run_dir: Path) -> _Pair | None:
    """The pending commit, if complete: the pending config and the weights (pending or already
    renamed) that it records."""
    path = pending_path(run_dir / CONFIG_FILE)
    if not path.exists():
        return None
    try:
        config, net_config = _read_config(path)
    except InputError:
        return None
    for weights in (pending_path(run_dir / MODEL_FILE), run_dir / MODEL_FILE):
        try:
            data = weights.read_bytes()
        except OSError:
            continue
        if sha256_hex(data) == config["model_sha256"]:
            return _Pair(config, net_config, weights, data)
    return None


def _current_pair(run_dir: Path, attempts: int = 3) -> _Pair:
    """The checkpoint's config and matching weights: a complete pending commit, else the
    committed pair (tried again if a writer renamed one file of it as it was read)."""
    for _ in range(attempts):
        pair = _pending_pair(run_dir)
        if pair is not None:
            return pair
        config, net_config = _read_config(run_dir / CONFIG_FILE)
        data = read_bytes(run_dir / MODEL_FILE)
        if sha256_hex(data) == config["model_sha256"]:
            return _Pair(config, net_config, run_dir / MODEL_FILE, data)
    raise InputError(run_dir / MODEL_FILE, None, HASH_MISMATCH)


def _read_config(path: Path) -> tuple[dict, RewardNetConfig]:
    config = read_json(path)
    require_format(config, path, FORMAT, VERSION)
    require(config, path, "epoch", int)
    require(config, path, "model_sha256", str)
    try:
        net_config = RewardNetConfig.from_dict(require(config, path, "net", dict))
    except (TypeError, ValueError) as err:
        raise InputError(path, "net", f"not a valid net config ({err})") from None
    return config, net_config


def _load_weights(net: RewardNet, tensors: dict[str, torch.Tensor], path: Path) -> None:
    expected = net.state_dict()
    for name, ref in expected.items():
        got = tensors.get(f"model.{name}")
        if got is None:
            raise InputError(path, f"model.{name}", "missing tensor")
        if got.shape != ref.shape or got.dtype != ref.dtype:
            raise InputError(
                path,
                f"model.{name}",
                f"is {got.dtype} {list(got.shape)} but the net in {CONFIG_FILE} expects {ref.dtype} {list(ref.shape)}",
            )
    for key in tensors:
        if key.startswith("model.") and key[len("model.") :] not in expected:
            raise InputError(path, key, "unexpected tensor for the net in " + CONFIG_FILE)
    net.load_state_dict({name: tensors[f"model.{name}"] for name in expected})


def _optimizer_state(tensors: dict[str, torch.Tensor], path: Path) -> dict[int, dict[str, torch.Tensor]]:
    state: dict[int, dict[str, torch.Tensor]] = {}
    for key, value in tensors.items():
        if key.startswith("optim."):
            parts = key.split(".")
            if len(parts) != 3 or not parts[1].isdigit():
                raise InputError(path, key, "malformed optimizer tensor name")
            state.setdefault(int(parts[1]), {})[parts[2]] = value
    return state


def load_checkpoint(run_dir: str | Path, device: str | torch.device = "cpu") -> Checkpoint:
    """Load the checkpoint in `run_dir`; the net comes back in eval mode on `device`."""
    run_dir = Path(run_dir)
    pair = _current_pair(run_dir)
    model_path = pair.weights
    tensors = parse_tensors(pair.data, model_path)
    net = RewardNet(pair.net_config)
    _load_weights(net, tensors, model_path)
    rng = tensors.get("rng.train")
    if rng is not None and rng.dtype != torch.uint8:
        raise InputError(model_path, "rng.train", f"must be uint8, got {rng.dtype}")
    return Checkpoint(
        net=net.to(device).eval(),
        config=pair.config,
        optimizer_state=_optimizer_state(tensors, model_path),
        generator_state=rng,
        path=run_dir,
    )


def restore_optimizer(optimizer: torch.optim.Optimizer, checkpoint: Checkpoint) -> None:
    """Load a checkpoint's Adam state into `optimizer` (built over the same net's parameters)."""
    path = checkpoint.path / MODEL_FILE
    params = [p for group in optimizer.param_groups for p in group["params"]]
    for index, state in sorted(checkpoint.optimizer_state.items()):
        if index >= len(params):
            raise InputError(path, f"optim.{index}", f"no such parameter (net has {len(params)})")
        for key, value in sorted(state.items()):
            if value.dim() > 0 and value.shape != params[index].shape:
                raise InputError(
                    path,
                    f"optim.{index}.{key}",
                    f"shape {list(value.shape)} does not match parameter shape {list(params[index].shape)}",
                )
    current = optimizer.state_dict()
    optimizer.load_state_dict({"state": checkpoint.optimizer_state, "param_groups": current["param_groups"]})
