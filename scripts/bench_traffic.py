"""Benchmark: SUMO alone (fixed-time program) vs the cps-lirl traffic env with a random latent policy.

Both run the same network and demand over the same simulated horizon (default 3,600 s), one after
the other in this process (libsumo: one simulation per process).  The env decides on its default
5 s grid (``decision_s``); the random policy draws a uniform latent for every intersection at
every step, so each decision is a full projection (phase scores, masks, max-red schedule, green
time).  Prints one JSON object::

    {"sumo_fixed_s": ..., "env_random_s": ..., "ratio": ...,  # ratio = env / SUMO alone under its own program
     "horizon_s": ..., "scenario": ..., "decisions": ..., "env_steps": ..., "violations": ...,
     "sumo_arrived": ..., "env_arrived": ..., "env_sumo_step_s": ..., "env_overhead_s": ...,
     "env_fixed_s": ..., "env_fixed_ratio": ..., "sumo_fixed_cpu_s": ..., "env_random_cpu_s": ..., "cpu_ratio": ...,
     "env_fixed_cpu_s": ..., "env_fixed_cpu_ratio": ..., "sumo_same_plan_s": ..., "same_plan_ratio": ...,
     "sumo_same_plan_cpu_s": ..., "same_plan_cpu_ratio": ..., "sumo_same_plan_arrived": ..., "episodes": ...,
     "env_random_warm_s": ..., "env_random_warm_cpu_s": ..., "env_sumo_step_warm_s": ..., "env_warm_arrived": ...,
     "sumo_same_plan_warm_s": ..., "same_plan_warm_ratio": ..., ...}

``env_sumo_step_s`` is the part of ``env_random_s`` spent inside SUMO's own ``simulationStep``
(a random signal plan congests the network, so SUMO itself runs slower than under fixed time);
``env_overhead_s`` is the rest (Python: projection, monitor, observations).  ``sumo_same_plan_s`` is libsumo alone
replaying the states the env's random episode showed, second by second (the same plan, so the same congestion; a
state set where it changes, several seconds stepped at once between changes), and ``same_plan_ratio`` = env /
that replay: the env's cost over SUMO's own under the plan the random policy makes (issue 22's target: at most
1.5); ``sumo_same_plan_arrived`` beside ``env_arrived`` says whether the replay is exact (libsumo does not always
repeat a seeded run in one process, ``scripts/check_sumo_determinism.py``).  With ``--episodes N`` (default 2) the
env plays N episodes in one process and the ``*_warm*`` keys are the last one's, with its own replay: the first
episode of a process also loads the compiled kernels from numba's cache (about 0.2-0.3 s, once per process), the
later ones are what each further simulated hour of a long run costs.  ``env_fixed_s`` runs
the env in ``signals="fixed-time"`` mode (SUMO's program, the same traffic as SUMO alone, every
second still read and checked by the monitor), so ``env_fixed_ratio`` isolates the env loop's cost.
The ``*_cpu_s`` fields are this process's CPU seconds (``time.process_time``) over the same spans:
on a shared machine they vary less than wall seconds.

Usage::

    python scripts/bench_traffic.py [--scenario traffic/grid3x5] [--horizon 3600] [--seed 0] [--episodes 2]
"""

from __future__ import annotations

import argparse
import json
import logging
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from cps_lirl.domains.traffic.sumocfg import sumo_command
from cps_lirl.registry import make

log = logging.getLogger("bench_traffic")


def _start(libsumo, net: str, routes: str, seed: int, tripinfo: str) -> None:
    """libsumo started as the env starts SUMO (its command line and defaults), from 0, without the env's outputs."""
    libsumo.start(sumo_command(Path(net), [Path(routes)], 0, seed, tripinfo, None, [], []))


def _arrived(tripinfo: str) -> int:
    return sum(1 for _ in ET.parse(tripinfo).getroot().iter("tripinfo"))


def sumo_alone(net: str, routes: str, horizon: int, seed: int, tripinfo: str) -> tuple[float, float, int]:
    """Wall and CPU seconds of libsumo running the network's fixed-time program, and arrived vehicles."""
    import libsumo

    t0, c0 = time.perf_counter(), time.process_time()
    _start(libsumo, net, routes, seed, tripinfo)
    for _ in range(horizon):
        libsumo.simulationStep()
    libsumo.close()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return wall, cpu, _arrived(tripinfo)


def sumo_replay(net: str, routes: str, seed: int, log: list[tuple[int, list[str]]], ids: list[str],
                tripinfo: str) -> tuple[float, float, int]:
    """Wall and CPU seconds of libsumo alone showing the states an env episode showed (``signal_log``: per second the
    state of every light), and arrived vehicles: the same plan, so the same congestion, with no env around it. A
    light's state is set where it changes; SUMO steps several seconds at once between changes."""
    import libsumo

    t0, c0 = time.perf_counter(), time.process_time()
    _start(libsumo, net, routes, seed, tripinfo)
    set_state = libsumo.trafficlight.setRedYellowGreenState
    shown: list[str | None] = [None] * len(ids)
    i, n = 0, len(log)
    while i < n:
        t, states = log[i]
        for k, st in enumerate(states):
            if st != shown[k]:
                set_state(ids[k], st)
                shown[k] = st
        j = i + 1
        while j < n and log[j][1] == states:
            j += 1
        end = log[j][0] if j < n else log[-1][0] + 1
        libsumo.simulationStep() if end == t + 1 else libsumo.simulationStep(float(end))
        i = j
    libsumo.close()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return wall, cpu, _arrived(tripinfo)


