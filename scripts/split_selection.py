"""How the study's checkpoint selection does for a recipe, without the luck of one draw.

`smedirl.study.select_models` picks each seed's epoch on one draw of `sel` x 2 runs, and the
pick's contacts on another suite are one sample of that procedure: as noisy as the differences
between recipes. Given every epoch's runs on two or more val-like suites (the study's own
`selection/metrics.csv` on `sel` x 2, and `smedirl simulate --episodes tune --runs 2` over every
epoch), this script pools their episodes and, `--splits` times, splits them at random into a
selection part (`--fraction` of the episodes) and a held-out part, picks each model's epoch on
the first by the study's rule (`smedirl.study.selection_key`) and counts the pick's runs on the
second: contacts in non-conflict episodes (the late human) and in conflicts, and failures. It
prints, per model and per recipe, the pick's expected rates beside the mean epoch's. Run from
the repository root:

    .venv/bin/python scripts/split_selection.py [--splits 400] [--fraction 0.5] [--seed 0]
        [--pattern REGEX] NAME=FOLDER[,FOLDER...] [NAME=...]

Each FOLDER is an evaluation folder (its metrics.csv); `--pattern` finds the model and the epoch
in a run's policy label (named groups `model` and `epoch`; by default the study's selection
labels, `s-medirl_s0@epoch_003`). Every model needs the same runs for each of its epochs.
"""

from __future__ import annotations

import argparse
import collections
import re
import sys

import numpy as np

from smedirl.episodes import load_suite
from smedirl.errors import InputError
from smedirl.evaluation import read_metrics
from smedirl.metrics import EpisodeMetrics
from smedirl.scene import load_scene
from smedirl.study import selection_key

PATTERN = r"(?P<model>[\w-]+)@epoch_(?P<epoch>\d+)"

Runs = dict[str, dict[int, list[EpisodeMetrics]]]  # model -> epoch -> its runs


def load_recipe(folders: list[str], pattern: str) -> Runs:
    """Every run in `folders` whose policy label matches `pattern`, by model and epoch; each
    model's epochs must hold the same (episode, run) pairs."""
    runs: Runs = collections.defaultdict(lambda: collections.defaultdict(list))
    for folder in folders:
        for m in read_metrics(folder):
            found = re.search(pattern, m.policy)
            if found:
                runs[found["model"]][int(found["epoch"])].append(m)
    if not runs:
        raise InputError(folders[0], "policy", f"no run's label matches {pattern!r}")
    for model, epochs in runs.items():
        keys = {e: sorted((m.episode, m.run) for m in ms) for e, ms in epochs.items()}
        first = next(iter(keys.values()))
        if any(k != first for k in keys.values()):
            raise InputError(",".join(folders), "policy", f"{model}: its epochs were not run on the same runs")
    return runs


def counts(ms: list[EpisodeMetrics], episodes: set[str], conflicts: dict[str, bool]) -> np.ndarray:
    """[late-human contacts, conflict contacts, failures, runs] of the runs of `ms` in `episodes`."""
    sub = [m for m in ms if m.episode in episodes]
    return np.array(
        [
            sum(m.contact and not conflicts[m.episode] for m in sub),
            sum(m.contact and conflicts[m.episode] for m in sub),
            sum(not m.success for m in sub),
            len(sub),
        ],
        dtype=float,
    )


def split_picks(
    epochs: dict[int, list[EpisodeMetrics]],
    conflicts: dict[str, bool],
    rng: np.random.Generator,
    splits: int,
    fraction: float,
) -> np.ndarray:
    """The `counts` of the selected epoch on the held-out episodes, averaged over `splits`
    random splits of the episodes (`fraction` of them to select on)."""
    episodes = sorted({m.episode for ms in epochs.values() for m in ms})
    k = max(1, min(len(episodes) - 1, round(fraction * len(episodes))))
    total = np.zeros(4)
    for _ in range(splits):
        chosen = set(rng.permutation(episodes)[:k].tolist())
        pick = max(epochs, key=lambda e: selection_key([m for m in epochs[e] if m.episode in chosen], e))
        total += counts(epochs[pick], set(episodes) - chosen, conflicts)
    return total / splits


def conflict_labels(runs: Runs, scene_name: str) -> dict[str, bool]:
    """Whether each run's episode is a conflict, from its shipped suite (the id's prefix)."""
    scene = load_scene(scene_name)
    ids = {m.episode for epochs in runs.values() for ms in epochs.values() for m in ms}
    labels = {}
    for suite in sorted({i.rsplit("-", 1)[0] for i in ids}):
        labels.update({e.id: bool(e.conflict) for e in load_suite(suite, scene)})
    missing = ids - set(labels)
    if missing:
        raise InputError(scene_name, "episode", f"not in its suites: {sorted(missing)[:3]}")
    return labels


def rates(c: np.ndarray) -> str:
    """'contact % (late / conflicts), failure %' of a `counts` array."""
    pct = 100 * c[:3] / max(c[3], 1)
    return f"{pct[0] + pct[1]:.1f} % ({pct[0]:.1f} / {pct[1]:.1f}) | {pct[2]:.1f} %"


def main(argv: list[str]) -> int:
    """Print the table for the recipes named on the command line."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("recipes", nargs="+", metavar="NAME=FOLDER[,FOLDER...]")
    ap.add_argument("--splits", type=int, default=400)
    ap.add_argument("--fraction", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--pattern", default=PATTERN)
    ap.add_argument("--scene", default="doorway")
    args = ap.parse_args(argv)
    if not 0 < args.fraction < 1 or args.splits < 1:
        ap.error("--fraction must lie in (0, 1) and --splits be at least 1")
    try:
        groups = set(re.compile(args.pattern).groupindex)
    except re.error as err:
        ap.error(f"--pattern: {err}")
    if not {"model", "epoch"} <= groups:
        ap.error("--pattern needs the named groups (?P<model>...) and (?P<epoch>...)")
    rng = np.random.default_rng(args.seed)
    print(
        "| recipe | model | pick: contact (late human / conflicts) | pick: failure | mean epoch: contact | mean epoch: failure |"
    )
    print("|---|---|---|---|---|---|")
    for recipe in args.recipes:
        name, sep, folders = recipe.partition("=")
        if not sep or not folders:
            ap.error(f"expected NAME=FOLDER[,FOLDER...], got {recipe!r}")
        runs = load_recipe(folders.split(","), args.pattern)
        conflicts = conflict_labels(runs, args.scene)
        picks, means = [], []
        for model in sorted(runs):
            epochs = runs[model]
            episodes = {m.episode for ms in epochs.values() for m in ms}
            picks.append(split_picks(epochs, conflicts, rng, args.splits, args.fraction))
            means.append(np.mean([counts(ms, episodes, conflicts) for ms in epochs.values()], axis=0))
            print(f"| {name} | {model} | {rates(picks[-1])} | {rates(means[-1])} |")
        worst = max(picks, key=lambda c: (c[0] + c[1]) / max(c[3], 1))
        print(f"| {name} | all {len(picks)} | {rates(sum(picks))} | {rates(sum(means))} |")
        print(f"| {name} | worst model | {rates(worst)} | | |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
