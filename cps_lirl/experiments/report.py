"""One self-contained HTML report of a comparison: opens offline, figures embedded as base64 PNG.

Per domain: the table (domain metric and violations per 1,000 env steps, evaluation and training, mean ±
95 % Student-t half-width over seeds) and the learning curves (episodic return against training episode from
each learner's ``episodes.csv``: mean over seeds with the 95 % t band); then the cross-domain aggregate (IQM
bars of the normalised score with stratified-bootstrap intervals, the probability of improvement).
Written atomically as ``report.html`` in the comparison folder.
"""

from __future__ import annotations

import base64
import datetime as _dt
import html
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.experiments.compare_tables import VIOL_KEY, aggregate, domain_metric, table_rows
from cps_lirl.experiments.plots import _pyplot, png_bytes
from cps_lirl.experiments.rundir import iter_rows
from cps_lirl.experiments.stats import t_ci
from cps_lirl.io import atomic_write_text

RETURN = "charts/episodic_return"


def _img(png: bytes, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{base64.b64encode(png).decode()}">'


def learning_curves(out: Path, cells: list[dict[str, Any]]) -> dict[tuple[str, str, str], dict[str, np.ndarray]]:
    """Per (scenario, setting, learner): the returns of each seed's training episodes (seeds x episodes, cut to
    the shortest run)."""
    runs: dict[tuple[str, str, str], list[list[float]]] = {}
    for c in sorted(cells, key=lambda c: c["seed"]):
        if not c.get("run") or not (out / c["run"] / "episodes.csv").is_file():
            continue
        ret = [float(r[RETURN]) for r in iter_rows(out / c["run"] / "episodes.csv")]
        if ret:
            runs.setdefault((c["scenario"], c["setting"], c["method"]), []).append(ret)
    curves = {}
    for key, rs in runs.items():
        n = min(len(r) for r in rs)
        curves[key] = {"returns": np.array([r[:n] for r in rs], dtype=float)}
    return curves


def curves_figure(curves: dict[tuple[str, str, str], dict[str, np.ndarray]]) -> bytes:
    plt = _pyplot()
    panels = sorted({k[:2] for k in curves})
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 3.8), squeeze=False)
    for ax, (scenario, setting) in zip(axes[0], panels):
        for (s, st, method), c in sorted(curves.items()):
            if (s, st) != (scenario, setting):
                continue
            r = c["returns"]
            ep = np.arange(1, r.shape[1] + 1)
            cis = [t_ci(r[:, j]) for j in range(r.shape[1])]
            mean = np.array([ci.mean for ci in cis])
            (line,) = ax.plot(ep, mean, marker="." if r.shape[1] < 30 else None, label=f"{method} ({r.shape[0]} seeds)")
            if r.shape[0] > 1:
                ax.fill_between(ep, [ci.low for ci in cis], [ci.high for ci in cis], color=line.get_color(), alpha=0.2)
        ax.set_title(f"{scenario} {setting}".strip())
        ax.set_xlabel("training episode")
        ax.set_ylabel("episodic return")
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
    ax.set_xlabel("IQM of the normalised score (0 = random, 1 = best in this comparison)")
    ax.grid(axis="x", alpha=0.3)
    return png_bytes(fig)


def _table(header: list[str], rows: list[list[Any]]) -> str:
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(v))}</td>" for v in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _ci(r: dict[str, Any] | None) -> str:
    if r is None or not np.isfinite(r["mean"]):
        return "-"
    return f"{r['mean']:.4g}" + (f" ± {r['ci95_half_width']:.2g}" if np.isfinite(r["ci95_half_width"]) else "")


CSS = ("body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}"
       "th{background:#eee}img{max-width:100%}.note{color:#555}")


