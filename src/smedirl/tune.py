"""`smedirl tune`: a Ray Tune search over the study's settings, scored on `val` (never `test`).

A space file names `StudyConfig` settings by dotted path, each with one distribution:

    train.extrapolate_radius: {uniform: [8, 20]}      # floats in [low, high]
    train.lr: {loguniform: [1.0e-4, 1.0e-3]}          # floats, log-uniform, low > 0
    plan_horizon: {randint: [10, 30]}                  # integers in [low, high], both included
    train.epochs: {choice: [4, 8]}                     # any of these values

Each trial is the study's own pipeline for one method (expert demonstrations, the dataset, then
per training seed: training, the correction rounds, checkpoint selection) and is scored by the
closed-loop runs of each seed's selected model on the study's selection suite ("val" here:
`val_episodes` x `val_runs`, by default the val-like `sel` x 2): success, contact rate and the
median of the runs' minimum distance to the human. A trial's score is its worst seed's
success (ties broken by that seed's lower contact rate): the worst seed is what counts. Seeds
are trained one after the other and the score so far is reported after each, so that ASHA
(successive halving over seeds) stops the trials whose first seeds already score worse than
their peers'.
After each seed the trial journals its per-seed results in its folder, so a killed search
resumes (`Tuner.restore`, the same trials) without retraining finished seeds.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from smedirl.config_file import flatten, leaf_settings, nest, read_setting, unknown, write_overrides
from smedirl.configs import updated
from smedirl.demos import demo_episodes, record_demos
from smedirl.episodes import load_suite
from smedirl.errors import InputError, SmedirlError
from smedirl.evaluation import policy_label
from smedirl.fields import read_yaml
from smedirl.io_utils import atomic_write_text, folder_lock, write_csv
from smedirl.parallel import Backend, start_ray
from smedirl.scene import Scene, load_scene
from smedirl.study import (
    STUDY_FLAGS_SKIP,
    StudyConfig,
    correction_episodes,
    correction_round,
    irl_spec,
    model_name,
    select_models,
    train_models,
)

#: Settings a search may not vary: set per model, the reported suite (never tuned on), what is
#: scored on and how (the val suite, its runs, the seed of the demos and the jitter: a search
#: over luck), and the machinery.
FIXED = (
    *STUDY_FLAGS_SKIP,
    *(
        "methods",
        "train_seeds",
        "first_seed",
        "val_episodes",
        "val_runs",
        "seed",
        "episodes",
        "runs",
        "baselines",
        "workers",
    ),
)

DISTRIBUTIONS = ("choice", "uniform", "loguniform", "randint")

#: Files of a tune folder: what it was started with, the trials' work, Tune's journal, results.
STATE, TRIALS, JOURNAL, TABLE, BEST = "tune.json", "trials", "ray", "tune.md", "best.yaml"

#: A trial's journal of finished seeds (their val scores), in its folder under TRIALS.
SEEDS = "seeds.json"


@dataclass(frozen=True)
class Dimension:
    """One searched setting: its dotted name, distribution and arguments (values, or bounds)."""

    name: str
    kind: str
    args: tuple

    def sampler(self) -> Any:
        """The Ray Tune search space of this dimension."""
        from ray import tune

        if self.kind == "choice":
            return tune.choice(list(self.args))
        if self.kind == "randint":
            return tune.randint(self.args[0], self.args[1] + 1)  # Tune's upper bound is exclusive
        return getattr(tune, self.kind)(*self.args)


def read_space(path: str | Path) -> list[Dimension]:
    """The dimensions of a space file; one InputError naming the file and the field otherwise."""
    known = leaf_settings(StudyConfig, FIXED)
    entries = read_yaml(path)
    if not isinstance(entries, dict) or not entries:
        raise InputError(path, None, "expected a mapping of settings to distributions")
    dims = []
    for name, entry in flatten(entries, path, nested=_settings_below).items():
        if name not in known:
            raise unknown(path, name, known)
        dims.append(_dimension(path, name, known[name], entry))
    return dims


def _settings_below(value: Any) -> bool:
    """Whether a space file's value nests settings (a mapping of mappings) rather than being one
    setting's distribution (`{uniform: [...]}`)."""
    return isinstance(value, dict) and bool(value) and all(isinstance(v, dict) for v in value.values())


