"""Learning curves over many seeds on an assembly scenario (issue 3, experiment 2), resumable.

``cps-lirl sweep curves --scale J100R5 --alpha 0.5 --agents lirl-ddpg,lirl-td3 --seeds 10 --episodes 100
--out DIR``

A *cell* is one (agent, seed). Its agent is trained for ``episodes`` episodes with
:func:`cps_lirl.experiments.run.train` (run directory under ``runs/{agent}/s{seed}/``, checkpoints,
exact resume), then its final greedy policy is evaluated for ``eval_episodes`` episodes (with the
env's dense physical checks; the first episode's schedule is exported). The cell's file
``cells/{agent}__s{seed}.json`` is written atomically when both are done; a rerun skips every cell
whose file exists, and a training cut off mid-way resumes from its last checkpoint. ``jobs > 1``
runs that many cells at once, one process each (``spawn``); a cell's numbers do not depend on it. The
cells run through the comparison runner (:mod:`cps_lirl.experiments.presets`, preset ``curves``:
``cps-lirl compare --preset curves``).

The tables and the figure are regenerated from the cells and their runs' ``episodes.csv`` alone
(:func:`summarise`); the smoothing window, the terminal-episode count ``K`` and the fraction are
summary parameters and can change without retraining. Definitions (also in docs/experiments.md),
with ``r_s[e]`` the training return of seed ``s`` in episode ``e = 1..N``:

* smoothed curve ``m_s[e]`` = mean of ``r_s`` over episodes ``max(1, e - W + 1) .. e`` (trailing
  window ``W``); the agent's curve is the mean and the sample std (ddof 1) over seeds of ``m_s[e]``;
* terminal return ``F_s`` = mean of the last ``K`` episodes of ``r_s``, initial return ``I_s`` = mean
  of the first ``K``; ``sigma`` = sample std over seeds of ``F_s``;
* episodes to reach a fraction ``q`` (0.95) of the final return, of a curve ``c`` with initial ``I``
  and final ``F``: with the threshold ``theta = I + q (F - I)``, the smallest episode number ``e`` such
  that ``c[e'] >= theta`` for every ``e' >= e`` (it reached the level and stayed there). Undefined
  (``None``) when ``F <= I`` (no improvement) or when ``c[N] < theta``. It is unchanged when every
  return is shifted by a constant or scaled by a positive one, so the sign of the returns does not
  matter. Computed on the seed-mean curve (``I``, ``F`` = the seed means of ``I_s``, ``F_s``) and on each
  seed's own curve.
"""

from __future__ import annotations

import csv
import json
import logging
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.io import atomic_write_bytes, atomic_write_csv, atomic_write_json, atomic_write_text
from cps_lirl.experiments.plots import png_bytes
from cps_lirl.experiments.presets import Cell, Preset, run_grid
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.experiments.rundir import is_run_dir, latest_checkpoint
from cps_lirl.registry import AGENTS, SCENARIOS

log = logging.getLogger(__name__)

RETURN = "charts/episodic_return"
#: experiment fields that define the runs: a rerun into the same directory must keep them
RUN_FIELDS = ("scale", "alpha", "episodes", "agent_options", "env_options", "eval_episodes", "eval_seed")
#: the paper's figures for context (its reward scale differs: not comparable digit for digit)
PAPER = {"episodes_to_95": 22, "terminal_std": 0.8963}


@dataclass
class CurvesConfig:
    """One learning-curve experiment."""

    scale: str = "J100R5"
    """Assembly scenario name without the ``assembly/`` prefix."""
    alpha: float | None = 0.5
    """Makespan weight (None: the scenario's)."""
    agents: tuple[str, ...] = ("lirl-ddpg",)
    """Learning agents (``cps-lirl agents``)."""
    seeds: int = 10
    """Training seeds ``0 .. seeds - 1`` per agent."""
    episodes: int = 100
    """Training episodes per run."""
    eval_episodes: int = 1
    """Greedy evaluation episodes of each final policy (the assembly plant is deterministic: 1 suffices)."""
    eval_seed: int = 10_000
    """First evaluation episode seed."""
    agent_options: dict[str, Any] = field(default_factory=dict)
    """Agent config overrides (every agent)."""
    env_options: dict[str, Any] = field(default_factory=dict)
    """Environment options (training and evaluation)."""
    jobs: int = 1
    """Cells trained at once, one process each."""
    checkpoint_every: int = 10
    """Episodes between checkpoints."""
    torch_threads: int = 1
    """CPU threads of torch per process."""


