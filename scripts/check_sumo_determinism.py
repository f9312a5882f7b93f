"""Does SUMO repeat a seeded run? libsumo in one process against the ``sumo`` binary in fresh processes.

Runs the same network, demand, begin, seed and period ``--runs`` times with the net's own signal programs, each
run writing ``tripinfo.xml``, in two ways:

* ``libsumo``: one after the other in this process (``libsumo.start`` ... ``libsumo.close``, as ``TrafficEnv``
  resets do), optionally alternating with ``--agent`` runs that set every light's state each second by a fixed
  rule (``setRedYellowGreenState``, as the env does);
* ``binary``: ``$SUMO_HOME/bin/sumo`` in a fresh process per run.

A run's digest is the SHA-256 of its tripinfo elements (the file without its header, which holds the date and the
output path). Prints one JSON object: per way the digests in run order, the number of distinct ones, and the
arrived vehicles and total trip duration of each run. Measured on 2026-12-18 with SUMO 1.28.0 (cologne1, 1,200 s):
the binary gave one digest in 6 of 6 runs; libsumo in one process gave a different one in some later runs (one in
six, at different positions in different sequences), never in a process's first run; hence
:func:`cps_lirl.experiments.pool.run_cells` runs one cell per worker process.

Usage::

    python scripts/check_sumo_determinism.py [--map cologne1] [--runs 6] [--seconds 1200] [--seed 42] [--agent]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from cps_lirl.domains.traffic.resco import MAPS, resco_sumocfg
from cps_lirl.domains.traffic.sumocfg import read_sumocfg


def digest(tripinfo: Path) -> tuple[str, int, float]:
    """(SHA-256 of the tripinfo elements, vehicles arrived, sum of their durations [s])."""
    root = ET.parse(tripinfo).getroot()
    trips = [ET.tostring(t) for t in root.iter("tripinfo")]
    total = sum(float(t.get("duration", 0.0)) for t in root.iter("tripinfo"))
    return hashlib.sha256(b"".join(trips)).hexdigest()[:16], len(trips), round(total, 3)


def args_for(cfg, begin: float, seconds: int, seed: int, tripinfo: Path) -> list[str]:
    return ["-n", str(cfg.net), "-r", ",".join(map(str, cfg.routes)), "--begin", str(int(begin)),
            "--end", str(int(begin + seconds)), "--seed", str(seed), "--no-step-log", "true", "--no-warnings", "true",
            "--time-to-teleport", "300", "--tripinfo-output", str(tripinfo)]


def libsumo_run(cmd: list[str], agent: bool) -> None:
    import libsumo as ls  # lazy: only the in-process way needs it

    ls.start(["sumo", *cmd])
    lights = ls.trafficlight.getIDList()
    sizes = {t: len(ls.trafficlight.getRedYellowGreenState(t)) for t in lights}
    t = 0
    while ls.simulation.getMinExpectedNumber() > 0 and ls.simulation.getTime() < float(cmd[cmd.index("--end") + 1]):
        if agent:  # half the links green for 30 s, then the other half (conflicts allowed: a fixed rule, not a plan)
            for tid, n in sizes.items():
                first = (t // 30) % 2 == 0
                ls.trafficlight.setRedYellowGreenState(tid, ("G" * (n // 2) + "r" * (n - n // 2)) if first
                                                       else ("r" * (n // 2) + "G" * (n - n // 2)))
        ls.simulationStep()
        t += 1
    ls.close()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", default="cologne1", choices=sorted(MAPS), help="a RESCO map (needs sumo-rl)")
    ap.add_argument("--runs", type=int, default=6)
    ap.add_argument("--seconds", type=int, default=1200)
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--agent", action="store_true", help="libsumo runs set the lights' states each second")
    a = ap.parse_args(argv)
    if a.runs < 2:
        ap.error(f"--runs: {a.runs} (allowed: an integer >= 2)")
    cfg = read_sumocfg(resco_sumocfg(a.map))
    begin = cfg.begin or 0.0
    import sumo  # lazy: the binary's location

    binary = os.path.join(sumo.SUMO_HOME, "bin", "sumo")
    out: dict[str, object] = {"map": a.map, "seconds": a.seconds, "seed": a.seed, "agent": a.agent}
    with tempfile.TemporaryDirectory() as tmp:
        for way in ("libsumo", "binary"):
            rows = []
            for i in range(a.runs):
                ti = Path(tmp) / f"{way}{i}.xml"
                cmd = args_for(cfg, begin, a.seconds, a.seed, ti)
                if way == "libsumo":
                    libsumo_run(cmd, a.agent)
                else:
                    subprocess.run([binary, *cmd], check=True, capture_output=True)
                rows.append(digest(ti))
            out[way] = {"digests": [r[0] for r in rows], "distinct": len({r[0] for r in rows}),
                        "arrived": [r[1] for r in rows], "duration_sum_s": [r[2] for r in rows]}
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
