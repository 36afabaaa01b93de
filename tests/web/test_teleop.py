"""The teleop page in a real headless chromium: a scripted person drives the robot through the
door after the human with the arrow keys, accepts, and the demonstration trains; with two
humans the page draws each in its own colour and a page joining mid-run gets every trail."""

from __future__ import annotations

import asyncio
import time
from concurrent.futures import ThreadPoolExecutor

import aiohttp
import numpy as np
import pytest
from web_person import ROUTE, humans_through, next_target, wanted_keys
from webpage import canvas_pixel, page_colors

from smedirl.dataset import DatasetOptions, build_dataset
from smedirl.demos import read_demos
from smedirl.episodes import load_suite
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer
from smedirl.sim import SimConfig
from smedirl.web.server import ServerThread
from smedirl.web.session import DemoFolder, TeleopSession
from smedirl.web.teleop import TeleopServer


def _state(page) -> dict:
    return page.evaluate("window.teleop.state")


def _drive(page, deadline: float) -> dict:
    """Hold the keys the scripted person wants until the run ends; the final state."""
    held: set[str] = set()
    route = list(ROUTE)
    state = _state(page)
    while state["phase"] == "running" and time.monotonic() < deadline:
        if humans_through(state):
            want = wanted_keys(state["robot"], next_target(state["robot"], route))
            for key in held - want:
                page.keyboard.up(key)
            for key in want - held:
                page.keyboard.down(key)
            held = want
        page.wait_for_timeout(20)
        state = _state(page)
    for key in held:
        page.keyboard.up(key)
    return state


def test_a_person_drives_through_the_door_accepts_and_the_demo_trains(browser, teleop, tmp_path):
    page = browser.new_page()
    page.goto(teleop.url)
    page.wait_for_function("window.teleop.state && window.teleop.scene")
    assert _state(page)["phase"] == "ready" and _state(page)["time"] == 0
    page.keyboard.press("Space")
    page.wait_for_function("window.teleop.state.phase === 'running'")
    state = _drive(page, time.monotonic() + 20)
    assert state["phase"] == "finished" and state["status"] == "success", state
    assert state["robot"][0] < -1.7  # it went through the door
    page.keyboard.press("Enter")
    page.wait_for_function("window.teleop.accepted.length === 1 && window.teleop.state.phase === 'done'")
    page.close()

    demos = read_demos(tmp_path / "demos")
    assert [(d.file, d.episode, d.policy, d.status) for d, _ in demos] == [
        ("demo_000.npz", "easy-01", "person", "success")
    ]
    log = demos[0][1]
    assert log.meta["policy"] == "person" and abs(log.time[-1] - state["time"]) < 1e-9
    assert build_dataset(tmp_path / "demos", tmp_path / "data", DatasetOptions())
    tiny = TrainConfig(epochs=1, batch_size=8, lr=1e-2, net=RewardNetConfig(channels=(4, 8)))
    history = Trainer(read_dataset(tmp_path / "data"), tiny, tmp_path / "run", progress=False).fit()
    assert len(history) == 1 and history[0]["train_nll"] > 0


def test_the_page_sends_clicked_waypoints_and_pauses(browser, teleop):
    page = browser.new_page()
    page.goto(teleop.url)
    page.wait_for_function("window.teleop.state && window.teleop.scene")
    box = page.locator("#scene").bounding_box()
    assert box is not None
    # the canvas shows x in [-5, 5], y in [-4, 4] at 80 px/m: (1.0, 0.8) is at pixel (480, 256)
    page.mouse.click(box["x"] + 480 * box["width"] / 800, box["y"] + 256 * box["height"] / 640)
    page.wait_for_function("window.teleop.state.waypoints.length === 1")
    assert _state(page)["waypoints"][0] == pytest.approx([1.0, 0.8], abs=0.02)
    page.click("#start")
    page.wait_for_function("window.teleop.state.phase === 'running' && window.teleop.state.time > 0")
    page.click("#pause")
    page.wait_for_function("window.teleop.state.phase === 'paused'")
    paused = _state(page)
    page.wait_for_timeout(300)
    assert _state(page)["time"] == paused["time"] > 0  # the clock stops while paused
    assert paused["robot"][0] < 2.0  # heading west for the waypoint
    page.click("#accept")
    page.wait_for_function("window.teleop.errors.length === 1")
    assert "once it has ended" in page.evaluate("window.teleop.errors[0]")
    page.click("#redo")
    page.wait_for_function("window.teleop.state.phase === 'ready' && window.teleop.state.time === 0")
    page.close()


def test_a_gamepad_stick_drives_the_robot(browser, teleop):
    page = browser.new_page()
    # no pad in a headless browser: stand in for the hardware, the stick held left (west), button A down
    page.add_init_script("navigator.getGamepads = () => [{axes: [-1, 0], buttons: [{pressed: true}]}];")
    page.goto(teleop.url)
    page.wait_for_function("window.teleop.state && window.teleop.state.phase === 'running'")  # A starts
    page.wait_for_function("window.teleop.state.time >= 1.0")
    state = _state(page)
    assert page.inner_text("#input") == "gamepad"
    assert state["robot"][0] < 2.0 - 0.8 and abs(state["robot"][1] - 0.8) < 0.2  # about 1.3 m/s due west
    page.close()


async def _hello(url: str) -> dict:
    """The state a page gets when it connects (with the run's trail so far)."""
    async with aiohttp.ClientSession() as http, http.ws_connect(url + "ws", origin=url.rstrip("/")) as ws:
        return await ws.receive_json(timeout=10)


def test_the_page_draws_every_human_and_a_late_page_gets_every_trail(browser, scene, pair_suite, tmp_path):
    episodes = load_suite(pair_suite, scene)
    folder = DemoFolder(tmp_path / "demos", scene, resume=False)
    server = ServerThread(TeleopServer(TeleopSession(scene, episodes, folder, 1, 0, SimConfig(timeout=30.0)), 2.0))
    page = browser.new_page()
    try:
        page.goto(server.url)
        page.wait_for_function("window.teleop.state && window.teleop.scene")
        state, view = _state(page), page.evaluate("window.teleop.scene")
        assert [g for g in state["human_goals"]] == [h.goal.tolist() for h in episodes[0].humans]
        colors = page_colors(page)
        page.wait_for_timeout(100)  # a frame or more drawn
        starts = state["humans"]
        assert [canvas_pixel(page, view, p)[:3] for p in starts] == colors[:2]
        assert page.inner_text("#legend").split() == ["robot", "human", "0", "human", "1", "×", "goals"]
        page.click("#start")
        page.wait_for_function("window.teleop.state.time >= 1.0")
        page.click("#pause")
        page.wait_for_function("window.teleop.state.phase === 'paused'")
        page.wait_for_timeout(100)
        state = _state(page)
        assert np.all(np.linalg.norm(np.subtract(state["humans"], starts), axis=1) > 0.5)  # both walk
        assert [canvas_pixel(page, view, p)[:3] for p in state["humans"]] == colors[:2]
        with ThreadPoolExecutor(1) as pool:  # playwright's loop runs in this thread
            hello = pool.submit(asyncio.run, _hello(server.url)).result()
        trail = hello["trail"]
        assert len(trail["humans"]) == 2 and len(trail["robot"]) == state["step"] + 1
        for k, points in enumerate(trail["humans"]):
            assert len(points) == state["step"] + 1
            assert points[0] == pytest.approx(starts[k], abs=1e-3) and points[-1] == pytest.approx(
                state["humans"][k], abs=1e-3
            )
    finally:
        page.close()
        server.close()
