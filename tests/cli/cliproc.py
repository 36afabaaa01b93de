"""Running `smedirl` in a child process, as the console script does, and waiting on it."""

from __future__ import annotations

import subprocess
import sys
import time

#: Runs `smedirl ARGS...` as the console script does.
CLI = [sys.executable, "-c", "import sys; from smedirl.cli import main; sys.exit(main(sys.argv[1:]))"]


def start_cli(*args: str, group: bool = False) -> subprocess.Popen:
    """`smedirl ARGS` in a child process (in its own process group with `group`)."""
    return subprocess.Popen(
        [*CLI, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=group
    )


def wait_for(condition, proc: subprocess.Popen, timeout: float = 120.0) -> None:
    """Poll until `condition()` holds; fails if `proc` ends first or time runs out."""
    end = time.monotonic() + timeout
    while not condition():
        assert proc.poll() is None, f"ended first: {proc.communicate()}"
        assert time.monotonic() < end, "timed out"
        time.sleep(0.02)
