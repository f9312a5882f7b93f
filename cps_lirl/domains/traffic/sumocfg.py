"""SUMO's own input files, read and written for the traffic env: ``.sumocfg``, signal programs, SUMO options.

* :func:`read_sumocfg`: a SUMO configuration file's ``net-file``, ``route-files``, ``additional-files``,
  ``begin`` and ``end`` (in any section; file lists separated by commas or spaces, as SUMO reads them), paths
  relative to the file's folder; every file it names must exist. Times are seconds or SUMO's ``[D:]H:M:S``.
* :func:`net_programs`: each traffic light's program in a ``.net.xml`` (the one :func:`read_network
  <cps_lirl.domains.traffic.network.read_network>` reads: program ``"0"``, else the first by id), with its type.
* :func:`static_programs_xml`: static copies (same phases, durations and offset) of the programs that are not
  static (``actuated``, ``delay_based``, ...), so that ``fixed-time`` runs the net's timing as written.
* :func:`actuated_programs_xml`: actuated programs built from the net's own phases: every green phase
  (a green link, no yellow) gets ``minDur = min_green`` and ``maxDur = min(max_green, g)`` and a duration clipped
  into ``[minDur, maxDur]``; yellow and red phases keep their durations. ``g`` is the longest common green that
  keeps ``max_red``: per link and per run ``r`` of phases in which the link is not green (cyclic),
  ``fixed_r + n_r g <= max_red`` (``fixed_r``: the run's yellow/red seconds, ``n_r``: its green phases), so
  ``g = min_r (max_red - fixed_r) / n_r`` (whole seconds, at least ``min_green``: a program whose yellows and reds
  alone break ``max_red`` keeps ``min_green`` and the rules derived from it say so). SUMO places the induction
  loops itself.
* :func:`apply_sumocfg`: a configuration's inputs merged with what was given explicitly (explicit wins).
* :func:`signal_programs`: the programs file a run needs (static copies for ``fixed-time``, generated actuated
  programs for ``actuated``) written into a folder, and which program each traffic light runs.
* :func:`sumo_arg_tokens` and :func:`sumo_command`: ``--sumo-args`` split as a shell would (the options the env
  sets itself refused), and SUMO's command line with the env's defaults (:data:`SUMO_DEFAULTS`) unless the user's
  arguments set them; :func:`captured_stderr` and :func:`start_error` turn what SUMO printed when it refused to
  start into one line.

Bad input raises :class:`~cps_lirl.domains.traffic.network.SumoInputError` with a one-line message.
"""

from __future__ import annotations

import logging
import math
import os
import re
import shlex
import sys
import tempfile
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, NamedTuple

import numpy as np

from cps_lirl.domains.traffic.network import MINOR, SumoInputError, check_xml, classify
from cps_lirl.domains.traffic.resco import map_name, resco_sumocfg
from cps_lirl.errors import ConfigError
from cps_lirl.io import atomic_write_text

log = logging.getLogger(__name__)

#: programID of the generated static copies and of the generated actuated programs
STATIC_ID = "cps_lirl_static"
ACTUATED_ID = "actuated"

#: SUMO options the env sets from its own options (name -> where a person sets it instead)
RESERVED = {
    "net-file": "--net / net=", "n": "--net / net=", "route-files": "--routes / routes=", "r": "--routes / routes=",
    "additional-files": "additional_files=", "a": "additional_files=", "begin": "--begin / begin=",
    "b": "--begin / begin=", "end": "--horizon / horizon=", "e": "--horizon / horizon=",
    "configuration-file": "--sumocfg", "c": "--sumocfg", "seed": "the run's --seed",
    "tripinfo-output": "tripinfo=true (kept in the export)", "emission-output": "emissions=true (kept in the export)",
    "step-length": "nothing: the env steps SUMO in whole seconds",
}
_OPTION = re.compile(r"^--?([A-Za-z][A-Za-z0-9._-]*)(=.*)?$")
#: the env's SUMO defaults that ``sumo_args`` may override (option name -> value)
SUMO_DEFAULTS = {"no-step-log": "true", "no-warnings": "true", "duration-log.disable": "true", "time-to-teleport": "300"}
#: teleport reasons: metric suffix -> SUMO's ``stats.teleports.<key>``
TELEPORTS = (("jam", "jam"), ("yield", "yield"), ("wrong_lane", "wrongLane"))


