"""`smedirl bench sim`: simulated steps per second of the `orca` policy on `doorway`."""

from __future__ import annotations

import time

from smedirl.agents import OrcaPolicy
from smedirl.episodes import jittered, load_suite, run_rng
from smedirl.scene import load_scene
from smedirl.sim.core import SimConfig, Simulation
from smedirl.sim.run import run_episode


def bench_sim(min_steps: int = 200_000) -> dict[str, float]:
    """Steps/s of the bare loop (policy + RVO2 + checks) and of whole runs (plus log, metrics' solo run)."""
    scene = load_scene("doorway")
    episodes = load_suite("test", scene)
    policy = OrcaPolicy()
    for ep in episodes:  # warm the shortest-path caches, as a long evaluation would
        run_episode(scene, ep, policy)
    steps, loop_s, runs, run_steps, run_s = 0, 0.0, 0, 0, 0.0
    while steps < min_steps:
        for k, ep in enumerate(episodes):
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
    return {"episodes x runs": len(episodes) * runs, "simulated steps": steps,
            "steps/s (simulation loop)": steps / loop_s,
            "steps/s (whole runs incl. log + solo human)": run_steps / run_s}
