"""The teleop page in a real headless chromium: a scripted person drives the robot through the
door after the human with the arrow keys, accepts, and the demonstration trains."""

from __future__ import annotations

import time

import pytest
from web_person import HUMAN_THROUGH, ROUTE, next_target, wanted_keys

from smedirl.dataset import DatasetOptions, build_dataset
from smedirl.demos import read_demos
from smedirl.irl.config import TrainConfig
from smedirl.irl.data import read_dataset
from smedirl.irl.net import RewardNetConfig
from smedirl.irl.trainer import Trainer


def _state(page) -> dict:
    return page.evaluate("window.teleop.state")


def _drive(page, deadline: float) -> dict:
    """Hold the keys the scripted person wants until the run ends; the final state."""
    held: set[str] = set()
    route = list(ROUTE)
    state = _state(page)
    while state["phase"] == "running" and time.monotonic() < deadline:
        if state["human"][0] > HUMAN_THROUGH:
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