def env_random(scenario: str, horizon: int, seed: int, episodes: int = 1,
               **options) -> list[tuple[float, float, dict[str, float], int]]:
    """Per episode, wall and CPU seconds of the env (construction excluded, reset included) under a random latent
    policy, its metrics and its steps; one env for every episode, each reset with ``seed`` and its latents drawn
    afresh from ``seed``. The metrics hold ``sim_wall_s``, ``sumo_seed`` and the episode's ``signal_log`` (``ids``:
    the lights)."""
    env = make(scenario, horizon=horizon, **options)
    out = []
    for _ in range(episodes):
        rng = np.random.default_rng(seed)
        t0, c0 = time.perf_counter(), time.process_time()
        env.reset(seed=seed)
        steps, infos = 0, {}
        while env.agents:
            acts = {a: rng.uniform(-1.0, 1.0, env.action_space(a).shape).astype(np.float32) for a in env.agents}
            _, _, _, _, infos = env.step(acts)
            steps += 1
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        metrics = dict(infos[env.possible_agents[0]]["episode_metrics"])
        metrics["sim_wall_s"] = env.sim_wall_s
        metrics["sumo_seed"] = getattr(env, "sumo_seed", None)  # None: an older env (--trees), no replay
        metrics["signal_log"], metrics["ids"] = list(env.signal_log), list(env.possible_agents)
        if getattr(env, "episode_begin", 0) or getattr(env, "warmup", 0) or metrics["sumo_seed"] is None:
            metrics["signal_log"] = None  # the replay starts SUMO at 0 with no warm-up
        out.append((wall, cpu, metrics, steps))
    env.close()
    return out


def same_plan(net: str, routes: str, m: dict, env_s: float, env_cpu: float, suffix: str = "") -> dict[str, float]:
    """The replay of episode ``m``'s plan and the env's ratios over it (keys with ``suffix``); {} without a log."""
    if m["signal_log"] is None:
        return {}
    with tempfile.TemporaryDirectory() as tmp:
        rep_s, rep_cpu, rep_arrived = sumo_replay(net, routes, m["sumo_seed"], m["signal_log"], m["ids"],
                                                  f"{tmp}/tripinfo.xml")
    return {f"sumo_same_plan{suffix}_s": round(rep_s, 3), f"same_plan{suffix}_ratio": round(env_s / rep_s, 3),
            f"sumo_same_plan{suffix}_cpu_s": round(rep_cpu, 3),
            f"same_plan{suffix}_cpu_ratio": round(env_cpu / rep_cpu, 3),
            f"sumo_same_plan{suffix}_arrived": rep_arrived}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="traffic/grid3x5")
    p.add_argument("--horizon", type=int, default=3600)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--episodes", type=int, default=2,
                   help="env episodes in one process: the first as a fresh process runs it, the last warm")
    args = p.parse_args()
    from cps_lirl.registry import SCENARIOS
    from cps_lirl.domains.traffic.env import _resolve

    kw = SCENARIOS.entry(args.scenario).kwargs
    net, routes = str(_resolve(kw["net"])), str(_resolve(kw["routes"]))
    with tempfile.TemporaryDirectory() as tmp:
        sumo_s, sumo_cpu, sumo_arrived = sumo_alone(net, routes, args.horizon, args.seed, f"{tmp}/tripinfo.xml")
    runs = env_random(args.scenario, args.horizon, args.seed, max(1, args.episodes))
    env_s, env_cpu, m, steps = runs[0]
    (fixed_s, fixed_cpu, mf, _), = env_random(args.scenario, args.horizon, args.seed, signals="fixed-time")
    same = same_plan(net, routes, m, env_s, env_cpu)
    warm = {}
    if len(runs) > 1:  # the last episode: the process's kernels loaded, SUMO restarted (what a long run costs an hour)
        w_s, w_cpu, wm, _ = runs[-1]
        warm = {"env_random_warm_s": round(w_s, 3), "env_random_warm_cpu_s": round(w_cpu, 3),
                "env_sumo_step_warm_s": round(wm["sim_wall_s"], 3), "env_warm_arrived": int(wm["arrived"]),
                **same_plan(net, routes, wm, w_s, w_cpu, "_warm")}
    print(json.dumps({
        "sumo_fixed_s": round(sumo_s, 3), "env_random_s": round(env_s, 3), "ratio": round(env_s / sumo_s, 3),
        "horizon_s": args.horizon, "scenario": args.scenario, "decisions": int(m["decisions"]), "env_steps": steps,
        "violations": int(m["violations"]), "sumo_arrived": sumo_arrived, "env_arrived": int(m["arrived"]),
        "env_sumo_step_s": round(m["sim_wall_s"], 3), "env_overhead_s": round(env_s - m["sim_wall_s"], 3),
        "env_fixed_s": round(fixed_s, 3), "env_fixed_ratio": round(fixed_s / sumo_s, 3),
        "sumo_fixed_cpu_s": round(sumo_cpu, 3), "env_random_cpu_s": round(env_cpu, 3),
        "cpu_ratio": round(env_cpu / sumo_cpu, 3), "env_fixed_cpu_s": round(fixed_cpu, 3),
        "env_fixed_cpu_ratio": round(fixed_cpu / sumo_cpu, 3), **same, "episodes": len(runs), **warm,
    }))


if __name__ == "__main__":
    main()