def render(out: Path, cells: list[dict[str, Any]], agg: dict[str, Any] | None = None) -> str:
    """The report's HTML; ``agg``: :func:`~cps_lirl.experiments.compare_tables.aggregate` of ``cells`` (computed
    when not given)."""
    rows = table_rows(cells)
    by = {(r["domain"], r["scenario"], r["setting"], r["method"], r["phase"], r["metric"]): r for r in rows}
    curves = learning_curves(out, cells)
    agg = aggregate(cells) if agg is None else agg
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>cps-lirl comparison: {html.escape(out.name)}"
             f"</title><style>{CSS}</style></head><body>",
             f"<h1>Comparison {html.escape(out.name)}</h1>",
             f"<p class='note'>{len(cells)} cells; generated {_dt.datetime.now(_dt.timezone.utc):%Y-%m-%d %H:%M} UTC "
             "by <code>cps-lirl compare</code>. Mean ± half-width of the 95 % Student-t interval over seeds; "
             "<i>train</i>: the final 10 % of the training episodes (violations: all of them); <i>eval</i>: the "
             "evaluation episodes; violations per 1,000 env steps.</p>"]
    for domain in sorted({c["domain"] for c in cells}):
        metric, sign = domain_metric(domain)
        parts.append(f"<h2>{html.escape(domain)}: {html.escape(metric)} ({'higher' if sign > 0 else 'lower'} "
                     "is better)</h2>")
        keys = sorted({k[1:4] for k in by if k[0] == domain})
        trs = []
        for scenario, setting, method in keys:
            n = by[(domain, scenario, setting, method, "eval", metric)]["n"]
            trs.append([scenario, setting or "-", method, n] +
                       [_ci(by.get((domain, scenario, setting, method, ph, m)))
                        for ph, m in (("eval", metric), ("train", metric), ("eval", VIOL_KEY), ("train", VIOL_KEY))])
        parts.append(_table(["scenario", "setting", "method", "seeds", f"{metric} (eval)", f"{metric} (train)",
                             "violations/1k (eval)", "violations/1k (train)"], trs))
        dom_curves = {k: v for k, v in curves.items() if any(c["domain"] == domain and c["scenario"] == k[0]
                                                             for c in cells)}
        if dom_curves:
            parts.append("<h3>Learning curves</h3>" + _img(curves_figure(dom_curves), f"learning curves, {domain}"))
        else:
            parts.append("<p class='note'>No learner in this domain: no learning curves.</p>")
    parts.append("<h2>Cross-domain aggregate</h2>")
    parts.append(f"<p>{html.escape(agg['normalisation'])}. {html.escape(agg['statistics'])}.</p>")
    parts.append(_table(["scenario", "setting", "metric", "random (0)", "best (1)", "best method", "note"],
                        [[t["scenario"], t["setting"] or "-", t["metric"],
                          "-" if t.get("zero") is None else f"{t['sign'] * t['zero']:.4g}",
                          "-" if t.get("one") is None else f"{t['sign'] * t['one']:.4g}", t.get("best", "-"),
                          t["excluded"] or ""] for t in agg["tasks"]]))
    if agg["iqm"]:
        parts.append(_img(aggregate_figure(agg), "IQM of the normalised score"))
        parts.append(_table(["method", "IQM", "95 % CI", "tasks", "runs per task"],
                            [[m, f"{r['iqm']:.3f}", f"[{r['ci95_low']:.3f}, {r['ci95_high']:.3f}]", r["tasks"],
                              r["runs_per_task"]] for m, r in sorted(agg["iqm"].items(), key=lambda kv: -kv[1]["iqm"])]))
    else:
        parts.append("<p class='note'>No task has a method above random: no aggregate.</p>")
    if agg["probability_of_improvement"]:
        parts.append("<h3>Probability of improvement</h3>")
        parts.append(_table(["X", "Y", "P(X > Y)", "95 % CI", "tasks"],
                            [[p["x"], p["y"], f"{p['p_x_better']:.3f}", f"[{p['ci95_low']:.3f}, {p['ci95_high']:.3f}]",
                              p["tasks"]] for p in agg["probability_of_improvement"]]))
    parts.append("</body></html>\n")
    return "\n".join(parts)


def write_report(out: Path, cells: list[dict[str, Any]], agg: dict[str, Any] | None = None) -> Path:
    return atomic_write_text(out / "report.html", render(out, cells, agg))


__all__ = ["learning_curves", "render", "write_report"]
