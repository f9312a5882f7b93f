"""Comparison runs: methods x scenarios x seeds (x one setting axis) as cells, resumable, in local processes.

``cps-lirl compare --methods lirl-ddpg,dispatch,random --scenarios assembly/J10R3,evgrid/default --seeds 3
--episodes 20 --eval-episodes 3 --axis alpha=0.1,0.9 --jobs 2 --out DIR`` (or ``--config FILE.toml``).

A *method* is a learning agent (a name in ``AGENTS``: trained for its episode budget, then its greedy policy
evaluated; ``AGENT+mask`` is that agent with ``mask=true``, so both forms sit side by side) or a named policy
(``POLICIES``: evaluated). A policy of another domain than a scenario's is
skipped there with one logged line. A *cell* is one (method, scenario, setting, seed); its evaluation episodes
use the seeds ``EVAL_SEED + 1000 * seed + i``, the same for every method. The ``random`` policy is a
reference cell on every scenario even when it is not among the methods (the normalised score's 0), and so is
the domain's best-known reference (the 1: assembly ``cpsat-ref`` with a 10 s time limit, evgrid
``session-bound``, the upper bound of every evaluation day, traffic ``max-pressure``;
:data:`~cps_lirl.experiments.compare_tables.REFERENCES`) unless ``references`` is off (``--no-reference``).

The setting axis (``--axis KEY=V1,V2``) is ``alpha`` (the trade-off weight) or an env option; it applies to
the scenarios whose options have that key, the others run without it (one logged line each).

Layout of ``DIR``:

* ``compare.json``: the configuration; ``cells/{cell}.json``: one file per finished cell (written atomically;
  a rerun skips it; a finished cell run with another budget is an error, not silently reused);
* ``runs/{cell}/``: the learners' run directories (a killed learner resumes from its checkpoint);
* ``exports/{cell}/``: the checkable record of the cell's first evaluation episode (``evaluate(..., export=)``:
  assembly schedule, traffic signal states, evgrid charging and feeder logs) with its ``evaluation.json``;
  written before the cell file, so a finished cell has it (the cell file names it under ``export``). The
  export is not part of a cell's identity (what a rerun compares: budget, evaluation episodes, options,
  env options, setting);
* ``results.csv``: tidy, one row per cell, phase and metric (method, scenario, domain, seed, setting, phase,
  metric, value); ``train`` rows are the mean over the final 10 % of the training episodes (at least one),
  except ``violations_per_1k_steps`` (over all of them), ``eval`` rows the mean over the evaluation episodes;
* ``tables.md`` / ``tables.csv``, ``aggregate.json`` / ``aggregate.md``: :mod:`cps_lirl.experiments.compare_tables`;
* ``report.html``: :mod:`cps_lirl.experiments.report`.

Everything after the cells is rebuilt from the cell files alone (:func:`summarise`).
"""

from __future__ import annotations

import json
import logging
import resource
import time
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.errors import ConfigError, UserError, check_alpha
from cps_lirl.experiments.compare_tables import (BOUND, REFERENCE, VIOL_EP_KEY, VIOL_KEY, aggregate, domain_metric,
                                                 reference_of, violation_count, write_aggregate, write_tables)
from cps_lirl.experiments.presets import Cell, Preset, run_grid
from cps_lirl.experiments.ray_backend import check_backend
from cps_lirl.experiments.report import write_report
from cps_lirl.experiments.run import EvalResult, RunConfig, build_env, evaluate, train
from cps_lirl.experiments.rundir import iter_rows
from cps_lirl.io import atomic_write_csv, atomic_write_json
from cps_lirl.registry import AGENTS, POLICIES, SCENARIOS

log = logging.getLogger(__name__)

#: first evaluation seed; a cell of seed s evaluates on EVAL_SEED + 1000 s + i
EVAL_SEED = 10_000

#: a method ``AGENT+mask`` is the agent with ``mask=true`` (the masked form, named so in every table)
MASK_SUFFIX = "+mask"


