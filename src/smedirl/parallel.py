"""One way to fan work out to worker processes (forkserver: safe after torch has run)."""

from __future__ import annotations

import functools
import multiprocessing
import os
import pickle
import signal
from collections.abc import Callable
from typing import TypeVar

from tqdm import tqdm

from smedirl.errors import SmedirlError

T = TypeVar("T")
R = TypeVar("R")


def parallel_map(
    func: Callable[[T], R], jobs: list[T], workers: int | None = None, desc: str | None = None, chunksize: int = 1
) -> list[R]:
    """func over jobs, in order, in up to `workers` processes (default: one per core).

    With one worker the jobs run in this process. With `desc` a progress bar counts finished
    jobs. `func` must be importable by name (a module-level function). The first error a job
    raises is raised here (a `SmedirlError` with its message intact, whether or not it survives
    pickling); on it, or on an interrupt, the workers are terminated at once.
    """
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    results: list[R] = []
    with tqdm(total=len(jobs), desc=desc, unit="job", disable=desc is None) as bar:
        if workers <= 1:
            for job in jobs:
                results.append(func(job))
                bar.update()
            return results
        context = multiprocessing.get_context("forkserver")
        with context.Pool(workers, initializer=_ignore_interrupts) as pool:  # on leaving: terminate
            for r in pool.imap(functools.partial(_call_portably, func), jobs, chunksize=chunksize):
                results.append(r)
                bar.update()
            pool.close()  # let the workers exit cleanly
            pool.join()
    return results


def _ignore_interrupts() -> None:
    """In a worker: leave Ctrl-C to the parent, which terminates the pool."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _call_portably(func: Callable[[T], R], job: T) -> R:
    """func(job) in a worker, its exception replaced by one that survives the way back to the
    parent if it would not (a failed unpickling there leaves the pool waiting forever)."""
    try:
        return func(job)
    except Exception as err:
        try:
            pickle.loads(pickle.dumps(err))
        except Exception:
            if isinstance(err, SmedirlError):
                raise SmedirlError(str(err)) from err
            raise RuntimeError(f"{type(err).__qualname__} in a worker process: {err}") from err
        raise
