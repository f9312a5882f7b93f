"""The robustness experiment on the assembly domain: clean- vs perturbation-trained LIRL, resumable.

``cps-lirl experiment robustness --scale J10R3 --noise 0.1,0.3,0.5 --breakdown 0.01,0.03,0.05
--episodes-train 100 --eval-episodes 30 --out DIR``

Perturbations are the env options ``time_noise`` (process-time noise, sigma = s * mu) and
``breakdown_p`` (workcell breakdowns per operation start); see :class:`~cps_lirl.domains.assembly.env.AssemblyEnv`.
A *level* is one of them at one value (``noise0.3``, ``fail0.05``); ``clean`` is neither.

* Training: per seed, the agent is trained clean once, and once per level on the perturbed env
  (``runs/{level}/s{seed}``; an interrupted training resumes from its last checkpoint). Each training is a
  cell of its own (``cells/train/{level}__s{seed}.json``: the policy's run directory and training time),
  run before the evaluation cells (``jobs`` of them at once).
* Evaluation cells, per level: **generalisation** = the clean-trained policy evaluated on the
  perturbed env; **training** = the policy trained at that level evaluated on it. Both use the same
  ``eval_episodes`` evaluation seeds (greedy policy, the perturbation drawn from each episode's seed).
  The level ``clean`` (mode training only) is the clean policy on the clean env, for reference.
  Each cell (level, mode, seed) is written atomically to ``cells/{level}__{mode}__s{seed}.json`` when
  done; a rerun skips every finished cell (one that was run with another agent, budget, alpha, options or
  evaluation is a one-line error). The distributions pool the episodes of every seed.
  The cells run through the comparison runner (:mod:`cps_lirl.experiments.presets`, preset ``robustness``:
  ``cps-lirl compare --preset robustness``).
* ``results.csv`` / ``results.md``: per (level, mode) and metric (makespan [s], energy [J], weighted cost
  ``J = alpha C / s_C + (1 - alpha) E / s_E``, lower is better) the mean, std, min, 5/25/50/75/95 %
  quantiles and max over the evaluation episodes; per (level, metric) the **coverage** and the
  relative gap of the means (definitions below); ``distributions.png``: the distributions side by side.

Coverage (the paper's "Cov": the generalisation solutions cover the range of the training
solutions): with ``[a, b]`` the range (min to max) of the training distribution and ``[c, d]`` that of
the generalisation one, ``coverage = |[a, b] & [c, d]| / |[a, b]|`` (1 when ``a == b`` lies in
``[c, d]``). Mean gap: ``(mean_gen - mean_train) / |mean_train|``.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cps_lirl.domains.assembly.env import resolve_scenario
from cps_lirl.errors import ConfigError, check_alpha
from cps_lirl.io import atomic_write_bytes, atomic_write_text
from cps_lirl.experiments.plots import png_bytes
from cps_lirl.experiments.presets import Cell, Preset, run_grid
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.experiments.sweep import _norm, weighted_cost
from cps_lirl.registry import AGENTS

log = logging.getLogger(__name__)

METRICS = ("makespan", "energy", "cost")
QUANTILES = (0.05, 0.25, 0.5, 0.75, 0.95)


@dataclass
class RobustnessConfig:
    """One robustness experiment."""

    scale: str = "J10R3"
    """Assembly scenario name without the ``assembly/`` prefix."""
    noise: tuple[float, ...] = (0.1, 0.3, 0.5)
    """Process-time noise factors ``s`` (sigma = s mu)."""
    breakdown: tuple[float, ...] = (0.01, 0.03, 0.05)
    """Breakdown probabilities per workcell per operation start."""
    episodes_train: int = 100
    """Training episodes per policy."""
    eval_episodes: int = 30
    """Evaluation episodes per (level, mode)."""
    alpha: float | None = None
    """Makespan weight (None: the scenario's)."""
    agent: str = "lirl-ddpg"
    """The agent trained."""
    seeds: int = 1
    """Training seeds 0..seeds-1; each trains every policy (clean and per level) once."""
    eval_seed: int = 20_000
    """First evaluation episode seed."""
    agent_options: dict[str, Any] = field(default_factory=dict)
    """Agent config overrides."""
    jobs: int = 1
    """Cells (trainings, then evaluations) run at once, each in its own process."""


def levels(cfg: RobustnessConfig) -> list[tuple[str, dict[str, float]]]:
    out = [(f"noise{s:g}", {"time_noise": float(s)}) for s in cfg.noise]
    return out + [(f"fail{p:g}", {"breakdown_p": float(p)}) for p in cfg.breakdown]


def validate(cfg: RobustnessConfig) -> None:
    if cfg.agent not in AGENTS:
        raise ConfigError("robustness", "agent", f"is {cfg.agent!r}", AGENTS.names())
    if cfg.episodes_train < 1 or cfg.eval_episodes < 2 or cfg.seeds < 1:
        raise ConfigError("robustness", "episodes_train/eval_episodes/seeds", "too small", ">= 1 / >= 2 / >= 1")
    if not cfg.noise and not cfg.breakdown:
        raise ConfigError("robustness", "noise/breakdown", "are both empty", "at least one level")
    if any(not 0 < s <= 10 for s in cfg.noise) or any(not 0 < p < 1 for p in cfg.breakdown):
        raise ConfigError("robustness", "noise/breakdown", "has a value out of range", "noise in (0, 10], p in (0, 1)")
    if cfg.alpha is not None:
        check_alpha(cfg.alpha, "robustness")
    if not isinstance(cfg.jobs, int) or isinstance(cfg.jobs, bool) or cfg.jobs < 1:
        raise ConfigError("robustness", "jobs", f"is {cfg.jobs!r}", "a positive integer")


def cell_name(level: str, mode: str, seed: int) -> str:
    return f"{level}__{mode}__s{seed}"


def _train(out: Path, cfg: RobustnessConfig, name: str, opts: dict[str, float], seed: int) -> Path:
    rc = RunConfig(scenario=f"assembly/{cfg.scale}", agent=cfg.agent, episodes=cfg.episodes_train, seed=seed,
                   alpha=cfg.alpha, env_options=dict(opts), agent_options=dict(cfg.agent_options or {}))
    return train(rc, out=out / "runs" / name / f"s{seed}", resume=True, progress=False)


def train_name(level: str, seed: int) -> str:
    """The training cell of the policy trained at ``level`` (``clean``: unperturbed)."""
    return f"train/{level}__s{seed}"


def run_cell(out: Path, cfg: RobustnessConfig, kind: str, level: str, opts: dict[str, float], mode: str,
             seed: int) -> dict[str, Any]:
    """``kind`` ``train``: train (or resume) the policy of ``level``; ``evaluate``: evaluate the policy the
    cell needs (``mode``) on the env perturbed as ``level``, from its training cell's file."""
    t0 = time.perf_counter()
    if kind == "train":
        run_dir = _train(out, cfg, level, dict(opts), seed)
        return {"scale": cfg.scale, "level": level, "seed": seed, "env_options": opts, "policy": str(run_dir),
                "train_s": time.perf_counter() - t0}
    policy = "clean" if mode == "generalisation" else level
    trained = json.loads((out / "cells" / f"{train_name(policy, seed)}.json").read_text())
    res = evaluate(trained["policy"], episodes=cfg.eval_episodes, seed=cfg.eval_seed, alpha=cfg.alpha,
                   env_options=dict(opts))
    return {"scale": cfg.scale, "level": level, "mode": mode, "seed": seed, "env_options": opts,
            "policy": trained["policy"], "train_s": trained["train_s"], "eval_s": time.perf_counter() - t0,
            "episodes": res.episodes}


def _meta(cfg: RobustnessConfig) -> dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in cfg.__dict__.items()}


