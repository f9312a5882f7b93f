"""The alpha sweep on the assembly scenarios: methods x scales x alphas (x seeds), resumable.

``cps-lirl sweep alpha --scales J10R3,J20R3 --alphas 0.1,0.3,0.5,0.7,0.9
--methods lirl-ddpg,energy-opt,time-opt,cpsat-ref --seeds 3 --episodes 100 --out DIR``

A *cell* is one (scale, alpha, method, seed). A learning method (a name in ``AGENTS``) is trained for
``episodes`` episodes at that alpha and seed, then its greedy policy is evaluated for one episode;
a planner (a name in ``POLICIES``) is planned and executed once per (scale, alpha) with seed 0
(the plant is deterministic; ``seeds`` applies to learners). Every cell's greedy episode is
exported (``schedule.json``) and graded by the env's checker with dense physical checks.

Layout of ``DIR``:

* ``cells/{scale}__a{alpha}__{method}__s{seed}.json``: the cell's metrics, written atomically
  when the cell is done; a rerun skips every cell whose file exists (resumable; a finished cell run
  with another budget, search, selection, agent options or time limit is a one-line error); a learner
  interrupted mid-training resumes from its last checkpoint under ``runs/``;
* ``runs/``, ``exports/``: training run directories and exported schedules per cell;
* ``results.csv`` / ``results.md``: per (scale, alpha, method) the mean (and std over seeds) of
  makespan [s], energy [J], the env's normalised objective (higher is better) and the weighted cost
  ``J = alpha C / s_C + (1 - alpha) E / s_E`` (lower is better); for each learner its improvement
  over each other non-reference method, its gap to ``cpsat-ref`` and to the best-known cost (the
  lowest of every method in the cell; definitions in ``docs/experiments.md``);
* ``objective_vs_alpha.png``: the normalised objective vs alpha, one panel per scale.

The tables and the figure are regenerated from the cell files alone (``summarise``). The cells run through
the comparison runner (:mod:`cps_lirl.experiments.presets`, preset ``alpha``: ``cps-lirl compare --preset
alpha``): first each scale's first cell of every alpha-free planner, then the rest.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cps_lirl.domains.assembly.env import resolve_scenario
from cps_lirl.errors import ConfigError, check_alpha
from cps_lirl.io import atomic_write_bytes, atomic_write_text
from cps_lirl.experiments.plots import png_bytes
from cps_lirl.experiments.presets import Cell, Preset, run_grid
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.registry import AGENTS, POLICIES, SCENARIOS

log = logging.getLogger(__name__)

REFERENCE = "cpsat-ref"


@dataclass
class SweepConfig:
    """One alpha sweep."""

    scales: tuple[str, ...] = ("J10R3", "J20R3")
    """Assembly scenario names without the ``assembly/`` prefix."""
    alphas: tuple[float, ...] = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
    """Makespan weights."""
    methods: tuple[str, ...] = ("lirl-ddpg", "energy-opt", "time-opt", "cpsat-ref")
    """Agents (trained) and policies (planned)."""
    seeds: int = 3
    """Seeds per learner cell (planners run once, seed 0)."""
    episodes: int | dict[str, int] = 100
    """Training episodes of each learner cell: one number, or per scale (``{"J10R3": 200, "J100R5": 30}``;
    a ``"*"`` entry is the default for the scales not named)."""
    time_limit: float = 60.0
    """Planner time limit [s] (whole planning call)."""
    agent_options: dict[str, Any] | None = None
    """Agent config overrides for the learners."""
    select_every: int = 0
    """Learners: every ``select_every`` training episodes the greedy policy is scored and the cell
    evaluates the best checkpoint (``RunConfig.select_every``; 0: the final policy)."""
    jobs: int = 1
    """Cells run at once, each in its own process (``--jobs 2`` on 2 cores)."""
    torch_threads: int = 1
    """torch threads of each learner cell."""

    init_search: int | dict[str, int] = 0
    """Learners: episodes of the search for a constant-latent start before training
    (``RunConfig.init_search``; 0: off); one number, or per scale as ``episodes``."""

    def episodes_for(self, scale: str) -> int:
        """Training episodes of a learner cell at ``scale``."""
        return _per_scale(self.episodes, scale)

    def init_search_for(self, scale: str) -> int:
        """Search episodes of a learner cell at ``scale``."""
        return _per_scale(self.init_search, scale)


def _per_scale(value: int | dict[str, int], scale: str) -> int:
    if isinstance(value, dict):
        return int(value[scale] if scale in value else value["*"])
    return int(value)


def _check_per_scale(cfg: SweepConfig, name: str, least: int) -> None:
    """A per-scale setting names only the sweep's scales, covers all of them, and holds integers >= ``least``."""
    value = getattr(cfg, name)
    if isinstance(value, dict):
        unknown = sorted(set(value) - set(cfg.scales) - {"*"})
        if unknown:
            raise ConfigError("sweep", name, f"names {unknown}, not among the scales", list(cfg.scales) + ["*"])
        missing = [s for s in cfg.scales if s not in value and "*" not in value]
        if missing:
            raise ConfigError("sweep", name, f"has no value for {missing}", "a number per scale, or a default")
        values = list(value.values())
    else:
        values = [value]
    if any(not isinstance(v, int) or isinstance(v, bool) or v < least for v in values):
        raise ConfigError("sweep", name, f"is {value}", "positive integers" if least else "integers >= 0")


