"""The whole experiment as library functions: demos -> dataset -> training -> selection -> test.

`run_study` is what `smedirl reproduce` calls. The `teacher` (a policy spec,
`smedirl.demos.TEACHER` by default) records the demonstrations. Learned methods are trained with several seeds
(the spread is reported, never only the best), then corrected `corrections` times: the teacher
takes over each model's own runs near the human and where it stalls, on the demonstrations'
configurations and `correction_episodes` random new ones, and the model is trained again on
its demonstrations plus these corrections (`correction_round`). Each seed's checkpoint is
selected on the val-like `sel` suite (40 episodes x 2 runs), never on `test`: the candidates are
every epoch (`candidates="every"`) or only the final one and the one with the best stay accuracy
on held-out demo frames (`"final-and-best"`, the cross-scene study's); the one with the most
polite successes wins (runs that reach the goal without contact, min surface distance to every
human >= 0.10 m; ties: the higher success, then the later epoch). Only then is the `test` suite
run, once.
Learned models are deployed as `irl_spec` says: a seeded sampled plan of `plan_horizon` steps
by default.
"""

from __future__ import annotations

import csv
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from smedirl.agents import make_policy
from smedirl.agents.spec import PolicySpec
from smedirl.configs import check_settings, setting, updated
from smedirl.corrections import CorrectionConfig, record_corrections
from smedirl.dataset import DatasetOptions, build_dataset
from smedirl.demos import CONFLICT_SHARE, TEACHER, demo_episodes, read_demos, record_demos, write_manifest
from smedirl.episodes import Episode, load_suite
from smedirl.errors import InputError
from smedirl.evaluation import evaluate, policy_label
from smedirl.irl.config import METHODS, TrainConfig
from smedirl.metrics import EpisodeMetrics
from smedirl.parallel import LOCAL, Backend, parallel_map
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig

#: The privileged expert (the reference of "time vs expert") and the default teacher among them.
BASELINES = ("orca", "orca-backoff", "expert", TEACHER)


#: The study's training recipe, where it differs from `TrainConfig`'s defaults (tuned on val): the
#: expert's waits last 1-2 s (the paper's 3 s counter-stop threshold finds none); extrapolated
#: demonstrations start within 1.5 m (the paper's 0.5 m is 5 cells) and keep 1.05 m from the
#: human's path (human-aware; 0 is the paper's, human-blind).
STUDY_TRAINING = TrainConfig(epochs=8, stop_threshold=1.0, extrapolate_radius=15.0, extrapolate_clearance=10.5)


#: Added to the study's seed to draw the correction round's random configurations, so that they
#: are not those of random demonstrations (`--demo-episodes random`, drawn with the seed itself).
CORRECTION_SEED_OFFSET = 7919

#: What checkpoint selection chooses among (`StudyConfig.candidates`, `_candidates`).
CANDIDATES = ("every", "final-and-best")

#: Settings the study sets per model (method, training seed), so they are no flags of
#: `reproduce` and `scaling`.
STUDY_FLAGS_SKIP = ("train.method", "train.seed")