@dataclass(frozen=True)
class SumoConfig:
    """What a ``.sumocfg`` says about the inputs and the simulated period (None: not in the file)."""

    path: Path
    net: Path | None
    routes: tuple[Path, ...]
    additional: tuple[Path, ...]
    begin: float | None
    end: float | None


def parse_time(value: str, where: str) -> float:
    """Seconds from ``"25200"``, ``"25200.5"`` or SUMO's ``"7:00:00"`` / ``"1:07:00:00"`` (days first)."""
    text = value.strip()
    try:
        if ":" not in text:
            return float(text)
        parts = [float(p) for p in text.split(":")]
    except ValueError:
        raise SumoInputError(f"{where} is {value!r}, expected seconds or [D:]H:M:S") from None
    if len(parts) not in (3, 4):
        raise SumoInputError(f"{where} is {value!r}, expected seconds or [D:]H:M:S")
    scale = (86400.0, 3600.0, 60.0, 1.0)[4 - len(parts):]
    return float(sum(p * s for p, s in zip(parts, scale)))


def split_files(value: str) -> list[str]:
    """A SUMO file list (commas and/or spaces) as its entries."""
    return [p for p in re.split(r"[,\s]+", value.strip()) if p]


def read_sumocfg(path: str | Path) -> SumoConfig:
    """The inputs and period of a SUMO configuration file; paths relative to its folder, each checked to exist."""
    path = Path(path)
    root = check_xml(path, "sumocfg", ("configuration", "sumoConfiguration"))
    values: dict[str, str] = {}
    for el in root.iter():
        if el.tag in ("net-file", "route-files", "additional-files", "begin", "end") and el.get("value") is not None:
            values[el.tag] = el.get("value", "")
    base = path.resolve().parent

    def files(key: str) -> tuple[Path, ...]:
        out = []
        for name in split_files(values.get(key, "")):
            p = Path(name)
            p = (p if p.is_absolute() else base / p).resolve()
            if not p.is_file():
                raise SumoInputError(f"sumocfg file {path}: {key} {name!r} not found (looked for {p})")
            out.append(p)
        return tuple(out)

    nets = files("net-file")
    if len(nets) > 1:
        raise SumoInputError(f"sumocfg file {path}: net-file names {len(nets)} files, expected one")
    begin = parse_time(values["begin"], f"sumocfg file {path}: begin") if "begin" in values else None
    end = parse_time(values["end"], f"sumocfg file {path}: end") if "end" in values else None
    return SumoConfig(path.resolve(), nets[0] if nets else None, files("route-files"), files("additional-files"),
                      begin, end)


# -- signal programs -----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Program:
    """One ``<tlLogic>`` of a net: its traffic light, program id, type, offset and phases."""

    tls_id: str
    program_id: str
    type: str
    offset: str
    phases: tuple[dict[str, str], ...]


def net_programs(net: str | Path) -> dict[str, Program]:
    """Each traffic light's program as the network reader picks it (``"0"``, else the first by program id)."""
    root = ET.parse(net).getroot()
    by_tls: dict[str, dict[str, Program]] = {}
    for tl in root.iter("tlLogic"):
        prog = Program(tl.get("id", ""), tl.get("programID", "0"), tl.get("type", "static"), tl.get("offset", "0"),
                       tuple(dict(ph.attrib) for ph in tl.iter("phase")))
        by_tls.setdefault(prog.tls_id, {})[prog.program_id] = prog
    return {tid: (ps["0"] if "0" in ps else ps[sorted(ps)[0]]) for tid, ps in by_tls.items()}


