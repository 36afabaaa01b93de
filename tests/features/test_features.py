"""Feature maps and targets: known positions land in known cells, channels in order."""

import numpy as np
import pytest

from smedirl.features import Channel, FeatureSet, irl_free, rasterize
from smedirl.scene import Grid, load_scene
from smedirl.targets import action_path, cell_steps, demo_targets


@pytest.fixture(scope="module")
def scene():
    return load_scene("doorway")


def _cell(scene, p):
    return tuple(scene.window.to_cell(np.asarray(p)))


def test_paper_channels_in_documented_order():
    names = [c.value for c in FeatureSet.PAPER.channels]
    assert names == [
        "rgb_r",
        "rgb_g",
        "rgb_b",
        "robot_past",
        "human_past",
        "human_heading",
        "human_speed",
        "robot_goal",
    ]
    assert len(FeatureSet.IMPROVED.channels) == 10


def test_social_is_the_paper_set_plus_the_human_future_and_shows_a_standing_human(scene):
    assert FeatureSet.SOCIAL.channels == (*FeatureSet.PAPER.channels, Channel.HUMAN_FUTURE)
    robot = np.array([[-2.0, -1.0], [-1.9, -1.0]])
    standing = np.array([[[0.5, 0.2]], [[0.5, 0.2]]])  # [S, N = 1, 2]
    goal = np.array([2.0, -1.5])
    paper = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.PAPER)
    social = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.SOCIAL)
    assert np.array_equal(social[:8], paper)
    hc = _cell(scene, standing[-1, 0])
    speed = FeatureSet.PAPER.channels.index(Channel.HUMAN_SPEED)
    assert paper[speed][hc] == 0.0  # the paper's encoding cannot see a standing human's body
    assert social[8][hc] == pytest.approx(1.0)  # its future channel does, at its true radius
    body = np.argwhere(social[8] > 0)
    reach = np.abs(body - np.array(hc)).max()
    assert 2 <= reach <= 3  # 0.3 m radius at 0.1 m cells, nothing further ahead: it stands


def test_contact_draws_the_human_future_out_to_where_the_robots_centre_would_touch_it(scene):
    """`contact`: the paper's channels, then HUMAN_CONTACT: the same sweep as HUMAN_FUTURE with
    the human's radius plus the robot's (every cell centre within 0.6 m of a standing human)."""
    assert FeatureSet.CONTACT.channels == (*FeatureSet.PAPER.channels, Channel.HUMAN_CONTACT)
    robot = np.array([[-2.0, -1.0], [-1.9, -1.0]])
    standing = np.array([[[0.5, 0.2]], [[0.5, 0.2]]])
    goal = np.array([2.0, -1.5])
    social = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.SOCIAL)
    contact = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.CONTACT)
    assert np.array_equal(contact[:8], social[:8])
    gap = np.linalg.norm(scene.window.cell_centers() - standing[-1, 0], axis=-1)
    assert np.array_equal(contact[8] > 0, gap <= scene.human_radius + scene.robot_radius)
    assert np.array_equal(social[8] > 0, gap <= scene.human_radius)
    assert (contact[8] >= social[8]).all() and (contact[8] > social[8]).sum() > 50


def test_facing_sweeps_the_contact_disk_where_a_standing_human_faces(scene):
    """`facing`: the `contact` channels, then HUMAN_FACING: HUMAN_CONTACT's sweep of a human
    walking WALK_SPEED along its heading, so a standing human shows the way it will go."""
    assert FeatureSet.FACING.channels == (*FeatureSet.CONTACT.channels, Channel.HUMAN_FACING)
    robot = np.array([[-2.0, -1.0], [-1.9, -1.0]])
    standing = np.array([[[0.5, 0.2]], [[0.5, 0.2]]])
    goal = np.array([2.0, -1.5])
    contact = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.CONTACT)
    east = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.FACING, None, np.array([0.0]))
    assert np.array_equal(east[:9], contact)
    walking = np.array([[[0.4, 0.2]], [[0.5, 0.2]]])  # 1 m/s toward +x
    assert np.array_equal(east[9], rasterize(scene, robot, walking, goal, 0.1, FeatureSet.CONTACT)[8])
    ahead, behind = _cell(scene, [1.5, 0.2]), _cell(scene, [-0.5, 0.2])
    assert east[9][ahead] > 0 and east[9][behind] == 0
    west = rasterize(scene, robot, standing, goal, 0.1, FeatureSet.FACING, None, np.array([np.pi]))
    assert west[9][ahead] == 0 and west[9][behind] > 0
    with pytest.raises(ValueError, match="human_heading"):
        rasterize(scene, robot, standing, goal, 0.1, FeatureSet.FACING)


