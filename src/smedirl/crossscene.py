"""The cross-scene study (`smedirl study`): one learner for several scenes, and one per scene
it never saw.

For each scene, the expert's demonstrations on its `train` suite (`demos/<scene>`). Per
learned method and training seed, one model trained on every scene's demonstrations
(`<method>_sK`, dataset `data/all`); for S-MEDIRL also one per scene trained without it
(leave-one-scene-out, `s-medirl-without-<scene>_sK`, dataset `data/without-<scene>`). Each
model's checkpoint is selected by the doorway study's rule (`smedirl.study.select_models`), but
between its final and best-stay epochs only and on one run of each `val` suite of the scenes it
was trained on, pooled (the other scenes have no `sel` suite; every epoch x 2 runs would
quadruple the stage): a held-out model has seen nothing of its held-out scene, not even for
selection. Every policy is then reported on each scene's `test` suite beside the baselines
(the held-out models on their own held-out scene), and on `SOCIAL_FORCE_SCENES` once more with
social-force humans, which no demonstration had. Each scene keeps its own human models.

Correction rounds (`--corrections N`, default 0) are the doorway study's
(`smedirl.study.correction_round`) in every scene a model was trained on: the expert corrects
it on that scene's demonstrated configurations and `correction_episodes` random new ones, and
the model is trained again on all its scenes' demonstrations plus their corrections. Each
round drives every model in every scene it was trained on, so it multiplies the doorway study's
longest stage (an hour on 2 cores) by the models' scenes: a cluster's job (`--backend ray`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from smedirl.dataset import build_dataset
from smedirl.demos import demo_episodes, record_demos
from smedirl.episodes import load_suite
from smedirl.errors import InputError
from smedirl.evaluation import evaluate, policy_label
from smedirl.parallel import LOCAL, Backend
from smedirl.scene import Scene, load_scene
from smedirl.sim import SimConfig
from smedirl.study import (
    StudyConfig,
    correction_episodes,
    correction_round,
    irl_spec,
    model_name,
    select_models,
    train_models,
)

SCENES = ("doorway", "hallway", "corner", "junction", "office")
#: Scenes reported once more with social-force humans (no demonstration had one).
SOCIAL_FORCE_SCENES = ("doorway", "hallway")
#: The method trained once per held-out scene.
HELD_OUT_METHOD = "s-medirl"
#: The cross-scene study's defaults where they differ from the doorway study's.
CROSS_SCENE = StudyConfig(corrections=0, val_episodes="val", val_runs=1, candidates="final-and-best")
#: `smedirl study --quick`: a minute-scale run of every stage (for tests and a first look),
#: simulated with QUICK_SIM (runs end after 20 s).
QUICK = replace(
    CROSS_SCENE,
    demos=2,
    methods=("s-medirl",),
    train_seeds=1,
    runs=1,
    baselines=("expert",),
    train=replace(CROSS_SCENE.train, epochs=1),
)
QUICK_SIM = SimConfig(timeout=20.0)


def held_out_name(scene: str, seed: int) -> str:
    """Folder (and policy) name of the model trained without `scene`."""
    return model_name(f"{HELD_OUT_METHOD}-without-{scene}", seed)


def check_scenes(scenes: tuple[str, ...]) -> None:
    """One error for a study that cannot run: no scene, or a scene twice."""
    if not scenes or len(set(scenes)) != len(scenes):
        raise InputError(None, "--scenes", f"needs one or more distinct scenes, got {','.join(scenes)!r}")


def study_models(scenes: tuple[str, ...], cfg: StudyConfig, held_out: bool = True) -> dict[str, tuple[str, int, str]]:
    """Every model of the study: name -> (method, training seed, dataset name); the
    leave-one-scene-out models only with `held_out` and more than one scene."""
    models = {model_name(m, k): (m, k, "all") for m in cfg.methods for k in cfg.seeds}
    if held_out and HELD_OUT_METHOD in cfg.methods and len(scenes) > 1:
        models |= {held_out_name(s, k): (HELD_OUT_METHOD, k, f"without-{s}") for s in scenes for k in cfg.seeds}
    return models


def run_cross_scene(
    out: Path,
    scenes: tuple[str, ...] = SCENES,
    cfg: StudyConfig = CROSS_SCENE,
    say: Callable[[str], None] = print,
    backend: Backend = LOCAL,
    sim: SimConfig = SimConfig(),
    held_out: bool = True,
) -> dict:
    """Run every stage into `out`, its jobs on `backend`, every correction, selection and
    evaluation run simulated with `sim`; without `held_out`, no leave-one-scene-out models
    (a correction round then drives the all-scenes models alone).

    Returns {"timings", "selection", "models" (name -> selected folder), "scenes" (name ->
    Scene), "reports" (scene -> {"metrics", "episodes", "policies": method -> its labels per
    seed}), "social_force" (scene -> that evaluation's reports entry)}.
    """
    check_scenes(scenes)
    timings: dict[str, float] = {}
    t0 = time.perf_counter()

    def stage(name: str) -> None:
        nonlocal t0
        timings[name] = time.perf_counter() - t0
        say(f"[study] {name}: {timings[name]:.1f} s")
        t0 = time.perf_counter()

    loaded: dict[str, Scene] = {}
    for given in scenes:
        scene = load_scene(given)
        if scene.name in loaded:
            raise InputError(None, "--scenes", f"two scenes are named {scene.name!r}")
        loaded[scene.name] = scene
    scenes = tuple(loaded)
    for name, scene in loaded.items():
        episodes = demo_episodes(scene, cfg.demo_episodes, cfg.demos, cfg.seed)
        folder = out / "demos" / name
        record_demos(scene, episodes, cfg.demos, cfg.seed, folder, cfg.teacher, workers=cfg.workers, backend=backend)
    stage("expert demonstrations")
    models = study_models(scenes, cfg, held_out)
    for dataset in dict.fromkeys(d for _, _, d in models.values()):
        build_dataset([out / "demos" / s for s in _trained_on(scenes, dataset)], out / "data" / dataset, cfg.dataset)
    stage("datasets")
    data = {name: out / "data" / d for name, (_, _, d) in models.items()}
    trained = {name: (m, k) for name, (m, k, _) in models.items()}
    runs = train_models(data, out / "runs", cfg, backend, trained)
    stage(f"training ({len(runs)} runs)")
    demos = {name: {s: out / "demos" / s for s in _trained_on(scenes, d)} for name, (_, _, d) in models.items()}
    drives = {s: (loaded[s], correction_episodes(loaded[s], out / "demos" / s, cfg)) for s in scenes}
    for k in range(cfg.corrections):
        runs, demos = correction_round(runs, demos, drives, out / f"corrections_{k + 1}", cfg, backend, trained, sim)
        stage(f"correction round {k + 1}")
    chosen: dict[str, Path] = {}
    selection: list[dict] = []
    for group, trained_on in _selection_groups(scenes, models):
        picked, table = select_models(
            [loaded[s] for s in trained_on],
            {n: runs[n] for n in group},
            out / "models",
            out / "selection" / "-".join(trained_on),
            cfg,
            backend,
            sim,
        )
        chosen |= picked
        selection += table
    stage("checkpoint selection on val")
    reports = {s: _report_scene(loaded[s], chosen, models, cfg, out / "evaluation" / s, backend, sim) for s in scenes}
    stage("evaluation on test")
    forced = replace(sim, human_model="social-force")
    social = {
        s: _report_scene(loaded[s], chosen, models, cfg, out / "social-force" / s, backend, forced)
        for s in scenes
        if s in SOCIAL_FORCE_SCENES
    }
    stage("evaluation with social-force humans")
    return {
        "timings": timings,
        "selection": selection,
        "models": chosen,
        "scenes": loaded,
        "reports": reports,
        "social_force": social,
    }


def _selection_groups(
    scenes: tuple[str, ...], models: dict[str, tuple[str, int, str]]
) -> list[tuple[list[str], list[str]]]:
    """(model names, the scenes whose val selects them): the models of each dataset."""
    groups: dict[str, list[str]] = {}
    for name, (_, _, data) in models.items():
        groups.setdefault(data, []).append(name)
    return [(names, _trained_on(scenes, data)) for data, names in groups.items()]


def _trained_on(scenes: tuple[str, ...], dataset: str) -> list[str]:
    """The scenes whose demonstrations the dataset `dataset` ("all", "without-<scene>") holds."""
    return [s for s in scenes if dataset != f"without-{s}"]


def _report_scene(
    scene: Scene,
    chosen: dict[str, Path],
    models: dict[str, tuple[str, int, str]],
    cfg: StudyConfig,
    out: Path,
    backend: Backend,
    config: SimConfig,
) -> dict:
    """Every baseline, every all-scenes model and the models that never saw `scene`, on its
    test suite; the metrics, the episodes and each variant's policy labels (one per seed)."""
    variants: dict[str, list[str]] = {}
    for name, (method, _, data) in models.items():
        if data == "all" or data == f"without-{scene.name}":
            label = f"{method} (all scenes)" if data == "all" else f"{method} (without this scene)"
            variants.setdefault(label, []).append(irl_spec(chosen[name], cfg))
    episodes = load_suite(cfg.episodes, scene)
    policies = list(cfg.baselines) + [spec for specs in variants.values() for spec in specs]
    metrics = evaluate(scene, episodes, policies, cfg.runs, cfg.seed, out, config, cfg.workers, True, backend)
    labels = {variant: [policy_label(spec) for spec in specs] for variant, specs in variants.items()}
    return {"metrics": metrics, "episodes": episodes, "policies": labels}
