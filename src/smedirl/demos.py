"""Demonstrations: expert runs recorded as trajectory logs, plus a manifest; CSV import.

A demo folder holds `manifest.json` and one trajectory log per demonstration:

    {"format": "smedirl-demos", "version": 1, "scene": {"name", "source"},
     "demos": [{"file": "demo_000.npz", "episode": "train-01", "run": 0, "seed": 0,
                "policy": "expert", "status": "success"}, ...]}

A demo may also give `label_from` and `label_until` (seconds): only its frames in that span are
demonstrations (a correction: the learner drove before `label_from`, the expert after it; see
`smedirl.corrections`). Without them every frame counts.

Imported demonstrations come from a CSV with a header and the columns (seconds, metres, world
frame; in any order, other columns ignored), resampled to 0.1 s:

- an episode with one human: `time, robot_x, robot_y, human_x, human_y`;
- an episode with N > 1 humans: `time, robot_x, robot_y, human1_x, human1_y, ...,
  humanN_x, humanN_y`, human k being the episode's `humans[k - 1]`.

A column of a human the episode does not have (`human3_x` for two humans, `human_x` for
several) is refused: a recording of another episode. An import must be physical and of its
episode (`check_demo`), for the robot and every human: no step faster than `SPEED_SLACK` times
the agent's top speed, no agent inside or through an obstacle, no robot-human overlap beyond
the simulator's tolerance (humans may brush each other, as in the simulator), starts and ends
within `MATCH_TOLERANCE` of the episode's starts and goals, and a robot that enters the IRL
window (else it gives no training frame). Errors name the file and the columns
(`human2_x/human2_y`). The log is a version 2 trajectory log with each human's model
"recorded".
"""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from smedirl.agents.registry import as_policy
from smedirl.agents.spec import PolicySpec
from smedirl.episodes import MAX_DRAWS, Episode, builtin_suite_path, episode_from_dict, load_suite, sample_episode
from smedirl.errors import InputError
from smedirl.features import irl_free
from smedirl.fields import Fields, is_file, read_json, read_text
from smedirl.io_utils import atomic_write_text
from smedirl.parallel import LOCAL, Backend, parallel_map
from smedirl.scene import Grid, Scene, shared_scene
from smedirl.scene.model import FINE_RESOLUTION, MAX_COORDINATE
from smedirl.sim import Policy, SimConfig, TrajectoryLog, human_solo_times, load_log, run_episode, save_log
from smedirl.sim.log import ARRAYS, direction, headings, human_headings
from smedirl.sim.run import finite_or_none

MANIFEST = "manifest.json"
DEMOS_FORMAT = "smedirl-demos"
CONFLICT_SHARE = 0.8  # share of conflicts among random demo episodes, as in the shipped suites
#: The default demonstrator (and the study's corrector): the expert, blind to when a standing
#: human will set off (it expects each to start now, as a person demonstrating would have to),
#: so that its demonstrations keep clear of standing humans too (tuned on `tune`, see the README).
TEACHER = "expert?starts=now"
#: Most demonstrations in a folder, and the longest demo file name (corrections add a suffix).
MAX_DEMOS = 100_000
MAX_FILE_NAME = 128
#: Most rows of an imported CSV, and its longest time span (s): 5x the simulator's timeout.
MAX_CSV_ROWS = 200_000
MAX_DEMO_SECONDS = 600.0
#: Largest time stamp (s) an imported CSV may hold: seconds since 1970 fit, nanoseconds do not.
MAX_TIME = 1e12
#: An imported step may be this many times faster than the agent's top speed (noise, resampling).
SPEED_SLACK = 2.0
#: How near (m) an import must start to the episode's starts and end to its goals.
MATCH_TOLERANCE = 0.5
#: Human speed (relative) the run jitter allows at most: the simulator clips it to +-20 %.
HUMAN_SPEED_JITTER = 1.2