def _programs_xml(logics: list[tuple[Program, str, list[dict[str, str]]]]) -> str:
    root = ET.Element("additional")
    for prog, ptype, phases in logics:
        tl = ET.SubElement(root, "tlLogic", id=prog.tls_id, type=ptype,
                           programID=STATIC_ID if ptype == "static" else ACTUATED_ID, offset=prog.offset)
        for ph in phases:
            ET.SubElement(tl, "phase", ph)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def static_programs_xml(programs: dict[str, Program]) -> tuple[str, list[str]] | None:
    """Static copies (program id :data:`STATIC_ID`) of the programs that are not static, and their traffic lights;
    None when every program is static already."""
    todo = [p for p in programs.values() if p.type != "static"]
    if not todo:
        return None
    logics = [(p, "static", [{k: v for k, v in ph.items() if k in ("duration", "state", "name")} for ph in p.phases])
              for p in todo]
    return _programs_xml(logics), [p.tls_id for p in todo]


def _is_green(state: str) -> bool:
    return any(c in "GgsoO" for c in state) and not any(c in "yY" for c in state)


def longest_common_green(states: list[str], durations: list[float], max_red: float) -> float:
    """The largest ``g`` with every link's longest red at most ``max_red`` when each green phase (:func:`_is_green`)
    lasts ``g`` and the others their ``durations`` (module docstring); inf when no link waits through a green."""
    is_green = np.array([_is_green(st) for st in states])
    link_green = np.array([classify(st) >= MINOR for st in states])  # (phases, links)
    fixed = np.where(is_green, 0.0, np.asarray(durations, dtype=np.float64))
    best, P = np.inf, len(states)
    for j in range(link_green.shape[1]):
        red = ~link_green[:, j]
        if red.all() or not red.any():
            continue  # never green (nobody to serve) or never red
        k0 = int(np.flatnonzero(~red)[0])
        a = n = 0.0
        for k in [*range(k0 + 1, P), *range(0, k0 + 1)]:  # from a green of link j, so no run wraps
            if red[k]:
                a, n = a + fixed[k], n + float(is_green[k])
            else:
                if n > 0:
                    best = min(best, (max_red - a) / n)
                a = n = 0.0
    return best


def actuated_programs_xml(programs: dict[str, Program], min_green: float, max_green: float,
                          max_red: float = np.inf) -> str:
    """Actuated programs (program id :data:`ACTUATED_ID`) from each net program's phases: green phases get
    ``minDur = min_green``, ``maxDur = min(max_green, g)`` with ``g`` the :func:`longest_common_green` that keeps
    ``max_red`` (duration clipped into them); the others keep their duration."""
    logics = []
    for p in programs.values():
        states = [ph.get("state", "") for ph in p.phases]
        g = longest_common_green(states, [float(ph.get("duration", "0")) for ph in p.phases], max_red)
        hi = max(min_green, min(max_green, math.floor(g + 1e-9) if math.isfinite(g) else max_green))
        phases = []
        for ph in p.phases:
            out = {"duration": ph.get("duration", "0"), "state": ph.get("state", "")}
            if "name" in ph:
                out["name"] = ph["name"]
            if _is_green(out["state"]):
                d = min(max(float(out["duration"]), min_green), hi)
                out.update(duration=f"{d:g}", minDur=f"{min_green:g}", maxDur=f"{hi:g}")
            phases.append(out)
        logics.append((p, "actuated", phases))
    return _programs_xml(logics)


# -- SUMO options ------------------------------------------------------------------------------------------------
def sumo_arg_tokens(text: str | None) -> list[str]:
    """``--sumo-args`` as tokens; an option the env sets itself is a one-line error naming how to set it."""
    if not text:
        return []
    try:
        tokens = shlex.split(str(text))
    except ValueError as e:
        raise SumoInputError(f"--sumo-args {text!r}: cannot be split into words ({e})") from None
    for name in option_names(tokens):
        if name in RESERVED:
            raise SumoInputError(f"--sumo-args {text!r}: -{'-' if len(name) > 1 else ''}{name} is set by the env; "
                                 f"use {RESERVED[name]}")
    return tokens


def option_names(tokens: list[str]) -> set[str]:
    """The SUMO option names among ``tokens`` (``--time-to-teleport -1`` -> ``{"time-to-teleport"}``)."""
    return {m.group(1) for m in map(_OPTION.match, tokens) if m}