@dataclass
class SummaryParams:
    """How the curves are summarised (no retraining needed to change them)."""

    window: int = 10
    """Trailing smoothing window ``W`` [episodes] (1: the raw curve)."""
    terminal: int = 10
    """Episodes ``K`` averaged for the terminal (last K) and initial (first K) return."""
    fraction: float = 0.95
    """Fraction ``q`` of the way from the initial to the final return."""


# ------------------------------------------------------------------------------------------------
# statistics (pure functions; tested against hand-worked curves)
# ------------------------------------------------------------------------------------------------
def smooth(x: Sequence[float], window: int) -> np.ndarray:
    """Trailing mean: ``out[e] = mean(x[max(0, e - window + 1) .. e])`` (shorter at the start)."""
    x = np.asarray(x, dtype=np.float64)
    c = np.concatenate([[0.0], np.cumsum(x)])
    hi = np.arange(1, len(x) + 1)
    lo = np.maximum(0, hi - int(window))
    return (c[hi] - c[lo]) / (hi - lo)


def episodes_to_fraction(curve: Sequence[float], initial: float, final: float, fraction: float = 0.95) -> int | None:
    """Smallest 1-based episode ``e`` with ``curve[e'] >= initial + fraction (final - initial)`` for all ``e' >= e``.

    ``None`` when ``final <= initial`` (no improvement) or the curve ends below the threshold.
    """
    c = np.asarray(curve, dtype=np.float64)
    if not final > initial or len(c) == 0:
        return None
    theta = initial + fraction * (final - initial)
    below = np.flatnonzero(~(c >= theta))
    if len(below) == 0:
        return 1
    last = int(below[-1])
    return None if last == len(c) - 1 else last + 2


def _std(x: Sequence[float]) -> float | None:
    """Sample std (ddof 1); None for fewer than two values."""
    return float(np.std(np.asarray(x, dtype=np.float64), ddof=1)) if len(x) > 1 else None


def curve_statistics(returns: np.ndarray, p: SummaryParams) -> dict[str, Any]:
    """Statistics of one agent's ``(seeds, episodes)`` array of training returns (definitions above)."""
    r = np.asarray(returns, dtype=np.float64)
    if r.ndim != 2 or r.shape[1] == 0:
        raise ValueError(f"curve_statistics: expected a (seeds, episodes) array, got shape {r.shape}")
    n, N = r.shape
    K, W = min(p.terminal, N), min(p.window, N)
    m = np.stack([smooth(row, W) for row in r])
    F_s, I_s = r[:, N - K:].mean(axis=1), r[:, :K].mean(axis=1)
    per_seed = [episodes_to_fraction(m[i], I_s[i], F_s[i], p.fraction) for i in range(n)]
    defined = [e for e in per_seed if e is not None]
    mean_curve = m.mean(axis=0)
    return {
        "n_seeds": n, "episodes": N, "window": W, "terminal_episodes": K, "fraction": p.fraction,
        "curve_mean": mean_curve, "curve_std": m.std(axis=0, ddof=1) if n > 1 else np.full(N, np.nan),
        "raw_mean": r.mean(axis=0), "raw_std": r.std(axis=0, ddof=1) if n > 1 else np.full(N, np.nan),
        "initial_return": float(I_s.mean()), "final_return": float(F_s.mean()),
        "threshold": float(I_s.mean() + p.fraction * (F_s.mean() - I_s.mean())),
        "episodes_to_fraction": episodes_to_fraction(mean_curve, float(I_s.mean()), float(F_s.mean()), p.fraction),
        "episodes_to_fraction_per_seed": per_seed,
        "episodes_to_fraction_seed_mean": float(np.mean(defined)) if defined else None,
        "episodes_to_fraction_seed_median": float(np.median(defined)) if defined else None,
        "terminal_return_per_seed": F_s.tolist(), "initial_return_per_seed": I_s.tolist(),
        "terminal_std": _std(F_s),
    }


# ------------------------------------------------------------------------------------------------
# running the cells
# ------------------------------------------------------------------------------------------------
def cell_name(agent: str, seed: int) -> str:
    return f"{agent}__s{seed}"


def _meta(cfg: CurvesConfig) -> dict[str, Any]:
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(cfg).items()}