#: planners whose plan does not depend on alpha (their model minimises the makespan): planned once per
#: scale and reused at every alpha (``plan_file`` of :class:`~cps_lirl.domains.assembly.planners.PlanPolicy`)
ALPHA_FREE = ("energy-opt", "time-opt")


def _planner(policy: str) -> bool:
    """The policy takes a solver time limit (``time_limit`` applies to it; ``random`` and the like have none)."""
    try:
        POLICIES.parse(policy, {"time_limit": 1.0})
    except ConfigError:
        return False
    return True


def _alpha_tag(a: float) -> str:
    return f"{a:.2f}"


def cell_name(scale: str, alpha: float, method: str, seed: int) -> str:
    return f"{scale}__a{_alpha_tag(alpha)}__{method}__s{seed}"


def _cells(cfg: SweepConfig) -> list[tuple[str, float, str, int]]:
    out = []
    for scale in cfg.scales:
        for a in cfg.alphas:
            for m in cfg.methods:
                seeds = range(cfg.seeds) if m in AGENTS else range(1)
                out.extend((scale, a, m, s) for s in seeds)
    return out


def _order(cells: list[tuple[str, float, str, int]]) -> list[tuple[str, float, str, int]]:
    """Run order: each scale's first cell of an alpha-free planner first (its plan is then reused by the
    other alphas, also when cells run in parallel), the rest as listed."""
    first: set[tuple[str, str]] = set()
    head, tail = [], []
    for c in cells:
        scale, _, method, _ = c
        if method in ALPHA_FREE and (scale, method) not in first:
            first.add((scale, method))
            head.append(c)
        else:
            tail.append(c)
    return head + tail


def validate(cfg: SweepConfig) -> None:
    for s in cfg.scales:
        SCENARIOS.entry(f"assembly/{s}")
    for a in cfg.alphas:
        check_alpha(a, "sweep")
    for m in cfg.methods:
        if m not in AGENTS and m not in POLICIES:
            raise ConfigError("sweep", "methods", f"has {m!r}", AGENTS.names() + POLICIES.names("assembly"))
    if cfg.seeds < 1 or not cfg.time_limit > 0:
        raise ConfigError("sweep", "seeds/time_limit", "has a non-positive value", "positive numbers")
    _check_per_scale(cfg, "episodes", 1)
    _check_per_scale(cfg, "init_search", 0)
    for name in ("jobs", "torch_threads"):
        v = getattr(cfg, name)
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            raise ConfigError("sweep", name, f"is {v!r}", "a positive integer")


def run_cell(out: Path, cfg: SweepConfig, scale: str, alpha: float, method: str, seed: int) -> dict[str, Any]:
    name = cell_name(scale, alpha, method, seed)
    scenario = f"assembly/{scale}"
    export = out / "exports" / name
    t0 = time.perf_counter()
    env_opts = {"physical_check": True}
    if method in AGENTS:
        rc = RunConfig(scenario=scenario, agent=method, episodes=cfg.episodes_for(scale), seed=seed, alpha=alpha,
                       agent_options=dict(cfg.agent_options or {}), select_every=cfg.select_every,
                       torch_threads=cfg.torch_threads, init_search=cfg.init_search_for(scale))
        run_dir = train(rc, out=out / "runs" / name, resume=True, progress=False)
        res = evaluate(str(run_dir), episodes=1, export=export, env_options=env_opts)
        source = str(run_dir)
    else:
        opts: dict[str, Any] = {"time_limit": cfg.time_limit} if _planner(method) else {}
        if method in ALPHA_FREE:
            opts["plan_file"] = str(out / "plans" / f"{scale}__{method}.json")
        res = evaluate(scenario, policy=method, episodes=1, alpha=alpha, export=export, env_options=env_opts,
                       policy_options=opts)
        source = scenario
    m = res.episodes[0]
    row = {"scale": scale, "alpha": alpha, "method": method, "seed": seed, "source": source,
           "episodes": cfg.episodes_for(scale) if method in AGENTS else None,
           "search_episodes": cfg.init_search_for(scale) if method in AGENTS else None,
           "wall_s": time.perf_counter() - t0, "export": str(export / "schedule.json"),
           "metrics": {k: v for k, v in m.items()}}
    return row


