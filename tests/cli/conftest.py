"""Shared fixture of the command-line tests: a two-episode suite."""

from __future__ import annotations

from pathlib import Path

import pytest

from smedirl.episodes import load_suite, write_suite
from smedirl.scene import load_scene


@pytest.fixture(scope="module")
def small_suite(tmp_path_factory) -> Path:
    """One conflict and one free episode of the test suite."""
    scene = load_scene("doorway")
    eps = load_suite("test", scene)
    path = tmp_path_factory.mktemp("suite") / "two.yaml"
    write_suite(path, scene, [next(e for e in eps if e.conflict), next(e for e in eps if not e.conflict)])
    return path
