"""The tables and the cross-domain aggregate of a comparison, from its cell files.

* ``tables.md`` / ``tables.csv``: per domain, per scenario x setting x method, the mean and the 95 % Student-t
  interval over seeds (``mean +- t_{0.975, n-1} s / sqrt(n)``, ``n`` the cells that report the metric) of the
  domain metric (assembly ``objective``, evgrid ``revenue``, traffic ``delay``; another domain: the episodic
  return), of the domain's secondary metrics (:data:`SECONDARY`: assembly makespan, energy, completed; evgrid
  energy delivered, unsatisfied cars, peak transformer loading; traffic trip time, wait, queue, throughput,
  teleports), of the violations per 1,000 env steps and of the violations per episode (per cell the mean over its episodes of
  the env's ``violations``, else ``cost/episode``), training and evaluation separately; a metric no cell of a
  method reports is ``-`` (never 0); a reference cell (``random``, a domain's best-known reference, added by the
  comparison when not among its methods) is marked ``(reference)``;
* ``aggregate.json`` / ``aggregate.md``: every cell's evaluation score normalised per task (scenario x setting),
  ``(x - zero) / (one - zero)`` with the metric negated first where lower is better, then pooled over tasks
  per method as the IQM with a stratified-bootstrap 95 % interval, and the probability of improvement between
  every pair of methods over the tasks both ran (:mod:`cps_lirl.experiments.stats`). Only feasible cells are
  pooled (:func:`unpooled_reason`: no evaluation violation, and in assembly a finished schedule); the others
  are counted per method under ``unpooled``.

The 0 is the ``random`` policy's mean on the task. The 1 is the domain's best-known reference
(:data:`REFERENCES`), a cell of its own run on the same evaluation seeds:

* ``best-of`` (assembly: ``cpsat-ref`` with a 10 s time limit; traffic: ``max-pressure``): ``one`` = the
  largest mean of the reference and every method; a method above the reference is listed per task
  (``beats_reference``) and may score above the reference's own score (never above 1 in mean);
* ``bound`` (evgrid: ``session-bound``, the session / Dantzig-Wolfe upper bound of
  :func:`cps_lirl.domains.evgrid.bounds.session_bound` on every evaluation day, valid for any controller
  that keeps the grid rows): the 1 is the bound *of the same days*: with ``b_s`` the bound's mean over the
  days of seed ``s`` and ``D`` random's mean gap to it (``mean_s (b_s - r_s)``), a cell of seed ``s``
  scores ``1 - (b_s - x) / D`` (so 0 = random's mean, 1 = no gap to the bound); a score above 1 of a cell
  without violations is impossible and raises naming the cell (a cell with violations, e.g. unprojected,
  may earn more than the bound and is listed in ``above_bound``);
* other domains (platform), a task whose reference cell is missing, or references switched off
  (``compare --no-reference``): the best method's mean measured in this comparison (``best-measured``).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from cps_lirl.experiments.stats import normalise, stratified_bootstrap_iqm, stratified_bootstrap_poi, t_ci
from cps_lirl.io import atomic_write_csv, atomic_write_json, atomic_write_text

log = logging.getLogger(__name__)

REFERENCE = "random"
VIOL_KEY = "violations_per_1k_steps"
DOMAIN_METRIC = {"assembly": ("objective", 1), "evgrid": ("revenue", 1), "traffic": ("delay", -1)}
DEFAULT_METRIC = ("charts/episodic_return", 1)
#: the name of the EV station's bound reference cell (not a policy: no controller runs in it)
BOUND = "session-bound"


@dataclass(frozen=True)
class Reference:
    """A domain's best-known reference: the cell that gives the normalised score's 1."""

    name: str
    """The reference cell's method name (a registered policy, or :data:`BOUND`)."""
    rule: str
    """``best-of``: the 1 is the best mean of this reference and the methods; ``bound``: the 1 is this upper
    bound on the same days (a score above 1 is a bug)."""
    options: dict[str, Any] = field(default_factory=dict)
    """Policy options of the reference cell (the bound's: :func:`session_bound`'s ``rounds``, ``time_limit``)."""


