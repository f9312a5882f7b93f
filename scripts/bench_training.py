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
call; ``transitions`` counts what the agent learned from (traffic: one per light and decision);
``s_per_episode`` the wall (and, in one process, CPU) seconds per episode after ``setup``, what a long run costs
an episode (1,000 episodes at 1.8 s: 30 minutes). The first episode of a run carries start-up costs (numba's cache
load, SUMO's start), so ``--episodes`` of 2 or more reads closer to the steady state; ``warm_up`` steps a fresh env
first to load the kernels.

Usage::

    python scripts/bench_training.py [--agents lirl-ddpg,lirl-ppo]
        [--scenarios assembly/J10R3,assembly/J100R5,evgrid/default,traffic/grid3x5]
        [--episodes N] [--ddpg-learning-starts 128] [--traffic-horizon 600] [--seed 0] [--threads 1]
        [--num-envs 1,2] [--trees OLD,NEW [--rounds 3]]

``--num-envs 1,2`` runs each pair once per count (keys ``agent@scenario@num_envs=K``): with more than one, the
episodes run in lockstep in env processes (``RunConfig.num_envs``), so the env's time is in the wall seconds and
``children_cpu_s`` only (no per-span split), and the env steps are the run's episodes' lengths. Traffic rows carry
``wall_s_per_simulated_hour`` (the run's wall seconds per hour of simulated traffic).

Prints one JSON object keyed ``agent@scenario``. A scenario whose simulator is not installed (SUMO) is
reported with its error instead of numbers.

``--trees OLD,NEW`` compares code versions under the same load: each round runs this script (the other arguments
as given) once per tree, in a subprocess with ``PYTHONPATH`` set to the tree (a checkout or ``git worktree add
/tmp/old REV``; the same interpreter and this file's clocks for every tree; a fresh tree compiles its kernels in the
untimed warm-up), the order alternating from round to round, and prints every run's JSON per tree with the load
average before it and the medians over the rounds of ``s_per_episode``, ``update_cpu_ms_p50`` and the CPU split.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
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
    setup_wall, setup_cpu = first[1] - t0, first[0] - c0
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
           "s_per_episode": {"wall": round((wall - setup_wall) / episodes, 3)},
           "env_options": env_options, "agent_options": agent_options}
    if num_envs > 1:  # no per-span split: the env's spans ran in the children
        return {**out, "children_cpu_s": round(kids_cpu, 3)}
    out["s_per_episode"]["cpu"] = round((cpu - setup_cpu) / episodes, 3)
    split_wall = {k: round(v, 3) for k, v in clocks.wall.items()}
    split_cpu = {k: round(v, 3) for k, v in clocks.cpu.items()}
    split_wall["setup"], split_cpu["setup"] = round(setup_wall, 3), round(setup_cpu, 3)
    split_wall["other"] = round(wall - sum(clocks.wall.values()) - split_wall["setup"], 3)
    split_cpu["other"] = round(cpu - sum(clocks.cpu.values()) - split_cpu["setup"], 3)
    return {**out, "env_steps_per_cpu_s": round(steps / cpu, 1), "split_wall_s": split_wall,
            "split_cpu_s": split_cpu}


def _children_cpu() -> float:
    """User + system CPU seconds of this process's ended children (the subprocess envs of ``num_envs > 1``)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def compare_trees(trees: list[str], rounds: int, argv: list[str]) -> dict[str, Any]:
    """This script with ``argv`` once per tree and round (the tree first on ``PYTHONPATH``, the order alternating
    by round), every run's JSON and the load average before it, and the medians over the rounds per pair."""
    def env(tree: str) -> dict[str, str]:
        return {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (tree, os.environ.get("PYTHONPATH", "")) if p)}

    package = {t: subprocess.run([sys.executable, "-c", "import cps_lirl; print(cps_lirl.__file__)"], env=env(t),
                                 cwd=t, capture_output=True, text=True, check=True).stdout.strip() for t in trees}
    runs: dict[str, list[dict[str, Any]]] = {t: [] for t in trees}
    for r in range(rounds):
        for tree in trees if r % 2 == 0 else trees[::-1]:
            load = [round(x, 2) for x in os.getloadavg()]
            res = subprocess.run([sys.executable, str(Path(__file__).resolve()), *argv], env=env(tree), cwd=tree,
                                 stdout=subprocess.PIPE, text=True, check=True)  # (its log on stderr)
            runs[tree].append({"round": r, "load_avg_before": load, "result": json.loads(res.stdout)})
            log.warning("round %d, %s done (load %s)", r, tree, load)
    medians: dict[str, dict[str, Any]] = {}
    for tree, rs in runs.items():
        for key in rs[0]["result"]:
            got = [x["result"][key] for x in rs if "error" not in x["result"][key]]
            if got:
                medians.setdefault(key, {})[tree] = _medians(got)
    return {"package": package, "rounds": rounds, "median": medians, "runs": runs}


def _medians(results: list[dict[str, Any]]) -> dict[str, Any]:
    """One pair's medians over its runs: seconds per episode, the update's CPU ms p50, the CPU split."""
    def med(xs: list[float]) -> float:
        return round(float(np.median(xs)), 3)

    out: dict[str, Any] = {f"s_per_episode_{k}": med([r["s_per_episode"][k] for r in results])
                           for k in results[0]["s_per_episode"]}
    out["update_cpu_ms_p50"] = med([r["update_cpu_ms_p50"] or 0.0 for r in results])
    if "split_cpu_s" in results[0]:
        out["split_cpu_s"] = {k: med([r["split_cpu_s"][k] for r in results]) for k in results[0]["split_cpu_s"]}
    return out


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
    ap.add_argument("--trees", default=None, help="comma-separated source trees (folders holding cps_lirl/) to "
                    "compare: the benchmark once per tree and round, alternating, with the tree on PYTHONPATH")
    ap.add_argument("--rounds", type=int, default=3, help="rounds of --trees")
    args = ap.parse_args()
    num_envs = [int(x) for x in args.num_envs.split(",")]
    if any(n < 1 for n in num_envs):
        ap.error(f"--num-envs: {args.num_envs!r} (allowed: positive integers, comma-separated)")
    logging.basicConfig(level=logging.WARNING)
    if args.trees:
        trees = [str(Path(t).resolve()) for t in args.trees.split(",")]
        bad = [t for t in trees if not (Path(t) / "cps_lirl" / "__init__.py").is_file()]
        if bad:
            ap.error(f"--trees: {', '.join(bad)} (allowed: folders holding cps_lirl/)")
        if args.rounds < 1:
            ap.error(f"--rounds: {args.rounds} (allowed: an integer >= 1)")
        passed = {"agents": args.agents, "scenarios": args.scenarios, "ddpg-learning-starts": args.ddpg_learning_starts,
                  "traffic-horizon": args.traffic_horizon, "seed": args.seed, "threads": args.threads,
                  "num-envs": args.num_envs, "episodes": args.episodes}
        argv = [x for k, v in passed.items() if v is not None for x in (f"--{k}", str(v))]
        print(json.dumps(compare_trees(trees, args.rounds, argv), indent=1))
        return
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
