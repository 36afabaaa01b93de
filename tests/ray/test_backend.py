"""`--backend ray`: the same jobs as Ray tasks give the same bytes, the same errors, the same bar."""

from __future__ import annotations

import sys

import pytest

from smedirl.cli import main
from smedirl.parallel import Backend, parallel_map

pytest.importorskip("ray")
sys.path.insert(0, str(__import__("conftest").IO_TESTS))
from workers import ERRORS, fail_at_three, square  # noqa: E402


def test_simulate_on_ray_writes_the_same_metrics_and_logs_as_local(local_ray, two_episodes, tmp_path):
    outs = {}
    for kind in ("local", "ray"):
        outs[kind] = tmp_path / kind
        args = ["simulate", "--episodes", str(two_episodes), "--policy", "orca", "--policy", "expert"]
        assert main([*args, "--runs", "2", "--workers", "2", "--backend", kind, "--out", str(outs[kind])]) == 0
    assert (outs["ray"] / "metrics.csv").read_bytes() == (outs["local"] / "metrics.csv").read_bytes()
    logs = sorted(p.relative_to(outs["local"]) for p in outs["local"].rglob("*.npz"))
    assert len(logs) == 2 * 2 * 2
    assert logs == sorted(p.relative_to(outs["ray"]) for p in outs["ray"].rglob("*.npz"))
    for log in logs:
        assert (outs["ray"] / log).read_bytes() == (outs["local"] / log).read_bytes()


@pytest.mark.parametrize("chunksize", [1, 3])
def test_results_come_back_in_order_in_chunks_and_under_a_limit(local_ray, chunksize):
    jobs = list(range(40))  # 40 jobs on 2 CPUs: chunks of up to 5
    ray_backend = Backend("ray")
    assert parallel_map(square, jobs, 1, chunksize=chunksize, backend=ray_backend) == [x * x for x in jobs]
    assert parallel_map(square, jobs, None, chunksize=chunksize, backend=ray_backend) == [x * x for x in jobs]
    assert parallel_map(square, [], backend=ray_backend) == []


@pytest.mark.parametrize("kind", sorted(ERRORS))
def test_a_tasks_error_arrives_as_the_local_pools_does(local_ray, kind):
    jobs = [(i, kind) for i in range(8)]
    errors = []
    for backend in (Backend("local"), Backend("ray")):
        with pytest.raises(Exception) as caught:
            parallel_map(fail_at_three, jobs, workers=2, backend=backend)
        errors.append((type(caught.value).__name__, str(caught.value)))
    assert errors[0] == errors[1]
    assert "Ray" not in errors[1][1] and "\n" not in errors[1][1]


def test_the_progress_bar_counts_every_job(local_ray, capsys):
    parallel_map(square, list(range(5)), chunksize=2, desc="squaring", backend=Backend("ray"))
    err = capsys.readouterr().err
    assert "squaring" in err and "5/5" in err


def test_demos_on_ray_are_the_files_recorded_locally(local_ray, tmp_path):
    outs = {}
    for kind in ("local", "ray"):
        outs[kind] = tmp_path / kind
        args = ["demos", "--episodes", "train", "--count", "4", "--seed", "2", "--workers", "2"]
        assert main([*args, "--backend", kind, "--out", str(outs[kind])]) == 0
    files = sorted(p.name for p in outs["local"].glob("[dm]*"))  # the demos and their manifest
    assert len(files) == 5 and files == sorted(p.name for p in outs["ray"].glob("[dm]*"))
    for name in files:
        assert (outs["ray"] / name).read_bytes() == (outs["local"] / name).read_bytes()