def _load(meta: dict[str, Any]) -> RobustnessConfig:
    return RobustnessConfig(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in meta.items()})


def cells(cfg: RobustnessConfig) -> list[Cell]:
    """Stage 0: every policy's training (clean, and per level) per seed; stage 1: the evaluation cells."""
    trained = {"scale": cfg.scale, "agent": cfg.agent, "episodes_train": cfg.episodes_train, "alpha": cfg.alpha,
               "agent_options": dict(cfg.agent_options or {})}
    evaluated = {**trained, "eval_episodes": cfg.eval_episodes, "eval_seed": cfg.eval_seed}
    train = [Cell(train_name(lv, seed), ("train", lv, o, "training", seed), {**trained, "env_options": o}, 0)
             for seed in range(cfg.seeds) for lv, o in [("clean", {})] + levels(cfg)]
    ev = [(lv, o, mode, seed) for seed in range(cfg.seeds) for lv, o in levels(cfg)
          for mode in ("generalisation", "training")]
    ev += [("clean", {}, "training", seed) for seed in range(cfg.seeds)]  # the reference: clean on clean
    return train + [Cell(cell_name(lv, mode, seed), ("evaluate", lv, o, mode, seed),
                         {**evaluated, "env_options": o}, 1) for lv, o, mode, seed in ev]


