"""The zero-shot table of issue 21: a policy trained on ``assembly/family`` evaluated, greedy, on held-out generated
instances and on the shipped scales, beside ``random``, ``dispatch`` and the hierarchical planners ``energy-opt`` and
``time-opt`` solved per instance, all at alpha 0.5, each instance's objective on its own standardised scale (higher is
better).

Usage::

    python scripts/assembly_family_table.py OUT_DIR RUN_DIR [RUN_DIR ...] [--held-out 1000-1019]
        [--shipped J10R3,J20R3,J50R5] [--time-limit 10] [--random-episodes 5] [--seed 10000] [--controllers ...]

Writes the held-out instances to ``OUT_DIR/instances/`` (:mod:`cps_lirl.domains.assembly.generate`), one JSON line
per (instance, controller) to ``OUT_DIR/cells.jsonl`` as each finishes (a rerun skips the cells already there, so an
interrupted run resumes; a cell is named by the instance and the controller, ``lirl:<run directory name>`` for a
run), and the table to ``OUT_DIR/table.md``: one ``lirl sS`` column per run (``S`` its seed). Each cell is what
``cps-lirl evaluate RUN_DIR --scenario FILE --alpha 0.5 --episodes 1`` and
``cps-lirl evaluate FILE --policy P --alpha 0.5 --episodes N [--time-limit T]`` compute (the same function,
:func:`cps_lirl.experiments.run.evaluate`, called in one process). The deterministic controllers (the greedy policy,
dispatch, the planners) play one episode with seed ``--seed`` (the instances have no noise); ``random`` the mean of
``--random-episodes`` seeds from ``--seed``. The planners stop at ``--time-limit`` seconds (CP-SAT, 2 workers; a
limit this short is not repeatable to the last digit).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

import numpy as np

from cps_lirl.cliargs import seed_list
from cps_lirl.domains.assembly.generate import write_instance
from cps_lirl.experiments.run import evaluate
from cps_lirl.paths import scenario_file

CONTROLLERS = ("random", "dispatch", "energy-opt", "time-opt", "lirl")  #: lirl: each run given
ALPHA = 0.5


def cell(name: str, target: str, controller: str, args: argparse.Namespace) -> dict:
    t0, c0 = time.perf_counter(), time.process_time()
    if controller.startswith("lirl:"):
        res = evaluate(args.runs[controller], episodes=1, seed=args.seed, alpha=ALPHA, scenario=target)
    else:
        n = args.random_episodes if controller == "random" else 1
        popts = {"time_limit": args.time_limit} if controller in ("energy-opt", "time-opt") else {}
        res = evaluate(target, policy=controller, episodes=n, seed=args.seed, alpha=ALPHA, policy_options=popts)
    eps = res.episodes
    return {"instance": name, "target": target, "controller": controller, "episodes": len(eps),
            "objective": float(np.mean([e["objective"] for e in eps])),
            "makespan": float(np.mean([e["makespan"] for e in eps])), "energy": float(np.mean([e["energy"] for e in eps])),
            "violations": float(sum(e["violations"] for e in eps)), "completed": float(min(e["completed"] for e in eps)),
            "seconds": round(time.perf_counter() - t0, 2), "cpu_seconds": round(time.process_time() - c0, 2)}


def table(cells: list[dict], rows: list[tuple[str, str, str]], controllers: list[str], labels: dict[str, str]) -> str:
    """The markdown table of the cells (one row per instance, the best objective in bold) and, per run, a summary line
    over the generated instances: on how many it scores higher than each baseline, and its margin over dispatch."""
    by = {(c["instance"], c["controller"]): c["objective"] for c in cells}
    runs = [c for c in controllers if c.startswith("lirl:")]
    base = [c for c in controllers if not c.startswith("lirl:")]
    out = ["| instance | jobs x workcells | " + " | ".join(labels.get(c, c) for c in controllers) + " |",
           "|" + "---|" * (len(controllers) + 2)]
    for name, size, _ in rows:
        vals = [by.get((name, c)) for c in controllers]
        best = max((v for v in vals if v is not None), default=None)
        out.append(f"| {name} | {size} | " + " | ".join("-" if v is None else ("**%.2f**" if v == best else "%.2f") % v
                                                         for v in vals) + " |")
    out.append("")
    gen = [name for name, _, _ in rows if name.startswith("generated")]
    for run in runs:
        have = [n for n in gen if (n, run) in by]
        wins = [f"{b} on {sum(by[(n, run)] > by[(n, b)] for n in have if (n, b) in by)} of "
                f"{sum((n, b) in by for n in have)}" for b in base]
        line = f"{labels.get(run, run)}: higher than " + ", ".join(wins)
        gaps = [by[(n, run)] - by[(n, "dispatch")] for n in have if (n, "dispatch") in by]
        if gaps:
            line += (f"; minus dispatch mean {np.mean(gaps):+.2f}, median {np.median(gaps):+.2f}, "
                     f"min {np.min(gaps):+.2f}, max {np.max(gaps):+.2f}")
        out.append(f"* {line} (generated instances).")
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("run_dirs", nargs="+", help="run directories trained on assembly/family")
    ap.add_argument("--held-out", type=seed_list, default="1000-1019",
                    help="generator seeds of the held-out instances (N-M or a comma list)")
    ap.add_argument("--shipped", default="J10R3,J20R3,J50R5", help="shipped scales, comma-separated ('' for none)")
    ap.add_argument("--time-limit", type=float, default=10.0, help="energy-opt / time-opt solver limit [s]")
    ap.add_argument("--random-episodes", type=int, default=5)
    ap.add_argument("--seed", type=int, default=10_000)
    ap.add_argument("--controllers", default=",".join(CONTROLLERS), help="comma-separated subset of "
                    + ", ".join(CONTROLLERS))
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    args.out.mkdir(parents=True, exist_ok=True)
    args.runs, labels = {}, {}
    for r in args.run_dirs:
        key = f"lirl:{Path(r).resolve().name}"
        args.runs[key] = str(Path(r).resolve())
        labels[key] = f"lirl s{json.loads((Path(r) / 'config.json').read_text())['run']['seed']}"
    rows: list[tuple[str, str, str]] = []  # (name, size, scenario)
    for s in args.held_out:
        p = write_instance(args.out / "instances", s).resolve()
        d = json.loads(p.read_text())
        rows.append((f"generated-{s}", f"{d['jobs']} x {len(d['workcells'])}", str(p)))
    for name in filter(None, args.shipped.split(",")):
        d = json.loads(scenario_file(f"assembly/{name}").read_text())
        rows.append((name, f"{d['jobs']} x {len(d['workcells'])}", f"assembly/{name}"))
    log = args.out / "cells.jsonl"
    cells = [json.loads(line) for line in log.read_text().splitlines() if line.strip()] if log.is_file() else []
    done = {(c["instance"], c["controller"]) for c in cells}
    asked = [c for c in args.controllers.split(",") if c]
    if not asked or any(c not in CONTROLLERS for c in asked):
        ap.error(f"--controllers {args.controllers}: expected a comma-separated subset of {', '.join(CONTROLLERS)}")
    wanted = [c for c in asked if c != "lirl"] + (list(args.runs) if "lirl" in asked else [])
    for name, _, target in rows:
        for controller in wanted:
            if (name, controller) in done:
                continue
            c = cell(name, target, controller, args)
            cells.append(c)
            with log.open("a") as f:
                f.write(json.dumps(c) + "\n")
            print(f"{name:>16} {labels.get(controller, controller):>10}: objective {c['objective']:8.3f}  "
                  f"violations {c['violations']:.0f}  {c['cpu_seconds']:6.1f} s CPU", flush=True)
    text = table(cells, rows, wanted, labels)
    (args.out / "table.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
