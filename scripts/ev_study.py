"""Issue 20's EV revenue study in one command: every controller on evgrid/default and on the analyst's station.

    python scripts/ev_study.py --out ev-study/     # ~1,400 CPU s: about 12 min on 2 idle cores (docs/evgrid.md)

Steps, all resumable (a rerun skips what is done):

1. the analyst's station (``scripts/make_user_station.py``, seed :data:`STATION_SEED`: 4 x 11 kW / 16 A AC on one
   cable, 2 x 75 kW DC on another, 160 kVA shared with an office) into ``DIR/station/user-office-160kva.json`` and
   its one recorded day ``DIR/station/day.csv`` (40 sessions);
2. ``cps-lirl compare``'s runner (:func:`cps_lirl.experiments.compare.run_compare`) on both stations with
   :func:`study_config`: the controllers ``edf``, ``llf``, ``offline-plan``, ``zero-latent``, ``random``, the learners
   ``lirl-ppo`` and ``lirl-ddpg`` at their default settings (:data:`EPISODES`: lirl-ppo ``cps-lirl train``'s default
   200 training days, lirl-ddpg 50, its updates cost more per step), :data:`SEEDS` seeds, :data:`EVAL_EPISODES`
   evaluation days per seed, and compare's ``session-bound`` reference cell (the session upper bound of every
   evaluation day). Every cell of seed ``s`` is evaluated on the days drawn with
   ``EVAL_SEED + 1000 s + i`` (compare's held-out days; training draws its days from the training seed). The
   analyst's station is trained and evaluated on days drawn by *its own session sampler* (the station file's
   ``arrivals`` block): replayed with ``sessions=day.csv`` every episode would be the same recorded day (a one-day
   file starts over after its last day), so it would be the training day too. Output: compare's ``DIR/tables.md``
   (per method revenue, delivered kWh, unsatisfied cars, peak kVA, violations per 1k steps and per episode, mean
   and 95 % t interval over seeds), ``results.csv``, ``report.html``;
3. ``DIR/days.md`` / ``days.csv``: per station and evaluation day, read from the cells' exports
   (``exports/{cell}/evaluation.json``, every episode's row; nothing is re-solved): ``offline-plan``'s status,
   replayed revenue, LP bound, session bound and gap (``(bound - plan) / bound`` with bound the lower of the two),
   the ``session-bound`` cell's bound, and EDF's, the default latent's and each learner's revenue with its share of
   the session bound; then per station and method ``sum of revenue / sum of session bound`` over the days and
   whether it is within 5 % (``>= 0.95``);
4. ``DIR/analyst-day.md`` / ``.csv``: the analyst's own recorded day (``sessions=day.csv``, held out from every
   learner, which trained on sampled days) with each controller, each learner's trained run of every seed and the
   session bound of that day.

``DIR/study.md`` puts compare's evgrid table, the per-day table and the analyst's day together.
``--horizon 24`` (and ``--seeds 1 --episodes 1 --eval-episodes 1``) is a smoke-sized study.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import logging
import math
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # run as a file from a clone: the package beside it
    sys.path.insert(0, str(ROOT))

from cps_lirl.experiments.compare import (EVAL_SEED, CompareConfig, MethodConfig,  # noqa: E402
                                          bound_evaluation, cell_name, is_learner, load_cells, plan, run_compare,
                                          validate)
from cps_lirl.experiments.compare_tables import BOUND  # noqa: E402
from cps_lirl.experiments.run import evaluate  # noqa: E402
from cps_lirl.io import atomic_write_csv, atomic_write_json, atomic_write_text  # noqa: E402

log = logging.getLogger("ev_study")

#: the seed of the analyst's recorded day (``make_user_station.py --seed``)
STATION_SEED = 0
#: the shipped station beside the analyst's
DEFAULT_STATION = "evgrid/default"
#: the file name of the generated station (its stem names its cells)
STATION_FILE = "user-office-160kva.json"
#: the controllers (``cps-lirl policies``) and the learners, all at their default settings
POLICIES = ("edf", "llf", "offline-plan", "zero-latent", "random")
LEARNERS = ("lirl-ppo", "lirl-ddpg")
#: the budget: seeds of every cell, training episodes (whole days) of each learner, evaluation days per seed
SEEDS = 3
EPISODES = {"lirl-ppo": 200, "lirl-ddpg": 50}
EVAL_EPISODES = 3
#: within this share of the session bound counts as "within 5 %" (issue 20's Done means)
TARGET = 0.95


def _make_user_station() -> Any:
    spec = importlib.util.spec_from_file_location("make_user_station", ROOT / "scripts" / "make_user_station.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def make_station(out: Path, seed: int = STATION_SEED) -> tuple[Path, Path]:
    """The analyst's station and its recorded day under ``out/station/`` (written atomically; the same files for
    the same seed, so a rerun leaves them as they were)."""
    mus = _make_user_station()
    st, rows = mus.user_case(seed)
    d = out / "station"
    d.mkdir(parents=True, exist_ok=True)
    station = atomic_write_text(d / STATION_FILE, json.dumps(st, indent=1) + "\n")
    cols = mus.SESSION_COLUMNS
    day = atomic_write_csv(d / "day.csv", cols, [[r[c] for c in cols] for r in rows])
    return station, day


def study_config(station: str | Path, seeds: int = SEEDS, episodes: int | None = None,
                 eval_episodes: int = EVAL_EPISODES, jobs: int = 2, horizon: int | None = None,
                 methods: list[str] | None = None, scenarios: list[str] | None = None,
                 env_options: dict[str, Any] | None = None) -> CompareConfig:
    """The study's comparison (validated): both stations, every controller and learner at default settings.
    ``episodes``: every learner's training days (None: :data:`EPISODES`); ``horizon``: steps of every day (None:
    the whole day, 288 five-minute steps); ``methods`` / ``scenarios``: a
    subset (None: all); ``env_options``: further env options of both stations (the smoke test's ``arrival_scale``)."""
    names = list(methods) if methods is not None else [*POLICIES, *LEARNERS]
    unknown = [m for m in names if m not in POLICIES + LEARNERS]
    if unknown:
        raise SystemExit(f"ev_study: --methods has {unknown[0]!r}; allowed: {', '.join(POLICIES + LEARNERS)}")
    all_scenarios = [DEFAULT_STATION, str(station)]
    scen = (all_scenarios if scenarios is None
            else [s for s in all_scenarios if s in scenarios or Path(s).stem in scenarios])
    budget = {m: EPISODES[m] if episodes is None else int(episodes) for m in LEARNERS}
    cfg = CompareConfig(methods=[MethodConfig(m, budget.get(m)) for m in names], scenarios=scen, seeds=seeds,
                        episodes=max(budget.values()),
                        eval_episodes=eval_episodes, jobs=jobs,
                        env_options={"*": {**({"horizon": int(horizon)} if horizon is not None else {}),
                                           **(env_options or {})}})
    validate(cfg)
    return cfg


# ------------------------------------------------------------------------------------------------
# the per-day table, from the cells' exports
# ------------------------------------------------------------------------------------------------
def _episodes(out: Path, cell: dict[str, Any]) -> list[dict[str, Any]]:
    return json.loads((out / cell["export"] / "evaluation.json").read_text())["episodes"]


def day_rows(out: Path, cfg: CompareConfig) -> list[dict[str, Any]]:
    """One row per station and evaluation day: the offline plan's result, bounds and gap, the session-bound cell,
    and every other method's revenue on that day (``nan`` where a cell is missing)."""
    cells = {(c["method"], c["scenario"], c["seed"]): c for c in load_cells(out)}
    methods = [m.name for m in cfg.methods] + [BOUND]
    rows = []
    for s in cfg.scenarios:
        for seed in range(cfg.seeds):
            eps = {m: _episodes(out, cells[(m, s, seed)]) for m in methods if (m, s, seed) in cells}
            for i in range(cfg.eval_episodes):
                r: dict[str, Any] = {"scenario": s, "seed": seed, "day": EVAL_SEED + 1000 * seed + i}
                off = eps.get("offline-plan", [None] * cfg.eval_episodes)[i] or {}
                r.update({"plan_status": off.get("offline/status", ""),
                          "plan_revenue": off.get("revenue", math.nan),
                          "lp_bound": off.get("offline/lp_bound_revenue", math.nan),
                          "plan_session_bound": off.get("offline/session_bound_revenue", math.nan),
                          "plan_gap": off.get("offline/gap", math.nan),
                          "plan_clock_stops": off.get("offline/clock_stops", math.nan)})
                b = eps.get(BOUND)
                r["session_bound"] = b[i]["revenue"] if b else math.nan
                r["bound_converged"] = bool(b[i]["bound/converged"]) if b else None
                for m in methods:
                    if m not in (BOUND, "offline-plan"):
                        r[m] = eps[m][i]["revenue"] if m in eps else math.nan
                rows.append(r)
    return rows


def shares(rows: list[dict[str, Any]], methods: list[str]) -> list[dict[str, Any]]:
    """Per scenario and method: revenue over the session bound, summed over the days with both and a positive
    bound, per seed and over all seeds; ``within`` = at least :data:`TARGET`."""
    out = []
    for s in dict.fromkeys(r["scenario"] for r in rows):
        rs = [r for r in rows if r["scenario"] == s]
        for m in methods:
            key = "plan_revenue" if m == "offline-plan" else m
            ok = [r for r in rs if not math.isnan(r.get(key, math.nan)) and r["session_bound"] > 0]
            if not ok:  # no day with a positive bound (no car): no share
                continue
            per_seed = {}
            for seed in dict.fromkeys(r["seed"] for r in ok):
                q = [r for r in ok if r["seed"] == seed]
                per_seed[seed] = sum(r[key] for r in q) / sum(r["session_bound"] for r in q)
            share = sum(r[key] for r in ok) / sum(r["session_bound"] for r in ok)
            day_shares = [r[key] / r["session_bound"] for r in ok]
            out.append({"scenario": s, "method": m, "days": len(ok), "share": share, "per_seed": per_seed,
                        "day_min": min(day_shares), "day_max": max(day_shares), "within": share >= TARGET})
    return out


def _f(x: Any, fmt: str = ".2f") -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x, fmt)


