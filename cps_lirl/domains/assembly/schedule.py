"""The assembly CP-SAT model: allocation, sequencing and trajectory modes of every operation (:func:`solve_schedule`).

The planners of :mod:`cps_lirl.domains.assembly.planners` call it: with one trajectory mode per operation
and the makespan as objective (the hierarchical ``energy-opt`` / ``time-opt``), or with ``n_modes`` modes
and the env's alpha-weighted normalised objective (``cpsat-ref``). Hints come from earlier plans and an
earliest-finish-time list schedule. The result is a :class:`Plan`: per workcell the ordered tasks with
their mode, the planned times and what the solver said.

Sequence-dependent setup. An operation's approach starts at the pose its workcell's previous
operation left (home for the first). With ``setup="exact"`` the model has one circuit per workcell
(``AddCircuit`` over the tasks eligible there), a previous-pose variable per (task, workcell) fixed
by the chosen arc, and the duration/energy of each (task, workcell) read from the mode table at
(previous pose, mode): the plan's durations are those the env executes (up to the time grid,
rounded up), and holding energy is exact per idle gap. The circuits have ``n^2`` arcs per workcell,
so above ``exact_max_tasks`` tasks (``setup="auto"``) the model uses ``setup="max"``: no circuits,
each operation's duration is its largest over the previous poses (so the plan is conservative and
its semi-active execution never starts later), its energy the mean over previous poses, holding at
each workcell's mean holding power. The reported bound is then the bound of that estimate, not of
the exact problem; ``planner/setup`` says which model ran.

Routing. In scenarios with ``"routing": "same_workcell"`` (the elevator door-header lines) every
operation of a job runs on the workcell of its first (equal presence literals), and a workcell holds
one job from its first operation's start to its last one's end (an optional job interval per
workcell in a no-overlap); the hints respect the same rules. Multi-arm workcells need nothing else:
their mode tables give the operation's duration and energy (slowest arm + machine step).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from cps_lirl.domains.assembly.modes import ModeTable
from cps_lirl.errors import ConfigError

log = logging.getLogger(__name__)

SETUPS = ("auto", "exact", "max")
ENERGY_UNIT = 0.01  # J per integer energy unit in the model


@dataclass
class Plan:
    """A schedule: per workcell the ordered tasks with their mode; what the solver said."""

    sequences: list[list[tuple[int, int]]]  # per workcell: (task, mode) in order
    start: np.ndarray  # (T,) planned start [s]
    end: np.ndarray  # (T,) planned end [s]
    cell: np.ndarray  # (T,) workcell
    mode: np.ndarray  # (T,) mode index
    info: dict[str, Any] = field(default_factory=dict)


def _weights(env: Any, alpha: float) -> tuple[float, float, float]:
    """``(w_C per s, w_E per J, constant)``: env objective = -(w_C C + w_E E - constant)."""
    mc, sc_, me, se = env.norm
    return alpha / sc_, (1 - alpha) / se, alpha * mc / sc_ + (1 - alpha) * me / se


def solve_schedule(env: Any, table: ModeTable, objective: str = "makespan", time_limit: float = 60.0,
                   setup: str = "auto", exact_max_tasks: int = 100, time_unit: float = 0.01, workers: int = 2,
                   seed: int = 0, deadline: float | None = None,
                   warm_starts: Sequence[tuple[Plan, int]] = ()) -> Plan:
    """Allocate and sequence every operation (and choose its mode) with CP-SAT.

    Args:
        env: the (unwrapped) :class:`~cps_lirl.domains.assembly.env.AssemblyEnv` (scenario, alpha, norm).
        table: trajectory modes (one mode for the hierarchical schedulers).
        objective: ``"makespan"`` or ``"weighted"`` (the env's alpha-weighted normalised objective).
        time_limit: solver limit [s] (``deadline``, a ``perf_counter`` time, caps it further).
        setup: ``"exact"`` (circuits), ``"max"`` (conservative estimate) or ``"auto"``.
        warm_starts: ``(plan, mode)`` pairs: earlier plans (e.g. the hierarchical ones) whose
            sequences, every operation at ``mode`` of this table, are candidate hints.
    """
    from ortools.sat.python import cp_model as cp  # lazy: optional solver (OR-Tools CP-SAT)

    t_build = time.perf_counter()
    if objective not in ("makespan", "weighted"):
        raise ConfigError("planner", "objective", f"is {objective!r}", ("makespan", "weighted"))
    if setup not in SETUPS:
        raise ConfigError("planner", "setup", f"is {setup!r}", SETUPS)
    J, R, K = env.J, env.R, env.K
    T = J * K
    if setup == "auto":
        setup = "exact" if T <= exact_max_tasks else "max"
    M = table.n_modes
    P = K + 1
    unit = float(time_unit)
    Dint = np.ceil(table.duration / unit - 1e-9).astype(np.int64)  # (R, P, K, M), rounded up
    Eint = np.round(table.energy / ENERGY_UNIT).astype(np.int64)
    elig = table.eligible
    task_op = np.arange(T) % K
    # horizon: every operation in series at its slowest
    H = int(sum(Dint[:, :, k, :][elig[:, k]].max() for k in task_op)) + 1
    m = cp.CpModel()
    s = [m.new_int_var(0, H, f"s{t}") for t in range(T)]
    e = [m.new_int_var(0, H, f"e{t}") for t in range(T)]
    C = m.new_int_var(0, H, "C")
    if M > 1:
        mode = [m.new_int_var(0, M - 1, f"m{t}") for t in range(T)]
    else:
        mode = [m.new_constant(0) for _ in range(T)]
    emax = int(Eint.max())
    en = [m.new_int_var(0, emax, f"E{t}") for t in range(T)]
    dmax = int(Dint.max())
    dur = [m.new_int_var(0, dmax, f"d{t}") for t in range(T)]
    pres: dict[tuple[int, int], Any] = {}
    V: dict[str, dict[Any, Any]] = {k: {} for k in ("idx", "d_tr", "e_tr", "b", "empty", "init", "first", "last",
                                                    "gap", "arc")}
    Dmax = Dint.max(axis=1)  # (R, K, M): "max" setup estimates
    Emean = np.round(Eint.mean(axis=1)).astype(np.int64)
    prev_of: dict[tuple[int, int], Any] = {}
    for t in range(T):
        k = task_op[t]
        lits = []
        for r in np.flatnonzero(elig[:, k]):
            lit = m.new_bool_var(f"x{t}_{r}")
            pres[t, int(r)] = lit
            lits.append(lit)
        m.add_exactly_one(lits)
        m.add(e[t] == s[t] + dur[t])
        m.add(C >= e[t])
        if k > 0:
            m.add(s[t] >= e[t - 1])
            if env.spec_logic.same_workcell:  # routing: a workpiece stays on its first operation's workcell
                for r in np.flatnonzero(elig[:, k]):
                    m.add(pres[t, int(r)] == pres[t - k, int(r)])
    idle_terms: list[tuple[float, Any]] = []  # (holding W per time unit, var)
    for r in range(R):
        tasks_r = [t for t in range(T) if (t, r) in pres]
        ivs = []
        for t in tasks_r:
            k, lit = task_op[t], pres[t, r]
            ivs.append(m.new_optional_interval_var(s[t], dur[t], e[t], lit, f"iv{t}_{r}"))
            if setup == "exact":
                prev = m.new_int_var(0, P - 1, f"p{t}_{r}")
                idx = m.new_int_var(0, P * M - 1, f"i{t}_{r}")
                m.add(idx == prev * M + mode[t])
                d_tr = m.new_int_var(0, dmax, f"d{t}_{r}")
                e_tr = m.new_int_var(0, emax, f"E{t}_{r}")
                V["idx"][t, r] = idx
                m.add_element(idx, Dint[r, :, k, :].reshape(-1).tolist(), d_tr)
                m.add_element(idx, Eint[r, :, k, :].reshape(-1).tolist(), e_tr)
                prev_of[t, r] = prev
            else:
                d_tr = m.new_int_var(0, dmax, f"d{t}_{r}")
                e_tr = m.new_int_var(0, emax, f"E{t}_{r}")
                m.add_element(mode[t], Dint[r, :, k, :].max(axis=0).tolist(), d_tr)
                m.add_element(mode[t], Emean[r, k].tolist(), e_tr)
            V["d_tr"][t, r], V["e_tr"][t, r] = d_tr, e_tr
            m.add(dur[t] == d_tr).only_enforce_if(lit)
            m.add(en[t] == e_tr).only_enforce_if(lit)
            if setup == "max" and objective == "weighted":  # busy time of the cell at mean holding power
                b = m.new_int_var(0, dmax, f"b{t}_{r}")
                m.add(b == d_tr).only_enforce_if(lit)
                m.add(b == 0).only_enforce_if(~lit)
                V["b"][t, r] = b
                idle_terms.append((-float(table.hold_w[r].mean()), b))
        m.add_no_overlap(ivs)
        if env.spec_logic.same_workcell:  # the workcell holds one workpiece from its first op to its last
            m.add_no_overlap([m.new_optional_interval_var(s[j * K], m.new_int_var(0, H, f"w{j}_{r}"), e[j * K + K - 1],
                                                          pres[j * K, r], f"job{j}_{r}")
                              for j in range(J) if (j * K, r) in pres])
        if setup == "max" and objective == "weighted":
            idle_terms.append((float(table.hold_w[r].mean()), C))
        if setup == "exact":
            node = {t: i + 1 for i, t in enumerate(tasks_r)}
            arcs = []
            empty = m.new_bool_var(f"empty{r}")
            arcs.append((0, 0, empty))
            V["empty"][r] = empty
            init = m.new_int_var(0, H, f"init{r}") if objective == "weighted" else None
            if init is not None:
                m.add(init == C).only_enforce_if(empty)
                V["init"][r] = init
                idle_terms.append((float(table.hold_w[r, 0]), init))
            idle = {}
            for t in tasks_r:
                lit = pres[t, r]
                arcs.append((node[t], node[t], ~lit))
                first, last = m.new_bool_var(f"f{t}_{r}"), m.new_bool_var(f"l{t}_{r}")
                arcs.append((0, node[t], first))
                arcs.append((node[t], 0, last))
                V["first"][t, r], V["last"][t, r] = first, last
                m.add(prev_of[t, r] == 0).only_enforce_if(first)
                if objective == "weighted":
                    gap = m.new_int_var(0, H, f"g{t}_{r}")
                    idle[t] = gap
                    V["gap"][t, r] = gap
                    m.add(gap == 0).only_enforce_if(~lit)
                    m.add(gap == C - e[t]).only_enforce_if(last)
                    m.add(init == s[t]).only_enforce_if(first)
                    idle_terms.append((float(table.hold_w[r, task_op[t] + 1]), gap))
            for i in tasks_r:
                for j in tasks_r:
                    if i == j or (i // K == j // K and j < i):  # a job's later op never precedes
                        continue
                    a = m.new_bool_var(f"a{i}_{j}_{r}")
                    arcs.append((node[i], node[j], a))
                    V["arc"][i, j, r] = a
                    m.add(s[j] >= e[i]).only_enforce_if(a)
                    m.add(prev_of[j, r] == int(task_op[i]) + 1).only_enforce_if(a)
                    if objective == "weighted":
                        m.add(idle[i] == s[j] - e[i]).only_enforce_if(a)
            m.add_circuit(arcs)
    m.add(sum(dur) <= R * C)  # redundant: total work fits R workcells
    wC, wE, const = _weights(env, env.alpha)
    # a complete hint: the best earliest-finish-time list schedule on the model's own durations, over
    # a few mode choices (grid: all time-optimal, all energy-optimal, a per-operation cost proxy)
    hint_modes = [np.zeros((R, P, K), dtype=int)]
    if M > 1:
        proxy = wC * table.duration / R + wE * table.energy
        hint_modes += [np.full((R, P, K), M - 3, dtype=int), np.argmin(proxy, axis=-1)]
    D_model = Dint if setup == "exact" else np.broadcast_to(Dmax[:, None], Dint.shape)
    hints = [_eft_schedule(J, R, elig, D_model, hm, env.spec_logic.same_workcell) for hm in hint_modes]
    hints += [_semi_active(J, R, p, mm, D_model) for p, mm in warm_starts]
    hint_obj = [_hint_objective(h, objective, table, Eint, Emean, setup, unit, wC, wE) for h in hints]
    g = hints[int(np.argmin(hint_obj))]
    log.debug("hint objectives %s", hint_obj)
    _add_hint(m, g, V, s, e, dur, en, mode, C, pres, prev_of, Dint, Eint, Dmax, Emean, M, setup)
    if objective == "makespan":
        m.minimize(C)
        scale = unit  # model objective -> seconds
    else:
        expr = wC * unit * C + wE * ENERGY_UNIT * sum(en)
        expr += sum(wE * w * unit * v for w, v in idle_terms)
        m.minimize(expr)
        scale = 1.0
    build_s = time.perf_counter() - t_build
    limit = float(time_limit)
    if deadline is not None:
        # CP-SAT overshoots by ~0.3 s; then the read-out (~1 s per 500 tasks on a loaded core)
        limit = min(limit, deadline - time.perf_counter() - 1.0 - T / 500)
    limit = max(limit, 0.5)
    solver = cp.CpSolver()
    solver.parameters.max_time_in_seconds = limit
    solver.parameters.num_workers = int(workers)
    solver.parameters.random_seed = int(seed)
    solver.parameters.cp_model_probing_level = 0  # probing the circuit literals costs seconds per model
    t0 = time.perf_counter()
    status = solver.solve(m)
    solve_s = time.perf_counter() - t0
    name = solver.status_name(status)
    if status in (cp.OPTIMAL, cp.FEASIBLE):
        obj, bound = solver.objective_value * scale, solver.best_objective_bound * scale
        start = np.array([solver.value(v) for v in s], dtype=float) * unit
        end = np.array([solver.value(v) for v in e], dtype=float) * unit
        cell = np.array([next(r for r in range(R) if (t, r) in pres and solver.boolean_value(pres[t, r]))
                         for t in range(T)])
        modes = np.array([solver.value(v) for v in mode], dtype=int)
    else:  # stopped before its first solution (e.g. in presolve): the hint is the plan
        log.warning("CP-SAT stopped with status %s after %.1f s on %s: executing its hint (EFT list schedule)", name,
                    limit, env.scenario_name)
        name = f"{name}:hint"
        start, cell, modes = g["start"] * unit, g["cell"].copy(), g["mode"].copy()
        end = start + g["dur"] * unit
        obj, bound = _hint_objective(g, objective, table, Eint, Emean, setup, unit, wC, wE), -np.inf
    # a valid bound of the model even when the search has none yet: every duration and energy at its minimum
    Dm = Dint if setup == "exact" else np.broadcast_to(Dmax[:, None], Dint.shape)
    Em = Eint if setup == "exact" else np.broadcast_to(Emean[:, None], Eint.shape)
    dmin = np.array([Dm[elig[:, k]][:, :, k, :].min() for k in range(K)])
    emin = np.array([Em[elig[:, k]][:, :, k, :].min() for k in range(K)])
    c_lb = max(float(dmin.sum()), np.ceil(J * dmin.sum() / R))
    lb = c_lb * unit if objective == "makespan" else wC * unit * c_lb + wE * ENERGY_UNIT * J * float(emin.sum())
    bound_source = "solver" if bound >= lb else "analytic"
    bound = float(max(bound, lb))
    seqs = [[(int(t), int(modes[t])) for t in sorted(np.flatnonzero(cell == r), key=lambda t: (start[t], t))]
            for r in range(R)]
    info = {"planner/status": name, "planner/objective_kind": objective, "planner/setup": setup,
            "planner/model_objective": obj, "planner/model_bound": bound, "planner/bound_source": bound_source,
            "planner/gap": float((obj - bound) / max(abs(obj), 1e-9)),
            "planner/plan_makespan": float(end.max()), "planner/solve_s": solve_s, "planner/build_s": build_s,
            "planner/time_limit_s": limit, "planner/n_modes": float(M)}
    if objective == "weighted":  # the same numbers on the env's (higher is better) scale
        info["planner/model_env_objective"] = const - obj
        info["planner/model_env_bound"] = const - bound
    log.info("CP-SAT %s (%s, setup %s) on %s: %s%s, objective %.6g, bound %.6g (gap %.2f%%), %.1f s", objective,
             table.kind, setup, env.scenario_name, name, "" if name == "OPTIMAL" else " (stopped at the time limit)",
             obj, bound, 100 * info["planner/gap"], solve_s)
    return Plan(seqs, start, end, cell, modes, info)


def _hint_objective(g: dict[str, Any], objective: str, table: ModeTable, Eint: np.ndarray, Emean: np.ndarray,
                    setup: str, unit: float, wC: float, wE: float) -> float:
    """The model's objective at the hint schedule (same terms as the model)."""
    start, d, cell, md, prev = g["start"], g["dur"], g["cell"], g["mode"], g["prev"]
    end = start + d
    C = int(end.max())
    if objective == "makespan":
        return C * unit
    k = np.arange(len(start)) % Eint.shape[2]
    E = Eint[cell, prev, k, md] if setup == "exact" else Emean[cell, k, md]
    hold = 0.0
    for r, seq in enumerate(g["seqs"]):
        if setup != "exact":
            hold += table.hold_w[r].mean() * (C - sum(int(d[t]) for t in seq))
            continue
        t_prev, p = 0, 0
        for t in seq:
            hold += table.hold_w[r, p] * (int(start[t]) - t_prev)
            t_prev, p = int(end[t]), int(k[t]) + 1
        hold += table.hold_w[r, p] * (C - t_prev)
    return wC * unit * C + wE * ENERGY_UNIT * float(E.sum()) + wE * unit * hold


def _semi_active(J: int, R: int, plan: Plan, mode: int, D: np.ndarray) -> dict[str, Any]:
    """A hint from another plan's sequences, every operation at ``mode``, each started as early as its
    workcell and its job allow (in the plan's order of starts, so the result is feasible)."""
    K = D.shape[2]
    T = J * K
    free, pose = np.zeros(R, dtype=np.int64), np.zeros(R, dtype=np.int64)
    ready = np.zeros(J, dtype=np.int64)
    start, dur, prev = (np.zeros(T, dtype=np.int64) for _ in range(3))
    cell = np.asarray(plan.cell, dtype=np.int64).copy()
    seqs: list[list[int]] = [[] for _ in range(R)]
    for t in sorted(range(T), key=lambda t: (plan.start[t], t % K, t)):
        r, j, k = int(cell[t]), t // K, t % K
        d = int(D[r, pose[r], k, mode])
        st = max(int(free[r]), int(ready[j]))
        start[t], dur[t], prev[t] = st, d, pose[r]
        seqs[r].append(t)
        free[r], ready[j], pose[r] = st + d, st + d, k + 1
    return {"start": start, "dur": dur, "cell": cell, "mode": np.full(T, mode, dtype=np.int64), "prev": prev,
            "seqs": seqs}


def _eft_schedule(J: int, R: int, elig: np.ndarray, D: np.ndarray, hint_mode: np.ndarray,
                  same_workcell: bool = False) -> dict[str, Any]:
    """Greedy earliest-finish-time list schedule (integer times) used as the solver's hint
    (``same_workcell``: a job stays on its first workcell, which holds it until its last operation)."""
    K = D.shape[2]
    T = J * K
    bound, holds = np.full(J, -1, dtype=np.int64), np.full(R, -1, dtype=np.int64)
    free, pose = np.zeros(R, dtype=np.int64), np.zeros(R, dtype=np.int64)
    nxt, ready = np.zeros(J, dtype=np.int64), np.zeros(J, dtype=np.int64)
    start, cell, mode, prev = (np.zeros(T, dtype=np.int64) for _ in range(4))
    dur = np.zeros(T, dtype=np.int64)
    seqs: list[list[int]] = [[] for _ in range(R)]
    for _ in range(T):
        best = None
        for j in np.flatnonzero(nxt < K):
            k = int(nxt[j])
            for r in np.flatnonzero(elig[:, k]):
                if same_workcell and (bound[j] not in (-1, r) or holds[r] not in (-1, j)):
                    continue
                mm = int(hint_mode[r, pose[r], k])
                d = int(D[r, pose[r], k, mm])
                st = max(int(free[r]), int(ready[j]))
                key = (st + d, st, int(j), int(r))
                if best is None or key < best[0]:
                    best = (key, int(j), int(r), mm, d, st)
        _, j, r, mm, d, st = best
        t = j * K + int(nxt[j])
        if same_workcell:
            bound[j], holds[r] = r, (j if nxt[j] < K - 1 else -1)
        start[t], dur[t], cell[t], mode[t], prev[t] = st, d, r, mm, pose[r]
        seqs[r].append(t)
        free[r], ready[j], pose[r] = st + d, st + d, nxt[j] + 1
        nxt[j] += 1
    return {"start": start, "dur": dur, "cell": cell, "mode": mode, "prev": prev, "seqs": seqs}


def _add_hint(m: Any, g: dict[str, Any], V: dict[str, dict[Any, Any]], s: list, e: list, dur: list, en: list,
              mode: list, C: Any, pres: dict, prev_of: dict, Dint: np.ndarray, Eint: np.ndarray, Dmax: np.ndarray,
              Emean: np.ndarray, M: int, setup: str) -> None:
    start, d, cell, md, prev = g["start"], g["dur"], g["cell"], g["mode"], g["prev"]
    end = start + d
    Cv = int(end.max())
    m.add_hint(C, Cv)
    nxt_start: dict[int, int] = {}
    for seq in g["seqs"]:
        for a, b in zip(seq, seq[1:]):
            nxt_start[a] = b
    for t in range(len(start)):
        k = t % Dint.shape[2]
        m.add_hint(s[t], int(start[t]))
        m.add_hint(e[t], int(end[t]))
        m.add_hint(dur[t], int(d[t]))
        if M > 1:
            m.add_hint(mode[t], int(md[t]))
        r0 = int(cell[t])
        for (tt, r), lit in pres.items():
            if tt != t:
                continue
            on = r == r0
            m.add_hint(lit, on)
            p = int(prev[t]) if on else 0
            if setup == "exact":
                m.add_hint(prev_of[t, r], p)
                m.add_hint(V["idx"][t, r], p * M + int(md[t]))
                dv, ev = int(Dint[r, p, k, md[t]]), int(Eint[r, p, k, md[t]])
            else:
                dv, ev = int(Dmax[r, k, md[t]]), int(Emean[r, k, md[t]])
            m.add_hint(V["d_tr"][t, r], dv)
            m.add_hint(V["e_tr"][t, r], ev)
            if on:
                m.add_hint(en[t], ev)
            if (t, r) in V["b"]:
                m.add_hint(V["b"][t, r], dv if on else 0)
            if (t, r) in V["first"]:
                seq = g["seqs"][r]
                m.add_hint(V["first"][t, r], on and seq[0] == t)
                m.add_hint(V["last"][t, r], on and seq[-1] == t)
            if (t, r) in V["gap"]:
                gap = 0
                if on:
                    gap = (int(start[nxt_start[t]]) if t in nxt_start else Cv) - int(end[t])
                m.add_hint(V["gap"][t, r], gap)
    for r, lit in V["empty"].items():
        m.add_hint(lit, not g["seqs"][r])
    for r, v in V["init"].items():
        m.add_hint(v, int(start[g["seqs"][r][0]]) if g["seqs"][r] else Cv)
    succ = {(a, b, r) for r, seq in enumerate(g["seqs"]) for a, b in zip(seq, seq[1:])}
    for key, lit in V["arc"].items():
        m.add_hint(lit, key in succ)



__all__ = ["ENERGY_UNIT", "SETUPS", "Plan", "solve_schedule"]
