"""One self-contained HTML report of a comparison: opens offline (figures as base64 PNG, inline CSS, no script).

Sections, in order:

* **header**: what was run (from ``compare.json``: the methods with their kind, training budget and options, the
  scenarios with their env options, the seeds, the evaluation episodes and seeds, the setting axis), the
  normalisation rule as the aggregate states it, the date and the cps-lirl version; and what is *missing*: the
  cells the configuration plans that have no cell file yet (a comparison summarised while it runs, or one whose
  cells failed);
* **per domain**: the table of :func:`cps_lirl.experiments.compare_tables.domain_tables`, as ``tables.md`` has it
  (the domain metric, the domain's secondary metrics, violations per 1,000 env steps and per episode, evaluation
  and training, mean ± 95 % Student-t half-width over seeds; wall and CPU seconds; reference cells marked); the
  learning curves, episodic return against **env steps**: each seed's curve is the return of its training episodes
  at the cumulative env steps at each episode's end (the env's ``steps`` where ``episodes.csv`` has it, else the
  loop's ``charts/length``), linearly interpolated onto a common grid of up to 200 points from the latest
  first-episode end to the earliest last-episode end over the seeds;
  the curve is the mean over seeds with the 95 % Student-t band; then the domain figures of **each method's best
  cell** per scenario x setting (the seed with the best mean evaluation metric; the figures show that cell's
  first evaluation episode, exported to ``exports/{cell}/``) drawn by
  :func:`cps_lirl.experiments.domain_plots.figures`;
* **cross-domain aggregate** (:func:`cps_lirl.experiments.compare_tables.aggregate`, used as it is): the tasks
  with their references, the IQM bars with stratified-bootstrap intervals, the probability-of-improvement matrix
  (row X, column Y: ``P(X > Y)``; the lower triangle is ``1 - P(Y > X)``, its interval mirrored, which is what
  the statistic gives since ties count one half) and the **performance profiles** (per method the fraction of its
  runs x tasks with normalised score strictly above ``tau``, with the stratified-bootstrap band:
  :func:`cps_lirl.experiments.stats.performance_profile`; each method over the tasks it ran, as the IQM).

Written atomically as ``report.html`` in the comparison folder.
"""

from __future__ import annotations

import base64
import datetime as _dt
import html
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from cps_lirl.errors import UserError
from cps_lirl.experiments.compare_tables import (REFERENCE, TABLE_NOTE, aggregate, domain_metric, domain_tables,
                                                 table_rows)
from cps_lirl.experiments.plots import _pyplot, png_bytes
from cps_lirl.experiments.run import code_version
from cps_lirl.experiments.rundir import iter_rows
from cps_lirl.experiments.stats import Profile, performance_profile, t_ci
from cps_lirl.io import atomic_write_text

RETURN = "charts/episodic_return"
#: an episode's length in env steps: the env's own count where it reports one, else the loop's steps
LENGTH_KEYS = ("steps", "charts/length")
#: most points of the common env-step grid the seeds are interpolated onto
GRID_POINTS = 200
#: thresholds of the performance profile
PROFILE_POINTS = 201


class Curve(NamedTuple):
    """One learner's training curve on one scenario x setting: ``returns[s, k]`` of seed ``seeds[s]`` at
    ``steps[k]`` env steps (interpolated), and each seed's total env steps."""

    steps: np.ndarray
    returns: np.ndarray
    seeds: list[int]
    total_steps: list[float]