def _label(s: str) -> str:
    return Path(s).stem if s.endswith(".json") else s


def days_markdown(rows: list[dict[str, Any]], cfg: CompareConfig, sh: list[dict[str, Any]]) -> str:
    others = [m.name for m in cfg.methods if m.name not in ("offline-plan", "random", "llf")]
    head = (["station", "day", "offline-plan status (clock stops)", "plan revenue", "LP bound", "plan's session bound",
             "gap", "session bound (cell)"] + [f"{m}" + (" (% of bound)" if is_learner(m) else "") for m in others])
    lines = ["# Per evaluation day", "",
             "Revenue per day (the station's currency). `offline-plan`: its replayed revenue, its LP bound, its own "
             "session bound, its gap to the lower of the two and its status (with its MILP solves stopped by the "
             "wall clock, `offline/clock_stops`: where > 0 the plan can differ under another machine load); "
             "`session bound (cell)`: compare's "
             "session-bound reference cell of the same day (what the shares below divide by). A learner's cell of "
             "seed s is its run trained with seed s, evaluated on the days of seed s.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        gap = "-" if math.isnan(r["plan_gap"]) else f"{100 * r['plan_gap']:.2f}%"
        status = f"{r['plan_status']} ({_f(r['plan_clock_stops'], '.0f')})" if r["plan_status"] else "-"
        cells = [_label(r["scenario"]), str(r["day"]), status, _f(r["plan_revenue"]),
                 _f(r["lp_bound"]), _f(r["plan_session_bound"]), gap,
                 _f(r["session_bound"]) + ("" if r["bound_converged"] in (True, None) else " (not converged)")]
        for m in others:
            v = r.get(m, math.nan)
            pct = (f" ({100 * v / r['session_bound']:.1f}%)" if is_learner(m) and not math.isnan(v)
                   and r["session_bound"] > 0 else "")
            cells.append(_f(v) + pct)
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "# Share of the session bound", "",
              f"Sum of a method's revenue over the sum of the session bound, over the days above; per seed; the "
              f"lowest and highest day; within 5 % means a share of at least {TARGET:.2f}.", "",
              "| station | method | days | share | per seed | lowest day | highest day | within 5 % |",
              "|---|---|---|---|---|---|---|---|"]
    for x in sh:
        ps = ", ".join(f"s{k}: {100 * v:.1f}%" for k, v in x["per_seed"].items())
        lines.append(f"| {_label(x['scenario'])} | {x['method']} | {x['days']} | {100 * x['share']:.1f}% | {ps} | "
                     f"{100 * x['day_min']:.1f}% | {100 * x['day_max']:.1f}% | {'yes' if x['within'] else 'no'} |")
    return "\n".join(lines) + "\n"


