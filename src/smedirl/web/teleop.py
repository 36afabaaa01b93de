"""The teleoperation server: the page, the scene, a websocket, and the simulation's clock.

The simulation advances one policy period (0.2 s) per tick while the person has it running,
at real time or `speed` times it; after each tick every page gets the new state. Messages
(JSON objects, see `session.KINDS`): start, pause, redo, accept, next; drive {x, y} (a
direction in the world frame, length <= 1); waypoint {x, y} (m, appended to the queue).
"""

from __future__ import annotations

import asyncio

from aiohttp import web

from smedirl.sim.core import POSITION
from smedirl.web.payload import scene_payload
from smedirl.web.server import Server
from smedirl.web.session import KINDS, TeleopSession


class TeleopServer(Server):
    """`Server` with the teleop page, its websocket and the tick loop."""

    def __init__(self, session: TeleopSession, speed: float = 1.0, host: str = "127.0.0.1", port: int = 0):
        super().__init__(host, port)
        self.session, self.speed = session, speed
        self.page("/", "teleop.html")
        self.json("/api/scene", lambda request: scene_payload(session.scene))
        self.websocket("/ws", KINDS, self._handle, self._hello)
        self.app.on_startup.append(self._start_clock)
        self.app.on_cleanup.append(self._stop_clock)
        self._clock: asyncio.Task | None = None

    async def _hello(self, msg: dict, ws: web.WebSocketResponse) -> None:
        await ws.send_json(self.session.state() | {"trail": self._trail()})

    def _trail(self) -> dict:
        """The run's paths so far, for a page that connects mid-run: the robot's [S][2] and
        each human's (`humans`, [N][S][2])."""
        sim = self.session.sim
        if sim is None:
            return {"robot": [], "humans": []}
        n = sim.step_index + 1
        humans = sim.human_states[:n, :, POSITION].round(3)
        return {
            "robot": sim.robot_states[:n, POSITION].round(3).tolist(),
            "humans": [humans[:, k].tolist() for k in range(humans.shape[1])],
        }

    async def _handle(self, msg: dict, ws: web.WebSocketResponse) -> None:
        demo = self.session.handle(msg)
        if demo is not None:
            await self.broadcast({"type": "accepted", "file": demo.file, "episode": demo.episode, "run": demo.run})
        if msg["type"] != "drive":
            await self.broadcast(self.session.state())

    async def tick(self) -> None:
        """Advance the session one policy period and send every page the new state."""
        before = self.session.phase
        self.session.tick()
        if before == "running":
            await self.broadcast(self.session.state())

    async def _run_clock(self) -> None:
        loop = asyncio.get_running_loop()
        period = self.session.config.policy_period / self.speed
        due = loop.time()
        while True:
            due = max(due + period, loop.time() - period)  # after a stall, catch up at most one tick
            await asyncio.sleep(due - loop.time())
            await self.tick()

    async def _start_clock(self, app: web.Application) -> None:
        self._clock = asyncio.create_task(self._run_clock())

    async def _stop_clock(self, app: web.Application) -> None:
        if self._clock is not None:
            self._clock.cancel()
