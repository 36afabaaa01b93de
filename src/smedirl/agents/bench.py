"""`smedirl bench replan`: latency of one IRL replan (features + network + planning)."""

from __future__ import annotations

import time

import numpy as np
import torch

from smedirl.agents.baselines import OrcaPolicy
from smedirl.agents.irl import IRLPolicy, RewardModel
from smedirl.episodes import load_suite
from smedirl.features import FeatureSet
from smedirl.irl.net import RewardNet, RewardNetConfig, fuse_for_inference
from smedirl.scene import load_scene
from smedirl.sim import SimConfig, Simulation


def bench_replan(repeats: int = 400, feature_set: FeatureSet = FeatureSet.SOCIAL,
                 horizon: int = 20) -> dict[str, float]:
    """Median and p95 ms of `IRLPolicy.act` over real observations of a doorway episode.

    Both planners at the study's deployment horizon and features: the most likely plan and a
    sampled one. The net is the default architecture with fresh weights (the cost does not
    depend on them).
    """
    torch.set_num_threads(1)
    scene = load_scene("doorway")
    config = RewardNetConfig(in_channels=len(feature_set.channels))
    net = fuse_for_inference(RewardNet(config, generator=torch.Generator().manual_seed(0)).eval())
    episode = next(e for e in load_suite("test", scene) if e.conflict)
    sim = Simulation(scene, episode, SimConfig())
    driver = OrcaPolicy()
    driver.reset(sim.task())
    observations = []
    while not sim.done and len(observations) < 60:
        obs = sim.observation()
        if scene.window.contains(scene.window.to_cell(obs.robot_position)):
            observations.append(obs)
        sim.advance(driver.act(obs))
    out: dict[str, float] = {}
    for label, sample in (("most likely", False), ("sampled", True)):
        policy = IRLPolicy(RewardModel(net, feature_set, 10), sample=sample, horizon=horizon)
        policy.reset(sim.task())
        times = _act_times(policy, observations, repeats)
        out[f"{label} T={horizon}: replan ms (median)"] = float(np.median(times))
        out[f"{label} T={horizon}: replan ms (p95)"] = float(np.percentile(times, 95))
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
