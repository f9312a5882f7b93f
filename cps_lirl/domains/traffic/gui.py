"""Replay an exported traffic episode in ``sumo-gui`` (``cps-lirl evaluate ... --gui``), or in plain ``sumo``.

libsumo cannot drive a GUI, so the episode is replayed from its export (``evaluate --export DIR``):

* ``replay.add.xml``: per light, the states it showed (``signals.csv``: one row per light and simulated second,
  what SUMO showed during ``[t, t + 1)``, from SUMO's begin: after a warm-up of ``W`` s from ``t = -W``, the
  programs' states before the take-over) as a static program ``cps_lirl_replay``: one phase per run of equal
  states, its duration the run's length in seconds, ``offset`` = SUMO's begin ``b = begin_s - W`` (SUMO starts a
  program with offset ``o`` at cycle position ``(now - o) mod cycle``, so the first phase starts at ``b``; the
  phases add up to ``W + horizon``, one cycle). Loaded after the episode's own additional files, it is the
  active program.
* ``replay.sumocfg``: the env's own SUMO command line (:func:`~cps_lirl.domains.traffic.sumocfg.sumo_command`:
  the net, route and additional files, ``--begin b``, the episode's SUMO seed, the env's SUMO defaults and the
  run's ``--sumo-args``) with ``--end begin_s + horizon`` and ``--tripinfo-output replay.tripinfo.xml``, written
  by SUMO itself (``--save-configuration``), so every option is spelt as SUMO reads it.

``sumo -c replay.sumocfg`` reproduces the episode's trips (``tests/test_traffic_gui.py``: the same arrived
vehicles, the same tripinfo durations); ``sumo-gui -c replay.sumocfg --start --delay 100`` shows it (0.1 s per
simulated second; the GUI's delay box changes it). Where no display exists (``DISPLAY`` and ``WAYLAND_DISPLAY``
unset) nothing is opened and the command to open it later is returned.

The inputs are read from the export's ``metrics.json`` (``sumo``: the absolute paths of the net, route and
additional files, the SUMO seed of the exported episode, SUMO's begin ``b`` and the warm-up ``W``; ``begin_s``,
the take-over ``b + W``, ``horizon_s``, ``sumo_args``). The replay's tripinfo holds every vehicle SUMO saw arrive,
the warm-up's too (the episode's metrics leave those out; the export's ``tripinfo.xml`` holds them as well). An
export made before the warm-up's states were recorded (``signals.csv`` from ``t = 0`` after a warm-up) is refused
in one line.
"""

from __future__ import annotations

import csv
import json
import os
import shlex
import subprocess
from pathlib import Path
from typing import Any, Callable, Mapping, NamedTuple
from xml.sax.saxutils import quoteattr

from cps_lirl.domains.traffic.sumocfg import sumo_arg_tokens, sumo_command
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_text

#: the replayed program's id, and the files written next to the export
REPLAY_ID = "cps_lirl_replay"
ADDITIONAL, SUMOCFG, TRIPINFO = "replay.add.xml", "replay.sumocfg", "replay.tripinfo.xml"
#: sumo-gui's options beside the configuration: start at once, 100 ms per simulated second
GUI_OPTIONS = ("--start", "--delay", "100")


class Replay(NamedTuple):
    """The files of a replay and the command that opens it in sumo-gui."""

    sumocfg: Path
    additional: Path
    tripinfo: Path
    command: list[str]

    def command_line(self) -> str:
        return shlex.join(self.command)


def sumo_binary(name: str = "sumo") -> Path:
    """``sumo`` or ``sumo-gui`` of the ``eclipse-sumo`` package (``sumo.SUMO_HOME/bin``)."""
    try:
        import sumo  # lazy: optional extra [sumo] (the eclipse-sumo package)
    except ImportError:
        raise UserError(f"{name} comes with the eclipse-sumo package: pip install 'cps-lirl[sumo]'") from None
    path = Path(sumo.SUMO_HOME) / "bin" / name
    if not path.is_file():
        raise UserError(f"{name} not found at {path} (the eclipse-sumo package ships it)")
    return path


