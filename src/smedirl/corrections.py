"""DAgger-style corrections: the expert's answers in the states the learner itself reaches.

Expert demonstrations never come near the humans, so a learned reward is unconstrained exactly
where the learner loses its distance. A correction round fixes that with the privileged
expert: the learner drives a demonstration episode; at every `every` seconds while its surface
distance to the nearest human (whichever it is at that moment, `smedirl.metrics.surface_gap`)
is below `near` (the study's `correction_near`; up to its closest approach to any human, at
most `max_takeovers` times), the expert takes over the learner's state (`smedirl.sim.Takeover`)
and drives to the end. Each takeover that succeeds is a demonstration labelled over the
`label_seconds` after the takeover only (the study's `correction_label_seconds`;
`Demo.label_from`, `label_until`): before it the learner drove, and later frames are ordinary
expert behaviour that the first demonstrations already show. The expert is a policy spec, the
study's teacher (`smedirl.demos.TEACHER` unless `StudyConfig.teacher` says otherwise).

A learner that freezes does so after its closest approach, where the first rule never looks:
so the expert also takes over where the learner stands still after it (moved less than 0.1 m
over `stall_seconds`, more than 0.5 m from its goal), once per `stall_seconds`, at most
`max_stall_takeovers` times. A round drives the demonstrations' configurations and, in the
study, random new ones (`StudyConfig.correction_episodes`): on the configurations it was
trained on the learner rarely freezes, so the states that need correcting are elsewhere.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.agents import make_policy
from smedirl.demos import TEACHER, Demo
from smedirl.episodes import Episode
from smedirl.metrics import surface_gap
from smedirl.parallel import LOCAL, Backend, parallel_map
from smedirl.scene import Scene, shared_scene
from smedirl.sim import SimConfig, Takeover, TrajectoryLog, WaypointReplay, run_episode, save_log


@dataclass(frozen=True)
class CorrectionConfig:
    """When the expert takes over, and which of its frames are kept."""

    near: float = 3.5  # m, surface distance below which the learner's states are corrected
    every: float = 0.6  # s between two takeovers of one learner run
    label_seconds: float = 2.0  # s of the expert's continuation kept as demonstration
    runs: int = 3  # learner runs per episode
    max_takeovers: int = 10  # per learner run: the last ones before its closest approach
    stall_seconds: float = 1.0  # after it: stalled when the robot moved < STALL_MOVE in this long
    max_stall_takeovers: int = 4  # per learner run, the first ones after its closest approach


def takeover_times(gap: np.ndarray, dt: float, period: float, cfg: CorrectionConfig) -> list[float]:
    """Takeover times (s, on the policy period) of a learner run with surface distances `gap`
    [S]: every `cfg.every` s from the first step below `cfg.near` up to the closest approach,
    the last `cfg.max_takeovers` of them (a wandering learner can stay near for long)."""
    near = np.flatnonzero(gap < cfg.near)
    if len(near) == 0:
        return []
    first, closest = near[0] * dt, int(np.argmin(gap)) * dt
    times = np.arange(first, closest + 1e-9, cfg.every)
    return sorted({round(np.floor(t / period + 1e-9) * period, 6) for t in times})[-cfg.max_takeovers :]


#: m: a robot that moved less than this over `stall_seconds` stands still.
STALL_MOVE = 0.1
#: m: a robot nearer its goal than this is arriving, not stalled.
ARRIVING = 0.5


def stall_times(
    positions: np.ndarray, goal: np.ndarray, closest: int, dt: float, period: float, cfg: CorrectionConfig
) -> list[float]:
    """Takeover times (s, on the policy period) after step `closest` where the robot (positions
    [S, 2]) stands still away from its `goal`: one per `cfg.stall_seconds`, the first
    `cfg.max_stall_takeovers`."""
    k = int(round(cfg.stall_seconds / dt))
    times: list[float] = []
    last = -np.inf
    for i in range(max(closest, k), len(positions)):
        t = i * dt
        still = np.linalg.norm(positions[i] - positions[i - k]) < STALL_MOVE
        if still and np.linalg.norm(positions[i] - goal) > ARRIVING and t - last >= cfg.stall_seconds - 1e-9:
            times.append(round(np.floor(t / period + 1e-9) * period, 6))
            last = t
            if len(times) >= cfg.max_stall_takeovers:
                break
    return times


def correction_times(log: TrajectoryLog, dt: float, period: float, cfg: CorrectionConfig) -> list[float]:
    """Every takeover time of a learner run: near a human (`takeover_times` on the distance to
    the nearest one) and where it stalls after its closest approach (`stall_times`), in order."""
    gap = surface_gap(log)
    goal = np.asarray(log.meta["episode"]["robot"]["goal"], dtype=float)
    stalls = stall_times(log.robot_position, goal, int(np.argmin(gap)), dt, period, cfg)
    return sorted(set(takeover_times(gap, dt, period, cfg)) | set(stalls))


def _correct_one(job: tuple) -> list[tuple[str, dict]]:
    """Worker: one learner run and its corrections; returns (log path, demo fields) per kept one."""
    scene_source, episode, learner, teacher, seed, run, cfg, config, folder, stem = job
    scene = shared_scene(scene_source)
    policy = make_policy(learner)
    waypoints: list[tuple[float, float]] = []
    log = run_episode(
        scene,
        episode,
        policy,
        config,
        seed=seed,
        run=run,
        watch=lambda _obs, _p, w: waypoints.append((float(w[0]), float(w[1]))),  # copies: a policy may reuse arrays
    )
    kept = []
    for k, t in enumerate(correction_times(log, config.dt, config.policy_period, cfg)):
        fixed = run_episode(
            scene,
            episode,
            WaypointReplay(policy.name, waypoints),
            config,
            seed=seed,
            run=run,
            takeover=Takeover(make_policy(teacher), t),
        )
        if fixed.status != "success":
            continue
        path = Path(folder) / f"{stem}_t{k:02d}.npz"
        save_log(fixed, path)
        kept.append(
            (
                path.name,
                {
                    "episode": episode.id,
                    "run": run,
                    "seed": seed,
                    "policy": f"{teacher}>{fixed.meta['policy']}",
                    "status": fixed.status,
                    "label_from": t,
                    "label_until": t + cfg.label_seconds,
                },
            )
        )
    return kept


def record_corrections(
    scene: Scene,
    episodes: list[Episode],
    learner: str,
    seed: int,
    out: Path,
    cfg: CorrectionConfig = CorrectionConfig(),
    config: SimConfig = SimConfig(),
    workers: int | None = None,
    backend: Backend = LOCAL,
    teacher: str = TEACHER,
) -> list[Demo]:
    """Correct `learner` (a policy spec) with `teacher` (a policy spec) on `cfg.runs` runs of
    each episode (on `backend`); logs go into `out`.

    Runs are numbered from 1000 on, so that they are not the runs the demonstrations came from.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = [
        (scene.source, ep, learner, teacher, seed, 1000 + r, cfg, config, str(out), f"fix_{ep.id}_r{r}")
        for ep in episodes
        for r in range(cfg.runs)
    ]
    return [
        Demo(name, **fields)
        for part in parallel_map(_correct_one, jobs, workers, backend=backend)
        for name, fields in part
    ]
