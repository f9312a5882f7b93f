"""What a *constant* latent can reach on a deterministic assembly scenario (a diagnostic, not a method).

Usage::

    python scripts/latent_ceiling.py assembly/J10R3 [--alpha 0.5] [--iters 15] [--pop 24] [--env-opt k=v ...]

The cross-entropy method searches one latent ``z`` that the env projects at every decision point (the
same ``z`` all episode, so the policy ignores the state). Its best objective is a lower bound on what
the latent parametrisation (features, decoding, projection) can express; if a learner stays below it,
the learner, not the parametrisation, is what falls short. Prints one JSON object: the best objective
found, its makespan and energy, and the objective after each iteration. Every episode is projected,
so every executed action is feasible (violations are reported and must be 0).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from cps_lirl.envs.assembly import AssemblyEnv


def episode(env: AssemblyEnv, z: np.ndarray) -> dict[str, float]:
    env.reset(seed=0)
    done = False
    while not done:
        _, _, term, trunc, info = env.step(z)
        done = term or trunc
    return info["episode_metrics"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--alpha", type=float, default=None)
    ap.add_argument("--iters", type=int, default=15)
    ap.add_argument("--pop", type=int, default=24)
    ap.add_argument("--elite", type=int, default=6)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    opts = {}
    for kv in args.env_opt:
        k, _, v = kv.partition("=")
        opts[k] = v
    env = AssemblyEnv(args.scenario, alpha=args.alpha, **opts)
    dim = env.action_space.shape[0]
    rng = np.random.default_rng(args.seed)
    mu, sd = np.zeros(dim), np.full(dim, 0.6)
    best: tuple[float, np.ndarray, dict[str, float]] = (-np.inf, mu, {})
    history, violations = [], 0
    for _ in range(args.iters):
        Z = np.clip(mu + sd * rng.standard_normal((args.pop, dim)), -1.0, 1.0)
        ms = [episode(env, z) for z in Z]
        objs = np.array([m["objective"] for m in ms])
        violations += int(sum(m["violations"] for m in ms))
        k = int(np.argmax(objs))
        if objs[k] > best[0]:
            best = (float(objs[k]), Z[k], ms[k])
        elite = Z[np.argsort(objs)[-args.elite:]]
        mu, sd = elite.mean(0), elite.std(0) + 0.03
        history.append(round(float(objs.max()), 4))
    m = best[2]
    print(json.dumps({"scenario": args.scenario, "alpha": env.alpha, "episodes": args.iters * args.pop,
                      "best_objective": best[0], "makespan": m["makespan"], "energy": m["energy"],
                      "violations": violations, "best_latent": [round(float(x), 4) for x in best[1]],
                      "best_per_iteration": history}, indent=1))


if __name__ == "__main__":
    main()
