"""The per-second monitor: counts signal-rule violations from the states SUMO actually shows.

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
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np

from cps_lirl.domains.traffic.network import MINOR, YELLOW, classify, conflict_matrix, excused_by, stop_of

if TYPE_CHECKING:
    from cps_lirl.domains.traffic.spec import PhaseTable, SignalRules

MONITORED = ("conflict", "yellow", "all_red", "min_green", "max_green", "max_red")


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
        self._seen: list[dict[str, tuple[np.ndarray, int, np.ndarray]]] = [{} for _ in self.tables]
        self.reset(0.0)

    def reset(self, t0: float) -> None:
        self.t0 = t0
        self.counts = {k: 0 for k in MONITORED}
        n = [t.n for t in self.tables]
        self.last: list[str | None] = [None] * len(self.tables)
        self.last_cls = [np.zeros(k, np.uint8) for k in n]
        self.last_stop = [np.zeros(k, bool) for k in n]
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
        tab, r, c = self.tables[i], self._rules[i], self.counts
        cached = self._seen[i].get(st)
        if cached is None:  # states repeat: classify and count conflicts once per distinct string
            cls = classify(st)
            if cls.shape[0] != tab.n:
                raise ValueError(f"traffic light {tab.inter.tls_id!r} shows {st!r}, expected {tab.n} links")
            stop = stop_of(st)
            cached = (cls, int(np.count_nonzero(np.triu(conflict_matrix(tab.foes, tab.yields, cls, stop, tab.merge_yields), 1))), stop)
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
            c["yellow"] += int(np.count_nonzero(lost & ~new_y & ~self.last_stop[i] & ~self._exempt[i]))
            # yellow ending
            y_end = old_y & ~new_y
            c["yellow"] += int(np.count_nonzero(y_end & (t - self.yellow_since[i] < self._yellow[i] - 1e-9)))
            self.yellow_end[i][y_end] = t
            # links gaining green
            gain = ~old_green & new_green
            if gain.any():
                wait = t - self.red_since[i]
                late = gain & tab.served & (wait > r.max_red + 1e-9) & ~self.red_flag[i]
                c["max_red"] += int(np.count_nonzero(late))
                foes = tab.foes & ~excused_by(tab.yields, new, cached[2], tab.merge_yields)
                clear = (t - self.yellow_end[i]) < self._allred[i] - 1e-9
                clear = clear | new_y
                bad = gain & np.any(foes & clear[None, :], axis=1)
                c["all_red"] += int(np.count_nonzero(bad))
            self.green_since[i][gain] = t
            self.red_since[i][lost] = t
            self.red_flag[i][gain] = False
            self.yellow_since[i][~old_y & new_y] = t
            del prev
        else:  # runs in progress at the first second began before the record: their start is unknown
            self.green_since[i][:] = np.where(new >= MINOR, -np.inf, t)
            self.red_since[i][:] = t
            self.yellow_since[i][:] = np.where(new == YELLOW, -np.inf, t)
        self.last[i] = st
        self.last_cls[i] = new
        self.last_stop[i] = cached[2]
        self.since_state[i] = t
        self.green_flag[i] = False
        self.conf_now[i] = cached[1]

    def check_running(self, t_end: float) -> None:
        """Count ongoing runs that already exceed a limit at ``t_end`` (each run counted once)."""
        c = self.counts
        for i, tab in enumerate(self.tables):
            r = self._rules[i]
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



__all__ = ["MONITORED", "SignalMonitor"]
