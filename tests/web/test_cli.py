"""`smedirl teleop` as a process: it prints its address, records over the websocket, and on
SIGTERM stops with every accepted demonstration on disk and nothing half-written."""

from __future__ import annotations

import asyncio
import re
import signal
import socket
import subprocess
import sys

import aiohttp
from web_person import ROUTE, humans_through

from smedirl.cli import main
from smedirl.demos import read_demos

MAIN = "import sys; from smedirl.cli import main; sys.exit(main())"


async def _record(url: str) -> list[dict]:
    """Start, wait for the human, send the route as waypoints, accept: the messages after accept."""
    async with aiohttp.ClientSession() as http, http.ws_connect(url + "ws", origin=url.rstrip("/")) as ws:
        await ws.receive_json(timeout=10)
        await ws.send_json({"type": "start"})
        sent = False
        while True:
            state = await ws.receive_json(timeout=10)
            if state["phase"] == "finished":
                break
            if not sent and humans_through(state):
                for x, y in ROUTE:
                    await ws.send_json({"type": "waypoint", "x": x, "y": y})
                sent = True
        assert state["status"] == "success", state
        await ws.send_json({"type": "accept"})
        return [await ws.receive_json(timeout=10), await ws.receive_json(timeout=10)]


def test_sigterm_stops_the_server_with_the_accepted_demo_on_disk(suite, tmp_path):
    out = tmp_path / "demos"
    args = ["teleop", "--episodes", str(suite), "--out", str(out), "--port", "0", "--speed", "10", "--count", "2"]
    proc = subprocess.Popen([sys.executable, "-c", MAIN, *args], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None
        line = proc.stdout.readline()
        match = re.search(r"open (http://127\.0\.0\.1:\d+/)", line)
        assert match, line
        accepted, state = asyncio.run(_record(match.group(1)))
        assert accepted["type"] == "accepted" and state["accepted"] == 1 and state["phase"] == "ready"
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(20) == 128 + signal.SIGTERM
        assert "1 demonstrations" in proc.stdout.read()
    finally:
        proc.kill()
    assert [d.file for d, _ in read_demos(out)] == ["demo_000.npz"]
    leftovers = [p.name for p in (*out.iterdir(), *tmp_path.iterdir()) if ".smedirl-" in p.name and ".tmp" in p.name]
    assert leftovers == []


def test_bad_command_lines_get_one_error(suite, tmp_path, capsys):
    assert main(["teleop", "--out", str(tmp_path / "d"), "--speed", "0"]) == 2
    assert "--speed" in capsys.readouterr().err
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert main(["teleop", "--episodes", str(suite), "--out", str(tmp_path / "d"), "--port", str(port)]) == 2
    assert "cannot listen on 127.0.0.1" in capsys.readouterr().err
    (tmp_path / "foreign").mkdir()
    (tmp_path / "foreign" / "notes.txt").write_text("mine")
    assert main(["teleop", "--episodes", str(suite), "--out", str(tmp_path / "foreign"), "--port", "0"]) == 2
    assert "was not written by smedirl" in capsys.readouterr().err
