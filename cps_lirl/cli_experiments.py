"""``cps-lirl sweep`` and ``cps-lirl compare``: the experiment commands, their flags and presets.

``compare --preset NAME`` runs a preset with the flags of ``sweep NAME`` (:data:`PRESET_FLAGS`); every
configuration is checked in one place before anything is written (the experiment modules' ``validate``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, Sequence

from cps_lirl.cliargs import _checked_agent_opts, _csv, _kv
from cps_lirl.errors import UserError
from cps_lirl.registry import AGENTS


def _episodes(text: str, flag: str = "--episodes") -> int | dict[str, int]:
    """``--episodes 200`` or ``--episodes 200,J100R5=30`` (a default and per-scale values)."""
    out: dict[str, int] = {}
    try:
        for item in (v.strip() for v in text.split(",") if v.strip()):
            key, eq, val = item.rpartition("=")
            out[key if eq else "*"] = int(val)
    except ValueError:
        raise UserError(f"{flag} {text!r}: expected N or N,SCALE=N,... (integers)") from None
    if not out:
        raise UserError(f"{flag} {text!r}: expected N or N,SCALE=N,... (integers)")
    return out["*"] if list(out) == ["*"] else out


def cmd_sweep(args: argparse.Namespace) -> int:
    from cps_lirl.experiments.sweep import SweepConfig, run_sweep, summarise  # lazy: start-up (torch: +3.5 s)

    methods = _csv(args.methods, str, "--methods")
    agent_options = _kv(args.set, "--set")
    for m in methods:
        if m in AGENTS:
            agent_options = _checked_agent_opts(m, agent_options)
    cfg = SweepConfig(scales=_csv(args.scales, str, "--scales"), alphas=_csv(args.alphas, float, "--alphas"),
                      methods=methods, seeds=args.seeds, episodes=_episodes(args.episodes),
                      time_limit=args.time_limit, agent_options=agent_options, select_every=args.select_every,
                      jobs=args.jobs, torch_threads=args.torch_threads,
                      init_search=_episodes(args.init_search, "--init-search"))
    if args.summarise_only:
        summarise(Path(args.out), cfg)
    else:
        run_sweep(cfg, args.out, progress=not args.no_progress, backend=args.backend,
                  address=args.address)
    print(f"results: {Path(args.out) / 'results.md'}, {Path(args.out) / 'results.csv'}, "
          f"{Path(args.out) / 'objective_vs_alpha.png'}")
    return 0


def cmd_robustness(args: argparse.Namespace) -> int:
    from cps_lirl.experiments.robustness import (  # lazy: start-up (torch: +3.5 s)
        RobustnessConfig, run_robustness, summarise)

    cfg = RobustnessConfig(scale=args.scale, noise=_csv(args.noise, float, "--noise"),
                           breakdown=_csv(args.breakdown, float, "--breakdown"), episodes_train=args.episodes_train,
                           eval_episodes=args.eval_episodes, alpha=args.alpha, agent=args.agent, seeds=args.seeds,
                           agent_options=_checked_agent_opts(args.agent, _kv(args.set, "--set")), jobs=args.jobs)
    if args.summarise_only:
        summarise(Path(args.out))
    else:
        run_robustness(cfg, args.out, progress=not args.no_progress, backend=args.backend,
                       address=args.address)
    print(f"results: {Path(args.out) / 'results.md'}, {Path(args.out) / 'results.csv'}, "
          f"{Path(args.out) / 'distributions.png'}")
    return 0


def cmd_curves(args: argparse.Namespace) -> int:
    from cps_lirl.experiments.curves import (  # lazy: start-up (torch: +3.5 s)
        CurvesConfig, SummaryParams, run_curves, summarise)

    params = SummaryParams(window=args.window, terminal=args.terminal_episodes, fraction=args.fraction)
    out = Path(args.out)
    if args.summarise_only:
        summarise(out, params)
    else:
        cfg = CurvesConfig(scale=args.scale, alpha=args.alpha, agents=_csv(args.agents, str, "--agents"),
                           seeds=args.seeds, episodes=args.episodes, eval_episodes=args.eval_episodes,
                           agent_options=_kv(args.set, "--set"), env_options=_kv(args.env_opt, "--env-opt"),
                           jobs=args.jobs, checkpoint_every=args.checkpoint_every, torch_threads=args.torch_threads)
        run_curves(cfg, out, params, progress=not args.no_progress, backend=args.backend,
                   address=args.address)
    print(f"results: {out / 'summary.md'}, {out / 'summary.json'}, {out / 'curves.csv'}, {out / 'learning_curves.png'}")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    """``cps-lirl compare``: the configuration from ``--config`` and the flags (flags win), checked in one place
    (:func:`cps_lirl.experiments.compare.validate`) before anything is written."""
    from cps_lirl.experiments.compare import (  # lazy: start-up (torch: +3.5 s)
        CompareConfig, MethodConfig, is_learner, load_toml, parse_axis, run_compare, summarise, validate)

    out = Path(args.out)
    if not args.summarise_only:
        kw = load_toml(args.config) if args.config else {}
        if args.methods is not None:
            given = {m.name: m for m in kw.get("methods", [])}
            kw["methods"] = [given.get(n, MethodConfig(n)) for n in _csv(args.methods, str, "--methods")]
        if args.scenarios is not None:
            kw["scenarios"] = list(_csv(args.scenarios, str, "--scenarios"))
        for key in ("methods", "scenarios"):
            if not kw.get(key):
                raise UserError(f"compare: give --{key} (comma-separated) or a --config file that lists {key}")
        for key in ("seeds", "episodes", "eval_episodes", "jobs", "torch_threads", "checkpoint_every", "backend",
                    "address"):
            if getattr(args, key) is not None:
                kw[key] = getattr(args, key)
        if args.no_reference:
            kw["references"] = False
        if args.axis is not None:
            kw["axis"] = parse_axis(args.axis)
        for table, flag in (("env_options", "env_opt"), ("eval_env_options", "eval_env_opt")):
            opts: dict[str, dict[str, Any]] = {k: dict(v) for k, v in kw.get(table, {}).items()}
            for key, val in _kv(getattr(args, flag), "--" + flag.replace("_", "-")).items():
                scenario, _, name = key.rpartition(":")
                opts.setdefault(scenario or "*", {})[name] = val
            kw[table] = opts
        agent_options = _kv(args.set, "--set")
        for m in kw["methods"]:
            if is_learner(m.name):  # an agent or its masked form (AGENT+mask)
                m.options = {**m.options, **agent_options}
        cfg = CompareConfig(**kw)
        validate(cfg)
        paths = run_compare(cfg, out, progress=not args.no_progress)
    else:
        paths = summarise(out, references=False if args.no_reference else None)
    print("results: " + ", ".join(str(p) for p in paths.values()))
    return 0


def _backend_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", default=None, metavar="local|ray",
                   help="where the cells run: local processes (default) or Ray tasks (pip install 'cps-lirl[ray]')")
    p.add_argument("--address", default=None, metavar="auto|HOST:PORT",
                   help="--backend ray: the Ray cluster (default: a local Ray instance of --jobs CPUs)")


def _preset_tail(p: argparse.ArgumentParser, func: Any, what: str) -> None:
    """The flags every preset ends with (its output folder, the summary-only rerun, progress, the backend) and
    the command it runs."""
    p.add_argument("--out", required=True, help=f"{what} directory (rerun to resume)")
    p.add_argument("--summarise-only", action="store_true", help="only rebuild the tables and figure")
    p.add_argument("--no-progress", action="store_true")
    _backend_flags(p)
    p.set_defaults(func=func)


def _alpha_flags(p: argparse.ArgumentParser) -> None:
    """The flags of ``sweep alpha`` / ``compare --preset alpha``."""
    p.add_argument("--scales", default="J10R3,J20R3", help="assembly scenarios, comma-separated")
    p.add_argument("--alphas", default="0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9")
    p.add_argument("--methods", default="lirl-ddpg,energy-opt,time-opt,cpsat-ref", help="agents and policies")
    p.add_argument("--seeds", type=int, default=3, help="seeds per learner (planners: one run)")
    p.add_argument("--episodes", default="100", metavar="N[,SCALE=N...]",
                   help="training episodes per learner cell: one number, or a default and per-scale values "
                        "(e.g. 200,J50R5=60,J100R5=30)")
    p.add_argument("--time-limit", type=float, default=60.0, help="planner time limit [s]")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="agent config override (repeatable)")
    p.add_argument("--select-every", type=int, default=0, metavar="N",
                   help="learners: evaluate the best greedy checkpoint scored every N episodes (0: the final one)")
    p.add_argument("--init-search", default="0", metavar="N[,SCALE=N...]",
                   help="learners: search episodes for a constant-latent start, as --episodes (0: off)")
    p.add_argument("--jobs", type=int, default=1, help="cells run at once, each in its own process")
    p.add_argument("--torch-threads", type=int, default=1, help="torch threads of each learner cell")
    _preset_tail(p, cmd_sweep, "sweep")


def _robustness_flags(p: argparse.ArgumentParser) -> None:
    """The flags of ``sweep robustness`` / ``compare --preset robustness``."""
    p.add_argument("--scale", default="J10R3", help="assembly scenario")
    p.add_argument("--noise", default="0.1,0.3,0.5", help="process-time noise factors (empty: none)")
    p.add_argument("--breakdown", default="0.01,0.03,0.05", help="breakdown probabilities (empty: none)")
    p.add_argument("--episodes-train", type=int, default=100, help="training episodes per policy")
    p.add_argument("--eval-episodes", type=int, default=30, help="evaluation episodes per (level, mode)")
    p.add_argument("--alpha", type=float, default=None)
    p.add_argument("--agent", default="lirl-ddpg")
    p.add_argument("--seeds", type=int, default=1, help="training seeds (each trains every policy)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="agent config override (repeatable)")
    p.add_argument("--jobs", type=int, default=1,
                   help="cells (trainings, then evaluations) run at once, one process each")
    _preset_tail(p, cmd_robustness, "experiment")


def _curves_flags(p: argparse.ArgumentParser) -> None:
    """The flags of ``sweep curves`` / ``compare --preset curves``."""
    p.add_argument("--scale", default="J100R5", help="assembly scenario")
    p.add_argument("--alpha", type=float, default=0.5)
    p.add_argument("--agents", default="lirl-ddpg", help="learning agents, comma-separated")
    p.add_argument("--seeds", type=int, default=10, help="training seeds 0..N-1 per agent")
    p.add_argument("--episodes", type=int, default=100, help="training episodes per run")
    p.add_argument("--eval-episodes", type=int, default=1, help="greedy evaluation episodes of each final policy")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="agent config override (repeatable)")
    p.add_argument("--env-opt", action="append", metavar="KEY=VALUE", help="environment option (repeatable)")
    p.add_argument("--jobs", type=int, default=1, help="runs trained at once, one process each")
    p.add_argument("--checkpoint-every", type=int, default=10)
    p.add_argument("--torch-threads", type=int, default=1, help="CPU threads of torch per process")
    p.add_argument("--window", type=int, default=10, help="trailing smoothing window [episodes] of the curves")
    p.add_argument("--terminal-episodes", type=int, default=10,
                   help="K: the terminal (initial) return is the mean of the last (first) K episodes")
    p.add_argument("--fraction", type=float, default=0.95, help="'episodes to reach FRACTION of the final return'")
    _preset_tail(p, cmd_curves, "experiment")


PRESET_FLAGS = {
    "alpha": ("assembly: methods x scales x alpha (see docs/experiments.md)", _alpha_flags),
    "robustness": ("assembly: LIRL trained clean vs perturbed, evaluated perturbed", _robustness_flags),
    "curves": ("assembly: learning curves over seeds, episodes to 95%% of the final return", _curves_flags),
}


def _preset_argv(argv: Sequence[str]) -> tuple[str, list[str]] | None:
    """``[-v] compare ... --preset NAME ...`` -> (NAME, the other arguments); None for any other command line."""
    i = 0
    while i < len(argv) and argv[i] in ("-v", "--verbose"):
        i += 1
    if i >= len(argv) or argv[i] != "compare":
        return None
    rest = list(argv[:i]) + list(argv[i + 1:])
    for j, a in enumerate(rest):
        if a == "--preset" and j + 1 < len(rest) and rest[j + 1] in PRESET_FLAGS:
            return rest[j + 1], rest[:j] + rest[j + 2:]
        if a.startswith("--preset=") and a.partition("=")[2] in PRESET_FLAGS:
            return a.partition("=")[2], rest[:j] + rest[j + 1:]
    return None


def build_preset_parser(name: str) -> argparse.ArgumentParser:
    """``cps-lirl compare --preset NAME``: the preset's own flags (those of ``cps-lirl sweep NAME``)."""
    help_, add = PRESET_FLAGS[name]
    p = argparse.ArgumentParser(prog=f"cps-lirl compare --preset {name}", description=help_.replace("%%", "%"))
    p.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    add(p)
    return p


