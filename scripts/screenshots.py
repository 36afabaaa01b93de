"""Screenshots of the teleop and replay pages for the docs, taken in a headless chromium.

    .venv/bin/python scripts/screenshots.py [--out docs/figures]

Teleop: episode train-01 a moment after start, the robot heading for two clicked waypoints.
Viewer: a folder made on the spot with the expert, orca and a small S-MEDIRL model trained for
six epochs on seven expert demonstrations (its replans logged, so the reward map shows), 3 s into
the IRL run. Needs the dev extra (aiohttp, playwright) and Debian's chromium.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import tempfile
from pathlib import Path

from playwright.sync_api import Page, sync_playwright

from smedirl.agents import make_policy
from smedirl.dataset import DatasetOptions, build_dataset
from smedirl.demos import record_demos, write_manifest
from smedirl.episodes import load_suite
from smedirl.io_utils import write_csv
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.trainer import Trainer
from smedirl.metrics import episode_metrics
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, run_episode, save_log
from smedirl.web.replay import find_runs
from smedirl.web.server import ServerThread
from smedirl.web.session import DemoFolder, TeleopSession
from smedirl.web.teleop import TeleopServer
from smedirl.web.viewer import ViewerServer

VIEWPORT = {"width": 1280, "height": 740}
#: The step of the S-MEDIRL run the viewer shows (3 s: the robot near the door).
SHOT_STEP = 30


def teleop_shot(page: Page, work: Path, out: Path) -> None:
    """The teleop page 1.2 s into train-01, with two waypoints queued."""
    scene = load_scene("doorway")
    episodes = load_suite("train", scene)
    session = TeleopSession(scene, episodes, DemoFolder(work / "teleop", scene, False), 15, 0, SimConfig())
    server = ServerThread(TeleopServer(session, speed=1.0))
    try:
        page.goto(server.url)
        page.wait_for_function("window.teleop.state && window.teleop.scene")
        box = page.locator("#scene").bounding_box()
        assert box is not None
        for x, y in ((1.2, 0.9), (0.6, 0.6)):  # world -> canvas pixel at 80 px/m, y up
            page.mouse.click(box["x"] + (x + 5) * 80, box["y"] + (4 - y) * 80)
        page.click("#start")
        page.wait_for_function("window.teleop.state.time >= 1.2")
        page.click("#pause")
        page.wait_for_function("window.teleop.state.phase === 'paused'")
        page.wait_for_timeout(300)
        page.screenshot(path=str(out / "teleop.png"))
    finally:
        server.close()


def runs_folder(work: Path) -> Path:
    """A simulate-like folder (logs/<policy>/..., metrics.csv) of train-01: expert, orca, S-MEDIRL."""
    scene = load_scene("doorway")
    episodes = load_suite("train", scene)
    write_manifest(work / "demos", scene, record_demos(scene, episodes, 7, 0, work / "demos"))
    build_dataset(work / "demos", work / "data", DatasetOptions())
    Trainer(read_dataset(work / "data"), TrainConfig(epochs=6), work / "s-medirl", progress=False).fit()
    folder = work / "sim"
    rows = []
    for label, spec in (
        ("expert", "expert"),
        ("orca", "orca"),
        ("irl-sample_s-medirl", f"irl-sample:{work / 's-medirl'}?horizon=20&log_plans=1"),
    ):
        log = run_episode(scene, episodes[0], make_policy(spec), SimConfig(timeout=20.0))
        save_log(log, folder / "logs" / label / "train-01_run0.npz")
        rows.append(dataclasses.asdict(episode_metrics(log)))
    write_csv(folder / "metrics.csv", rows)
    return folder


def viewer_shot(page: Page, work: Path, out: Path) -> None:
    """The replay page 3 s into the S-MEDIRL run, its reward map and plan drawn."""
    server = ServerThread(ViewerServer(find_runs(runs_folder(work)), "train-01: expert, orca, S-MEDIRL"))
    try:
        page.goto(server.url)
        page.wait_for_function("window.viewer.runs.length === 3")
        page.click("#runs div:has-text('irl-sample')")
        page.wait_for_function("window.viewer.current && window.viewer.current.plans")
        page.locator("#timeline").fill(str(SHOT_STEP))
        page.wait_for_function("window.viewer.rewardShown !== null")
        page.screenshot(path=str(out / "viewer.png"))
    finally:
        server.close()


def main() -> None:
    """Take both screenshots."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("docs/figures"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    exe = shutil.which("chromium")
    if exe is None:
        raise SystemExit("no chromium on PATH: apt-get install chromium")
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe, args=["--no-sandbox"])
        page = browser.new_page(viewport=VIEWPORT)
        teleop_shot(page, Path(tmp), args.out)
        viewer_shot(page, Path(tmp), args.out)
        browser.close()
    print(f"wrote {args.out / 'teleop.png'} and {args.out / 'viewer.png'}")


if __name__ == "__main__":
    main()