REFERENCES = {"assembly": Reference("cpsat-ref", "best-of", {"time_limit": 10.0}),
              "evgrid": Reference(BOUND, "bound", {"rounds": 300, "time_limit": 60.0}),
              "traffic": Reference("max-pressure", "best-of")}
NORMALISATION = ("score normalised per task (scenario x setting): 0 = the random policy's mean; 1 = assembly: the "
                 "best mean of cpsat-ref (10 s time limit) and the methods without evaluation violations whose "
                 "schedules finished, evgrid: "
                 "the session (Dantzig-Wolfe) upper bound on the revenue of the same evaluation days (a cell scores "
                 "1 - (its days' bound - its revenue) / random's mean gap to the bound; never above 1), traffic: the "
                 "best mean of max-pressure and the methods without evaluation violations, other domains: the best "
                 "such method's mean measured in this comparison; lower-is-better metrics (traffic delay) are "
                 "negated first")
NORMALISATION_MEASURED = ("score normalised per task (scenario x setting): 0 = the random policy's mean, 1 = the best "
                          "mean of a method without evaluation violations measured in this comparison (not a "
                          "best-known reference: references switched off); lower-is-better metrics (traffic delay) "
                          "are negated first")
#: a revenue above the bound by more than this (relative to the bound, at least 1e-6 absolute) is a bug
BOUND_TOL = 1e-6


def reference_of(domain: str) -> Reference | None:
    """The domain's best-known reference (None: the best method measured gives the 1)."""
    return REFERENCES.get(domain)


def domain_metric(domain: str) -> tuple[str, int]:
    return DOMAIN_METRIC.get(domain, DEFAULT_METRIC)


def _group(cells: list[dict[str, Any]], *keys: str) -> dict[tuple, list[dict[str, Any]]]:
    out: dict[tuple, list[dict[str, Any]]] = {}
    for c in cells:
        out.setdefault(tuple(c[k] for k in keys), []).append(c)
    return out


#: a cell's own cost, read from the cell's top level (phase ``"cell"`` in the table rows): wall and CPU seconds
#: of training and evaluation together (cells written before ``cpu_s`` was recorded have only ``wall_s``)
COST_KEYS = ("wall_s", "cpu_s")
#: violations per episode (a table row's metric name; no cell stores it): per cell the mean over the phase's
#: episodes of the env's ``violations``, else of the loop's ``cost/episode`` (the counts ``VIOL_KEY`` sums)
VIOL_EP_KEY = "violations_per_episode"
VIOL_COUNTS = ("violations", "cost/episode")


class Metric(NamedTuple):
    """A column of a domain's table: a key of the cells' ``eval`` / ``train`` blocks and its header."""

    key: str
    label: str


#: per domain the metrics shown beside the domain metric, each as the env reports it in its episode metrics
#: (assembly ``AssemblyEnv.episode_metrics``, evgrid ``EVChargingEnv.episode_metrics``, traffic the tripinfo
#: and teleport metrics of ``TrafficEnv``); a cell without the key (an older cell, another env) shows "-"
SECONDARY = {
    "assembly": (Metric("makespan", "makespan s"), Metric("energy", "energy J"),
                 Metric("completed", "completed (share of episodes)")),
    "evgrid": (Metric("energy_delivered_kwh", "delivered kWh"), Metric("unsatisfied_cars", "unsatisfied cars"),
               Metric("peak_transformer_kva", "peak kVA"), Metric("peak_transformer_loading", "peak kVA / rating")),
    "traffic": (Metric("trip_time", "trip time s"), Metric("waiting_time", "wait s"), Metric("queue", "queue veh"),
                Metric("throughput", "throughput veh/h"), Metric("teleports", "teleports")),
}


def table_metrics(domain: str) -> tuple[Metric, ...]:
    """The domain metric, then its secondary metrics (:data:`SECONDARY`), then the violation rates."""
    metric, _ = domain_metric(domain)
    return ((Metric(metric, metric),) + SECONDARY.get(domain, ())
            + (Metric(VIOL_KEY, "violations/1k steps"), Metric(VIOL_EP_KEY, "violations/episode")))