def _meta(cfg: SweepConfig) -> dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()}


def _load(meta: dict[str, Any]) -> SweepConfig:
    return SweepConfig(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in meta.items()})


def _identity(cfg: SweepConfig, scale: str, method: str) -> dict[str, Any]:
    """What a finished cell must match to be reused."""
    if method in AGENTS:
        return {"episodes": cfg.episodes_for(scale), "init_search": cfg.init_search_for(scale),
                "select_every": cfg.select_every, "agent_options": dict(cfg.agent_options or {})}
    return {"time_limit": cfg.time_limit} if _planner(method) else {}


def cells(cfg: SweepConfig) -> list[Cell]:
    """The sweep's cells in run order; each scale's first cell of an alpha-free planner is stage 0."""
    ordered = _order(_cells(cfg))
    first = {(c[0], c[2]): c for c in reversed(ordered) if c[2] in ALPHA_FREE}
    return [Cell(cell_name(*c), c, _identity(cfg, c[0], c[2]), 0 if first.get((c[0], c[2])) == c else 1)
            for c in ordered]


def _describe(row: dict[str, Any]) -> str:
    m = row["metrics"]
    return (f"{cell_name(row['scale'], row['alpha'], row['method'], row['seed'])}: makespan {m['makespan']:.2f} s, "
            f"energy {m['energy']:.1f} J, objective {m['objective']:.4f}, violations {int(m['violations'])} "
            f"({row['wall_s']:.0f} s)")


PRESET = Preset("alpha", "alpha sweep", "sweep.json", run_cell, _meta, _load, _describe)


def run_sweep(cfg: SweepConfig, out: str | Path, progress: bool = True, backend: str | None = None,
              address: str | None = None) -> Path:
    """Run every missing cell, then write the tables and the figure; returns ``out``."""
    validate(cfg)
    run_grid(PRESET, cfg, out, cells(cfg), cfg.jobs, progress, backend, address)
    summarise(out, cfg)
    return Path(out)


# ------------------------------------------------------------------------------------------------
# tables and figure, from the cell files alone
# ------------------------------------------------------------------------------------------------
def weighted_cost(m: dict[str, float], alpha: float, norm: tuple[float, float, float, float]) -> float:
    """``J = alpha C / s_C + (1 - alpha) E / s_E`` (lower is better; no random-rollout offsets)."""
    _, sc_, _, se = norm
    return alpha * m["makespan"] / sc_ + (1 - alpha) * m["energy"] / se


def _norm(scale: str) -> tuple[float, float, float, float]:
    n = resolve_scenario(f"assembly/{scale}").normalisation
    return (n.makespan_mean, n.makespan_std, n.energy_mean, n.energy_std)


def load_cells(out: Path) -> list[dict[str, Any]]:
    return [json.loads(p.read_text()) for p in sorted((out / "cells").glob("*.json"))]