def sumo_command(net: Path, routes: list[Path], begin: int, seed: int, tripinfo: str, emissions: str | None,
                 additional: list[Path], tokens: list[str]) -> list[str]:
    """SUMO's command line: the inputs, ``--begin``, the seed, tripinfo (and emission) output, the env's defaults
    the user's ``tokens`` do not set, the additional files, then the tokens."""
    args = ["sumo", "-n", str(net), "-r", ",".join(map(str, routes)), "--begin", str(begin), "--seed", str(seed),
            "--tripinfo-output", tripinfo]
    given = option_names(tokens)
    for k, v in SUMO_DEFAULTS.items():
        if k not in given:
            args += [f"--{k}", v]
    if emissions is not None:
        args += ["--emission-output", emissions, "--device.emissions.probability", "1"]
    if additional:
        args += ["-a", ",".join(map(str, additional))]
    return args + tokens


@contextmanager
def captured_stderr() -> Iterator[list[str]]:
    """Everything written to file descriptor 2 inside the block (SUMO's C++ messages included), in ``out[0]``."""
    out: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield out
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            out.append(tmp.read().decode(errors="replace"))


def start_error(printed: str, exc: str) -> str:
    """One line from SUMO's ``Error:`` messages at start (else the exception's text)."""
    lines = [" ".join(ln.split()).removeprefix("Error: ") for ln in printed.splitlines()]
    said = " ".join(ln for ln in lines if ln and not ln.startswith("Quitting") and ln != "Possible synonymes:")
    return f"{said} ({exc})" if said and exc not in said else (said or exc)