def violation_count(row: dict[str, Any]) -> float | None:
    """An episode's (or a block's mean) violations: the env's count, else the loop's ``cost/episode``
    (:data:`VIOL_COUNTS`; an empty CSV field counts as absent); None where neither is there."""
    v = next((row[k] for k in VIOL_COUNTS if row.get(k) not in (None, "")), None)
    return None if v is None else float(v)


def _block_value(block: dict[str, Any], metric: str) -> float | None:
    if metric == VIOL_EP_KEY and block.get(VIOL_EP_KEY) is None:  # a training block stores it over every episode
        return violation_count(block)
    v = block.get(metric)
    return None if v is None else float(v)


def _phase_values(cs: list[dict[str, Any]], phase: str, metric: str) -> list[float]:
    """The values of ``metric`` of the cells that report it (a cell without it is left out, never read as 0)."""
    if phase == "cell":
        return [float(c[metric]) for c in cs if c.get(metric) is not None]
    vals = (_block_value(c[phase], metric) for c in cs if c.get(phase))
    return [v for v in vals if v is not None]


def table_rows(cells: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (domain, scenario, setting, method, phase, metric) that at least one cell reports: n (the cells
    with the metric), mean, half-width, low, high, and whether the method's cells are reference cells (added by
    the comparison, not among its methods). Metrics: :func:`table_metrics` per phase ``eval`` and ``train``,
    :data:`COST_KEYS` per phase ``cell``."""
    rows = []
    groups = _group(cells, "domain", "scenario", "setting", "method")
    for (domain, scenario, setting, method), cs in sorted(groups.items()):
        ref = any(c.get("reference") for c in cs)
        keys = tuple(m.key for m in table_metrics(domain))
        for phase, metrics in (("eval", keys), ("train", keys), ("cell", COST_KEYS)):
            for m in metrics:
                vals = _phase_values(cs, phase, m)
                if not vals:
                    continue
                ci = t_ci(vals)
                rows.append({"domain": domain, "scenario": scenario, "setting": setting, "method": method,
                             "phase": phase, "metric": m, "n": ci.n, "mean": ci.mean, "ci95_half_width": ci.half_width,
                             "ci95_low": ci.low, "ci95_high": ci.high, "reference": ref})
    return rows


def _fmt(r: dict[str, Any] | None, seeds: int) -> str:
    """``mean ± half-width``; ``-`` where no cell reports the metric; ``(n of N seeds)`` where fewer cells
    report it than the method has seeds."""
    if r is None or not np.isfinite(r["mean"]):
        return "-"
    s = f"{r['mean']:.4g}" + (f" ± {r['ci95_half_width']:.2g}" if np.isfinite(r["ci95_half_width"]) else "")
    return s + (f" ({r['n']} of {seeds} seeds)" if r["n"] < seeds else "")


class DomainTable(NamedTuple):
    """One domain's table as text (markdown and the report): its heading's metric and sign, the header, the rows
    and per row whether its method's cells are reference cells (each renderer marks them its own way)."""

    domain: str
    metric: str
    sign: int
    header: list[str]
    rows: list[list[str]]
    reference: list[bool]


def domain_tables(rows: list[dict[str, Any]]) -> list[DomainTable]:
    """Per domain: scenario | setting | method | seeds (the method's cells) | per :func:`table_metrics` its eval
    and train value | wall s | CPU s (mean over the seeds)."""
    groups: dict[tuple, dict[tuple[str, str], dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["domain"], r["scenario"], r["setting"], r["method"]), {})[(r["phase"], r["metric"])] = r
    out = []
    for domain in sorted({r["domain"] for r in rows}):
        metric, sign = domain_metric(domain)
        metrics = table_metrics(domain)
        header = (["scenario", "setting", "method", "seeds"]
                  + [f"{m.label} ({ph})" for m in metrics for ph in ("eval", "train")] + ["wall s", "CPU s"])
        body, refs = [], []
        for (_, scenario, setting, method), by in sorted(g for g in groups.items() if g[0][0] == domain):
            seeds = max(r["n"] for r in by.values())  # every cell has its seconds and its evaluation violations
            cells = [_fmt(by.get((ph, m.key)), seeds) for m in metrics for ph in ("eval", "train")]
            cells += [f"{by[('cell', m)]['mean']:.0f}" if ("cell", m) in by else "-" for m in COST_KEYS]
            body.append([scenario, setting or "-", method, str(seeds)] + cells)
            refs.append(bool(next(iter(by.values()))["reference"]))
        out.append(DomainTable(domain, metric, sign, header, body, refs))
    return out