def summarise(out: str | Path, cfg: SweepConfig | None = None) -> list[dict[str, Any]]:
    """Aggregate the cell files into ``results.csv``, ``results.md`` and ``objective_vs_alpha.png``."""
    out = Path(out)
    cells = load_cells(out)
    if not cells:
        raise ConfigError("sweep", "out", f"{out} has no finished cells", "a sweep directory")
    groups: dict[tuple[str, float, str], list[dict[str, Any]]] = {}
    for c in cells:
        groups.setdefault((c["scale"], float(c["alpha"]), c["method"]), []).append(c)
    norms = {s: _norm(s) for s in {k[0] for k in groups}}
    rows = []
    for (scale, a, method), cs in sorted(groups.items()):
        ms = [c["metrics"] for c in cs]
        J = [weighted_cost(m, a, norms[scale]) for m in ms]
        row = {"scale": scale, "alpha": a, "method": method, "n": len(cs),
               "makespan": float(np.mean([m["makespan"] for m in ms])),
               "makespan_std": float(np.std([m["makespan"] for m in ms])),
               "energy": float(np.mean([m["energy"] for m in ms])), "energy_std": float(np.std([m["energy"] for m in ms])),
               "objective": float(np.mean([m["objective"] for m in ms])),
               "objective_std": float(np.std([m["objective"] for m in ms])),
               "cost_J": float(np.mean(J)), "cost_J_std": float(np.std(J)),
               "violations": float(np.sum([m["violations"] for m in ms])),
               "solver_status": ";".join(sorted({str(m.get("planner/status", "")) for m in ms})) or "",
               "solver_gap": float(np.mean([m["planner/gap"] for m in ms])) if "planner/gap" in ms[0] else float("nan"),
               "wall_s": float(np.mean([c["wall_s"] for c in cs]))}
        rows.append(row)
    by = {(r["scale"], r["alpha"], r["method"]): r for r in rows}
    methods = sorted({r["method"] for r in rows})
    learners = [m for m in methods if m in AGENTS]
    others = [m for m in methods if m not in AGENTS and m != REFERENCE]
    for r in rows:
        if r["method"] not in learners:
            continue
        for b in others:
            rb = by.get((r["scale"], r["alpha"], b))
            r[f"improvement_vs_{b}_%"] = (100.0 * (rb["cost_J"] - r["cost_J"]) / rb["cost_J"]) if rb else float("nan")
        ref = by.get((r["scale"], r["alpha"], REFERENCE))
        r[f"gap_to_{REFERENCE}_%"] = (100.0 * (r["cost_J"] - ref["cost_J"]) / ref["cost_J"]) if ref else float("nan")
        best = min(q["cost_J"] for q in rows if q["scale"] == r["scale"] and q["alpha"] == r["alpha"])
        r["gap_to_best_known_%"] = 100.0 * (r["cost_J"] - best) / best
    keys: list[str] = []
    for r in rows:
        keys.extend(k for k in r if k not in keys)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n", restval="")
    w.writeheader()
    w.writerows(rows)
    atomic_write_text(out / "results.csv", buf.getvalue())
    atomic_write_text(out / "results.md", _markdown(rows, keys))
    try:
        atomic_write_bytes(out / "objective_vs_alpha.png", _figure(rows))
    except ImportError:  # matplotlib missing: the tables are still complete
        log.warning("matplotlib not installed: no figure")
    return rows


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return "nan" if not np.isfinite(v) else (f"{v:.4g}" if abs(v) < 1e4 else f"{v:.0f}")
    return str(v)


def _markdown(rows: list[dict[str, Any]], keys: Sequence[str]) -> str:
    show = [k for k in keys if not k.endswith("_std") and k not in ("n", "wall_s")]
    lines = ["| " + " | ".join(show) + " |", "|" + "---|" * len(show)]
    for r in rows:
        cells = []
        for k in show:
            v = r.get(k, "")
            std = r.get(f"{k}_std")
            cells.append(_fmt(v) + (f" ± {_fmt(std)}" if std and r["n"] > 1 else ""))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _figure(rows: list[dict[str, Any]]) -> bytes:
    import matplotlib  # lazy: optional extra [plot]

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: optional extra [plot], after the backend is set

    scales = sorted({r["scale"] for r in rows}, key=lambda s: (len(s), s))
    fig, axes = plt.subplots(1, len(scales), figsize=(5.5 * len(scales), 4.2), squeeze=False)
    for ax, scale in zip(axes[0], scales):
        for method in sorted({r["method"] for r in rows if r["scale"] == scale}):
            rs = sorted((r for r in rows if r["scale"] == scale and r["method"] == method), key=lambda r: r["alpha"])
            ax.errorbar([r["alpha"] for r in rs], [r["objective"] for r in rs], yerr=[r["objective_std"] for r in rs],
                        marker="o", capsize=3, label=method)
        ax.set_title(f"assembly/{scale}")
        ax.set_xlabel("alpha (makespan weight)")
        ax.set_ylabel("normalised objective (higher is better)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return png_bytes(fig)


__all__ = ["PRESET", "SweepConfig", "cell_name", "cells", "run_cell", "run_sweep", "summarise", "weighted_cost"]
