"""Benchmark training: env steps per second with the updates included, and where a training run's time goes.

Each (agent, scenario) pair trains a few episodes through the real entry point
(:func:`cps_lirl.experiments.run.train`, what ``cps-lirl train`` calls) into a temporary folder. The run's env and
agent are the trainer's own; this script only wraps three of their methods with clocks:

* ``env``: ``env.step`` (the simulator and the projection; for traffic one step moves every light),
* ``act``: ``agent.act`` (the policy's forward pass and the exploration noise),
* ``update``: ``agent.update`` (DDPG: one gradient step of critic, actor and targets per call; PPO: one
  rollout's epochs of minibatch steps per call),
* ``setup``: from the call to the first action (run folder, config with the code version, env and agent
  construction, TensorBoard's import, the first reset),
* ``other``: the rest of the run (episode loop, transitions, replay inserts, episode log, checkpoints).

Episodes per scenario (``--episodes``, or the defaults in ``EPISODES``) are chosen so that both agents update:
DDPG's updates start after ``learning_starts`` transitions (set to ``--ddpg-learning-starts``, default 128, one
batch, so that most of a short run's steps carry their update; the paper's 500 would leave J10R3's first 13
episodes without one), PPO updates every ``rollout_steps`` (512) transitions.

Every span is measured twice: wall seconds (``time.perf_counter``) and this process's CPU seconds
(``time.process_time``). On the shared, loaded 2-core machine the CPU seconds are what the code costs; the wall
seconds add other jobs' preemptions. ``env_steps_per_s`` is ``env_steps / wall_s`` over the whole run,
``env_steps_per_cpu_s`` the same over CPU seconds; ``update_cpu_ms_p50`` the median CPU time of one ``update``
call; ``transitions`` counts what the agent learned from (traffic: one per light and decision). The first episode of a run carries start-up costs (numba's cache load, SUMO's start), so ``--episodes``
of 2 or more reads closer to the steady state; ``warm_up`` steps a fresh env first to load the kernels.

Usage::

    python scripts/bench_training.py [--agents lirl-ddpg,lirl-ppo]
        [--scenarios assembly/J10R3,assembly/J100R5,evgrid/default,traffic/grid3x5]
        [--episodes N] [--ddpg-learning-starts 128] [--traffic-horizon 600] [--seed 0] [--threads 1]
        [--num-envs 1,2]

``--num-envs 1,2`` runs each pair once per count (keys ``agent@scenario@num_envs=K``): with more than one, the
episodes run in lockstep in env processes (``RunConfig.num_envs``), so the env's time is in the wall seconds and
``children_cpu_s`` only (no per-span split), and the env steps are the run's episodes' lengths. Traffic rows carry
``wall_s_per_simulated_hour`` (the run's wall seconds per hour of simulated traffic).

Prints one JSON object keyed ``agent@scenario``. A scenario whose simulator is not installed (SUMO) is
reported with its error instead of numbers.
"""

from __future__ import annotations

import argparse
import json
import logging
import resource
import tempfile
import time
from typing import Any, Callable

import numpy as np

import cps_lirl.experiments.run as run
from cps_lirl.experiments.rundir import iter_rows
from cps_lirl.registry import make

from benchutil import warm_up

log = logging.getLogger("bench_training")

SPANS = ("env", "act", "update")
#: default training episodes per scenario: J10R3 39 steps an episode, J100R5 500, evgrid/default 219,
#: traffic/grid3x5 at a 600 s horizon about 110 steps of 15 lights (about 420 transitions: a light
#: decides only when its green may end)
EPISODES = {"assembly/J10R3": 16, "assembly/J100R5": 2, "evgrid/default": 3, "traffic/grid3x5": 2}


class Clocks:
    """Wall and CPU seconds per span, and the CPU seconds of each ``update`` call."""

    def __init__(self) -> None:
        self.wall = dict.fromkeys(SPANS, 0.0)
        self.cpu = dict.fromkeys(SPANS, 0.0)
        self.calls = dict.fromkeys(SPANS, 0)
        self.update_cpu: list[float] = []
        self.transitions = 0
        self.first: tuple[float, float] | None = None  # (process_time, perf_counter) at the first call


    def wrap(self, span: str, f: Callable[..., Any]) -> Callable[..., Any]:
        def timed(*args: Any, **kwargs: Any) -> Any:
            c0, t0 = time.process_time(), time.perf_counter()
            if self.first is None:
                self.first = (c0, t0)
            try:
                return f(*args, **kwargs)
            finally:
                dc = time.process_time() - c0
                self.wall[span] += time.perf_counter() - t0
                self.cpu[span] += dc
                self.calls[span] += 1
                if span == "update":
                    self.update_cpu.append(dc)
        return timed


