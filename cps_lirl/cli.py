"""``cps-lirl``: list, train, evaluate and plot from the command line.

Bad input (unknown scenario, agent or policy, malformed file, alpha outside [0, 1], a directory
that is not a run) ends with one line naming the field and the allowed values, exit status 2, no
traceback and nothing written. The experiment commands (``sweep``, ``compare``) are
:mod:`cps_lirl.cli_experiments`; the argument readers both use are :mod:`cps_lirl.cliargs`.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import tempfile
from pathlib import Path
from typing import Any, Sequence

from cps_lirl.cli_experiments import _preset_argv, add_experiment_parsers, build_preset_parser
from cps_lirl.cliargs import _checked_agent_opts, _kv
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_bytes
from cps_lirl.options import format_options
from cps_lirl.registry import (AGENTS, POLICIES, SCENARIOS, TRAIN_DEFAULTS, check_policy_domain, load_entry, make,
                               train_defaults)

log = logging.getLogger("cps_lirl")


def _fmt_metrics(mean: dict[str, float], keys: Sequence[str]) -> str:
    parts = []
    for k in keys:
        if k in mean:
            v = mean[k]
            parts.append(f"{k} {v:.4g}" if abs(v) < 1e5 else f"{k} {v:.6g}")
    return ", ".join(parts)


HEADLINE = ("makespan", "energy", "objective", "completed", "delay", "throughput", "revenue", "success_rate", "violations")


def _headline(mean: dict[str, float]) -> str:
    """The printed summary; traffic says its simulated period (``delay 35.8 s over 0-3600 s``) and teleports."""
    if not {"delay", "begin_s", "horizon_s"} <= set(mean):
        return _fmt_metrics(mean, HEADLINE)
    b, h = mean["begin_s"], mean["horizon_s"]
    parts = [f"delay {mean['delay']:.4g} s over {b:g}-{b + h:g} s", f"throughput {mean.get('throughput', 0):.4g} veh/h"]
    return ", ".join(parts + [_fmt_metrics(mean, ("teleports", "co2_kg", "violations"))])


#: ``--station-opt``'s help (train, evaluate)
STATION_OPT_HELP = ("evgrid: a station file field (repeatable), e.g. transformer.kva=200, chargers[2].max_power_kw=22, "
                    "grid.voltage_band_pu=[0.94,1.06]; checked by the station file's parser")


#: the flag that sets each kind's options
OPTION_FLAGS = {"scenarios": "--env-opt", "agents": "--set", "policies": "--policy-opt"}


def cmd_list(args: argparse.Namespace) -> int:
    reg = {"scenarios": SCENARIOS, "agents": AGENTS, "policies": POLICIES}[args.command]
    if args.options is not None:
        return _print_options(args.command, reg, args.options, load_entry)
    for name in reg.names():
        e = reg.entry(name)
        print(f"{name:28s} {e.description}")
    return 0


def _print_options(command: str, reg: Any, name: str, load_entry: Any) -> int:
    """``cps-lirl agents --options NAME``: each option with its type, default, allowed values and help."""
    e = reg.entry(name)
    target = load_entry(e.target)
    defaults = dict(e.kwargs) if command == "scenarios" else dict(getattr(target, "defaults", {}) or {})
    domain = f" [{e.domain}]" if e.domain else ""
    print(f"{name}{domain}: {e.description}")
    print(f"options ({OPTION_FLAGS[command]} KEY=VALUE):")
    print(format_options(reg.options_class(name), defaults))
    env_opts = getattr(target, "env_options", None) if command == "policies" else None
    if env_opts:
        print("builds the env with " + ", ".join(f"{k}={v}" for k, v in env_opts.items()))
    return 0


def _checked_env_opts(scenario: str, opts: dict[str, Any], alpha: float | None) -> dict[str, Any]:
    """``--env-opt`` (and ``--alpha``) typed and checked against the scenario's options class, before anything
    is built or written."""
    opts = SCENARIOS.parse(scenario, opts)
    if opts.get("station_opt"):  # the station file's parser, before anything is built or written
        from cps_lirl.domains.evgrid.station import apply_station_opts, resolve_station  # lazy: the EV domain only

        apply_station_opts(resolve_station(SCENARIOS.entry(scenario).kwargs.get("scenario", scenario)),
                           opts["station_opt"])
    if alpha is not None:
        cls = SCENARIOS.options_class(scenario)
        if cls is not None and "alpha" not in cls.__dataclass_fields__:
            raise UserError(f"--alpha {alpha}: scenario {scenario!r} has no trade-off weight alpha "
                            "(the assembly scenarios have one)")
        SCENARIOS.parse(scenario, {"alpha": alpha}, internal=True)
    return opts


def _env_opts(args: argparse.Namespace) -> dict[str, Any]:
    """``--env-opt`` pairs plus the traffic shortcuts ``--net``, ``--routes``, ``--sumocfg``, ``--horizon``,
    ``--begin``, ``--sumo-args`` (the flags win over the same ``--env-opt`` key; paths are made absolute here)."""
    opts = _kv(args.env_opt, "--env-opt")
    for key in ("net", "routes", "sumocfg"):
        val = getattr(args, key, None)
        if val is not None:
            opts[key] = val if val.startswith("resco:") else ",".join(
                str(Path(v.strip()).resolve()) for v in val.split(",") if v.strip())
    if getattr(args, "horizon", None) is not None:
        if args.horizon <= 0:
            raise UserError(f"--horizon {args.horizon}: expected a positive number of seconds")
        opts["horizon"] = args.horizon
    if getattr(args, "begin", None) is not None:
        if args.begin < 0:
            raise UserError(f"--begin {args.begin}: expected a number of seconds >= 0")
        opts["begin"] = args.begin
    if getattr(args, "sumo_args", None) is not None:
        opts["sumo_args"] = args.sumo_args
    if getattr(args, "station_opt", None):
        opts["station_opt"] = list(opts.get("station_opt") or []) + list(args.station_opt)
    return opts


def _traffic_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--net", default=None, metavar="X.net.xml", help="SUMO network (traffic scenarios)")
    p.add_argument("--routes", default=None, metavar="Y.rou.xml[,Z.rou.xml]", help="SUMO route files (traffic)")
    p.add_argument("--sumocfg", default=None, metavar="X.sumocfg",
                   help="SUMO configuration: net, routes, additional files, begin, end (traffic; flags override it)")
    p.add_argument("--horizon", type=float, default=None, metavar="SECONDS",
                   help="episode length from --begin (traffic; default: the sumocfg's end - begin, else 3600)")
    p.add_argument("--begin", type=float, default=None, metavar="SECONDS",
                   help="SUMO's begin time (traffic; default: the sumocfg's begin, else 0)")
    p.add_argument("--sumo-args", default=None, metavar='"--opt value ..."',
                   help="further SUMO options, one quoted string (traffic), e.g. \"--time-to-teleport -1\"")


def _ev_summary(scenario: str, env_options: dict[str, Any]) -> dict[str, Any] | None:
    """evgrid: the station's currency and the chargers that cannot reach their rated power (None: another domain)."""
    e = SCENARIOS.entry(scenario)
    if e.domain != "evgrid":
        return None
    from cps_lirl.domains.evgrid.outcomes import station_summary  # lazy: the EV domain, for its summary only

    return station_summary(e.kwargs.get("scenario", scenario), env_options.get("station_opt"))