def has_display(environ: Mapping[str, str] | None = None) -> bool:
    """Whether a GUI can open: ``DISPLAY`` (X11) or ``WAYLAND_DISPLAY`` set and not empty."""
    env = os.environ if environ is None else environ
    return bool(env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"))


def recorded_runs(signals_csv: Path, first: int = 0) -> dict[str, list[tuple[str, int]]]:
    """Light id -> its runs of equal states ``(state, seconds)`` in time order, from an exported ``signals.csv``
    (every light must have one row per second from ``first``: ``-W`` after a warm-up of ``W`` s, else 0)."""
    states: dict[str, list[str]] = {}
    gap = None
    try:
        with Path(signals_csv).open(newline="") as f:
            for k, r in enumerate(csv.DictReader(f)):
                seq = states.setdefault(r["tls_id"], [])
                if int(r["time"]) != first + len(seq):
                    gap = (k + 2, r["tls_id"], r["time"], first + len(seq))
                    break
                seq.append(r["state"])
    except OSError as e:
        raise UserError(f"replay: cannot read {signals_csv} ({e.strerror})") from None
    except (KeyError, ValueError, TypeError):
        raise UserError(f"replay: {signals_csv} needs columns time (integer seconds), tls_id, state") from None
    if gap is not None:
        raise UserError(f"replay: {signals_csv} row {gap[0]}: light {gap[1]} at t={gap[2]}, expected t={gap[3]} "
                        f"(one row per light and second from {first})")
    if not states:
        raise UserError(f"replay: {signals_csv} has no signal states")
    out: dict[str, list[tuple[str, int]]] = {}
    for tid, seq in states.items():
        runs: list[tuple[str, int]] = []
        for st in seq:
            if runs and runs[-1][0] == st:
                runs[-1] = (st, runs[-1][1] + 1)
            else:
                runs.append((st, 1))
        out[tid] = runs
    return out


def programs_xml(runs: dict[str, list[tuple[str, int]]], begin: float) -> str:
    """The replay's additional file: one static program per light, one phase per recorded run."""
    lines = ["<additional>"]
    for tid, rs in runs.items():
        lines.append(f"    <tlLogic id={quoteattr(tid)} type=\"static\" programID=\"{REPLAY_ID}\" offset=\"{begin:g}\">")
        lines.extend(f"        <phase duration=\"{n}\" state={quoteattr(st)}/>" for st, n in rs)
        lines.append("    </tlLogic>")
    lines.append("</additional>")
    return "\n".join(lines) + "\n"


def _inputs(export_dir: Path) -> dict[str, Any]:
    path = export_dir / "metrics.json"
    try:
        meta = json.loads(path.read_text())
    except OSError:
        raise UserError(f"replay {export_dir}: no metrics.json (an export of a traffic episode: evaluate --export)") \
            from None
    except json.JSONDecodeError as e:
        raise UserError(f"replay: {path} line {e.lineno} column {e.colno}: {e.msg}") from None
    sumo = meta.get("sumo")
    if not isinstance(sumo, dict) or not {"net", "routes", "seed"} <= set(sumo):
        raise UserError(f"replay: {path} has no 'sumo' inputs (net, routes, seed): an export of an older cps-lirl; "
                        "evaluate again with --export")
    for p in [sumo["net"], *sumo["routes"], *sumo.get("additional_files", [])]:
        if not Path(p).is_file():
            raise UserError(f"replay: {p} (named in {path}) not found")
    begin = float(meta.get("begin_s") or 0)  # the take-over time: SUMO's begin when there is no warm-up
    warmup = int(float(sumo.get("warmup_s") or 0))
    return {**sumo, "begin": begin - warmup, "warmup": warmup, "horizon": float(meta["horizon_s"]),
            "sumo_args": meta.get("sumo_args")}


def _first_time(signals_csv: Path) -> int | None:  # the time of the first row (None: no row, or unreadable)
    try:
        with signals_csv.open(newline="") as f:
            row = next(csv.DictReader(f), None)
        return int(row["time"]) if row is not None else None
    except (OSError, KeyError, ValueError, TypeError):
        return None  # recorded_runs says what is wrong


def write_replay(export_dir: str | Path, sumo: Path | None = None) -> Replay:
    """Write ``replay.add.xml`` and ``replay.sumocfg`` into ``export_dir`` (module docstring)."""
    d = Path(export_dir)
    inp = _inputs(d)
    begin, warmup = inp["begin"], inp["warmup"]  # SUMO's begin, and the seconds to the take-over
    end = begin + warmup + inp["horizon"]
    sig = d / "signals.csv"
    if warmup and _first_time(sig) == 0:
        raise UserError(f"replay: {sig} starts at the take-over, without the {warmup} s warm-up's signal states (an "
                        "export of an older cps-lirl); evaluate again with --export")
    runs = recorded_runs(sig, -warmup)
    recorded = {sum(n for _, n in rs) for rs in runs.values()}
    if recorded != {warmup + int(inp["horizon"])}:
        had = f"the warm-up {warmup} s + the episode {inp['horizon']:g} s" if warmup else \
            f"the episode {inp['horizon']:g} s"
        raise UserError(f"replay: {sig} records {sorted(recorded)} s, {had} (an export of an unfinished episode?)")
    add = atomic_write_text(d / ADDITIONAL, programs_xml(runs, begin))
    cfg, tripinfo = d / SUMOCFG, d / TRIPINFO
    args = sumo_command(Path(inp["net"]), [Path(r) for r in inp["routes"]], int(begin), int(inp["seed"]),
                        str(tripinfo), None, [*map(Path, inp.get("additional_files", [])), add],
                        sumo_arg_tokens(inp["sumo_args"]))
    binary = sumo or sumo_binary("sumo")
    cmd = [str(binary), *args[1:], "--end", f"{end:g}", "--save-configuration", str(cfg)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0 or not cfg.is_file():
        said = " ".join((done.stderr or done.stdout).split())
        raise UserError(f"replay: sumo could not write {cfg}: {said or f'exit status {done.returncode}'}")
    gui = binary.with_name("sumo-gui")
    return Replay(cfg, add, tripinfo, [str(gui), "-c", str(cfg), *GUI_OPTIONS])


def show(export_dir: str | Path, environ: Mapping[str, str] | None = None,
         run: Callable[..., Any] = subprocess.run) -> str:
    """Write the replay of ``export_dir`` and open it in sumo-gui (waits until the window is closed), or, with no
    display, only write it. Returns the one line to print; a sumo-gui that fails is a UserError."""
    rep = write_replay(export_dir)
    if not has_display(environ):
        return (f"no display (DISPLAY and WAYLAND_DISPLAY unset): sumo-gui not opened; wrote {rep.sumocfg} and "
                f"{rep.additional}; open it later with: {rep.command_line()}")
    if not Path(rep.command[0]).is_file():
        raise UserError(f"sumo-gui not found at {rep.command[0]} (the eclipse-sumo package ships it); the replay is "
                        f"written: {rep.sumocfg}")
    done = run(rep.command)
    if done.returncode != 0:
        raise UserError(f"sumo-gui exited with status {done.returncode} ({rep.command_line()})")
    return f"sumo-gui closed; the replay stays in {rep.sumocfg} (open it again with: {rep.command_line()})"


__all__ = ["ADDITIONAL", "REPLAY_ID", "Replay", "SUMOCFG", "TRIPINFO", "has_display", "programs_xml", "recorded_runs",
           "show", "sumo_binary", "write_replay"]