def test_guided_adds_the_slope_toward_a_goal_beyond_the_window():
    """In an office window whose goal lies two rooms on, the goal progress rises along the
    corridor toward the goal, is 0 at the robot's cell and -1 off the free space."""
    office = load_scene("office")
    assert FeatureSet.GUIDED.channels == (*FeatureSet.SOCIAL.channels, Channel.GOAL_PROGRESS)
    w, robot, goal = office.windows[1], np.array([[7.85, 3.95]]), np.array([19.0, 13.8])
    human = np.array([[[20.0, 20.0]]])
    f = rasterize(office, robot, human, goal, 0.1, FeatureSet.GUIDED, w)
    assert np.array_equal(f[:9], rasterize(office, robot, human, goal, 0.1, FeatureSet.SOCIAL, w))
    progress = f[9]
    assert not w.contains(w.to_cell(goal)) and progress[tuple(w.to_cell(robot[0]))] == pytest.approx(0.0)
    assert np.all(progress[~irl_free(office, w)] == -1.0)  # the path field's free space is within irl_free
    row = w.to_cell(np.array([0.0, 7.65]))[0]  # the corridor along the window's top, toward the goal
    corridor = progress[row][irl_free(office, w)[row]]
    assert len(corridor) > 40 and np.all(np.diff(corridor) > 0) and 0 < corridor[-1] <= 1


def test_known_positions_land_in_the_right_cells(scene):
    robot = np.array([[-2.0, -1.0], [-1.5, -1.0], [-1.0, -0.5]])
    human = np.array([[2.0, 0.5], [1.9, 0.5]])  # walking west at 1 m/s
    goal = np.array([2.0, -1.5])
    f = rasterize(scene, robot, human[:, None], goal, 0.1, FeatureSet.PAPER)
    ch = {c: f[k] for k, c in enumerate(FeatureSet.PAPER.channels)}
    assert f.shape == (8, 60, 60) and f.dtype == np.float32
    visited = {tuple(c) for c in np.argwhere(ch[Channel.ROBOT_PAST] == 1)}
    assert visited == {_cell(scene, p) for p in robot}
    assert {tuple(c) for c in np.argwhere(ch[Channel.HUMAN_PAST] == 1)} == {_cell(scene, p) for p in human}
    hc = _cell(scene, human[-1])
    assert ch[Channel.HUMAN_SPEED][hc] == pytest.approx(1.0)
    assert ch[Channel.HUMAN_HEADING][hc] == pytest.approx(1.0)  # heading pi, /pi
    assert ch[Channel.HUMAN_SPEED][hc[0] + 4, hc[1]] == 0  # outside the 2-cell disk
    gc = _cell(scene, goal)
    assert ch[Channel.ROBOT_GOAL][gc] == 1 and ch[Channel.ROBOT_GOAL].sum() == 21  # radius-2 disk
    for k in range(3):  # standardised per channel
        assert abs(f[k].mean()) < 1e-3 and f[k].std() == pytest.approx(1.0, abs=1e-3)


def test_improved_channels(scene):
    robot = np.array([[-2.0, 0.0], [-1.9, 0.0]])
    human = np.array([[2.0, 0.0], [1.9, 0.0]])
    f = rasterize(scene, robot, human[:, None], np.array([2.0, 0.0]), 0.1, FeatureSet.IMPROVED)
    ch = {c: f[k] for k, c in enumerate(FeatureSet.IMPROVED.channels)}
    assert ch[Channel.ROBOT_RECENT][_cell(scene, robot[-1])] == pytest.approx(1.0)
    assert ch[Channel.ROBOT_RECENT][_cell(scene, robot[0])] == pytest.approx(np.exp(-0.1 / 2.0))
    assert ch[Channel.HUMAN_VX][_cell(scene, human[-1])] == pytest.approx(-1.0)
    # the predicted human path extends west (towards the door), not east
    assert ch[Channel.HUMAN_FUTURE][_cell(scene, [1.0, 0.0])] > 0
    assert ch[Channel.HUMAN_FUTURE][_cell(scene, [2.8, 0.0])] == 0
    gd = ch[Channel.GOAL_DISTANCE]
    assert gd[_cell(scene, [2.0, 0.0])] < 0.02 and gd[_cell(scene, [-2.0, 0.0])] > 0.6
    assert np.array_equal(ch[Channel.FREE] > 0, irl_free(scene))


def _channels(f, feature_set):
    return {c: f[k] for k, c in enumerate(feature_set.channels)}


#: Three humans' last two positions (0.1 s apart): one walking west, one north, one standing.
CROWD = np.array([[[2.0, 0.5], [-1.0, -2.0], [1.5, -2.0]], [[1.9, 0.5], [-1.0, -1.9], [1.5, -2.0]]])


