"""Every Markdown table and report the commands write, built by one helper (`markdown_table`).

The evaluation summary (`simulate`/`evaluate`), the study's report (`reproduce`: per policy,
per learned method and seed, where its contacts fall, checkpoint selection), the data-scaling
table (`scaling`) and the closest-approach diagnosis (`diagnose`). Conflict-episode times
follow the paper's figure: a run that fails counts with the timeout (120 s) as its time, so a
policy that deadlocks cannot look fast by succeeding rarely. With several humans per run, the
distance terms are the nearest human's, the human time the last human's arrival and the human
delay the largest of the humans' (docs/metrics.md).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from smedirl.metrics import MOTION_RATES, SUMMARY_RATES, EpisodeMetrics
from smedirl.sim import SimConfig

if TYPE_CHECKING:
    from smedirl.study import StudyConfig


def _median(values) -> float:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    return float(np.median(v)) if len(v) else float("nan")


def conflict_runs(
    metrics: list[EpisodeMetrics], policies: set[str], conflicts: set[str], timeout: float
) -> tuple[list[float], list[float]]:
    """Robot and human time (s; the last human's arrival) of every run of `policies` on a conflict
    episode, failures = timeout."""
    ms = [m for m in metrics if m.policy in policies and m.episode in conflicts]
    return ([m.robot_time if m.success else timeout for m in ms], [m.human_time if m.success else timeout for m in ms])


def conflict_times(
    metrics: list[EpisodeMetrics], policies: set[str], conflicts: set[str], timeout: float
) -> tuple[float, float]:
    """Median robot and human time (s) of `policies`' runs on conflict episodes, failures = timeout."""
    robot, human = conflict_runs(metrics, policies, conflicts, timeout)
    return _median(robot), _median(human)


def expert_ratios(metrics: list[EpisodeMetrics], policy: str, expert: str = "expert") -> list[float]:
    """The robot's time over the expert's on each (episode, run) where both succeeded."""
    ref = {(m.episode, m.run): m.robot_time for m in metrics if m.policy == expert and m.success}
    return [
        m.robot_time / ref[(m.episode, m.run)]
        for m in metrics
        if m.policy == policy and m.success and (m.episode, m.run) in ref
    ]


MANNERS_HEAD = [
    "success",
    "collisions",
    "contact",
    "min distance (m)",
    "intrusion",
    "intimate time (s)",
    "personal time (s)",
    "human delay (s)",
    "time vs expert",
]


def manners_cells(metrics: list[EpisodeMetrics], policies: set[str]) -> list[str]:
    """Table cells of `policies`' runs pooled: success and contact rate, collisions, median min
    distance, mean intrusion and zone times, median human delay and time against the expert.

    Intrusion and zone times are means over runs (a median would hide rare close passes)."""
    ms = [m for m in metrics if m.policy in policies]
    ratio = _median(r for p in policies for r in expert_ratios(metrics, p))
    return [
        f"{100 * np.mean([m.success for m in ms]):.0f} %",
        str(sum(m.collision for m in ms)),
        f"{100 * np.mean([m.contact for m in ms]):.0f} %",
        f"{_median(m.min_distance for m in ms):.2f}",
        f"{100 * np.mean([m.intrusion for m in ms]):.1f} %",
        f"{np.mean([m.intimate_time for m in ms]):.2f}",
        f"{np.mean([m.personal_time for m in ms]):.2f}",
        f"{_median(m.human_delay for m in ms if m.success):.2f}",
        f"{ratio:.2f}",
    ]


def markdown_table(head: list[str], rows: list[list[str]]) -> str:
    """A Markdown table: the header cells, a rule, one line per row of cells."""
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(map(str, row)) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def policy_table(metrics: list[EpisodeMetrics], conflicts: set[str], timeout: float) -> str:
    """Markdown: per policy its manners (`manners_cells`), deadlocks, conflict times, plan deviation."""
    head = [
        "policy",
        *MANNERS_HEAD,
        "deadlock ever",
        "conflict robot time (s)",
        "conflict human time (s)",
        "plan deviation (m)",
    ]
    rows = []
    for policy in dict.fromkeys(m.policy for m in metrics):
        ms = [m for m in metrics if m.policy == policy]
        rt, ht = conflict_times(metrics, {policy}, conflicts, timeout)
        rows.append(
            [
                policy,
                *manners_cells(metrics, {policy}),
                f"{100 * np.mean([m.deadlock_ever for m in ms]):.0f} %",
                f"{rt:.1f}",
                f"{ht:.1f}",
                f"{_median(m.plan_deviation for m in ms):.3f}",
            ]
        )
    return markdown_table(head, rows)


def method_table(metrics: list[EpisodeMetrics], models: dict[str, list[str]], seeds: Sequence[int] = ()) -> str:
    """Markdown: per learned method one row per seed (its manners; `models`: method -> its
    policies, those of the training `seeds`, by default 0, 1, ...), then the seeds pooled."""
    rows = []
    for method, policies in models.items():
        named = seeds or range(len(policies))
        rows += [[method, str(k), *manners_cells(metrics, {policy})] for k, policy in zip(named, policies)]
        rows.append([method, "pooled", *manners_cells(metrics, set(policies))])
    return markdown_table(["method", "seed", *MANNERS_HEAD], rows)


def contact_table(metrics: list[EpisodeMetrics], models: dict[str, list[str]], conflict: dict[str, bool | None]) -> str:
    """Markdown: per learned model (every seed), success and contacts on the conflict and on the
    non-conflict episodes apart (by the episodes' `conflict` label, `conflict[episode id]`;
    unlabelled ones count in neither), and the episodes its contacts fell in, most first."""
    rows = []
    for policy in (p for policies in models.values() for p in policies):
        ms = [m for m in metrics if m.policy == policy]
        cells = []
        for label in (True, False):
            group = [m for m in ms if conflict.get(m.episode) is label]
            n = len(group)
            success = f"{100 * np.mean([m.success for m in group]):.0f} % of {n}" if n else "-"
            cells += [success, f"{sum(m.contact for m in group)} of {n}" if n else "-"]
        by_episode = Counter(m.episode for m in ms if m.contact).most_common()
        rows.append([policy, *cells, ", ".join(f"{e} ({k})" for e, k in by_episode) or "none"])
    head = ["model", "conflicts: success", "conflicts: contact", "non-conflicts: success", "non-conflicts: contact"]
    return markdown_table([*head, "runs with contact, by episode"], rows)


def summary_table(summary: dict[str, dict]) -> str:
    """An evaluation summary (`smedirl.metrics.summarize`) as Markdown, one row per policy.

    Intrusion and the zone times are means over runs, so that rare close passes show.
    """
    head = [
        "policy",
        "runs",
        "success",
        "collision",
        "contact",
        "timeout",
        "deadlock ever",
        "stuck at end",
        "robot time (s)",
        "human time (s)",
        "human delay (s)",
        "min distance (m)",
        "intrusion",
        "intimate time (s)",
        "personal time (s)",
    ]
    rows = []
    for policy, s in summary.items():
        cells = [policy, str(s["runs"])] + [f"{100 * s[f'{k}_rate']:.0f} %" for k in SUMMARY_RATES]
        cells += [_fmt(s[k]["median"]) for k in ("robot_time", "human_time", "human_delay", "min_distance")]
        cells += [_pct(s["intrusion"]["mean"])] + [_fmt(s[k]["mean"]) for k in ("intimate_time", "personal_time")]
        rows.append(cells)
    return markdown_table(head, rows)


def motion_table(summary: dict[str, dict]) -> str:
    """The summary's motion and yielding terms (docs/metrics.md) as Markdown, one row per policy:
    medians over runs, rates as shares of runs."""
    head = ["policy", "failure to progress", "robot through first", "robot wait (s)", "stalled (s)", "SPL"]
    head += ["min time to collision (s)", "space compliance", "clearing distance (m)", "mean speed (m/s)"]
    medians = ("wait_time", "stalled_time", "spl", "min_ttc", "space_compliance", "clearing_min", "robot_speed_mean")
    rows = []
    for policy, s in summary.items():
        cells = [policy] + [f"{100 * s[f'{k}_rate']:.0f} %" for k in MOTION_RATES]
        rows.append(cells + [_fmt(s[k]["median"]) for k in medians])
    return markdown_table(head, rows)


def selection_table(selection: list[dict]) -> str:
    """The study's checkpoint candidates on its selection suite and which was selected."""
    head = ["model", "checkpoint", "polite", "success", "contact", "held-out stay accuracy", "selected"]
    rows = [
        [
            r["model"],
            r["checkpoint"],
            f"{100 * r['polite']:.0f} %",
            f"{100 * r['success']:.0f} %",
            f"{100 * r['contact']:.0f} %",
            f"{r['val_stay_accuracy']:.2f}",
            "yes" if r.get("selected") else "",
        ]
        for r in selection
    ]
    return markdown_table(head, rows)


def scaling_table(rows: list[dict]) -> str:
    """The data-scaling study (`smedirl.study.run_scaling`): one row per (size, model)."""
    head = [
        "demos",
        "model",
        "selection success",
        "test success",
        "test collisions",
        "test contact",
        "test min distance (m)",
        "test intrusion",
    ]
    return markdown_table(
        head,
        [
            [
                r["demos"],
                r["model"],
                f"{100 * r['selection_success']:.0f} %",
                f"{100 * r['test_success']:.0f} %",
                r["test_collisions"],
                f"{100 * r['test_contact']:.0f} %",
                f"{r['test_min_distance']:.2f}",
                f"{100 * r['test_intrusion']:.1f} %",
            ]
            for r in rows
        ],
    )


def diagnosis_table(rows: list[dict]) -> str:
    """`smedirl diagnose`'s closest approaches, one row per diagnosed run."""
    head = ["episode", "run", "min distance (m)", "closest at (s)", "point of no return (s)", "lead (s)", "cause"]
    return markdown_table(
        head,
        [
            [
                r["episode"],
                r["run"],
                f"{r['min_distance']:.2f}",
                f"{r['closest_time']:.1f}",
                _seconds(r["no_return_time"]),
                _seconds(r["lead_time"]),
                r["cause"],
            ]
            for r in rows
        ],
    )


def study_recipe(cfg: StudyConfig, resolution: float) -> str:
    """One paragraph: how the study's models were made, selected and reported."""
    t = cfg.train
    aware = (
        f"human-aware: kept {t.extrapolate_clearance * resolution:g} m from the human's path"
        if t.extrapolate_clearance > 0
        else "human-blind as the paper's"
    )
    fixes = f"{cfg.corrections} round(s) of `{cfg.teacher}` corrections; " if cfg.corrections else ""
    pool = "every epoch" if cfg.candidates == "every" else "the final and best-stay epochs"
    return (
        f"Seed {cfg.seed}; {cfg.demos} `{cfg.teacher}` demonstrations on `{cfg.demo_episodes}`; features "
        f"`{cfg.dataset.features}`; training seeds {', '.join(map(str, cfg.seeds))} per method, {t.epochs} epochs, "
        f"counter-stop threshold {t.stop_threshold} s, extrapolated demonstrations within "
        f"{t.extrapolate_radius * resolution:g} m (S-MEDIRL), {aware}; {fixes}"
        f"{'sampled' if cfg.sample_plan else 'most likely'} plans of {cfg.plan_horizon} steps at "
        f"deployment; checkpoints selected among {pool} on `{cfg.val_episodes}` x {cfg.val_runs} runs; "
        f"reported on `{cfg.episodes}` x {cfg.runs} runs."
    )


def study_report(result: dict, cfg: StudyConfig, figures: list[str], total: float) -> str:
    """`report.md` of `smedirl reproduce` from `run_study`'s result (figures: relative paths)."""
    metrics = result["metrics"]
    conflicts = {e.id for e in result["episodes"] if e.conflict}
    lines = [
        "# smedirl reproduce",
        "",
        study_recipe(cfg, result["scene"].window.resolution),
        "",
        "## Learned methods (every seed counts)",
        "",
        "Contact: runs whose min surface distance to the nearest human fell below 0.10 m; intrusion:",
        "mean share of the run inside 0.45 m of one (Hall's intimate zone); intimate / personal time:",
        "mean seconds inside 0.45 m / 1.2 m; time vs expert: the median of the robot's time over the",
        "expert's on the same runs.",
        "",
        method_table(metrics, result["method_policies"], cfg.seeds),
        "## Where the contacts fall",
        "",
        "Each learned model's runs on the conflict episodes (designed to meet in the door) and on the",
        "others (the human starts late), apart.",
        "",
        contact_table(metrics, result["method_policies"], {e.id: e.conflict for e in result["episodes"]}),
        "## Every policy",
        "",
        "Conflict times count a failed run as 120 s, as the paper's figure does (the human time is the",
        "last human's arrival); human delay, the largest of a run's humans', is the median over",
        "successful runs; plan deviation is how far ORCA had to depart from the plan.",
        "",
        policy_table(metrics, conflicts, SimConfig().timeout),
        f"## Checkpoint selection on {cfg.val_episodes}",
        "",
        f"`{cfg.val_episodes}` x {cfg.val_runs} runs. Polite: runs that succeed without contact; the most polite",
        "candidate is selected (ties: the higher success, then the later epoch).",
        "",
        selection_table(result["selection"]),
        "## Figures",
        "",
        *[f"- {p}" for p in figures],
        "",
        "## Stage timings",
        "",
        *[f"- {stage}: {seconds:.1f} s" for stage, seconds in result["timings"].items()],
        f"- total: {total:.1f} s",
        "",
    ]
    return "\n".join(lines)


def worst_seed(metrics: list[EpisodeMetrics], seeds: list[str]) -> tuple[float, float]:
    """(success, contact) of the worst of a variant's seeds (policy labels): its lowest success
    and its highest contact rate, each over that seed's runs."""
    rates = [
        (np.mean([m.success for m in ms]), np.mean([m.contact for m in ms]))
        for ms in ([m for m in metrics if m.policy == seed] for seed in seeds)
    ]
    return float(min(r[0] for r in rates)), float(max(r[1] for r in rates))


def scene_tables(report: dict) -> str:
    """One scene's evaluation: per learned variant a row per seed and pooled, then each
    baseline's row (policy names as given)."""
    metrics, variants = report["metrics"], report["policies"]
    learned = {label for labels in variants.values() for label in labels}
    baselines = [p for p in dict.fromkeys(m.policy for m in metrics) if p not in learned]
    rows = [[p, *manners_cells(metrics, {p})] for p in baselines]
    return method_table(metrics, variants) + "\n" + markdown_table(["baseline", *MANNERS_HEAD], rows)


def cross_scene_summary(reports: dict[str, dict]) -> str:
    """Per scene: every learned variant's worst seed (success / contact) and each baseline's."""
    variants = list(dict.fromkeys(v for r in reports.values() for v in r["policies"]))
    rows, baselines = [], []
    for scene, r in reports.items():
        learned = {label for labels in r["policies"].values() for label in labels}
        baselines = [p for p in dict.fromkeys(m.policy for m in r["metrics"]) if p not in learned]
        cells = [_rates(*worst_seed(r["metrics"], r["policies"][v])) if v in r["policies"] else "-" for v in variants]
        cells += [_rates(*worst_seed(r["metrics"], [b])) for b in baselines]
        rows.append([scene, *cells])
    return markdown_table(["scene", *[f"{v}: worst seed" for v in variants], *baselines], rows)


def _rates(success: float, contact: float) -> str:
    return f"{100 * success:.0f} % / {100 * contact:.0f} %"


def cross_scene_report(result: dict, cfg: StudyConfig, total: float) -> str:
    """`report.md` of `smedirl study` from `run_cross_scene`'s result."""
    scenes = result["scenes"]
    lines = [
        "# smedirl study",
        "",
        f"Scenes: {', '.join(f'`{s}`' for s in scenes)}. " + study_recipe(cfg, next(iter(scenes.values())).resolution),
        "Per scene, each learned variant's seeds are listed, then pooled; the models \"without this",
        "scene\" were trained and selected without it. The summary gives the worst seed's success / contact.",
        "",
        "## Summary (success / contact; the worst seed counts)",
        "",
        cross_scene_summary(result["reports"]),
    ]
    if result["social_force"]:
        lines += ["### With social-force humans", "", cross_scene_summary(result["social_force"])]
    for name, report in result["reports"].items():
        lines += [f"## {name}", "", scene_tables(report)]
        if name in result["social_force"]:
            lines += [f"### {name} with social-force humans", "", scene_tables(result["social_force"][name])]
    lines += [
        "## Checkpoint selection on val",
        "",
        selection_table(result["selection"]),
        "## Stage timings",
        "",
        *[f"- {stage}: {seconds:.1f} s" for stage, seconds in result["timings"].items()],
        f"- total: {total:.1f} s",
        "",
    ]
    return "\n".join(lines)


def _fmt(x) -> str:
    return "n/a" if x is None else f"{x:.2f}"


def _pct(x) -> str:
    return "n/a" if x is None else f"{100 * x:.1f} %"


def _seconds(x: float | None) -> str:
    return "none" if x is None else f"{x:.1f}"


def tune_table(rows: list[dict], names: list[str], seeds: int, best: str | None) -> str:
    """`smedirl tune`'s ranking: one row per trial (best first) with its settings, the score
    (the worst seed's val success) and each seed's val success / contact / median min distance."""
    head = ["rank", "trial", *names, "seeds", "score (worst seed)"] + [f"seed {k}" for k in range(seeds)]
    lines = []
    for i, r in enumerate(rows, 1):
        per_seed = [
            "-"
            if r[f"s{k}_success"] is None
            else f"{_pct(r[f's{k}_success'])} / {_pct(r[f's{k}_contact'])} / {r[f's{k}_min_distance']:.2f} m"
            for k in range(seeds)
        ]
        done = r["seeds_done"] or 0
        state = f"{done}" + ("" if done == seeds else " (stopped)" if not r["error"] else " (failed)")
        score = "-" if r["worst_success"] is None else _pct(r["worst_success"])
        lines.append([i, r["trial"], *(_setting(r[n]) for n in names), state, score, *per_seed])
    note = (
        f"The best complete trial's settings: `{best}` (`smedirl reproduce --config {best}`)."
        if best
        else ("No trial finished every seed.")
    )
    return (
        "# smedirl tune: trials ranked on val\n\n"
        "Each seed's cell: val success / contact rate / median minimum distance to the nearest human.\nA trial "
        "scores its worst seed's success (ties: its lower contact); `stopped`: cut by successive\n"
        "halving over seeds (ASHA) after scoring below its peers.\n\n"
        + markdown_table(head, lines)
        + "\n"
        + note
        + "\n"
    )


def _setting(x) -> str:
    """A searched setting's value: floats to 4 significant digits, lists comma-separated."""
    if isinstance(x, (list, tuple)):
        return ",".join(map(str, x))
    return f"{x:.4g}" if isinstance(x, float) else str(x)