#: what the tables' columns mean (tables.md and the report say it above the tables)
TABLE_NOTE = ("Mean ± half-width of the 95 % Student-t interval over seeds; (n of N seeds): only n of the method's N "
              "cells report that metric; -: no cell reports it (not 0). *eval*: the greedy / policy evaluation "
              "episodes; *train*: the final 10 % of the training episodes, except the violations (all of them; "
              "violations/episode of cells written before that: the final 10 %). "
              "violations/1k steps: violations per 1,000 env steps (the env's own steps where it counts them); "
              "violations/episode: the mean over the episodes of the env's violation count (else the loop's "
              "cost/episode). Beside the domain metric, each domain's own: assembly makespan [s], energy [J], the "
              "share of episodes that completed every job; evgrid energy delivered [kWh], unsatisfied cars (left "
              "short of their request), the peak transformer kVA over its rating; traffic trip time [s], wait [s] "
              "(tripinfo's waitingTime), queue [veh] (halting vehicles per intersection, sampled every 10 s: "
              "RESCO's four metrics with delay), throughput [veh/h], SUMO's teleports. wall / CPU s: one cell's "
              "seconds, training and evaluation "
              "(CPU: user + system, of the cell's process and its children; wall depends on the machine's load). "
              "*(reference)*: a reference cell the comparison adds "
              f"(the normalised score's 0 or 1), not among its methods; {BOUND}: an upper bound, no controller.")


def tables_markdown(rows: list[dict[str, Any]]) -> str:
    """Per domain one markdown table (:func:`domain_tables`) under :data:`TABLE_NOTE`."""
    lines = ["# Comparison tables", "", TABLE_NOTE, ""]
    for t in domain_tables(rows):
        lines += [f"## {t.domain} ({t.metric}, {'higher' if t.sign > 0 else 'lower'} is better)", "",
                  "| " + " | ".join(t.header) + " |", "|" + "---|" * len(t.header)]
        for r, ref in zip(t.rows, t.reference):
            lines.append("| " + " | ".join(r[:2] + [r[2] + (" *(reference)*" if ref else "")] + r[3:]) + " |")
        lines.append("")
    return "\n".join(lines)


def write_tables(out: Path, cells: list[dict[str, Any]]) -> dict[str, Path]:
    rows = table_rows(cells)
    cols = ("domain", "scenario", "setting", "method", "phase", "metric", "n", "mean", "ci95_half_width", "ci95_low",
            "ci95_high", "reference")
    return {"tables_csv": atomic_write_csv(out / "tables.csv", cols, [[r[c] for c in cols] for r in rows]),
            "tables_md": atomic_write_text(out / "tables.md", tables_markdown(rows))}


# ------------------------------------------------------------------------------------------------
# cross-domain aggregate
# ------------------------------------------------------------------------------------------------
def _signed(cs: list[dict[str, Any]], metric: str, sign: int) -> dict[int, float]:
    """Per seed the signed evaluation value of one method's cells on one task."""
    return {int(c["seed"]): sign * float(c["eval"][metric]) for c in cs if metric in (c.get("eval") or {})}


def _cell_label(c: dict[str, Any]) -> str:
    return f"{c['method']} on {c['scenario']}{' ' + c['setting'] if c['setting'] else ''} seed {c['seed']}"


