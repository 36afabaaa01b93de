"""One way to fan work out: a forkserver process pool (safe after torch has run) or Ray tasks.

`parallel_map` is the only place jobs leave the calling process. `Backend` says where they go:
`local` (the default) is a process pool on this machine; `ray` runs the same jobs as Ray tasks
on an existing cluster (`address`) or on a local Ray started for them. Jobs are self-contained
and seeded, so both give the same results bit for bit. Ray is imported only when asked for.
"""

from __future__ import annotations

import functools
import logging
import multiprocessing
import os
import pickle
import signal
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from tqdm import tqdm

from smedirl.errors import InputError, SmedirlError

T = TypeVar("T")
R = TypeVar("R")

BACKENDS = ("local", "ray")


@dataclass(frozen=True)
class Backend:
    """Where `parallel_map` runs jobs: "local" processes, or "ray" tasks on the cluster at
    `address` (None: a local Ray with one CPU per worker)."""

    kind: str = "local"
    address: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in BACKENDS:
            raise InputError(None, "--backend", f"must be one of {', '.join(BACKENDS)}, not {self.kind!r}")
        if self.address is not None and self.kind != "ray":
            raise InputError(None, "--ray-address", "needs --backend ray")


LOCAL = Backend()


def parallel_map(
    func: Callable[[T], R],
    jobs: list[T],
    workers: int | None = None,
    desc: str | None = None,
    chunksize: int = 1,
    backend: Backend = LOCAL,
) -> list[R]:
    """func over jobs, in order, in up to `workers` processes (default: one per core) or, with a
    Ray backend, as Ray tasks (at most `workers` at a time when given; up to `chunksize` jobs
    each, fewer where that leaves a cluster's CPUs idle).

    With one local worker the jobs run in this process. With `desc` a progress bar counts
    finished jobs. `func` must be importable by name (a module-level function). The first error
    a job raises is raised here (a `SmedirlError` with its message intact, whether or not it
    survives pickling); on it, or on an interrupt, the remaining jobs are stopped at once.
    """
    results: list[R] = []
    with tqdm(total=len(jobs), desc=desc, unit="job", disable=desc is None) as bar:
        if backend.kind == "ray" and jobs:
            return _ray_map(func, jobs, workers, chunksize, backend, bar)
        workers = min(len(jobs), workers or os.cpu_count() or 1)
        if workers <= 1:
            for job in jobs:
                results.append(func(job))
                bar.update()
            return results
        context = multiprocessing.get_context("forkserver")
        with context.Pool(workers, initializer=_start_worker) as pool:  # on leaving: terminate
            for r in pool.imap(functools.partial(_call_portably, func), jobs, chunksize=chunksize):
                results.append(r)
                bar.update()
            pool.close()  # let the workers exit cleanly
            pool.join()
    return results


def import_ray() -> Any:
    """The `ray` module, or one clear error saying how to install it."""
    try:
        import ray
    except ImportError:
        raise InputError(None, "--backend", "ray is not installed: install smedirl[ray]") from None
    return ray


def start_ray(backend: Backend, workers: int | None) -> Any:
    """Connect to the backend's Ray cluster (or start a local one with `workers` CPUs, default
    the cores) unless this process is connected already; returns the `ray` module."""
    ray = import_ray()
    if not ray.is_initialized():
        if backend.address:
            ray.init(address=backend.address, logging_level=logging.WARNING)
        else:
            cpus = workers or os.cpu_count() or 1
            ray.init(address="local", num_cpus=cpus, include_dashboard=False, logging_level=logging.WARNING)
    return ray


def _ray_map(
    func: Callable[[T], R], jobs: list[T], workers: int | None, chunksize: int, backend: Backend, bar: tqdm
) -> list[R]:
    """parallel_map's Ray half: chunks of jobs as tasks, results collected in order."""
    ray = start_ray(backend, workers)
    task = ray.remote(num_cpus=1, max_retries=0)(_run_chunk)
    cpus = int(ray.cluster_resources().get("CPU", 1))
    size = max(1, min(chunksize, len(jobs) // (4 * cpus)))  # a chunk per core at least 4 times over
    chunks = [jobs[i : i + size] for i in range(0, len(jobs), size)]
    limit = workers or len(chunks)
    submitted = 0
    pending: dict[Any, int] = {}  # task -> its chunk's index
    outcomes: dict[int, list[tuple[bool, Any]]] = {}
    try:
        while len(outcomes) < len(chunks):
            while submitted < len(chunks) and len(pending) < limit:
                pending[task.remote(func, chunks[submitted])] = submitted
                submitted += 1
            ready, _ = ray.wait(list(pending), num_returns=1)
            index = pending.pop(ready[0])
            outcomes[index] = ray.get(ready[0])
            for ok, value in outcomes[index]:
                if not ok:
                    raise value
            bar.update(len(chunks[index]))
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
    return [value for i in range(len(chunks)) for _, value in outcomes[i]]


def _run_chunk(func: Callable[[T], R], chunk: list[T]) -> list[tuple[bool, Any]]:
    """In a Ray task: (True, result) per job, or, from the first failing job on, (False, its
    error made portable) as its last entry; the error travels as a value, so that the caller
    raises it as the local pool would (not wrapped in Ray's task error)."""
    out: list[tuple[bool, Any]] = []
    for job in chunk:
        try:
            out.append((True, _call_portably(func, job)))
        except Exception as err:
            out.append((False, err))
            break
    return out


def _start_worker() -> None:
    """In a worker: leave Ctrl-C to the parent, which terminates the pool, and compute on one
    thread (the workers are the parallelism; more threads each would oversubscribe the cores,
    which on shared cores is many times slower). Ray gives its tasks one thread the same way."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ["OMP_NUM_THREADS"] = "1"  # read by torch when a job first imports it
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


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
