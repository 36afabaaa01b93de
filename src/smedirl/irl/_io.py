"""Safetensors/JSON writing (atomic, via `smedirl.io_utils`) and reading for datasets and checkpoints."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import torch
from safetensors import SafetensorError
from safetensors.torch import load as load_tensors
from safetensors.torch import save as save_tensors

from smedirl import fields
from smedirl.errors import InputError
from smedirl.io_utils import atomic_write_text, write_atomic

#: The reason given when a file does not match the sha256 recorded of it.
HASH_MISMATCH = "content does not match the sha256 recorded beside it (corrupt, truncated, or replaced)"


def tensor_bytes(tensors: dict[str, torch.Tensor]) -> bytes:
    """Tensors as the bytes of a safetensors file."""
    return save_tensors({k: v.detach().cpu().contiguous() for k, v in tensors.items()})


def sha256_hex(data: bytes) -> str:
    """The sha256 hex digest that files record of each other."""
    return hashlib.sha256(data).hexdigest()


def save_tensors_atomic(path: Path, tensors: dict[str, torch.Tensor]) -> str:
    """Save tensors as safetensors atomically; returns the file's sha256 hex digest."""
    data = tensor_bytes(tensors)
    write_atomic(path, data)
    return sha256_hex(data)


def json_text(obj: dict) -> str:
    """A dict as the indented JSON text smedirl writes."""
    return json.dumps(obj, indent=2, sort_keys=False) + "\n"


def save_json_atomic(path: Path, obj: dict) -> None:
    """Save a dict as indented JSON atomically."""
    atomic_write_text(path, json_text(obj))


def read_bytes(path: Path) -> bytes:
    """The file's bytes, or an InputError naming it if it cannot be read."""
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise InputError(path, None, "file not found") from None
    except OSError as err:
        raise InputError(path, None, f"cannot be read: {err}") from None


def read_tensors(path: Path, sha256: str | None = None) -> dict[str, torch.Tensor]:
    """Load a safetensors file; checks its sha256 when given. Errors name the file."""
    data = read_bytes(path)
    if sha256 is not None and sha256_hex(data) != sha256:
        raise InputError(path, None, HASH_MISMATCH)
    return parse_tensors(data, path)


def parse_tensors(data: bytes, path: Path) -> dict[str, torch.Tensor]:
    """The tensors in the bytes of the safetensors file `path`. Errors name the file."""
    try:
        return load_tensors(data)
    except (SafetensorError, ValueError, RuntimeError) as err:
        raise InputError(path, None, f"not a readable safetensors file ({err})") from None


def read_json(path: Path) -> dict:
    """Load a JSON object (`smedirl.fields.read_json`: size, encoding, depth and values checked).
    Errors name the file."""
    obj = fields.read_json(path)
    if not isinstance(obj, dict):
        raise InputError(path, None, "must hold a JSON object")
    return obj


def require(obj: dict, path: Path, field: str, kind: type | tuple[type, ...]):
    """obj[field] if present and of type `kind`, else an InputError naming file and field."""
    if field not in obj:
        raise InputError(path, field, "missing")
    value = obj[field]
    if isinstance(value, bool) and kind in (int, float):
        raise InputError(path, field, f"must be {kind.__name__}, got {value!r}")
    if not isinstance(value, kind):
        names = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise InputError(path, field, f"must be {names}, got {type(value).__name__}")
    return value


def require_format(obj: dict, path: Path, name: str, version: int) -> None:
    """Check a JSON document's `format` and `version` fields against what this smedirl reads."""
    if require(obj, path, "format", str) != name:
        raise InputError(path, "format", f"is {obj['format']!r}, expected {name!r}")
    if require(obj, path, "version", int) != version:
        raise InputError(path, "version", f"{obj['version']} is not supported (this smedirl reads version {version})")