def _img(png: bytes, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{base64.b64encode(png).decode()}">'


def _episode_length(row: dict[str, str]) -> float:
    for k in LENGTH_KEYS:
        if row.get(k) not in (None, ""):
            return float(row[k])
    raise UserError(f"episodes.csv row {row.get('episode', '?')} has none of {', '.join(LENGTH_KEYS)}")


def learning_curves(out: Path, cells: list[dict[str, Any]]) -> dict[tuple[str, str, str], Curve]:
    """Per (scenario, setting, learner): every seed's training return against cumulative env steps, interpolated
    onto one grid (see the module docstring)."""
    runs: dict[tuple[str, str, str], list[tuple[int, np.ndarray, np.ndarray]]] = {}
    for c in sorted(cells, key=lambda c: c["seed"]):
        if not c.get("run") or not (out / c["run"] / "episodes.csv").is_file():
            continue
        rows = list(iter_rows(out / c["run"] / "episodes.csv"))
        if rows:
            x = np.cumsum([_episode_length(r) for r in rows])
            y = np.array([float(r[RETURN]) for r in rows])
            runs.setdefault((c["scenario"], c["setting"], c["method"]), []).append((int(c["seed"]), x, y))
    curves = {}
    for key, rs in runs.items():
        lo, hi = max(x[0] for _, x, _ in rs), min(x[-1] for _, x, _ in rs)
        n = max(len(x) for _, x, _ in rs)
        grid = np.linspace(lo, hi, max(2, min(GRID_POINTS, n))) if hi > lo else np.array([hi])
        curves[key] = Curve(grid, np.array([np.interp(grid, x, y) for _, x, y in rs]), [s for s, _, _ in rs],
                            [float(x[-1]) for _, x, _ in rs])
    return curves


def curves_figure(curves: dict[tuple[str, str, str], Curve]) -> bytes:
    plt = _pyplot()
    panels = sorted({k[:2] for k in curves})
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 3.8), squeeze=False)
    for ax, (scenario, setting) in zip(axes[0], panels):
        for (s, st, method), c in sorted(curves.items()):
            if (s, st) != (scenario, setting):
                continue
            cis = [t_ci(c.returns[:, j]) for j in range(c.returns.shape[1])]
            mean = np.array([ci.mean for ci in cis])
            (line,) = ax.plot(c.steps, mean, marker="." if len(c.steps) < 30 else None,
                              label=f"{method} ({len(c.seeds)} seeds)")
            if len(c.seeds) > 1:
                ax.fill_between(c.steps, [ci.low for ci in cis], [ci.high for ci in cis], color=line.get_color(),
                                alpha=0.2)
        ax.set_title(f"{scenario} {setting}".strip())
        ax.set_xlabel("env steps")
        ax.set_ylabel("episodic return (training)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return png_bytes(fig)


def aggregate_figure(agg: dict[str, Any]) -> bytes:
    plt = _pyplot()
    items = sorted(agg["iqm"].items(), key=lambda kv: kv[1]["iqm"])
    fig, ax = plt.subplots(figsize=(6.5, 0.5 * len(items) + 1.5))
    y = np.arange(len(items))
    pts = np.array([r["iqm"] for _, r in items])
    err = np.array([[r["iqm"] - r["ci95_low"] for _, r in items], [r["ci95_high"] - r["iqm"] for _, r in items]])
    ax.barh(y, pts, xerr=err, capsize=4, color="#4c72b0", alpha=0.85)
    ax.set_yticks(y, [m for m, _ in items])
    ax.axvline(0, color="k", lw=0.8)
    ax.axvline(1, color="k", lw=0.8, ls="--")
    ax.set_xlabel("IQM of the normalised score (95 % stratified-bootstrap CI)")
    ax.grid(axis="x", alpha=0.3)
    return png_bytes(fig)


def _runs_by_task(scores: list[dict[str, Any]], method: str) -> np.ndarray:
    """runs x tasks of ``method``'s normalised scores over the tasks it ran (seed order; the first n seeds of each
    task, n the fewest any task has: the matrix the aggregate's IQM uses)."""
    scores = [s for s in scores if not s.get("unpooled")]  # the pooled cells only, as the IQM
    tasks = sorted({(s["scenario"], s["setting"]) for s in scores if s["method"] == method})
    cols = [[s["score"] for s in sorted(scores, key=lambda s: s["seed"])
             if s["method"] == method and (s["scenario"], s["setting"]) == t] for t in tasks]
    n = min(len(c) for c in cols)
    return np.array([c[:n] for c in cols], dtype=float).T


def performance_profiles(agg: dict[str, Any], points: int = PROFILE_POINTS, reps: int = 2000,
                         seed: int = 0) -> dict[str, Profile]:
    """Per method of the aggregate its performance profile on one ``tau`` grid spanning 0, 1 and every score."""
    methods = sorted(agg["iqm"])
    if not methods:
        return {}
    mats = {m: _runs_by_task(agg["scores"], m) for m in methods}
    every = np.concatenate([x.reshape(-1) for x in mats.values()])
    lo, hi = min(0.0, float(np.nanmin(every))), max(1.0, float(np.nanmax(every)))
    pad = 0.05 * (hi - lo)
    taus = np.linspace(lo - pad, hi + pad, points)
    return {m: performance_profile(x, taus, reps=reps, seed=seed) for m, x in mats.items()}


def profile_figure(profiles: dict[str, Profile]) -> bytes:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    for m, p in sorted(profiles.items()):
        (line,) = ax.plot(p.taus, p.fraction, label=m)
        ax.fill_between(p.taus, p.low, p.high, color=line.get_color(), alpha=0.2)
    ax.axvline(0, color="k", lw=0.8)
    ax.axvline(1, color="k", lw=0.8, ls="--")
    ax.set_xlabel("normalised score tau")
    ax.set_ylabel("fraction of runs with score > tau")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png_bytes(fig)


def _table(header: list[str], rows: list[list[Any]]) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(v))}</td>" for v in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _signed(task: dict[str, Any], key: str) -> str:
    """A task's reference value in the metric's own sign (the aggregate keeps them negated where lower is better)."""
    v = task.get(key)
    return "-" if v is None else f"{task['sign'] * v:.4g}"