def write_days(out: Path, cfg: CompareConfig) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    rows = day_rows(out, cfg)
    methods = [m.name for m in cfg.methods if m.name != "random"]
    sh = shares(rows, methods)
    cols = list(rows[0]) if rows else []
    atomic_write_csv(out / "days.csv", cols, [[r[c] for c in cols] for r in rows])
    atomic_write_text(out / "days.md", days_markdown(rows, cfg, sh))
    atomic_write_json(out / "shares.json", sh)
    return rows, sh


# ------------------------------------------------------------------------------------------------
# the analyst's own recorded day, with every controller and every trained run
# ------------------------------------------------------------------------------------------------
ANALYST_KEYS = ("revenue", "energy_delivered_kwh", "unsatisfied_cars", "peak_transformer_kva", "violations")


def analyst_day(out: Path, cfg: CompareConfig, station: Path, day: Path) -> list[dict[str, Any]]:
    """Every controller, every trained learner run (of every seed) and the session bound on ``day`` replayed on
    ``station`` (one episode: the file's one day); written to ``analyst-day.csv`` / ``.md``."""
    opts = {**cfg.env_options.get("*", {}), "sessions": str(day)}
    rows = []
    cells = {(c["method"], c["scenario"], c["seed"]): c for c in load_cells(out)}
    for m in cfg.methods:
        if is_learner(m.name):
            for seed in range(cfg.seeds):
                c = cells.get((m.name, str(station), seed))
                if c is None or not c.get("run"):
                    log.warning("ev_study: no finished cell %s: left out of the analyst's day",
                                cell_name(m.name, str(station), None, None, seed))
                    continue
                res = evaluate(str(out / c["run"]), episodes=1, seed=EVAL_SEED, env_options=opts)
                rows.append({"method": m.name, "seed": seed, **{k: res.episodes[0].get(k) for k in ANALYST_KEYS}})
        else:
            res = evaluate(str(station), policy=m.name, episodes=1, seed=EVAL_SEED, env_options=opts)
            e = res.episodes[0]
            rows.append({"method": m.name, "seed": "", **{k: e.get(k) for k in ANALYST_KEYS},
                         **({"status": e["offline/status"], "gap": e["offline/gap"],
                             "lp_bound": e["offline/lp_bound_revenue"], "clock_stops": e["offline/clock_stops"]}
                            if "offline/status" in e else {})})
    b = bound_evaluation(str(station), 1, EVAL_SEED, opts).episodes[0]
    rows.append({"method": BOUND, "seed": "", "revenue": b["revenue"], "converged": bool(b["bound/converged"])})
    cols = ["method", "seed", *ANALYST_KEYS, "status", "gap", "lp_bound", "clock_stops", "converged"]
    atomic_write_csv(out / "analyst-day.csv", cols, [[r.get(c, "") for c in cols] for r in rows])
    bound = b["revenue"]
    lines = ["# The analyst's recorded day", "",
             f"`{day.name}` (40 sessions, `make_user_station.py --seed {STATION_SEED}`) replayed on `{station.name}`; "
             "no learner trained on it (they trained on the station's sampled days). One episode.", "",
             "| method | seed | revenue | of the session bound | delivered kWh | unsatisfied cars | peak kVA "
             "| violations |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        extra = (f" ({r['status']}, gap {_f(100 * r['gap'])}%, LP bound {_f(r['lp_bound'])}, clock stops "
                 f"{_f(r['clock_stops'], '.0f')})" if "status" in r else "")
        extra += "" if r["method"] != BOUND else (" (converged)" if r["converged"] else " (not converged)")
        share = f"{100 * r['revenue'] / bound:.1f}%" if bound > 0 else "-"
        lines.append(f"| {r['method']}{extra} | {r['seed']} | {_f(r['revenue'])} | {share} | "
                     f"{_f(r.get('energy_delivered_kwh'), '.1f')} | {_f(r.get('unsatisfied_cars'), '.0f')} | "
                     f"{_f(r.get('peak_transformer_kva'), '.1f')} | {_f(r.get('violations'), '.0f')} |")
    atomic_write_text(out / "analyst-day.md", "\n".join(lines) + "\n")
    return rows


def evgrid_tables(out: Path) -> str:
    """compare's tables.md from its evgrid heading on (this study has no other domain)."""
    text = (out / "tables.md").read_text()
    k = text.find("evgrid")
    start = text.rfind("\n#", 0, k)
    return text[start + 1:] if start >= 0 else text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True, help="the study's folder (a rerun resumes it)")
    ap.add_argument("--seeds", type=int, default=SEEDS, help=f"seeds of every cell (default {SEEDS})")
    ap.add_argument("--episodes", type=int, default=None,
                    help="training days of every learner (default: lirl-ppo 200, lirl-ddpg 50)")
    ap.add_argument("--eval-episodes", type=int, default=EVAL_EPISODES,
                    help=f"evaluation days per seed (default {EVAL_EPISODES})")
    ap.add_argument("--jobs", type=int, default=2, help="cells at once, each in its own process (default 2)")
    ap.add_argument("--horizon", type=int, default=None, help="steps of every day (default: the whole day)")
    ap.add_argument("--methods", default=None, help="a comma-separated subset of the methods (default: all)")
    ap.add_argument("--scenarios", default=None,
                    help=f"a comma-separated subset: {DEFAULT_STATION}, {Path(STATION_FILE).stem} (default: both)")
    ap.add_argument("--no-analyst-day", action="store_true", help="leave out the analyst's recorded day")
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s: %(message)s")
    t0 = time.perf_counter()
    station, day = make_station(a.out)
    cfg = study_config(station, a.seeds, a.episodes, a.eval_episodes, a.jobs, a.horizon,
                       a.methods.split(",") if a.methods else None, a.scenarios.split(",") if a.scenarios else None)
    log.info("ev_study: %d cells (%s)", len(plan(cfg, quiet=True)), ", ".join(cfg.scenarios))
    run_compare(cfg, a.out)
    t_cells = time.perf_counter() - t0
    _, sh = write_days(a.out, cfg)
    args = " ".join(argv if argv is not None else sys.argv[1:])
    parts = ["# EV revenue study", "", f"`python scripts/ev_study.py {args}`", "",
             evgrid_tables(a.out), (a.out / "days.md").read_text()]
    if not a.no_analyst_day and str(station) in cfg.scenarios:
        analyst_day(a.out, cfg, station, day)
        parts.append((a.out / "analyst-day.md").read_text())
    wall = time.perf_counter() - t0
    parts.append(f"Wall time of this invocation: {wall:.0f} s (cells {t_cells:.0f} s; a resumed run counts only what "
                 "it ran).\n")
    atomic_write_text(a.out / "study.md", "\n".join(parts))
    for x in sh:
        log.info("ev_study: %s %s: %.1f%% of the session bound over %d days (%s)", _label(x["scenario"]), x["method"],
                 100 * x["share"], x["days"], "within 5%" if x["within"] else "not within 5%")
    log.info("ev_study: %s (%.0f s)", a.out / "study.md", wall)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