def validate(cfg: CurvesConfig, out: Path | None = None) -> None:
    """Every bad field is a one-line error naming it, raised before anything is written."""
    names = [n.removeprefix("assembly/") for n in SCENARIOS.names() if n.startswith("assembly/")]
    if f"assembly/{cfg.scale}" not in SCENARIOS:
        raise ConfigError("curves", "scale", f"is {cfg.scale!r}", names)
    if cfg.alpha is not None:
        cfg.alpha = check_alpha(cfg.alpha, "curves")
    if not cfg.agents:
        raise ConfigError("curves", "agents", "is empty", AGENTS.names())
    for a in cfg.agents:
        if a not in AGENTS:
            raise ConfigError("curves", "agents", f"has {a!r}", AGENTS.names())
        if cfg.agents.count(a) > 1:
            raise ConfigError("curves", "agents", f"lists {a!r} twice", "each agent once")
    for name in ("seeds", "episodes", "eval_episodes", "jobs", "checkpoint_every", "torch_threads"):
        v = getattr(cfg, name)
        if not isinstance(v, int) or v < 1:
            raise ConfigError("curves", name, f"is {v!r}", "a positive integer")
    for a in cfg.agents:  # the agent's own option checks, on throw-away 2-d spaces
        try:
            AGENTS.build(a, obs_dim=2, act_dim=2, seed=0, device="cpu", **cfg.agent_options)
        except UserError:
            raise
        except (TypeError, ValueError) as e:
            raise ConfigError("curves", "agent_options", f"{cfg.agent_options!r} is rejected by {a}: {e}") from None
    SCENARIOS.check_options(f"assembly/{cfg.scale}", cfg.env_options)
    if out is not None and (out / "curves.json").is_file():
        saved = json.loads((out / "curves.json").read_text())
        now = _meta(cfg)
        for k in RUN_FIELDS:
            if saved.get(k) != now[k]:
                raise ConfigError("curves", k, f"is {now[k]!r} but {out} was run with {saved.get(k)!r}",
                                  f"{saved.get(k)!r} in this directory, or a new --out")


def validate_summary(p: SummaryParams) -> None:
    for name in ("window", "terminal"):
        v = getattr(p, name)
        if not isinstance(v, int) or v < 1:
            raise ConfigError("curves", name, f"is {v!r}", "a positive integer")
    if not 0 < p.fraction < 1:
        raise ConfigError("curves", "fraction", f"is {p.fraction!r}", "a number in (0, 1)")


def _finished_run(parent: Path, episodes: int) -> Path | None:
    """A run under ``parent`` whose training has ended at ``episodes`` (so it need not be loaded again)."""
    for d in sorted(parent.glob("*__*"), reverse=True) if parent.is_dir() else []:
        ck = latest_checkpoint(d) if is_run_dir(d) else None
        if ck is not None and ck[0] == episodes and (d / "final.pt").is_file():
            return d
    return None


def run_cell(out: Path, cfg: CurvesConfig, agent: str, seed: int, progress: bool = False) -> dict[str, Any]:
    """Train (or resume) one (agent, seed), evaluate its final greedy policy, write the cell file."""
    name = cell_name(agent, seed)
    parent = out / "runs" / agent / f"s{seed}"
    t0 = time.perf_counter()
    run_dir = _finished_run(parent, cfg.episodes)
    if run_dir is None:
        rc = RunConfig(scenario=f"assembly/{cfg.scale}", agent=agent, episodes=cfg.episodes, seed=seed, alpha=cfg.alpha,
                       env_options=dict(cfg.env_options), agent_options=dict(cfg.agent_options),
                       checkpoint_every=cfg.checkpoint_every, torch_threads=cfg.torch_threads)
        run_dir = train(rc, out=parent, resume=True, progress=progress)
    t1 = time.perf_counter()
    res = evaluate(str(run_dir), episodes=cfg.eval_episodes, seed=cfg.eval_seed, export=out / "exports" / name,
                   env_options={"physical_check": True})
    row = {"agent": agent, "seed": seed, "scale": cfg.scale, "alpha": cfg.alpha, "episodes": cfg.episodes,
           "run": str(run_dir.relative_to(out)), "train_s": t1 - t0, "eval_s": time.perf_counter() - t1,
           "export": str((out / "exports" / name / "schedule.json").relative_to(out)), "evaluation": res.episodes}
    return row


def _load(meta: dict[str, Any]) -> CurvesConfig:
    return CurvesConfig(**{**meta, "agents": tuple(meta["agents"])})


def cells(cfg: CurvesConfig) -> list[Cell]:
    """One cell per (agent, seed); its identity is the run-defining fields (``RUN_FIELDS``)."""
    identity = {k: v for k, v in _meta(cfg).items() if k in RUN_FIELDS}
    return [Cell(cell_name(a, s), (a, s), identity) for a in cfg.agents for s in range(cfg.seeds)]


