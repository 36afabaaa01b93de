"""The replay server: the page, the list of runs, each run's log and scene, its reward maps."""

from __future__ import annotations

from aiohttp import web

from smedirl.dataset import log_scene
from smedirl.scene import Scene
from smedirl.web.payload import log_payload, scene_payload
from smedirl.web.replay import Run, plan_payload, reward_payload
from smedirl.web.server import Server


class ViewerServer(Server):
    """`Server` with the viewer page and its read-only JSON routes (runs by index only)."""

    def __init__(self, runs: list[Run], title: str, host: str = "127.0.0.1", port: int = 0):
        super().__init__(host, port)
        self.runs, self.title = runs, title
        self._scenes: dict[tuple[str, str], Scene] = {}
        self.page("/", "viewer.html")
        self.json("/api/runs", lambda request: {"title": title, "runs": [r.summary(i) for i, r in enumerate(runs)]})
        self.json("/api/run/{index:[0-9]{1,6}}", self._run)
        self.json("/api/run/{index:[0-9]{1,6}}/reward/{k:[0-9]{1,7}}", self._reward)

    def _get(self, request: web.Request) -> Run:
        index = int(request.match_info["index"])
        if index >= len(self.runs):
            raise KeyError(index)
        return self.runs[index]

    def _scene(self, run: Run) -> Scene:
        meta = run.log.meta["scene"]
        key = (str(meta.get("name")), str(meta.get("source")))
        if key not in self._scenes:
            self._scenes[key] = log_scene(run.log)
        return self._scenes[key]

    def _run(self, request: web.Request) -> dict:
        run = self._get(request)
        return log_payload(run.log) | {
            "name": run.name,
            "metrics": run.metrics,
            "scene": scene_payload(self._scene(run)),
            "plans": plan_payload(run.log),
        }

    def _reward(self, request: web.Request) -> dict:
        return reward_payload(self._get(request).log, int(request.match_info["k"]))
