"""Where a traffic episode begins: a random start window and a warm-up (``--env-opt start_window=S``, ``warmup=W``).

An episode's SUMO run starts at ``begin + u``, ``u`` a whole number of seconds drawn uniformly from
``{0, ..., S}`` by the reset's generator (``reset(seed=...)``: the same seed gives the same ``u``; ``S = 0`` draws
nothing, so the default runs' random streams are unchanged). SUMO then runs ``W`` seconds with the programs it
starts with (the net's own program; ``fixed-time`` / ``actuated``: the run's programs) before the env's clock starts
and the agents take over at ``t0 = begin + u + W`` (``begin_s`` in ``info`` at reset and in the metrics). Over the
episode SUMO runs ``[begin + u, t0 + horizon]``; the route files' demand should cover it:
:func:`check_demand` warns (it does not fail) when, with a window or a warm-up, ``begin + S + W + horizon`` is more
than a minute past the last departure, or when the run ends before the first one.

What the metrics count of a warm-up: SUMO simulates it in full (its vehicles depart, queue and arrive), but the
episode's trip metrics (``delay``, ``trip_time``, ``waiting_time``, ``arrived``, ``throughput``, ``co2_kg``) are
over the vehicles that arrive after ``t0`` (a vehicle that departed during the warm-up counts with its whole trip);
``warmup_arrived`` says how many arrived during it and were left out; teleports during it are left out too; the
signal rules are monitored from ``t0`` (the warm-up is the programs', not the agents').

What the record keeps of a warm-up: :func:`warm_up` reads each light's state after every one of its seconds, the
state SUMO showed during ``[s, s + 1)`` (a program's switch due at ``s`` is applied at the start of the step from
``s``, as the env's program modes read it), and the export writes these ``W`` seconds into ``signals.csv`` at
times ``-W .. -1`` (the time column counts from ``t0``), so the record covers SUMO's run from its begin and the
episode replays from it (:mod:`cps_lirl.domains.traffic.gui`).

At the take-over (agents, ``warmup > 0``) each light clears what its program was showing: links green or yellow
at ``t0`` show yellow for the light's yellow time, then every link is red for its all-red time, and the light's
first decision falls on the first grid time after that (:func:`takeover`); without a warm-up the lights start
all-red, as before.
"""

from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any, Callable, NamedTuple

from cps_lirl.domains.traffic.network import YELLOW, SumoInputError, classify
from cps_lirl.domains.traffic.sumocfg import parse_time

log = logging.getLogger(__name__)

#: seconds an episode may run past the last departure without a warning (the gaps between departures)
DEMAND_SLACK_S = 60
_FLOWS = ("flow", "personFlow", "containerFlow")
_SINGLE = ("vehicle", "trip", "person", "container")


class Demand(NamedTuple):
    """The route files' departures: the first and the last [s] (``last`` inf: a flow without an end)."""

    first: float
    last: float


def demand_span(paths: list[Path]) -> Demand | None:
    """The first and last departure over the route files (vehicles, trips, persons: ``depart``; flows: ``begin``
    and ``end``); None when no departure has a time (``depart="triggered"`` only)."""
    first, last = math.inf, -math.inf
    for path in paths:
        for _, el in ET.iterparse(path):
            if el.tag in _SINGLE:
                try:
                    t = parse_time(el.get("depart", ""), "depart")
                except SumoInputError:  # triggered, containerTriggered, ...: no time of its own
                    t = None
                if t is not None:
                    first, last = min(first, t), max(last, t)
            elif el.tag in _FLOWS:
                b = parse_time(el.get("begin", "0"), f"{el.tag} begin")
                e = parse_time(el.get("end"), f"{el.tag} end") if el.get("end") is not None else math.inf
                first, last = min(first, b), max(last, e)
            if el.tag in (*_SINGLE, *_FLOWS):
                el.clear()
    return None if first == math.inf else Demand(first, last)


def check_demand(paths: list[Path], begin: int, start_window: int, warmup: int, horizon: int) -> str | None:
    """The warning (logged, and returned) when an episode may run past the demand, or None.

    Past the last departure: checked with a window or a warm-up (the training options that move the episode; a
    plain ``begin`` and ``horizon`` are the user's or the scenario's period, e.g. a RESCO benchmark hour whose
    demand stops 106 s (grid4x4) or 608 s (arterial4x4) before its end), allowing ``DEMAND_SLACK_S`` for the gap
    between departures. Before the first one: always (a begin of 0 on a demand from 7 am)."""
    span = demand_span(paths)
    if span is None:
        return None
    end = begin + start_window + warmup + horizon
    parts = f"begin {begin} + start_window {start_window} + warmup {warmup} + horizon {horizon} = {end} s"
    msg = None
    if (start_window or warmup) and end > span.last + DEMAND_SLACK_S:
        msg = (f"{parts} is past the route files' last departure at {span.last:g} s: the end of an episode may see "
               "no new vehicles (shorten the horizon, start_window or warmup, or give later begin/demand)")
    elif begin + warmup + horizon <= span.first:
        msg = (f"begin {begin} + warmup {warmup} + horizon {horizon} s ends before the route files' first departure "
               f"at {span.first:g} s: an episode that starts at begin sees no vehicle (is begin right?)")
    if msg is not None:
        log.warning(msg)
    return msg


def draw_offset(rng, start_window: int) -> int:
    """The episode's start offset ``u`` in ``{0, ..., start_window}`` (nothing drawn when the window is 0)."""
    return int(rng.integers(0, start_window + 1)) if start_window > 0 else 0


class WarmUp(NamedTuple):
    """What a warm-up leaves: the vehicles that arrived during it, and per second each light's state shown."""

    arrived: int
    shown: list[list[str]]  #: ``shown[k][i]``: light ``i``'s state during ``[begin + k, begin + k + 1)``


def warm_up(ls: Any, get_state: Callable[[str], str], ids: list[str], seconds: int) -> WarmUp:
    """Run SUMO (libsumo ``ls``) ``seconds`` one-second steps with the programs it has, reading after each step the
    arrivals and the state each light of ``ids`` showed during it (read-only: the simulation is unchanged)."""
    arrived, shown = 0, []
    for _ in range(seconds):
        ls.simulationStep()
        arrived += ls.simulation.getArrivedNumber()
        shown.append(list(map(get_state, ids)))
    return WarmUp(arrived, shown)


def takeover(state: str, yellow_s: int, allred_s: int) -> tuple[list[tuple[int, str]], int]:
    """The clearance from a program's ``state`` at the take-over: ``(time, state)`` changes from 0 (links green
    or yellow show ``y`` for ``yellow_s``, then all red) and the second it ends (0: nothing to clear)."""
    moving = classify(state) >= YELLOW
    if not moving.any():
        return [], 0
    red = "r" * len(state)
    y_state = "".join("y" if m else "r" for m in moving)
    return [(0, y_state), (int(yellow_s), red)], int(yellow_s) + int(allred_s)


def first_trips_co2(tripinfo: str | Path, n: int) -> float:
    """The summed ``CO2_abs`` [mg] of the first ``n`` vehicles of SUMO's ``tripinfo.xml`` (written in arrival
    order: the ``n`` that arrived during the warm-up)."""
    co2 = 0.0
    for k, ti in enumerate(ET.parse(tripinfo).getroot().iter("tripinfo")):
        if k >= n:
            break
        em = ti.find("emissions")
        if em is not None:
            co2 += float(em.get("CO2_abs", 0))
    return co2


__all__ = ["Demand", "WarmUp", "check_demand", "demand_span", "draw_offset", "first_trips_co2", "takeover", "warm_up"]
