"""Checkpoints of a reward net: RUN/model.safetensors plus RUN/config.json, never pickle.

``model.safetensors`` holds ``model.<name>`` (the net's state dict), and for resuming
``optim.<index>.<key>`` (Adam's per-parameter state, parameters numbered as in
``net.parameters()``) and ``rng.train`` (the training generator's state, uint8).
``config.json`` holds ``format`` ("smedirl-irl-checkpoint"), ``version``, ``net`` (the
`RewardNetConfig`), ``epoch``, ``model_sha256`` (so a corrupt or mismatched weights file is
caught) and whatever the trainer adds (method, data hash, train config, split, history).
Loading checks all of it; every error names the file and the field or tensor.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from smedirl.errors import InputError
from smedirl.irl._io import read_json, read_tensors, require, require_format, save_json_atomic, save_tensors_atomic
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

    `config` must hold an integer ``epoch``; the weights file is written first and
    config.json, which records its sha256, last, each atomically.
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
    sha = save_tensors_atomic(run_dir / MODEL_FILE, tensors)
    save_json_atomic(
        run_dir / CONFIG_FILE,
        {
            "format": FORMAT,
            "version": VERSION,
            **config,
            "net": net.config.to_dict(),
            "model_sha256": sha,
        },
    )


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
    config, net_config = _read_config(run_dir / CONFIG_FILE)
    model_path = run_dir / MODEL_FILE
    tensors = read_tensors(model_path, sha256=config["model_sha256"])
    net = RewardNet(net_config)
    _load_weights(net, tensors, model_path)
    rng = tensors.get("rng.train")
    if rng is not None and rng.dtype != torch.uint8:
        raise InputError(model_path, "rng.train", f"must be uint8, got {rng.dtype}")
    return Checkpoint(
        net=net.to(device).eval(),
        config=config,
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