@dataclass(frozen=True)
class StudyConfig:
    """Every choice of the study; the defaults are `smedirl reproduce`'s."""

    seed: int = setting(0, "seed of the demos, the evaluation jitter and the sampled plans", within="[0, 4294967295]")
    demos: int = setting(15, "expert demonstrations (the paper's 15)", within="[1, 100000]")
    demo_episodes: str = setting("train", "suite the demos come from, or 'random' configurations")
    teacher: str = setting(
        TEACHER,
        "policy spec that records the demonstrations and the corrections (expert: the privileged one, "
        "who knows when each human sets off)",
    )
    methods: tuple[str, ...] = setting(("medirl", "s-medirl"), "learned methods", choices=tuple(METHODS))
    train_seeds: int = setting(3, "training seeds per method (every seed is reported)", within="[1, 100]")
    first_seed: int = setting(
        0,
        "the first training seed (seeds first .. first + n - 1: a study's seeds split over runs)",
        within="[0, 10000]",
    )
    dataset: DatasetOptions = setting(help="samples", default_factory=lambda: DatasetOptions(features="contact"))
    train: TrainConfig = setting(help="training", default_factory=lambda: STUDY_TRAINING)
    corrections: int = setting(
        1, "DAgger-style expert correction rounds after the first training (smedirl.corrections)", within="[0, 10]"
    )
    correction_episodes: int = setting(
        28,
        "random configurations (never val or test) the learner also drives in a correction round",
        within="[0, 1000]",
    )
    correction_conflicts: float = setting(
        CONFLICT_SHARE,
        "share of conflicts among those random configurations (the shipped suites' share by default)",
        within="[0, 1]",
    )
    correction_near: float = setting(
        CorrectionConfig.near,
        "m, surface distance to a human below which the teacher takes over the learner's runs",
        within="(0, 20]",
    )
    correction_label_seconds: float = setting(
        CorrectionConfig.label_seconds,
        "s of the teacher's continuation after each takeover that are labelled as demonstration",
        within="(0, 600]",
    )
    val_episodes: str = setting("sel", "the suite checkpoints are selected on (never test)")
    val_runs: int = setting(2, "selection runs per episode of that suite", within="[1, 100]")
    candidates: str = setting(
        "every",
        "checkpoints selection chooses among: every epoch, or the final and the best-stay epoch",
        choices=CANDIDATES,
    )
    episodes: str = setting("test", "the suite reported on")
    runs: int = setting(5, "reported runs per episode (jitter seeds)", within="[1, 1000]")
    plan_horizon: int = setting(20, "planning steps at deployment (training windows are 10)", within="[1, 200]")
    sample_plan: bool = setting(
        True,
        "deploy with a seeded sampled plan (irl-sample), not the most likely one (irl), which freezes at reward maxima",
    )
    baselines: tuple[str, ...] = setting(BASELINES, "baseline policies evaluated beside the learned ones")
    workers: int | None = setting(None, "worker processes (default: the cores)", within="[1, 256]")

    def __post_init__(self) -> None:
        check_settings(self)
        try:
            make_policy(self.teacher)
        except InputError as err:
            raise ValueError(f"teacher: {err.reason}") from None

    @property
    def seeds(self) -> range:
        """The training seeds: first_seed .. first_seed + train_seeds - 1."""
        return range(self.first_seed, self.first_seed + self.train_seeds)

    @property
    def correction_config(self) -> CorrectionConfig:
        """What the correction rounds' takeovers use: the study's distance and label window."""
        return CorrectionConfig(near=self.correction_near, label_seconds=self.correction_label_seconds)


def model_name(method: str, seed: int) -> str:
    """Folder (and policy) name of a trained model, e.g. "s-medirl_s0"."""
    return f"{method}_s{seed}"


def irl_spec(model: Path, cfg: StudyConfig) -> str:
    """The policy spec of a selected model, deployed with the study's planner and horizon."""
    return str(
        PolicySpec("irl-sample" if cfg.sample_plan else "irl", str(model), (("horizon", str(cfg.plan_horizon)),))
    )


def _train_job(job: tuple[str, str, dict]) -> str:
    """Train one run in a worker process (one torch thread); returns the run folder."""
    import torch

    from smedirl.irl.data import read_dataset
    from smedirl.irl.trainer import Trainer

    torch.set_num_threads(1)
    data, run_dir, config = job
    dataset = read_dataset(data)
    config = updated(TrainConfig.from_dict(config), {"net": {"in_channels": dataset.samples.features.shape[1]}})
    Trainer(dataset, config, run_dir, progress=False).fit()
    return run_dir


def model_runs(cfg: StudyConfig) -> dict[str, tuple[str, int]]:
    """Every trained model of the study: name -> (method, training seed)."""
    return {model_name(m, k): (m, k) for m in cfg.methods for k in cfg.seeds}


def train_models(
    data: dict[str, Path],
    runs_dir: Path,
    cfg: StudyConfig,
    backend: Backend = LOCAL,
    runs: dict[str, tuple[str, int]] | None = None,
) -> dict[str, Path]:
    """Train every model named in `data` (name -> its dataset folder) in parallel (on
    `backend`); `runs` gives each name's (method, training seed), by default `model_runs(cfg)`.
    Returns name -> run folder."""
    runs = runs or model_runs(cfg)
    jobs = [
        (str(folder), str(runs_dir / name), replace(cfg.train, method=runs[name][0], seed=runs[name][1]).to_dict())
        for name, folder in data.items()
    ]
    done = parallel_map(_train_job, jobs, cfg.workers, backend=backend)
    return dict(zip(data, map(Path, done)))


def correction_episodes(scene: Scene, demos: Path, cfg: StudyConfig) -> list[Episode]:
    """The configurations a correction round drives in `scene`: those of the demonstrations in
    the folder `demos`, then `cfg.correction_episodes` random new ones (never val or test), a
    `cfg.correction_conflicts` share of them conflicts."""
    shown = {d.episode for d, _ in read_demos(demos)}
    demonstrated = [e for e in demo_episodes(scene, cfg.demo_episodes, cfg.demos, cfg.seed) if e.id in shown]
    drawn = demo_episodes(
        scene, "random", cfg.correction_episodes, cfg.seed + CORRECTION_SEED_OFFSET, cfg.correction_conflicts
    )
    return demonstrated + drawn


