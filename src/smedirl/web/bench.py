"""`smedirl bench teleop`: the teleop server's cost per tick (one policy period, 0.2 s of
simulation): the simulation step plus the state's broadcast over a real websocket to a page
(an aiohttp client on this machine). Goal: well under 5 ms, so that a tick never falls behind."""

from __future__ import annotations

import asyncio
import statistics
import time

import aiohttp

from smedirl.episodes import load_suite
from smedirl.scene import load_scene
from smedirl.sim import SimConfig
from smedirl.web.session import DemoFolder, TeleopSession
from smedirl.web.teleop import TeleopServer


async def _measure(server: TeleopServer, ticks: int) -> tuple[list[float], list[float]]:
    """Milliseconds of each tick (step + broadcast) and of its step alone, while a client listens."""
    await server.start()
    session = server.session
    received = 0
    async with aiohttp.ClientSession() as http:
        async with http.ws_connect(server.url + "ws", origin=server.url.rstrip("/")) as ws:

            async def listen() -> None:
                nonlocal received
                async for _ in ws:
                    received += 1

            listener = asyncio.create_task(listen())
            await asyncio.sleep(0.05)
            total, step = [], []
            for _ in range(ticks):
                if session.phase != "running":
                    session.restart()
                    session.handle({"type": "start"})
                    session.handle({"type": "drive", "x": -1.0, "y": 0.0})
                t0 = time.perf_counter()
                session.tick()
                t1 = time.perf_counter()
                await server.broadcast(session.state())
                t2 = time.perf_counter()
                step.append((t1 - t0) * 1e3)
                total.append((t2 - t0) * 1e3)
                await asyncio.sleep(0)
            listener.cancel()
    await server.stop()
    assert received > 0, "the client received no state"
    return total, step


def bench_teleop(ticks: int = 2000) -> dict[str, float]:
    """Median and p95 ms per teleop tick (step + broadcast) and of the step alone, over `ticks`
    ticks of the doorway's train-01 (restarted whenever a run ends)."""
    import tempfile
    from pathlib import Path

    scene = load_scene("doorway")
    episodes = load_suite("train", scene)[:1]
    with tempfile.TemporaryDirectory() as tmp:
        folder = DemoFolder(Path(tmp) / "demos", scene, resume=False)
        session = TeleopSession(scene, episodes, folder, 1, 0, SimConfig(timeout=20.0))
        total, step = asyncio.run(_measure(TeleopServer(session), ticks))
    q = lambda xs, p: statistics.quantiles(xs, n=100)[p - 1]  # noqa: E731
    return {
        "tick_ms_median": statistics.median(total),
        "tick_ms_p95": q(total, 95),
        "step_ms_median": statistics.median(step),
        "step_ms_p95": q(step, 95),
        "broadcast_ms_median": statistics.median([a - b for a, b in zip(total, step)]),
    }
