"""One local Ray of 2 CPUs shared by the Ray tests (starting one takes seconds)."""

from __future__ import annotations

from pathlib import Path

import pytest

from smedirl.episodes import load_suite, write_suite
from smedirl.scene import load_scene

#: Job functions the parallel_map tests send to workers; Ray's workers import them from here.
IO_TESTS = Path(__file__).parent.parent / "io"


@pytest.fixture(scope="session")
def local_ray():
    """A local Ray instance with 2 CPUs, started once; skips when Ray is not installed."""
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, runtime_env={"env_vars": {"PYTHONPATH": str(IO_TESTS)}})
    yield ray
    ray.shutdown()


@pytest.fixture(scope="session")
def two_episodes(tmp_path_factory) -> Path:
    """A suite file of two val episodes: one conflict, one without."""
    scene = load_scene("doorway")
    val = load_suite("val", scene)
    path = tmp_path_factory.mktemp("suite") / "two.yaml"
    write_suite(path, scene, [next(e for e in val if e.conflict), next(e for e in val if not e.conflict)])
    return path
