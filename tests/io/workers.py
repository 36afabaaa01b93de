"""Job functions for the parallel_map tests: importable by name in worker processes."""

from __future__ import annotations

import threading
import time

from smedirl.errors import InputError, SmedirlError


class Unloadable(SmedirlError):
    """Pickles, but cannot be rebuilt from its pickle (two required arguments, one in args)."""

    def __init__(self, file: str, reason: str):
        super().__init__(f"{file}: {reason}")


class Unpicklable(Exception):
    """Holds a lock: cannot be pickled at all."""

    def __init__(self, message: str):
        super().__init__(message)
        self.lock = threading.Lock()


def square(x: int) -> int:
    """x * x."""
    return x * x


def fail_at_three(job: tuple[int, str]) -> int:
    """The job's number, but job 3 raises the error that the job names (a key of ERRORS)."""
    x, kind = job
    if x == 3:
        raise ERRORS[kind]()
    return x


ERRORS = {
    "smedirl": lambda: SmedirlError("episode.yaml: field 'speed': must be positive"),
    "input": lambda: InputError("episode.yaml", "speed", "must be positive"),
    "unloadable": lambda: Unloadable("episode.yaml", "must be positive"),
    "unpicklable": lambda: Unpicklable("a bug"),
}


def slow(x: int) -> int:
    """x, after a while; says on stdout when it has started."""
    print(f"job {x}", flush=True)
    time.sleep(60)
    return x


def torch_threads(_: int) -> int:
    """How many threads torch computes with in this process."""
    import torch

    return torch.get_num_threads()
