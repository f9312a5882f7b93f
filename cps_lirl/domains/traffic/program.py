"""What a traffic light's own signal program does: the timing facts the rules are checked against.

The program is read from the network (:class:`~cps_lirl.domains.traffic.network.Intersection`:
phases, and per phase the shortest and longest time it may run -- ``minDur`` / ``maxDur`` of an
actuated phase, the duration of a static one).  It is treated as a cycle (SUMO repeats it; an
offset only shifts where it starts), and per link the runs of one signal class are measured over
the cycle (a run that wraps around the end is one run):

* ``longest_red``: per link, the longest run without green, every phase at its longest
  (``inf`` for a link never green, 0 for a link never red) -- the ``max_red`` the program needs;
* ``longest_green_state``: the longest run of one unchanged green state (no yellow in it), phases
  at their longest -- the ``max_green`` it needs (the checker measures a green state's run);
* ``shortest_green``: per link, the shortest green run, phases at their shortest -- the
  ``min_green`` it needs (``inf`` for a link always or never green);
* ``shortest_yellow``: the shortest run of yellow of any link, phases at their shortest;
* ``clearance``: the shortest time, over every link that gains green, since the end of a yellow
  of one of its foes that does not give way to it (0 when that foe is still yellow) -- the
  all-red time the program keeps;
* ``no_yellow``: links that go from ``G``/``g`` to red with no yellow somewhere in the program
  (``s`` links are exempt: their vehicles have stopped at the line, nobody is caught mid-junction).

Everything here is a pure function of the intersection; the rules that use it are in
:mod:`cps_lirl.domains.traffic.spec`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cps_lirl.domains.traffic.network import MINOR, YELLOW, Intersection, classify, excused_by, stop_of


@dataclass(frozen=True)
class ProgramTiming:
    """Timing facts of one light's program (seconds; see the module docstring for each)."""

    served: np.ndarray
    longest_red: np.ndarray
    longest_green_state: float
    shortest_green: np.ndarray
    shortest_yellow: float
    clearance: float
    no_yellow: np.ndarray
    cycle_s: float


def _cyclic_runs(mask: np.ndarray, durs: np.ndarray) -> list[float]:
    """Lengths of the runs of True in a cyclic sequence (``[]`` when never True, ``[inf]`` when always)."""
    if not mask.any():
        return []
    if mask.all():
        return [np.inf]
    start = int(np.flatnonzero(~mask)[0])
    order = np.r_[start:len(mask), 0:start]
    runs: list[float] = []
    cur, inside = 0.0, False
    for k in order:  # starts on a False entry, so no run wraps
        if mask[k]:
            cur, inside = cur + float(durs[k]), True
        elif inside:
            runs.append(cur)
            cur, inside = 0.0, False
    if inside:
        runs.append(cur)
    return runs


def program_timing(inter: Intersection) -> ProgramTiming:
    """The timing facts of ``inter``'s program (module docstring)."""
    states = [st for _, st in inter.program]
    P, n = len(states), inter.n_links
    dmin = np.array(inter.phase_min or [d for d, _ in inter.program], dtype=np.float64)
    dmax = np.array(inter.phase_max or [d for d, _ in inter.program], dtype=np.float64)
    cls = np.array([classify(st) for st in states])  # (P, n)
    stop = np.array([stop_of(st) for st in states])
    green = cls >= MINOR
    yellow = cls == YELLOW
    served = green.any(axis=0)
    longest_red = np.zeros(n)
    shortest_green = np.full(n, np.inf)
    shortest_yellow = np.inf
    for j in range(n):
        reds = _cyclic_runs(~green[:, j], dmax)
        longest_red[j] = max(reds) if reds else 0.0
        greens = [g for g in _cyclic_runs(green[:, j], dmin) if np.isfinite(g)]
        if greens:
            shortest_green[j] = min(greens)
        ys = _cyclic_runs(yellow[:, j], dmin)
        if ys:
            shortest_yellow = min(shortest_yellow, min(ys))
    # the longest run of one unchanged green state
    longest_state = 0.0
    for st in dict.fromkeys(states):
        c = classify(st)
        if (c >= MINOR).any() and not (c == YELLOW).any():
            same = np.array([x == st for x in states])
            longest_state = max(longest_state, max(_cyclic_runs(same, dmax)))
    # green to red without yellow (s links exempt), and the clearance before a foe gains green
    no_yellow = np.zeros(n, dtype=bool)
    clearance = np.inf
    for k in range(P):
        nxt = (k + 1) % P
        lost = green[k] & ~stop[k] & ~green[nxt]
        no_yellow |= lost & ~yellow[nxt]
        gain = green[nxt] & ~green[k]
        if not gain.any():
            continue
        ex = excused_by(inter.yields, cls[nxt], stop[nxt], inter.merge_yields)
        for j in np.flatnonzero(gain):
            for i in np.flatnonzero(inter.foes[j] & ~ex[j]):
                if yellow[nxt, i] or yellow[k, i]:
                    clearance = 0.0
                    continue
                t, back = 0.0, k
                for _ in range(P):  # walk back to the end of foe i's last yellow
                    if yellow[back, i]:
                        break
                    t += float(dmin[back])
                    back = (back - 1) % P
                else:
                    t = np.inf
                clearance = min(clearance, t)
    return ProgramTiming(served, longest_red, longest_state, shortest_green, float(shortest_yellow),
                         float(clearance), no_yellow, float(dmax.sum()))


__all__ = ["ProgramTiming", "program_timing"]