def agent_of(method: str) -> str:
    """The registered name behind a method: ``pdqn+mask`` -> ``pdqn``; any other name is itself."""
    return method[:-len(MASK_SUFFIX)] if method.endswith(MASK_SUFFIX) else method


def is_learner(method: str) -> bool:
    return agent_of(method) in AGENTS


@dataclass
class MethodConfig:
    """One method of a comparison."""

    name: str
    """Agent or policy name."""
    episodes: int | None = None
    """Learners: training episodes (None: the comparison's ``episodes``)."""
    options: dict[str, Any] = field(default_factory=dict)
    """Agent config overrides (``--set``) or policy options (``--policy-opt``)."""
    selection: dict[str, Any] = field(default_factory=dict)
    """Learners: greedy policy selection during training, ``train``'s ``--select-every`` / ``--select-episodes`` /
    ``--select-initial`` as ``{every = N, episodes = K, initial = true}`` (empty: off); the cell is evaluated with
    the best selected policy (:class:`~cps_lirl.experiments.run.RunConfig` ``select_every``)."""


@dataclass
class CompareConfig:
    """One comparison."""

    methods: list[MethodConfig]
    """The methods, in order."""
    scenarios: list[str]
    """Scenario names or scenario files, any domain."""
    seeds: int = 3
    """Seeds 0 .. seeds-1 of every cell."""
    episodes: int = 20
    """Training episodes of a learner without its own budget."""
    eval_episodes: int = 3
    """Evaluation episodes of every cell."""
    axis: tuple[str, list[Any]] | None = None
    """The setting axis: (``alpha`` or an env option, its values); None: one setting."""
    env_options: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Env options per scenario name; the key ``*`` applies to every scenario."""
    eval_env_options: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Env options of the evaluation episodes only, over ``env_options`` (same keys): e.g. learners trained on
    15-minute windows of a demand (``horizon = 900``, ``start_window``) and every method evaluated over its whole
    hour (``horizon = 3600``, ``start_window = 0``)."""
    jobs: int = 1
    """Cells run at once, each in its own process."""
    torch_threads: int = 1
    """torch threads of each learner cell."""
    checkpoint_every: int = 10
    """Learners: episodes between checkpoints (what a killed cell resumes from)."""
    backend: str = "local"
    """Where the cells run: ``local`` (this process, or ``jobs`` local processes) or ``ray`` (Ray tasks:
    :mod:`cps_lirl.experiments.ray_backend`)."""
    address: str | None = None
    """``ray``: the cluster, ``auto`` / ``HOST:PORT`` / ``ray://HOST:PORT``; None: a local Ray instance of
    ``jobs`` CPUs."""
    references: bool = True
    """Run each domain's best-known reference as the normalised score's 1 (False: the best method measured)."""

    def method(self, name: str) -> MethodConfig:
        return next(m for m in self.methods if m.name == name)

    def budget(self, name: str) -> int | None:
        if not is_learner(name):
            return None
        m = self.method(name)
        return int(self.episodes if m.episodes is None else m.episodes)

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "axis": None if self.axis is None else [self.axis[0], list(self.axis[1])]}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "CompareConfig":
        d = dict(d)
        d["methods"] = [MethodConfig(**m) for m in d["methods"]]
        d["axis"] = None if d.get("axis") is None else (d["axis"][0], list(d["axis"][1]))
        return cls(**d)


# ------------------------------------------------------------------------------------------------
# configuration: TOML file, flags, validation (in one place)
# ------------------------------------------------------------------------------------------------
def parse_axis(text: str) -> tuple[str, list[Any]]:
    """``alpha=0.1,0.5,0.9`` -> ``("alpha", [0.1, 0.5, 0.9])`` (each value read as JSON where it parses)."""
    key, eq, vals = text.partition("=")
    values = [v.strip() for v in vals.split(",") if v.strip()]
    if not eq or not key.strip() or not values:
        raise UserError(f"--axis {text!r}: expected KEY=V1,V2,... (alpha or an env option)")
    out = []
    for v in values:
        try:
            out.append(json.loads(v))
        except json.JSONDecodeError:
            out.append(v)
    return key.strip(), out