def _options(d: dict[str, Any]) -> str:
    return ", ".join(f"{k}={v}" for k, v in sorted(d.items())) or "-"


CSS = ("body{font-family:sans-serif;max-width:1250px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}"
       ".wide{overflow-x:auto}.wide td{white-space:nowrap}th{background:#eee}img{max-width:100%}.note{color:#555}.missing{color:#a40}"
       ".figs{display:flex;flex-wrap:wrap;gap:6px}.figs img{max-width:49%;border:1px solid #ddd}"
       "summary{font-weight:bold;cursor:pointer;margin:.4em 0}")


# ------------------------------------------------------------------------------------------------
# header: what was run, what is missing
# ------------------------------------------------------------------------------------------------
def header(out: Path, cells: list[dict[str, Any]], agg: dict[str, Any], plan: dict[str, Any] | None = None) -> str:
    """What was run and what is missing. ``plan``: :func:`cps_lirl.experiments.compare.plan_summary` of ``out``
    (the methods, scenarios, seeds and planned cells of ``compare.json``; ``{"why": ...}`` where it cannot be
    read); None: read from the cell files alone."""
    plan = plan or {"why": "no plan given"}
    why = plan.get("why")
    cfg = None if why else plan
    planned = plan.get("planned", [])
    version = code_version()
    now = _dt.datetime.now(_dt.timezone.utc)
    parts = [f"<p class='note'>Generated {now:%Y-%m-%d %H:%M} UTC by <code>cps-lirl compare</code>, cps-lirl "
             f"{html.escape(version['cps_lirl'])}" + (f" (git {html.escape(version['git'])})" if version.get("git")
                                                     else "") + f"; {len(cells)} finished cells.</p>",
             "<h2>What was run</h2>"]
    if cfg is None:
        parts.append(f"<p class='missing'>The configuration is unknown: {html.escape(why or '')}; what follows is "
                     "read from the cell files alone.</p>")
        methods = sorted({c["method"] for c in cells})
        parts.append(f"<p>Methods: {html.escape(', '.join(methods))}. Scenarios: "
                     f"{html.escape(', '.join(sorted({c['scenario'] for c in cells})))}. Seeds: "
                     f"{html.escape(', '.join(str(s) for s in sorted({c['seed'] for c in cells})))}.</p>")
    else:
        names = [name for name, _, _ in cfg["methods"]]
        rows = [[name, "learner" if budget is not None else "policy",
                 "-" if budget is None else f"{budget} episodes", _options(options)]
                for name, budget, options in cfg["methods"]]
        for m in dict.fromkeys(p[0] for p in planned if p[0] not in names):  # the references the comparison adds
            opts = next(((c.get("identity") or {}).get("options") or {} for c in cells if c["method"] == m), {})
            role = "the score's 0" if m == REFERENCE else "the score's 1"
            rows.append([m, f"reference ({role}, added by the comparison)", "-", _options(opts)])
        parts.append(_table(["method", "kind", "training budget", "options"], rows))
        parts.append(_table(["scenario", "domain", "env options", "evaluation env options (over them)"],
                            [[s, domain, _options(env_options), _options(ev) if ev else "-"]
                             for s, domain, env_options, ev in cfg["scenarios"]]))
        axis = "none" if cfg["axis"] is None else f"{cfg['axis'][0]} = {', '.join(map(str, cfg['axis'][1]))}"
        parts.append(f"<p>Seeds 0..{cfg['seeds'] - 1} of every cell; {cfg['eval_episodes']} evaluation episode(s) "
                     f"per cell on seeds {cfg['eval_seed']} + 1000 seed + i (the same for every method); setting axis: "
                     f"{html.escape(axis)}. Learners are evaluated greedily after training; <i>train</i> columns are "
                     "the final 10 % of the training episodes (violations per 1,000 steps: all of them).</p>")
    parts.append(f"<p>Normalisation: {html.escape(agg['normalisation'])}.</p>")
    if cfg is not None:
        done = {(c["method"], c["scenario"], c["setting"], c["seed"]) for c in cells}
        missing: dict[tuple[str, str, str], list[int]] = {}
        for m, s, label, seed in planned:
            if (m, s, label, seed) not in done:
                missing.setdefault((m, s, label), []).append(seed)
        if missing:
            n = sum(len(v) for v in missing.values())
            parts.append(f"<h3 class='missing'>Missing: {n} of {len(planned)} planned cells not finished</h3>")
            parts.append(_table(["method", "scenario", "setting", "seeds not finished"],
                                [[m, s, st or "-", ", ".join(map(str, seeds))]
                                 for (m, s, st), seeds in sorted(missing.items())]))
        else:
            parts.append(f"<p>All {len(planned)} planned cells finished.</p>")
    return "\n".join(parts)


