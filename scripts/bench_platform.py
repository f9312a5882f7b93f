"""Platform sanity numbers of the parameterised-action agents: greedy evaluation return per checkpoint (JSON).

Trains each agent on ``platform/platform`` for ``--episodes`` episodes with each of ``--seeds`` seeds in its
own small loop (the env, the agent, nothing of ``cps_lirl.experiments``), and every ``--every`` episodes
evaluates the greedy policy (no epsilon, no noise) on ``--eval-episodes`` episodes of a separately seeded env;
the last checkpoint on ``--final-eval-episodes`` (1,000, as MP-DQN's ``run_platform_pdqn.py`` evaluates once
training ends: ``evaluation_episodes=1000``, epsilon 0, no noise).
Every option is the agent's default, plus what :data:`AGENT_OPTIONS` names for it: for pdqn and mp-dqn the
parameters start where the authors' Platform runs start them (run 3, hop 10, leap 400, written in [-1, 1] as
``init_params``), as MP-DQN's ``run_platform_pdqn.py`` does. The env's state is in [-1, 1] (MP-DQN's
``ScaledStateWrapper``); ``--state-range unit`` gives gym-platform's own [0, 1] for comparison. The published
MP-DQN figure is a mean evaluation return of about 0.987 (Bester et al. 2019, after 20,000 episodes).

Output: the JSON on stdout (and, with ``--out``, in that file, rewritten as each run finishes), and a table of
the mean and per-seed greedy return per checkpoint on stderr, with the env steps (decisions) each checkpoint
took, mean over the seeds. ``first_checkpoint_mean_at_least_0.9`` is the first checkpoint whose mean reaches
0.9 (null: none at this budget).

    .venv/bin/python scripts/bench_platform.py --agents mp-dqn,pdqn,hppo --episodes 3000 --seeds 0,1,2 \\
        --every 500 --jobs 1 --out platform.json > out.json
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Callable

import numpy as np

log = logging.getLogger("bench_platform")

#: the authors' starting parameters of run, hop, leap (MP-DQN ``run_platform_pdqn.py``), unscaled
AUTHORS_START = (3.0, 10.0, 400.0)
#: the return the sanity check asks for (mean over the seeds)
TARGET = 0.9


def start_params() -> tuple[float, ...]:
    """:data:`AUTHORS_START` written in the view's [-1, 1] (the env's bounds map -1 to 0 and 1 to the max)."""
    from cps_lirl.domains.platform.env import PARAM_MAX

    return tuple(float(2.0 * x / hi - 1.0) for x, hi in zip(AUTHORS_START, PARAM_MAX))


#: per agent, the options this benchmark gives it beyond its defaults (an agent not named here: none)
AGENT_OPTIONS: dict[str, Callable[[], dict[str, Any]]] = {
    "pdqn": lambda: {"init_params": start_params()},
    "mp-dqn": lambda: {"init_params": start_params()},
}


def evaluate(agent: Any, episodes: int, seed: int, env_opts: dict[str, Any]) -> float:
    """Mean greedy return over ``episodes`` episodes of a fresh env seeded ``seed``."""
    from cps_lirl.registry import make

    env = make("platform/platform", **env_opts)
    total = 0.0
    obs, _ = env.reset(seed=seed)
    for _ in range(episodes):
        done = False
        while not done:
            a = agent.act(obs["state"], explore=False, mask=obs["slot_mask"] > 0.5)
            obs, r, term, trunc, _ = env.step(a)
            total += r
            done = term or trunc
        obs, _ = env.reset()
    return total / episodes


def train(name: str, seed: int, episodes: int, every: int, eval_episodes: int,
          env_opts: dict[str, Any], final_eval_episodes: int | None = None) -> dict[str, Any]:
    """One agent, one seed: the greedy evaluation returns and the env steps so far at episode 0, ``every``, ...,
    ``episodes`` (the last on ``final_eval_episodes`` episodes, default ``eval_episodes``)."""
    import torch

    from cps_lirl.agents.param import ParamTransition
    from cps_lirl.registry import AGENTS, make

    torch.set_num_threads(1)
    env = make("platform/platform", **env_opts)
    extra = AGENT_OPTIONS.get(name, dict)()
    agent = AGENTS.build(name, obs_dim=9, n_slots=3, n_params=1, seed=seed, device="cpu", **extra)
    t0 = time.perf_counter()
    evals, steps = {0: evaluate(agent, eval_episodes, 10_000 + seed, env_opts)}, {0: 0}
    returns: list[float] = []
    n_steps = 0
    obs, _ = env.reset(seed=seed)
    for ep in range(1, episodes + 1):
        ret, done = 0.0, False
        while not done:
            mask = obs["slot_mask"] > 0.5
            a = agent.act(obs["state"], explore=True, mask=mask)
            nxt, r, term, trunc, info = env.step(a)
            agent.observe(ParamTransition(obs["state"], a["slot"], a["params"], float(r), nxt["state"], term, trunc,
                                          float(info["cost"]), mask, nxt["slot_mask"] > 0.5))
            ret += r
            n_steps += 1
            obs, done = nxt, term or trunc
        returns.append(ret)
        obs, _ = env.reset()
        if ep % every == 0 or ep == episodes:
            n_eval = (final_eval_episodes or eval_episodes) if ep == episodes else eval_episodes
            evals[ep], steps[ep] = evaluate(agent, n_eval, 10_000 + seed, env_opts), n_steps
            log.info("%s seed %d episode %d (%d steps): greedy %.3f, training (last %d) %.3f, %.0f s", name, seed, ep,
                     n_steps, evals[ep], every, float(np.mean(returns[-every:])), time.perf_counter() - t0)
    return {"agent": name, "seed": seed, "options": extra, "evals": evals, "steps": steps,
            "train_mean": float(np.mean(returns)), "seconds": time.perf_counter() - t0}


def summarise(name: str, runs: list[dict[str, Any]]) -> dict[str, Any]:
    """One agent's runs (same checkpoints): mean and per-seed greedy return and env steps per checkpoint."""
    runs = sorted(runs, key=lambda r: r["seed"])
    points = sorted(set.intersection(*(set(r["evals"]) for r in runs)))
    mean = [float(np.mean([r["evals"][p] for r in runs])) for p in points]
    steps = [float(np.mean([r["steps"][p] for r in runs])) for p in points]
    first = next((i for i, m in enumerate(mean) if m >= TARGET), None)
    return {"episodes": points, "mean_steps": [round(s) for s in steps],
            "mean_greedy_return": [round(m, 4) for m in mean],
            "per_seed": {r["seed"]: [round(r["evals"][p], 4) for p in points] for r in runs},
            f"first_checkpoint_mean_at_least_{TARGET}": None if first is None else points[first],
            f"mean_steps_to_{TARGET}": None if first is None else round(steps[first]),
            "options": runs[0]["options"],
            "train_mean_return": round(float(np.mean([r["train_mean"] for r in runs])), 4),
            "seconds_per_run": round(float(np.mean([r["seconds"] for r in runs])), 1)}