def normalised_scores(cells: list[dict[str, Any]], references: bool = True
                      ) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Per task what gave its 0 and its 1 (see the module docstring) and per cell its normalised score.

    A task records ``zero`` (random's mean), ``one`` and ``one_from`` (what gave the 1), ``rule``
    (``best-of``, ``bound`` or ``best-measured``), ``reference`` / ``reference_value`` (the domain's
    reference cell and its mean; None without one), ``beats_reference`` (methods whose mean is above a
    ``best-of`` reference's), ``best`` (= ``one_from``) and ``best_method`` (the best controller measured).
    A task without the random reference, or with nothing above random, is ``excluded`` (the reason).
    The bound's own cells get no score: a bound is no controller. ``references=False``: every task
    ``best-measured``.
    """
    tasks, scores = [], []
    for (domain, scenario, setting), cs in sorted(_group(cells, "domain", "scenario", "setting").items()):
        metric, sign = domain_metric(domain)
        if not references:  # reference cells of an earlier run with references on give no 1 now
            cs = [c for c in cs if not c.get("reference") or c["method"] == REFERENCE]
        per_seed = {m: v for (m,), g in _group(cs, "method").items() if (v := _signed(g, metric, sign))}
        means = {m: float(np.mean(list(v.values()))) for m, v in per_seed.items()}
        ref = reference_of(domain) if references else None
        task: dict[str, Any] = {"domain": domain, "scenario": scenario, "setting": setting, "metric": metric,
                                "sign": sign, "reference": None, "reference_value": None, "beats_reference": []}
        if REFERENCE not in means:
            tasks.append({**task, "excluded": f"no {REFERENCE} cell"})
            continue
        controllers = {m: v for m, v in means.items() if m != BOUND}
        # only a method that violated nothing in evaluation (and finished, :func:`unpooled_reason`) can be "the
        # best": an unprojected baseline whose infeasible actions were rejected may score above every feasible
        # method on the objective alone, and an assembly schedule cut at the step cap above every complete one
        feasible = {m: v for m, v in controllers.items()
                    if all(unpooled_reason(c, domain) is None for c in cs if c["method"] == m)}
        best_method = max(feasible or controllers, key=lambda m: controllers[m])
        zero = means[REFERENCE]
        note = None
        if ref is None or ref.name not in means:
            rule, one, one_from = "best-measured", controllers[best_method], best_method
            if ref is not None:
                note = f"no {ref.name} cell: 1 = the best method measured"
        elif ref.rule == "best-of":
            rule, one, one_from = "best-of", controllers[best_method], best_method
            task.update(reference=ref.name, reference_value=means[ref.name],
                        beats_reference=sorted(m for m, v in feasible.items() if v > means[ref.name]))
        else:
            rule, one_from = "bound", ref.name
            bound = per_seed[ref.name]
            pairs = [bound[s] - r for s, r in per_seed[REFERENCE].items() if s in bound]
            one = float(np.mean(list(bound.values())))
            task.update(reference=ref.name, reference_value=one,
                        one_per_seed=[{"seed": s, "value": v} for s, v in sorted(bound.items())])
            if pairs:
                zero = one - float(np.mean(pairs))  # random's mean over the seeds both ran
        task.update(zero=zero, one=one, one_from=one_from, best=one_from, best_method=best_method, rule=rule)
        if not one > zero or (rule == "bound" and not pairs):
            why = ("random attains the bound on its days" if rule == "bound" and pairs else
                   f"no {ref.name} seed that random ran too" if rule == "bound" else "no method measured above random")
            tasks.append({**task, "excluded": f"{why}: nothing to scale by"})
            log.info("compare: %s%s left out of the aggregate: %s (%s %.4g)", scenario,
                     f" {setting}" if setting else "", why, metric, sign * zero)
            continue
        above_bound = []
        for c in cs:
            if metric not in (c.get("eval") or {}) or c["method"] == BOUND:
                continue
            x = sign * float(c["eval"][metric])
            if rule == "bound":
                b = bound.get(int(c["seed"]))
                if b is None:
                    log.info("compare: %s has no %s cell of its seed: no score", _cell_label(c), BOUND)
                    continue
                score = 1.0 - (b - x) / (one - zero)
                if x > b + BOUND_TOL * max(1.0, abs(b)):
                    if not c["eval"].get(VIOL_KEY, 0.0) > 0:
                        raise RuntimeError(f"compare: {_cell_label(c)} earns {metric} {sign * x:.9g} above the "
                                           f"{BOUND} {sign * b:.9g} of the same days without a violation: a bug in "
                                           "the bound or in the simulator")
                    above_bound.append({"method": c["method"], "seed": c["seed"], "score": score})
            else:
                score = normalise(x, zero, one)
            scores.append({"method": c["method"], "domain": domain, "scenario": scenario, "setting": setting,
                           "seed": c["seed"], "score": score, "unpooled": unpooled_reason(c, domain)})
        if rule == "bound":
            task["above_bound"] = above_bound
            if above_bound:
                note = "above the bound with violations: " + ", ".join(sorted({a["method"] for a in above_bound}))
        elif task["beats_reference"]:
            note = f"above {ref.name}: " + ", ".join(task["beats_reference"])
        tasks.append({**task, "excluded": None, "note": note})
    return tasks, scores


#: per domain the evaluation metric that says the episode did its job, and the value that means it did (assembly:
#: every operation scheduled; a schedule cut at the step cap has a makespan and an energy of the part done only)
FINISHED = {"assembly": ("completed", 1.0)}


def unpooled_reason(cell: dict[str, Any], domain: str) -> str | None:
    """Why a cell's score stays out of the IQM and the probabilities of improvement (None: it is pooled).

    A cell whose evaluation broke a constraint (its actions would not run on the plant: the raw mode rejected
    them or executed them against the rules) or, in assembly, did not finish its schedule, has a domain metric
    of another kind than the feasible cells': an unfinished schedule's makespan and energy are the part done
    only, so it "scores" above every complete one. Its score is kept in the ``scores`` list, its table row
    shows its metric and violations; it is not pooled."""
    ev = cell.get("eval") or {}
    if (violation_count(ev) or 0.0) > 0 or float(ev.get(VIOL_KEY, 0.0) or 0.0) > 0:
        return "evaluation violations"
    key, done = FINISHED.get(domain, (None, None))
    if key is not None and key in ev and float(ev[key]) < done:
        return f"unfinished ({key} {float(ev[key]):.3g})"
    return None


def _matrix(scores: list[dict[str, Any]], method: str, tasks: list[tuple[str, str]]) -> np.ndarray:
    """runs x tasks of ``method`` (the first n seeds of each task, n the fewest any task has)."""
    cols = [[s["score"] for s in sorted(scores, key=lambda s: s["seed"])
             if s["method"] == method and (s["scenario"], s["setting"]) == t] for t in tasks]
    n = min(len(c) for c in cols)
    return np.array([c[:n] for c in cols], dtype=float).T


POOLING = ("pooled: the cells whose evaluation broke no constraint and (assembly) finished its schedule; a cell "
           "with evaluation violations or an unfinished schedule keeps its score in scores and its row in the "
           "tables, but is left out of the IQM and the probabilities of improvement (counted per method under "
           "'not pooled')")


def aggregate(cells: list[dict[str, Any]], reps: int = 2000, seed: int = 0, references: bool = True) -> dict[str, Any]:
    """Normalised scores, IQMs and probabilities of improvement (module docstring); ``references=False``: the 1 is
    the best method measured on every task (``compare --no-reference``)."""
    tasks, all_scores = normalised_scores(cells, references)
    scores = [x for x in all_scores if not x["unpooled"]]
    unpooled: dict[str, dict[str, int]] = {}
    for x in all_scores:
        if x["unpooled"]:
            why, reason = unpooled.setdefault(x["method"], {}), x["unpooled"].split(" (")[0]
            why[reason] = why.get(reason, 0) + 1
    kept = [(t["scenario"], t["setting"]) for t in tasks if not t["excluded"]]
    methods = sorted({s["method"] for s in scores})
    tasks_of = {m: [t for t in kept if any(s["method"] == m and (s["scenario"], s["setting"]) == t for s in scores)]
                for m in methods}
    iqm = {}
    methods = [m for m in methods if tasks_of[m]]
    for m in methods:
        x = _matrix(scores, m, tasks_of[m])
        est = stratified_bootstrap_iqm(x, reps=reps, seed=seed)
        iqm[m] = {"iqm": est.point, "ci95_low": est.low, "ci95_high": est.high, "tasks": len(tasks_of[m]),
                  "runs_per_task": int(x.shape[0])}
    poi = []
    for i, a in enumerate(methods):
        for b in methods[i + 1:]:
            common = [t for t in tasks_of[a] if t in tasks_of[b]]
            if not common:
                continue
            est = stratified_bootstrap_poi(_matrix(scores, a, common), _matrix(scores, b, common), reps=reps, seed=seed)
            poi.append({"x": a, "y": b, "p_x_better": est.point, "ci95_low": est.low, "ci95_high": est.high,
                        "tasks": len(common)})
    return {"normalisation": NORMALISATION if references else NORMALISATION_MEASURED, "references": references,
            "statistics": f"IQM over runs x tasks; 95 % percentile intervals of a stratified bootstrap ({reps} "
                          f"replicates, seed {seed}), cps_lirl.experiments.stats (rliable's definitions, own code). "
                          "By construction the per-task *mean* of random is 0 and of what gave the 1 (the best method "
                          "or reference) 1, except under the bound, which no method reaches unless it earns the bound "
                          "on every day (the IQM trims, so it need not be); a method is pooled over the tasks it ran "
                          "(a domain's own policy over that domain's), so compare IQMs across equal task counts",
            "pooling": POOLING, "tasks": tasks, "iqm": iqm, "probability_of_improvement": poi, "scores": all_scores,
            "unpooled": unpooled}


def aggregate_markdown(agg: dict[str, Any]) -> str:
    lines = ["# Cross-domain aggregate", "", agg["normalisation"] + ".", "", agg["statistics"] + ".", "",
             "## Tasks", "", "| scenario | setting | metric | random (0) | 1 | 1 from | rule | reference | note |",
             "|---|---|---|---|---|---|---|---|---|"]
    for t in agg["tasks"]:
        z, o, rv = t.get("zero"), t.get("one"), t.get("reference_value")
        sign = t["sign"]
        ref = "-" if t.get("reference") is None else f"{t['reference']} {sign * rv:.4g}"
        lines.append(f"| {t['scenario']} | {t['setting'] or '-'} | {t['metric']} | "
                     f"{'-' if z is None else f'{sign * z:.4g}'} | {'-' if o is None else f'{sign * o:.4g}'} | "
                     f"{t.get('one_from', '-')} | {t.get('rule', '-')} | {ref} | "
                     f"{t['excluded'] or t.get('note') or ''} |")
    lines += ["", "## IQM of the normalised score", "", "| method | IQM | 95 % CI | tasks | runs per task |",
              "|---|---|---|---|---|"]
    for m, r in sorted(agg["iqm"].items(), key=lambda kv: -kv[1]["iqm"]):
        lines.append(f"| {m} | {r['iqm']:.3f} | [{r['ci95_low']:.3f}, {r['ci95_high']:.3f}] | {r['tasks']} | "
                     f"{r['runs_per_task']} |")
    if agg.get("unpooled"):
        lines += ["", "## Not pooled", "", agg.get("pooling", POOLING) + ".", "", "| method | cells | why |",
                  "|---|---|---|"]
        for m, why in sorted(agg["unpooled"].items()):
            lines.append(f"| {m} | {sum(why.values())} | "
                         + ", ".join(f"{w}: {n}" for w, n in sorted(why.items())) + " |")
    lines += ["", "## Probability of improvement P(X > Y)", "", "| X | Y | P(X > Y) | 95 % CI | tasks |",
              "|---|---|---|---|---|"]
    for p in agg["probability_of_improvement"]:
        lines.append(f"| {p['x']} | {p['y']} | {p['p_x_better']:.3f} | [{p['ci95_low']:.3f}, {p['ci95_high']:.3f}] | "
                     f"{p['tasks']} |")
    return "\n".join(lines) + "\n"


def write_aggregate(out: Path, agg: dict[str, Any]) -> dict[str, Path]:
    """``aggregate.json`` and ``aggregate.md`` of :func:`aggregate`'s result."""
    return {"aggregate_json": atomic_write_json(out / "aggregate.json", agg),
            "aggregate_md": atomic_write_text(out / "aggregate.md", aggregate_markdown(agg))}


__all__ = ["DomainTable", "Metric", "aggregate", "aggregate_markdown", "domain_tables", "normalised_scores",
           "table_metrics", "table_rows", "tables_markdown", "unpooled_reason", "violation_count", "write_aggregate",
           "write_tables"]
