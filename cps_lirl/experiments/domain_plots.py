"""The per-run figures of every domain, drawn from an exported record alone (``cps-lirl evaluate ... --export DIR``).

:func:`figures` reads what the directory holds and returns ``(title, figure)`` pairs; ``cps-lirl plot PATH`` writes
them as files and the comparison's HTML report embeds them. The figures are ``matplotlib.figure.Figure`` objects
made without pyplot (no global state, nothing to close).

* assembly (``schedule.json``): a Gantt chart, one row per workcell, one bar ``[start, end]`` per operation coloured
  by job (``job/op`` written where it fits, interrupted operations hatched), the makespan ``max end`` marked;
  the energy per workcell, the sum of its operations' ``energy`` (the holding energy of idle workcells is the
  episode's ``energy_holding``, not attributed to one).
* traffic (``signals.csv``, ``metrics.json``, ``timeseries.csv``): the mean waiting time of the vehicles on the
  approach lanes and the halting / approach / network vehicles over the simulated time (one sample per 10 s);
  the signal states per controlled link and second of up to ``max_intersections`` intersections, in SUMO's
  colours (``G`` / ``g`` green, ``y`` yellow, ``r`` red, ``u`` red-yellow, ``s`` green right-turn, ``o`` / ``O`` off);
  per intersection (``metrics.json``'s ``per_light``) its delay and its mean and largest queue as bars; and the
  phase timeline, the network's ``queue`` over time above one row per light with one bar per run of equal states
  (each green state in its own colour, yellow and all-red clearance).
* evgrid (``feeder.csv``, ``charging.csv``, ``sessions.csv``, ``limits.json``, ``station.json``): the transformer's
  active power ``P`` and apparent power ``S = sqrt(P^2 + Q^2)`` against its rating (kVA); the lowest (and highest)
  bus voltage against the band; the power per charger, stacked; per car that arrived in the episode the energy
  requested against the energy delivered, ``sum over its charging.csv rows of power_kw * step_minutes / 60``:
  fully charged (within ``CHARGED_TOL_KWH``), left charged in part, left never plugged in, or still there at the
  episode's end (``departure >= steps * step_minutes``).
* platform (``episode.csv``): the player's path (height against position after each decision, coloured by the
  chosen action), the position and the action's parameter per decision. The record has no velocity.

Times on the axes are clocks where the record has them: traffic seconds from the start of the simulation,
evgrid ``step * step_minutes`` from midnight (``station.json``'s ``time.step_minutes``).
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

from cps_lirl.errors import ConfigError, UserError

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

log = logging.getLogger(__name__)

FORMATS = ("png", "svg")

#: SUMO's signal state letters and the colour each is drawn in
STATE_COLOURS = {"G": "#008000", "g": "#7ccd7c", "s": "#9b59b6", "y": "#ffd700", "Y": "#ffd700", "u": "#ff8c00",
                 "r": "#d62728", "R": "#d62728", "o": "#bdbdbd", "O": "#7f7f7f"}
STATE_NAMES = {"G": "green (priority)", "g": "green (yield)", "s": "green right-turn", "y": "yellow",
               "u": "red-yellow", "r": "red", "o": "off, blinking", "O": "off"}
#: a car within this of its request is fully charged [kWh] (charging.csv has power to 1e-6 kW)
CHARGED_TOL_KWH = 1e-3


def _blank(width: float, height: float) -> "Figure":
    try:
        from matplotlib.figure import Figure  # lazy: optional extra [plot]
    except ImportError:
        raise UserError("plotting needs matplotlib: pip install 'cps-lirl[plot]'") from None
    return Figure(figsize=(width, height), layout="constrained")


def _figure(width: float, height: float, rows: int = 1, sharex: bool = True) -> tuple["Figure", list]:
    fig = _blank(width, height)
    axes = fig.subplots(rows, 1, sharex=sharex, squeeze=False)[:, 0]
    return fig, list(axes)


def figure_bytes(fig: "Figure", fmt: str = "png") -> bytes:
    """A figure as PNG (120 dpi) or SVG bytes (no date in the SVG: the same figure gives the same file)."""
    if fmt not in FORMATS:
        raise UserError(f"plot: format {fmt!r} (allowed: {', '.join(FORMATS)})")
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=120, metadata={"Date": None} if fmt == "svg" else None)
    return buf.getvalue()


def slug(title: str) -> str:
    """A figure's file name stem: lower case, runs of other characters as one ``-``."""
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