def _print_ev(ev: dict[str, Any] | None, mean: dict[str, float]) -> None:
    if ev is not None:
        from cps_lirl.domains.evgrid.outcomes import summary_lines  # lazy: the EV domain, for its summary only

        for line in summary_lines(mean, ev):
            print(f"  {line}")


def cmd_train(args: argparse.Namespace) -> int:
    from cps_lirl.experiments.run import RunConfig, evaluate, train  # lazy: start-up (torch: +3.5 s)

    env_options = _checked_env_opts(args.scenario, _env_opts(args), args.alpha)
    preset = train_defaults(args.scenario, args.agent)
    agent_options = {**preset, **_checked_agent_opts(args.agent, _kv(args.set, "--set"))}
    if preset and not args.resume:
        print(f"{args.agent} on {SCENARIOS.entry(args.scenario).domain}: " + ", ".join(
            f"{k}={agent_options[k]}" for k in preset) + " (the domain's train defaults; --set KEY=VALUE overrides)")
    cfg = RunConfig(scenario=args.scenario, agent=args.agent, episodes=args.episodes, seed=args.seed, alpha=args.alpha,
                    env_options=env_options, agent_options=agent_options,
                    checkpoint_every=args.checkpoint_every, keep_checkpoints=args.keep_checkpoints, device=args.device,
                    torch_threads=args.torch_threads,
                    num_envs=args.num_envs, select_every=args.select_every, select_episodes=args.select_episodes,
                    select_initial=args.select_initial, init_search=args.init_search,
                    init_search_pop=args.init_search_pop)
    run_dir = train(cfg, out=args.out, resume=args.resume, progress=not args.no_progress)
    print(f"run directory: {run_dir}")
    if args.eval_episodes > 0:
        res = evaluate(str(run_dir), episodes=args.eval_episodes, export=run_dir / "export")
        s = res.summary()
        ev = _ev_summary(args.scenario, env_options)
        print(f"evaluation over {s['n_episodes']} episodes (greedy policy): {_headline(s['mean'])}")
        if "normalisation" in s:
            print(f"objective normalisation: {s['normalisation']}")
        _print_ev(ev, s["mean"])
        from cps_lirl.experiments.margins import margin_lines, reference_margins  # lazy: start-up (torch)

        margins = reference_margins(args.scenario, res, args.alpha, env_options, args.margins, out=run_dir)
        for line in margin_lines(args.scenario, margins):
            print(line)
        print(f"exported: {', '.join(res.exported)}")
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    from cps_lirl.experiments.run import evaluate  # lazy: start-up (torch: +3.5 s)

    popts = _kv(args.policy_opt, "--policy-opt")
    if args.time_limit is not None:
        popts["time_limit"] = args.time_limit
    env_options = _env_opts(args)
    if args.policy is not None:  # checked before anything is built or written
        check_policy_domain(args.policy, args.source)
        popts = POLICIES.parse(args.policy, popts)
        env_options = _checked_env_opts(args.source, env_options, args.alpha)
    elif args.source not in SCENARIOS:
        from cps_lirl.experiments.run import load_run_config  # lazy: start-up (torch: +3.5 s)
        from cps_lirl.experiments.transfer import transfer_options  # lazy: start-up (gymnasium; run directories only)

        cfg = load_run_config(Path(args.source))
        target, _, _ = transfer_options(cfg.scenario, args.scenario, cfg.env_options, env_options)
        env_options = _checked_env_opts(target, env_options, args.alpha)
    if args.scenario is not None and (args.policy is not None or args.source in SCENARIOS):
        raise UserError(f"--scenario {args.scenario}: for a run directory (a policy is evaluated on SOURCE, "
                        f"{args.source!r})")
    if args.gui:
        args.export = _gui_export(args.source if args.policy is not None or args.source in SCENARIOS else target,
                                  args.export)
    res = evaluate(args.source, policy=args.policy, episodes=args.episodes, seed=args.seed, alpha=args.alpha,
                   export=args.export, env_options=env_options, policy_options=popts, scenario=args.scenario)
    s = res.summary()
    if args.policy is not None:
        ev = _ev_summary(args.source, env_options)
    elif args.source in SCENARIOS:
        ev = None
    else:
        ev = _ev_summary(cfg.scenario, {**cfg.env_options, **env_options})
    if ev is not None:
        s = {**s, "station": ev}
    if args.json:
        print(json.dumps(s, indent=1))
    else:
        print(f"{s['controller']} on {s['scenario']}, {s['n_episodes']} episodes: {_headline(s['mean'])}")
        if "normalisation" in s:
            print(f"objective normalisation: {s['normalisation']}")
        _print_ev(ev, s["mean"])
        for i, ep in enumerate(s["episodes"]):  # the offline reference's result per day: status, bounds, gap
            if "offline/status" in ep:
                obj = ep.get("offline/objective", "revenue")  # what the plan and its bounds maximise
                value = (f"net_revenue {ep['offline/plan_value']:.4g} (revenue {ep['offline/plan_revenue']:.4g}, "
                         f"peak import {ep['offline/plan_peak_import_kw']:.4g} kW)" if obj == "net_revenue"
                         else f"revenue {ep['offline/plan_revenue']:.4g}")
                print(f"  day {i}: offline plan {ep['offline/status']}, {value}, "
                      f"bound {ep['offline/bound_revenue']:.4g} (LP {ep['offline/lp_bound_revenue']:.4g}, sessions "
                      f"{ep['offline/session_bound_revenue']:.4g}), gap {100 * ep['offline/gap']:.2f}%, "
                      f"EDF {ep.get('offline/edf_value', ep['offline/edf_revenue']):.4g}")
        if res.exported:
            print(f"exported: {', '.join(res.exported)}")
    if args.gui:  # after the evaluation is written (exit status 0 with or without a display)
        from cps_lirl.domains.traffic.gui import show  # lazy: the traffic domain, for --gui only

        print(show(args.export), file=sys.stderr if args.json else sys.stdout)
    return 0