def _describe(row: dict[str, Any]) -> str:
    ev = row["evaluation"]
    return (f"{cell_name(row['agent'], row['seed'])}: greedy return {np.mean([e[RETURN] for e in ev]):.4g}, violations "
            f"{int(sum(e.get('violations', e['cost/episode']) for e in ev))} (train {row['train_s']:.0f} s, "
            f"eval {row['eval_s']:.0f} s)")


PRESET = Preset("curves", "learning curves", "curves.json", run_cell, _meta, _load, _describe, unit="run")


def run_curves(cfg: CurvesConfig, out: str | Path, params: SummaryParams | None = None,
               progress: bool = True, backend: str | None = None, address: str | None = None) -> Path:
    """Run every missing cell, then write the tables and the figure; returns ``out``."""
    out = Path(out)
    params = params or SummaryParams()
    validate(cfg, out)
    validate_summary(params)
    run_grid(PRESET, cfg, out, cells(cfg), cfg.jobs, progress, backend, address)
    summarise(out, params)
    return out


# ------------------------------------------------------------------------------------------------
# tables and figure, from the cells and their runs alone
# ------------------------------------------------------------------------------------------------
def _returns(run_dir: Path, episodes: int) -> tuple[np.ndarray, float]:
    with (run_dir / "episodes.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != episodes or [int(r["episode"]) for r in rows] != list(range(episodes)):
        raise ConfigError("curves", "runs", f"{run_dir} has {len(rows)} episode rows, not episodes 0..{episodes - 1}",
                          "a finished run (rerun the command to resume it)")
    viol = sum(float(r.get("violations") or r.get("cost/episode") or 0.0) for r in rows)
    return np.array([float(r[RETURN]) for r in rows]), viol


def _eval_stats(cells: list[dict[str, Any]]) -> dict[str, Any]:
    """Per metric: each seed's mean over its evaluation episodes, then mean and sample std over seeds."""
    keys = [k for k, v in cells[0]["evaluation"][0].items() if isinstance(v, (int, float))]
    out: dict[str, Any] = {}
    for k in keys:
        per_seed = [float(np.mean([e[k] for e in c["evaluation"]])) for c in cells]
        out[k] = {"mean": float(np.mean(per_seed)), "std": _std(per_seed), "per_seed": per_seed}
    out["violations_total"] = float(sum(e.get("violations", 0.0) for c in cells for e in c["evaluation"]))
    return out


def summarise(out: str | Path, params: SummaryParams | None = None) -> dict[str, Any]:
    """Write ``curves.csv``, ``summary.json``, ``summary.md`` and ``learning_curves.png`` from ``cells/`` and the runs."""
    out = Path(out)
    params = params or SummaryParams()
    validate_summary(params)
    meta_path = out / "curves.json"
    cell_files = sorted((out / "cells").glob("*.json")) if meta_path.is_file() else []
    if not cell_files:
        raise ConfigError("curves", "out", f"{out} has no finished runs", "a directory written by 'cps-lirl sweep curves'")
    meta = json.loads(meta_path.read_text())
    by_agent: dict[str, list[dict[str, Any]]] = {}
    for p in cell_files:
        c = json.loads(p.read_text())
        by_agent.setdefault(c["agent"], []).append(c)
    agents: dict[str, Any] = {}
    curve_rows: list[list[Any]] = []
    for agent in sorted(by_agent):
        cs = sorted(by_agent[agent], key=lambda c: c["seed"])
        loaded = [_returns(out / c["run"], int(c["episodes"])) for c in cs]
        st = curve_statistics(np.stack([r for r, _ in loaded]), params)
        for e in range(st["episodes"]):
            curve_rows.append([agent, e + 1, st["n_seeds"], st["curve_mean"][e], st["curve_std"][e],
                               st["raw_mean"][e], st["raw_std"][e]])
        agents[agent] = {
            "seeds": [c["seed"] for c in cs],
            **{k: v for k, v in st.items() if k not in ("curve_mean", "curve_std", "raw_mean", "raw_std")},
            "train_violations_total": float(sum(v for _, v in loaded)),
            "train_s_per_seed": [c["train_s"] for c in cs],
            "eval": _eval_stats(cs),
            "curve_mean": st["curve_mean"].tolist(), "curve_std": st["curve_std"].tolist(),
        }
    n_ep = int(meta["episodes"])
    summary = {"scale": meta["scale"], "scenario": f"assembly/{meta['scale']}", "alpha": meta["alpha"],
               "episodes": n_ep, "metric": RETURN, "window": min(params.window, n_ep),
               "terminal_episodes": min(params.terminal, n_ep), "fraction": params.fraction,
               "eval_episodes": meta["eval_episodes"], "paper": PAPER, "agents": agents}
    atomic_write_csv(out / "curves.csv", ["agent", "episode", "n", "mean", "std", "raw_mean", "raw_std"], curve_rows)
    atomic_write_json(out / "summary.json", summary)
    atomic_write_text(out / "summary.md", _markdown(summary))
    try:
        atomic_write_bytes(out / "learning_curves.png", _figure(summary))
    except ImportError:  # matplotlib missing: the tables are still complete
        log.warning("matplotlib not installed: no figure")
    return summary


def _f(v: Any, nd: int = 3) -> str:
    return "-" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:.{nd}f}"


