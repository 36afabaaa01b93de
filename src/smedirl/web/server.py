"""The web server both pages share: routes, safety checks, JSON messages and the run loop.

Safety: the server binds 127.0.0.1 unless told otherwise; every request must name the bound
host and port in its Host header (no DNS rebinding; a server told to listen on every address
answers any Host), and a websocket must come from a page of that same origin. Only the package's own static files are served, by name from a fixed list:
no path from a request ever reaches the file system. A websocket message larger than
`MAX_MESSAGE` bytes, not JSON, not an object or of an unknown type gets an error message back;
the connection and the server go on.
"""

from __future__ import annotations

import asyncio
import json
import signal
import threading
from collections.abc import Awaitable, Callable
from importlib import resources
from typing import Any

from aiohttp import WSMsgType, web

from smedirl.errors import InputError, SmedirlError

#: Largest websocket message (bytes) a page may send; aiohttp closes a connection at 16x this.
MAX_MESSAGE = 4096
#: Static files a page may load, by name.
STATIC = ("common.js", "style.css", "teleop.html", "teleop.js", "viewer.html", "viewer.js")
#: Host names a server on a loopback address also answers to.
LOOPBACK = {"127.0.0.1", "localhost", "::1", "[::1]"}
#: Addresses that listen on every interface: any Host header is answered (no DNS-rebinding check).
WILDCARD = {"0.0.0.0", "::", ""}

Handler = Callable[[dict, web.WebSocketResponse], Awaitable[None]]


class MessageError(ValueError):
    """A websocket message the server cannot act on; its text goes back to the page."""


def static_text(name: str) -> str:
    """One of the package's static files (`STATIC`)."""
    return resources.files("smedirl.web").joinpath("static", name).read_text(encoding="utf-8")


def decode(data: Any, kinds: dict[str, tuple[str, ...]]) -> dict:
    """A text message as a dict with a known `type` and the fields that type needs (numbers
    finite); `kinds` maps each type to its numeric fields. Else a MessageError saying why."""
    if not isinstance(data, str):
        raise MessageError("messages must be JSON text")
    if len(data.encode()) > MAX_MESSAGE:
        raise MessageError(f"message larger than {MAX_MESSAGE} bytes")
    try:
        msg = json.loads(data, parse_constant=lambda c: float("nan"))
    except (json.JSONDecodeError, RecursionError):
        raise MessageError("not valid JSON") from None
    if not isinstance(msg, dict) or msg.get("type") not in kinds:
        raise MessageError(f"expected an object whose type is one of {sorted(kinds)}")
    for name in kinds[msg["type"]]:
        value = msg.get(name)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not abs(value) < 1e9:
            raise MessageError(f"{msg['type']}: field {name!r} must be a finite number")
    return msg


