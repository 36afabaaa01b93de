"""The privileged expert: success without delaying the human, clean waits out of the door,
determinism, and its space-time dynamic program on tiny synthetic grids."""

import numpy as np
import pytest

from smedirl.agents import ExpertPolicy, make_policy
from smedirl.agents.spacetime import (
    BLOCKED,
    PersonalSpace,
    SpaceTimeGrid,
    backup,
    backward_values,
    best_move,
    cost_to_go,
    interpolate,
    make_moves,
)
from smedirl.episodes import Episode, Human, load_suite
from smedirl.metrics import episode_metrics
from smedirl.scene import Grid, load_scene
from smedirl.sim import Takeover, WaypointReplay, run_episode

CONFLICTS = ("test-03", "test-05", "test-09")
FREE = "test-02"


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


@pytest.fixture(scope="module")
def episodes(scene):
    return {e.id: e for e in load_suite("test", scene)}


@pytest.fixture(scope="module")
def logs(scene, episodes):
    """One run of the expert on three conflicts and one free crossing of the test suite."""
    return {i: run_episode(scene, episodes[i], make_policy("expert"), seed=0, run=0) for i in CONFLICTS + (FREE,)}


def still_stretches(positions: np.ndarray, dt: float, tol: float = 0.05, seconds: float = 1.0):
    """(first, last) step of every stretch of >= `seconds` in which the robot stays within `tol`."""
    out, i = [], 0
    while i < len(positions):
        j = i
        while j + 1 < len(positions) and np.linalg.norm(positions[j + 1] - positions[i]) < tol:
            j += 1
        if (j - i) * dt >= seconds:
            out.append((i, j))
        i = j + 1
    return out


def test_the_set_holds_three_conflicts_and_a_free_crossing(episodes):
    assert [episodes[i].conflict for i in CONFLICTS + (FREE,)] == [True, True, True, False]


@pytest.mark.parametrize("episode", CONFLICTS + (FREE,))
def test_expert_succeeds_without_delaying_the_human(logs, episode):
    m = episode_metrics(logs[episode])
    assert m.success and not m.collision
    assert m.human_delay < 1.0
    assert m.min_distance > 0.0


def test_expert_waits_still_while_the_human_passes(scene, logs):
    """Some >= 1 s stop (moving < 0.05 m) spans the moment the human crosses the door."""
    log = logs["test-05"]
    side = np.array([scene.door.side(p) for p in log.human_position[:, 0]])
    crossing = int(np.argmax(side != side[0]))
    stops = still_stretches(log.robot_position, log.dt)
    assert any(i <= crossing <= j for i, j in stops)


@pytest.mark.parametrize("episode", CONFLICTS)
def test_expert_never_waits_in_the_door(scene, logs, episode):
    """Every stop of >= 1 s before the robot's goal is well clear of the door (> 0.8 m)."""
    log = logs[episode]
    goal = np.asarray(log.meta["episode"]["robot"]["goal"])
    for i, j in still_stretches(log.robot_position, log.dt):
        if np.linalg.norm(log.robot_position[i] - goal) > 0.3:
            assert np.linalg.norm(log.robot_position[i : j + 1] - scene.door.center, axis=1).min() > 0.8


def test_expert_goes_first_when_there_is_time(scene, logs):
    """Without a conflict the robot crosses the door before the human does."""
    log = logs[FREE]

    def crossing(path):
        side = np.array([scene.door.side(p) for p in path])
        return int(np.argmax(side != side[0]))

    assert crossing(log.robot_position) < crossing(log.human_position[:, 0])


def test_expert_is_deterministic(scene, episodes, logs):
    again = run_episode(scene, episodes["test-03"], ExpertPolicy(), seed=0, run=0)
    assert np.array_equal(again.robot_position, logs["test-03"].robot_position)
    assert np.array_equal(again.waypoint, logs["test-03"].waypoint)