def correction_round(
    runs: dict[str, Path],
    demos: dict[str, dict[str, Path]],
    drives: dict[str, tuple[Scene, list[Episode]]],
    out: Path,
    cfg: StudyConfig,
    backend: Backend = LOCAL,
    trained: dict[str, tuple[str, int]] | None = None,
    sim: SimConfig = SimConfig(),
) -> tuple[dict[str, Path], dict[str, dict[str, Path]]]:
    """One DAgger round (`smedirl.corrections`): the expert corrects each model's final epoch,
    deployed as the study deploys it, in every scene it was trained on (`demos`: model -> scene
    name -> its demo folder), on that scene's configurations (`drives`: scene name -> the scene
    and its `correction_episodes`). Each folder plus its corrections becomes the model's new
    folder of that scene (out/demos/<model>/<scene>), and the model is trained again from
    scratch on all of them; `trained` gives each model's (method, seed) as in `train_models`.
    Every learner run and takeover is simulated with `sim`.

    Returns the new runs (name -> run folder) and demo folders (name -> scene -> folder)."""
    new_demos: dict[str, dict[str, Path]] = {}
    data: dict[str, Path] = {}
    for name, run in runs.items():
        new_demos[name] = {}
        for scene_name, source in demos[name].items():
            scene, episodes = drives[scene_name]
            folder = out / "demos" / name / scene_name
            shutil.copytree(source, folder)
            fixes = record_corrections(
                scene,
                episodes,
                irl_spec(run, cfg),
                cfg.seed,
                folder,
                cfg.correction_config,
                config=sim,
                workers=cfg.workers,
                backend=backend,
                teacher=cfg.teacher,
            )
            write_manifest(folder, scene, [d for d, _ in read_demos(source)] + fixes)
            new_demos[name][scene_name] = folder
        build_dataset(list(new_demos[name].values()), out / "data" / name, cfg.dataset)
        data[name] = out / "data" / name
    return train_models(data, out / "runs", cfg, backend, trained), new_demos


def selection_key(ms: list[EpisodeMetrics], epoch: int) -> tuple[float, float, int]:
    """The selection rule's order of a candidate checkpoint whose runs are `ms`: its share of
    polite successes (reaching the goal without contact), then its success rate, then the later
    epoch; the largest key is selected."""
    n = max(1, len(ms))
    return sum(m.success and not m.contact for m in ms) / n, sum(m.success for m in ms) / n, epoch


def _candidates(run: Path, which: str) -> list[tuple[int, Path, float]]:
    """(epoch, checkpoint, held-out stay accuracy) of every epoch, or (`which`="final-and-best")
    of the final epoch and of the best-stay epoch."""
    rows = {int(r["epoch"]): float(r["val_stay_accuracy"]) for r in csv.DictReader(open(run / "metrics.csv"))}
    best = max(rows, key=lambda e: (rows[e], e))
    epochs = sorted(rows) if which == "every" else dict.fromkeys([max(rows), best])
    return [(e, run / "epochs" / f"epoch_{e:03d}", rows[e]) for e in epochs]


def select_models(
    scenes: Scene | list[Scene],
    runs: dict[str, Path],
    models_dir: Path,
    out: Path,
    cfg: StudyConfig,
    backend: Backend = LOCAL,
    sim: SimConfig = SimConfig(),
) -> tuple[dict[str, Path], list[dict]]:
    """Pick each run's checkpoint on `cfg.val_episodes` (see the module docstring), of one scene
    or of several pooled (their runs in out/<scene>), simulated with `sim`; copy it to models_dir."""
    scenes = [scenes] if isinstance(scenes, Scene) else scenes
    candidates = []  # (model name, epoch, checkpoint, stay accuracy, its staged copy, policy spec)
    for name, run in runs.items():
        for epoch, ckpt, stay in _candidates(run, cfg.candidates):
            tmp = models_dir / ".candidates" / f"{name}@{ckpt.name}"
            shutil.copytree(ckpt, tmp)
            candidates.append((name, epoch, ckpt, stay, tmp, irl_spec(tmp, cfg)))
    metrics = [
        m
        for scene in scenes
        for m in evaluate(
            scene,
            load_suite(cfg.val_episodes, scene),
            [c[5] for c in candidates],
            cfg.val_runs,
            cfg.seed,
            out if len(scenes) == 1 else out / scene.name,
            sim,
            cfg.workers,
            True,
            backend,
        )
    ]
    table, chosen = [], {}
    for name in runs:
        scored: list[tuple[tuple[float, float, int], dict[str, Any]]] = []  # (selection key, row)
        for model, epoch, ckpt, stay, tmp, spec in candidates:
            if model != name:
                continue
            ms = [m for m in metrics if m.policy == policy_label(spec)]
            key = selection_key(ms, epoch)
            row = {
                "model": name,
                "checkpoint": ckpt.name,
                "epoch": epoch,
                "polite": key[0],
                "success": key[1],
                "contact": sum(m.contact for m in ms) / max(1, len(ms)),
                "val_stay_accuracy": stay,
                "staged": tmp,
            }
            scored.append((key, row))
        best = max(scored, key=lambda kr: kr[0])[1]
        best["selected"] = True
        shutil.move(best["staged"], models_dir / name)
        chosen[name] = models_dir / name
        table += [{k: v for k, v in r.items() if k != "staged"} for _, r in scored]
    shutil.rmtree(models_dir / ".candidates")
    return chosen, table