class Server:
    """An aiohttp application bound to one host and port, with the shared checks."""

    def __init__(self, host: str = "127.0.0.1", port: int = 0):
        self.host, self.port = host, port
        self.app = web.Application(middlewares=[self._check_host], client_max_size=MAX_MESSAGE)
        self.app.router.add_get("/static/{name}", self._static)
        self.runner: web.AppRunner | None = None
        self.sockets: set[web.WebSocketResponse] = set()

    @property
    def url(self) -> str:
        """The page's address (valid once started)."""
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"

    def page(self, path: str, name: str) -> None:
        """Serve the static page `name` at `path`."""

        async def handler(request: web.Request) -> web.Response:
            return web.Response(text=static_text(name), content_type="text/html")

        self.app.router.add_get(path, handler)

    def json(self, path: str, produce: Callable[[web.Request], Any]) -> None:
        """Serve `produce(request)` as JSON at `path` (a KeyError from it: 404, an error of
        smedirl's: 422 with its message)."""

        async def handler(request: web.Request) -> web.Response:
            try:
                body = produce(request)
            except KeyError:
                raise web.HTTPNotFound() from None
            except SmedirlError as err:
                raise web.HTTPUnprocessableEntity(text=str(err)) from None
            return web.Response(text=json.dumps(body, allow_nan=False), content_type="application/json")

        self.app.router.add_get(path, handler)

    def websocket(self, path: str, kinds: dict[str, tuple[str, ...]], handle: Handler, hello: Handler) -> None:
        """A websocket at `path`: `hello` on connect, `handle` for each valid message (see
        `decode`); a MessageError from either goes back as {"type": "error", "message"}."""

        async def handler(request: web.Request) -> web.WebSocketResponse:
            if not self._same_origin(request):
                raise web.HTTPForbidden(text="websocket from another origin")
            ws = web.WebSocketResponse(max_msg_size=16 * MAX_MESSAGE, heartbeat=30)
            await ws.prepare(request)
            self.sockets.add(ws)
            try:
                await hello({}, ws)
                async for msg in ws:
                    if msg.type == WSMsgType.ERROR:
                        break
                    try:
                        await handle(decode(msg.data, kinds), ws)
                    except MessageError as err:
                        await ws.send_json({"type": "error", "message": str(err)})
            finally:
                self.sockets.discard(ws)
            return ws

        self.app.router.add_get(path, handler)

    async def broadcast(self, message: dict) -> None:
        """Send `message` to every open websocket (one that fails is dropped)."""
        text = json.dumps(message, allow_nan=False)
        for ws in list(self.sockets):
            try:
                await ws.send_str(text)
            except (ConnectionError, RuntimeError):
                self.sockets.discard(ws)

    def _names(self) -> set[str] | None:
        """The Host headers this server answers to; None when it listens on every address."""
        if self.host in WILDCARD:
            return None
        host = f"[{self.host}]" if ":" in self.host else self.host
        names = {f"{host}:{self.port}"}
        if self.host in LOOPBACK:
            names |= {f"{n}:{self.port}" for n in LOOPBACK}
        return names

    def _same_origin(self, request: web.Request) -> bool:
        """Whether a websocket request comes from a page this server served (same host:port)."""
        origin = request.headers.get("Origin")
        return origin is not None and origin == f"http://{request.headers.get('Host')}"

    @web.middleware
    async def _check_host(self, request: web.Request, handler):
        names = self._names()
        if names is not None and request.headers.get("Host") not in names:
            raise web.HTTPMisdirectedRequest(text="unknown Host")
        return await handler(request)

    async def _static(self, request: web.Request) -> web.Response:
        name = request.match_info["name"]
        if name not in STATIC:
            raise web.HTTPNotFound()
        kind = {"js": "text/javascript", "css": "text/css", "html": "text/html"}[name.rsplit(".", 1)[1]]
        return web.Response(text=static_text(name), content_type=kind)

    async def start(self) -> None:
        """Bind and start serving; `port` 0 becomes the port the system chose."""
        self.runner = web.AppRunner(self.app, handle_signals=False, access_log=None)
        await self.runner.setup()
        await web.TCPSite(self.runner, self.host, self.port).start()
        self.port = int(self.runner.addresses[0][1])

    async def stop(self) -> None:
        """Close every websocket and stop serving."""
        for ws in list(self.sockets):
            await ws.close()
        if self.runner is not None:
            await self.runner.cleanup()


async def serve(server: Server, tool: str, stop: asyncio.Event | None = None) -> int:
    """Start `server` and print its address, then serve until `stop` is set or, in the main
    thread, SIGINT / SIGTERM arrives; returns the signal's number, or 0. A host or port it
    cannot listen on is an InputError."""
    loop = asyncio.get_running_loop()
    stop = stop or asyncio.Event()
    caught = {"signum": 0}
    signals = (signal.SIGINT, signal.SIGTERM) if threading.current_thread() is threading.main_thread() else ()
    for sig in signals:

        def on_signal(sig: int = sig) -> None:
            caught["signum"] = sig
            stop.set()

        loop.add_signal_handler(sig, on_signal)
    try:
        try:
            await server.start()
        except OSError as err:
            raise InputError(
                None, "--host/--port", f"cannot listen on {server.host}:{server.port} ({err.strerror})"
            ) from None
        print(f"smedirl {tool}: open {server.url} (Ctrl-C to stop)", flush=True)
        await stop.wait()
    finally:
        for sig in signals:
            loop.remove_signal_handler(sig)
        await server.stop()
    return caught["signum"]


class ServerThread:
    """A server serving in a thread of its own (for tests and scripts) until `close`."""

    def __init__(self, server: Server, timeout: float = 20.0):
        self.server = server
        self.loop = asyncio.new_event_loop()
        self.stop = asyncio.Event()
        self._bound = threading.Event()
        self.thread = threading.Thread(target=self._main, daemon=True)
        self.thread.start()
        if not self._bound.wait(timeout):
            raise RuntimeError("the server did not start")

    def _main(self) -> None:
        asyncio.set_event_loop(self.loop)

        async def run() -> None:
            watcher = asyncio.create_task(self._watch())
            try:
                await serve(self.server, "server", self.stop)
            finally:
                watcher.cancel()

        self.loop.run_until_complete(run())

    async def _watch(self) -> None:
        while not self.server.port:
            await asyncio.sleep(0.01)
        self._bound.set()

    @property
    def url(self) -> str:
        """The page's address."""
        return self.server.url

    def close(self) -> None:
        """Stop serving and wait for the thread."""
        self.loop.call_soon_threadsafe(self.stop.set)
        self.thread.join(20)
