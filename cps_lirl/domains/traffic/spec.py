"""Traffic-signal logic: which next green phase and green time an intersection may choose.

Declared once here, read by the projector (masks, the green-time block) and by the checkers:

* ``conflict``: no two conflicting links green at once.  The foe / yield relation comes from the
  network (:mod:`cps_lirl.domains.traffic.network`); candidate phases include compositions (pairwise
  unions of program greens) that do conflict, and the mask removes them.
* ``yellow`` / ``all_red``: every link that loses green shows yellow for at least the network's
  yellow time (never shorter than ``SignalRules.yellow_s``), then red for the network's all-red
  time before any foe gains green.  The environment inserts this transition; the
  :class:`SignalMonitor` verifies it on the states SUMO shows.
* ``min_green`` / ``max_green``: a green lasts ``[min_green, max_green]`` seconds (default 5, 60);
  keeping the current phase is allowed only while another minimum green fits under the maximum.
* decisions fall on a grid of ``decision_s`` seconds (default 5, as in sumo-rl's ``delta_time``):
  a green time is executed so that transition + green ends on the grid, and the green-time
  interval ``[lb, ub]`` of each phase is made of grid-compatible values inside
  ``[min_green, max_green]`` (with ``decision_s=1`` every whole second is allowed).
* ``max_red``: no movement served by the signal program stays red longer than ``max_red`` (default
  120 s).  This makes the feasible set depend on the state: a phase is feasible only when, after
  it (with its transition), a schedule of program greens at minimum green still reaches every
  waiting movement before its deadline (earliest-deadline-first).  The slack of that schedule
  bounds the green time from above.  Because the schedule's first phase is feasible at the next
  decision by construction, the feasible set is never empty.

Decision state: :class:`SignalState` (one intersection at a decision point).  Discrete candidates:
one pair (phase index, resource 0) per candidate phase; one continuous block: the green time
``[min_green, d_max(phase)]`` (a bounded one-variable box, decoded from ``[min_green, max_green]``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from cps_lirl.logic.spec import (
    Block, Candidates, ContinuousConstraint, DiscreteConstraint, HybridAction, HybridSpec,
)
from cps_lirl.domains.traffic.network import (
    MAJOR, MINOR, YELLOW, Intersection, SumoInputError, candidate_phases, classify, conflict_matrix, green_of,
)

#: scoring features of each candidate phase (columns of Candidates.features)
FEATURES = ("queue_share", "pressure", "is_current", "red_age", "slack", "served_share")


@dataclass(frozen=True)
class SignalRules:
    """Signal timing rules (seconds).

    Attributes:
        min_green: shortest green of a phase.
        max_green: longest green of a phase (the same state shown uninterrupted).
        max_red: longest time a movement served by the program may wait without green.
        yellow_s: shortest yellow allowed; the executed yellow is ``max(yellow_s, network yellow)``
            (None: the network's own).
        allred_s: all-red after a yellow (None: the network's own).
        decision_s: decision period: every decision (and so every green end) falls on a multiple.
    """

    min_green: float = 5.0
    max_green: float = 60.0
    max_red: float = 120.0
    yellow_s: float | None = None
    allred_s: float | None = None
    decision_s: int = 5

    def up(self, x: float | np.ndarray) -> float | np.ndarray:
        """Smallest grid time >= x."""
        return np.ceil(np.asarray(x) / self.decision_s - 1e-9) * self.decision_s

    def down(self, x: float | np.ndarray) -> float | np.ndarray:
        """Largest grid time <= x."""
        return np.floor(np.asarray(x) / self.decision_s + 1e-9) * self.decision_s

    def validate(self, where: str = "traffic") -> None:
        for name in ("min_green", "max_green", "max_red"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise SumoInputError(f"{where}: {name} is {v}, expected a positive number of seconds")
        if self.min_green > self.max_green:
            raise SumoInputError(f"{where}: min_green {self.min_green} s is above max_green {self.max_green} s")
        if self.yellow_s is not None and self.yellow_s < 3:
            raise SumoInputError(f"{where}: yellow {self.yellow_s} s is shorter than 3 s")
        if int(self.decision_s) != self.decision_s or self.decision_s < 1:
            raise SumoInputError(f"{where}: decision_s is {self.decision_s}, expected a whole number of seconds >= 1")
        if self.allred_s is not None and self.allred_s < 0:
            raise SumoInputError(f"{where}: allred {self.allred_s} s is negative")


class PhaseTable:
    """One intersection's candidate phases and the derived masks (built once per network)."""

    def __init__(self, inter: Intersection, rules: SignalRules) -> None:
        self.inter = inter
        self.n = inter.n_links
        self.phases: list[str] = candidate_phases(inter)
        self.k = len(self.phases)
        self.green = np.array([green_of(p) for p in self.phases], dtype=bool)  # (k, n)
        self.conflicts = np.array([inter.conflicts(p) for p in self.phases], dtype=np.int64)
        self.program = np.array([p in inter.greens for p in self.phases], dtype=bool)
        self.served = self.green[self.program].any(axis=0)  # links the program serves (max-red applies)
        ny = int(inter.yellow_s)
        if rules.yellow_s is not None and rules.yellow_s < ny:
            raise SumoInputError(f"traffic light {inter.tls_id!r}: yellow {rules.yellow_s} s is shorter than the "
                                 f"network's {ny} s")
        self.yellow_s = int(np.ceil(max(ny, rules.yellow_s or 0, 3)))
        self.allred_s = int(np.ceil(inter.allred_s if rules.allred_s is None else rules.allred_s))
        self.switch_s = self.yellow_s + self.allred_s
        n_prog = int(self.program.sum())
        #: length of one future phase in the max-red schedule: decision, transition, minimum green
        self.cycle_step = float(rules.up(rules.min_green + self.switch_s))
        need = (n_prog + 1) * self.cycle_step + self.switch_s
        if rules.max_red < need:
            raise SumoInputError(f"traffic light {inter.tls_id!r}: max_red {rules.max_red} s cannot be met; a cycle "
                                 f"of its {n_prog} program greens at min green (decision period "
                                 f"{rules.decision_s} s) needs {need:g} s")
        if rules.down(rules.max_green + self.switch_s) - self.switch_s < rules.up(rules.min_green + self.switch_s) \
                - self.switch_s:
            raise SumoInputError(f"traffic light {inter.tls_id!r}: no green time in [{rules.min_green:g}, "
                                 f"{rules.max_green:g}] s ends on the {rules.decision_s} s decision grid after a "
                                 f"{self.switch_s} s transition")
        # bitmasks for the max-red schedule
        self.masks = [sum(1 << int(j) for j in np.flatnonzero(g)) for g in self.green]
        self.served_mask = sum(1 << int(j) for j in np.flatnonzero(self.served))
        self.cover = [[int(q) for q in np.flatnonzero(self.program) if self.green[q, j]] for j in range(self.n)]
        leaves = self.green[:, None, :] & ~self.green[None, :, :]
        self.leaves = leaves.any(axis=2)  # (k, k): some link loses green from phase a to phase b
        # lanes: link -> incoming lane index, outgoing lane index
        self.in_lanes = list(inter.in_lanes)
        self.out_lanes = list(inter.out_lanes)
        self.link_in = np.array([self.in_lanes.index(x) for x in inter.link_from], dtype=np.int64)
        self.link_out = np.array([self.out_lanes.index(x) for x in inter.link_to], dtype=np.int64)
        lane_of = np.zeros((self.k, len(self.in_lanes)), dtype=bool)
        for p in range(self.k):
            lane_of[p, self.link_in[self.green[p]]] = True
        self.phase_lanes = lane_of.astype(np.float64)  # (k, n_in): lanes with a green link in the phase
        self.prog_idx = np.flatnonzero(self.program)
        # foes not excused by a yield when the gaining link is a yielding green (for all-red checks)
        self.foes = inter.foes
        self.yields = inter.yields

    def index(self, state: str) -> int:
        return self.phases.index(state)

    def switch_time(self, cur: int, nxt: int) -> int:
        """Yellow + all-red seconds between green phases ``cur`` and ``nxt`` (0 when no link leaves)."""
        if cur < 0 or cur == nxt:
            return 0
        return self.switch_s if self.leaves[cur, nxt] else 0


@dataclass
class SignalState:
    """One intersection at a decision point.

    Attributes:
        table: its phase table.
        now: simulation time (s).
        current: index of the green phase shown (-1 before the first decision).
        elapsed: seconds the current phase has been green.
        red_since: ``(n,)`` time each link last stopped being green (``-inf`` for links green now is
            not used: see ``green_now``); links green now have ``red_since = now``.
        green_now: ``(n,)`` links green now.
        lane_queue: halting vehicles on each incoming lane.
        lane_count: vehicles on each incoming lane.
        out_count: vehicles on each outgoing lane.
    """

    table: PhaseTable
    now: float
    current: int
    elapsed: float
    red_since: np.ndarray
    green_now: np.ndarray
    lane_queue: np.ndarray
    lane_count: np.ndarray
    out_count: np.ndarray
    _cache: dict = field(default_factory=dict, repr=False)


class TrafficSpec(HybridSpec):
    """Next green phase (discrete) and its green time (continuous) at one intersection."""

    n_features = len(FEATURES)
    n_continuous = 1

    def __init__(self, rules: SignalRules | None = None) -> None:
        self.rules = rules or SignalRules()
        self.rules.validate()
        self.discrete = [NoConflictingGreens(), KeepWithinMaxGreen(self), MaxRed(self)]
        self.continuous = [GreenTime(self)]

    # -- the state-dependent bounds -----------------------------------------------------------------
    def limits(self, s: SignalState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per candidate phase: admissible by the max-red rule, green-time lower and upper bound.

        Phase ``p`` shows after a transition of ``sw`` s; its green ``d`` ends on the decision grid.
        Then, earliest deadline first, each waiting movement's program green follows at one
        ``cycle_step`` per phase (decision, transition, minimum green).  The schedule's smallest
        slack, rounded down to the grid, is how much longer than its minimum ``p`` may stay green.
        """
        if "limits" in s._cache:
            return s._cache["limits"]
        r, t = self.rules, s.table
        k = t.k
        deadline = np.where(s.green_now, s.now + r.max_red, s.red_since + r.max_red)
        if s.current >= 0:
            sw = np.where(t.leaves[s.current], float(t.switch_s), 0.0)
            sw[s.current] = 0.0
        else:
            sw = np.zeros(k)
        s0 = s.now + sw
        gaining = t.green & ~s.green_now[None, :] & t.served[None, :]
        gain_ok = np.where(gaining, deadline[None, :], np.inf).min(axis=1) >= s0 - 1e-9
        lb = r.up(r.min_green + sw) - sw
        ub = r.down(r.max_green + sw) - sw
        if s.current >= 0:
            lb[s.current] = r.up(r.min_green)
            ub[s.current] = r.down(r.max_green - s.elapsed)
        e_min = s.now + sw + lb
        order = [int(j) for j in np.argsort(deadline, kind="stable")]
        dl = deadline.tolist()
        step, S = t.cycle_step, t.switch_s
        slack = np.full(k, np.inf)
        for p in range(k):
            unserved = t.served_mask & ~t.masks[p]
            kk, sl = 0, np.inf
            for j in order:
                if not unserved:
                    break
                if not (unserved >> j) & 1:
                    continue
                sl = min(sl, dl[j] - (e_min[p] + kk * step + S))
                q = max(t.cover[j], key=lambda q: (t.masks[q] & unserved).bit_count())
                unserved &= ~t.masks[q]
                kk += 1
            slack[p] = sl
        extra = np.where(np.isfinite(slack), r.down(np.where(np.isfinite(slack), slack, 0.0)), np.inf)
        ub = np.minimum(ub, lb + extra)
        ok = gain_ok & (slack >= -1e-9) & (ub >= lb - 1e-9)
        out = (ok, lb, np.maximum(ub, lb))
        s._cache["limits"] = out
        return out

    def green_limit(self, s: SignalState, p: int) -> tuple[bool, float]:
        """(admissible by the max-red rule, largest green time) of phase ``p`` in state ``s``."""
        ok, _, ub = self.limits(s)
        return bool(ok[p]), float(ub[p])

    def snap(self, s: SignalState, p: int, x: float) -> int:
        """The executed green time: the grid-compatible value of ``[lb, ub]`` nearest to ``x``."""
        _, lb, ub = self.limits(s)
        g = self.rules.decision_s
        d = lb[p] + np.round((float(x) - lb[p]) / g) * g
        return int(round(float(np.clip(d, lb[p], ub[p]))))

    def phase_features(self, s: SignalState) -> np.ndarray:
        t, r = self.rules, s.table
        q = r.phase_lanes @ s.lane_queue
        q_share = q / max(1.0, float(s.lane_queue.sum()))
        press_link = s.lane_count[r.link_in] - s.out_count[r.link_out]
        press = r.green.astype(np.float64) @ press_link
        press = press / (1.0 + float(np.abs(press_link).sum()))
        cur = (np.arange(r.k) == s.current).astype(np.float64)
        age = np.where(s.green_now, 0.0, s.now - s.red_since)
        red_age = np.where(r.green, age[None, :], 0.0).max(axis=1) / t.max_red
        _, lb, ub = self.limits(s)
        slack = (ub - lb) / max(t.max_green - t.min_green, 1.0)
        served = r.green.sum(axis=1) / r.n
        return np.clip(np.stack([q_share, press, cur, red_age, slack, served], axis=1), -1.0, 1.0)

    # -- HybridSpec ------------------------------------------------------------------------------------
    def candidates(self, s: SignalState) -> Candidates:
        k = s.table.k
        return Candidates(np.arange(k), np.zeros(k, dtype=np.int64), self.phase_features(s), {0: 1})

    def blocks(self, s: SignalState, pairs: np.ndarray) -> list[Block]:
        out = []
        r = self.rules
        _, lb, ub = self.limits(s)
        for p, _ in np.asarray(pairs).reshape(-1, 2):
            p = int(p)
            out.append(Block(pattern=("green", 1), lb=[lb[p]], ub=[ub[p]], A=np.zeros((0, 1)), b=np.zeros(0),
                             anchor=[lb[p]], decode_lo=np.array([r.min_green]), decode_hi=np.array([r.max_green]),
                             label=int(p)))
        return out


# ------------------------------------------------------------------------------------------------
# constraints (decision level)
# ------------------------------------------------------------------------------------------------
class NoConflictingGreens(DiscreteConstraint):
    """The chosen phase shows no two conflicting links green (foe relation of the network)."""

    name = "conflict"

    def mask(self, s: SignalState, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return s.table.conflicts[tasks] == 0

    def violations(self, s: SignalState, action: HybridAction) -> int:
        # table.conflicts[p] is the network's count for phase p's state string (PhaseTable)
        return int(sum(s.table.conflicts[int(p)] for p, _ in action.pairs))


class KeepWithinMaxGreen(DiscreteConstraint):
    """Keeping the current phase only while another minimum green fits under the maximum green."""

    name = "max_green"

    def __init__(self, spec: TrafficSpec) -> None:
        self.spec = spec

    def mask(self, s: SignalState, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        r = self.spec.rules
        keep = tasks == s.current
        return ~keep | (s.elapsed + r.up(r.min_green) <= r.max_green + 1e-9)

    def violations(self, s: SignalState, action: HybridAction) -> int:
        r = self.spec.rules
        bad = 0
        for (p, _), x in zip(action.pairs, action.x or [None] * len(action.pairs)):
            d = float(np.asarray(x).reshape(-1)[0]) if x is not None else r.min_green
            total = d + (s.elapsed if int(p) == s.current else 0.0)
            bad += int(total > r.max_green + 1e-6)
        return bad


class MaxRed(DiscreteConstraint):
    """After the chosen phase every movement can still get green within ``max_red`` (EDF check)."""

    name = "max_red"

    def __init__(self, spec: TrafficSpec) -> None:
        self.spec = spec

    def mask(self, s: SignalState, tasks: np.ndarray, resources: np.ndarray) -> np.ndarray:
        return self.spec.limits(s)[0][np.asarray(tasks, dtype=np.int64)]

    def violations(self, s: SignalState, action: HybridAction) -> int:
        bad = 0
        for (p, _), x in zip(action.pairs, action.x or [None] * len(action.pairs)):
            ok, dmax = self.spec.green_limit(s, int(p))
            d = float(np.asarray(x).reshape(-1)[0]) if x is not None else self.spec.rules.min_green
            bad += int((not ok) or d > dmax + 1e-6)
        return bad


class GreenTime(ContinuousConstraint):
    """The green time lies in ``[min_green, max_green]`` (finite)."""

    name = "min_green"

    def __init__(self, spec: TrafficSpec) -> None:
        self.spec = spec

    def violations(self, s: SignalState, action: HybridAction) -> int:
        r = self.spec.rules
        bad = 0
        for x in action.x:
            d = float(np.asarray(x).reshape(-1)[0])
            bad += int((not np.isfinite(d)) or d < r.min_green - 1e-6)
        return bad


# ------------------------------------------------------------------------------------------------
# the per-second monitor: counts violations from the signal states SUMO shows
# ------------------------------------------------------------------------------------------------
MONITORED = ("conflict", "yellow", "all_red", "min_green", "max_green", "max_red")


class SignalMonitor:
    """Counts rule violations from the displayed signal states, one state string per second.

    It reads nothing but the states (and the network's foe relation): ``observe(t, states)`` is
    called with every simulated second's SUMO state strings.  Counting:

    * ``conflict``: conflicting link pairs shown green, per second;
    * ``yellow``: a link that went from green to red without yellow, or whose yellow lasted less
      than the yellow time;
    * ``all_red``: a link that gained green less than the all-red time after a (non-yielding) foe
      link's yellow ended (or while it was still yellow);
    * ``min_green``: a link green for less than ``min_green`` s;
    * ``max_green``: the same green state shown longer than ``max_green`` s;
    * ``max_red``: a program-served link without green for longer than ``max_red`` s (once per wait).
    """

    def __init__(self, tables: Sequence[PhaseTable], rules: SignalRules) -> None:
        self.tables = list(tables)
        self.rules = rules
        self._seen: list[dict[str, tuple[np.ndarray, int]]] = [{} for _ in self.tables]
        self.reset(0.0)

    def reset(self, t0: float) -> None:
        self.t0 = t0
        self.counts = {k: 0 for k in MONITORED}
        n = [t.n for t in self.tables]
        self.last: list[str | None] = [None] * len(self.tables)
        self.last_cls = [np.zeros(k, np.uint8) for k in n]
        self.since_state = [t0] * len(self.tables)
        self.green_since = [np.full(k, t0) for k in n]
        self.red_since = [np.full(k, t0) for k in n]
        self.yellow_since = [np.full(k, t0) for k in n]
        self.yellow_end = [np.full(k, -np.inf) for k in n]
        self.conf_now = [0] * len(self.tables)
        self.red_flag = [np.zeros(k, bool) for k in n]
        self.green_flag = [False] * len(self.tables)
        self.now = t0

    def observe(self, t: float, states: Sequence[str]) -> None:
        """Record the states shown during second ``[t, t + 1)``."""
        self.now = t
        c = self.counts
        for i, st in enumerate(states):
            if st != self.last[i]:
                self._change(i, t, st)
            c["conflict"] += self.conf_now[i]

    def observe_run(self, t: float, states: Sequence[str], seconds: int) -> None:
        """Record the same states shown during ``[t, t + seconds)``: exactly ``seconds`` calls of
        :meth:`observe` (after the first second nothing changes, so only conflicts accumulate)."""
        self.observe(t, states)
        if seconds > 1:
            self.counts["conflict"] += (seconds - 1) * sum(self.conf_now)
            self.now = t + seconds - 1

    def _change(self, i: int, t: float, st: str) -> None:
        tab, r, c = self.tables[i], self.rules, self.counts
        cached = self._seen[i].get(st)
        if cached is None:  # states repeat: classify and count conflicts once per distinct string
            cls = classify(st)
            if cls.shape[0] != tab.n:
                raise ValueError(f"traffic light {tab.inter.tls_id!r} shows {st!r}, expected {tab.n} links")
            cached = (cls, int(np.count_nonzero(np.triu(conflict_matrix(tab.foes, tab.yields, cls), 1))))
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
                    c["max_green"] += 1
            # links losing green
            lost = old_green & ~new_green
            short = lost & (t - self.green_since[i] < r.min_green - 1e-9)
            c["min_green"] += int(np.count_nonzero(short))
            c["yellow"] += int(np.count_nonzero(lost & ~new_y))
            # yellow ending
            y_end = old_y & ~new_y
            c["yellow"] += int(np.count_nonzero(y_end & (t - self.yellow_since[i] < tab.yellow_s - 1e-9)))
            self.yellow_end[i][y_end] = t
            # links gaining green
            gain = ~old_green & new_green
            if gain.any():
                wait = t - self.red_since[i]
                late = gain & tab.served & (wait > r.max_red + 1e-9) & ~self.red_flag[i]
                c["max_red"] += int(np.count_nonzero(late))
                minor = new == MINOR
                foes = tab.foes & ~(minor[:, None] & tab.yields)
                clear = (t - self.yellow_end[i]) < tab.allred_s - 1e-9
                clear = clear | new_y
                bad = gain & np.any(foes & clear[None, :], axis=1)
                c["all_red"] += int(np.count_nonzero(bad))
            self.green_since[i][gain] = t
            self.red_since[i][lost] = t
            self.red_flag[i][gain] = False
            self.yellow_since[i][~old_y & new_y] = t
            del prev
        else:
            self.green_since[i][:] = t
            self.red_since[i][:] = t
            self.yellow_since[i][new == YELLOW] = t
        self.last[i] = st
        self.last_cls[i] = new
        self.since_state[i] = t
        self.green_flag[i] = False
        self.conf_now[i] = cached[1]

    def check_running(self, t_end: float) -> None:
        """Count ongoing runs that already exceed a limit at ``t_end`` (each run counted once)."""
        r, c = self.rules, self.counts
        for i, tab in enumerate(self.tables):
            if self.last[i] is None:
                continue
            cls = self.last_cls[i]
            # the time tests first: most calls end there, with no array work
            if not self.green_flag[i] and t_end - self.since_state[i] > r.max_green + 1e-9:
                if (cls >= MINOR).any() and not (cls == YELLOW).any():
                    c["max_green"] += 1
                    self.green_flag[i] = True
            if t_end - self.red_since[i].min() > r.max_red + 1e-9:
                over = ~(cls >= MINOR) & tab.served & ~self.red_flag[i] & (t_end - self.red_since[i] > r.max_red + 1e-9)
                if over.any():
                    c["max_red"] += int(np.count_nonzero(over))
                    self.red_flag[i] |= over

    def total(self) -> int:
        return int(sum(self.counts.values()))


__all__ = [
    "FEATURES", "MONITORED", "GreenTime", "KeepWithinMaxGreen", "MaxRed", "NoConflictingGreens", "PhaseTable",
    "SignalMonitor", "SignalRules", "SignalState", "TrafficSpec", "MAJOR",
]
