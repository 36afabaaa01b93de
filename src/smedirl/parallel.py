"""One way to fan work out to worker processes (forkserver: safe after torch has run)."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable
from typing import TypeVar

from tqdm import tqdm

T = TypeVar("T")
R = TypeVar("R")


def parallel_map(
    func: Callable[[T], R], jobs: list[T], workers: int | None = None, desc: str | None = None, chunksize: int = 1
) -> list[R]:
    """func over jobs, in order, in up to `workers` processes (default: one per core).

    One worker runs in this process. With `desc` a progress bar counts finished jobs.
    `func` must be importable by name (a module-level function).
    """
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    bar = tqdm(total=len(jobs), desc=desc, unit="job", disable=desc is None)
    results: list[R] = []
    if workers <= 1:
        for job in jobs:
            results.append(func(job))
            bar.update()
    else:
        with multiprocessing.get_context("forkserver").Pool(workers) as pool:
            for r in pool.imap(func, jobs, chunksize=chunksize):
                results.append(r)
                bar.update()
            pool.close()  # let the workers exit cleanly (the context manager would terminate them)
            pool.join()
    bar.close()
    return results
