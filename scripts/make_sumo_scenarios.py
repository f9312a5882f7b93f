"""Generate the SUMO scenarios under ``scenarios/sumo/`` with SUMO's own tools (seeded, reproducible).

Networks come from ``netgenerate`` and demand from ``randomTrips.py`` (which calls ``duarouter``),
both shipped by the ``eclipse-sumo`` package (found through ``sumo.SUMO_HOME``; no system install).

* ``grid3x5``: a 3 x 5 grid of signalised intersections, two through lanes per direction plus one
  dedicated left-turn lane on every approach, ``opposites`` signal layout with protected left
  phases (four green phases per intersection, yellow 3 s).  Demand: one hour near 3,000 veh/h
  (``grid3x5.rou.xml``) and a heavier hour near 4,000 veh/h (``grid3x5-heavy.rou.xml``).
* ``spider``: a five-arm, two-ring spider network (a five-leg centre intersection and
  three/four-leg ring intersections) with dedicated left lanes, yellow 3 s and all-red 2 s.
  Demand near 2,000 veh/h.

For every network the same ``netgenerate`` call is repeated with ``--tls.default-type actuated`` and
the actuated programs are written to ``<name>.actuated.add.xml`` (program id ``actuated``), which the
``actuated`` baseline switches to.

Usage::

    python scripts/make_sumo_scenarios.py [--out scenarios/sumo]
"""

from __future__ import annotations

import argparse
import logging
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

log = logging.getLogger("make_sumo_scenarios")

ROOT = Path(__file__).resolve().parents[1]


@dataclass
class Demand:
    """One route file: ``randomTrips.py`` with a period (s between departures) and a seed."""

    name: str
    period: float
    seed: int
    end: int = 3600
    fringe_factor: float = 10.0


@dataclass
class NetworkRecipe:
    """A network made by ``netgenerate`` and the demands generated on it."""

    name: str
    netgenerate: list[str]
    demands: list[Demand] = field(default_factory=list)
    seed: int = 42


RECIPES = [
    NetworkRecipe(
        name="grid3x5",
        netgenerate=[
            "--grid", "--grid.x-number", "5", "--grid.y-number", "3", "--grid.length", "200",
            "--grid.attach-length", "200", "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", "80",
            "--tls.guess", "--tls.layout", "opposites", "--tls.yellow.time", "3", "--no-turnarounds",
        ],
        demands=[Demand("grid3x5", period=1.2, seed=42), Demand("grid3x5-heavy", period=0.9, seed=43)],
        seed=42,
    ),
    NetworkRecipe(
        name="spider",
        netgenerate=[
            "--spider", "--spider.arm-number", "5", "--spider.circle-number", "2", "--spider.space-radius", "150",
            "--spider.attach-length", "150", "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", "60",
            "--tls.guess", "--tls.layout", "opposites", "--tls.yellow.time", "3", "--tls.allred.time", "2",
            "--no-turnarounds",
        ],
        demands=[Demand("spider", period=1.8, seed=7)],
        seed=7,
    ),
]


def sumo_home() -> Path:
    """SUMO_HOME of the ``eclipse-sumo`` package."""
    import sumo

    return Path(sumo.SUMO_HOME)


def run(cmd: list[str], env: dict[str, str]) -> None:
    log.info("running %s", " ".join(Path(c).name if i == 0 else c for i, c in enumerate(cmd)))
    res = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{Path(cmd[0]).name} failed ({res.returncode}): {res.stderr.strip()[-2000:]}")


def strip_generated_comments(path: Path) -> None:
    """Remove the tool's ``generated on <date>`` header so that reruns give identical files."""
    text = path.read_text()
    out, skip = [], False
    for line in text.splitlines(keepends=True):
        if line.startswith("<!-- generated on"):
            skip = not line.rstrip().endswith("-->")
            continue
        if skip:
            if line.rstrip().endswith("-->"):
                skip = False
            continue
        out.append(line)
    path.write_text("".join(out))


def write_actuated_additional(actuated_net: Path, dest: Path) -> int:
    """Extract the actuated tlLogic elements into an additional file (program id ``actuated``)."""
    tree = ET.parse(actuated_net)
    root = ET.Element("additional")
    n = 0
    for tl in tree.getroot().iter("tlLogic"):
        tl.set("programID", "actuated")
        tl.tail = "\n    "
        root.append(tl)
        n += 1
    root.text = "\n    "
    ET.ElementTree(root).write(dest, encoding="unicode", xml_declaration=True)
    return n


def write_sumocfg(dest: Path, net: str, routes: str, additional: str | None = None) -> None:
    root = ET.Element("configuration")
    inp = ET.SubElement(root, "input")
    ET.SubElement(inp, "net-file", value=net)
    ET.SubElement(inp, "route-files", value=routes)
    if additional:
        ET.SubElement(inp, "additional-files", value=additional)
    t = ET.SubElement(root, "time")
    ET.SubElement(t, "begin", value="0")
    ET.SubElement(t, "end", value="3600")
    ET.indent(root)
    ET.ElementTree(root).write(dest, encoding="unicode", xml_declaration=True)


def make(recipe: NetworkRecipe, out: Path) -> list[Path]:
    home = sumo_home()
    env = {**os.environ, "SUMO_HOME": str(home)}
    bindir = home / "bin"
    d = out / recipe.name
    d.mkdir(parents=True, exist_ok=True)
    net = d / f"{recipe.name}.net.xml"
    base = [str(bindir / "netgenerate"), *recipe.netgenerate, "--seed", str(recipe.seed), "--no-warnings"]
    run([*base, "-o", str(net)], env)
    strip_generated_comments(net)
    written = [net]
    with tempfile.TemporaryDirectory() as tmp:
        act_net = Path(tmp) / "actuated.net.xml"
        run([*base, "--tls.default-type", "actuated", "-o", str(act_net)], env)
        add = d / f"{recipe.name}.actuated.add.xml"
        n = write_actuated_additional(act_net, add)
        log.info("%s: %d actuated programs", recipe.name, n)
        written.append(add)
        for dem in recipe.demands:
            routes = d / f"{dem.name}.rou.xml"
            trips = Path(tmp) / f"{dem.name}.trips.xml"
            run([sys.executable, str(home / "tools" / "randomTrips.py"), "-n", str(net), "-o", str(trips),
                 "-r", str(routes), "-b", "0", "-e", str(dem.end), "-p", str(dem.period),
                 "--fringe-factor", str(dem.fringe_factor), "--seed", str(dem.seed), "--validate",
                 "--prefix", f"{dem.name}_", "--trip-attributes", 'departLane="best" departSpeed="max"'], env)
            strip_generated_comments(routes)
            for alt in d.glob(f"{dem.name}.rou.alt.xml"):
                alt.unlink()
            cfg = d / f"{dem.name}.sumocfg"
            write_sumocfg(cfg, net.name, routes.name)
            n_veh = sum(1 for _ in ET.parse(routes).getroot().iter("vehicle"))
            log.info("%s: %d vehicles in %d s (%.0f veh/h)", dem.name, n_veh, dem.end, n_veh * 3600 / dem.end)
            written += [routes, cfg]
    return written


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=ROOT / "scenarios" / "sumo")
    p.add_argument("--only", nargs="*", help="recipe names to build (default: all)")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for recipe in RECIPES:
        if args.only and recipe.name not in args.only:
            continue
        for f in make(recipe, args.out):
            log.info("wrote %s (%.0f KiB)", f.relative_to(args.out.parent.parent) if f.is_relative_to(ROOT) else f,
                     f.stat().st_size / 1024)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
