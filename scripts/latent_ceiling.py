"""What a *constant* latent can reach on a scenario (a diagnostic, not a method).

Usage::

    python scripts/latent_ceiling.py assembly/J10R3 [--alpha 0.5] [--iters 15] [--pop 24] [--env-opt k=v ...]
    python scripts/latent_ceiling.py evgrid/default --train-seeds 0-4 --eval-seeds 10000-10004 [--init-std 0.3]
    python scripts/latent_ceiling.py evgrid/default --time-blocks 6 --train-seeds 0-7 --eval-seeds 10000-10004

The cross-entropy method searches one latent ``z`` that the env projects at every decision point (the
same ``z`` all episode, so the policy ignores the state). The objective of ``z`` is the mean over the
``--train-seeds`` episodes of the domain's measure (assembly: ``objective``, higher is better, one
deterministic episode with seed 0; evgrid: the day's ``revenue``). Its best objective is a lower
bound on what the latent parametrisation (features, decoding, projection) can express; if a learner
stays below it, the learner, not the parametrisation, is what falls short. Where the episodes differ
by seed (evgrid days), the search sees only the training seeds; ``--eval-seeds`` then reports the best
latent and ``z = 0`` (the domain's default) on held-out seeds, which the search never saw. Prints one
JSON object: the best objective found, its domain measures, the objective after each iteration and
the held-out means. Every episode is projected, so every executed action is feasible (violations are
reported and must be 0).

``--time-blocks K`` (evgrid) searches one latent per block of the day instead: the day's ``horizon`` steps in
``K`` equal blocks, block ``k = floor(K t / horizon)`` at step ``t``, the search's vector the ``K`` latents one
after the other (``K x L`` entries). It is still blind to everything but the clock, so its best on held-out days
over the single constant's is an estimate of what a policy that reads the time of day can add (a lower estimate of
what a policy reading the whole state can, an upper one of a time-only policy found by noisier means).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from cps_lirl.agents.search import cem_search
from cps_lirl.cliargs import _kv, seed_list
from cps_lirl.errors import UserError
from cps_lirl.experiments.run import build_env
from cps_lirl.registry import SCENARIOS

#: per domain: the episode metric maximised, and the metrics reported for the best latent
MEASURES = {
    "assembly": ("objective", ("makespan", "energy")),
    "evgrid": ("revenue", ("success_rate", "energy_fraction")),
}


def episode(env: Any, z: np.ndarray, seed: int, blocks: int = 1) -> dict[str, float]:
    """One episode of the constant latent ``z`` (``blocks > 1``: ``z`` holds one latent per block of the day)."""
    env.reset(seed=seed)
    zs = np.asarray(z).reshape(blocks, -1)
    done = False
    while not done:
        k = 0 if blocks == 1 else min(blocks - 1, env.unwrapped.decision_state().t * blocks // env.unwrapped.horizon)
        _, _, term, trunc, info = env.step(zs[k])
        done = term or trunc
    return info["episode_metrics"]


def mean_metrics(env: Any, z: np.ndarray, seeds: list[int], blocks: int = 1) -> dict[str, float]:
    """Every episode metric of ``z`` averaged over ``seeds`` (violations summed)."""
    ms = [episode(env, z, s, blocks) for s in seeds]
    out = {k: float(np.mean([m[k] for m in ms])) for k in ms[0] if isinstance(ms[0][k], (int, float))}
    out["violations"] = float(sum(m["violations"] for m in ms))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--alpha", type=float, default=None)
    ap.add_argument("--iters", type=int, default=15)
    ap.add_argument("--pop", type=int, default=24)
    ap.add_argument("--elite", type=int, default=6)
    ap.add_argument("--init-std", type=float, default=0.6, help="initial spread of the search around z = 0")
    ap.add_argument("--seed", type=int, default=0, help="seed of the search")
    ap.add_argument("--train-seeds", type=seed_list, default=[0], metavar="SEEDS",
                    help="episode seeds of the objective, e.g. 0-4 (default 0)")
    ap.add_argument("--eval-seeds", type=seed_list, default=None, metavar="SEEDS",
                    help="held-out episode seeds to report the best latent and z = 0 on, e.g. 10000-10004")
    ap.add_argument("--env-opt", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--time-blocks", type=int, default=1, metavar="K",
                    help="evgrid: one latent per K equal blocks of the day (default 1: one constant latent)")
    args = ap.parse_args()
    domain = SCENARIOS.entry(args.scenario).domain
    if domain not in MEASURES:
        raise UserError(f"latent_ceiling: scenario {args.scenario!r} is of domain {domain!r}; "
                        f"known: {', '.join(sorted(MEASURES))}")
    metric, reported = MEASURES[domain]
    K = args.time_blocks
    if K < 1 or (K > 1 and domain != "evgrid"):
        ap.error(f"--time-blocks is {K} on a {domain} scenario; give 1, or K >= 1 on an evgrid scenario")
    env = build_env(args.scenario, args.alpha, **_kv(args.env_opt, "--env-opt"))  # values as the CLI reads them
    dim = env.action_space.shape[0] * K
    rng = np.random.default_rng(args.seed)
    if not args.init_std > 0:
        ap.error(f"--init-std is {args.init_std}; give a positive number")
    res = cem_search(lambda z, _s: mean_metrics(env, z, args.train_seeds, K), dim, args.iters, args.pop, args.elite,
                     args.init_std, key=metric, seeds_of=lambda _i: [0], rng=rng)
    best = (res.score, res.latent, res.metrics)
    history, violations = [round(h, 4) for h in res.history], int(res.violations)
    m = best[2]
    out: dict[str, Any] = {"scenario": args.scenario, "alpha": getattr(env, "alpha", None),
                           **({"time_blocks": K} if K > 1 else {}),
                           "episodes": args.iters * args.pop * len(args.train_seeds), "best_objective": best[0]}
    out.update({k: m[k] for k in reported})
    out.update({"violations": violations, "best_latent": [round(float(x), 4) for x in best[1]],
                "best_per_iteration": history})
    if args.eval_seeds is not None:  # z = 0 on the training seeds, both latents on the held-out ones
        zero = np.zeros(dim)
        keys = (metric, *reported, "violations")
        held = {"best": mean_metrics(env, best[1], args.eval_seeds, K),
                "zero": mean_metrics(env, zero, args.eval_seeds, K)}
        out.update({"objective": metric, "train_seeds": args.train_seeds,
                    "zero_latent_objective": mean_metrics(env, zero, args.train_seeds, K)[metric],
                    "eval_seeds": args.eval_seeds,
                    "eval": {name: {k: v[k] for k in keys} for name, v in held.items()}})
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
