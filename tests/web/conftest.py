"""Web test helpers: a one-episode suite (one human) and one of two humans, servers in a
thread, and a headless chromium."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("aiohttp", reason="the web extra (aiohttp) is not installed")

from smedirl.episodes import load_suite  # noqa: E402
from smedirl.scene import load_scene  # noqa: E402
from smedirl.sim import SimConfig  # noqa: E402
from smedirl.web.server import ServerThread  # noqa: E402
from smedirl.web.session import DemoFolder, TeleopSession  # noqa: E402
from smedirl.web.teleop import TeleopServer  # noqa: E402

#: One easy crossing: the human walks through the door first, to a goal away from the robot's way.
SUITE = """format: smedirl-episodes
version: 1
scene: doorway
episodes:
- id: easy-01
  robot: {start: [2.0, 0.8], goal: [-2.0, 0.0]}
  human: {start: [-1.5, 0.0], goal: [2.0, -0.6], delay: 0.0, speed: 1.0}
"""

#: The easy crossing with a second human walking east along the north wall, in the version 2 form.
PAIR_SUITE = """format: smedirl-episodes
version: 2
scene: doorway
episodes:
- id: pair-01
  robot: {start: [2.0, 0.8], goal: [-2.0, 0.0]}
  humans:
  - {start: [-1.5, 0.0], goal: [2.0, -0.6], delay: 0.0, speed: 1.0}
  - {start: [-3.0, 3.0], goal: [3.5, 2.8], delay: 0.0, speed: 1.0}
"""


@pytest.fixture(scope="session")
def scene():
    """The shipped doorway scene."""
    return load_scene("doorway")


@pytest.fixture
def suite(tmp_path: Path) -> Path:
    """The one-episode suite file."""
    path = tmp_path / "easy.yaml"
    path.write_text(SUITE)
    return path


@pytest.fixture
def pair_suite(tmp_path: Path) -> Path:
    """The two-human suite file."""
    path = tmp_path / "pair.yaml"
    path.write_text(PAIR_SUITE)
    return path


@pytest.fixture
def teleop(scene, suite, tmp_path) -> Iterator[ServerThread]:
    """A teleop server at twice real time on the easy suite, writing into tmp_path / "demos"."""
    episodes = load_suite(suite, scene)
    folder = DemoFolder(tmp_path / "demos", scene, resume=False)
    session = TeleopSession(scene, episodes, folder, 1, 0, SimConfig(timeout=30.0))
    running = ServerThread(TeleopServer(session, speed=2.0))
    yield running
    running.close()


@pytest.fixture(scope="module")
def browser():
    """A headless Debian chromium driven by Playwright (skips when either is missing)."""
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    exe = shutil.which("chromium")
    if exe is None:
        pytest.skip("no chromium on PATH (apt-get install chromium)")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, args=["--no-sandbox"])
        yield b
        b.close()