def _dimension(path: str | Path, name: str, setting: tuple, entry: Any) -> Dimension:
    """One checked dimension: values and bounds read as the setting's flag reads them."""
    if not isinstance(entry, dict) or len(entry) != 1 or next(iter(entry)) not in DISTRIBUTIONS:
        raise InputError(path, name, f"expected one of {{{', '.join(f'{d}: [...]' for d in DISTRIBUTIONS)}}}")
    kind, args = next(iter(entry.items()))
    if not isinstance(args, list) or not args or (kind != "choice" and len(args) != 2):
        raise InputError(path, name, f"{kind} takes {'a list of values' if kind == 'choice' else '[low, high]'}")
    values = tuple(read_setting(path, name, setting, v) for v in args)
    if kind == "choice":
        return Dimension(name, kind, values)
    numeric = int if kind == "randint" else float
    if not all(type(v) is numeric for v in values):
        raise InputError(path, name, f"{kind} needs a setting of {numeric.__name__}s")
    low, high = values
    if not low < high or (kind == "loguniform" and low <= 0):
        raise InputError(path, name, f"{kind} needs {'0 < ' if kind == 'loguniform' else ''}low < high, got {args}")
    return Dimension(name, kind, values)


def trial_config(base: StudyConfig, params: dict[str, Any]) -> StudyConfig:
    """`base` with a trial's sampled settings (lists of tuple settings read back as tuples)."""
    known = leaf_settings(StudyConfig, FIXED)
    values = {
        k: read_setting("<trial>", k, known[k], list(v) if isinstance(v, tuple) else v) for k, v in params.items()
    }
    return updated(base, nest(values))


def seed_scores(scene: Scene, out: Path, cfg: StudyConfig, method: str, seed: int) -> dict[str, float]:
    """Train one seed as the study does (corrections included), select its checkpoint on val and
    score the selected one by its val runs: success and contact rates, median minimum distance
    to the human (m)."""
    if out.exists():
        shutil.rmtree(out)  # a seed cut short by a kill starts over
    name = model_name(method, seed)
    cfg = replace(cfg, methods=(method,), train_seeds=1, first_seed=seed, workers=1)
    runs = train_models({name: out.parent / "data"}, out / "runs", cfg)
    demos = {name: {scene.name: out.parent / "demos"}}
    drives = {scene.name: (scene, correction_episodes(scene, out.parent / "demos", cfg))}
    for k in range(cfg.corrections):
        runs, demos = correction_round(runs, demos, drives, out / f"corrections_{k + 1}", cfg)
    _, table = select_models(scene, runs, out / "models", out / "selection", cfg)
    chosen = next(r["checkpoint"] for r in table if r.get("selected"))
    # the selected candidate's val runs (`select_models` names each candidate name@checkpoint)
    label = policy_label(irl_spec(out / "models" / f"{name}@{chosen}", cfg))
    ms = [r for r in csv.DictReader(open(out / "selection" / "metrics.csv")) if r["policy"] == label]
    return {
        "success": sum(r["success"] == "True" for r in ms) / len(ms),
        "contact": sum(r["contact"] == "True" for r in ms) / len(ms),
        "min_distance": float(np.median([float(r["min_distance"]) for r in ms])),
    }


def differences(cfg: StudyConfig, default: StudyConfig) -> dict[str, Any]:
    """{dotted setting: value} of the searchable settings where `cfg` differs from `default`."""

    def get(config: Any, name: str) -> Any:
        for part in name.split("."):
            config = getattr(config, part)
        return config

    return {n: get(cfg, n) for n in leaf_settings(StudyConfig, FIXED) if get(cfg, n) != get(default, n)}