def run_study(
    out: Path, cfg: StudyConfig = StudyConfig(), say: Callable[[str], None] = print, backend: Backend = LOCAL
) -> dict:
    """Run every stage into `out`, its jobs on `backend`.

    Returns {"timings", "selection", "metrics", "models" (name -> folder), "method_policies"
    (method -> its policies' labels, one per seed), "policies", "scene", "episodes" (the
    reported suite)}.
    """
    timings: dict[str, float] = {}

    def stage(name: str, t0: float) -> None:
        timings[name] = time.perf_counter() - t0
        say(f"[reproduce] {name}: {timings[name]:.1f} s")

    scene = load_scene("doorway")
    t0 = time.perf_counter()
    demo_eps = demo_episodes(scene, cfg.demo_episodes, cfg.demos, cfg.seed)
    (out / "demos").mkdir(parents=True)
    record_demos(scene, demo_eps, cfg.demos, cfg.seed, out / "demos", cfg.teacher, workers=cfg.workers, backend=backend)
    stage("expert demonstrations", t0)
    t0 = time.perf_counter()
    build_dataset(out / "demos", out / "data", cfg.dataset)
    stage("dataset", t0)
    t0 = time.perf_counter()
    runs = train_models({name: out / "data" for name in model_runs(cfg)}, out / "runs", cfg, backend)
    stage(f"training ({len(runs)} runs)", t0)
    demos = {name: {scene.name: out / "demos"} for name in runs}
    drives = {scene.name: (scene, correction_episodes(scene, out / "demos", cfg))}
    for k in range(cfg.corrections):
        t0 = time.perf_counter()
        runs, demos = correction_round(runs, demos, drives, out / f"corrections_{k + 1}", cfg, backend)
        stage(f"correction round {k + 1}", t0)
    t0 = time.perf_counter()
    models, selection = select_models(scene, runs, out / "models", out / "selection", cfg, backend)
    stage(f"checkpoint selection on {cfg.val_episodes}", t0)
    t0 = time.perf_counter()
    policies = list(cfg.baselines) + [irl_spec(p, cfg) for p in models.values()]
    episodes = load_suite(cfg.episodes, scene)
    metrics: list[EpisodeMetrics] = evaluate(
        scene, episodes, policies, cfg.runs, cfg.seed, out / "evaluation", SimConfig(), cfg.workers, True, backend
    )
    stage(f"evaluation on {cfg.episodes}", t0)
    by_method = {m: [policy_label(irl_spec(models[model_name(m, k)], cfg)) for k in cfg.seeds] for m in cfg.methods}
    return {
        "timings": timings,
        "selection": selection,
        "metrics": metrics,
        "models": models,
        "method_policies": by_method,
        "policies": policies,
        "scene": scene,
        "episodes": episodes,
    }


def run_scaling(
    out: Path,
    sizes: tuple[int, ...],
    cfg: StudyConfig,
    say: Callable[[str], None] = print,
    backend: Backend = LOCAL,
) -> list[dict]:
    """The data-scaling study: the whole study once per demo count, into out/n<count>, its jobs
    on `backend`.

    Returns one row per (size, model): its selected checkpoint's closed-loop success on the
    val episodes and its success on the reported suite.
    """
    rows = []
    for n in sizes:
        say(f"[scaling] {n} demonstrations")
        result = run_study(out / f"n{n}", replace(cfg, demos=n, baselines=()), say, backend)
        for r in result["selection"]:
            if not r.get("selected"):
                continue
            label = policy_label(irl_spec(result["models"][r["model"]], cfg))
            ms = [m for m in result["metrics"] if m.policy == label]
            rows.append(
                {
                    "demos": n,
                    "model": r["model"],
                    "selection_success": r["success"],
                    "test_success": sum(m.success for m in ms) / len(ms),
                    "test_collisions": sum(m.collision for m in ms),
                    "test_contact": sum(m.contact for m in ms) / len(ms),
                    "test_min_distance": float(np.median([m.min_distance for m in ms])),
                    "test_intrusion": float(np.mean([m.intrusion for m in ms])),
                }
            )
    return rows
