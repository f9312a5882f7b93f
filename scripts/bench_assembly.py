"""Benchmark the assembly domain: decisions per second and projection latency, against a naive reference.

For every scale a random latent policy runs episodes of the real environment (Pinocchio dynamics,
the projection in the loop) until ``--decisions`` decisions have been made. Measured side by side in
the same process, so that ratios hold on a noisy machine:

* ``decisions_per_s``: decisions / wall time of ``env.step`` (projection + checker + simulation);
  ``cpu_decisions_per_s`` / ``cpu_step_us_p50``: the same by the process's CPU time (``time.process_time``), which
  a machine shared with other jobs inflates far less than the wall time (their preemptions are not counted);
* ``projection_us_p50`` / ``_p99``: wall time of the whole projection ``Π_s`` per decision
  (assignment + every continuous QP with its exact finish), from the projector's own timer;
* ``qp_us_p50``: one continuous QP (ours) per block;
* ``reference_us_p50``: a naive reference projection of the same decision: our assignment and
  decoding, with every continuous QP (same block, same decoded point ``v``) solved by
  ``scipy.optimize.minimize(method="SLSQP")`` from ``v`` instead of our QP, on the first
  ``--reference`` decisions (``slsqp_us_p50``: SLSQP alone, per block, beside ``qp_us_p50``);
* ``reference_max_abs_diff``: largest distance between SLSQP's and our solution (a sanity check of
  both) and ``reference_failures`` (SLSQP reports failure or returns an infeasible point);
* ``qp_status``: how often each path of the continuous projection was taken.

Usage::

    python scripts/bench_assembly.py [--scales J10R3,J100R5] [--decisions 3000] [--reference 300]

Prints one JSON object keyed by scale.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter

import numpy as np

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.projection.projector import decode_block, sanitize_latent
from cps_lirl.projection.reference import slsqp_projection as slsqp

from benchutil import warm_up


def bench(scale: str, decisions: int, n_ref: int, seed: int) -> dict:
    env = AssemblyEnv(f"assembly/{scale}", alpha=0.5)
    spec = env.spec_logic
    rng = np.random.default_rng(seed)
    warm_up(env, np.random.default_rng(seed + 1))
    env.reset(seed=seed)
    step_s, cpu_s, proj_us, qp_us, ref_us, slsqp_us = [], [], [], [], [], []
    statuses: Counter = Counter()
    max_diff, ref_fail, episodes = 0.0, 0, 0
    while len(step_s) < decisions:
        z = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        c0 = time.process_time()
        t0 = time.perf_counter()
        _, _, term, trunc, info = env.step(z)
        step_s.append(time.perf_counter() - t0)
        cpu_s.append(time.process_time() - c0)
        if info["cost"] != 0:
            raise AssertionError(f"{scale}: a projected step has violations {info['violations']}")
        res = env.last_projection
        proj_us.append(res.solve_time_s * 1e6)
        for q in res.qp:
            qp_us.append(q.solve_time_s * 1e6)
            statuses[q.status] += 1
        if len(ref_us) < n_ref and res.action.blocks:
            z_c = sanitize_latent(z, spec.latent_dim)[spec.n_features:]
            total = 0.0
            for b, q in zip(res.action.blocks, res.qp):
                x_ref, ok, dt = slsqp(b, decode_block(b, z_c))
                total += dt
                slsqp_us.append(dt * 1e6)
                ref_fail += not ok
                if ok:
                    max_diff = max(max_diff, float(np.max(np.abs(x_ref - q.x))))
            # the same projection with SLSQP in place of our QP: its assignment and decode time plus SLSQP
            ref_us.append((res.solve_time_s - sum(q.solve_time_s for q in res.qp) + total) * 1e6)
        if term or trunc:
            episodes += 1
            env.reset(seed=seed + episodes)
    n_qp = sum(statuses.values())
    p50 = float(np.percentile(proj_us, 50))
    ref50 = float(np.percentile(ref_us, 50)) if ref_us else float("nan")
    return {
        "decisions": len(step_s), "episodes_finished": episodes,
        "decisions_per_s": round(len(step_s) / float(np.sum(step_s)), 1),
        "step_us_p50": round(float(np.percentile(step_s, 50)) * 1e6, 1),
        "cpu_decisions_per_s": round(len(cpu_s) / float(np.sum(cpu_s)), 1),
        "cpu_step_us_p50": round(float(np.percentile(cpu_s, 50)) * 1e6, 1),
        "projection_us_p50": round(p50, 1), "projection_us_p99": round(float(np.percentile(proj_us, 99)), 1),
        "qp_us_p50": round(float(np.percentile(qp_us, 50)), 1) if qp_us else None,
        "slsqp_us_p50": round(float(np.percentile(slsqp_us, 50)), 1) if slsqp_us else None,
        "reference_us_p50": round(ref50, 1), "reference_speedup": round(ref50 / p50, 2),
        "reference_decisions": len(ref_us), "reference_failures": ref_fail,
        "reference_max_abs_diff": max_diff,
        "qp_status": {k: round(v / n_qp, 4) for k, v in sorted(statuses.items())},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scales", default="J10R3,J20R3,J50R5,J100R5")
    ap.add_argument("--decisions", type=int, default=3000)
    ap.add_argument("--reference", type=int, default=300, help="decisions also solved by the SLSQP reference")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    out = {s: bench(s, args.decisions, args.reference, args.seed) for s in args.scales.split(",")}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