def test_every_human_shows_on_every_human_channel(scene):
    robot = np.array([[-2.0, 1.0], [-1.9, 1.0]])
    goal = np.array([2.0, -1.5])
    paper = _channels(rasterize(scene, robot, CROWD, goal, 0.1, FeatureSet.PAPER), FeatureSet.PAPER)
    past = {tuple(c) for c in np.argwhere(paper[Channel.HUMAN_PAST] == 1)}
    assert past == {_cell(scene, p) for p in CROWD.reshape(-1, 2)}
    west, north, standing = (_cell(scene, p) for p in CROWD[-1])
    assert paper[Channel.HUMAN_HEADING][west] == pytest.approx(1.0)  # pi / pi
    assert paper[Channel.HUMAN_HEADING][north] == pytest.approx(0.5)  # pi/2 / pi
    assert paper[Channel.HUMAN_SPEED][west] == pytest.approx(1.0) and paper[Channel.HUMAN_SPEED][
        north
    ] == pytest.approx(1.0)
    assert paper[Channel.HUMAN_SPEED][standing] == 0.0 and paper[Channel.HUMAN_HEADING][standing] == 0.0
    assert (paper[Channel.HUMAN_SPEED] > 0).sum() == 2 * 21  # two disjoint 21-cell disks
    improved = _channels(rasterize(scene, robot, CROWD, goal, 0.1, FeatureSet.IMPROVED), FeatureSet.IMPROVED)
    assert improved[Channel.HUMAN_VX][west] == pytest.approx(-1.0) and improved[Channel.HUMAN_VY][
        north
    ] == pytest.approx(1.0)
    for p in CROWD[-1]:
        assert improved[Channel.HUMAN_RECENT][_cell(scene, p)] == pytest.approx(1.0)
        assert improved[Channel.HUMAN_FUTURE][_cell(scene, p)] == pytest.approx(1.0)
    assert improved[Channel.HUMAN_FUTURE][_cell(scene, [-1.0, -0.5])] > 0  # the walker north, ahead of it
    assert improved[Channel.HUMAN_RECENT][_cell(scene, CROWD[0, 1])] == pytest.approx(np.exp(-0.1 / 2.0))


def test_where_disks_overlap_the_nearest_human_wins(scene):
    robot = np.array([[-2.0, 1.0], [-1.9, 1.0]])
    east = np.array([[0.92, -1.5], [1.02, -1.5]])  # 1 m/s east
    west = np.array([[1.37, -1.5], [1.27, -1.5]])  # 1 m/s west, 0.25 m to its east: the disks overlap
    f = rasterize(scene, robot, np.stack([east, west], axis=1), np.array([2.0, 1.5]), 0.1, FeatureSet.IMPROVED)
    vx = _channels(f, FeatureSet.IMPROVED)[Channel.HUMAN_VX]
    row = _cell(scene, east[-1])[0]
    shown = {col: vx[row, col] for col in range(_cell(scene, east[-1])[1] - 2, _cell(scene, west[-1])[1] + 3)}
    centre = scene.window.x0 + (np.array(list(shown)) + 0.5) * scene.window.resolution
    nearer_east = np.abs(centre - east[-1, 0]) <= np.abs(centre - west[-1, 0])  # ties: the lower index
    assert np.allclose(list(shown.values()), np.where(nearer_east, 1.0, -1.0))
    swapped = rasterize(scene, robot, np.stack([west, east], axis=1), np.array([2.0, 1.5]), 0.1, FeatureSet.IMPROVED)
    ties = np.abs(centre - east[-1, 0]) == np.abs(centre - west[-1, 0])
    assert not ties.any() and np.array_equal(swapped, f)  # without ties the order of the humans does not matter


def test_a_human_outside_the_window_adds_nothing(scene):
    robot = np.array([[-2.0, 1.0], [-1.9, 1.0]])
    human = np.array([[[2.0, 0.5]], [[1.9, 0.5]]])
    away = np.concatenate([human, np.full_like(human, 40.0)], axis=1)  # a second human far off the window
    for fs in FeatureSet:
        alone = rasterize(scene, robot, human, np.array([2.0, -1.5]), 0.1, fs, None, np.array([np.pi]))
        both = rasterize(scene, robot, away, np.array([2.0, -1.5]), 0.1, fs, None, np.array([np.pi, 0.0]))
        assert np.array_equal(both, alone)


