"""One object per controlled traffic light (as sumo-rl's ``TrafficSignal``): its phases, timers, pending state
changes and lanes. The env orchestrates a list of them and is the only place that talks to SUMO; a signal never
calls libsumo, it says which states to show and when."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cps_lirl.domains.traffic.network import transition
from cps_lirl.domains.traffic.spec import PhaseTable, SignalState


@dataclass
class TrafficSignal:
    """A traffic light under control: its :class:`PhaseTable` (phases, yellow and all-red, conflicts), the lane
    indices it reads (into the env's lane arrays) and its timers. Times are whole simulated seconds.

    Attributes:
        tls_id: SUMO's id of the traffic light (the agent's name).
        table: the phases and transition rules the projection and the checker read.
        approach, incoming, outgoing: indices of its approach, in- and out-lanes in the env's lane arrays.
        current: the phase shown or being switched to (-1 before the first decision).
        green_start: when the current phase's green began (after its yellow and all-red).
        green_end: when the next decision falls due.
        red_since: per link, when it last lost its green.
        schedule: ``(time, state string)`` changes still to show, in time order.
    """

    tls_id: str
    table: PhaseTable
    approach: np.ndarray
    incoming: np.ndarray
    outgoing: np.ndarray
    current: int = -1
    green_start: int = 0
    green_end: int = 0
    red_since: np.ndarray = field(default_factory=lambda: np.zeros(0))
    schedule: list[tuple[int, str]] = field(default_factory=list)
    #: (current, next phase, yellow, all-red) -> the transition's ``(state, seconds)`` steps (a pure function of them)
    _transitions: dict[tuple[int, int, int, int], list[tuple[str, int]]] = field(default_factory=dict, repr=False)

    def reset(self) -> None:
        """Start of an episode: no phase chosen yet, every link red since 0."""
        self.current = -1
        self.green_start = 0
        self.green_end = 0
        self.red_since = np.zeros(self.table.n)
        self.schedule = []

    def due(self, now: int) -> bool:
        """Whether the signal is at a decision point."""
        return self.green_end <= now

    def state(self, now: int, halt: np.ndarray, count: np.ndarray) -> SignalState:
        """The :class:`SignalState` the spec reads at ``now`` (``halt`` / ``count``: the env's lane data)."""
        tab, cur = self.table, self.current
        green_now = tab.green[cur] if cur >= 0 else np.zeros(tab.n, bool)
        elapsed = float(now - self.green_start) if cur >= 0 else 0.0
        return SignalState(tab, float(now), cur, elapsed, self.red_since.copy(), green_now.copy(),
                           halt[self.incoming], count[self.incoming], count[self.outgoing])

    def apply(self, now: int, phase: int, green_s: int, yellow: int | None) -> bool:
        """Switch to ``phase`` for ``green_s`` seconds of green (extend it if it is the current one).

        The transition from the current phase shows its yellow and all-red first (``yellow`` given: a raw
        action's own yellow and no all-red). Returns whether new state changes were scheduled.
        """
        tab, cur = self.table, self.current
        if cur == phase:
            self.green_end = now + green_s
            return False
        if cur >= 0:
            y = tab.yellow_s if yellow is None else yellow
            ar = tab.allred_s if yellow is None else 0
            key = (cur, phase, y, ar)
            steps = self._transitions.get(key)
            if steps is None:  # the same few switches recur all episode: each built once
                steps = [(st, s) for st, s in transition(tab.phases[cur], tab.phases[phase], y, ar) if s > 0]
                self._transitions[key] = steps
            lost = tab.green[cur] & ~tab.green[phase]
            self.red_since[lost] = now
        else:
            steps = []
        t = now
        sched = []
        for st, secs in steps:
            sched.append((t, st))
            t += secs
        sched.append((t, tab.phases[phase]))
        self.schedule = sched
        self.current = phase
        self.green_start = t
        self.green_end = t + green_s
        return True

    def pop_due(self, t: int) -> list[str]:
        """The states to show at ``t``, in order (removed from the schedule)."""
        out = []
        while self.schedule and self.schedule[0][0] <= t:
            out.append(self.schedule.pop(0)[1])
        return out

    def next_change(self) -> float:
        """When the next scheduled state change falls (inf when none is pending)."""
        return self.schedule[0][0] if self.schedule else np.inf

    def timers(self, now: int, max_green: float, max_red: float) -> tuple[float, np.ndarray]:
        """Observation parts: the green's elapsed fraction of ``max_green`` and each link's red age / ``max_red``."""
        tab, cur = self.table, self.current
        elapsed = 0.0
        if cur >= 0:
            elapsed = min(max((now - self.green_start) / max_green, 0.0), 1.0)
            wait = np.where(tab.green[cur], 0.0, now - self.red_since)
        else:
            wait = now - self.red_since
        return elapsed, np.clip(wait / max_red, 0.0, 1.0)