def _gui_export(scenario: str, export: str | None) -> str:
    """``evaluate --gui``: traffic scenarios only (checked before anything runs); the export the replay is made
    from, a new temporary directory without ``--export``."""
    if SCENARIOS.entry(scenario).domain != "traffic":
        raise UserError(f"--gui: {scenario!r} is not a traffic scenario (sumo-gui shows traffic episodes; allowed: "
                        f"{', '.join(SCENARIOS.names('traffic'))})")
    return export if export is not None else tempfile.mkdtemp(prefix="cps_lirl_gui_")


def cmd_rules(args: argparse.Namespace) -> int:
    """traffic: the rules a controller must keep on the scenario's network, per light (``spec.rules_report``)."""
    from cps_lirl.domains.traffic.spec import format_rules_report, rules_report  # lazy: the traffic domain only

    if SCENARIOS.entry(args.scenario).domain != "traffic":
        raise UserError(f"rules {args.scenario!r}: expected a traffic scenario ({', '.join(SCENARIOS.names('traffic'))})")
    env = make(args.scenario, **_checked_env_opts(args.scenario, _env_opts(args), None))  # SUMO is not started
    par = getattr(env, "par", env)  # the central view wraps the per-light env
    rows = rules_report(par.network, par.rules, par.phases)
    env.close()
    print(json.dumps(rows, indent=1) if args.json else format_rules_report(rows))
    return 0