@dataclass(frozen=True)
class Demo:
    """One demonstration: its log file name and where it came from."""

    file: str
    episode: str
    run: int
    seed: int
    policy: str
    status: str
    label_from: float = 0.0  # s: frames before this are not demonstrations
    label_until: float | None = None  # s: nor frames after this (None: to the end)

    def labelled(self, time: np.ndarray) -> np.ndarray:
        """Bool mask over a log's `time` [S]: the frames that are demonstrations."""
        upper = np.inf if self.label_until is None else self.label_until
        return (time >= self.label_from - 1e-9) & (time <= upper + 1e-9)


def random_episodes(scene: Scene, count: int, seed: int, conflict_share: float = CONFLICT_SHARE) -> list[Episode]:
    """`count` distinct random episodes from the suites' distribution, each a conflict with
    probability `conflict_share`, none equal to the scene's shipped val/test episodes (where it
    ships them)."""
    rng = np.random.default_rng(seed)
    shipped = [s for s in ("val", "test") if is_file(builtin_suite_path(scene.name, s))]
    held_out = [e for suite in shipped for e in load_suite(suite, scene)]
    out: list[Episode] = []
    for _ in range(count + MAX_DRAWS):
        if len(out) == count:
            break
        conflict = bool(rng.uniform() < conflict_share)
        ep = sample_episode(scene, rng, f"random-{seed}-{len(out) + 1:03d}", conflict)
        if not any(_same_configuration(ep, h) for h in held_out + out):
            out.append(ep)
    else:
        raise InputError(
            scene.source, None, f"only {len(out)} of {count} random episodes differ from val, test and each other"
        )
    return out


def demo_episodes(
    scene: Scene, suite: str, count: int, seed: int, conflict_share: float = CONFLICT_SHARE
) -> list[Episode]:
    """The episodes to demonstrate: `count` random ones for "random" (`random_episodes`), else
    the named suite."""
    return random_episodes(scene, count, seed, conflict_share) if suite == "random" else load_suite(suite, scene)


def _same_configuration(a: Episode, b: Episode, tol: float = 0.05) -> bool:
    """Whether two episodes put the robot and every human at the same starts and goals (within
    `tol` m), the humans in any order: which human is listed first does not change the crossing."""
    if len(a.humans) != len(b.humans) or not _same_ends(a.robot_start, a.robot_goal, b.robot_start, b.robot_goal, tol):
        return False
    return any(
        all(_same_ends(h.start, h.goal, g.start, g.goal, tol) for h, g in zip(a.humans, order))
        for order in itertools.permutations(b.humans)
    )


def _same_ends(
    start: np.ndarray, goal: np.ndarray, other_start: np.ndarray, other_goal: np.ndarray, tol: float
) -> bool:
    """Whether the starts lie within `tol` m of each other, and the goals too."""
    return bool(np.linalg.norm(start - other_start) < tol and np.linalg.norm(goal - other_goal) < tol)


#: Runs of one episode a demonstrator may fail in a row before the recording gives up.
DEMO_ATTEMPTS = 5


def record_demos(
    scene: Scene,
    episodes: list[Episode],
    count: int,
    seed: int,
    out: Path,
    policy: str | PolicySpec | Policy = TEACHER,
    config: SimConfig = SimConfig(),
    workers: int | None = None,
    backend: Backend = LOCAL,
    desc: str | None = None,
) -> list[Demo]:
    """Record `count` demos spread over `episodes` (demo i: episode i mod E, its next successful
    run) into the folder `out` (created), with its manifest, so that `build_dataset` reads it.

    Only successful runs are kept; a failed run is replaced by the next run of the same episode
    (DEMO_ATTEMPTS in a row at most). Each episode's demos are one job on `backend` in up to
    `workers` processes (with `desc` a progress bar counts them); the files are those of a
    recording in one process, whatever the workers. The demonstrator is a policy spec (a fresh
    policy per run) or a policy object (reset before each run, in this process only).
    """
    label = str(policy) if isinstance(policy, (str, PolicySpec)) else as_policy(policy).name
    Path(out).mkdir(parents=True, exist_ok=True)
    if not isinstance(policy, (str, PolicySpec)):
        workers, backend = 1, LOCAL  # a policy object stays in this process
    slots = [list(range(e, count, len(episodes))) for e in range(min(count, len(episodes)))]
    jobs = [(scene.source, episodes[e], idx, seed, policy, label, config, str(out)) for e, idx in enumerate(slots)]
    recorded = parallel_map(_record_episode, jobs, workers, desc, backend=backend)
    runs = {i: run for idx, part in zip(slots, recorded) for i, run in zip(idx, part)}
    demos = [Demo(_demo_file(i), episodes[i % len(episodes)].id, runs[i], seed, label, "success") for i in range(count)]
    write_manifest(Path(out), scene, demos)
    return demos


