"""Closest approaches explained: replay, point of no return, cause, figure; DAgger corrections."""

import numpy as np
import pytest
from PIL import Image

from smedirl.agents import ExpertPolicy, OrcaBackoffPolicy, OrcaPolicy
from smedirl.corrections import CorrectionConfig, correction_times, record_corrections, stall_times, takeover_times
from smedirl.demos import Demo
from smedirl.diagnose import KEEP, closest_approach, diagnose_run, replay
from smedirl.episodes import Episode, Human, load_suite
from smedirl.metrics import surface_gap, surface_gaps
from smedirl.scene import load_scene
from smedirl.sim import Takeover, TrajectoryLog, load_log, run_episode
from smedirl.viz.closest import plot_closest_approaches


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


@pytest.fixture(scope="module")
def close_call(scene):
    """A test conflict on which plain ORCA comes within contact distance of the human and
    still gets through (a short run)."""
    for ep in load_suite("test", scene):
        log, _ = replay(scene, ep, OrcaPolicy(), seed=0, run=0)
        if ep.conflict and surface_gap(log).min() < 0.1 and log.meta["outcome"]["status"] == "success":
            return ep
    pytest.fail("no close call of orca on test")


def test_replay_is_the_run_and_keeps_every_policy_call(scene, close_call):
    log, moments = replay(scene, close_call, OrcaPolicy(), seed=0, run=0)
    again, _ = replay(scene, close_call, OrcaPolicy(), seed=0, run=0)
    assert np.array_equal(log.robot_position, again.robot_position)
    assert len(moments) == int(np.ceil((len(log.time) - 1) / 2))
    assert all(m.reward is None for m in moments)  # orca has no reward map
    first = moments[1]
    assert np.allclose(first.robot, log.robot_position[2]) and first.time == pytest.approx(0.2)


def test_diagnosis_finds_the_point_of_no_return_and_a_cause(scene, close_call, tmp_path):
    d = diagnose_run(scene, close_call, "orca", seed=0, run=0)
    gap = surface_gap(d.log)
    assert d.closest == pytest.approx(d.log.time[np.argmin(gap)]) and d.human == 0
    assert d.no_return is not None and d.no_return <= d.closest
    assert surface_gap(d.correction).min() >= KEEP  # the expert from there keeps its distance
    k = int(round(d.no_return / 0.1))
    assert np.array_equal(d.correction.robot_position[: k + 1], d.log.robot_position[: k + 1])
    assert surface_gap(d.expert).min() > 0.45  # the expert's own run keeps its distance
    assert d.cause in ("orca", "waiting spot", "timing")
    plot_closest_approaches(scene, [("orca", d)], tmp_path / "c.png")
    assert Image.open(tmp_path / "c.png").size[0] > 1000


def test_takeover_times_span_the_approach():
    gap = np.concatenate([np.linspace(3.0, 0.0, 31), np.linspace(0.0, 3.0, 31)])
    cfg = CorrectionConfig(near=2.0, every=0.6)
    times = takeover_times(gap, 0.1, 0.2, cfg)
    assert times[0] == pytest.approx(1.0)  # first below 2.0 m at step 11 (1.1 s), on the 0.2 s period
    assert times[-1] <= 3.0 and np.all(np.diff(times) > 0)
    assert takeover_times(np.full(10, 2.5), 0.1, 0.2, cfg) == []
    few = takeover_times(gap, 0.1, 0.2, CorrectionConfig(near=2.0, every=0.6, max_takeovers=2))
    assert few == times[-2:]


def test_stall_times_find_the_learner_standing_after_its_closest_approach():
    cfg = CorrectionConfig(stall_seconds=1.0, max_stall_takeovers=3)
    walk = np.stack([np.linspace(0, 3, 31), np.zeros(31)], axis=1)  # 3 s at 1 m/s
    frozen = np.concatenate([walk, np.repeat(walk[-1:], 60, axis=0)])  # then stands for 6 s
    goal = np.array([6.0, 0.0])
    times = stall_times(frozen, goal, 10, 0.1, 0.2, cfg)
    assert len(times) == 3 and 3.8 <= times[0] <= 4.0  # once it moved < 0.1 m in 1 s, at most 3
    assert np.allclose(np.diff(times), 1.0)  # one per second
    assert stall_times(frozen, goal, 80, 0.1, 0.2, cfg) == [8.0, 9.0]  # only after the closest approach, to the end
    assert stall_times(frozen, walk[-1] + 0.3, 10, 0.1, 0.2, cfg) == []  # standing at its goal: arriving
    assert stall_times(walk, goal, 0, 0.1, 0.2, cfg) == []  # never still


def test_corrections_are_expert_runs_labelled_after_their_takeover(scene, close_call, tmp_path):
    fixes = record_corrections(scene, [close_call], "orca", 0, tmp_path, CorrectionConfig(runs=1, every=1.0), workers=1)
    assert fixes and all(isinstance(f, Demo) for f in fixes)
    for f in fixes:
        assert f.label_until == pytest.approx(f.label_from + 2.0)
        t = np.arange(0, 100) * 0.1
        mask = f.labelled(t)
        assert mask[int(round(f.label_from * 10))] and not mask[: int(round(f.label_from * 10))].any()
        assert (tmp_path / f.file).exists()