def load_toml(path: str | Path) -> dict[str, Any]:
    """A comparison file::

        scenarios = ["assembly/J10R3", "evgrid/default"]
        seeds = 3
        episodes = 20          # default budget of the learners
        eval_episodes = 3
        jobs = 2
        backend = "ray"        # optional: the cells as Ray tasks
        address = "auto"       # optional: the Ray cluster (none: a local instance of `jobs` CPUs)
        axis = {alpha = [0.1, 0.9]}
        [env_options."evgrid/default"]
        horizon = 24
        [eval_env_options."*"]   # optional: the evaluation episodes' options, over env_options
        horizon = 48
        [methods.lirl-ddpg]
        episodes = 50
        options = {lr_actor = 1e-3}
        [methods.dispatch]
        [methods.random]

    Returns the keyword arguments of :class:`CompareConfig` (methods as :class:`MethodConfig`).
    """
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except OSError as e:
        raise UserError(f"--config {p}: cannot read ({e.strerror or e})") from None
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"--config {p}: not valid TOML ({e})") from None
    known = {"methods", "scenarios", "seeds", "episodes", "eval_episodes", "axis", "env_options", "eval_env_options",
             "jobs", "torch_threads", "checkpoint_every", "backend", "address", "references"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ConfigError(f"compare file {p}", unknown[0], "is not a key", sorted(known))
    out = dict(data)
    if "methods" in data:
        ms = data["methods"]
        if not isinstance(ms, dict):
            raise ConfigError(f"compare file {p}", "methods", "is not a table of [methods.NAME]", "tables")
        methods = []
        for name, spec in ms.items():
            spec = dict(spec or {})
            keys = ["episodes", "options", "selection"]
            bad = sorted(set(spec) - set(keys))
            if bad:
                raise ConfigError(f"compare file {p}", f"methods.{name}.{bad[0]}", "is not a key", keys)
            methods.append(MethodConfig(name, spec.get("episodes"), dict(spec.get("options") or {}),
                                        dict(spec.get("selection") or {})))
        out["methods"] = methods
    if "axis" in data:
        ax = data["axis"]
        if not isinstance(ax, dict) or len(ax) != 1 or not isinstance(next(iter(ax.values())), list):
            raise ConfigError(f"compare file {p}", "axis", f"is {ax!r}", "one KEY = [values]")
        key = next(iter(ax))
        out["axis"] = (key, list(ax[key]))
    return out


def _positive(where: str, name: str, v: Any) -> None:
    if not isinstance(v, int) or isinstance(v, bool) or v < 1:
        raise ConfigError(where, name, f"is {v!r}", "a positive integer")


def _has_option(scenario: str, key: str) -> bool:
    cls = SCENARIOS.options_class(scenario)
    return cls is not None and key in cls.__dataclass_fields__


#: a learner's ``selection`` keys and their types (``every`` >= 1 episodes, ``episodes`` >= 1, ``initial``)
SELECTION_KEYS = {"every": int, "episodes": int, "initial": bool}


def _check_selection(where: str, m: MethodConfig) -> None:
    for key, value in m.selection.items():
        if key not in SELECTION_KEYS:
            raise ConfigError(where, f"methods.{m.name}.selection.{key}", "is not a key", list(SELECTION_KEYS))
        kind = SELECTION_KEYS[key]
        if kind is bool:
            if not isinstance(value, bool):
                raise ConfigError(where, f"methods.{m.name}.selection.{key}", f"is {value!r}", ["true", "false"])
        else:
            _positive(where, f"methods.{m.name}.selection.{key}", value)
    if m.selection and "every" not in m.selection:
        raise ConfigError(where, f"methods.{m.name}.selection", f"is {m.selection!r} without every",
                          "every = N (episodes between selections), with episodes and initial optional")


def validate(cfg: CompareConfig) -> None:
    """Every name, budget, option and axis value checked before anything is built or written (one-line errors)."""
    where = "compare"
    if not cfg.methods:
        raise ConfigError(where, "methods", "is empty", AGENTS.names() + POLICIES.names())
    if not cfg.scenarios:
        raise ConfigError(where, "scenarios", "is empty", SCENARIOS.names())
    names = [m.name for m in cfg.methods]
    if len(set(names)) != len(names):
        raise ConfigError(where, "methods", f"names a method twice ({names})", "distinct names")
    if len(set(cfg.scenarios)) != len(cfg.scenarios):
        raise ConfigError(where, "scenarios", f"names a scenario twice ({cfg.scenarios})", "distinct names")
    for name in ("seeds", "episodes", "eval_episodes", "jobs", "torch_threads", "checkpoint_every"):
        _positive(where, name, getattr(cfg, name))
    check_backend(where, cfg.backend, cfg.address)
    for m in cfg.methods:
        if is_learner(m.name):
            if m.episodes is not None:
                _positive(where, f"methods.{m.name}.episodes", m.episodes)
            agent = agent_of(m.name)
            if agent != m.name:
                masked = [a for a in AGENTS.names()
                          if "mask" in getattr(AGENTS.options_class(a), "__dataclass_fields__", {})]
                if agent not in masked:
                    raise ConfigError(where, "methods", f"has {m.name!r} ({agent} has no mask option)",
                                      [a + MASK_SUFFIX for a in masked])
                m.options = {**m.options, "mask": True}
            m.options = AGENTS.parse(agent, m.options)
            _check_selection(where, m)
        elif m.name in POLICIES:
            if m.selection:
                raise ConfigError(where, f"methods.{m.name}.selection", "is set for a policy (it does not learn)",
                                  "no selection for policies")
            if m.episodes is not None:
                raise ConfigError(where, f"methods.{m.name}.episodes", "is set for a policy (it does not learn)",
                                  "no episodes for policies")
            m.options = POLICIES.parse(m.name, m.options)
        else:
            raise ConfigError(where, "methods", f"has {m.name!r}", AGENTS.names() + POLICIES.names())
    for s in cfg.scenarios:
        SCENARIOS.entry(s)
    for table in ("env_options", "eval_env_options"):
        for key in getattr(cfg, table):
            if key != "*" and key not in cfg.scenarios:
                raise ConfigError(where, table, f"names {key!r}, not among the scenarios", cfg.scenarios + ["*"])
    for s in cfg.scenarios:
        SCENARIOS.parse(s, env_options_of(cfg, s))
        SCENARIOS.parse(s, eval_env_options_of(cfg, s))
    if cfg.axis is not None:
        key, values = cfg.axis
        if not values or len(set(map(repr, values))) != len(values):
            raise ConfigError(where, "axis", f"{key} has values {values}", "distinct values, at least one")
        fits = [s for s in cfg.scenarios if _has_option(s, key)]
        if not fits:
            allowed = sorted({k for s in cfg.scenarios for k in (SCENARIOS.options_class(s) or object).__dict__
                              .get("__dataclass_fields__", {})} - {"scenario"})
            raise ConfigError(where, "axis", f"is {key!r}, an option of none of the scenarios", allowed)
        for s in fits:
            if key in eval_env_options_of(cfg, s):
                raise ConfigError(where, "axis", f"is {key!r}, also set as an env option of {s}", "one or the other")
            for v in values:
                if key == "alpha":
                    check_alpha(v, where)
                else:
                    SCENARIOS.parse(s, {key: v})


def _of_scenario(table: dict[str, dict[str, Any]], scenario: str) -> dict[str, Any]:
    """A per-scenario options table's options for ``scenario``: the ``*`` entry, then the scenario's own."""
    return {**table.get("*", {}), **table.get(scenario, {})}


def env_options_of(cfg: CompareConfig, scenario: str) -> dict[str, Any]:
    """The scenario's env options (training, and evaluation unless ``eval_env_options`` overrides them)."""
    return _of_scenario(cfg.env_options, scenario)


def eval_overrides_of(cfg: CompareConfig, scenario: str) -> dict[str, Any]:
    """What ``eval_env_options`` changes for the scenario's evaluation episodes."""
    return _of_scenario(cfg.eval_env_options, scenario)


def eval_env_options_of(cfg: CompareConfig, scenario: str) -> dict[str, Any]:
    """The env options of the scenario's evaluation episodes: its env options, then the evaluation overrides."""
    return {**env_options_of(cfg, scenario), **eval_overrides_of(cfg, scenario)}


# ------------------------------------------------------------------------------------------------
# cells
# ------------------------------------------------------------------------------------------------
def _tag(text: Any) -> str:
    s = "".join(ch if ch.isalnum() or ch in "-_.=" else "-" for ch in str(text))
    return s.lstrip("-.") or "x"


def scenario_tag(scenario: str) -> str:
    return _tag(Path(scenario).stem if scenario.endswith(".json") else scenario.replace("/", "-"))


def setting_label(key: str | None, value: Any) -> str:
    """``alpha=0.1``; ``""`` where the cell has no setting."""
    return "" if key is None else f"{key}={value}"


def cell_name(method: str, scenario: str, key: str | None, value: Any, seed: int) -> str:
    setting = _tag(setting_label(key, value)) if key is not None else "default"
    return f"{scenario_tag(scenario)}__{setting}__{method}__s{seed}"


def domain_of(scenario: str) -> str:
    return SCENARIOS.entry(scenario).domain


def applies(method: str, scenario: str) -> bool:
    """A learner and a policy without a domain apply everywhere; a domain's policy only to its domain."""
    if is_learner(method):
        return True
    d = POLICIES.entry(method).domain
    return not d or d == domain_of(scenario)


def reference_cells(cfg: CompareConfig, scenario: str) -> list[str]:
    """The reference methods the comparison adds on ``scenario`` (not among its methods): ``random`` (the 0) and,
    with ``references`` on, the domain's best-known reference (the 1, :data:`compare_tables.REFERENCES`)."""
    if not isinstance(cfg.references, bool):
        raise ConfigError("compare", "references", f"is {cfg.references!r}", ["true", "false"])
    names = [m.name for m in cfg.methods]
    ref = reference_of(domain_of(scenario)) if cfg.references else None
    return [m for m in (REFERENCE, ref.name if ref else None) if m is not None and m not in names]


def reference_options(method: str, scenario: str) -> dict[str, Any]:
    """The options of a reference cell the comparison adds (``cpsat-ref``'s time limit, the bound's limits)."""
    ref = reference_of(domain_of(scenario))
    return dict(ref.options) if ref is not None and ref.name == method else {}


def plan(cfg: CompareConfig, quiet: bool = False) -> list[tuple[str, str, str | None, Any, int]]:
    """Every cell ``(method, scenario, setting key, setting value, seed)``, the reference cells after the methods
    (:func:`reference_cells`); skips and added references logged once each."""
    cells = []
    methods = [m.name for m in cfg.methods]
    if not quiet:
        if REFERENCE not in methods:
            log.info("compare: %r is not among the methods; run as the reference (score 0) on every scenario", REFERENCE)
        added = {m: reference_options(m, s) for s in cfg.scenarios for m in reference_cells(cfg, s) if m != REFERENCE}
        if added:
            log.info("compare: best-known references (score 1) run as reference cells: %s",
                     ", ".join(f"{m} {o}" if o else m for m, o in added.items()))
        if not cfg.references:
            log.info("compare: references off: 1 = the best method measured in this comparison on each task")
    for s in cfg.scenarios:
        settings: list[tuple[str | None, Any]] = [(None, None)]
        if cfg.axis is not None:
            if _has_option(s, cfg.axis[0]):
                settings = [(cfg.axis[0], v) for v in cfg.axis[1]]
            elif not quiet:
                log.info("compare: axis %r does not apply to %s (%s); run once without it", cfg.axis[0], s, domain_of(s))
        for m in methods + reference_cells(cfg, s):
            if m in methods and not applies(m, s):
                if not quiet:
                    log.info("compare: skip %s on %s (a policy of the %s domain; the scenario is %s)", m, s,
                             POLICIES.entry(m).domain, domain_of(s))
                continue
            cells.extend((m, s, k, v, seed) for k, v in settings for seed in range(cfg.seeds))
    return cells


def bound_evaluation(scenario: str, episodes: int, seed: int, env_options: dict[str, Any],
                     export: Path | None = None, rounds: int = 300, time_limit: float = 60.0) -> EvalResult:
    """The ``session-bound`` reference cell: per evaluation episode ``i`` the env is reset with ``seed + i`` (the
    day every method's cell of this seed is evaluated on) and its revenue is the session (Dantzig-Wolfe) upper
    bound of that day (:func:`cps_lirl.domains.evgrid.bounds.session_bound`: no MILP, column generation for at
    most ``rounds`` rounds or ``time_limit`` s, valid wherever it stops); no controller runs, so no violations."""
    from cps_lirl.domains.evgrid.bounds import session_bound  # lazy: evgrid only

    env = build_env(scenario, None, **env_options)
    rows = []
    for i in range(episodes):
        env.reset(seed=seed + i)
        raw = env.unwrapped if hasattr(env, "unwrapped") else env
        # the per-charger view's day is its central env's, reset with the same seed
        sb = session_bound(getattr(raw, "central", raw), rounds=rounds, time_limit=time_limit)
        rows.append({"revenue": sb.bound, "bound/master": sb.master, "bound/converged": float(sb.converged),
                     "bound/rounds": float(sb.rounds), "bound/columns": float(sb.columns),
                     "bound/solve_s": sb.solve_s, "steps": 0.0, "violations": 0.0})
    res = EvalResult(scenario, scenario, BOUND, rows, [], {"seed": int(seed), "episodes": int(episodes), "alpha": None,
                                                         "env_options": env_options})
    if export is not None:
        atomic_write_json(Path(export) / "evaluation.json", res.summary())
    return res


def _identity(cfg: CompareConfig, method: str, scenario: str, key: str | None, value: Any) -> dict[str, Any]:
    """What a finished cell must match to be reused."""
    names = [m.name for m in cfg.methods]
    opts = cfg.method(method).options if method in names else reference_options(method, scenario)
    ident = {"episodes": cfg.budget(method), "eval_episodes": cfg.eval_episodes, "options": opts,
             "env_options": env_options_of(cfg, scenario), "setting": setting_label(key, value)}
    overrides = eval_overrides_of(cfg, scenario)
    if overrides:  # only where set, so the cells of comparisons without them keep their identity
        ident["eval_env_options"] = overrides
    if method in names and cfg.method(method).selection:  # the same
        ident["selection"] = dict(cfg.method(method).selection)
    return ident


def _numeric_means(rows: list[dict[str, Any]]) -> dict[str, float]:
    keys: list[str] = []
    for r in rows:
        keys.extend(k for k in r if k not in keys)
    out = {}
    for k in keys:
        vals = []
        for r in rows:
            try:
                vals.append(float(r[k]))
            except (KeyError, TypeError, ValueError):
                pass
        if vals and len(vals) == len(rows) and k != "episode":
            out[k] = float(np.mean(vals))
    return out


def _violation_rate(rows: list[dict[str, Any]]) -> float:
    """Violations per 1,000 env steps: the env's ``steps`` where it counts them, else the loop's steps."""
    steps = sum(float(r["steps"] if r.get("steps") not in (None, "") else r["charts/length"]) for r in rows)
    viol = sum(violation_count(r) for r in rows)
    return 1000.0 * viol / steps if steps > 0 else float("nan")


def train_metrics(run_dir: Path) -> dict[str, float]:
    """Mean of the final 10 % of the training episodes (at least one); violations per 1k steps and per episode
    over all of them."""
    rows = list(iter_rows(run_dir / "episodes.csv"))
    tail = rows[-max(1, len(rows) // 10):]
    return {**_numeric_means(tail), VIOL_KEY: _violation_rate(rows),
            VIOL_EP_KEY: float(np.mean([violation_count(r) for r in rows])),
            "episodes": float(len(rows))}


def cpu_seconds() -> float:
    """User + system CPU seconds of this process and of its children that have ended (a learner's env processes,
    SUMO run in-process through libsumo is in the first): a cell's cost that does not depend on the machine's load."""
    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def run_cell(out: Path, cfg: CompareConfig, method: str, scenario: str, key: str | None, value: Any,
             seed: int) -> dict[str, Any]:
    name = cell_name(method, scenario, key, value, seed)
    t0, c0 = time.perf_counter(), cpu_seconds()
    env_opts = env_options_of(cfg, scenario)
    eval_over = eval_overrides_of(cfg, scenario)
    alpha = None
    if key == "alpha":
        alpha = float(value)
    elif key is not None:
        env_opts[key] = value
    eval_opts = {**env_opts, **eval_over}
    eval_seed = EVAL_SEED + 1000 * seed
    export = out / "exports" / name  # the first evaluation episode's record, written before the cell file
    train_m: dict[str, float] | None = None
    run_rel = None
    if is_learner(method):
        sel = cfg.method(method).selection
        rc = RunConfig(scenario=scenario, agent=agent_of(method), episodes=cfg.budget(method), seed=seed, alpha=alpha,
                       env_options=env_opts, agent_options=dict(cfg.method(method).options),
                       checkpoint_every=cfg.checkpoint_every, torch_threads=cfg.torch_threads,
                       select_every=int(sel.get("every", 0)), select_episodes=int(sel.get("episodes", 1)),
                       select_initial=bool(sel.get("initial", False)))
        run_dir = train(rc, out=out / "runs" / name, resume=True, progress=False)
        res = evaluate(str(run_dir), episodes=cfg.eval_episodes, seed=eval_seed, export=export, env_options=eval_over)
        train_m = train_metrics(run_dir)
        run_rel = str(run_dir.relative_to(out))
    elif method == BOUND:
        res = bound_evaluation(scenario, cfg.eval_episodes, eval_seed, eval_opts, export,
                               **reference_options(method, scenario))
    else:
        names = [m.name for m in cfg.methods]
        popts = cfg.method(method).options if method in names else reference_options(method, scenario)
        res = evaluate(scenario, policy=method, episodes=cfg.eval_episodes, seed=eval_seed, alpha=alpha,
                       env_options=eval_opts, policy_options=dict(popts), export=export)
    eval_m = {**res.summary()["mean"], VIOL_KEY: _violation_rate(res.episodes)}
    row = {"method": method, "scenario": scenario, "domain": domain_of(scenario), "seed": seed,
           "setting": setting_label(key, value), "kind": "learner" if is_learner(method) else "bound" if method == BOUND
           else "policy",
           "reference": method in reference_cells(cfg, scenario),
           "run": run_rel,
           "export": str(export.relative_to(out)), "eval_seed": eval_seed,
           "wall_s": time.perf_counter() - t0, "cpu_s": cpu_seconds() - c0, "train": train_m, "eval": eval_m}
    return row  # the runner adds the cell's identity and writes it as cells/{name}.json (presets.run_grid)


def _describe(row: dict[str, Any]) -> str:
    metric, _ = domain_metric(row["domain"])
    return (f"{row['method']} on {row['scenario']}{' ' + row['setting'] if row['setting'] else ''} seed {row['seed']}: "
            f"{metric} {row['eval'].get(metric, float('nan')):.4g}, violations/1k steps {row['eval'][VIOL_KEY]:.3g} "
            f"({row['wall_s']:.0f} s)")


#: compare's own grid as a preset of the one cell runner (:mod:`cps_lirl.experiments.presets`)
PRESET = Preset("compare", "compare", "compare.json", run_cell, CompareConfig.to_dict, CompareConfig.from_dict,
                _describe)


def grid_cells(cfg: CompareConfig, quiet: bool = False) -> list[Cell]:
    """:func:`plan`'s cells as the runner's cells (their file ``cells/{cell_name}.json``, their identity)."""
    return [Cell(cell_name(*c), c, _identity(cfg, *c[:4])) for c in plan(cfg, quiet)]


def run_compare(cfg: CompareConfig, out: str | Path, progress: bool = True) -> dict[str, Path]:
    """Run every missing cell (the runner of :mod:`cps_lirl.experiments.presets`: a rerun skips finished cells,
    a finished cell of other settings is a one-line error), then write results, tables, aggregate and report."""
    validate(cfg)
    run_grid(PRESET, cfg, out, grid_cells(cfg), cfg.jobs, progress, cfg.backend, cfg.address)
    return summarise(out)


# ------------------------------------------------------------------------------------------------
# results, from the cell files alone
# ------------------------------------------------------------------------------------------------
def load_cells(out: Path) -> list[dict[str, Any]]:
    return [json.loads(p.read_text()) for p in sorted((out / "cells").glob("*.json"))]


RESULT_COLUMNS = ("method", "scenario", "domain", "seed", "setting", "phase", "metric", "value")


def tidy_rows(cells: list[dict[str, Any]]) -> list[tuple]:
    rows = []
    for c in cells:
        for phase in ("train", "eval"):
            for metric, value in sorted((c.get(phase) or {}).items()):
                rows.append((c["method"], c["scenario"], c["domain"], c["seed"], c["setting"], phase, metric, value))
    return rows


def plan_summary(out: Path) -> dict[str, Any]:
    """What the report's header states of ``out/compare.json``: the methods ``(name, budget, options)``, the
    scenarios ``(name, domain, env options)``, seeds, evaluation episodes and seed, the axis and the planned
    cells ``(method, scenario, setting, seed)``; ``{"why": ...}`` where it cannot be read."""
    try:
        cfg = CompareConfig.from_dict(json.loads((out / "compare.json").read_text()))
        planned = plan(cfg, quiet=True)
    except (OSError, ValueError, TypeError, KeyError) as e:  # UserError is a ValueError
        return {"why": f"compare.json not readable ({e})"}
    return {"methods": [(m.name, cfg.budget(m.name), m.options) for m in cfg.methods],
            "scenarios": [(s, domain_of(s), env_options_of(cfg, s), eval_overrides_of(cfg, s)) for s in cfg.scenarios],
            "seeds": cfg.seeds, "eval_episodes": cfg.eval_episodes, "eval_seed": EVAL_SEED, "axis": cfg.axis,
            "planned": [(m, s, setting_label(k, v), seed) for m, s, k, v, seed in planned]}


def summarise(out: str | Path, references: bool | None = None) -> dict[str, Path]:
    """``results.csv``, the tables, the aggregate and ``report.html`` from the cell files; their paths.
    ``references``: whether the reference cells give the normalised score's 1 (None: as ``compare.json`` says)."""
    out = Path(out)
    cells = load_cells(out)
    if not cells:
        raise ConfigError("compare", "out", f"{out} has no finished cells", "a comparison directory")
    if references is None:
        saved = json.loads((out / "compare.json").read_text()) if (out / "compare.json").is_file() else {}
        references = bool(saved.get("references", True))
    agg = aggregate(cells, references=references)
    paths = {"results": atomic_write_csv(out / "results.csv", RESULT_COLUMNS, tidy_rows(cells))}
    paths.update(write_tables(out, cells))
    paths.update(write_aggregate(out, agg))
    paths["report"] = write_report(out, cells, agg, plan_summary(out))
    return paths


__all__ = ["CompareConfig", "MethodConfig", "cell_name", "load_toml", "parse_axis", "plan", "run_cell",
           "run_compare", "summarise", "validate"]