def _demo_file(index: int) -> str:
    """The log file name of demonstration `index`."""
    return f"demo_{index:03d}.npz"


def _record_episode(job: tuple) -> list[int]:
    """Worker: one episode's demonstrations (demo numbers `slots`), its successful runs in order,
    saved into the folder; returns each demo's run."""
    scene_source, episode, slots, seed, policy, label, config, folder = job
    scene = shared_scene(scene_source)
    runs, run = [], 0
    for i in slots:
        for _ in range(DEMO_ATTEMPTS):
            log = run_episode(scene, episode, as_policy(policy), config, seed=seed, run=run)
            run += 1
            if log.status == "success":
                break
        else:
            raise InputError(None, "episodes", f"the {label} failed {DEMO_ATTEMPTS} runs of {episode.id}")
        save_log(log, Path(folder) / _demo_file(i))
        runs.append(run - 1)
    return runs


def write_manifest(out: Path, scene: Scene, demos: list[Demo]) -> None:
    """Write the folder's manifest.json."""
    doc = {
        "format": DEMOS_FORMAT,
        "version": 1,
        "scene": {"name": scene.name, "source": scene.source},
        "demos": [d.__dict__ for d in demos],
    }
    atomic_write_text(out / MANIFEST, json.dumps(doc, indent=2) + "\n")


def read_demos(folder: Path) -> list[tuple[Demo, TrajectoryLog]]:
    """The demonstrations of a folder (manifest order), logs loaded and checked."""
    path = Path(folder) / MANIFEST
    if not is_file(path):
        raise InputError(path, None, "no demo manifest here")
    f = Fields(read_json(path), path)
    f.check_format(DEMOS_FORMAT, (1,))
    out = []
    for k, entry in enumerate(f.items("demos", max_length=MAX_DEMOS)):
        demo = _demo(Fields(entry, path, f"demos[{k}]"))
        log_path = Path(folder) / demo.file
        log = load_log(log_path)
        check_log(log_path, log)
        out.append((demo, log))
    return out


def _demo(e: Fields) -> Demo:
    """One manifest entry; `file` must name a file inside the folder."""
    label_from = e.number("label_from", 0.0, minimum=0.0)
    until = e.raw("label_until", None)
    return Demo(
        e.identifier("file", max_length=MAX_FILE_NAME),
        e.identifier("episode"),
        e.integer("run", minimum=0, maximum=2**32 - 1),
        e.integer("seed", minimum=0, maximum=2**32 - 1),
        e.text("policy"),
        e.text("status"),
        label_from,
        None if until is None else e.number("label_until", minimum=label_from),
    )


def check_log(path: Path, log: TrajectoryLog) -> None:
    """Check what building samples reads from a demo's log: finite arrays, the episode, the
    scene's name and source, and a time step in (0, 1] s."""
    for name in ARRAYS:
        if not np.all(np.isfinite(getattr(log, name))):
            raise InputError(path, name, "holds NaN or inf")
    meta = Fields(log.meta, path, "meta")
    episode_from_dict(meta.raw("episode"), path, "meta.episode")
    scene = meta.sub("scene")
    scene.identifier("name")
    if scene.raw("source", None) is not None:
        scene.text("source")
    meta.sub("config").number("dt", positive=True, maximum=1.0)


