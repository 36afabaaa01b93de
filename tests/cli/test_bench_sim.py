"""`smedirl bench sim|expert --humans N`: their episodes and figures (never timed), and the option's checks."""

import pytest

import smedirl.bench
from smedirl.agents import make_policy
from smedirl.bench import BENCH_EPISODES, BENCHMARKS, bench_episodes, bench_expert, bench_sim
from smedirl.cli import main
from smedirl.episodes import load_suite
from smedirl.sim import SimConfig, run_episode


def test_one_human_is_the_test_suite_and_more_are_a_fixed_draw():
    scene, episodes = bench_episodes(1)
    assert [e.to_dict() for e in episodes] == [e.to_dict() for e in load_suite("test", scene)]
    _, three = bench_episodes(3)
    assert len(three) == BENCH_EPISODES and {len(e.humans) for e in three} == {3}
    assert [e.to_dict() for e in three] == [e.to_dict() for e in bench_episodes(3)[1]]  # the same every time
    assert [e.conflict for e in three[:4]] == [True, False, True, False]


def test_the_figures_of_a_short_run_with_two_humans():
    figures = bench_sim(min_steps=1, humans=2)
    assert figures["humans per episode"] == 2 and figures["episodes x runs"] == BENCH_EPISODES
    assert figures["simulated steps"] >= BENCH_EPISODES
    assert figures["steps/s (simulation loop)"] > 0 and figures["steps/s (whole runs incl. log + solo human)"] > 0


def test_the_expert_benchmark_times_every_act_of_its_runs(monkeypatch):
    """Two episodes with two humans: one timed act per policy period of the expert's own runs."""
    scene, episodes = bench_episodes(2)
    monkeypatch.setattr(smedirl.bench, "bench_episodes", lambda humans: (scene, episodes[:2]))
    figures = bench_expert(humans=2)
    every = SimConfig().policy_every
    periods = [-(-(len(run_episode(scene, ep, make_policy("expert")).time) - 1) // every) for ep in episodes[:2]]
    assert figures["humans per episode"] == 2 and figures["episodes"] == 2
    assert figures["acts"] == sum(periods)
    assert 0 < figures["act ms (median)"] <= figures["act ms (p95)"]
    assert figures["s per run (mean)"] * 1e3 * 2 >= figures["act ms (median)"] * figures["acts"] / 2


def test_the_humans_option_reaches_the_sim_benchmark(monkeypatch, capsys):
    calls = []
    monkeypatch.setitem(BENCHMARKS, "sim", lambda humans: calls.append(humans) or {"humans per episode": humans})
    assert main(["bench", "sim", "--humans", "4"]) == 0 and calls == [4]
    assert main(["bench", "sim"]) == 0 and calls == [4, 1]
    assert capsys.readouterr().out.splitlines() == ["humans per episode  4", "humans per episode  1"]
    monkeypatch.setitem(BENCHMARKS, "expert", lambda humans: calls.append(("expert", humans)) or {"n": humans})
    assert main(["bench", "expert", "--humans", "3"]) == 0 and calls[-1] == ("expert", 3)


@pytest.mark.parametrize(
    "value, why", [("0", "must be in [1, 4], got 0"), ("5", "must be in [1, 4], got 5"), ("two", "expected an int")]
)
def test_a_humans_count_outside_one_to_four_is_refused(value, why, capsys):
    assert main(["bench", "sim", "--humans", value]) == 2
    assert f"error: argument --humans: {why}" in capsys.readouterr().err


def test_only_the_sim_expert_and_replan_benchmarks_take_humans(monkeypatch, capsys):
    monkeypatch.setitem(BENCHMARKS, "irl", lambda: pytest.fail("ran"))
    assert main(["bench", "irl", "--humans", "2"]) == 2
    assert (
        capsys.readouterr().err
        == "smedirl: error: <input>: field '--humans': only the sim, expert and replan benchmarks take it, not irl\n"
    )


def test_the_replan_benchmark_replans_with_every_human_of_its_episode(monkeypatch):
    from smedirl import bench

    seen = []
    monkeypatch.setattr(bench, "_act_times", lambda policy, observations, repeats: seen.append(observations) or [1.0])
    figures = bench.bench_replan(repeats=1, humans=3)
    assert figures["humans"] == 3 and all(o.human_position.shape == (3, 2) for o in seen[0])
