"""The tables and the cross-domain aggregate of a comparison, from its cell files.

* ``tables.md`` / ``tables.csv``: per domain, per scenario x setting x method, the mean and the 95 % Student-t
  interval over seeds of the domain metric (assembly ``objective``, evgrid ``revenue``, traffic ``delay``;
  another domain: the episodic return) and of the violations per 1,000 env steps, training and evaluation
  separately;
* ``aggregate.json`` / ``aggregate.md``: every cell's evaluation score normalised per task (scenario x setting):
  0 = the ``random`` policy's mean on that task, 1 = the best method's mean *measured in this comparison* on
  that task (not a best-known reference); the scores pooled over tasks per method as the IQM with a
  stratified-bootstrap 95 % interval, and the probability of improvement between every pair of methods over
  the tasks both ran (:mod:`cps_lirl.experiments.stats`).
"""

from __future__ import annotations

import logging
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
NORMALISATION = ("score normalised per task (scenario x setting): 0 = the random policy's mean, 1 = the best "
                 "method's mean measured in this comparison (not a best-known reference); lower-is-better "
                 "metrics (traffic delay) are negated first")


def domain_metric(domain: str) -> tuple[str, int]:
    return DOMAIN_METRIC.get(domain, DEFAULT_METRIC)


def _group(cells: list[dict[str, Any]], *keys: str) -> dict[tuple, list[dict[str, Any]]]:
    out: dict[tuple, list[dict[str, Any]]] = {}
    for c in cells:
        out.setdefault(tuple(c[k] for k in keys), []).append(c)
    return out


def _phase_values(cs: list[dict[str, Any]], phase: str, metric: str) -> list[float]:
    return [float(c[phase][metric]) for c in cs if c.get(phase) and metric in c[phase]]


