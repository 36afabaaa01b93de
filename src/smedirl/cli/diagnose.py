"""`smedirl diagnose`: where a policy loses its distance to the humans, with pictures.

    smedirl diagnose --policy irl-sample:RUN?horizon=20 --episodes test --runs 5 --out DIR

Simulates the policy on the suite, takes its `--worst` runs by min surface distance and
replays each (`smedirl.diagnose`): the closest approach (to the nearest human; diagnosis.csv's
`human` column is that human's index in the episode's `humans` list, from 0), the point of no
return (the latest moment from which the expert, taking over, still keeps every human out of
the intimate zone), the cause (waiting spot, timing or ORCA). Writes DIR/diagnosis.md and
diagnosis.csv (one row per diagnosed run), DIR/closest_approaches.png (the first `--figure` of them), and the
simulation's metrics.csv, summary.json, summary.md and logs/.
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

from smedirl.cli import example
from smedirl.cli.common import POLICY_HELP, add_out_args, add_world_args, backend, load_world, staged
from smedirl.cli.config_flags import bounded
from smedirl.evaluation import evaluate, policy_label
from smedirl.io_utils import atomic_write_text, write_csv
from smedirl.report import diagnosis_table


def register(sub: argparse._SubParsersAction) -> None:
    """Add the `diagnose` sub-command."""
    p = sub.add_parser(
        "diagnose",
        help="explain a policy's closest approaches to the humans",
        description=__doc__,
        epilog=example(
            "smedirl diagnose --policy irl-sample:runs/s-medirl?horizon=20 --episodes test --out runs/diagnose"
        ),
    )
    add_world_args(p)
    p.add_argument("--policy", required=True, help=POLICY_HELP)
    p.add_argument(
        "--worst", type=bounded(int, "[1, 10000]"), default=10, help="runs to diagnose (smallest min distance)"
    )
    p.add_argument("--figure", type=bounded(int, "[0, 20]"), default=3, help="of those, runs drawn in the figure")
    add_out_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Simulate, diagnose the worst runs, write the table and the figure."""
    from smedirl.diagnose import Diagnosis, diagnose_run, worst_runs
    from smedirl.viz.closest import plot_closest_approaches

    scene, episodes, config = load_world(args)
    by_id = {e.id: e for e in episodes}
    with staged(args, "diagnose") as tmp:
        metrics = evaluate(
            scene, episodes, [args.policy], args.runs, args.seed, tmp, config, args.workers, backend=backend(args)
        )
        rows: list[dict] = []
        drawn: list[tuple[str, Diagnosis]] = []
        for episode, run_index, gap in worst_runs(metrics, policy_label(args.policy), args.worst):
            d = diagnose_run(scene, by_id[episode], args.policy, args.seed, run_index, config)
            rows.append(
                {
                    "episode": episode,
                    "run": run_index,
                    "min_distance": round(gap, 3),
                    "closest_time": d.closest,
                    "human": d.human,
                    "no_return_time": d.no_return,
                    "lead_time": None if d.no_return is None else round(d.closest - d.no_return, 1),
                    "cause": d.cause,
                }
            )
            if len(drawn) < args.figure:
                drawn.append((f"{episode} run {run_index}", d))
        _write_tables(tmp, rows, policy_label(args.policy))
        if drawn:
            plot_closest_approaches(scene, drawn, tmp / "closest_approaches.png")
    print((args.out / "diagnosis.md").read_text(), end="")
    return 0


def _write_tables(out: Path, rows: list[dict], label: str) -> None:
    write_csv(out / "diagnosis.csv", rows)
    counts = Counter(r["cause"] for r in rows)
    causes = "Causes: " + ", ".join(f"{k} {v}" for k, v in counts.most_common())
    atomic_write_text(out / "diagnosis.md", f"# Closest approaches of {label}\n\n{diagnosis_table(rows)}\n{causes}\n")