# -- reading ------------------------------------------------------------------------------------------------------
def _rows(path: Path) -> list[dict[str, str]]:
    try:
        with path.open(newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise UserError(f"plot: cannot read {path}: {e.strerror}") from None


def _json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except OSError as e:
        raise UserError(f"plot: cannot read {path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise UserError(f"plot: {path} is not JSON ({e.msg}, line {e.lineno})") from None


def _col(rows: list[dict[str, str]], key: str, path: Path, kind: Callable = float) -> np.ndarray:
    try:
        return np.array([kind(r[key]) for r in rows], dtype=float)
    except KeyError:
        raise UserError(f"plot: {path} has no column {key!r}") from None
    except (TypeError, ValueError):
        raise UserError(f"plot: {path} column {key!r} has a value that is not a number") from None


def _clock_axis(ax, span_s: float, label: str) -> None:
    """x in seconds, ticks at a round step (at most about 8) written ``h:mm`` (``h:mm:ss`` below a minute)."""
    from matplotlib.ticker import FuncFormatter, MultipleLocator  # lazy: optional extra [plot]

    steps = (1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400)
    step = next((s for s in steps if span_s / s <= 8), steps[-1])
    ax.xaxis.set_major_locator(MultipleLocator(step))

    def fmt(x: float, _pos: Any) -> str:
        t = int(round(x))
        h, m, s = t // 3600, t % 3600 // 60, t % 60
        return f"{h}:{m:02d}:{s:02d}" if step < 60 else f"{h}:{m:02d}"

    ax.xaxis.set_major_formatter(FuncFormatter(fmt))
    ax.set_xlabel(label + (" [h:mm:ss]" if step < 60 else " [h:mm]"))


# -- assembly -----------------------------------------------------------------------------------------------------
def assembly_figures(d: Path) -> list[tuple[str, "Figure"]]:
    """Gantt chart per workcell and energy per workcell, from ``schedule.json`` (robot.json: the workcell count)."""
    sched = _json(d / "schedule.json")
    ops = sched.get("operations") if isinstance(sched, dict) else None
    if not isinstance(ops, list):
        raise UserError(f"plot: {d / 'schedule.json'} has no 'operations' list")
    cells = max((int(o["robot"]) for o in ops), default=-1) + 1
    if (d / "robot.json").is_file():
        cells = max(cells, len(_json(d / "robot.json").get("workcells", [])))
    cells = max(cells, 1)
    jobs = max((int(o["job"]) for o in ops), default=-1) + 1
    makespan = max((float(o["end"]) for o in ops), default=0.0)
    name = sched.get("scenario", "assembly")
    from matplotlib import colormaps  # lazy: optional extra [plot]

    cmap = colormaps["tab20"]
    colour = [cmap(int(o["job"]) % 20) for o in ops]

    fig, (ax,) = _figure(11, 1.2 + 0.55 * cells)
    ax.barh([int(o["robot"]) for o in ops], [float(o["end"]) - float(o["start"]) for o in ops],
            left=[float(o["start"]) for o in ops], height=0.7, color=colour, edgecolor="white", linewidth=0.5,
            hatch=[("//" if o.get("interrupted") else None) for o in ops], label="operations")
    span = max(makespan, 1e-9) * 1.06
    ax.set_xlim(0, span)
    width_pt = fig.get_figwidth() * 72 * 0.85  # the axes' width, about
    for o in ops:
        text = f"{o['job']}/{o['op']}"
        dur = float(o["end"]) - float(o["start"])
        if dur / span * width_pt > 0.62 * 7 * len(text) + 2:
            ax.text(float(o["start"]) + dur / 2, int(o["robot"]), text, ha="center", va="center", fontsize=7)
    ax.axvline(makespan, color="k", ls="--", lw=1)
    ax.set_yticks(range(cells), [f"workcell {r}" for r in range(cells)])
    ax.set_ylim(cells - 0.5, -0.5)
    ax.set_xlabel("time [s]")
    ax.set_title(f"{name}: {len(ops)} operations of {jobs} jobs, makespan {makespan:.1f} s (dashed) "
                 "(colour: job; label job/op; hatched: interrupted)", fontsize=10)
    ax.grid(axis="x", alpha=0.3)

    energy = np.zeros(cells)
    count = np.zeros(cells, dtype=int)
    for o in ops:
        energy[int(o["robot"])] += float(o["energy"])
        count[int(o["robot"])] += 1
    fig2, (ax2,) = _figure(7, 4)
    unit, scale = ("kJ", 1e3) if energy.max(initial=0.0) >= 1e4 else ("J", 1.0)
    bars = ax2.bar(range(cells), energy / scale, color="#4c72b0", label="operations' energy")
    ax2.bar_label(bars, [f"{n} ops" for n in count], fontsize=8)
    ax2.set_xticks(range(cells), [f"workcell {r}" for r in range(cells)])
    ax2.set_ylabel(f"energy of its operations [{unit}]")
    hold = sched.get("energy_holding")
    extra = f"; holding (idle workcells) {float(hold) / 1e3:.1f} kJ" if hold is not None else ""
    ax2.set_title(f"{name}: energy per workcell (total {float(sched.get('energy', energy.sum())) / 1e3:.1f} kJ"
                  f"{extra})", fontsize=10)
    ax2.grid(axis="y", alpha=0.3)
    return [("Schedule per workcell", fig), ("Energy per workcell", fig2)]


# -- traffic ------------------------------------------------------------------------------------------------------
def traffic_figures(d: Path, max_intersections: int = 4) -> list[tuple[str, "Figure"]]:
    """Waiting and queue over time (``timeseries.csv``, when the record has it) and the signal states."""
    meta = _json(d / "metrics.json") if (d / "metrics.json").is_file() else {}
    name = meta.get("scenario", "traffic")
    m = meta.get("metrics") or {}
    out: list[tuple[str, "Figure"]] = []
    horizon = float(meta.get("horizon_s") or 0)
    ts_path = d / "timeseries.csv"
    if ts_path.is_file():
        rows = _rows(ts_path)
        t = _col(rows, "time", ts_path)
        span = max(horizon, float(t.max()) if len(t) else 0.0, 1.0)
        fig, (a1, a2) = _figure(10, 5.5, rows=2)
        a1.plot(t, _col(rows, "mean_waiting_s", ts_path), color="#d62728", label="mean waiting (approach lanes)")
        a1.set_ylabel("waiting time [s]")
        delay = f", trip delay {m['delay']:.1f} s" if "delay" in m else ""
        a1.set_title(f"{name}: waiting and queue{delay}"
                     + (f", mean queue {m['queue']:.2f} veh/intersection" if "queue" in m else ""), fontsize=10)
        a2.plot(t, _col(rows, "halting", ts_path), color="#d62728", label="halting (approach lanes)")
        a2.plot(t, _col(rows, "approach_vehicles", ts_path), color="#1f77b4", label="on the approach lanes")
        a2.plot(t, _col(rows, "vehicles", ts_path), color="#7f7f7f", lw=1, label="in the network")
        a2.set_ylabel("vehicles")
        for ax in (a1, a2):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="upper left")
        a2.set_xlim(0, span)
        _clock_axis(a2, span, "simulated time")
        out.append(("Waiting and queue", fig))
    else:
        log.info("%s has no timeseries.csv (an export before it was added): no waiting / queue figure", d)

    sig_path = d / "signals.csv"
    rows = _rows(sig_path)
    by_tls: dict[str, list[tuple[int, str]]] = {}
    for r in rows:
        try:
            t = int(r["time"])
            if t >= 0:  # rows before 0: a warm-up's programs, before the episode's begin_s (the figures' time 0)
                by_tls.setdefault(r["tls_id"], []).append((t, r["state"]))
        except (KeyError, ValueError):
            raise UserError(f"plot: {sig_path} needs columns time (integer seconds), tls_id, state") from None
    if not by_tls:
        raise UserError(f"plot: {sig_path} has no signal states")
    shown = list(by_tls)[:max_intersections]
    letters = list(STATE_COLOURS)
    code = {c: i for i, c in enumerate(letters)}
    from matplotlib.colors import ListedColormap  # lazy: optional extra [plot]
    from matplotlib.patches import Patch  # lazy: optional extra [plot]

    cmap = ListedColormap([STATE_COLOURS[c] for c in letters])
    t_end = max(t for series in by_tls.values() for t, _ in series) + 1
    links = [max(len(s) for _, s in by_tls[tid]) for tid in shown]
    fig, axes = _figure(10, 1.3 + sum(0.05 * n + 0.7 for n in links), rows=len(shown))
    seen: set[str] = set()
    for ax, tid, n in zip(axes, shown, links):
        img = np.full((n, t_end), np.nan)
        for t, s in by_tls[tid]:
            img[: len(s), t] = [code.get(c, code["O"]) for c in s]
            seen.update(s)
        ax.imshow(img, aspect="auto", interpolation="nearest", cmap=cmap, vmin=-0.5, vmax=len(letters) - 0.5,
                  extent=(0, t_end, n - 0.5, -0.5))
        ax.set_ylabel(tid, rotation=0, ha="right", va="center", fontsize=8)
        ax.set_yticks([0, n - 1] if n > 1 else [0], ["link 0", f"link {n - 1}"] if n > 1 else ["link 0"],
                      fontsize=6)
    axes[0].set_title(f"{name}: signal state per link and second ({len(shown)} of {len(by_tls)} intersections)",
                      fontsize=10)
    fig.legend(handles=[Patch(color=STATE_COLOURS[c], label=f"{c} {STATE_NAMES[c]}") for c in STATE_NAMES
                        if c in seen], fontsize=7, ncol=4, loc="outside lower center")
    _clock_axis(axes[-1], t_end, "simulated time")
    out.append(("Signal phases", fig))
    per_light = m.get("per_light")
    if isinstance(per_light, dict) and per_light:
        out.append(("Per intersection", _per_light_figure(name, per_light)))
    else:
        log.info("%s/metrics.json has no per_light metrics (an export before they were added): no per-intersection "
                 "figure", d)
    out.append(("Phase timeline", _timeline_figure(name, by_tls, d, ts_path)))
    return out


#: the colours of a light's green states in the phase timeline, its most shown state first
PHASE_COLOURS = ("#1f77b4", "#2ca02c", "#9467bd", "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f",
                 "#aec7e8", "#98df8a", "#c5b0d5", "#9edae5")
#: clearance in the phase timeline: a state with a yellow (``y``, ``u``), and one with neither yellow nor green
CLEARANCE_COLOURS = {"yellow": "#ffd700", "red": "#d62728"}


def state_kind(state: str) -> str:
    """``green`` (some link ``G``, ``g`` or ``s`` and none yellow), ``yellow`` (some ``y``, ``Y``, ``u``) or ``red``."""
    if any(c in "yYu" for c in state):
        return "yellow"
    return "green" if any(c in "Ggs" for c in state) else "red"


def state_runs(series: list[tuple[int, str]]) -> list[tuple[int, int, str]]:
    """``(start, seconds, state)`` per run of equal states of one light's ``(time, state)`` rows."""
    runs: list[tuple[int, int, str]] = []
    for t, st in series:
        if runs and runs[-1][2] == st and runs[-1][0] + runs[-1][1] == t:
            runs[-1] = (runs[-1][0], runs[-1][1] + 1, st)
        else:
            runs.append((t, 1, st))
    return runs


def _per_light_figure(name: str, per_light: dict[str, dict[str, Any]]) -> "Figure":
    """Per light: its delay (time lost on its approaches per vehicle through it) and its mean and largest queue."""
    ids = list(per_light)
    x = np.arange(len(ids))
    fig, (a1, a2) = _figure(max(6.0, 0.45 * len(ids) + 2), 5.5, rows=2)
    delay = [float(per_light[i].get("delay", 0.0)) for i in ids]
    a1.bar(x, delay, color="#d62728", label="delay (time loss on the approaches per vehicle served)")
    a1.set_ylabel("delay [s/veh]")
    a1.set_title(f"{name}: per intersection", fontsize=10)
    w = 0.4
    a2.bar(x - w / 2, [float(per_light[i].get("queue", 0.0)) for i in ids], w, color="#1f77b4", label="mean queue")
    a2.bar(x + w / 2, [float(per_light[i].get("queue_max", 0.0)) for i in ids], w, color="#aec7e8",
           label="largest queue")
    a2.set_ylabel("halting vehicles")
    a2.set_xticks(x, ids, rotation=60 if len(ids) > 8 else 0, ha="right" if len(ids) > 8 else "center", fontsize=7)
    for ax in (a1, a2):
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=8, loc="upper left")
    return fig


