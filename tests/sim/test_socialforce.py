"""The social force human: its forces against the equations worked by hand, and its walk."""

import math

import numpy as np
import pytest

from smedirl.episodes import Episode, Human, load_suite
from smedirl.metrics import episode_metrics
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation, human_solo_times, run_episode
from smedirl.sim import socialforce as sf
from standing import Stand

P = sf.SocialForceParams()


def open_space(x: float, y: float) -> float:
    """A clearance field with no wall near."""
    return 50.0


def test_repulsion_of_a_standing_walker_is_radial():
    """y = 0: b = |r| and -grad V = V0 / sigma exp(-|r| / sigma) r / |r|."""
    f = sf.agent_force(np.array([0.6, 0.0]), np.zeros(2), P)
    assert f == pytest.approx([2.1 / 0.3 * math.exp(-0.6 / 0.3), 0.0])


def test_repulsion_of_a_walker_stepping_towards_us():
    """r = (1, 0), y = (0.5, 0): |r| + |r - y| = 1.5, b = sqrt(1.5^2 - 0.5^2) / 2 = sqrt(2) / 2,
    grad b = 1.5 (x + x) / (4 b)."""
    b = math.sqrt(2) / 2
    expected = 2.1 / 0.3 * math.exp(-b / 0.3) * 1.5 * 2 / (4 * b)
    assert sf.agent_force(np.array([1.0, 0.0]), np.array([0.5, 0.0]), P) == pytest.approx([expected, 0.0])


def test_repulsion_is_minus_the_gradient_of_the_potential():
    """Against central differences of V(b(r)) at an oblique offset and step."""

    def potential(r, y):
        b = 0.5 * math.sqrt((np.hypot(*r) + np.hypot(*(r - y))) ** 2 - np.hypot(*y) ** 2)
        return 2.1 * math.exp(-b / 0.3)

    r, y, h = np.array([0.8, -0.5]), np.array([0.3, 0.2]), 1e-6
    grad = [(potential(r + h * e, y) - potential(r - h * e, y)) / (2 * h) for e in np.eye(2)]
    assert sf.agent_force(r, y, P) == pytest.approx(-np.array(grad), rel=1e-6)


def test_walls_push_by_helbing_farkas_vicsek():
    away = np.array([0.0, 1.0])
    assert sf.wall_force(0.1, away, P) == pytest.approx([0.0, 25.0 * math.exp(-0.1 / 0.08)])


def test_forces_from_behind_weigh_half():
    ahead = np.array([1.0, 0.0])
    from_front = np.array([-1.0, 0.0])  # pushed back: the source is ahead
    from_behind = np.array([1.0, 0.0])
    assert sf.view_weight(ahead, from_front, P) == 1.0
    assert sf.view_weight(ahead, from_behind, P) == 0.5
    side = np.array([math.cos(math.radians(95)), math.sin(math.radians(95))])  # source at 95 degrees
    assert sf.view_weight(ahead, -side, P) == 1.0
    assert sf.view_weight(ahead, -np.array([math.cos(math.radians(105)), math.sin(math.radians(105))]), P) == 0.5


def test_alone_in_the_open_it_relaxes_to_its_desired_velocity():
    v, desired = np.array([0.2, 0.0]), np.array([1.0, 0.5])
    f = sf.acceleration(np.zeros(2), v, desired, [], open_space, 0.3, P)
    assert f == pytest.approx((desired - v) / 0.5)
    x, v2 = sf.step(np.zeros(2), v, f, 5.0, 0.1, open_space, 0.3)
    assert v2 == pytest.approx(v + f * 0.1) and x == pytest.approx(v2 * 0.1)


def test_speed_is_capped():
    x, v = sf.step(np.zeros(2), np.array([1.0, 0.0]), np.array([100.0, 0.0]), 1.3, 0.1, open_space, 0.3)
    assert np.hypot(*v) == pytest.approx(1.3)


def test_a_step_into_a_wall_slides_along_it():
    def wall_below(x, y):
        return y  # a wall along y = 0

    x, v = sf.step(np.array([0.0, 0.35]), np.array([1.0, -1.0]), np.zeros(2), 5.0, 0.1, wall_below, 0.3)
    assert v == pytest.approx([1.0, 0.0], abs=1e-6) and x[1] == pytest.approx(0.35)


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def test_it_walks_around_a_standing_robot(scene):
    """A robot standing in its lane, in the open room: the social force human steps round it
    without touching and still arrives."""

    ep = Episode("block", [-2.0, -0.3], [-2.0, -0.3], (Human([-3.4, -0.3], [-0.9, -0.3], 0.0, 1.0),))
    log = run_episode(scene, ep, Stand(), SimConfig(human_model="social-force", timeout=15), jitter=0)
    m = episode_metrics(log)
    assert not m.collision and m.min_distance > 0.0
    assert np.abs(log.human_position[:, 0, 1] + 0.3).max() > 0.1  # it stepped aside
    assert log.human_position[-1, 0] == pytest.approx([-0.9, -0.3], abs=0.2)


def test_every_shipped_human_reaches_its_goal_alone(scene):
    """Through the 1.0 m door, with the walls' push: the train configurations."""
    for ep in load_suite("train", scene):
        assert all(map(math.isfinite, human_solo_times(scene, ep, SimConfig(human_model="social-force"))))


def test_the_robot_sees_it_in_the_rvo_world(scene):
    free = Episode("free", [-2.5, 1.0], [2.5, 0.5], (Human([2.5, -0.6], [-2.5, -0.6], 0.0, 1.0),))
    sim = Simulation(scene, free, SimConfig(human_model="social-force"))
    for _ in range(5):
        sim.advance(tuple(sim.episode.robot_start))
    hx, hy, hvx, hvy = sim.world.state(sim.walkers[0].index)
    assert (hx, hy, hvx, hvy) == pytest.approx(tuple(sim.human_states[sim.step_index, 0]))
