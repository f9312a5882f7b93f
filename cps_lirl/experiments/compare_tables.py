"""The tables and the cross-domain aggregate of a comparison, from its cell files.

* ``tables.md`` / ``tables.csv``: per domain, per scenario x setting x method, the mean and the 95 % Student-t
  interval over seeds of the domain metric (assembly ``objective``, evgrid ``revenue``, traffic ``delay``;
  another domain: the episodic return) and of the violations per 1,000 env steps, training and evaluation
  separately; a reference cell (``random``, a domain's best-known reference, added by the comparison when
  not among its methods) is marked ``(reference)``;
* ``aggregate.json`` / ``aggregate.md``: every cell's evaluation score normalised per task (scenario x setting),
  ``(x - zero) / (one - zero)`` with the metric negated first where lower is better, then pooled over tasks
  per method as the IQM with a stratified-bootstrap 95 % interval, and the probability of improvement between
  every pair of methods over the tasks both ran (:mod:`cps_lirl.experiments.stats`).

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
from typing import Any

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
                 "best mean of cpsat-ref (10 s time limit) and the methods without evaluation violations, evgrid: "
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


def _phase_values(cs: list[dict[str, Any]], phase: str, metric: str) -> list[float]:
    if phase == "cell":
        return [float(c[metric]) for c in cs if c.get(metric) is not None]
    return [float(c[phase][metric]) for c in cs if c.get(phase) and metric in c[phase]]


def table_rows(cells: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (domain, scenario, setting, method, phase, metric): n, mean, half-width, low, high, and whether
    the method's cells are reference cells (added by the comparison, not among its methods)."""
    rows = []
    groups = _group(cells, "domain", "scenario", "setting", "method")
    for (domain, scenario, setting, method), cs in sorted(groups.items()):
        metric, _ = domain_metric(domain)
        ref = any(c.get("reference") for c in cs)
        for phase, metrics in (("eval", (metric, VIOL_KEY)), ("train", (metric, VIOL_KEY)), ("cell", COST_KEYS)):
            for m in metrics:
                vals = _phase_values(cs, phase, m)
                if not vals:
                    continue
                ci = t_ci(vals)
                rows.append({"domain": domain, "scenario": scenario, "setting": setting, "method": method,
                             "phase": phase, "metric": m, "n": ci.n, "mean": ci.mean, "ci95_half_width": ci.half_width,
                             "ci95_low": ci.low, "ci95_high": ci.high, "reference": ref})
    return rows


def _fmt(ci_mean: float, half: float) -> str:
    if not np.isfinite(ci_mean):
        return "-"
    s = f"{ci_mean:.4g}"
    return s + (f" ± {half:.2g}" if np.isfinite(half) else "")


def tables_markdown(rows: list[dict[str, Any]]) -> str:
    """Per domain: scenario | setting | method | seeds | metric eval | metric train | violations/1k eval | train."""
    lines = ["# Comparison tables", "",
             "Mean ± half-width of the 95 % Student-t interval over seeds. *train*: the final 10 % of the training "
             "episodes (violations: all of them); *eval*: the greedy / policy evaluation episodes. "
             "violations/1k: violations per 1,000 env steps. wall / CPU s: one cell's seconds, training and evaluation "
             "(CPU: user + system, of the cell's process and its children; wall depends on the machine's load). "
             "*(reference)*: a reference cell the comparison adds "
             f"(the normalised score's 0 or 1), not among its methods; {BOUND}: an upper bound, no controller.", ""]
    by = {(r["domain"], r["scenario"], r["setting"], r["method"], r["phase"], r["metric"]): r for r in rows}
    for domain in sorted({r["domain"] for r in rows}):
        metric, sign = domain_metric(domain)
        lines += [f"## {domain} ({metric}, {'higher' if sign > 0 else 'lower'} is better)", "",
                  f"| scenario | setting | method | seeds | {metric} (eval) | {metric} (train) | violations/1k (eval) "
                  "| violations/1k (train) | wall s | CPU s |", "|---|---|---|---|---|---|---|---|---|---|"]
        keys = sorted({k[1:4] for k in by if k[0] == domain})
        for scenario, setting, method in keys:
            cells = []
            for phase, m in (("eval", metric), ("train", metric), ("eval", VIOL_KEY), ("train", VIOL_KEY)):
                r = by.get((domain, scenario, setting, method, phase, m))
                cells.append(_fmt(r["mean"], r["ci95_half_width"]) if r else "-")
            for m in COST_KEYS:
                r = by.get((domain, scenario, setting, method, "cell", m))
                cells.append(f"{r['mean']:.0f}" if r else "-")
            n = by[(domain, scenario, setting, method, "eval", metric)]["n"]
            label = method + (" *(reference)*" if by[(domain, scenario, setting, method, "eval", metric)]["reference"]
                              else "")
            lines.append(f"| {scenario} | {setting or '-'} | {label} | {n} | " + " | ".join(cells) + " |")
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
        # only a method that violated nothing in evaluation can be "the best": an unprojected baseline whose
        # infeasible actions were rejected may score above every feasible method on the objective alone
        feasible = {m: v for m, v in controllers.items()
                    if all(float(c["eval"].get(VIOL_KEY, 0.0) or 0.0) == 0.0 for c in cs if c["method"] == m)}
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
                           "seed": c["seed"], "score": score})
        if rule == "bound":
            task["above_bound"] = above_bound
            if above_bound:
                note = "above the bound with violations: " + ", ".join(sorted({a["method"] for a in above_bound}))
        elif task["beats_reference"]:
            note = f"above {ref.name}: " + ", ".join(task["beats_reference"])
        tasks.append({**task, "excluded": None, "note": note})
    return tasks, scores


def _matrix(scores: list[dict[str, Any]], method: str, tasks: list[tuple[str, str]]) -> np.ndarray:
    """runs x tasks of ``method`` (the first n seeds of each task, n the fewest any task has)."""
    cols = [[s["score"] for s in sorted(scores, key=lambda s: s["seed"])
             if s["method"] == method and (s["scenario"], s["setting"]) == t] for t in tasks]
    n = min(len(c) for c in cols)
    return np.array([c[:n] for c in cols], dtype=float).T


def aggregate(cells: list[dict[str, Any]], reps: int = 2000, seed: int = 0, references: bool = True) -> dict[str, Any]:
    """Normalised scores, IQMs and probabilities of improvement (module docstring); ``references=False``: the 1 is
    the best method measured on every task (``compare --no-reference``)."""
    tasks, scores = normalised_scores(cells, references)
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
            "tasks": tasks, "iqm": iqm, "probability_of_improvement": poi, "scores": scores}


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


__all__ = ["aggregate", "aggregate_markdown", "normalised_scores", "table_rows", "tables_markdown", "write_aggregate",
           "write_tables"]
