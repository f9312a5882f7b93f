"""Benchmark the EV-charging domain: steps per second and projection latency, against a naive reference.

For every scenario a random latent policy runs days of the real environment (LinDistFlow projection
in the loop, the nonlinear sweep as checker) until ``--steps`` decision steps have been made.
Measured side by side in the same process, so that ratios hold on a noisy machine:

* ``steps_per_s``: decision steps / wall time of ``env.step`` (projection + checker + simulation);
* ``projection_us_p50`` / ``_p90`` / ``_p99``: wall time of the whole projection ``Pi_s`` per decision step
  (assignment of waiting cars + the power QP over every connected car with its exact finish), around the env's
  call of it (``env.project``; the env's own timer reads the same call);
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

CPU time: on a shared, loaded machine the wall times above include the time the thread waited for a core, so each
is also read from the thread's CPU clock (``time.thread_time_ns``; the ``*_cpu_us_*`` keys): ``projection_cpu_us_p50``
/ ``_p90`` / ``_p99`` around the env's call of the projection (a wrapper on ``env.project``; its wall clock, read
inside the CPU clock's, gives ``projection_us_*``), ``qp_cpu_us_p50_on_reference_steps`` / ``slsqp_cpu_us_p50``
for the QPs on the reference steps and ``reference_cpu_us_p50`` / ``reference_cpu_speedup`` for the whole reference
projection (our projection's CPU time less our QP's own timer, plus SLSQP's CPU time). ``thread_clock_us`` is what one
reading of that clock costs here (the CPU times include about one reading), ``load_avg`` the machine's 1-minute
load when the scenario started.

``--profile`` prints instead where the projection's CPU time goes in the env loop (:func:`profile`).

Usage::

    python scripts/bench_evgrid.py [--scenarios evgrid/default,evgrid/large] [--steps 3000] [--reference 300]
    python scripts/bench_evgrid.py --profile [--scenarios evgrid/large] [--steps 3000]

Prints one JSON object keyed by scenario.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from collections import Counter

import numpy as np

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.projection.projector import Projector, decode_block
from cps_lirl.projection.reference import slsqp_projection as slsqp

from benchutil import warm_up


def _pct(xs: list, q: float) -> float | None:
    return round(float(np.percentile(xs, q)), 1) if xs else None


def _clock_cost_us(n: int = 2000) -> float:
    """The median cost of one ``time.thread_time_ns`` reading, in microseconds."""
    clk = time.thread_time_ns
    d = []
    for _ in range(n):
        t0 = clk()
        d.append(clk() - t0)
    return round(float(np.median(d)) / 1e3, 2)


def bench(scenario: str, steps: int, n_ref: int, seed: int) -> dict:
    env = EVGridEnv(scenario)
    spec = env.spec_logic
    rng = np.random.default_rng(seed)
    warm_up(env, np.random.default_rng(seed + 1))
    qp_alone = Projector(spec).qp
    load = os.getloadavg()[0]
    clk, wall = time.thread_time_ns, time.perf_counter_ns
    timed: list[tuple[int, int]] = []  # (wall ns, CPU ns) of the projection of this step
    project = env.project

    def timed_project(*args, **kwargs):  # the env's call of the projection, between two readings of each clock
        c0 = clk()
        w0 = wall()
        res = project(*args, **kwargs)
        w1 = wall()
        timed.append((w1 - w0, clk() - c0))
        return res

    env.project = timed_project
    env.reset(seed=seed)
    step_s, step_cpu, proj_us, proj_cpu, qp_us, ref_us, ref_cpu = [], [], [], [], [], [], []
    ref_active, ours_active, slsqp_us, ours_qp, slsqp_cpu, ours_qp_cpu = [], [], [], [], [], []
    statuses: Counter = Counter()
    max_diff, ref_fail, days, blocks = 0.0, 0, 0, []
    while len(step_s) < steps:
        z = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
        timed.clear()
        c0 = clk()
        t0 = time.perf_counter()
        _, _, term, trunc, info = env.step(z)
        step_s.append(time.perf_counter() - t0)
        step_cpu.append((clk() - c0) / 1e3)
        if info["cost"] != 0:
            raise AssertionError(f"{scenario}: a projected step has violations {info['violations']}")
        res = env.last_projection
        w_ns, c_ns = timed[0]
        proj_us.append(w_ns / 1e3)
        proj_cpu.append(c_ns / 1e3)
        for q in res.qp:
            qp_us.append(q.solve_time_s * 1e6)
            statuses[q.status] += 1
        if len(ref_us) < n_ref and res.action.blocks:
            z_c = spec.effective_latent(z)[spec.n_features:]  # what the env decoded: the prior plus z
            # the rest of this step's projection (assignment, rows, margins) is shared with the reference
            rest_s = w_ns / 1e9 - sum(q.solve_time_s for q in res.qp)
            ref_s = rest_s
            ref_c = c_ns / 1e3 - sum(q.solve_time_s for q in res.qp) * 1e6
            for b, q in zip(res.action.blocks, res.qp):
                v = decode_block(b, z_c)
                c_q = clk()
                t_q = time.perf_counter()
                qp_alone.project(b, v)  # the whole QP on its own, in the loop like SLSQP
                ours_s = time.perf_counter() - t_q
                ours_c = (clk() - c_q) / 1e3
                c_r = clk()
                x_ref, ok, dt = slsqp(b, v)  # outside env.step's timer, before the next step's projection
                sl_c = (clk() - c_r) / 1e3
                ref_s += dt
                ref_c += sl_c
                slsqp_us.append(dt * 1e6)
                slsqp_cpu.append(sl_c)
                ours_qp.append(ours_s * 1e6)
                ours_qp_cpu.append(ours_c)
                if q.status != "interior":
                    ref_active.append(dt * 1e6)
                    ours_active.append(ours_s * 1e6)
                ref_fail += not ok
                if ok:
                    max_diff = max(max_diff, float(np.max(np.abs(x_ref - q.x))))
                blocks.append((b, v))
            ref_us.append(ref_s * 1e6)
            ref_cpu.append(ref_c)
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
    p50, c50 = float(np.percentile(proj_us, 50)), float(np.percentile(proj_cpu, 50))
    ref50 = float(np.percentile(ref_us, 50)) if ref_us else float("nan")
    refc50 = float(np.percentile(ref_cpu, 50)) if ref_cpu else float("nan")
    return {
        "steps": len(step_s), "days_finished": days, "chargers": env.R, "grid_rows": spec.grid.m,
        "load_avg": round(load, 2), "thread_clock_us": _clock_cost_us(),
        "steps_per_s": round(len(step_s) / float(np.sum(step_s)), 1),
        "steps_per_cpu_s": round(len(step_cpu) / (float(np.sum(step_cpu)) / 1e6), 1),
        "step_us_p50": round(float(np.percentile(step_s, 50)) * 1e6, 1), "step_cpu_us_p50": _pct(step_cpu, 50),
        "projection_us_p50": round(p50, 1), "projection_us_p90": _pct(proj_us, 90),
        "projection_us_p99": _pct(proj_us, 99),
        "projection_cpu_us_p50": round(c50, 1), "projection_cpu_us_p90": _pct(proj_cpu, 90),
        "projection_cpu_us_p99": _pct(proj_cpu, 99),
        "qp_us_p50": _pct(qp_us, 50), "qp_us_p90": _pct(qp_us, 90),
        "reference_us_p50": round(ref50, 1), "reference_speedup": round(ref50 / p50, 2),
        "reference_cpu_us_p50": round(refc50, 1), "reference_cpu_speedup": round(refc50 / c50, 2),
        "qp_us_p50_on_reference_steps": _pct(ours_qp, 50), "qp_cpu_us_p50_on_reference_steps": _pct(ours_qp_cpu, 50),
        "slsqp_us_p50": _pct(slsqp_us, 50), "slsqp_cpu_us_p50": _pct(slsqp_cpu, 50),
        "qp_us_p50_warm": _pct(ours_warm, 50), "slsqp_us_p50_warm": _pct(slsqp_warm, 50),
        "reference_steps": len(ref_us), "reference_failures": ref_fail,
        "active_steps": len(ref_active),
        "qp_us_p50_active": _pct(ours_active, 50), "slsqp_us_p50_active": _pct(ref_active, 50),
        "reference_max_abs_diff": max_diff,
        "qp_status": {k: round(v / n_qp, 4) for k, v in sorted(statuses.items())},
    }


def profile(scenario: str, steps: int, seed: int) -> dict:
    """Where a projection's CPU time goes inside the env loop (``--profile``): ``steps`` random-latent steps with the
    thread's CPU clock around the env's call of the projection, the spec's fused front
    (``EVSpec.choice_and_blocks``: the discrete choice, the block's numbers and the QP's first paths in one compiled
    call, plus the block's Python objects), the QP (``QPProjector.project``) and the rest (the projector's own Python:
    checks, the result objects); ``front_again``: the same fused call repeated at once, i.e. its cost with warm
    caches (the gap to ``front`` is what the step's simulation and check between two projections cost it). Each
    inner clock adds a reading (``thread_clock_us``) to the total. Those are one step in three; of the other two, one
    is projected as it runs (``fused_cpu_us_*``, no inner clocks) and one without the fused front (the projector's
    ``latent_choice`` call, then ``EVSpec.decoded_blocks``: two compiled calls, the same numbers;
    ``two_calls_cpu_us_*``), in turn, so that both see the same load (``two_calls_over_fused_p50``: their ratio)."""
    env = EVGridEnv(scenario)
    spec = env.spec_logic
    rng = np.random.default_rng(seed)
    warm_up(env, np.random.default_rng(seed + 1))
    clk = time.thread_time_ns
    cur: dict[str, int] = {}
    rows: list[tuple[int, int, int, int]] = []
    front = spec.choice_and_blocks
    project = env.project

    def timed_front(*args):
        c0 = clk()
        out = front(*args)
        c1 = clk()
        front(*args)
        cur["again"] = clk() - c1
        cur["front"] = c1 - c0
        return out

    plain: list[float] = []  # the fused front without the inner clocks
    two_calls: list[float] = []
    k = [0]

    def timed_project(*args, **kwargs):
        cur.clear()
        k[0] += 1
        if k[0] % 3 != 0:  # two steps in three: the whole projection alone, fused and as two calls, in turn
            env.projector._fused = None if k[0] % 3 == 2 else front
            c0 = clk()
            res = project(*args, **kwargs)
            (two_calls if k[0] % 3 == 2 else plain).append((clk() - c0) / 1e3)
            env.projector._fused = timed_front
            return res
        qp = env.projector.qp
        qp_project = qp.project

        def timed_qp(*a):
            c = clk()
            r = qp_project(*a)
            cur["qp"] = cur.get("qp", 0) + clk() - c
            return r

        qp.project = timed_qp
        c0 = clk()
        res = project(*args, **kwargs)
        total = clk() - c0 - cur["again"]
        del qp.project
        rows.append((total, cur["front"], cur.get("qp", 0), cur["again"]))
        return res

    spec.choice_and_blocks = timed_front
    env.project = timed_project
    env.reset(seed=seed)
    try:
        for _ in range(steps):
            z = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
            _, _, term, trunc, _ = env.step(z)
            if term or trunc:
                env.reset(seed=seed + len(rows))
    finally:
        del spec.choice_and_blocks
    a = np.array(rows, dtype=np.float64) / 1e3
    rest = a[:, 0] - a[:, 1] - a[:, 2]
    parts = {"total": a[:, 0], "front": a[:, 1], "qp": a[:, 2], "rest": rest, "front_again": a[:, 3]}
    return {"steps": len(rows) + len(two_calls) + len(plain), "load_avg": round(os.getloadavg()[0], 2),
            "thread_clock_us": _clock_cost_us(),
            **{f"{k}_cpu_us_p50": _pct(list(v), 50) for k, v in parts.items()},
            **{f"{k}_cpu_us_p90": _pct(list(v), 90) for k, v in parts.items()},
            "fused_cpu_us_p50": _pct(plain, 50), "fused_cpu_us_p90": _pct(plain, 90),
            "two_calls_cpu_us_p50": _pct(two_calls, 50), "two_calls_cpu_us_p90": _pct(two_calls, 90),
            "two_calls_over_fused_p50": round(float(np.percentile(two_calls, 50) / np.percentile(plain, 50)), 3)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", default="evgrid/default,evgrid/large")
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--reference", type=int, default=300, help="steps whose QP is also solved by the SLSQP reference")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--profile", action="store_true",
                    help="instead of the benchmark: where a projection's CPU time goes (profile(): front, QP, rest)")
    args = ap.parse_args()
    run = (lambda s: profile(s, args.steps, args.seed)) if args.profile else (
        lambda s: bench(s, args.steps, args.reference, args.seed))
    out = {s: run(s) for s in args.scenarios.split(",")}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
