"""The servers' safety, without a browser: bad websocket messages, other origins and hosts,
paths that try to leave the served folder, and the session's rules."""

from __future__ import annotations

import asyncio
import json

import aiohttp
import pytest
from web_person import ROUTE, humans_through

from smedirl.demos import read_demos
from smedirl.episodes import load_suite
from smedirl.errors import InputError
from smedirl.io_utils import folder_lock
from smedirl.sim import SimConfig
from smedirl.web.replay import find_runs
from smedirl.web.server import MAX_MESSAGE, MessageError, ServerThread
from smedirl.web.session import DemoFolder, TeleopSession
from smedirl.web.viewer import ViewerServer

BAD_MESSAGES = [
    ("nonsense", "not valid JSON"),
    ("[1, 2]", "expected an object"),
    ('{"type": "fly"}', "expected an object"),
    ('{"type": "drive", "x": 1}', "'y' must be a finite number"),
    ('{"type": "drive", "x": NaN, "y": 0}', "'x' must be a finite number"),
    ('{"type": "waypoint", "x": "1", "y": 0}', "'x' must be a finite number"),
    ('{"type": "waypoint", "x": 1e300, "y": 0}', "'x' must be a finite number"),
    ('{"type": "waypoint", "x": 50, "y": 0}', "outside the scene"),
    ("[" * 3000 + "]" * 3000, "larger than"),
    ("[" * 2000 + "]" * 2000, "not valid JSON"),
    (json.dumps({"type": "start", "pad": "x" * MAX_MESSAGE}), "larger than"),
]


async def _talk(url: str, origin: str | None, texts: list, binary: bytes | None = None) -> list[dict]:
    """Send `texts` (and `binary`) over one websocket; the reply to each, after the greeting."""
    headers = {"Origin": origin} if origin else {}
    async with aiohttp.ClientSession() as http, http.ws_connect(url + "ws", headers=headers) as ws:
        assert (await ws.receive_json(timeout=10))["type"] == "state"
        replies = []
        for text in texts:
            await ws.send_str(text)
            replies.append(await ws.receive_json(timeout=10))
        if binary is not None:
            await ws.send_bytes(binary)
            replies.append(await ws.receive_json(timeout=10))
        return replies


def test_malformed_messages_get_an_error_and_the_server_goes_on(teleop):
    url = teleop.url
    texts = [t for t, _ in BAD_MESSAGES] + ['{"type": "start"}']
    replies = asyncio.run(_talk(url, url.rstrip("/"), texts, binary=b"\x00\x01"))
    for (text, why), reply in zip(BAD_MESSAGES, replies):
        assert reply["type"] == "error" and why in reply["message"], (text[:40], reply)
    assert replies[len(BAD_MESSAGES)] == {"type": "state"} | replies[len(BAD_MESSAGES)]
    assert replies[len(BAD_MESSAGES)]["phase"] == "running"  # the valid message after them acts
    assert replies[-1] == {"type": "error", "message": "messages must be JSON text"}


def test_a_huge_message_closes_only_its_connection(teleop):
    url = teleop.url

    async def huge() -> aiohttp.WSMessage:
        async with aiohttp.ClientSession() as http, http.ws_connect(url + "ws", origin=url.rstrip("/")) as ws:
            await ws.receive_json(timeout=10)
            await ws.send_str("x" * (64 * MAX_MESSAGE))
            return await ws.receive(timeout=10)

    closed = asyncio.run(huge())
    assert closed.type in (aiohttp.WSMsgType.CLOSE, aiohttp.WSMsgType.CLOSED)
    assert asyncio.run(_talk(url, url.rstrip("/"), ['{"type": "pause"}']))[0]["type"] == "state"


@pytest.mark.parametrize("origin", [None, "http://evil.example", "http://127.0.0.1:1", "null"])
def test_a_websocket_from_another_origin_is_refused(teleop, origin):
    with pytest.raises(aiohttp.WSServerHandshakeError) as refused:
        asyncio.run(_talk(teleop.url, origin, []))
    assert refused.value.status == 403


def _get(url: str, path: str, host: str | None = None) -> tuple[int, str]:
    async def go() -> tuple[int, str]:
        headers = {"Host": host} if host else {}
        async with aiohttp.ClientSession() as http, http.get(url.rstrip("/") + path, headers=headers) as r:
            return r.status, await r.text()

    return asyncio.run(go())