def _timeline_figure(name: str, by_tls: dict[str, list[tuple[int, str]]], d: Path, ts_path: Path) -> "Figure":
    """The network's queue over time (``timeseries.csv``, when there) above each light's phases: one row per light,
    one bar per run of equal states, its green states coloured by how much they were shown, clearance in yellow /
    red (see :func:`state_kind`)."""
    from matplotlib.patches import Patch  # lazy: optional extra [plot]

    ids = list(by_tls)
    has_ts = ts_path.is_file()
    fig = _blank(10, 2.2 + 0.28 * len(ids) + (1.8 if has_ts else 0))
    grid = fig.add_gridspec(2 if has_ts else 1, 1, height_ratios=[1.8, 0.28 * len(ids) + 0.6] if has_ts else [1])
    qa = fig.add_subplot(grid[0]) if has_ts else None
    ax = fig.add_subplot(grid[-1], sharex=qa)
    t_end = max(t for series in by_tls.values() for t, _ in series) + 1
    if qa is not None:
        rows = _rows(ts_path)
        qa.plot(_col(rows, "time", ts_path), _col(rows, "queue", ts_path), color="#d62728",
                label="queue (halting on the approach lanes per intersection)")
        qa.set_ylabel("veh / intersection")
        qa.grid(alpha=0.3)
        qa.legend(fontsize=8, loc="upper left")
        qa.set_title(f"{name}: queue and phases", fontsize=10)
        qa.tick_params(labelbottom=False)
    else:
        ax.set_title(f"{name}: phases", fontsize=10)
    for row, tid in enumerate(ids):
        runs = state_runs(by_tls[tid])
        shown: dict[str, int] = {}
        for _, n, st in runs:
            if state_kind(st) == "green":
                shown[st] = shown.get(st, 0) + n
        rank = {st: k for k, st in enumerate(sorted(shown, key=lambda s: -shown[s]))}
        for kind in ("green", "yellow", "red"):
            segs = [(t0, n) for t0, n, st in runs if state_kind(st) == kind]
            if not segs:
                continue
            colours = ([PHASE_COLOURS[rank[st] % len(PHASE_COLOURS)] for _, _, st in runs if state_kind(st) == kind]
                       if kind == "green" else CLEARANCE_COLOURS[kind])
            ax.broken_barh(segs, (row - 0.4, 0.8), facecolors=colours, label=f"{tid} {kind}")
    ax.set_yticks(range(len(ids)), ids, fontsize=7)
    ax.set_ylim(len(ids) - 0.5, -0.5)
    ax.set_xlim(0, t_end)
    _clock_axis(ax, t_end, "simulated time")
    fig.legend(handles=[Patch(color=PHASE_COLOURS[0], label="green: the light's most shown green state"),
                        Patch(color=PHASE_COLOURS[1], label="its second, ..."),
                        Patch(color=CLEARANCE_COLOURS["yellow"], label="yellow / red-yellow"),
                        Patch(color=CLEARANCE_COLOURS["red"], label="all red")],
               fontsize=7, ncol=4, loc="outside lower center")
    return fig