def _describe(row: dict[str, Any]) -> str:
    if "mode" not in row:
        return f"{train_name(row['level'], row['seed'])}: trained ({row['train_s']:.0f} s)"
    eps = row["episodes"]
    return (f"{cell_name(row['level'], row['mode'], row['seed'])}: "
            f"makespan {np.mean([e['makespan'] for e in eps]):.2f} s, "
            f"energy {np.mean([e['energy'] for e in eps]):.1f} J, "
            f"violations {sum(int(e['violations']) for e in eps)} "
            f"(train {row['train_s']:.0f} s, eval {row['eval_s']:.0f} s)")


PRESET = Preset("robustness", "robustness", "robustness.json", run_cell, _meta, _load, _describe)


def run_robustness(cfg: RobustnessConfig, out: str | Path, progress: bool = True, backend: str | None = None,
                   address: str | None = None) -> Path:
    """Run every missing cell, then write the tables and the figure; returns ``out``."""
    validate(cfg)
    run_grid(PRESET, cfg, out, cells(cfg), cfg.jobs, progress, backend, address)
    summarise(out)
    return Path(out)


# ------------------------------------------------------------------------------------------------
# statistics, tables and figure, from the cell files alone
# ------------------------------------------------------------------------------------------------
def distribution(values: Sequence[float]) -> dict[str, float]:
    """Mean, sample std, min, quantiles and max of ``values``."""
    v = np.asarray(values, dtype=np.float64)
    d = {"n": float(len(v)), "mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
         "min": float(v.min())}
    for q in QUANTILES:
        d[f"q{int(round(100 * q)):02d}"] = float(np.quantile(v, q))
    d["max"] = float(v.max())
    return d


def coverage(train: Sequence[float], gen: Sequence[float]) -> float:
    """Fraction of the training range ``[min, max]`` that the generalisation range covers."""
    a, b = float(np.min(train)), float(np.max(train))
    c, d = float(np.min(gen)), float(np.max(gen))
    if b == a:
        return float(c <= a <= d)
    return max(0.0, min(b, d) - max(a, c)) / (b - a)


def _level_key(level: str) -> tuple[str, float]:
    """``noise0.1`` -> ("noise", 0.1): kinds apart, values ascending."""
    m = re.fullmatch(r"([a-z]+)([0-9.]+)", level)
    return (m.group(1), float(m.group(2))) if m else (level, 0.0)


def _cost(e: dict[str, float], alpha: float, norm: tuple[float, float, float, float]) -> float:
    return weighted_cost(e, alpha, norm)


def summarise(out: str | Path) -> list[dict[str, Any]]:
    """Write ``results.csv``, ``results.md`` and ``distributions.png`` from ``cells/``."""
    out = Path(out)
    cells = [json.loads(p.read_text()) for p in sorted((out / "cells").glob("*.json"))]
    if not cells:
        raise ConfigError("robustness", "out", f"{out} has no finished cells", "a robustness run directory")
    meta = json.loads((out / "robustness.json").read_text())
    scale = cells[0]["scale"]
    alpha = meta.get("alpha")
    alpha = resolve_scenario(f"assembly/{scale}").alpha if alpha is None else float(alpha)
    norm = _norm(scale)
    values: dict[tuple[str, str], dict[str, list[float]]] = {}
    seed_means: dict[tuple[str, str], list[float]] = {}
    for c in cells:
        eps = c["episodes"]
        v = values.setdefault((c["level"], c["mode"]), {k: [] for k in ("makespan", "energy", "cost", "violations",
                                                                        "breakdowns", "repair_time")})
        v["makespan"] += [e["makespan"] for e in eps]
        v["energy"] += [e["energy"] for e in eps]
        v["cost"] += [_cost(e, alpha, norm) for e in eps]
        v["violations"] += [e["violations"] for e in eps]
        v["breakdowns"] += [e.get("breakdowns", 0.0) for e in eps]
        v["repair_time"] += [e.get("repair_time", 0.0) for e in eps]
        seed_means.setdefault((c["level"], c["mode"]), []).append(float(np.mean([_cost(e, alpha, norm) for e in eps])))
    order = sorted({c["level"] for c in cells}, key=_level_key)
    rows: list[dict[str, Any]] = []
    for lv in order:
        for metric in METRICS:
            row: dict[str, Any] = {"level": lv, "metric": metric}
            for mode in ("training", "generalisation"):
                v = values.get((lv, mode))
                if v is None:
                    continue
                for k, x in distribution(v[metric]).items():
                    row[f"{mode}_{k}"] = x
                if metric == "cost":
                    sm = seed_means[(lv, mode)]
                    row[f"{mode}_seeds"] = float(len(sm))
                    row[f"{mode}_seed_std"] = float(np.std(sm, ddof=1)) if len(sm) > 1 else 0.0
            t, g = values.get((lv, "training")), values.get((lv, "generalisation"))
            if t is not None and g is not None:
                row["coverage"] = coverage(t[metric], g[metric])
                mt = float(np.mean(t[metric]))
                row["mean_gap"] = (float(np.mean(g[metric])) - mt) / abs(mt)
            for mode in ("training", "generalisation"):
                v = values.get((lv, mode))
                if v is not None:
                    row[f"{mode}_violations"] = float(np.sum(v["violations"]))
                    row[f"{mode}_breakdowns_mean"] = float(np.mean(v["breakdowns"]))
                    row[f"{mode}_repair_time_mean"] = float(np.mean(v["repair_time"]))
            rows.append(row)
    keys: list[str] = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys)
    w.writeheader()
    w.writerows(rows)
    atomic_write_text(out / "results.csv", buf.getvalue())
    atomic_write_text(out / "results.md", _markdown(rows, scale, alpha))
    atomic_write_bytes(out / "distributions.png", _figure(values, order, scale))
    return rows