ESCAPES = [
    "/static/../../../../etc/passwd",
    "/static/..%2f..%2f..%2fetc%2fpasswd",
    "/static/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
    "/static/%2Fetc%2Fpasswd",
    "/static//etc/passwd",
    "/static/..%5c..%5cetc%5cpasswd",
    "//etc/passwd",
    "/etc/passwd",
    "/static/server.py",
    "/static/__init__.py",
    "/api/run/../../etc/passwd",
    "/api/run/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
    "/api/run/-1",
    "/api/run/99",
    "/api/run/0/reward/0",
    "/api/run/1e3",
]


def test_no_path_leaves_the_served_files(scene, suite, tmp_path, teleop):
    demos = tmp_path / "served"
    (demos / "logs" / "p").mkdir(parents=True)
    secret = tmp_path / "secret.npz"
    secret.write_text("root:x:0:0")
    (demos / "logs" / "p" / "link.npz").symlink_to(secret)
    with pytest.raises(InputError, match="holds no trajectory log"):
        find_runs(demos)  # the link leads outside the folder: not served
    viewer = ServerThread(ViewerServer([], "empty"))
    try:
        for url in (viewer.url, teleop.url):
            for path in ESCAPES:
                status, text = _get(url, path)
                assert status in (400, 404), (url, path, status)
                assert "root:" not in text and "import" not in text
            assert _get(url, "/static/common.js")[0] == 200
            assert _get(url, "/", host="evil.example:80")[0] == 421  # DNS rebinding
    finally:
        viewer.close()


def test_accept_takes_only_a_finished_successful_run_and_resume_skips_it(scene, suite, tmp_path):
    episodes = load_suite(suite, scene)
    short = TeleopSession(scene, episodes, DemoFolder(tmp_path / "short", scene, False), 1, 0, SimConfig(timeout=1.0))
    short.handle({"type": "start"})
    while short.phase == "running":
        short.tick()
    with pytest.raises(MessageError, match=r"only a successful run .*timeout"):
        short.handle({"type": "accept"})

    folder = DemoFolder(tmp_path / "demos", scene, resume=False)
    session = TeleopSession(scene, episodes, folder, 2, 0, SimConfig(timeout=30.0))
    assert (session.slot, session.slot_of(1)[1]) == (0, 1)  # demonstration 1: the same episode, run 1
    with pytest.raises(MessageError, match="once it has ended"):
        session.handle({"type": "accept"})
    session.handle({"type": "start"})
    route = list(ROUTE)
    while session.phase == "running":
        if humans_through(session.state()) and route:
            session.handle({"type": "waypoint", "x": route[0][0], "y": route.pop(0)[1]})
        session.tick()
    with folder_lock(tmp_path / "demos"), pytest.raises(MessageError, match="in use by another smedirl process"):
        session.handle({"type": "accept"})  # the run is kept: accept again once the folder is free
    assert session.phase == "finished" and not (tmp_path / "demos" / "demo_000.npz").exists()
    demo = session.handle({"type": "accept"})
    assert demo is not None and (demo.file, demo.run, demo.policy) == ("demo_000.npz", 0, "person")
    assert [d.file for d, _ in read_demos(tmp_path / "demos")] == ["demo_000.npz"]
    for target in (tmp_path / "demos", tmp_path / "demos" / "demo_000.npz"):  # the viewer reads both
        (run,) = find_runs(target)
        assert (run.name, run.log.status, run.metrics["success"], run.metrics["policy"]) == (
            "demo_000.npz",
            "success",
            True,
            "person",
        )
    assert session.slot == 1 and session.phase == "ready"
    with pytest.raises(InputError, match="pass --resume"):
        DemoFolder(tmp_path / "demos", scene, resume=False)
    resumed = TeleopSession(scene, episodes, DemoFolder(tmp_path / "demos", scene, resume=True), 2, 0, SimConfig())
    assert resumed.slot == 1 and resumed.state()["accepted"] == 1
    other_seed = TeleopSession(scene, episodes, DemoFolder(tmp_path / "demos", scene, resume=True), 2, 1, SimConfig())
    assert other_seed.slot == 0 and other_seed.state()["accepted"] == 0  # seed 1's runs jitter otherwise