def trial_score(seeds: list[dict[str, float]]) -> dict[str, float]:
    """The worst seed (lowest success, then highest contact) and the score that ranks it: its
    success, less a millionth of its contact rate (below any difference in success)."""
    worst = min(seeds, key=lambda s: (s["success"], -s["contact"]))
    return {
        "score": worst["success"] - 1e-6 * worst["contact"],
        "worst_success": worst["success"],
        "worst_contact": worst["contact"],
        "seeds_done": len(seeds),
    }


def _trainable(params: dict, base: StudyConfig, method: str, seeds: int, out: str, cwd: str) -> None:
    """One Tune trial: its seeds one after the other, reporting after each. Finished seeds are
    journalled in the trial's folder (SEEDS); a trial restarted after a kill reports them again
    (so that the scheduler sees the same sequence) and trains only the rest. It runs in the
    caller's folder `cwd` (Tune starts it in its own), so that relative paths hold."""
    import torch
    from ray import tune

    os.chdir(cwd)
    torch.set_num_threads(1)
    cfg = trial_config(base, params)
    folder = Path(out) / TRIALS / tune.get_context().get_trial_id()
    journal = folder / SEEDS
    done: list[dict[str, float]] = json.loads(journal.read_text()) if journal.exists() else []
    scene = load_scene("doorway")
    if not done:
        _prepare(scene, folder, cfg)
    for k in range(seeds):
        if k == len(done):
            done.append(seed_scores(scene, folder / f"seed{k}", cfg, method, k))
            atomic_write_text(journal, json.dumps(done) + "\n")
        shown = done[: k + 1]
        tune.report(trial_score(shown) | {f"s{i}_{key}": v for i, s in enumerate(shown) for key, v in s.items()})


def _prepare(scene: Scene, folder: Path, cfg: StudyConfig) -> None:
    """A trial's expert demonstrations and dataset, as the study records and builds them."""
    from smedirl.dataset import build_dataset

    if folder.exists():
        shutil.rmtree(folder)
    (folder / "demos").mkdir(parents=True)
    episodes = demo_episodes(scene, cfg.demo_episodes, cfg.demos, cfg.seed)
    record_demos(scene, episodes, cfg.demos, cfg.seed, folder / "demos", cfg.teacher, workers=cfg.workers)
    build_dataset(folder / "demos", folder / "data", cfg.dataset)


def run_tune(
    out: Path,
    space: Path,
    base: StudyConfig,
    *,
    method: str = "s-medirl",
    seeds: int = 2,
    trials: int = 8,
    search_seed: int = 0,
    address: str | None = None,
    workers: int | None = None,
) -> list[dict]:
    """Search `space` over `base` into the folder `out` (resuming the search started there with
    the same arguments), one trial per CPU of the Ray cluster at `address` (default: a local
    one of `workers` CPUs); writes tune.md, tune.csv and best.yaml. Returns the ranked rows."""
    dims = read_space(space)
    scene = load_scene("doorway")  # the suites fail here, not in every trial
    load_suite(base.val_episodes, scene)
    demo_episodes(scene, base.demo_episodes, base.demos, base.seed)
    state = {
        "space": flatten(read_yaml(space), space),
        "config": _plain(base),
        "method": method,
        "seeds": seeds,
        "trials": trials,
        "search_seed": search_seed,
    }
    with folder_lock(out):  # one search in a folder at a time
        return _search(out, dims, base, state, address, workers)