def test_expert_taking_over_far_from_the_start_plans_around_where_the_robot_is(scene):
    """A learner that wandered 2.7 m off the start-goal line (farther than the grid's margin)
    hands over: the expert's grid covers the robot there, and it drives on to the goal (a
    grid around the start would hold it still, every move being off the grid)."""
    ep = Episode(
        "wander", np.array([-2.5, 0.0]), np.array([2.5, 0.0]), (Human(np.array([3.5, 3.0]), np.array([3.5, 2.0])),)
    )
    expert = ExpertPolicy()
    log = run_episode(
        scene, ep, WaypointReplay("learner", [(-2.5, -2.7)] * 15), jitter=0, takeover=Takeover(expert, 3.0)
    )
    here = log.robot_position[30]
    assert here[1] < -2.6  # where the expert took over: 2.6 m and more below start and goal
    assert expert.st is not None and expert.st.grid.contains(expert.st.grid.to_cell(here[None]))[0]
    assert log.meta["outcome"]["status"] == "success"


def test_expert_keeps_off_its_goal_while_a_human_walks_through_it(scene):
    """The goal lies on the human's way: the expert waits aside until the human has passed,
    rather than arriving first and standing in its way."""
    ep = Episode(
        "goal-on-the-way",
        np.array([-2.5, 1.2]),
        np.array([-1.2, 0.0]),
        (Human(np.array([2.5, 0.0]), np.array([-3.0, 0.0])),),
    )
    log = run_episode(scene, ep, ExpertPolicy(), jitter=0)
    assert log.meta["outcome"]["status"] == "success"
    assert episode_metrics(log).min_distance >= 0.45


def test_an_expert_blind_to_start_times_expects_a_standing_human_to_start_now(scene):
    """`expert?starts=now`: a human who stands until 3 s is predicted walking from the first
    period on; the privileged expert predicts it standing until 3 s. Both are named by their spec."""
    from smedirl.sim import Simulation

    human = Human(np.array([2.0, 0.0]), np.array([-2.5, 0.0]), delay=3.0)
    sim = Simulation(scene, Episode("late", np.array([-2.5, 0.0]), np.array([2.5, 0.0]), (human,)))
    predicted = {}
    for spec in ("expert", "expert?starts=now"):
        policy = make_policy(spec)
        policy.reset(sim.task())
        predicted[spec] = policy._predict(sim.observation(privileged=True))[0]  # [layers + 1, 2]
        assert policy.name == spec
    period = sim.task().policy_period
    known, blind = predicted["expert"], predicted["expert?starts=now"]
    standing = int(round(3.0 / period))
    assert np.allclose(known[: standing + 1], [2.0, 0.0])  # stands until its start time
    assert not np.allclose(known[standing + 2], [2.0, 0.0])
    assert blind[1, 0] == pytest.approx(2.0 - period, abs=0.03)  # walks west at 1 m/s from now on


@pytest.mark.parametrize(
    "spec, why",
    [
        ("expert?starts=later", "starts: must be one of known, now"),
        ("expert?cell=0", "cell: must be in"),
        ("expert?sigma=1", "unknown or repeated option 'sigma'"),
        ("expert:somewhere", "takes no target"),
    ],
)
def test_a_bad_expert_option_names_the_option_and_the_spec(spec, why):
    from smedirl.errors import InputError

    with pytest.raises(InputError, match=why) as err:
        make_policy(spec)
    assert "field 'policy'" in str(err.value) and spec.partition("?")[0] in str(err.value)


def test_expert_needs_the_privileged_observation(scene, episodes):
    from smedirl.sim import Simulation

    sim = Simulation(scene, episodes[FREE])
    policy = make_policy("expert")
    assert policy.privileged
    policy.reset(sim.task())
    with pytest.raises(ValueError, match="privileged"):
        policy.act(sim.observation(privileged=False))


# --- the dynamic program on tiny synthetic grids (0.1 m cells, 0.2 s layers, moves <= 2 cells)


