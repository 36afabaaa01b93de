"""Evaluating policies: every (policy, episode, run) in worker processes, then the tables.

Writes into an output folder: `metrics.csv` (one row per run: policy, episode, run and every
metric), `summary.json` (per policy: rates and medians), `summary.md` (the same as a table)
and `logs/<policy>/<episode>_run<k>.npz` (the trajectory logs).
"""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass
from pathlib import Path

from smedirl.agents import make_policy
from smedirl.agents.spec import PolicySpec
from smedirl.episodes import Episode, check_ids, episode_from_dict
from smedirl.errors import InputError
from smedirl.fields import safe_name
from smedirl.io_utils import atomic_write_text, write_csv
from smedirl.metrics import METRIC_NAMES, EpisodeMetrics, episode_metrics, summarize
from smedirl.parallel import parallel_map
from smedirl.report import summary_table
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig, run_episode, save_log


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


_SCENES: dict[str, Scene] = {}


def run_job(job: Job) -> EpisodeMetrics:
    """Simulate one job (in whatever process) and return its metrics."""
    if job.scene not in _SCENES:
        _SCENES[job.scene] = load_scene(job.scene)
    scene = _SCENES[job.scene]
    episode = episode_from_dict(job.episode, "<job>")
    log = run_episode(scene, episode, make_policy(job.policy), SimConfig(**job.config), seed=job.seed, run=job.run)
    if job.log_path:
        save_log(log, job.log_path)
    return episode_metrics(log)


def policy_label(spec: str | PolicySpec) -> str:
    """A policy spec as tables and folders name it (`PolicySpec.label`): a run folder shortened
    to its name ("irl:out/models/s-medirl_s0" -> "irl:s-medirl_s0"), the same as the policy's `name`."""
    return PolicySpec.parse(spec).label


def log_path(out: Path, policy: str, episode_id: str, run: int) -> Path:
    """Where `evaluate` writes the log of one run."""
    return Path(out) / "logs" / safe_name(policy_label(policy)) / f"{safe_name(episode_id)}_run{run}.npz"


def evaluate(
    scene: Scene,
    episodes: list[Episode],
    policies: list[str],
    runs: int,
    seed: int,
    out: Path,
    config: SimConfig = SimConfig(),
    workers: int | None = None,
    progress: bool = True,
) -> list[EpisodeMetrics]:
    """Run every (policy, episode, run), write the tables and logs into `out`."""
    for spec in policies:  # fail fast on an unknown policy, before any worker starts
        make_policy(spec)
    labels = [policy_label(p) for p in policies]
    if len({safe_name(label).lower() for label in labels}) != len(labels):
        raise InputError(None, "policy", f"two policies share a name or a log folder: {labels}")
    check_ids([ep.id for ep in episodes])  # one log file per (episode, run)
    jobs = []
    for spec in policies:
        log_path(out, spec, "x", 0).parent.mkdir(parents=True, exist_ok=True)
        jobs += [
            Job(
                scene.source,
                ep.to_dict(),
                spec,
                run,
                seed,
                dataclasses.asdict(config),
                str(log_path(out, spec, ep.id, run)),
            )
            for ep in episodes
            for run in range(runs)
        ]
    chunk = max(1, len(jobs) // (8 * (workers or os.cpu_count() or 1)))
    results = parallel_map(run_job, jobs, workers, "simulating" if progress else None, chunk)
    write_tables(results, out)
    return results


def write_tables(results: list[EpisodeMetrics], out: Path) -> None:
    """Write metrics.csv, summary.json and summary.md."""
    write_csv(out / "metrics.csv", [m.row() for m in results], METRIC_NAMES)
    summary = summarize(results)
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    atomic_write_text(out / "summary.md", summary_table(summary))
