"""Platform sanity numbers of pdqn and mp-dqn: mean greedy evaluation return per checkpoint (JSON).

Trains each agent on ``platform/platform`` for ``--episodes`` episodes with each of ``--seeds`` seeds in its
own small loop (the env, the agent, nothing of ``cps_lirl.experiments``), and every ``--every`` episodes
evaluates the greedy policy (no epsilon, no noise) on ``--eval-episodes`` episodes of a separately seeded env.
The parameters start where the authors' Platform runs start them (run 3, hop 10, leap 400, written in [-1, 1]
as ``init_params``); every other option is the agent's default (the authors'). The published MP-DQN figure
is a mean evaluation return of about 0.987 (Bester et al. 2019, after 20,000 episodes).

    .venv/bin/python scripts/bench_platform.py --episodes 3000 --seeds 0,1,2 --every 500 --jobs 2 > out.json
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

log = logging.getLogger("bench_platform")

#: the authors' starting parameters of run, hop, leap (MP-DQN ``run_platform_pdqn.py``), unscaled
AUTHORS_START = (3.0, 10.0, 400.0)


def start_params() -> tuple[float, ...]:
    """:data:`AUTHORS_START` written in the view's [-1, 1] (the env's bounds map -1 to 0 and 1 to the max)."""
    from cps_lirl.domains.platform.env import PARAM_MAX

    return tuple(float(2.0 * x / hi - 1.0) for x, hi in zip(AUTHORS_START, PARAM_MAX))


def evaluate(agent: Any, episodes: int, seed: int) -> float:
    """Mean greedy return over ``episodes`` episodes of a fresh env seeded ``seed``."""
    from cps_lirl.registry import make

    env = make("platform/platform")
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


def train(name: str, seed: int, episodes: int, every: int, eval_episodes: int) -> dict[str, Any]:
    """One agent, one seed: the greedy evaluation returns at episode 0, ``every``, ..., ``episodes``."""
    import torch

    from cps_lirl.agents.param import ParamTransition
    from cps_lirl.registry import AGENTS, make

    torch.set_num_threads(1)
    env = make("platform/platform")
    agent = AGENTS.build(name, obs_dim=9, n_slots=3, n_params=1, seed=seed, device="cpu", init_params=start_params())
    t0 = time.perf_counter()
    evals = {0: evaluate(agent, eval_episodes, 10_000 + seed)}
    returns: list[float] = []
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
            obs, done = nxt, term or trunc
        returns.append(ret)
        obs, _ = env.reset()
        if ep % every == 0 or ep == episodes:
            evals[ep] = evaluate(agent, eval_episodes, 10_000 + seed)
            log.info("%s seed %d episode %d: greedy %.3f, training (last %d) %.3f, %.0f s", name, seed, ep, evals[ep],
                     every, float(np.mean(returns[-every:])), time.perf_counter() - t0)
    return {"agent": name, "seed": seed, "evals": evals, "train_mean": float(np.mean(returns)),
            "steps": agent.steps, "seconds": time.perf_counter() - t0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--agents", default="pdqn,mp-dqn")
    ap.add_argument("--episodes", type=int, default=3000)
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--every", type=int, default=500, help="episodes between greedy evaluations")
    ap.add_argument("--eval-episodes", type=int, default=100)
    ap.add_argument("--jobs", type=int, default=1, help="runs in parallel (processes)")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    runs = [(a, int(s)) for a in args.agents.split(",") for s in args.seeds.split(",")]
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futs = [pool.submit(train, a, s, args.episodes, args.every, args.eval_episodes) for a, s in runs]
        results = [f.result() for f in futs]
    out: dict[str, Any] = {"episodes": args.episodes, "seeds": [s for _, s in runs[:len(args.seeds.split(","))]],
                           "eval_episodes": args.eval_episodes, "init_params": start_params(), "agents": {}}
    for name in args.agents.split(","):
        rs = [r for r in results if r["agent"] == name]
        points = sorted(rs[0]["evals"])
        mean = [float(np.mean([r["evals"][p] for r in rs])) for p in points]
        first = next((p for p, m in zip(points, mean) if m >= 0.9), None)
        out["agents"][name] = {"episodes": points, "mean_greedy_return": [round(m, 4) for m in mean],
                               "per_seed": {r["seed"]: [round(r["evals"][p], 4) for p in points] for r in rs},
                               "first_checkpoint_mean_at_least_0.9": first,
                               "train_mean_return": round(float(np.mean([r["train_mean"] for r in rs])), 4),
                               "seconds_per_run": round(float(np.mean([r["seconds"] for r in rs])), 1)}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
