"""Evaluating policies: every (policy, episode, run) in worker processes, then the tables.

A policy is a spec (it travels to the workers as text) or a policy object, whose runs stay in
this process (the same object, reset before each run): an object need not be picklable.

Writes into an output folder: `metrics.csv` (one row per run: policy, episode, run and every
metric), `humans.csv` (one row per human of each run: policy, episode, run, human and its own
metrics, `smedirl.metrics.HumanMetrics`), `summary.json` (per policy: rates and medians),
`summary.md` (the same as a table) and `logs/<policy>/<episode>_run<k>.npz` (the trajectory
logs).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from smedirl.agents import make_policy
from smedirl.agents.registry import as_policy, policy_name
from smedirl.agents.spec import PolicySpec
from smedirl.episodes import Episode, check_ids, episode_from_dict
from smedirl.errors import InputError
from smedirl.fields import is_file, read_text, safe_name
from smedirl.io_utils import atomic_write_text, write_csv
from smedirl.metrics import (
    HUMAN_METRIC_NAMES,
    METRIC_NAMES,
    EpisodeMetrics,
    HumanMetrics,
    episode_metrics,
    human_metrics,
    summarize,
)
from smedirl.parallel import LOCAL, Backend, parallel_map
from smedirl.report import motion_table, summary_table
from smedirl.scene import Scene, shared_scene
from smedirl.sim import Policy, SimConfig, run_episode, save_log


@dataclass(frozen=True)
class Job:
    """One run to simulate; plain data so that it travels to a worker process."""

    scene: str  # scene file path
    episode: dict  # Episode.to_dict()
    policy: str  # policy spec, see smedirl.agents.make_policy
    run: int
    seed: int
    config: dict  # SimConfig fields
    log_path: str | None  # where to save the trajectory log, or None


def run_job(job: Job, policy: Policy | None = None) -> tuple[EpisodeMetrics, list[HumanMetrics]]:
    """Simulate one job (in whatever process) and return its metrics and its humans'; `policy`,
    when given, drives instead of a fresh policy from the job's spec."""
    scene = shared_scene(job.scene)
    episode = episode_from_dict(job.episode, "<job>")
    driver = make_policy(job.policy) if policy is None else policy
    log = run_episode(scene, episode, driver, SimConfig(**job.config), seed=job.seed, run=job.run)
    if job.log_path:
        save_log(log, job.log_path)
    return episode_metrics(log, scene), human_metrics(log, scene)


def policy_label(spec: str | PolicySpec | Policy) -> str:
    """A policy spec as tables and folders name it (`PolicySpec.label`): a run folder shortened
    to its name ("irl:out/models/s-medirl_s0" -> "irl:s-medirl_s0"), the same as the policy's
    `name`; a policy object by its `name`."""
    return policy_name(spec)


def log_path(out: Path, policy: str | PolicySpec | Policy, episode_id: str, run: int) -> Path:
    """Where `evaluate` writes the log of one run."""
    return Path(out) / "logs" / safe_name(policy_label(policy)) / f"{safe_name(episode_id)}_run{run}.npz"


def evaluate(
    scene: Scene,
    episodes: list[Episode],
    policies: Sequence[str | PolicySpec | Policy],
    runs: int,
    seed: int,
    out: Path,
    config: SimConfig = SimConfig(),
    workers: int | None = None,
    progress: bool = True,
    backend: Backend = LOCAL,
) -> list[EpisodeMetrics]:
    """Run every (policy, episode, run) (on `backend`), write the tables and logs into `out`.

    Policies are specs or policy objects (see the module docstring); results come in the order
    of `policies`, then episodes, then runs.
    """
    for spec in policies:  # fail fast on an unknown policy, before any worker starts
        as_policy(spec)
    objects = [None if isinstance(p, (str, PolicySpec)) else p for p in policies]
    labels = [policy_label(p) for p in policies]
    if len({safe_name(label).lower() for label in labels}) != len(labels):
        raise InputError(None, "policy", f"two policies share a name or a log folder: {labels}")
    check_ids([ep.id for ep in episodes])  # one log file per (episode, run)
    jobs, drivers = [], []
    for spec, label, obj in zip(policies, labels, objects):
        log_path(out, spec, "x", 0).parent.mkdir(parents=True, exist_ok=True)
        drivers += [obj] * (len(episodes) * runs)
        jobs += [
            Job(
                scene.source,
                ep.to_dict(),
                label if obj is not None else str(spec),
                run,
                seed,
                dataclasses.asdict(config),
                str(log_path(out, spec, ep.id, run)),
            )
            for ep in episodes
            for run in range(runs)
        ]
    chunk = max(1, len(jobs) // (8 * (workers or os.cpu_count() or 1)))
    remote = [job for job, obj in zip(jobs, drivers) if obj is None]
    done = iter(parallel_map(run_job, remote, workers, "simulating" if progress else None, chunk, backend))
    results = [next(done) if obj is None else run_job(job, obj) for job, obj in zip(jobs, drivers)]
    metrics = [m for m, _ in results]
    write_tables(metrics, [h for _, humans in results for h in humans], out)
    return metrics


def write_tables(results: list[EpisodeMetrics], humans: list[HumanMetrics], out: Path) -> None:
    """Write metrics.csv, humans.csv (the rows of `humans`), summary.json and summary.md."""
    write_csv(out / "metrics.csv", [m.row() for m in results], METRIC_NAMES)
    write_csv(out / "humans.csv", [h.row() for h in humans], HUMAN_METRIC_NAMES)
    summary = summarize(results)
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    atomic_write_text(out / "summary.md", summary_table(summary) + "\n" + motion_table(summary))


def read_metrics(folder: str | Path) -> list[EpisodeMetrics]:
    """The per-run metrics that `evaluate` wrote into `folder` (its metrics.csv), typed again."""
    path = Path(folder) / "metrics.csv"
    if not is_file(path):
        raise InputError(path, None, "no metrics here: not an evaluation folder")
    rows = list(csv.DictReader(io.StringIO(read_text(path), newline="")))
    kinds = {f.name: str(f.type) for f in dataclasses.fields(EpisodeMetrics)}
    out = []
    for k, row in enumerate(rows):
        if set(row) != set(kinds):
            raise InputError(path, None, f"row {k + 2}: expected the columns {METRIC_NAMES}")
        try:
            out.append(EpisodeMetrics(**{name: _typed(kinds[name], row[name]) for name in METRIC_NAMES}))
        except ValueError as err:
            raise InputError(path, None, f"row {k + 2}: {err}") from None
    return out


def _typed(kind: str, text: str) -> Any:
    """A metrics.csv cell as its field's type (the annotation's text: "str", "int", "bool", "float")."""
    if kind == "bool":
        if text not in ("True", "False"):
            raise ValueError(f"expected True or False, got {text!r}")
        return text == "True"
    return {"int": int, "float": float, "str": str}[kind](text)
