"""Random episodes in scenes with regions and routes, and in scenes with neither regions nor passages."""

import numpy as np
import pytest

from smedirl.agents import make_policy
from smedirl.demos import random_episodes
from smedirl.episodes import EpisodeDistribution, load_suite, meeting_point, sample_episode
from smedirl.metrics import episode_metrics
from smedirl.scene import load_scene, path_field
from smedirl.sim import run_episode

HEADER = """format: smedirl-scene
version: 1
name: rooms
resolution: 0.1
bounds: [0, 8, 0, 4]
robot_radius: 0.3
human_radius: 0.3
"""
WALLS = """obstacles:
  - {name: south, kind: wall, polygon: [[3.8, 0], [4.2, 0], [4.2, 1.5], [3.8, 1.5]]}
  - {name: north, kind: wall, polygon: [[3.8, 2.5], [4.2, 2.5], [4.2, 4], [3.8, 4]]}
"""
ROUTES = """passages:
  - {name: gap, center: [4, 2], width: 1.0, wall_direction: [0, 1]}
regions:
  - {name: west, polygon: [[0.5, 0.5], [3, 0.5], [3, 3.5], [0.5, 3.5]]}
  - {name: east, polygon: [[5, 0.5], [7.5, 0.5], [7.5, 3.5], [5, 3.5]]}
"""


def _scene(tmp_path, text):
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    return load_scene(path)


def test_route_episodes_run_both_ways_and_meet_in_the_passage(tmp_path):
    scene = _scene(tmp_path, HEADER + ROUTES + WALLS)
    west, east = scene.regions
    rng = np.random.default_rng(1)
    seen = set()
    for k in range(12):
        ep = sample_episode(scene, rng, f"e{k}", conflict=True)
        a, b = (west, east) if west.contains(ep.robot_start[None])[0] else (east, west)
        seen.add(a.name)
        assert b.contains(ep.robot_goal[None])[0] and b.contains(ep.humans[0].start[None])[0]
        assert a.contains(ep.humans[0].goal[None])[0]
        gap = scene.door.center
        robot_at = path_field(scene, 0.3, gap).distance_at(ep.robot_start) / 1.3
        human_at = ep.humans[0].delay + path_field(scene, 0.3, gap).distance_at(ep.humans[0].start) / ep.humans[0].speed
        assert -0.3 < human_at - robot_at < 0.6  # the conflict lag, -0.2..0.5 s, and rounding
    assert seen == {"west", "east"}


def test_a_plain_map_draws_anywhere_free_at_least_min_travel_apart(tmp_path):
    scene = _scene(tmp_path, HEADER + WALLS)
    assert not scene.passages and not scene.regions
    rng = np.random.default_rng(2)
    for k in range(8):
        ep = sample_episode(scene, rng, f"e{k}", conflict=bool(k % 2), dist=EpisodeDistribution(min_travel=4.0))
        assert np.linalg.norm(ep.robot_goal - ep.robot_start) >= 4.0
        assert np.linalg.norm(ep.humans[0].start - ep.robot_goal) <= 1.6 + 1e-9


def test_the_meeting_point_is_the_passage_on_the_way_else_the_midpoint(tmp_path):
    hallway = load_scene("hallway")
    start, goal = np.array([-6.0, 0.0]), np.array([6.0, 1.0])
    assert meeting_point(hallway, start, goal) == pytest.approx(hallway.door.center)
    plain = _scene(tmp_path, HEADER + "obstacles:\n  - {name: post, polygon: [[7.8, 3.8], [8, 3.8], [8, 4]]}\n")
    mid = meeting_point(plain, np.array([1.0, 1.0]), np.array([7.0, 1.0]))
    assert mid == pytest.approx([4.0, 1.0], abs=0.1)


def test_random_demo_episodes_on_a_scene_that_ships_no_suites(tmp_path):
    """`smedirl demos --episodes random` on a plain map: nothing held out to avoid, still drawn."""
    scene = _scene(tmp_path, HEADER + WALLS)
    episodes = random_episodes(scene, 3, seed=4)
    assert len({ep.id for ep in episodes}) == 3


@pytest.mark.parametrize("name", ["hallway", "corner", "junction"])
def test_the_expert_crosses_a_conflict_of_every_corridor_scene(name):
    """The first train conflict, one run (the full figure, x 5 runs on every suite, is in the README)."""
    scene = load_scene(name)
    episode = next(ep for ep in load_suite("train", scene) if ep.conflict)
    m = episode_metrics(run_episode(scene, episode, make_policy("expert"), seed=0, run=0), scene)
    assert m.success and m.human_delay <= 0.2