def table_rows(cells: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (domain, scenario, setting, method, phase, metric): n, mean, half-width, low, high."""
    rows = []
    groups = _group(cells, "domain", "scenario", "setting", "method")
    for (domain, scenario, setting, method), cs in sorted(groups.items()):
        metric, _ = domain_metric(domain)
        for phase in ("eval", "train"):
            for m in (metric, VIOL_KEY):
                vals = _phase_values(cs, phase, m)
                if not vals:
                    continue
                ci = t_ci(vals)
                rows.append({"domain": domain, "scenario": scenario, "setting": setting, "method": method,
                             "phase": phase, "metric": m, "n": ci.n, "mean": ci.mean, "ci95_half_width": ci.half_width,
                             "ci95_low": ci.low, "ci95_high": ci.high})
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
             "violations/1k: violations per 1,000 env steps.", ""]
    by = {(r["domain"], r["scenario"], r["setting"], r["method"], r["phase"], r["metric"]): r for r in rows}
    for domain in sorted({r["domain"] for r in rows}):
        metric, sign = domain_metric(domain)
        lines += [f"## {domain} ({metric}, {'higher' if sign > 0 else 'lower'} is better)", "",
                  f"| scenario | setting | method | seeds | {metric} (eval) | {metric} (train) | violations/1k (eval) "
                  "| violations/1k (train) |", "|---|---|---|---|---|---|---|---|"]
        keys = sorted({k[1:4] for k in by if k[0] == domain})
        for scenario, setting, method in keys:
            cells = []
            for phase, m in (("eval", metric), ("train", metric), ("eval", VIOL_KEY), ("train", VIOL_KEY)):
                r = by.get((domain, scenario, setting, method, phase, m))
                cells.append(_fmt(r["mean"], r["ci95_half_width"]) if r else "-")
            n = by[(domain, scenario, setting, method, "eval", metric)]["n"]
            lines.append(f"| {scenario} | {setting or '-'} | {method} | {n} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def write_tables(out: Path, cells: list[dict[str, Any]]) -> dict[str, Path]:
    rows = table_rows(cells)
    cols = ("domain", "scenario", "setting", "method", "phase", "metric", "n", "mean", "ci95_half_width", "ci95_low",
            "ci95_high")
    return {"tables_csv": atomic_write_csv(out / "tables.csv", cols, [[r[c] for c in cols] for r in rows]),
            "tables_md": atomic_write_text(out / "tables.md", tables_markdown(rows))}


# ------------------------------------------------------------------------------------------------
# cross-domain aggregate
# ------------------------------------------------------------------------------------------------
def normalised_scores(cells: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Per task its references (zero, one, best method) and per cell its normalised score.
    A task without the random reference, or whose best mean equals random's, is excluded (``excluded``)."""
    tasks, scores = [], []
    for (domain, scenario, setting), cs in sorted(_group(cells, "domain", "scenario", "setting").items()):
        metric, sign = domain_metric(domain)
        means = {m: float(np.mean([sign * v for v in _phase_values(g, "eval", metric)]))
                 for (m,), g in _group(cs, "method").items() if _phase_values(g, "eval", metric)}
        task = {"domain": domain, "scenario": scenario, "setting": setting, "metric": metric, "sign": sign}
        if REFERENCE not in means:
            tasks.append({**task, "excluded": f"no {REFERENCE} cell"})
            continue
        best = max(means, key=lambda m: means[m])
        zero, one = means[REFERENCE], means[best]
        if not one > zero:
            tasks.append({**task, "zero": zero, "one": one, "best": best,
                          "excluded": "no method measured above random: nothing to scale by"})
            log.info("compare: %s%s left out of the aggregate: no method above random (%s %.4g)", scenario,
                     f" {setting}" if setting else "", metric, sign * zero)
            continue
        tasks.append({**task, "zero": zero, "one": one, "best": best, "excluded": None})
        for c in cs:
            if metric in (c.get("eval") or {}):
                scores.append({"method": c["method"], "domain": domain, "scenario": scenario, "setting": setting,
                               "seed": c["seed"], "score": normalise(sign * float(c["eval"][metric]), zero, one)})
    return tasks, scores


def _matrix(scores: list[dict[str, Any]], method: str, tasks: list[tuple[str, str]]) -> np.ndarray:
    """runs x tasks of ``method`` (the first n seeds of each task, n the fewest any task has)."""
    cols = [[s["score"] for s in sorted(scores, key=lambda s: s["seed"])
             if s["method"] == method and (s["scenario"], s["setting"]) == t] for t in tasks]
    n = min(len(c) for c in cols)
    return np.array([c[:n] for c in cols], dtype=float).T


def aggregate(cells: list[dict[str, Any]], reps: int = 2000, seed: int = 0) -> dict[str, Any]:
    tasks, scores = normalised_scores(cells)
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
    return {"normalisation": NORMALISATION,
            "statistics": f"IQM over runs x tasks; 95 % percentile intervals of a stratified bootstrap ({reps} "
                          f"replicates, seed {seed}), cps_lirl.experiments.stats (rliable's definitions, own code). "
                          "By construction the per-task *mean* of random is 0 and of the best method 1 (the IQM "
                          "trims, so it need not be); a method is pooled over the tasks it ran (a domain's own "
                          "policy over that domain's), so compare IQMs across equal task counts",
            "tasks": tasks, "iqm": iqm, "probability_of_improvement": poi, "scores": scores}


def aggregate_markdown(agg: dict[str, Any]) -> str:
    lines = ["# Cross-domain aggregate", "", agg["normalisation"] + ".", "", agg["statistics"] + ".", "",
             "## Tasks", "", "| scenario | setting | metric | random (0) | best (1) | best method | note |",
             "|---|---|---|---|---|---|---|"]
    for t in agg["tasks"]:
        z, o = t.get("zero"), t.get("one")
        sign = t["sign"]
        lines.append(f"| {t['scenario']} | {t['setting'] or '-'} | {t['metric']} | "
                     f"{'-' if z is None else f'{sign * z:.4g}'} | {'-' if o is None else f'{sign * o:.4g}'} | "
                     f"{t.get('best', '-')} | {t['excluded'] or ''} |")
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