def tiny(free: np.ndarray, goal: tuple[int, int]) -> SpaceTimeGrid:
    offsets, move_cost = make_moves(0.1, 0.26, distance_weight=0.1, motion_weight=0.05)
    grid = Grid(0.0, 0.0, 0.1, *free.shape)
    return SpaceTimeGrid(grid, free, goal, 0.2, offsets, move_cost)


def naive_cost_to_go(st: SpaceTimeGrid) -> np.ndarray:
    """Bellman-Ford with plain loops over cells and moves: the oracle for `cost_to_go`."""
    rows, cols = st.free.shape
    v = np.full((rows, cols), BLOCKED)
    v[st.goal] = 0.0
    for _ in range(rows * cols):
        new = v.copy()
        for i in range(rows):
            for j in range(cols):
                if (i, j) == st.goal:
                    continue
                best = BLOCKED
                for (di, dj), c in zip(st.offsets, st.move_cost):
                    a, b = i + di, j + dj
                    if 0 <= a < rows and 0 <= b < cols and st.free[a, b]:
                        best = min(best, st.period + c + v[a, b])
                new[i, j] = min(best, BLOCKED)
        if np.array_equal(new, v):
            return v
        v = new
    raise AssertionError("no convergence")


def rollout(st: SpaceTimeGrid, values: np.ndarray, costs: np.ndarray, start) -> list[tuple[int, int]]:
    """Follow `best_move` layer by layer: the plan's cells at layers 0..L."""
    cells = [tuple(start)]
    for k in range(len(costs)):
        step = st.offsets[best_move(st, cells[-1], costs[k] + values[k + 1])]
        cells.append((cells[-1][0] + int(step[0]), cells[-1][1] + int(step[1])))
    return cells


@pytest.fixture
def room() -> SpaceTimeGrid:
    free = np.ones((6, 11), dtype=bool)
    free[0:4, 4:6] = False  # a wall (as thick as the longest move) with a gap at the bottom
    return tiny(free, (0, 10))


def test_static_cost_to_go_matches_a_naive_loop(room):
    v = cost_to_go(room)
    np.testing.assert_allclose(v, naive_cost_to_go(room))
    assert np.all(v[room.free] < BLOCKED)


def test_without_a_human_the_plan_is_the_shortest_path(room):
    """Zero occupancy cost: every layer's value is the static one and the plan realises it."""
    terminal = cost_to_go(room)
    costs = np.zeros((12,) + room.free.shape)
    values = backward_values(room, terminal, costs)
    assert np.array_equal(values[0], terminal)
    cells = rollout(room, values, costs, (0, 0))
    arrival = cells.index(room.goal)
    assert all(c == room.goal for c in cells[arrival:])
    length = sum(np.hypot(a[0] - b[0], a[1] - b[1]) * 0.1 for a, b in zip(cells, cells[1:]))
    expected = arrival * (room.period + 0.05) + 0.1 * length
    assert terminal[0, 0] == pytest.approx(expected)
    assert all(room.free[c] for c in cells)


def test_a_blocked_cell_in_space_time_forces_a_wait():
    """A corridor whose next two cells are occupied for 4 layers: stand still, then go."""
    free = np.zeros((3, 11), dtype=bool)
    free[1] = True
    st = tiny(free, (1, 10))
    costs = np.zeros((12, 3, 11))
    costs[:4, 1, 1:3] = 50.0  # layers 1..4
    values = backward_values(st, cost_to_go(st), costs)
    cells = rollout(st, values, costs, (1, 0))
    assert [c[1] for c in cells[:10]] == [0, 0, 0, 0, 0, 2, 4, 6, 8, 10]
    unblocked = np.broadcast_to(cost_to_go(st), values.shape)
    assert rollout(st, unblocked, np.zeros_like(costs), (1, 0)).index((1, 10)) == 5


