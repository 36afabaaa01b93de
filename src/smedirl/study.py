"""The whole experiment as library functions: demos -> dataset -> training -> selection -> test.

`run_study` is what `smedirl reproduce` calls. Learned methods are trained with several seeds
(the spread is reported, never only the best), then corrected `corrections` times: the expert
takes over each model's own runs near the human and the model is trained again on its
demonstrations plus these corrections (`correction_round`). Each seed's checkpoint is selected on the `val`
episodes, never on `test`: the candidates are the final epoch and the epoch with the best stay
accuracy on held-out demo frames; the one with more polite successes on `val` wins (runs that
reach the goal without contact, min surface distance >= 0.10 m; ties: the higher success,
then the better stay accuracy). Only then is the `test` suite run, once. Learned models are
deployed as `irl_spec` says: a seeded sampled plan of `plan_horizon` steps by default.
"""

from __future__ import annotations

import csv
import shutil
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from smedirl.corrections import record_corrections
from smedirl.dataset import DatasetOptions, build_dataset
from smedirl.demos import demo_episodes, read_demos, record_demos, write_manifest
from smedirl.episodes import Episode, load_suite
from smedirl.evaluation import evaluate, policy_label
from smedirl.metrics import EpisodeMetrics
from smedirl.parallel import parallel_map
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig

BASELINES = ("orca", "orca-backoff", "expert")


@dataclass(frozen=True)
class StudyConfig:
    """Every choice of the study; the defaults are `smedirl reproduce`'s."""

    seed: int = 0
    demos: int = 15  # expert demonstrations (the paper's 15)
    demo_episodes: str = "train"  # suite the demos come from, or "random"
    features: str = "social"  # the paper's channels plus the human's future (tuned on val)
    methods: tuple[str, ...] = ("medirl", "s-medirl")
    train_seeds: tuple[int, ...] = (0, 1, 2)
    epochs: int = 8
    stop_threshold: float = 1.0  # s; the expert's waits last 1-2 s, the paper's 3 s finds none
    extrapolate_radius: float = 15.0  # IRL window cells (1.5 m; the paper's 0.5 m is 5); tuned on val
    extrapolate_clearance: float = 10.5  # cells (1.05 m) kept from the human's path; 0: the paper's,
    #   human-blind (tuned on val)
    episodes: str = "test"
    runs: int = 5
    val_episodes: str = "val"
    val_runs: int = 1
    plan_horizon: int = 20  # planning steps at deployment (training windows are 10); tuned on val
    sample_plan: bool = True  # deploy with a seeded sampled plan (irl-sample), not the most likely
    #   one (irl): the most likely plan freezes at reward maxima; tuned on val
    corrections: int = 1  # DAgger-style correction rounds after the first training
    #   (smedirl.corrections; tuned on val)
    baselines: tuple[str, ...] = BASELINES
    workers: int | None = None


def model_name(method: str, seed: int) -> str:
    """Folder (and policy) name of a trained model, e.g. "s-medirl_s0"."""
    return f"{method}_s{seed}"


def irl_spec(model: Path, cfg: StudyConfig) -> str:
    """The policy spec of a selected model, deployed with the study's planner and horizon."""
    return f"irl{'-sample' if cfg.sample_plan else ''}:{model}?horizon={cfg.plan_horizon}"


def _train_job(job: tuple[str, str, dict]) -> str:
    """Train one run in a worker process (one torch thread); returns the run folder."""
    import torch

    from smedirl.irl.data import read_dataset
    from smedirl.irl.trainer import TrainConfig, Trainer

    torch.set_num_threads(1)
    data, run_dir, overrides = job
    dataset = read_dataset(data)
    config = TrainConfig.from_dict(overrides | {"net": overrides.get("net", {}) |
                                                {"in_channels": dataset.samples.features.shape[1]}})
    Trainer(dataset, config, run_dir, progress=False).fit()
    return run_dir