# -- the env's inputs ---------------------------------------------------------------------------------------
def seconds(name: str, value: Any, low: int) -> int:
    """A whole number of seconds >= ``low`` (``horizon``, ``begin``), or a one-line ConfigError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError("env", name, f"is {value!r}", f"a number of seconds >= {low}") from None
    if not math.isfinite(v) or round(v) < low:
        raise ConfigError("env", name, f"is {value!r}", f"a number of seconds >= {low}")
    return int(round(v))


#: what a missing net or routes path should be (the env's one-line error)
NEED_PATHS = "a path (cps-lirl train traffic --net X.net.xml --routes Y.rou.xml, or --sumocfg X)"


def file_list(value: Any) -> list[str]:
    """A comma list (``"a.rou.xml,b.rou.xml"``), a sequence of paths, a path, or None as a list of paths."""
    if value is None:
        return []
    if isinstance(value, (list, tuple)):
        return [str(v) for v in value]
    return [p.strip() for p in str(value).split(",") if p.strip()]


def apply_sumocfg(sumocfg: str | Path, net: Any, routes: Any, options: dict[str, Any]) -> tuple[Any, Any, dict]:
    """``net``, ``routes`` and the options with the configuration's inputs filled in where not given.

    The net, route files and additional files come from the file unless given; ``begin`` likewise (else 0); the
    horizon, unless given, is the file's ``end - begin`` (else the env's 3600 s). One log line says what came
    from where.
    """
    name = map_name(str(sumocfg))
    cfg = read_sumocfg(resco_sumocfg(name) if name else sumocfg)
    opts = dict(options)
    given = [k for k, v in (("net", net), ("routes", routes), ("additional_files", opts.get("additional_files")),
                            ("begin", opts.get("begin")), ("horizon", opts.get("horizon"))) if v is not None]
    if net is None:
        if cfg.net is None:
            raise SumoInputError(f"sumocfg file {cfg.path} names no net-file; give --net")
        net = cfg.net
    if routes is None:
        if not cfg.routes:
            raise SumoInputError(f"sumocfg file {cfg.path} names no route-files; give --routes")
        routes = [str(r) for r in cfg.routes]
    if opts.get("additional_files") is None and cfg.additional:
        opts["additional_files"] = [str(a) for a in cfg.additional]
    if opts.get("begin") is None:
        opts["begin"] = cfg.begin or 0.0
    if opts.get("horizon") is None and cfg.end is not None:
        if cfg.end <= float(opts["begin"]):
            raise SumoInputError(f"sumocfg file {cfg.path}: end {cfg.end:g} s is not after begin {opts['begin']:g} s; "
                                 "give --horizon")
        opts["horizon"] = cfg.end - float(opts["begin"])
    log.info("sumocfg %s: net %s, routes %s, begin %g s, horizon %s%s", cfg.path, Path(net).name,
             ",".join(Path(r).name for r in file_list(routes)), float(opts["begin"]),
             f"{float(opts['horizon']):g} s" if opts.get("horizon") is not None else "3600 s (the env's default)",
             f" ({', '.join(given)} as given, overriding the file)" if given else "")
    return net, routes, opts


class SignalPrograms(NamedTuple):
    """The programs a run loads: the actuated file, the file the env built (or None) and, for ``fixed-time``,
    the program each traffic light runs; ``note``: the log line saying what was built, or None."""

    additional: Path | None
    generated: Path | None
    programs: dict[str, str]
    note: str | None


def read_tripinfo(path: str | Path) -> tuple[list[float], list[float], list[float], float]:
    """Per arrived vehicle of SUMO's ``tripinfo.xml``: delay (``timeLoss + departDelay``), trip time
    (``duration``), ``waitingTime``; and the summed ``CO2_abs`` of their emission totals [mg]."""
    delay, trip, wait, co2 = [], [], [], 0.0
    for ti in ET.parse(path).getroot().iter("tripinfo"):
        delay.append(float(ti.get("timeLoss", 0)) + float(ti.get("departDelay", 0)))
        trip.append(float(ti.get("duration", 0)))
        wait.append(float(ti.get("waitingTime", 0)))
        em = ti.find("emissions")
        if em is not None:
            co2 += float(em.get("CO2_abs", 0))
    return delay, trip, wait, co2


def signal_programs(signals: str, net: Path, additional: str | Path | None, min_green: float, max_green: float,
                    folder: Path, max_red: float = np.inf) -> SignalPrograms:
    """``actuated``: ``additional``, else ``<net stem>.actuated.add.xml``, else actuated programs built from the
    net's phases into ``folder``. ``fixed-time``: each traffic light's net program; the ones that are not static
    run as static copies written into ``folder``. ``agent``: nothing."""
    if signals == "actuated":
        add = Path(additional) if additional else net.with_name(net.name.replace(".net.xml", ".actuated.add.xml"))
        if add.is_file():
            return SignalPrograms(add.resolve(), None, {}, None)
        if additional:
            raise SumoInputError(f"actuated programs file {add} not found (give additional=PATH, or none to build "
                                 "them from the net's phases)")
        gen = atomic_write_text(folder / "actuated.generated.add.xml",
                                actuated_programs_xml(net_programs(net), min_green, max_green, max_red))
        return SignalPrograms(gen, gen, {}, f"actuated: no {add.name}; built actuated programs from the net's phases "
                              f"(green phases minDur {min_green:g} s, maxDur up to {max_green:g} s, kept within max_red "
                              f"{max_red:g} s) in {gen} (the export keeps a copy)")
    if signals != "fixed-time":
        return SignalPrograms(None, None, {}, None)
    progs = net_programs(net)
    programs = {tid: p.program_id for tid, p in progs.items()}
    made = static_programs_xml(progs)
    if made is None:
        return SignalPrograms(None, None, programs, None)
    text, tls = made
    gen = atomic_write_text(folder / "static.generated.add.xml", text)
    programs.update({tid: STATIC_ID for tid in tls})
    kinds = "/".join(sorted({progs[t].type for t in tls}))
    return SignalPrograms(None, gen, programs, f"fixed-time: {len(tls)} of {len(progs)} traffic lights of {net.name} "
                          f"have {kinds} programs; run as static with their phase durations ({gen})")


__all__ = [
    "ACTUATED_ID", "NEED_PATHS", "Program", "RESERVED", "STATIC_ID", "SUMO_DEFAULTS", "SignalPrograms", "SumoConfig",
    "TELEPORTS", "actuated_programs_xml", "apply_sumocfg", "captured_stderr", "file_list", "longest_common_green",
    "net_programs", "option_names", "parse_time", "read_sumocfg", "read_tripinfo", "seconds", "signal_programs",
    "split_files", "start_error", "static_programs_xml", "sumo_arg_tokens", "sumo_command",
]
