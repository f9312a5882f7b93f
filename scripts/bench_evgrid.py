"""Benchmark the EV-charging domain: steps per second and projection latency, against a naive reference.

For every scenario a random latent policy runs days of the real environment (LinDistFlow projection
in the loop, the nonlinear sweep as checker) until ``--steps`` decision steps have been made.
Measured side by side in the same process, so that ratios hold on a noisy machine:

* ``steps_per_s``: decision steps / wall time of ``env.step`` (projection + checker + simulation);
* ``projection_us_p50`` / ``_p99``: wall time of the whole projection ``Pi_s`` per decision step
  (assignment of waiting cars + the power QP over every connected car with its exact finish), from
  the env's own timer;
* ``qp_us_p50``: the power QP (ours) per step that has one, from its own timer: where the EV block kernel
  has already run the QP's first paths (interior, box, certified dual) in the same compiled call, this is
  only what follows them (``qp_us_p50_on_reference_steps`` times the whole QP on its own);
* ``reference_us_p50``: the naive reference projection on the first ``--reference`` steps that have a
  block: the same assignment and rows (their measured time), with the QP (same block, same decoded
  point ``v``) solved by ``scipy.optimize.minimize(method="SLSQP")`` from ``v`` instead of ours -- the
  same unit as ``projection_us`` (the shared part is our projection less our QP's own timer, so it keeps
  the first paths' arithmetic that runs inside the block kernel: a few microseconds against SLSQP's
  milliseconds); ``reference_speedup`` = its p50 / ours. SLSQP is timed in the loop,
  right after the step whose block it solves, so that it runs under the same conditions as ours (the
  step's simulation and check between two projections leave the caches cold: small numpy calls then
  cost several times what they cost in a tight loop);
* ``qp_us_p50_on_reference_steps`` / ``slsqp_us_p50``: the whole QP alone (ours: ``QPProjector.project`` from
  ``v``, first paths included, timed right before SLSQP) and SLSQP, on those steps;
* ``qp_us_p50_warm`` / ``slsqp_us_p50_warm``: the same QPs solved again after the loop, one after another
  (warm caches), ours and SLSQP;
* ``qp_us_p50_active`` / ``slsqp_us_p50_active``: the QP alone, ours and SLSQP, on the reference steps where the
  decoded point is outside the polytope (a real projection; elsewhere both only confirm feasibility);
* ``reference_max_abs_diff`` (kW): largest distance between SLSQP's and our solution (a sanity check of
  both) and ``reference_failures`` (SLSQP reports failure or returns an infeasible point);
* ``qp_status``: how often each path of the continuous projection was taken.

Usage::

    python scripts/bench_evgrid.py [--scenarios evgrid/default,evgrid/large] [--steps 3000] [--reference 300]

Prints one JSON object keyed by scenario.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter

import numpy as np

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.projection.projector import Projector, decode_block
from cps_lirl.projection.reference import slsqp_projection as slsqp

from benchutil import warm_up


def bench(scenario: str, steps: int, n_ref: int, seed: int) -> dict:
    env = EVGridEnv(scenario)
    spec = env.spec_logic
    rng = np.random.default_rng(seed)
    warm_up(env, np.random.default_rng(seed + 1))
    qp_alone = Projector(spec).qp
    env.reset(seed=seed)
    step_s, proj_us, qp_us, ref_us = [], [], [], []
    ref_active, ours_active, slsqp_us, ours_qp = [], [], [], []
    statuses: Counter = Counter()
    max_diff, ref_fail, days, blocks = 0.0, 0, 0, []
    while len(step_s) < steps:
        z = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        t0 = time.perf_counter()
        _, _, term, trunc, info = env.step(z)
        step_s.append(time.perf_counter() - t0)
        if info["cost"] != 0:
            raise AssertionError(f"{scenario}: a projected step has violations {info['violations']}")
        res = env.last_projection
        proj_us.append(res.solve_time_s * 1e6)
        for q in res.qp:
            qp_us.append(q.solve_time_s * 1e6)
            statuses[q.status] += 1
        if len(ref_us) < n_ref and res.action.blocks:
            z_c = spec.effective_latent(z)[spec.n_features:]  # what the env decoded: the prior plus z
            # the rest of this step's projection (assignment, rows, margins) is shared with the reference
            rest_s = res.solve_time_s - sum(q.solve_time_s for q in res.qp)
            ref_s = rest_s
            for b, q in zip(res.action.blocks, res.qp):
                v = decode_block(b, z_c)
                t_q = time.perf_counter()
                qp_alone.project(b, v)  # the whole QP on its own, in the loop like SLSQP
                ours_s = time.perf_counter() - t_q
                x_ref, ok, dt = slsqp(b, v)  # outside env.step's timer, before the next step's projection
                ref_s += dt
                slsqp_us.append(dt * 1e6)
                ours_qp.append(ours_s * 1e6)
                if q.status != "interior":
                    ref_active.append(dt * 1e6)
                    ours_active.append(ours_s * 1e6)
                ref_fail += not ok
                if ok:
                    max_diff = max(max_diff, float(np.max(np.abs(x_ref - q.x))))
                blocks.append((b, v))
            ref_us.append(ref_s * 1e6)
        if term or trunc:
            days += 1
            env.reset(seed=seed + days)
    # the same QPs again, one after another (warm): ours on a fresh projector, then SLSQP
    qp_warm = Projector(spec).qp
    ours_warm, slsqp_warm = [], []
    for b, v in blocks:
        t0 = time.perf_counter()
        qp_warm.project(b, v)
        ours_warm.append((time.perf_counter() - t0) * 1e6)
    for b, v in blocks:
        slsqp_warm.append(slsqp(b, v)[2] * 1e6)
    n_qp = sum(statuses.values())
    p50 = float(np.percentile(proj_us, 50))
    ref50 = float(np.percentile(ref_us, 50)) if ref_us else float("nan")
    return {
        "steps": len(step_s), "days_finished": days, "chargers": env.R, "grid_rows": spec.grid.m,
        "steps_per_s": round(len(step_s) / float(np.sum(step_s)), 1),
        "step_us_p50": round(float(np.percentile(step_s, 50)) * 1e6, 1),
        "projection_us_p50": round(p50, 1), "projection_us_p99": round(float(np.percentile(proj_us, 99)), 1),
        "qp_us_p50": round(float(np.percentile(qp_us, 50)), 1) if qp_us else None,
        "reference_us_p50": round(ref50, 1), "reference_speedup": round(ref50 / p50, 2),
        "qp_us_p50_on_reference_steps": round(float(np.percentile(ours_qp, 50)), 1) if ours_qp else None,
        "slsqp_us_p50": round(float(np.percentile(slsqp_us, 50)), 1) if slsqp_us else None,
        "qp_us_p50_warm": round(float(np.percentile(ours_warm, 50)), 1) if ours_warm else None,
        "slsqp_us_p50_warm": round(float(np.percentile(slsqp_warm, 50)), 1) if slsqp_warm else None,
        "reference_steps": len(ref_us), "reference_failures": ref_fail,
        "active_steps": len(ref_active),
        "qp_us_p50_active": round(float(np.percentile(ours_active, 50)), 1) if ours_active else None,
        "slsqp_us_p50_active": round(float(np.percentile(ref_active, 50)), 1) if ref_active else None,
        "reference_max_abs_diff": max_diff,
        "qp_status": {k: round(v / n_qp, 4) for k, v in sorted(statuses.items())},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", default="evgrid/default,evgrid/large")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--reference", type=int, default=300, help="steps whose QP is also solved by the SLSQP reference")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    out = {s: bench(s, args.steps, args.reference, args.seed) for s in args.scenarios.split(",")}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
