"""Benchmark one DDPG update (critic, actor, targets) at a scenario's sizes, against the plain PyTorch loop.

A J100R5 learner cell spends most of its DDPG episodes in updates (one per decision step, 500 per episode),
so this is what its training episodes cost beyond the environment. Measured side by side in one process,
interleaved update by update, so that the ratio holds on a noisy machine:

* ``update_ms_p50``: :meth:`DDPGAgent.update` as configured (fused Adam, one-call Polyak averaging, the actor
  loss differentiated for the actor's weights only; see :func:`cps_lirl.agents.base.adam`);
* ``reference_ms_p50``: the same agent with ``torch.optim.Adam``'s per-tensor loop through ``Optimizer.step`` and
  the target networks averaged parameter by parameter (the textbook DDPG update; before Dec 17 this code also
  differentiated the actor loss for every weight, which the update, now ``torch.autograd.grad`` on the actor's
  weights, no longer has a switch for);
* ``speedup``: their ratio; ``max_param_diff_10``: the largest difference of any actor weight between the two
  after their first 10 updates from the same start on the same batches (float32 rounding, not another
  method; over hundreds of updates such differences grow, as any change of rounding does in training).

Usage::

    python scripts/bench_agents.py [--scales J10R3,J100R5] [--updates 1000] [--threads 1]

Prints one JSON object keyed by scenario.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch

from cps_lirl.agents.base import Transition
from cps_lirl.agents.ddpg import DDPGAgent
from cps_lirl.experiments.rollout import Flattener
from cps_lirl.registry import make


def _reference(agent: DDPGAgent) -> DDPGAgent:
    """``agent``'s update the textbook way: the per-tensor Adam loop through ``Optimizer.step`` (the gradients set
    in ``p.grad``: :func:`cps_lirl.agents.base.adam_step`'s fallback) and the targets averaged one parameter at a
    time."""
    c = agent.cfg
    agent.opt_a = torch.optim.Adam(agent._actor_params, lr=c.actor_lr, foreach=False)
    agent.opt_c = torch.optim.Adam(agent.critic.parameters(), lr=c.critic_lr, foreach=False)
    agent._polyak = lambda tau: _loop_soft_update(agent._pairs, tau)  # the targets walked parameter by parameter
    return agent


def _loop_soft_update(pairs, tau: float) -> None:
    with torch.no_grad():
        for net, tgt in pairs:
            for p, pt in zip(net.parameters(), tgt.parameters()):
                pt.mul_(1 - tau).add_(tau * p)


def bench(scale: str, updates: int, seed: int = 0) -> dict:
    env = make(f"assembly/{scale}")
    obs_dim = Flattener(env.observation_space).dim  # what the trainer feeds the agent
    act_dim = int(np.prod(env.action_space.shape))
    env.close()
    opts = {"noise_type": "ou", "noise_std": 0.5, "anchor_penalty": 1.0}
    ours, ref = DDPGAgent(obs_dim, act_dim, seed=seed, **opts), _reference(DDPGAgent(obs_dim, act_dim, seed=seed, **opts))
    rng = np.random.default_rng(seed)
    for _ in range(4 * ours.cfg.batch_size):
        t = Transition(rng.random(obs_dim, dtype=np.float32), rng.uniform(-1, 1, act_dim).astype(np.float32),
                       float(rng.normal()), rng.random(obs_dim, dtype=np.float32), False, False, 0.0)
        ours.buffer.add(t)
        ref.buffer.add(t)
    t_ours, t_ref = [], []
    diff = None
    for i in range(updates + 50):  # the first 50 of each are warm-up
        t0 = time.perf_counter()
        ours.update()
        t_ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        ref.update()
        t_ref.append(time.perf_counter() - t0)
        if i == 9:
            with torch.no_grad():
                diff = max(float((p - q).abs().max()) for p, q in zip(ours.actor.parameters(), ref.actor.parameters()))
    a, b = np.percentile(t_ours[50:], 50) * 1e3, np.percentile(t_ref[50:], 50) * 1e3
    return {"obs_dim": obs_dim, "act_dim": act_dim, "batch": ours.cfg.batch_size, "updates": updates,
            "torch_threads": torch.get_num_threads(), "update_ms_p50": round(float(a), 3),
            "reference_ms_p50": round(float(b), 3), "speedup": round(float(b / a), 2), "max_param_diff_10": diff}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="J10R3,J100R5")
    ap.add_argument("--updates", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=1, help="torch threads (a sweep's learner cell uses 1)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    print(json.dumps({f"assembly/{s}": bench(s, args.updates, args.seed) for s in args.scales.split(",")}, indent=1))


if __name__ == "__main__":
    main()