# ------------------------------------------------------------------------------------------------
# the domain figures of each method's best cell
# ------------------------------------------------------------------------------------------------
def best_cells(cells: list[dict[str, Any]]) -> dict[tuple[str, str, str], dict[str, Any]]:
    """Per (scenario, setting, method) the cell whose mean evaluation metric is best (ties: the lower seed)."""
    best: dict[tuple[str, str, str], dict[str, Any]] = {}
    for c in sorted(cells, key=lambda c: c["seed"]):
        metric, sign = domain_metric(c["domain"])
        v = (c.get("eval") or {}).get(metric)
        if v is None or not np.isfinite(v):
            continue
        key = (c["scenario"], c["setting"], c["method"])
        if key not in best or sign * v > sign * best[key]["eval"][metric]:
            best[key] = c
    return best


def domain_figures(out: Path, cells: list[dict[str, Any]], max_intersections: int = 4) -> str:
    """The HTML of the best cells' domain figures of one domain's cells, or a note saying why there are none."""
    try:
        from cps_lirl.experiments.domain_plots import figure_bytes, figures  # lazy: needs matplotlib
    except ImportError as e:
        return (f"<p class='note'>No domain figures: they need matplotlib and "
                f"<code>cps_lirl.experiments.domain_plots</code> ({html.escape(str(e))}).</p>")
    parts = []
    for (scenario, setting, method), c in sorted(best_cells(cells).items()):
        metric, _ = domain_metric(c["domain"])
        n = sum(1 for o in cells if (o["scenario"], o["setting"], o["method"]) == (scenario, setting, method))
        title = (f"{method} on {scenario}{' ' + setting if setting else ''}: seed {c['seed']} (eval {metric} "
                 f"{c['eval'][metric]:.4g}, best of {n} seed{'s' if n > 1 else ''})")
        export = out / c["export"] if c.get("export") else None
        if c.get("kind") == "bound":
            body = "<p class='note'>An upper bound, no controller ran: no episode to draw.</p>"
        elif export is None or not export.is_dir():
            body = ("<p class='note'>No export for this cell (it finished before cells exported their first "
                    "evaluation episode).</p>")
        else:
            try:  # a UserError: the export holds no episode record (a bound cell runs no controller) or is broken
                figs = figures(export, max_intersections=max_intersections)
            except UserError as e:
                body = f"<p class='note'>No figures: {html.escape(str(e).replace(str(out) + '/', ''))}</p>"
            else:
                body = ("<div class='figs'>" + "".join(_img(figure_bytes(fig), f"{name}, {method} on {scenario}")
                                                         for name, fig in figs) + "</div>") if figs else \
                    "<p class='note'>The export has nothing to draw.</p>"
        parts.append(f"<details open><summary>{html.escape(title)}</summary>{body}</details>")
    return "\n".join(parts) or "<p class='note'>No cell with an evaluation metric: no domain figures.</p>"


