"""Speed figures printed by `smedirl bench TARGET` (on one torch thread), never timed tests.

- `sim`: simulated steps per second of the `orca` policy on `doorway`: its test suite with one
  human (`--humans 1`, the default), else BENCH_EPISODES episodes of N humans drawn from a
  fixed seed (`bench_episodes`).
- `expert`: ms per act of the privileged expert (space-time planning against every human's
  predicted occupancy) over whole runs of the same episodes as `sim`: the cost of recording
  demonstrations and of every correction round.
- `replan`: latency of one IRL replan (features + network + planning) at the study's
  deployment horizon and features, with `--humans N` in the episode.
- `teleop`: the teleop server's ms per tick (simulation step + websocket broadcast; the web
  extra), goal < 5 ms.
- `irl`: the IRL core on synthetic inputs of the paper's size (60 x 60 grid, 8 channels,
  T = 10), each figure the median of repeated timings after warm-up. Targets: <= 1 ms per
  sample for the gradient signal at batch 64, <= 3 ms for one reward-net forward at batch 1.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable

import numpy as np
import torch

from smedirl.agents import ExpertPolicy, OrcaPolicy
from smedirl.agents.irl import DeployConfig, IRLPolicy
from smedirl.episodes import Episode, EpisodeDistribution, jittered, load_suite, run_rng, sample_episode
from smedirl.features import FeatureSet
from smedirl.irl.inference import RewardModel
from smedirl.irl.mdp import SoftPolicy, expected_visitation, maxent_loss, soft_value_iteration
from smedirl.irl.net import RewardNet, RewardNetConfig, count_parameters, fuse_for_inference
from smedirl.irl.paths import demo_visitation
from smedirl.scene import Scene, load_scene
from smedirl.sim import Observation, SimConfig, Simulation, run_episode

#: The sim benchmark's episodes with several humans: how many, drawn from which seed.
BENCH_EPISODES, BENCH_SEED = 13, 0


def bench_episodes(humans: int = 1) -> tuple[Scene, list[Episode]]:
    """The sim benchmark's scene (doorway) and episodes: the test suite for one human (the
    benchmark as it always was), else BENCH_EPISODES drawn from BENCH_SEED with `humans`
    humans each (`EpisodeDistribution`), conflicts and free crossings in turn."""
    scene = load_scene("doorway")
    if humans == 1:
        return scene, load_suite("test", scene)
    rng, dist = np.random.default_rng(BENCH_SEED), EpisodeDistribution(humans=(humans, humans))
    return scene, [sample_episode(scene, rng, f"bench-{k:02d}", k % 2 == 0, dist=dist) for k in range(BENCH_EPISODES)]


def bench_sim(min_steps: int = 200_000, humans: int = 1) -> dict[str, float]:
    """Steps/s of the bare loop (policy + RVO2 + checks) and of whole runs (plus log and the
    metrics' solo run of the humans) on `bench_episodes(humans)`, until `min_steps` steps were
    simulated."""
    scene, episodes = bench_episodes(humans)
    policy = OrcaPolicy()
    for ep in episodes:  # warm the shortest-path caches, as a long evaluation would
        run_episode(scene, ep, policy)
    steps, loop_s, runs, run_steps, run_s = 0, 0.0, 0, 0, 0.0
    while steps < min_steps:
        for ep in episodes:
            sim = Simulation(scene, jittered(ep, scene, run_rng(0, runs, ep.id)), SimConfig())
            policy.reset(sim.task())
            t0 = time.perf_counter()
            while not sim.done:
                sim.advance(policy.act(sim.observation()))
            loop_s += time.perf_counter() - t0
            steps += sim.step_index
            t0 = time.perf_counter()
            log = run_episode(scene, ep, policy, seed=0, run=runs)
            run_s += time.perf_counter() - t0
            run_steps += len(log.time) - 1
        runs += 1
    return {
        "humans per episode": humans,
        "episodes x runs": len(episodes) * runs,
        "simulated steps": steps,
        "steps/s (simulation loop)": steps / loop_s,
        "steps/s (whole runs incl. log + solo human)": run_steps / run_s,
    }


def bench_expert(humans: int = 1) -> dict[str, float]:
    """Median and p95 ms of `ExpertPolicy.act` over one run of each of `bench_episodes(humans)`,
    and the mean seconds per run (planning included)."""
    scene, episodes = bench_episodes(humans)
    times: list[float] = []
    run_s = 0.0
    for ep in episodes:
        sim = Simulation(scene, jittered(ep, scene, run_rng(0, 0, ep.id)), SimConfig())
        policy = ExpertPolicy()
        start = time.perf_counter()
        policy.reset(sim.task())
        while not sim.done:
            obs = sim.observation(privileged=True)
            t0 = time.perf_counter()
            waypoint = policy.act(obs)
            times.append((time.perf_counter() - t0) * 1e3)
            sim.advance(waypoint)
        run_s += time.perf_counter() - start
    return {
        "humans per episode": humans,
        "episodes": len(episodes),
        "acts": len(times),
        "act ms (median)": float(np.median(times)),
        "act ms (p95)": float(np.percentile(times, 95)),
        "s per run (mean)": run_s / len(episodes),
    }


def bench_replan(
    repeats: int = 400, feature_set: FeatureSet = FeatureSet.CONTACT, horizon: int = 20, humans: int = 1
) -> dict[str, float]:
    """Median and p95 ms of `IRLPolicy.act` over real observations of a doorway conflict with
    `humans` humans (the first of `bench_episodes(humans)`).

    Both planners at the study's deployment horizon and features: the most likely plan and a
    sampled one. The net is the default architecture with fresh weights (the cost does not
    depend on them).
    """
    scene, episodes = bench_episodes(humans)
    config = RewardNetConfig(in_channels=len(feature_set.channels))
    net = fuse_for_inference(RewardNet(config, generator=torch.Generator().manual_seed(0)).eval())
    episode = next(e for e in episodes if e.conflict)
    sim = Simulation(scene, episode, SimConfig())
    driver = OrcaPolicy()
    driver.reset(sim.task())
    observations: list[Observation] = []
    while not sim.done and len(observations) < 60:
        obs = sim.observation()
        if scene.window.contains(scene.window.to_cell(obs.robot_position)):
            observations.append(obs)
        sim.advance(driver.act(obs))
    out: dict[str, float] = {}
    for label, sample in (("most likely", False), ("sampled", True)):
        policy = IRLPolicy(RewardModel(net, feature_set, 10), sample=sample, deploy=DeployConfig(horizon=horizon))
        policy.reset(sim.task())
        times = _act_times(policy, observations, repeats)
        out[f"{label} T={horizon}: replan ms (median)"] = float(np.median(times))
        out[f"{label} T={horizon}: replan ms (p95)"] = float(np.percentile(times, 95))
    out["humans"] = humans
    out["replans"] = repeats
    return out


def _act_times(policy: IRLPolicy, observations: list, repeats: int, warmup: int = 20) -> list[float]:
    """Milliseconds of each of `repeats` timed `act` calls, after `warmup` untimed ones."""
    times = []
    for k in range(repeats + warmup):
        obs = observations[k % len(observations)]
        t0 = time.perf_counter()
        policy.act(obs)
        if k >= warmup:
            times.append((time.perf_counter() - t0) * 1e3)
    return times


GRID, CHANNELS, HORIZON = (60, 60), 8, 10


def _median_seconds(fn: Callable[[], object], repeats: int, warmup: int = 3) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _synthetic(batch: int, generator: torch.Generator) -> dict[str, torch.Tensor]:
    """Bounded rewards, ~10 % walls, starts on free cells and a a stay-in-place target path."""
    h, w = GRID
    free = torch.rand((batch, h, w), generator=generator) > 0.1
    start = torch.stack(
        [torch.randint(0, h, (batch,), generator=generator), torch.randint(0, w, (batch,), generator=generator)], dim=1
    )
    free[torch.arange(batch), start[:, 0], start[:, 1]] = True
    return {
        "reward": 3 * torch.tanh(torch.randn((batch, h, w), generator=generator)),
        "features": torch.randn((batch, CHANNELS, h, w), generator=generator),
        "free": free,
        "start": start,
        "paths": start.view(batch, 1, 1, 2).expand(batch, 1, HORIZON + 1, 2).clone(),
    }


def _signal_ms_per_sample(batch: int, generator: torch.Generator) -> float:
    d = _synthetic(batch, generator)
    h, w = GRID
    out = SoftPolicy(policy=torch.empty(batch, HORIZON, 5, h, w), value=torch.empty(batch, HORIZON + 1, h, w))

    def run() -> None:
        with torch.inference_mode():
            policy = soft_value_iteration(d["reward"], d["free"], HORIZON, out=out)
            expected_visitation(policy, d["start"])

    return 1e3 * _median_seconds(run, repeats=15) / batch


def _forward_ms(generator: torch.Generator) -> tuple[float, int]:
    net = RewardNet(generator=generator)
    fused = fuse_for_inference(net)
    x = torch.randn((1, CHANNELS, *GRID), generator=generator)

    def run() -> None:
        with torch.inference_mode():
            fused(x)

    return 1e3 * _median_seconds(run, repeats=200, warmup=20), count_parameters(net)


def _train_samples_per_s(batch: int, generator: torch.Generator) -> float:
    d = _synthetic(batch, generator)
    net = RewardNet(generator=generator).train()
    opt = torch.optim.Adam(net.parameters(), lr=5e-4, weight_decay=1e-4)
    h, w = GRID
    out = SoftPolicy(policy=torch.empty(batch, HORIZON, 5, h, w), value=torch.empty(batch, HORIZON + 1, h, w))

    def step() -> None:
        reward = net(d["features"])
        with torch.no_grad():
            policy = soft_value_iteration(reward.detach(), d["free"], HORIZON, out=out)
            expected = expected_visitation(policy, d["paths"][:, :, 0])
            demo = demo_visitation(d["paths"], GRID)
        loss = maxent_loss(reward, expected, demo)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    return batch / _median_seconds(step, repeats=15)


def bench_irl() -> dict[str, float]:
    """Median timings on one thread: signal ms/sample (batch 64, T = 10, 60 x 60), U-Net
    forward ms (batch 1, BatchNorm folded), training samples/s (batch 8), and the net's
    parameter count."""
    g = torch.Generator().manual_seed(0)
    forward_ms, params = _forward_ms(g)
    return {
        "signal_ms_per_sample_b64": _signal_ms_per_sample(64, g),
        "unet_forward_ms_b1": forward_ms,
        "train_samples_per_s_b8": _train_samples_per_s(8, g),
        "unet_parameters": params,
    }


def bench_teleop() -> dict[str, float]:
    """The teleop server's ms per tick, step + broadcast (`smedirl.web.bench`; needs the web extra)."""
    from smedirl.web import require_aiohttp

    require_aiohttp()
    from smedirl.web.bench import bench_teleop as measure

    return measure()


#: bench target -> function returning {figure name: value} (sim, expert and replan take `humans`)
BENCHMARKS: dict[str, Callable[..., dict[str, float]]] = {
    "sim": bench_sim,
    "expert": bench_expert,
    "replan": bench_replan,
    "irl": bench_irl,
    "teleop": bench_teleop,
}


def format_figures(figures: dict[str, float]) -> str:
    """The figures as aligned lines: name, then the value (thousands separated when large)."""
    width = max(len(k) for k in figures)
    lines = []
    for name, value in figures.items():
        shown = (f"{value:,.0f}" if abs(value) >= 1e4 else f"{value:.4g}") if isinstance(value, float) else str(value)
        lines.append(f"{name:<{width}}  {shown}")
    return "\n".join(lines)