def bench(agent: str, scenario: str, episodes: int, seed: int, threads: int, env_options: dict[str, Any],
          agent_options: dict[str, Any], num_envs: int = 1) -> dict:
    clocks = Clocks()
    make_env, build_agent = run.make_agent_env, run.build_agent

    def timed_env(*args: Any, **kwargs: Any) -> Any:
        env = make_env(*args, **kwargs)
        env.step = clocks.wrap("env", env.step)  # the loops call env.step(...) on this object
        return env

    def timed_agent(*args: Any, **kwargs: Any) -> Any:
        a = build_agent(*args, **kwargs)
        a.act = clocks.wrap("act", a.act)
        a.update = clocks.wrap("update", a.update)  # observe() calls self.update()
        observe = a.observe

        def counted(*args: Any, **kwargs: Any) -> Any:  # transitions, not timed (observe runs the updates)
            clocks.transitions += 1
            return observe(*args, **kwargs)

        a.observe = counted
        return a

    cfg = run.RunConfig(scenario=scenario, agent=agent, episodes=episodes, seed=seed, env_options=env_options,
                        agent_options=agent_options, checkpoint_every=max(episodes, 1), torch_threads=threads,
                        num_envs=num_envs)
    run.make_agent_env, run.build_agent = timed_env, timed_agent
    try:
        with tempfile.TemporaryDirectory(prefix="bench_training_") as out:
            kids0 = _children_cpu()
            c0, t0 = time.process_time(), time.perf_counter()
            run_dir = run.train(cfg, out=out, progress=False)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            kids_cpu = _children_cpu() - kids0
            first = clocks.first or (time.process_time(), time.perf_counter())
            lengths = [float(r["charts/length"]) for r in iter_rows(run_dir / "episodes.csv")]
    finally:
        run.make_agent_env, run.build_agent = make_env, build_agent
    updates = clocks.calls["update"]
    # the env steps of the run's episodes (with num_envs > 1 the envs step in their own processes, where the
    # parent's clock on env.step never runs: their time is in the wall and the children's CPU seconds only)
    steps = int(sum(lengths)) if num_envs > 1 else clocks.calls["env"]
    horizon = env_options.get("horizon")
    per_hour = ({"wall_s_per_simulated_hour": round(wall / (episodes * float(horizon) / 3600.0), 2)}
                if scenario.startswith("traffic/") and horizon else {})
    out = {"episodes": episodes, "num_envs": num_envs, "env_steps": steps, "transitions": clocks.transitions,
           "updates": updates, "wall_s": round(wall, 3), "cpu_s": round(cpu, 3), **per_hour,
           "env_steps_per_s": round(steps / wall, 1), "updates_per_s": round(updates / wall, 2),
           "update_cpu_ms_p50": (round(float(np.median(clocks.update_cpu)) * 1e3, 3) if updates else None),
           "env_options": env_options, "agent_options": agent_options}
    if num_envs > 1:  # no per-span split: the env's spans ran in the children
        return {**out, "children_cpu_s": round(kids_cpu, 3)}
    split_wall = {k: round(v, 3) for k, v in clocks.wall.items()}
    split_cpu = {k: round(v, 3) for k, v in clocks.cpu.items()}
    split_wall["setup"], split_cpu["setup"] = round(first[1] - t0, 3), round(first[0] - c0, 3)
    split_wall["other"] = round(wall - sum(clocks.wall.values()) - split_wall["setup"], 3)
    split_cpu["other"] = round(cpu - sum(clocks.cpu.values()) - split_cpu["setup"], 3)
    return {**out, "env_steps_per_cpu_s": round(steps / cpu, 1), "split_wall_s": split_wall,
            "split_cpu_s": split_cpu}


def _children_cpu() -> float:
    """User + system CPU seconds of this process's ended children (the subprocess envs of ``num_envs > 1``)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--agents", default="lirl-ddpg,lirl-ppo")
    ap.add_argument("--scenarios", default="assembly/J10R3,assembly/J100R5,evgrid/default,traffic/grid3x5")
    ap.add_argument("--episodes", type=int, default=None, help="training episodes per agent and scenario "
                    "(default: EPISODES by scenario, else 2)")
    ap.add_argument("--ddpg-learning-starts", type=int, default=128, help="lirl-ddpg's learning_starts")
    ap.add_argument("--traffic-horizon", type=float, default=600.0, help="simulated seconds of a traffic episode")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=1, help="torch threads of the run (RunConfig.torch_threads)")
    ap.add_argument("--num-envs", default="1", help="comma-separated env process counts to run each pair with "
                    "(RunConfig.num_envs; e.g. 1,2: the same run in this process and over two env processes)")
    args = ap.parse_args()
    num_envs = [int(x) for x in args.num_envs.split(",")]
    if any(n < 1 for n in num_envs):
        ap.error(f"--num-envs: {args.num_envs!r} (allowed: positive integers, comma-separated)")
    logging.basicConfig(level=logging.WARNING)
    out: dict[str, Any] = {}
    for scenario in args.scenarios.split(","):
        opts = {"horizon": args.traffic_horizon} if scenario.startswith("traffic/") else {}
        try:
            env = make(scenario, **opts)
            if not scenario.startswith("traffic/"):  # load the compiled kernels before the clocks run
                warm_up(env, np.random.default_rng(args.seed))
            env.close()
        except Exception as e:  # noqa: BLE001 -- a missing simulator is reported, the other scenarios still run
            for agent in args.agents.split(","):
                out[f"{agent}@{scenario}"] = {"error": f"{type(e).__name__}: {e}"}
            continue
        for agent in args.agents.split(","):
            n = args.episodes or EPISODES.get(scenario, 2)
            a_opts = {"learning_starts": args.ddpg_learning_starts} if agent in ("lirl-ddpg", "lirl-td3") else {}
            for k in num_envs:
                key = f"{agent}@{scenario}" + (f"@num_envs={k}" if len(num_envs) > 1 else "")
                out[key] = bench(agent, scenario, n, args.seed, args.threads, opts, a_opts, k)
                log.warning("%s done", key)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