def _f(v: Any, nd: int = 2) -> str:
    return "-" if v is None else f"{v:.{nd}f}"


def _markdown(rows: list[dict[str, Any]], scale: str, alpha: float) -> str:
    lines = [f"# Robustness, assembly/{scale}, alpha {alpha:g}", "",
             "Mean ± std [5%, 50%, 95% quantiles] over the evaluation episodes. `cost` is "
             "`J = alpha C / s_C + (1 - alpha) E / s_E` (lower is better). Coverage: fraction of the training range "
             "(min to max) covered by the generalisation range. Mean gap: (gen - train) / train. Episodes of every training "
             "seed pooled; the last column is the std over seeds of each seed's mean cost.", "",
             "| level | metric | training | generalisation | coverage | mean gap | violations (train / gen) | "
             "breakdowns per episode (train / gen) | seed std of mean cost (train / gen) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        nd = 1 if r["metric"] == "energy" else 2

        def cell(mode: str) -> str:
            if f"{mode}_mean" not in r:
                return "-"
            return (f"{_f(r[f'{mode}_mean'], nd)} ± {_f(r[f'{mode}_std'], nd)} "
                    f"[{_f(r[f'{mode}_q05'], nd)}, {_f(r[f'{mode}_q50'], nd)}, {_f(r[f'{mode}_q95'], nd)}]")

        cov = f"{100 * r['coverage']:.1f}%" if "coverage" in r else "-"
        gap = f"{100 * r['mean_gap']:+.2f}%" if "mean_gap" in r else "-"
        viol = f"{_f(r.get('training_violations'), 0)} / {_f(r.get('generalisation_violations'), 0)}"
        brk = f"{_f(r.get('training_breakdowns_mean'))} / {_f(r.get('generalisation_breakdowns_mean'))}"
        seeds = (f"{_f(r.get('training_seed_std'))} / {_f(r.get('generalisation_seed_std'))} "
                 f"({_f(r.get('training_seeds'), 0)} seeds)" if r["metric"] == "cost" else "")
        lines.append(f"| {r['level']} | {r['metric']} | {cell('training')} | {cell('generalisation')} | {cov} | {gap} "
                     f"| {viol} | {brk} | {seeds} |")
    return "\n".join(lines) + "\n"


def _figure(values: dict[tuple[str, str], dict[str, list[float]]], order: list[str], scale: str) -> bytes:
    import matplotlib  # lazy: optional extra [plot]

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: optional extra [plot], after the backend is set

    labels = {"makespan": "makespan [s]", "energy": "energy [J]", "cost": "weighted cost J (lower is better)"}
    fig, axes = plt.subplots(1, len(METRICS), figsize=(5.0 * len(METRICS), 4.2), squeeze=False)
    for ax, metric in zip(axes[0], METRICS):
        for k, (mode, color) in enumerate((("training", "tab:blue"), ("generalisation", "tab:orange"))):
            pos = [i + (k - 0.5) * 0.36 for i, lv in enumerate(order) if (lv, mode) in values]
            data = [values[(lv, mode)][metric] for lv in order if (lv, mode) in values]
            if not data:
                continue
            parts = ax.violinplot(data, positions=pos, widths=0.34, showmedians=True)
            for b in parts["bodies"]:
                b.set_facecolor(color)
                b.set_alpha(0.5)
            ax.plot([], [], color=color, lw=6, alpha=0.5, label=mode)
        ax.set_xticks(range(len(order)), order, rotation=30)
        ax.set_ylabel(labels[metric])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"assembly/{scale}: trained perturbed (training) vs trained clean (generalisation)")
    return png_bytes(fig)


__all__ = ["PRESET", "RobustnessConfig", "cells", "coverage", "distribution", "levels", "run_cell", "run_robustness",
           "summarise"]
