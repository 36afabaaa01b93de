"""Browser pages served by a small local web server (aiohttp, plain JavaScript + canvas).

- `smedirl teleop`: a person drives the robot (keys, gamepad or clicked waypoints) while the
  simulator runs server-side; each accepted episode becomes a demonstration (`teleop`).
- `smedirl view DIR`: a replay page for simulate/evaluate folders, demo folders and logs
  (`viewer`).

aiohttp is the optional `web` extra; `require_aiohttp` names it when it is missing.
"""

from __future__ import annotations

from smedirl.errors import SmedirlError


def require_aiohttp() -> None:
    """Raise one clear error when the `web` extra (aiohttp) is not installed."""
    try:
        import aiohttp  # noqa: F401
    except ImportError:
        raise SmedirlError("the web pages need aiohttp: install smedirl[web]") from None