def test_futures_and_disks_at_the_window_edge_follow_their_definition(scene):
    """A fast human leaving the window and one on its corner: the future is the swept disk over
    every cell (max of exp(-t / tau) where a sample's disk covers the cell's centre), a speed
    disk the part of the 21-cell disk inside the window."""
    from smedirl.features import FUTURE_SECONDS, FUTURE_STEP, FUTURE_TAU

    w = scene.window
    corner = w.to_world(np.array([0, w.cols - 1]))
    leaving = np.array([w.x0 + 0.5, 0.3])
    before = np.stack([leaving + [0.25, 0.1], corner - [0.04, 0.0]])  # 2.7 m/s west-south-west; 0.4 m/s east
    history = np.stack([before, np.stack([leaving, corner])])
    robot, goal = np.array([[0.0, 1.0]]), np.array([2.0, 0.0])
    f = _channels(rasterize(scene, robot, history, goal, 0.1, FeatureSet.SOCIAL), FeatureSet.SOCIAL)
    t = np.arange(0.0, FUTURE_SECONDS + 1e-9, FUTURE_STEP)
    centres = w.cell_centers()
    expected = np.zeros(w.shape)
    for p, v in zip(history[-1], (history[-1] - history[-2]) / 0.1):
        for s, q in zip(t, p + v * t[:, None]):
            covered = np.linalg.norm(centres - q, axis=-1) <= scene.human_radius
            expected = np.where(covered, np.maximum(expected, np.exp(-s / FUTURE_TAU)), expected)
    assert np.allclose(f[Channel.HUMAN_FUTURE], expected) and expected[:, :3].any()
    assert f[Channel.HUMAN_FUTURE][_cell(scene, leaving)] == pytest.approx(1.0)
    speed = f[Channel.HUMAN_SPEED] > 0
    assert speed[:3, w.cols - 3 :].sum() == 3 + 3 + 2 and speed.sum() == 8 + 21  # the corner's quarter, a whole disk


def test_human_history_must_be_steps_by_humans_by_two(scene):
    robot = np.array([[-2.0, 1.0], [-1.9, 1.0]])
    for bad in (np.zeros((2, 2)), np.zeros((2, 0, 2)), np.zeros((2, 1, 3))):
        with pytest.raises(ValueError, match=r"\[S, N >= 1, 2\]"):
            rasterize(scene, robot, bad, np.array([2.0, -1.5]), 0.1)


def test_cell_steps_split_diagonals_through_free_cells():
    free = np.ones((4, 4), bool)
    assert cell_steps((0, 0), (1, 1), free) == [(1, 0), (1, 1)]
    free[1, 0] = False
    assert cell_steps((0, 0), (1, 1), free) == [(0, 1), (1, 1)]
    free[0, 1] = False
    assert cell_steps((0, 0), (1, 1), free) is None


def test_hand_made_trajectory_gives_the_expected_cells():
    g = Grid(0.0, 0.0, 0.1, 10, 10)
    free = np.ones((10, 10), bool)
    # stay 2 ticks, then 0.2 m east in one tick, then diagonal up
    pos = np.array([[0.05, 0.05]] * 3 + [[0.25, 0.05], [0.35, 0.15]])
    frames, paths = demo_targets(pos, g, free, horizon=6, mode="actions")
    assert frames.tolist() == [0, 1, 2, 3, 4]
    assert paths[0].tolist() == [[0, 0], [0, 0], [0, 0], [0, 1], [0, 2], [1, 2], [1, 3]]
    assert paths[4].tolist() == [[1, 3]] * 7  # end of the demo: padded with stays
    _, distinct = demo_targets(pos, g, free, horizon=6, mode="distinct")
    assert distinct[0].tolist() == [[0, 0], [0, 1], [0, 2], [1, 2], [1, 3], [1, 3], [1, 3]]


def test_targets_are_clipped_at_the_window_edge():
    g = Grid(0.0, 0.0, 0.1, 3, 3)
    free = np.ones((3, 3), bool)
    pos = np.array([[0.15, 0.15], [0.25, 0.15], [0.35, 0.15], [0.45, 0.15]])
    _, paths = demo_targets(pos, g, free, horizon=4, mode="actions")
    assert paths[0].tolist() == [[1, 1], [1, 2], [1, 2], [1, 2], [1, 2]]


def test_demo_targets_are_4_connected_and_free(scene):
    from smedirl.agents import OrcaPolicy
    from smedirl.episodes import load_suite
    from smedirl.sim import run_episode

    log = run_episode(scene, load_suite("train", scene)[0], OrcaPolicy())
    free = irl_free(scene)
    frames, paths = demo_targets(log.robot_position, scene.window, free, 10, "actions")
    assert len(frames) > 20
    steps = np.abs(np.diff(paths, axis=1)).sum(-1)
    assert np.all(steps <= 1)
    assert free[paths[..., 0], paths[..., 1]].all()
    assert np.array_equal(paths[:, 0], scene.window.to_cell(log.robot_position[frames]))


def test_action_path_rejects_a_jump_through_a_wall():
    free = np.ones((3, 3), bool)
    free[:, 1] = False
    free[1, 1] = False
    cells = np.array([[1, 0], [1, 2]])
    assert action_path(cells, np.array([True, True]), free, 3) is None