def test_a_wider_near_distance_corrects_the_learner_earlier_in_its_approach(scene, close_call, tmp_path):
    def first_takeover(near: float) -> float:
        cfg = CorrectionConfig(runs=1, every=0.6, near=near, max_stall_takeovers=0)
        return min(
            f.label_from
            for f in record_corrections(scene, [close_call], "orca", 0, tmp_path / str(near), cfg, workers=1)
        )

    assert first_takeover(3.5) < first_takeover(2.0) < first_takeover(1.0)


def test_corrections_replay_the_learner_up_to_the_takeover_bit_for_bit(scene, close_call, tmp_path):
    cfg = CorrectionConfig(runs=1, every=1.0)
    fixes = record_corrections(scene, [close_call], "orca-backoff", 0, tmp_path, cfg, workers=1)
    assert len(fixes) >= 2
    for f in fixes:  # each kept log is the takeover run of the learner itself, replanning
        again = run_episode(
            scene, close_call, OrcaBackoffPolicy(), seed=0, run=f.run, takeover=Takeover(ExpertPolicy(), f.label_from)
        )
        kept = load_log(tmp_path / f.file)
        assert np.array_equal(kept.robot_position, again.robot_position)
        assert np.array_equal(kept.human_position, again.human_position)
        assert kept.meta["policy"] == again.meta["policy"] == "orca-backoff"


def test_diagnose_command_writes_table_and_figure(scene, close_call, tmp_path, capsys):
    from smedirl.cli import main
    from smedirl.episodes import write_suite

    suite = tmp_path / "one.yaml"
    write_suite(suite, scene, [close_call])
    out = tmp_path / "diag"
    assert (
        main(
            [
                "diagnose",
                "--policy",
                "orca",
                "--episodes",
                str(suite),
                "--runs",
                "1",
                "--worst",
                "1",
                "--figure",
                "1",
                "--workers",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    table = (out / "diagnosis.md").read_text()
    assert f"| {close_call.id} | 0 |" in table and "Causes:" in table
    header, row = (out / "diagnosis.csv").read_text().splitlines()[:2]
    assert dict(zip(header.split(","), row.split(",")))["human"] == "0"
    assert (out / "closest_approaches.png").stat().st_size > 10_000 and (out / "metrics.csv").exists()
    assert main(["diagnose", "--policy", "orca", "--worst", "0", "--out", str(tmp_path / "x")]) == 2
    assert "--worst" in capsys.readouterr().err and not (tmp_path / "x").exists()


def _log(robot, humans, goal=(9.0, 0.0)) -> TrajectoryLog:
    """A hand-made log: robot [S, 2] and humans [S, N, 2] positions 0.1 s apart, radii 0.3 m."""
    s, n = humans.shape[:2]
    meta = {"radii": {"robot": 0.3, "human": 0.3}, "episode": {"robot": {"goal": list(goal)}}}
    zeros = np.zeros((s, 2))
    return TrajectoryLog(
        np.arange(s) * 0.1, robot, zeros, np.zeros(s), humans, np.zeros((s, n, 2)), np.zeros((s, n)), robot, meta
    )


def test_the_distance_is_to_the_nearest_human_and_the_closest_one_is_named():
    t = np.arange(31) * 0.1
    robot = np.stack([t * 3.0, np.zeros_like(t)], axis=1)  # 0 to 9 m along x
    humans = np.stack(
        [
            np.stack([np.full_like(t, 1.0), np.full_like(t, 2.0)], axis=1),  # stands 2 m north of x = 1
            np.stack([np.full_like(t, 6.0), np.full_like(t, 1.0)], axis=1),  # stands 1 m north of x = 6
        ],
        axis=1,
    )
    log = _log(robot, humans)
    gaps = surface_gaps(log)
    assert gaps.shape == (31, 2)
    assert gaps[0, 0] == pytest.approx(np.hypot(1.0, 2.0) - 0.6) and gaps[20, 1] == pytest.approx(1.0 - 0.6)
    assert np.array_equal(surface_gap(log), gaps.min(axis=1))
    assert closest_approach(log) == (20, 1)  # at x = 6 m, t = 2 s, human 1
    cfg = CorrectionConfig(near=2.0, every=0.6)
    times = correction_times(log, 0.1, 0.2, cfg)
    assert times[0] == 0.0 and times[-1] <= 2.0 + 1e-9  # near human 0 from the start, up to the closest approach
    alone = _log(robot, humans[:, 1:])
    assert correction_times(alone, 0.1, 0.2, cfg)[0] == pytest.approx(1.2)  # human 1 alone: near from x = 3.6 m


@pytest.fixture(scope="module")
def crowded_call(scene, close_call):
    """The close call with a second human first in the list, standing in a far corner."""
    corner = Human([-4.2, -3.2], [-4.2, -3.1], 0.0, 1.0)
    return Episode("crowded", close_call.robot_start, close_call.robot_goal, (corner, *close_call.humans), True)


def test_diagnosis_of_a_crowd_names_the_human_it_came_close_to(scene, crowded_call, tmp_path):
    d = diagnose_run(scene, crowded_call, "orca", seed=0, run=0)
    gaps = surface_gaps(d.log)
    assert gaps.shape[1] == 2 and d.human == 1  # the conflict human, not the one in the corner
    assert d.closest == pytest.approx(d.log.time[np.argmin(gaps[:, 1])])
    assert all(m.humans.shape == (2, 2) for m in d.moments)
    if d.correction is not None:
        assert surface_gaps(d.correction).min() >= KEEP  # every human kept out of the intimate zone
    plot_closest_approaches(scene, [("orca", d)], tmp_path / "c.png")
    assert Image.open(tmp_path / "c.png").size[0] > 1000