# -- evgrid -------------------------------------------------------------------------------------------------------
def evgrid_figures(d: Path) -> list[tuple[str, "Figure"]]:
    """Transformer power, bus voltage, power per charger and the cars' energy, from the evgrid export."""
    feeder_path, charging_path = d / "feeder.csv", d / "charging.csv"
    feeder = _rows(feeder_path)
    limits = _json(d / "limits.json") if (d / "limits.json").is_file() else {}
    meta = _json(d / "metrics.json") if (d / "metrics.json").is_file() else {}
    station = _json(d / "station.json") if (d / "station.json").is_file() else {}
    name = meta.get("scenario") or station.get("name") or "evgrid"
    step_min = (station.get("time") or {}).get("step_minutes")
    steps = _col(feeder, "step", feeder_path)
    n_steps = int(steps.max()) + 1 if len(steps) else 0
    if step_min is not None:
        dt_s = float(step_min) * 60.0
        x_of = lambda k: np.asarray(k, dtype=float) * dt_s  # noqa: E731
    else:
        log.info("%s has no station.json with time.step_minutes: time in steps, no car energies", d)
        x_of = lambda k: np.asarray(k, dtype=float)  # noqa: E731

    def time_axis(ax) -> None:
        span = max(n_steps, 1)
        if step_min is not None:
            ax.set_xlim(0, span * dt_s)
            _clock_axis(ax, span * dt_s, "time of day")
        else:
            ax.set_xlim(0, span)
            ax.set_xlabel("step")

    out: list[tuple[str, "Figure"]] = []
    p_kw = _col(feeder, "transformer_kw", feeder_path)
    q_kvar = _col(feeder, "transformer_kvar", feeder_path)
    x = x_of(np.append(steps, steps[-1] + 1)) if len(steps) else np.zeros(1)
    fig, (ax,) = _figure(10, 4)
    ax.stairs(p_kw, x, color="#1f77b4", label="transformer P [kW]", baseline=None)
    ax.stairs(np.hypot(p_kw, q_kvar), x, color="#ff7f0e", label="transformer S [kVA]", baseline=None)
    rating = limits.get("transformer_kva")
    if rating is not None:
        ax.axhline(float(rating), color="k", ls="--", lw=1, label=f"rating {float(rating):g} kVA")
    ax.set_ylabel("power")
    ax.set_title(f"{name}: station power at the transformer", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    time_axis(ax)
    out.append(("Station power", fig))

    fig, (ax,) = _figure(10, 4)
    ax.stairs(_col(feeder, "min_voltage_pu", feeder_path), x, color="#d62728", label="lowest bus voltage",
              baseline=None)
    ax.stairs(_col(feeder, "max_voltage_pu", feeder_path), x, color="#9467bd", lw=0.8, alpha=0.7,
              label="highest bus voltage", baseline=None)
    band = limits.get("voltage_pu")
    if band is not None and len(band) == 2:
        ax.axhline(float(band[0]), color="k", ls="--", lw=1, label=f"band [{float(band[0]):g}, {float(band[1]):g}] pu")
        ax.axhline(float(band[1]), color="k", ls="--", lw=1)
    ax.set_ylabel("voltage [pu]")
    ax.set_title(f"{name}: bus voltage against its band", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    time_axis(ax)
    out.append(("Bus voltage", fig))

    charging = _rows(charging_path)
    chargers = list(dict.fromkeys(r["charger"] for r in charging)) if charging else []
    if charging and "charger" not in charging[0]:
        raise UserError(f"plot: {charging_path} has no column 'charger'")
    c_ix = {c: i for i, c in enumerate(chargers)}
    power = np.zeros((len(chargers), n_steps))
    c_steps = _col(charging, "step", charging_path, int).astype(int)
    c_power = _col(charging, "power_kw", charging_path)
    for r, k, p in zip(charging, c_steps, c_power):
        if 0 <= k < n_steps:
            power[c_ix[r["charger"]], k] = p
    fig, (ax,) = _figure(10, 4.5)
    from matplotlib import colormaps  # lazy: optional extra [plot]

    cmap = colormaps["tab20"]
    base = np.zeros(n_steps)
    for i, c in enumerate(chargers):
        if power[i].any():
            ax.fill_between(x, np.append(base, base[-1:]), np.append(base + power[i], (base + power[i])[-1:]),
                            step="post", color=cmap(i % 20), lw=0, label=c)
        base = base + power[i]
    ax.set_ylabel("charging power [kW]")
    ax.set_title(f"{name}: power per charger, stacked ({len(chargers)} chargers; peak {base.max(initial=0):.1f} kW)",
                 fontsize=10)
    ax.grid(alpha=0.3)
    if ax.collections:
        ax.legend(fontsize=7, ncol=max(1, math.ceil(len(ax.collections) / 6)), loc="upper left")
    time_axis(ax)
    out.append(("Power per charger", fig))

    sessions_path = d / "sessions.csv"
    if step_min is not None and sessions_path.is_file():
        out.append(("Cars served", _cars_figure(name, charging, c_steps, c_power, _rows(sessions_path),
                                                sessions_path, float(step_min), n_steps)))
    return out


def _cars_figure(name: str, charging: list[dict[str, str]], c_steps: np.ndarray, c_power: np.ndarray,
                 sessions: list[dict[str, str]], path: Path, step_min: float, n_steps: int) -> "Figure":
    """Per car that arrived in the episode (``arrival`` [min] < steps * step_minutes): requested against delivered."""
    delivered: dict[str, float] = {}
    for r, p in zip(charging, c_power):
        if r.get("vehicle"):
            delivered[r["vehicle"]] = delivered.get(r["vehicle"], 0.0) + p * step_min / 60.0
    arrival = _col(sessions, "arrival", path)
    departure = _col(sessions, "departure", path)
    requested = _col(sessions, "energy_kwh", path)
    cars = [i for i in np.argsort(arrival, kind="stable") if arrival[i] < n_steps * step_min]
    ids = [sessions[i]["session_id"] for i in cars]
    req = requested[cars]
    got = np.array([delivered.get(v, 0.0) for v in ids])
    plugged = np.array([v in delivered for v in ids], dtype=bool)
    full = got >= req - CHARGED_TOL_KWH
    staying = departure[cars] >= n_steps * step_min  # still at the station when the episode ended
    kind = np.where(full, 0, np.where(staying, 3, np.where(plugged, 1, 2)))
    colours = ("#2ca02c", "#ff7f0e", "#d62728", "#9e9e9e")
    labels = ("fully charged", "unsatisfied: left charged in part", "unsatisfied: left never plugged in",
              "not full, still there at the end")
    fig, (ax,) = _figure(max(7.0, min(14.0, 3 + 0.12 * len(cars))), 4.5)
    pos = np.arange(len(cars))
    ax.bar(pos, got, width=0.8, color=[colours[k] for k in kind], label="delivered")
    ax.bar(pos, req, width=0.8, color="none", edgecolor="k", lw=0.6, label="requested", zorder=3)
    from matplotlib.patches import Patch  # lazy: optional extra [plot]

    fig.legend(handles=[Patch(facecolor="none", edgecolor="k", label="requested")]
               + [Patch(color=colours[k], label=f"delivered, {labels[k]} ({int(np.sum(kind == k))})")
                  for k in range(4) if np.any(kind == k)], fontsize=8, ncol=3, loc="outside lower center")
    ax.set_xlabel("car, in order of arrival")
    ax.set_ylabel("energy [kWh]")
    if len(cars) <= 40:
        ax.set_xticks(pos, ids, rotation=90, fontsize=6)
    ax.set_xlim(-0.6, max(len(cars), 1) - 0.4)
    ax.set_title(f"{name}: {len(cars)} cars arrived; delivered {got.sum():.1f} of {req.sum():.1f} kWh requested",
                 fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    return fig


# -- platform -----------------------------------------------------------------------------------------------------
def platform_figures(d: Path) -> list[tuple[str, "Figure"]]:
    """The player's path and, per decision, its position and the chosen action's parameter."""
    path = d / "episode.csv"
    rows = _rows(path)
    if not rows:
        raise UserError(f"plot: {path} has no decisions")
    step = _col(rows, "step", path)
    px, py, param = _col(rows, "x", path), _col(rows, "y", path), _col(rows, "param", path)
    actions = [r.get("action", "") for r in rows]
    kinds = list(dict.fromkeys(actions))
    colours = {"run": "#1f77b4", "hop": "#ff7f0e", "leap": "#2ca02c"}
    ret = float(_col(rows, "reward", path).sum())
    fig, (a1, a2, a3) = _figure(9, 7.5, rows=3, sharex=False)
    a1.plot(px, py, color="#7f7f7f", lw=0.8)
    for k in kinds:
        sel = np.array([a == k for a in actions])
        c = colours.get(k)
        a1.scatter(px[sel], py[sel], s=18, color=c, label=k, zorder=3)
        a2.scatter(step[sel], px[sel], s=18, color=c, label=k, zorder=3)
        a3.scatter(step[sel], param[sel], s=18, color=c, label=k, zorder=3)
    a2.plot(step, px, color="#7f7f7f", lw=0.8)
    a1.set_xlabel("position x")
    a1.set_ylabel("height y")
    a1.set_title(f"platform: path after each of {len(rows)} decisions (return {ret:.3f})", fontsize=10)
    a2.set_ylabel("position x")
    a3.set_ylabel("parameter\n(run dx, hop/leap dx)")
    a3.set_xlabel("decision")
    for ax in (a1, a2, a3):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    return [("Trajectory", fig)]


# -- dispatch -----------------------------------------------------------------------------------------------------
#: (the file that marks a domain's record, the domain)
RECORDS = (("schedule.json", "assembly"), ("signals.csv", "traffic"), ("feeder.csv", "evgrid"),
           ("episode.csv", "platform"))


def record_domain(export_dir: Path) -> str:
    """The domain whose exported record ``export_dir`` holds; UserError if none."""
    d = Path(export_dir)
    if not d.is_dir():
        raise UserError(f"plot {d}: no such directory")
    for marker, domain in RECORDS:
        if (d / marker).is_file():
            return domain
    raise UserError(f"plot {d}: no exported record (none of {', '.join(m for m, _ in RECORDS)}; "
                    "write one with cps-lirl evaluate ... --export DIR)")


def figures(export_dir: Path, max_intersections: int = 4) -> list[tuple[str, "Figure"]]:
    """(title, figure) per figure of the domain whose record `export_dir` holds; UserError if none."""
    d = Path(export_dir)
    if isinstance(max_intersections, bool) or not isinstance(max_intersections, int) or max_intersections < 1:
        raise ConfigError("plot", "max_intersections", f"is {max_intersections!r}", "a positive integer")
    domain = record_domain(d)
    if domain == "assembly":
        return assembly_figures(d)
    if domain == "traffic":
        return traffic_figures(d, max_intersections)
    if domain == "evgrid":
        return evgrid_figures(d)
    return platform_figures(d)


__all__ = ["FORMATS", "RECORDS", "figure_bytes", "figures", "record_domain", "slug", "state_kind", "state_runs"]
