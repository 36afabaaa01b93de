"""Shared fixtures: a seeded generator and one torch thread (two threads on shared cores crawl)."""

from __future__ import annotations

import numpy as np
import pytest

try:
    import torch

    torch.set_num_threads(1)
except ImportError:  # torch is a hard dependency; this only keeps collection errors readable
    torch = None


@pytest.fixture
def rng() -> np.random.Generator:
    """A generator seeded the same way in every test."""
    return np.random.default_rng(12345)