def model_runs(cfg: StudyConfig) -> dict[str, tuple[str, int]]:
    """Every trained model of the study: name -> (method, training seed)."""
    return {model_name(m, k): (m, k) for m in cfg.methods for k in cfg.train_seeds}


def train_models(data: dict[str, Path], runs_dir: Path, cfg: StudyConfig) -> dict[str, Path]:
    """Train every model on its dataset (name -> dataset folder) in parallel worker processes;
    returns name -> run folder."""
    jobs = []
    for name, (method, seed) in model_runs(cfg).items():
        overrides = {"method": method, "seed": seed, "epochs": cfg.epochs,
                     "stop_threshold": cfg.stop_threshold, "extrapolate_radius": cfg.extrapolate_radius,
                     "extrapolate_clearance": cfg.extrapolate_clearance}
        jobs.append((str(data[name]), str(runs_dir / name), overrides))
    done = parallel_map(_train_job, jobs, cfg.workers)
    return dict(zip(model_runs(cfg), map(Path, done)))


def correction_round(scene: Scene, episodes: list[Episode], runs: dict[str, Path],
                     demos: dict[str, Path], out: Path, cfg: StudyConfig) -> tuple[dict[str, Path], dict]:
    """One DAgger round (`smedirl.corrections`): the expert corrects each model's final epoch,
    deployed as the study deploys it, on `episodes`; the model's demonstrations plus these
    corrections form its new demo folder and dataset, and it is trained again from scratch.

    Returns the new runs and demo folders (name -> folder)."""
    new_demos, data = {}, {}
    for name, run in runs.items():
        folder = out / "demos" / name
        shutil.copytree(demos[name], folder)
        fixes = record_corrections(scene, episodes, irl_spec(run, cfg), cfg.seed, folder,
                                   workers=cfg.workers)
        write_manifest(folder, scene, [d for d, _ in read_demos(demos[name])] + fixes)
        build_dataset(folder, out / "data" / name, DatasetOptions(features=cfg.features))
        new_demos[name], data[name] = folder, out / "data" / name
    return train_models(data, out / "runs", cfg), new_demos


def _candidates(run: Path) -> list[tuple[Path, float]]:
    """(checkpoint, held-out stay accuracy) of the final epoch and of the best-stay epoch."""
    rows = {int(r["epoch"]): float(r["val_stay_accuracy"]) for r in csv.DictReader(open(run / "metrics.csv"))}
    best = max(rows, key=lambda e: (rows[e], e))
    return [(run / "epochs" / f"epoch_{e:03d}", rows[e]) for e in dict.fromkeys([max(rows), best])]


def select_models(scene: Scene, runs: dict[str, Path], models_dir: Path, out: Path,
                  cfg: StudyConfig) -> tuple[dict[str, Path], list[dict]]:
    """Pick each run's checkpoint on `val` (see the module docstring); copy it to models_dir."""
    val = load_suite(cfg.val_episodes, scene)
    candidates = []  # (model name, epoch checkpoint, stay accuracy, its staged copy, policy spec)
    for name, run in runs.items():
        for ckpt, stay in _candidates(run):
            tmp = models_dir / ".candidates" / f"{name}@{ckpt.name}"
            shutil.copytree(ckpt, tmp)
            candidates.append((name, ckpt, stay, tmp, irl_spec(tmp, cfg)))
    metrics = evaluate(scene, val, [c[4] for c in candidates], cfg.val_runs, cfg.seed, out,
                       SimConfig(), cfg.workers, progress=True)
    table, chosen = [], {}
    for name in runs:
        rows = []
        for model, ckpt, stay, tmp, spec in candidates:
            if model != name:
                continue
            ms = [m for m in metrics if m.policy == policy_label(spec)]
            rows.append({"model": name, "checkpoint": ckpt.name,
                         "val_polite": sum(m.success and not m.contact for m in ms) / max(1, len(ms)),
                         "val_success": sum(m.success for m in ms) / max(1, len(ms)),
                         "val_contact": sum(m.contact for m in ms) / max(1, len(ms)),
                         "val_stay_accuracy": stay, "staged": tmp})
        best = max(rows, key=lambda r: (r["val_polite"], r["val_success"], r["val_stay_accuracy"]))
        best["selected"] = True
        shutil.move(best["staged"], models_dir / name)
        chosen[name] = models_dir / name
        table += [{k: v for k, v in r.items() if k != "staged"} for r in rows]
    shutil.rmtree(models_dir / ".candidates")
    return chosen, table