def test_a_human_passing_the_goal_moves_the_robot_off_it_and_back():
    """Time stops at the goal but the occupancy cost does not: a robot at its goal steps off
    it while a human stands on it (layers 3..5), and comes back."""
    free = np.ones((3, 11), dtype=bool)
    st = tiny(free, (1, 10))
    costs = np.zeros((12, 3, 11))
    costs[2:5, 1, 8:11] = 50.0  # the human's body on the goal and its neighbours, layers 3..5
    values = backward_values(st, cost_to_go(st), costs)
    cells = rollout(st, values, costs, (1, 10))
    assert cells[0] == cells[-1] == (1, 10)
    assert all(costs[k - 1][c] == 0 for k, c in enumerate(cells) if k)  # never where the human is
    assert 0 < values[0][st.goal] < 50.0  # stepping aside costs time, far less than standing in the way
    assert rollout(st, values, np.zeros_like(costs), (1, 10)) != cells


def test_interpolate_is_exact_on_a_linear_map():
    grid = Grid(0.0, 0.0, 0.1, 4, 5)
    centres = grid.cell_centers()
    field = 2.0 * centres[..., 0] - 3.0 * centres[..., 1]
    points = np.array([[0.12, 0.07], [0.31, 0.22], [0.05, 0.05]])
    np.testing.assert_allclose(interpolate(grid, field, points), 2.0 * points[:, 0] - 3.0 * points[:, 1])


def test_personal_space_cost():
    ps = PersonalSpace(contact=0.6, weight=1.0, sigma=0.35, overlap=0.75, penalty=50.0)
    human = np.array([[0.0, 0.0]])
    points = np.array([[0.5, 0.0], [0.8, 0.0], [0.0, 0.6 + 0.35 * 3.1]])
    cost = ps.cost(points, human)[0]
    assert cost[0] == pytest.approx(51.0)  # inside contact: full weight plus the overlap penalty
    assert cost[1] == pytest.approx(np.exp(-0.5 * (0.2 / 0.35) ** 2))
    assert cost[2] == 0.0


def layer_by_layer(st: SpaceTimeGrid, terminal: np.ndarray, costs: np.ndarray) -> np.ndarray:
    """The backward recursion with one backup per layer, no shortcut."""
    values = [terminal]
    for k in range(len(costs) - 1, -1, -1):
        values.insert(0, backup(st, costs[k] + values[0]))
    return np.stack(values)


def test_repeated_layers_skip_their_backup_and_keep_every_bit():
    """A corridor: a human walks in, stands in the way for 20 layers (equal costs, but the
    values keep changing, waiting being worth less the longer it lasts), then has gone (8
    layers of no cost, whose values settle at once): the values are those of the full
    recursion, bit for bit, also with one standing layer changed."""
    free = np.zeros((3, 11), dtype=bool)
    free[1] = True
    st = tiny(free, (1, 10))
    standing = np.zeros((3, 11))
    standing[1, 5:7] = 2.0
    walking = [np.roll(standing, k - 3, axis=1) for k in range(3)]
    costs = np.stack(walking + [standing] * 20 + [np.zeros_like(standing)] * 8)
    terminal = cost_to_go(st)
    expected = layer_by_layer(st, terminal, costs)
    assert not np.array_equal(expected[15], expected[16])  # equal costs alone do not settle
    assert np.array_equal(backward_values(st, terminal, costs), expected)
    changed = costs.copy()
    changed[10, 1, 0] += 1e-9
    assert np.array_equal(backward_values(st, terminal, changed), layer_by_layer(st, terminal, changed))


def test_personal_space_of_a_standing_human_is_priced_once_with_the_same_bits():
    ps = PersonalSpace(contact=0.6)
    rng = np.random.default_rng(3)
    points = rng.uniform(-2, 2, size=(7, 9, 2))
    humans = np.array([[0.0, 0.0], [0.1, 0.05], [0.1, 0.05], [0.1, 0.05], [0.3, -0.2], [0.0, 0.0], [0.0, 0.0]])
    one_by_one = np.stack([ps.cost(points, h[None])[0] for h in humans])
    assert np.array_equal(ps.cost(points, humans), one_by_one)