def import_csv(path: Path, scene: Scene, episode: Episode, dt: float = 0.1) -> TrajectoryLog:
    """A demonstration recorded elsewhere (CSV, see the module docstring) as a trajectory log."""
    t, robot, humans = _read_csv(path, episode)
    t = t - t[0]
    grid = np.arange(0.0, t[-1] + 1e-9, dt)
    robot = _resample(grid, t, robot)
    humans = np.stack([_resample(grid, t, humans[:, k]) for k in range(humans.shape[1])], axis=1)
    check_demo(path, scene, episode, grid, robot, humans)
    return _log_from_positions(path, scene, episode, grid, robot, humans, dt)


def _resample(grid: np.ndarray, time: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Positions [S, 2] at `time` linearly interpolated at the times `grid`."""
    return np.stack([np.interp(grid, time, positions[:, i]) for i in range(2)], 1)


def human_columns(humans: int) -> list[tuple[str, str]]:
    """The (x, y) CSV column names of each human of an episode with `humans` humans (module docstring)."""
    if humans == 1:
        return [("human_x", "human_y")]
    return [(f"human{k}_x", f"human{k}_y") for k in range(1, humans + 1)]


def csv_columns(humans: int) -> tuple[str, ...]:
    """Every column an import of an episode with `humans` humans needs, in order."""
    return ("time", "robot_x", "robot_y", *itertools.chain.from_iterable(human_columns(humans)))


def _human_fields(humans: int) -> list[str]:
    """Each human's field in import errors ("human_x/human_y", or "human2_x/human2_y", ...)."""
    return [f"{x}/{y}" for x, y in human_columns(humans)]


def check_demo(
    path: Path, scene: Scene, episode: Episode, time: np.ndarray, robot: np.ndarray, humans: np.ndarray
) -> None:
    """Reject a resampled demonstration (time [S] s, robot [S, 2] m, humans [S, N, 2] m: the
    episode's N humans in order) that the simulator could not have produced or that is not of
    `episode` (the module docstring lists the checks); errors name the file and the columns."""
    config = SimConfig()
    if humans.shape[1:] != (len(episode.humans), 2):
        raise InputError(path, None, f"holds {humans.shape[1]} humans, episode {episode.id} {len(episode.humans)}")
    fields = _human_fields(len(episode.humans))
    agents = [("robot_x/robot_y", robot, config.robot_max_speed, scene.robot_radius)]
    agents += [
        (field, humans[:, k], HUMAN_SPEED_JITTER * h.speed, scene.human_radius)
        for k, (field, h) in enumerate(zip(fields, episode.humans))
    ]
    for field, pos, top, radius in agents:
        _check_speed(path, field, time, pos, SPEED_SLACK * top)
        _check_obstacles(path, field, scene, time, pos, radius - config.collision_tolerance)
    for k, field in enumerate(fields):
        _check_overlap(path, field, scene, time, robot, humans[:, k], config.collision_tolerance)
    _check_episode(path, episode, robot, humans)
    if not any(_enters(w, irl_free(scene, w), robot) for w in scene.windows):
        raise InputError(
            path, "robot_x/robot_y", "the robot never enters a free cell of an IRL window: no training frame"
        )


def _enters(window: Grid, free: np.ndarray, positions: np.ndarray) -> bool:
    """Whether any of `positions` [S, 2] lies on a free cell of `window`."""
    cells = window.to_cell(positions)
    inside = window.contains(cells)
    return bool(free[cells[inside, 0], cells[inside, 1]].any())


def _check_overlap(
    path: Path, field: str, scene: Scene, time: np.ndarray, robot: np.ndarray, human: np.ndarray, tolerance: float
) -> None:
    """The robot [S, 2] and one human [S, 2] (columns `field`) must not overlap by more than
    `tolerance` m. Humans may brush each other: the simulator does not end a run for that."""
    gap = np.linalg.norm(robot - human, axis=1) - scene.robot_radius - scene.human_radius
    if gap.min() < -tolerance:
        k = int(np.argmin(gap))
        raise InputError(
            path,
            field,
            f"the agents overlap by {-gap[k]:.2f} m at t = {time[k]:.1f} s (the simulator tolerates {tolerance:g} m)",
        )


def _check_speed(path: Path, field: str, time: np.ndarray, pos: np.ndarray, bound: float) -> None:
    speed = np.linalg.norm(np.diff(pos, axis=0), axis=1) / np.diff(time)
    if len(speed) and speed.max() > bound:
        k = int(np.argmax(speed > bound))
        raise InputError(
            path,
            field,
            f"moves at {speed[k]:.1f} m/s between t = {time[k]:.1f} and {time[k + 1]:.1f} s, "
            f"faster than {bound:.2f} m/s: a jump in the recording?",
        )


def _check_obstacles(path: Path, field: str, scene: Scene, time: np.ndarray, pos: np.ndarray, clear: float) -> None:
    """Every point of the path, steps included (sampled finer than the collision raster),
    must keep `clear` m from obstacles."""
    parts = np.maximum(1, np.ceil(np.linalg.norm(np.diff(pos, axis=0), axis=1) / FINE_RESOLUTION)).astype(int)
    step = np.repeat(np.arange(len(parts)), parts)  # the step each sub-step belongs to
    frac = (np.arange(len(step)) - (np.cumsum(parts) - parts)[step]) / parts[step]  # 0, 1/n, ..., (n-1)/n
    points = np.vstack([pos[step] + frac[:, None] * (pos[step + 1] - pos[step]), pos[-1:]])
    at = np.append(time[step] + frac * np.diff(time)[step], time[-1])
    bad = np.flatnonzero(scene.clearance_at(points) < clear)
    if len(bad):
        p, t = points[bad[0]].round(2).tolist(), at[bad[0]]
        raise InputError(path, field, f"position {p} at t = {t:.1f} s lies inside an obstacle (or passes through one)")


def _check_episode(path: Path, episode: Episode, robot: np.ndarray, humans: np.ndarray) -> None:
    """The robot and every human (humans [S, N, 2]) start and end within MATCH_TOLERANCE of the
    episode's starts and goals."""
    names = [x.removesuffix("_x") for x, _ in human_columns(len(episode.humans))]
    agents = [("robot", "robot_x/robot_y", robot, episode.robot_start, episode.robot_goal)]
    agents += [
        (name, field, humans[:, k], h.start, h.goal)
        for k, (name, field, h) in enumerate(zip(names, _human_fields(len(names)), episode.humans))
    ]
    for who, field, pos, start, goal in agents:
        for when, p, want in (("starts", pos[0], start), ("ends", pos[-1], goal)):
            off = float(np.linalg.norm(p - want))
            if off > MATCH_TOLERANCE:
                raise InputError(
                    path,
                    field,
                    f"{when} {off:.2f} m from episode {episode.id}'s {who} "
                    f"{'start' if when == 'starts' else 'goal'} {np.round(want, 2).tolist()} "
                    f"(at most {MATCH_TOLERANCE:g} m): a recording of another episode?",
                )


def _read_csv(path: Path, episode: Episode) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The CSV's time [S], robot [S, 2] and humans [S, N, 2] (the columns `episode` needs)."""
    reader = csv.reader(io.StringIO(read_text(path), newline=""))
    try:
        header = next(reader, [])
        rows = [r for r in itertools.islice(reader, MAX_CSV_ROWS + 1) if r]
    except csv.Error as err:
        raise InputError(path, None, f"malformed CSV at line {reader.line_num} ({err})") from None
    columns = csv_columns(len(episode.humans))
    index = _columns(path, header, episode)
    if len(rows) > MAX_CSV_ROWS:
        raise InputError(path, None, f"more than {MAX_CSV_ROWS} rows")
    try:
        data = np.array([[float(r[index[c]]) for c in columns] for r in rows])
    except (IndexError, ValueError):
        raise InputError(path, None, "a value is not a number (or a row is short)") from None
    if len(data) < 2 or not np.all(np.isfinite(data)):
        raise InputError(path, None, "need at least two rows of finite numbers")
    for k, name in enumerate(columns):
        bound = MAX_TIME if name == "time" else MAX_COORDINATE
        if np.abs(data[:, k]).max() > bound:
            raise InputError(path, name, f"values must lie within +-{bound:g}")
    if np.any(np.diff(data[:, 0]) <= 0):
        row = int(np.argmax(np.diff(data[:, 0]) <= 0)) + 2
        raise InputError(path, "time", f"not strictly increasing at row {row}")
    if not data[-1, 0] - data[0, 0] <= MAX_DEMO_SECONDS:
        raise InputError(path, "time", f"spans {data[-1, 0] - data[0, 0]:.3g} s, at most {MAX_DEMO_SECONDS:g}")
    return data[:, 0], data[:, 1:3], data[:, 3:].reshape(len(data), -1, 2)


#: A column that names a human's coordinate (`human_x`, `human2_y`, ...).
HUMAN_COLUMN = re.compile(r"human\d*_[xy]")


def _columns(path: Path, header: list[str], episode: Episode) -> dict[str, int]:
    """Column name -> index in the header of the columns `episode` needs; a missing or repeated
    column is an error, and so is a column of a human the episode does not have."""
    names = csv_columns(len(episode.humans))
    scheme = f"episode {episode.id} has {len(episode.humans)} human(s): columns {', '.join(names[3:])}"
    for name in names:
        if name not in header:
            raise InputError(path, name, "missing column" + (f" ({scheme})" if HUMAN_COLUMN.fullmatch(name) else ""))
        if header.count(name) > 1:
            raise InputError(path, name, "column given twice")
    foreign = [c for c in header if HUMAN_COLUMN.fullmatch(c) and c not in names]
    if foreign:
        raise InputError(path, foreign[0], f"a column of a human the episode lacks ({scheme})")
    return {name: header.index(name) for name in names}


def _log_from_positions(
    path: Path, scene: Scene, episode: Episode, time: np.ndarray, robot: np.ndarray, humans: np.ndarray, dt: float
) -> TrajectoryLog:
    """A version 2 trajectory log of a checked recording (robot [S, 2], humans [S, N, 2] at
    `time` [S], `dt` apart): every human's model is "recorded", its goal and solo times its own."""
    config = SimConfig()
    rv = np.gradient(robot, dt, axis=0)
    hv = np.gradient(humans, dt, axis=0)
    tol = config.goal_tolerance
    rt = _arrival(time, robot, episode.robot_goal, tol)
    hts = [_arrival(time, humans[:, k], h.goal, tol) for k, h in enumerate(episode.humans)]
    arrived = rt is not None and all(t is not None for t in hts)
    status = "success" if arrived else "timeout"  # check_demo rules out collisions
    meta = {
        "episode": episode.to_dict(),
        "seed": 0,
        "run": 0,
        "scene": {"name": scene.name, "source": scene.source},
        "policy": f"import:{Path(path).name}",
        "human_model": ["recorded"] * len(episode.humans),
        "config": dataclasses.asdict(config) | {"dt": dt},
        "radii": {"robot": scene.robot_radius, "human": scene.human_radius},
        "outcome": {"status": status, "steps": len(time) - 1, "duration": float(time[-1])},
        "robot_goal_time": rt,
        "human_goal_time": hts,
        "human_solo_time": [finite_or_none(t) for t in human_solo_times(scene, episode, config)],
    }
    return TrajectoryLog(
        time,
        robot,
        rv,
        headings(rv, direction(episode.robot_start, episode.robot_goal)),
        humans,
        hv,
        human_headings(hv, episode.humans),
        np.vstack([robot[1:], robot[-1:]]),
        meta,
    )


def _arrival(time: np.ndarray, positions: np.ndarray, goal: np.ndarray, tolerance: float) -> float | None:
    """The first time (s) `positions` [S, 2] come within `tolerance` of `goal`; None if never."""
    hit = np.flatnonzero(np.linalg.norm(positions - goal, axis=1) <= tolerance)
    return float(time[hit[0]]) if len(hit) else None
