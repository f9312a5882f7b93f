"""The per-second monitor: counts signal-rule violations from the states SUMO actually shows, in total and per
light; and the per-intersection metrics of an episode (:class:`LightMetrics`).

It is the independent checker of what ran (the decision-level :class:`~cps_lirl.logic.spec.Checker`
checks what was asked).  It reads nothing but the state strings, the network's foe / response
relation and each light's rules (:attr:`PhaseTable.rules <cps_lirl.domains.traffic.spec.PhaseTable>`:
the declared rules, or, where the network's own program needs more, the program's values -- see
:func:`cps_lirl.domains.traffic.spec.intersection_rules`).  Each rule as counted:

* ``conflict``: conflicting link pairs shown green, per second (the conflict rule of
  :mod:`cps_lirl.domains.traffic.network`: ``g`` yielding by its response and ``s`` are excused);
* ``yellow``: a link that went from ``G``/``g`` to red without yellow (an ``s`` link may go
  straight to red: its vehicles have stopped at the line), or whose yellow lasted less than the
  light's yellow time;
* ``all_red``: a link that gained green less than the all-red time after the yellow of a foe that
  does not give way to it ended (or while that foe was still yellow);
* ``min_green``: a link green for less than ``min_green`` s;
* ``max_green``: the same green state shown longer than ``max_green`` s;
* ``max_red``: a program-served link without green for longer than ``max_red`` s (once per wait).

A run already shown at the first observed second (a program that is mid-phase when the episode
begins: SUMO runs programs from time 0 with their offsets, so at ``begin > 0`` a light may open in
the last second of a yellow) began before the record did: its length is unknown, so the two
shortest-duration rules, ``yellow`` (how long it lasted) and ``min_green``, are not counted on it;
the longest-duration rules still are (what was observed is a lower bound).

Per intersection (``metrics["per_light"][tls_id]``), over the episode ``[begin, begin + horizon)``; the lane
sums come from SUMO's own ``laneData`` output of the approach lanes (kept in the export as ``lanedata.xml``,
so they can be recomputed from it), where ``approach`` is the light's approach lanes (its controlled incoming
lanes and the lanes upstream of them, :attr:`Intersection.approach_lanes
<cps_lirl.domains.traffic.network.Intersection>`) and ``in`` its controlled incoming lanes:

* ``served`` = sum over ``in`` of ``left`` (vehicles that crossed its stop lines; lane changes not counted);
  ``throughput`` = served * 3600 / horizon [veh/h];
* ``time_loss_s`` = sum over ``approach`` of ``timeLoss`` (SUMO: every vehicle's time lost against its
  allowed speed while on the lane, summed); ``delay`` = time_loss_s / served [s/veh] (0 with none served),
  the mean time a vehicle through the light lost on its approaches; ``waiting_time`` the same with
  ``waitingTime`` (seconds halted);
* ``queue`` / ``queue_max``: mean / largest halting vehicles (speed < 0.1 m/s) on ``approach``, sampled as the
  env samples the network's ``queue`` (every 10 s; the network's ``queue`` is the mean of these over lights);
* ``green_share``: per green state shown (a green and no yellow, :func:`is_green`), its share of the
  recorded seconds; ``clearance_share`` the rest (yellow, red-yellow, all-red);
* ``violations`` and ``violations/<rule>``: this light's counts of the rules above (they sum to the totals).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING, Any, Sequence
from xml.sax.saxutils import escape as xml_escape

import numpy as np

from cps_lirl.domains.traffic.network import MINOR, YELLOW, classify, conflict_matrix, excused_by, stop_of
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_text

if TYPE_CHECKING:
    from cps_lirl.domains.traffic.network import Intersection
    from cps_lirl.domains.traffic.spec import PhaseTable, SignalRules

MONITORED = ("conflict", "yellow", "all_red", "min_green", "max_green", "max_red")
#: SUMO's lane data of the approach lanes (:class:`LightMetrics`): its id and output file name
LANEDATA_ID, LANEDATA_FILE = "cps_lirl_per_light", "lanedata.xml"
#: the lane data's attributes read
LANEDATA_KEYS = ("timeLoss", "waitingTime", "left")


class SignalMonitor:
    """Counts rule violations from the displayed signal states, one state string per second.

    ``observe(t, states)`` is called with every simulated second's SUMO state strings; the rules
    counted are the module docstring's, with each light's own :attr:`PhaseTable.rules` where the
    table derived them from ``rules`` (the declared ones), else ``rules`` as given.
    """

    def __init__(self, tables: Sequence[PhaseTable], rules: SignalRules) -> None:
        self.tables = list(tables)
        self.rules = rules
        # a table's own rules where they were derived from these; the given ones as they are otherwise
        self._rules = [t.rules if getattr(t, "declared", None) == rules else rules for t in self.tables]
        self._yellow = [float(getattr(t, "yellow_check_s", t.yellow_s)) for t in self.tables]
        self._allred = [float(getattr(t, "allred_check_s", t.allred_s)) for t in self.tables]
        self._exempt = [getattr(t, "yellow_exempt", np.zeros(t.n, bool)) for t in self.tables]
        self._seen: list[dict[str, tuple[np.ndarray, int, np.ndarray, np.ndarray]]] = [{} for _ in self.tables]
        self.reset(0.0)

    def reset(self, t0: float) -> None:
        self.t0 = t0
        self.counts = {k: 0 for k in MONITORED}
        self.light_counts = [{k: 0 for k in MONITORED} for _ in self.tables]  #: the same counts, per light
        n = [t.n for t in self.tables]
        self.last: list[str | None] = [None] * len(self.tables)
        self.last_cls = [np.zeros(k, np.uint8) for k in n]
        self.last_stop = [np.zeros(k, bool) for k in n]
        self.since_state = [t0] * len(self.tables)
        self.green_since = [np.full(k, t0) for k in n]
        self.red_since = [np.full(k, t0) for k in n]
        self._red_min = [t0] * len(self.tables)  # min of red_since[i], kept by _change (check_running reads it)
        self.yellow_since = [np.full(k, t0) for k in n]
        self.yellow_end = [np.full(k, -np.inf) for k in n]
        self.conf_now = [0] * len(self.tables)
        self.red_flag = [np.zeros(k, bool) for k in n]
        self.green_flag = [False] * len(self.tables)
        self.now = t0

    def observe(self, t: float, states: Sequence[str]) -> None:
        """Record the states shown during second ``[t, t + 1)``."""
        self.now = t
        for i, st in enumerate(states):
            if st != self.last[i]:
                self._change(i, t, st)
            if self.conf_now[i]:
                self._add(i, "conflict", self.conf_now[i])

    def observe_run(self, t: float, states: Sequence[str], seconds: int) -> None:
        """Record the same states shown during ``[t, t + seconds)``: exactly ``seconds`` calls of
        :meth:`observe` (after the first second nothing changes, so only conflicts accumulate)."""
        self.observe(t, states)
        if seconds > 1:
            for i, n in enumerate(self.conf_now):
                if n:
                    self._add(i, "conflict", (seconds - 1) * n)
            self.now = t + seconds - 1

    def _add(self, i: int, rule: str, n: int) -> None:
        """Count ``n`` violations of ``rule`` at light ``i`` (in the totals and in the light's own counts)."""
        if n:
            self.counts[rule] += n
            self.light_counts[i][rule] += n

    def _change(self, i: int, t: float, st: str) -> None:
        tab, r = self.tables[i], self._rules[i]
        cached = self._seen[i].get(st)
        if cached is None:  # states repeat: classify and count conflicts once per distinct string
            cls = classify(st)
            if cls.shape[0] != tab.n:
                raise ValueError(f"traffic light {tab.inter.tls_id!r} shows {st!r}, expected {tab.n} links")
            stop = stop_of(st)
            conf = conflict_matrix(tab.foes, tab.yields, cls, stop, tab.merge_yields)
            n_conf = int(np.count_nonzero(np.triu(conf, 1)))
            # the foes each link of this state must wait for (those it does not give way to), for the all-red rule
            cached = (cls, n_conf, stop, tab.foes & ~excused_by(tab.yields, cls, stop, tab.merge_yields))
            self._seen[i][st] = cached
        new = cached[0]
        old = self.last_cls[i]
        first = self.last[i] is None
        if not first:
            old_green, new_green = old >= MINOR, new >= MINOR
            old_y, new_y = old == YELLOW, new == YELLOW
            # max green: the previous state had green and no yellow
            prev = self.last[i]
            if old_green.any() and not old_y.any() and not self.green_flag[i]:
                if t - self.since_state[i] > r.max_green + 1e-9:
                    self._add(i, "max_green", 1)
            # links losing green
            lost = old_green & ~new_green
            short = lost & (t - self.green_since[i] < r.min_green - 1e-9)
            self._add(i, "min_green", int(np.count_nonzero(short)))
            self._add(i, "yellow", int(np.count_nonzero(lost & ~new_y & ~self.last_stop[i] & ~self._exempt[i])))
            # yellow ending
            y_end = old_y & ~new_y
            self._add(i, "yellow", int(np.count_nonzero(y_end & (t - self.yellow_since[i] < self._yellow[i] - 1e-9))))
            self.yellow_end[i][y_end] = t
            # links gaining green
            gain = ~old_green & new_green
            if gain.any():
                wait = t - self.red_since[i]
                late = gain & tab.served & (wait > r.max_red + 1e-9) & ~self.red_flag[i]
                self._add(i, "max_red", int(np.count_nonzero(late)))
                foes = cached[3]
                clear = (t - self.yellow_end[i]) < self._allred[i] - 1e-9
                clear = clear | new_y
                bad = gain & np.any(foes & clear[None, :], axis=1)
                self._add(i, "all_red", int(np.count_nonzero(bad)))
            self.green_since[i][gain] = t
            self.red_since[i][lost] = t
            self.red_flag[i][gain] = False
            self.yellow_since[i][~old_y & new_y] = t
            del prev
        else:  # runs in progress at the first second began before the record: their start is unknown
            self.green_since[i][:] = np.where(new >= MINOR, -np.inf, t)
            self.red_since[i][:] = t
            self.yellow_since[i][:] = np.where(new == YELLOW, -np.inf, t)
        self._red_min[i] = float(self.red_since[i].min()) if self.red_since[i].size else np.inf
        self.last[i] = st
        self.last_cls[i] = new
        self.last_stop[i] = cached[2]
        self.since_state[i] = t
        self.green_flag[i] = False
        self.conf_now[i] = cached[1]

    def check_running(self, t_end: float) -> None:
        """Count ongoing runs that already exceed a limit at ``t_end`` (each run counted once)."""
        for i, tab in enumerate(self.tables):
            r = self._rules[i]
            if self.last[i] is None:
                continue
            cls = self.last_cls[i]
            # the time tests first: most calls end there, with no array work
            if not self.green_flag[i] and t_end - self.since_state[i] > r.max_green + 1e-9:
                if (cls >= MINOR).any() and not (cls == YELLOW).any():
                    self._add(i, "max_green", 1)
                    self.green_flag[i] = True
            if t_end - self._red_min[i] > r.max_red + 1e-9:
                over = ~(cls >= MINOR) & tab.served & ~self.red_flag[i] & (t_end - self.red_since[i] > r.max_red + 1e-9)
                if over.any():
                    self._add(i, "max_red", int(np.count_nonzero(over)))
                    self.red_flag[i] |= over

    def total(self) -> int:
        return int(sum(self.counts.values()))


class LightMetrics:
    """The per-intersection metrics of an episode (``episode_metrics["per_light"]``, module docstring).

    SUMO measures the lanes itself: :attr:`additional` is a ``laneData`` definition over the approach lanes'
    edges for ``[begin, begin + horizon)``, loaded with the env's other additional files, and its output
    :attr:`output` (written when SUMO closes) is read by :meth:`finish`. The queue is sampled by the env
    (:meth:`sample`, the halting counts of every intersection's approach lanes, one after another).
    """

    def __init__(self, intersections: Sequence[Intersection], folder: str | Path, begin: float, horizon: float) -> None:
        self.ids = [it.tls_id for it in intersections]
        self.approach = [tuple(it.approach_lanes) for it in intersections]
        self.in_lanes = [tuple(it.in_lanes) for it in intersections]
        self._label = np.repeat(np.arange(len(self.ids)), [len(a) for a in self.approach])
        folder = Path(folder)
        self.output = folder / LANEDATA_FILE
        self.additional = folder / "per_light.add.xml"
        edges = sorted({ln.rsplit("_", 1)[0] for a in self.approach for ln in a})
        atomic_write_text(self.additional, (
            "<additional>\n"
            f'    <laneData id="{LANEDATA_ID}" file="{xml_escape(str(self.output), {chr(34): "&quot;"})}" '
            f'begin="{begin:g}" end="{begin + horizon:g}" excludeEmpty="true" edges="{" ".join(edges)}"/>\n'
            "</additional>\n"))
        self.reset()

    def reset(self) -> None:
        self._queue: list[np.ndarray] = []

    def sample(self, halting: np.ndarray) -> None:
        """One queue sample: ``halting`` per approach lane, every intersection's lanes one after another."""
        self._queue.append(np.bincount(self._label, weights=halting, minlength=len(self.ids)))

    def finish(self, signal_log: Sequence[tuple[int, Sequence[str]]], monitor: SignalMonitor,
               horizon: float) -> dict[str, dict[str, Any]]:
        """Light id -> its metrics, from SUMO's lane data, the queue samples, the record and the monitor."""
        lanes = read_lanedata(self.output)
        q = np.array(self._queue) if self._queue else np.zeros((1, len(self.ids)))
        out: dict[str, dict[str, Any]] = {}
        for i, tid in enumerate(self.ids):
            zero = {k: 0.0 for k in LANEDATA_KEYS}
            app = [lanes.get(ln, zero) for ln in self.approach[i]]
            loss, wait = sum(a["timeLoss"] for a in app), sum(a["waitingTime"] for a in app)
            served = sum(lanes.get(ln, zero)["left"] for ln in self.in_lanes[i])
            seconds: dict[str, int] = {}
            for _, states in signal_log:
                seconds[states[i]] = seconds.get(states[i], 0) + 1
            shown = max(1, sum(seconds.values()))
            green = {st: n / shown for st, n in sorted(seconds.items(), key=lambda kv: -kv[1]) if is_green(st)}
            counts = monitor.light_counts[i]
            out[tid] = {
                "delay": loss / served if served else 0.0, "waiting_time": wait / served if served else 0.0,
                "time_loss_s": loss, "served": served, "throughput": served * 3600.0 / horizon,
                "queue": float(q[:, i].mean()), "queue_max": float(q[:, i].max()),
                "violations": float(sum(counts.values())), **{f"violations/{k}": float(counts[k]) for k in MONITORED},
                "green_share": green, "clearance_share": max(0.0, 1.0 - sum(green.values())),
            }
        return out


def is_green(state: str) -> bool:
    """A green phase's state: some link green (``G``, ``g``, ``s``) and none yellow (else clearance)."""
    return any(c in "Ggs" for c in state) and not any(c in "yYu" for c in state)


def read_lanedata(path: str | Path) -> dict[str, dict[str, float]]:
    """Lane id -> ``timeLoss``, ``waitingTime`` [s, summed over the vehicles] and ``left`` [vehicles] of a SUMO
    ``laneData`` output, summed over its intervals (a lane no vehicle used is absent: ``excludeEmpty``)."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise UserError(f"SUMO wrote no readable lane data {path} ({e})") from None
    out: dict[str, dict[str, float]] = {}
    for lane in root.iter("lane"):
        acc = out.setdefault(lane.get("id", ""), {k: 0.0 for k in LANEDATA_KEYS})
        for k in LANEDATA_KEYS:
            acc[k] += float(lane.get(k, 0.0))
    return out


__all__ = ["LANEDATA_FILE", "MONITORED", "LightMetrics", "SignalMonitor", "is_green", "read_lanedata"]