def run_study(out: Path, cfg: StudyConfig = StudyConfig(),
              say: Callable[[str], None] = print) -> dict:
    """Run every stage into `out`.

    Returns {"timings", "selection", "metrics", "models", "policies", "scene", "episodes"}
    (the last: the reported suite).
    """
    timings: dict[str, float] = {}

    def stage(name: str, t0: float) -> None:
        timings[name] = time.perf_counter() - t0
        say(f"[reproduce] {name}: {timings[name]:.1f} s")

    scene = load_scene("doorway")
    t0 = time.perf_counter()
    demo_eps = demo_episodes(scene, cfg.demo_episodes, cfg.demos, cfg.seed)
    (out / "demos").mkdir(parents=True)
    write_manifest(out / "demos", scene, record_demos(scene, demo_eps, cfg.demos, cfg.seed, out / "demos"))
    stage("expert demonstrations", t0)
    t0 = time.perf_counter()
    build_dataset(out / "demos", out / "data", DatasetOptions(features=cfg.features))
    stage("dataset", t0)
    t0 = time.perf_counter()
    runs = train_models({name: out / "data" for name in model_runs(cfg)}, out / "runs", cfg)
    stage(f"training ({len(runs)} runs)", t0)
    demos = {name: out / "demos" for name in runs}
    shown = {d.episode for d, _ in read_demos(out / "demos")}
    for k in range(cfg.corrections):
        t0 = time.perf_counter()
        runs, demos = correction_round(scene, [e for e in demo_eps if e.id in shown], runs, demos,
                                       out / f"corrections_{k + 1}", cfg)
        stage(f"correction round {k + 1}", t0)
    t0 = time.perf_counter()
    models, selection = select_models(scene, runs, out / "models", out / "selection", cfg)
    stage("checkpoint selection on val", t0)
    t0 = time.perf_counter()
    policies = list(cfg.baselines) + [irl_spec(p, cfg) for p in models.values()]
    episodes = load_suite(cfg.episodes, scene)
    metrics: list[EpisodeMetrics] = evaluate(scene, episodes, policies, cfg.runs, cfg.seed,
                                             out / "evaluation", SimConfig(), cfg.workers)
    stage(f"evaluation on {cfg.episodes}", t0)
    return {"timings": timings, "selection": selection, "metrics": metrics, "models": models,
            "policies": policies, "scene": scene, "episodes": episodes}


def run_scaling(out: Path, sizes: tuple[int, ...], cfg: StudyConfig,
                say: Callable[[str], None] = print) -> list[dict]:
    """The data-scaling study: the whole study once per demo count, into out/n<count>.

    Returns one row per (size, model): its selected checkpoint's closed-loop success on the
    val episodes and its success on the reported suite.
    """
    rows = []
    for n in sizes:
        say(f"[scaling] {n} demonstrations")
        result = run_study(out / f"n{n}", replace(cfg, demos=n, baselines=()), say)
        for r in result["selection"]:
            if not r.get("selected"):
                continue
            label = policy_label(irl_spec(result["models"][r["model"]], cfg))
            ms = [m for m in result["metrics"] if m.policy == label]
            rows.append({"demos": n, "model": r["model"], "val_success": r["val_success"],
                         "test_success": sum(m.success for m in ms) / len(ms),
                         "test_collisions": sum(m.collision for m in ms),
                         "test_contact": sum(m.contact for m in ms) / len(ms),
                         "test_min_distance": float(np.median([m.min_distance for m in ms])),
                         "test_intrusion": float(np.mean([m.intrusion for m in ms]))})
    return rows