def _search(
    out: Path, dims: list[Dimension], base: StudyConfig, state: dict, address: str | None, workers: int | None
) -> list[dict]:
    """`run_tune` in its locked folder; `state` holds the search's method, seeds, trials and search seed."""
    from ray import tune

    method, seeds = state["method"], state["seeds"]
    journal = out / JOURNAL / "tune"
    resuming = _check_state(out, state)
    start_ray(Backend("ray", address), workers)
    trainable = tune.with_resources(
        tune.with_parameters(_trainable, base=base, method=method, seeds=seeds, out=str(out), cwd=os.getcwd()),
        {"cpu": 1},
    )
    if resuming and tune.Tuner.can_restore(str(journal)):
        tuner = tune.Tuner.restore(str(journal), trainable, resume_unfinished=True, resume_errored=True)
    else:
        tuner = tune.Tuner(
            trainable,
            param_space={d.name: d.sampler() for d in dims},
            tune_config=tune.TuneConfig(
                num_samples=state["trials"],
                scheduler=tune.schedulers.ASHAScheduler(
                    metric="score", mode="max", max_t=seeds, grace_period=1, reduction_factor=2
                ),
                search_alg=tune.search.BasicVariantGenerator(random_state=state["search_seed"]),
            ),
            run_config=tune.RunConfig(name="tune", storage_path=str(out / JOURNAL), verbose=0),
        )
    rows = ranked(tuner.fit(), [d.name for d in dims], seeds)
    if all(r["error"] for r in rows):
        raise SmedirlError(f"every trial failed; the first: {rows[0]['error']}")
    write_results(out, rows, [d.name for d in dims], base, seeds)
    return rows


def _plain(cfg: StudyConfig) -> dict:
    """A config as JSON-ready data, for comparing a resumed search's arguments."""
    return json.loads(json.dumps(cfg, default=lambda o: o.__dict__))


def _check_state(out: Path, state: dict) -> bool:
    """Start a tune folder, or check that the search in it had these arguments; True to resume."""
    marker = out / STATE
    if marker.exists():
        if json.loads(marker.read_text()) != json.loads(json.dumps(state)):
            raise InputError(marker, None, "this folder holds a search with other arguments; use a new --out")
        return True
    if out.exists() and any(out.iterdir()):
        raise InputError(out, None, "not empty and not a tune folder; use a new --out")
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(marker, json.dumps(state, indent=2) + "\n")
    return False


def ranked(results: Any, names: list[str], seeds: int) -> list[dict]:
    """One row per trial (its settings, seeds done, score and per-seed val figures), best first:
    trials with every seed first, then by score (ties in the trials' order)."""
    rows = []
    for r in results:
        m = r.metrics or {}
        row = {"trial": m.get("trial_id", "?")}
        row |= {n: r.config.get(n) for n in names}
        row |= {k: m.get(k) for k in ("score", "worst_success", "worst_contact", "seeds_done")}
        row |= {f"s{i}_{k}": m.get(f"s{i}_{k}") for i in range(seeds) for k in ("success", "contact", "min_distance")}
        row["error"] = str(r.error).splitlines()[0] if r.error else ""
        rows.append(row)
    return sorted(rows, key=_rank)


def _rank(row: dict) -> tuple:
    """Sort key of a trial's row: more seeds done, then the higher score, then the trial's id."""
    return (-(row["seeds_done"] or 0), -(row["score"] if row["score"] is not None else -1), row["trial"])


def write_results(out: Path, rows: list[dict], names: list[str], base: StudyConfig, seeds: int) -> None:
    """tune.md (the ranked table), tune.csv (the same rows) and best.yaml (a `smedirl reproduce
    --config` file: every searchable setting of the best complete trial that differs from the
    study's defaults, those the search started from included)."""
    from smedirl.report import tune_table

    write_csv(out / "tune.csv", rows)
    complete = [r for r in rows if r["seeds_done"] == seeds and not r["error"]]
    if complete:
        best = trial_config(base, {n: complete[0][n] for n in names})
        write_overrides(out / BEST, differences(best, StudyConfig()))
    atomic_write_text(out / TABLE, tune_table(rows, names, seeds, BEST if complete else None))