# ------------------------------------------------------------------------------------------------
# the report
# ------------------------------------------------------------------------------------------------
def _poi_matrix(agg: dict[str, Any]) -> str:
    methods = sorted(agg["iqm"], key=lambda m: -agg["iqm"][m]["iqm"])
    pairs: dict[tuple[str, str], tuple[float, float, float, int]] = {}
    for p in agg["probability_of_improvement"]:
        pairs[(p["x"], p["y"])] = (p["p_x_better"], p["ci95_low"], p["ci95_high"], p["tasks"])
        pairs[(p["y"], p["x"])] = (1 - p["p_x_better"], 1 - p["ci95_high"], 1 - p["ci95_low"], p["tasks"])
    rows = []
    for x in methods:
        row: list[Any] = [x]
        for y in methods:
            q = pairs.get((x, y))
            tasks = "" if q is None else f"{q[3]} task{'s' if q[3] != 1 else ''}"
            row.append("" if x == y else "-" if q is None else f"{q[0]:.2f} [{q[1]:.2f}, {q[2]:.2f}] ({tasks})")
        rows.append(row)
    return _table(["P(row > column)"] + methods, rows)


def render(out: Path, cells: list[dict[str, Any]], agg: dict[str, Any] | None = None,
           plan: dict[str, Any] | None = None) -> str:
    """The report's HTML; ``agg``: :func:`~cps_lirl.experiments.compare_tables.aggregate` of ``cells`` (computed
    when not given); ``plan``: what :func:`header` states."""
    tables = {t.domain: t for t in domain_tables(table_rows(cells))}
    curves = learning_curves(out, cells)
    agg = aggregate(cells) if agg is None else agg
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>cps-lirl comparison: {html.escape(out.name)}"
             f"</title><style>{CSS}</style></head><body>",
             f"<h1>Comparison {html.escape(out.name)}</h1>", header(out, cells, agg, plan),
             f"<p class='note'>Tables: {html.escape(TABLE_NOTE.replace('*', ''))}</p>"]
    for domain in sorted({c["domain"] for c in cells}):
        metric, sign = domain_metric(domain)
        parts.append(f"<h2>{html.escape(domain)}: {html.escape(metric)} ({'higher' if sign > 0 else 'lower'} "
                     "is better)</h2>")
        t = tables[domain]  # every cell has its evaluation violations: every domain has a table
        parts.append("<div class='wide'>" + _table(t.header, [r[:2] + [r[2] + (" (reference)" if ref else "")] + r[3:]
                                                              for r, ref in zip(t.rows, t.reference)]) + "</div>")
        scen = {c["scenario"] for c in cells if c["domain"] == domain}
        dom_curves = {k: v for k, v in curves.items() if k[0] in scen}
        if dom_curves:
            parts.append("<h3>Learning curves</h3>" + _img(curves_figure(dom_curves), f"learning curves, {domain}"))
            parts.append("<p class='note'>Training return against cumulative env steps; each seed interpolated "
                         "linearly onto a common grid (from the latest first-episode end to the earliest "
                         "last-episode end); mean over seeds with the 95 % Student-t band. Env steps per run: "
                         + html.escape("; ".join(f"{m} on {s}{' ' + st if st else ''} "
                                                 f"{', '.join(f'{x:.0f}' for x in c.total_steps)}"
                                                 for (s, st, m), c in sorted(dom_curves.items()))) + ".</p>")
        else:
            parts.append("<p class='note'>No learner in this domain: no learning curves.</p>")
        parts.append("<h3>Domain figures of each method's best cell</h3>"
                     "<p class='note'>Per scenario x setting and method, the seed with the best mean evaluation "
                     f"{html.escape(metric)}; the figures show that cell's first evaluation episode.</p>")
        parts.append(domain_figures(out, [c for c in cells if c["domain"] == domain]))
    parts.append("<h2>Cross-domain aggregate</h2>")
    parts.append(f"<p>{html.escape(agg['normalisation'])}. {html.escape(agg['statistics'])}.</p>")
    parts.append(_table(["scenario", "setting", "metric", "random (0)", "1", "1 from", "note"],
                        [[t["scenario"], t["setting"] or "-", t["metric"], _signed(t, "zero"), _signed(t, "one"),
                          t.get("one_from", t.get("best", "-")), t["excluded"] or t.get("note") or ""]
                         for t in agg["tasks"]]))
    if agg["iqm"]:
        parts.append("<h3>IQM of the normalised score</h3>" + _img(aggregate_figure(agg), "IQM bars"))
        ranked = sorted(agg["iqm"].items(), key=lambda kv: -kv[1]["iqm"])
        parts.append(_table(["method", "IQM", "95 % CI", "tasks", "runs per task"],
                            [[m, f"{r['iqm']:.3f}", f"[{r['ci95_low']:.3f}, {r['ci95_high']:.3f}]", r["tasks"],
                              r["runs_per_task"]] for m, r in ranked]))
        if agg.get("unpooled"):
            parts.append("<h3>Not pooled</h3><p class='note'>" + html.escape(agg.get("pooling", "")) + ".</p>")
            parts.append(_table(["method", "cells", "why"],
                                [[m, sum(w.values()), ", ".join(f"{k}: {n}" for k, n in sorted(w.items()))]
                                 for m, w in sorted(agg["unpooled"].items())]))
        parts.append("<h3>Probability of improvement</h3><p class='note'>Row X, column Y: P(X &gt; Y) over the tasks "
                     "both ran, with its 95 % stratified-bootstrap interval; below the diagonal 1 - P(Y &gt; X) "
                     "(ties count one half, so the two add to 1).</p>")
        parts.append(_poi_matrix(agg) if len(agg["iqm"]) > 1 else
                     "<p class='note'>One method in the aggregate: nothing to compare.</p>")
        parts.append("<h3>Performance profiles</h3><p class='note'>Per method the fraction of its runs x tasks whose "
                     "normalised score is above tau, with the 95 % stratified-bootstrap band (rliable's "
                     "definition); each method over the tasks it ran.</p>")
        parts.append(_img(profile_figure(performance_profiles(agg)), "performance profiles"))
    else:
        parts.append("<p class='note'>No task has a method above random: no aggregate.</p>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def write_report(out: Path, cells: list[dict[str, Any]], agg: dict[str, Any] | None = None,
                 plan: dict[str, Any] | None = None) -> Path:
    return atomic_write_text(out / "report.html", render(out, cells, agg, plan))


__all__ = ["Curve", "best_cells", "domain_figures", "header", "learning_curves", "performance_profiles", "render",
           "write_report"]