def cmd_warmup(args: argparse.Namespace) -> int:
    """Compile and cache the kernels by playing a few steps of each scenario (or rewrite the shipped modes)."""
    from cps_lirl import warmup  # lazy: start-up (the assembly domain, scipy: +1 s)

    if args.write_shipped_modes:
        print(f"wrote {warmup.write_shipped_modes()}")
        return 0
    done = warmup.warm_up(args.scenario or warmup.WARM_SCENARIOS, args.steps)
    for name, n, dt in done:
        print(f"warm-up: {name}: {n} steps in {dt:.1f} s")
    print(f"warm-up: kernels compiled and cached in {sum(d[2] for d in done):.1f} s")
    return 0


def cmd_upgrade_checkpoint(args: argparse.Namespace) -> int:
    """Rewrite format-1 checkpoints in the current format; they are read without running code either way."""
    from cps_lirl.agents.checkpoint import upgrade_checkpoint  # lazy: start-up (torch: +2.6 s)

    files: list[Path] = []
    for p in map(Path, args.paths):
        files += sorted([*p.glob("*.pt"), *p.glob("checkpoints/*.pt")]) if p.is_dir() else [p]
    if not files:
        raise UserError(f"upgrade-checkpoint {' '.join(args.paths)}: no .pt files")
    for f in files:
        print(f"{f}: {'upgraded' if upgrade_checkpoint(f) else 'already current'}")
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    """``cps-lirl plot energy-curve SCENARIO`` or ``cps-lirl plot PATH``: an export directory's figures, or a run
    directory's (one greedy episode evaluated and exported to a temporary directory first)."""
    path = Path(args.path)
    if args.path == "energy-curve" and not path.is_dir():
        from cps_lirl.experiments.plots import energy_curve_plot  # lazy: start-up (scipy, the assembly domain: +1 s)

        if args.scenario is None:
            raise UserError("plot energy-curve: give the SCENARIO (an assembly scenario, e.g. assembly/J10R3)")
        if args.format != "png":
            raise UserError(f"plot energy-curve: --format {args.format} (allowed: png)")
        out = energy_curve_plot(args.scenario, Path(args.out) if args.out else None, points=args.points)
        print(f"figure: {out}")
        return 0
    if args.scenario is not None:
        raise UserError(f"plot {args.path}: unexpected argument {args.scenario!r} (cps-lirl plot PATH [--out DIR] "
                        "[--format png|svg], or cps-lirl plot energy-curve SCENARIO)")
    from cps_lirl.experiments.domain_plots import figure_bytes, figures, slug  # lazy: matplotlib

    if not path.is_dir():
        raise UserError(f"plot {path}: no such directory (an export directory or a run directory)")
    out = Path(args.out) if args.out else path / "figures"
    if (path / "config.json").is_file():  # a run directory: one greedy episode, exported where nobody looks
        from cps_lirl.experiments.run import evaluate  # lazy: torch

        with tempfile.TemporaryDirectory(prefix="cps_lirl_plot_") as tmp:
            evaluate(str(path), episodes=1, export=tmp)
            figs = figures(Path(tmp), args.max_intersections)
    else:
        figs = figures(path, args.max_intersections)
    for title, fig in figs:
        f = atomic_write_bytes(out / f"{slug(title)}.{args.format}", figure_bytes(fig, args.format))
        print(f"figure: {f}")
    return 0