def table(agents: dict[str, dict[str, Any]]) -> str:
    """A Markdown table: per agent and checkpoint, the mean env steps, the mean and the per-seed greedy return."""
    lines = ["| agent | episodes | env steps (mean) | greedy return, mean | per seed |", "|---|---|---|---|---|"]
    for name, s in agents.items():
        for i, ep in enumerate(s["episodes"]):
            seeds = ", ".join(f"{v[i]:.3f}" for v in s["per_seed"].values())
            lines.append(f"| {name} | {ep} | {s['mean_steps'][i]} | {s['mean_greedy_return'][i]:.3f} | {seeds} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--agents", default="pdqn,mp-dqn", help="comma-separated agent names (registry)")
    ap.add_argument("--episodes", type=int, default=3000)
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--every", type=int, default=500, help="episodes between greedy evaluations")
    ap.add_argument("--eval-episodes", type=int, default=100)
    ap.add_argument("--final-eval-episodes", type=int, default=1000,
                    help="evaluation episodes at the last checkpoint (the authors': 1000)")
    ap.add_argument("--state-range", default="symmetric", choices=("symmetric", "unit"),
                    help="the env's state scale: [-1, 1] (MP-DQN's) or gym-platform's [0, 1]")
    ap.add_argument("--jobs", type=int, default=1, help="runs in parallel (processes)")
    ap.add_argument("--out", type=Path, help="also write the JSON here, after every finished run")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    from cps_lirl.io import atomic_write_text

    names, seeds = args.agents.split(","), [int(s) for s in args.seeds.split(",")]
    env_opts = {"state_range": args.state_range}
    head = {"episodes": args.episodes, "seeds": seeds, "every": args.every, "eval_episodes": args.eval_episodes,
            "final_eval_episodes": args.final_eval_episodes,
            "env": {"scenario": "platform/platform", **env_opts}}
    results: list[dict[str, Any]] = []

    def report() -> dict[str, Any]:
        done = {n: [r for r in results if r["agent"] == n] for n in names}
        out = {**head, "agents": {n: summarise(n, rs) for n, rs in done.items() if rs},
               "finished_runs": {n: sorted(r["seed"] for r in rs) for n, rs in done.items()}}
        if args.out:
            atomic_write_text(args.out, json.dumps(out, indent=1) + "\n")
        return out

    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futs = [pool.submit(train, n, s, args.episodes, args.every, args.eval_episodes, env_opts,
                            args.final_eval_episodes)
                for n in names for s in seeds]
        for f in as_completed(futs):
            results.append(f.result())
            report()
    out = report()
    print(table(out["agents"]), file=sys.stderr)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
