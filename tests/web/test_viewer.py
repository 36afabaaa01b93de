"""The replay page in a real headless chromium: runs listed with their outcome, the timeline
plays and scrubs, failures filter, an IRL run's reward map is drawn where the log has it, and
every human of a two-human run is drawn in its own colour."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from webpage import canvas_pixel, page_colors

from smedirl.agents import make_policy
from smedirl.cli import main
from smedirl.episodes import load_suite
from smedirl.io_utils import write_csv
from smedirl.metrics import episode_metrics
from smedirl.scene.grid import Grid
from smedirl.sim import SimConfig, run_episode, save_log
from smedirl.sim.log import Plans
from smedirl.web.replay import find_runs
from smedirl.web.server import ServerThread
from smedirl.web.viewer import ViewerServer

#: The reward map of the fake replans: low west of the door (x < 0), high east of it.
GRID = Grid(-3.0, -3.0, 0.1, 60, 60)
EAST, WEST = (1.5, -2.8), (-1.5, -2.8)  # world points on free floor inside the map


@pytest.fixture
def runs_folder(scene, suite, tmp_path):
    """A simulate-like folder: the expert's run (with three replans and a metrics.csv row) and
    an orca run cut short by a 2 s timeout (no row: its metrics come from the log)."""
    episode = load_suite(suite, scene)[0]
    expert = run_episode(scene, episode, make_policy("expert"), SimConfig(timeout=30.0))
    reward = np.zeros((3, GRID.rows, GRID.cols), dtype=np.float32)
    reward[:, :, GRID.cols // 2 :] = 1.0
    path = np.repeat(expert.robot_position[[0, 10, 20]][:, None], 4, axis=1)
    origin = np.array([[GRID.x0, GRID.y0]] * 2 + [[GRID.x0 + 3.0, GRID.y0]])  # the last replan's window 3 m east
    expert = dataclasses.replace(expert, plans=Plans(np.array([0.0, 1.0, 2.0]), path, reward, GRID, origin))
    orca = run_episode(scene, episode, make_policy("orca"), SimConfig(timeout=2.0))
    folder = tmp_path / "sim"
    save_log(expert, folder / "logs" / "expert" / "easy-01_run0.npz")
    save_log(orca, folder / "logs" / "orca" / "easy-01_run0.npz")
    row = dataclasses.asdict(episode_metrics(expert)) | {"min_distance": 0.123}
    write_csv(folder / "metrics.csv", [row])
    return folder


def _pixel(page, world) -> list[int]:
    return canvas_pixel(page, page.evaluate("window.viewer.current.scene"), world)


def test_the_viewer_lists_plays_scrubs_and_draws_the_reward_map(browser, scene, runs_folder):
    runs = find_runs(runs_folder)
    assert [r.summary(i)["status"] for i, r in enumerate(runs)] == ["success", "timeout"]
    assert runs[0].metrics["min_distance"] == "0.123" and runs[1].metrics["timeout"] is True
    server = ServerThread(ViewerServer(runs, "sim"))
    page = browser.new_page()
    try:
        page.goto(server.url)
        page.wait_for_function("window.viewer.current && window.viewer.rewardShown === 0")
        assert page.locator("#runs div").count() == 2
        assert page.locator("#metrics").inner_text().count("0.123") == 1
        east, west = _pixel(page, EAST), _pixel(page, WEST)
        assert east[0] > west[0] + 100 and east[1] > west[1] + 100  # yellow east, purple west
        page.click("#play")
        page.wait_for_function("window.viewer.time > 0.5")
        page.click("#play")
        stopped = page.evaluate("window.viewer.time")
        assert int(page.locator("#timeline").input_value()) == page.evaluate("window.viewer.index") > 0
        page.wait_for_timeout(200)
        assert page.evaluate("window.viewer.time") == stopped  # paused
        page.locator("#timeline").fill("25")
        assert page.evaluate("window.viewer.time") == pytest.approx(2.5)
        page.wait_for_function("window.viewer.rewardShown === 2")  # the replan at 2.0 s
        floor = [round(c * 255) for c in scene.floor_color]
        assert _pixel(page, EAST) == west and _pixel(page, WEST)[:3] == floor  # drawn in its own window
        page.uncheck("#show-reward")
        assert page.evaluate("window.viewer.rewardShown") is None
        assert _pixel(page, EAST)[:3] == floor

        page.check("#failures")
        assert page.locator("#runs div").count() == 1
        page.click("#runs div[data-status=timeout]")
        page.wait_for_function("window.viewer.current.name === 'logs/orca/easy-01_run0.npz'")
        assert page.evaluate("window.viewer.current.plans") is None and "timeout\tyes" in page.inner_text("#metrics")
    finally:
        page.close()
        server.close()


def test_view_refuses_what_it_cannot_show(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["view", str(tmp_path / "empty")]) == 2
    assert "not a trajectory log, a demo folder or a simulate/evaluate folder" in capsys.readouterr().err
    (tmp_path / "bad.npz").write_bytes(b"not a zip")
    assert main(["view", str(tmp_path / "bad.npz")]) == 2
    assert "not a readable trajectory log" in capsys.readouterr().err


def test_the_viewer_draws_every_human_in_its_colour(browser, scene, pair_suite, tmp_path):
    episode = load_suite(pair_suite, scene)[0]
    log = run_episode(scene, episode, make_policy("orca"), SimConfig(timeout=3.0))
    assert log.humans == 2
    save_log(log, tmp_path / "sim" / "logs" / "orca" / "pair-01_run0.npz")
    runs = find_runs(tmp_path / "sim")
    assert runs[0].summary(0)["humans"] == 2
    server = ServerThread(ViewerServer(runs, "pair"))
    page = browser.new_page()
    try:
        page.goto(server.url)
        page.wait_for_function("window.viewer.current")
        current = page.evaluate("window.viewer.current")
        assert np.allclose(current["humans"], log.human_position.transpose(1, 0, 2), atol=1e-4)
        assert current["human_goals"] == [h.goal.tolist() for h in episode.humans]
        colors = page_colors(page, "HUMAN_COLORS")
        assert colors[0] != colors[1]
        for i in (0, 20):
            page.locator("#timeline").fill(str(i))
            for k in range(2):  # each human's disc at its row-i position, in its own colour
                assert _pixel(page, log.human_position[i, k])[:3] == colors[k], (i, k)
        assert page.inner_text("#legend").split() == ["robot", "human", "0", "human", "1", "×", "goals"]
        assert "(2 humans)" in page.inner_text("#runs")
    finally:
        page.close()
        server.close()