def add_experiment_parsers(sub: Any) -> None:
    """The ``sweep`` and ``compare`` sub-commands of the ``cps-lirl`` parser."""
    sw = sub.add_parser("sweep", help="experiments over a grid of settings (resumable; = compare --preset NAME)")
    swsub = sw.add_subparsers(dest="sweep", required=True)
    for name, (help_, add) in PRESET_FLAGS.items():
        add(swsub.add_parser(name, help=help_))

    cp = sub.add_parser("compare", help="methods x scenarios x seeds (x a setting axis): tables, aggregate, HTML report")
    cp.add_argument("--preset", choices=sorted(PRESET_FLAGS), default=None,
                    help="run a preset experiment with its own flags instead (cps-lirl compare --preset NAME --help)")
    cp.add_argument("--config", default=None, metavar="FILE.toml", help="comparison file (the flags override it)")
    cp.add_argument("--methods", default=None, help="agents (trained) and policies, comma-separated")
    cp.add_argument("--scenarios", default=None, help="scenario names or files of any domain, comma-separated")
    cp.add_argument("--seeds", type=int, default=None, help="seeds 0..N-1 per cell (default 3)")
    cp.add_argument("--episodes", type=int, default=None, help="training episodes of each learner (default 20)")
    cp.add_argument("--eval-episodes", type=int, default=None, help="evaluation episodes of each cell (default 3)")
    cp.add_argument("--axis", default=None, metavar="KEY=V1,V2", help="setting axis: alpha or an env option")
    cp.add_argument("--set", action="append", metavar="KEY=VALUE", help="config override of every learner (repeatable)")
    cp.add_argument("--env-opt", action="append", metavar="[SCENARIO:]KEY=VALUE",
                    help="env option of one scenario, or of all without SCENARIO: (repeatable)")
    cp.add_argument("--eval-env-opt", action="append", metavar="[SCENARIO:]KEY=VALUE",
                    help="env option of the evaluation episodes only, over --env-opt (repeatable), e.g. "
                         "train on 900 s windows, evaluate the whole hour: horizon=3600")
    cp.add_argument("--jobs", type=int, default=None, help="cells run at once, each in its own process (default 1)")
    _backend_flags(cp)
    cp.add_argument("--torch-threads", type=int, default=None, help="torch threads of each learner cell (default 1)")
    cp.add_argument("--checkpoint-every", type=int, default=None, help="learners: episodes between checkpoints")
    cp.add_argument("--out", required=True, help="comparison directory (rerun to resume)")
    cp.add_argument("--summarise-only", action="store_true", help="only rebuild results, tables, aggregate, report")
    cp.add_argument("--no-reference", action="store_true",
                    help="skip the best-known references (cpsat-ref, the EV session bound, max-pressure): the "
                         "normalised score's 1 is then the best method measured (TOML: references = false)")
    cp.add_argument("--no-progress", action="store_true")
    cp.set_defaults(func=cmd_compare)