#: the presets of the comparison runner (cps_lirl.experiments.presets): name -> (help, flags)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="cps-lirl", description="Logic-informed RL for cyber-physical systems.")
    p.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = p.add_subparsers(dest="command", required=True)
    for name, help_ in (("scenarios", "list scenarios"), ("agents", "list learning agents"),
                        ("policies", "list non-learning policies and baselines")):
        sp = sub.add_parser(name, help=help_)
        sp.add_argument("--options", default=None, metavar="NAME",
                        help=f"list NAME's options ({OPTION_FLAGS[name]} KEY=VALUE) with type, default, range and help")
        sp.set_defaults(func=cmd_list)

    t = sub.add_parser("train", help="train an agent on a scenario")
    t.add_argument("scenario")
    t.add_argument("--agent", required=True)
    t.add_argument("--episodes", type=int, default=200)
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--alpha", type=float, default=None, help="makespan weight in [0, 1] (assembly)")
    t.add_argument("--out", default="runs", help="parent directory of run directories (or a run directory with --resume)")
    t.add_argument("--resume", action="store_true", help="continue the newest matching run from its last checkpoint")
    t.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="agent config override (repeatable), also over a domain's train defaults: " + "; ".join(
                       f"{a} on {d}: " + ", ".join(f"{k}={v}" for k, v in o.items())
                       for (d, a), o in TRAIN_DEFAULTS.items()))
    t.add_argument("--env-opt", action="append", metavar="KEY=VALUE", help="environment option (repeatable)")
    t.add_argument("--station-opt", action="append", metavar="KEY=VALUE", help=STATION_OPT_HELP)
    _traffic_args(t)
    t.add_argument("--checkpoint-every", type=int, default=10)
    t.add_argument("--keep-checkpoints", type=int, default=2, metavar="N",
                   help="checkpoints kept in checkpoints/, the newest N (each holds the replay buffer); 0: every one")
    t.add_argument("--select-every", type=int, default=0, metavar="N",
                   help="every N episodes score the greedy policy; evaluate uses the best (best.pt); 0: off")
    t.add_argument("--select-episodes", type=int, default=1, metavar="K", help="greedy episodes per selection score")
    t.add_argument("--select-initial", action="store_true",
                   help="with --select-every: also score the untrained policy (best.pt is never worse than the start)")
    t.add_argument("--init-search", type=int, default=0, metavar="N",
                   help="first search N episodes for the best constant latent and start the policy there (0: off)")
    t.add_argument("--init-search-pop", type=int, default=16, metavar="P", help="population per search iteration")
    t.add_argument("--eval-episodes", type=int, default=3, help="greedy evaluation episodes after training (0: none)")
    t.add_argument("--margins", default="auto", choices=("auto", "on", "off"),
                   help="after the evaluation, run the random feasible policy and the domain's rule (assembly: "
                        "dispatch, evgrid: edf, traffic: max-pressure) on the same evaluation episodes (same seeds) "
                        "and print the trained policy's margins over them (RUN/margins.json); auto: assembly and "
                        "evgrid only (traffic's cost full simulations), on: every domain, off: none")
    t.add_argument("--device", default="auto")
    t.add_argument("--torch-threads", type=int, default=1, help="CPU threads of torch (small networks: 1 is fastest)")
    t.add_argument("--num-envs", type=int, default=1,
                   help="environments collecting episodes at once, one process each (1: in this process)")
    t.add_argument("--no-progress", action="store_true")
    t.set_defaults(func=cmd_train)

    e = sub.add_parser("evaluate", help="evaluate a run directory, or a policy on a scenario")
    e.add_argument("source", help="RUN_DIR or SCENARIO")
    e.add_argument("--policy", default=None)
    e.add_argument("--episodes", type=int, default=None,
                   help="episodes (default 5; with a session file of several days, one per day)")
    e.add_argument("--seed", type=int, default=10_000)
    e.add_argument("--alpha", type=float, default=None)
    e.add_argument("--export", default=None, metavar="DIR", help="write the first episode's checkable record here")
    e.add_argument("--time-limit", type=float, default=None, help="solver time limit [s] for planner policies")
    e.add_argument("--policy-opt", action="append", metavar="KEY=VALUE")
    e.add_argument("--env-opt", action="append", metavar="KEY=VALUE")
    e.add_argument("--station-opt", action="append", metavar="KEY=VALUE", help=STATION_OPT_HELP)
    e.add_argument("--json", action="store_true", help="print the summary as JSON")
    e.add_argument("--scenario", default=None, metavar="SCENARIO",
                   help="RUN_DIR: evaluate on this scenario of the run's domain, the run's env options kept but its "
                        "network inputs (traffic: a run trained with --env-opt observation=portable)")
    e.add_argument("--gui", action="store_true",
                   help="traffic: show the first episode in sumo-gui, replayed from its export (--export, else a "
                        "temporary directory); with no display, write the replay and print how to open it")
    _traffic_args(e)
    e.set_defaults(func=cmd_evaluate)

    r = sub.add_parser("rules", help="traffic: the rules a controller must keep on a scenario's network, per light")
    r.add_argument("scenario", help="a traffic scenario (with --net/--routes or --sumocfg for `traffic`)")
    r.add_argument("--env-opt", action="append", metavar="KEY=VALUE", help="e.g. signals=actuated, max_red=90")
    r.add_argument("--json", action="store_true", help="print the rows as JSON")
    _traffic_args(r)
    r.set_defaults(func=cmd_rules)

    wu = sub.add_parser("warmup", help="compile and cache the numba kernels once (scripts/setup.sh runs it)")
    wu.add_argument("--scenario", action="append", default=None, metavar="NAME",
                    help="scenario to play (repeatable; default: assembly/J10R3 and evgrid/default)")
    wu.add_argument("--steps", type=int, default=60, help="steps per scenario (an episode may end earlier)")
    wu.add_argument("--write-shipped-modes", action="store_true",
                    help="maintainers: recompute the shipped assembly segment modes instead (minutes)")
    wu.set_defaults(func=cmd_warmup)

    u = sub.add_parser("upgrade-checkpoint", help="rewrite checkpoints of an older cps-lirl in the current format")
    u.add_argument("paths", nargs="+", metavar="FILE_OR_RUN_DIR", help="a .pt file, or a run directory (all its .pt files)")
    u.set_defaults(func=cmd_upgrade_checkpoint)

    pl = sub.add_parser("plot", help="figures: a run's or an export's per-domain figures, or energy-curve SCENARIO",
                        description="cps-lirl plot PATH [--out DIR] [--format png|svg]: the figures of an export "
                                    "directory (evaluate --export), or of a run directory (one greedy episode "
                                    "evaluated first), one file per figure. cps-lirl plot energy-curve SCENARIO "
                                    "[--out FILE.png] [--points N]: energy vs duration of each operation (U-shaped).")
    pl.add_argument("path", metavar="PATH", help="an export directory, a run directory, or 'energy-curve'")
    pl.add_argument("scenario", nargs="?", default=None, metavar="SCENARIO", help="energy-curve: assembly scenario")
    pl.add_argument("--out", default=None,
                    help="PATH: the figures' directory (default PATH/figures); energy-curve: the PNG path "
                         "(default energy-curve_<scenario>.png)")
    pl.add_argument("--format", default="png", choices=("png", "svg"), help="PATH: file format of the figures")
    pl.add_argument("--max-intersections", type=int, default=4, metavar="N",
                    help="traffic: signal timelines of the first N intersections")
    pl.add_argument("--points", type=int, default=25, help="energy-curve: durations per operation")
    pl.set_defaults(func=cmd_plot)

    add_experiment_parsers(sub)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    preset = _preset_argv(argv)
    parser = build_parser() if preset is None else build_preset_parser(preset[0])
    args = parser.parse_args(argv if preset is None else preset[1])
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args) or 0)
    except UserError as e:
        print(f"cps-lirl: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cps-lirl: interrupted (results written so far are kept; resume with --resume)", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