def _e(v: Any, initial: float, final: float) -> str:
    if v is not None:
        return f"{v:g}"
    return "no gain" if not final > initial else "not reached"


def _markdown(s: dict[str, Any]) -> str:
    q = f"{100 * s['fraction']:g}%"
    lines = [f"# Learning curves, {s['scenario']}, alpha {s['alpha']}, {s['episodes']} training episodes", "",
             f"Training return per episode (for assembly: the episode's normalised objective R, higher is better), "
             f"trailing mean over W = {s['window']} episodes. Initial / terminal return: mean of the first / last "
             f"K = {s['terminal_episodes']} episodes of each seed. Episodes to {q}: the first episode from which the "
             f"smoothed curve stays at or above I + {s['fraction']:g} (F - I) ('no gain': F <= I; 'not reached': the "
             "curve ends below that level). "
             "sigma: sample std over seeds of the terminal returns. Greedy evaluation: each seed's final policy, "
             f"{s['eval_episodes']} episode(s), mean ± sample std over seeds. Paper (its own reward scale): "
             f"{PAPER['episodes_to_95']} episodes, sigma {PAPER['terminal_std']}.", "",
             f"| agent | seeds | episodes to {q} (seed-mean curve) | per seed | initial I | terminal F ± sigma | "
             "greedy return | greedy makespan [s] | greedy energy [J] | violations (train / eval) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for agent, a in s["agents"].items():
        ev = a["eval"]

        def m(k: str, nd: int = 3) -> str:
            return f"{_f(ev[k]['mean'], nd)} ± {_f(ev[k]['std'], nd)}" if k in ev else "-"

        per_seed = ", ".join(_e(e, i, f) for e, i, f in zip(a["episodes_to_fraction_per_seed"],
                                                              a["initial_return_per_seed"], a["terminal_return_per_seed"]))
        e95 = _e(a["episodes_to_fraction"], a["initial_return"], a["final_return"])
        lines.append(f"| {agent} | {a['n_seeds']} | {e95} | {per_seed} | "
                     f"{_f(a['initial_return'])} | {_f(a['final_return'])} ± {_f(a['terminal_std'], 4)} | {m(RETURN)} | "
                     f"{m('makespan', 2)} | {m('energy', 1)} | {a['train_violations_total']:.0f} / "
                     f"{ev['violations_total']:.0f} |")
    return "\n".join(lines) + "\n"


def _figure(s: dict[str, Any]) -> bytes:
    import matplotlib  # lazy: optional extra [plot]

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: optional extra [plot], after the backend is set

    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for k, (agent, a) in enumerate(s["agents"].items()):
        color = f"C{k}"
        mean, std = np.asarray(a["curve_mean"]), np.asarray(a["curve_std"], dtype=float)
        x = np.arange(1, len(mean) + 1)
        ax.plot(x, mean, color=color, label=f"{agent} ({a['n_seeds']} seeds)")
        if np.isfinite(std).all():
            ax.fill_between(x, mean - std, mean + std, color=color, alpha=0.2, lw=0)
        if a["episodes_to_fraction"] is not None:
            ax.axvline(a["episodes_to_fraction"], color=color, ls="--", lw=1,
                       label=f"{agent}: {100 * s['fraction']:g}% at episode {a['episodes_to_fraction']}")
    ax.set_xlabel("training episode")
    ax.set_ylabel(f"training return (trailing mean of {s['window']})")
    ax.set_title(f"{s['scenario']}, alpha {s['alpha']}: mean ± std over seeds")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png_bytes(fig)


__all__ = ["PRESET", "CurvesConfig", "SummaryParams", "cells", "curve_statistics", "episodes_to_fraction", "run_cell",
           "run_curves", "smooth", "summarise"]
