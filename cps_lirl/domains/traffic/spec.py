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
  A light with a single conflict-free green (a fringe light whose program is ``G``, ``y``, ``r``)
  gets the all-red phase as a second candidate (:class:`PhaseTable`), so that at ``max_green`` its
  green ends as the program's does: yellow, all-red, red for at least ``min_green`` (rounded so the
  decision falls on the grid: 3 + 5 + 7 s with a 3 s yellow and 5 s all-red), then green again.  The
  alternative, a ``max_green`` derived as unbounded for such a light, would let a controller show
  one green for the whole run, which is not what the program or a traffic engineer does.
* decisions fall on a grid of ``decision_s`` seconds (default 5, as in sumo-rl's ``delta_time``):
  a green time is executed so that transition + green ends on the grid, and the green-time
  interval ``[lb, ub]`` of each phase is made of grid-compatible values inside
  ``[min_green, max_green]`` (with ``decision_s=1`` every whole second is allowed).
* ``max_red``: no movement served by the signal program stays red longer than ``max_red`` (default
  120 s).  This makes the feasible set depend on the state: a phase is feasible only when, after
  it (with its transition), a schedule of program greens at minimum green still reaches every
  waiting movement before its deadline (earliest-deadline-first).  The slack of that schedule
  bounds the green time from above.  From a state the schedule did not produce (a movement already
  past its deadline: a raw or foreign controller before, hostile test states, a program greens
  cycle longer than ``max_red``) no phase may pass; the mask then holds only
  :meth:`TrafficSpec.fallback` (keep the current green, else the program's next green, else
  all-red), so the feasible set is never empty, and the checker counts what that phase breaks.

Per light the rules are the declared ones where the network's own program keeps them and the
program's where it does not (:func:`intersection_rules`, ``SignalRules.derive``; the conflict rule
is the network's, :mod:`cps_lirl.domains.traffic.network`); :func:`rules_report` lists them.

Decision state: :class:`SignalState` (one intersection at a decision point).  Discrete candidates:
one pair (phase index, resource 0) per candidate phase; one continuous block: the green time
``[min_green, d_max(phase)]`` (a bounded one-variable box, decoded from ``[min_green, max_green]``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from cps_lirl.logic.spec import (
    Block, Candidates, ContinuousConstraint, DiscreteConstraint, HybridAction, HybridSpec,
)
from cps_lirl.domains.traffic.kernels import phase_numbers
from cps_lirl.domains.traffic.monitor import MONITORED, SignalMonitor
from cps_lirl.domains.traffic.network import MAJOR, Intersection, SumoInputError, candidate_phases, green_of
from cps_lirl.domains.traffic.program import ProgramTiming, program_timing
from cps_lirl.errors import ConfigError

#: scoring features of each candidate phase (columns of Candidates.features)
FEATURES = ("queue_share", "pressure", "is_current", "red_age", "slack", "served_share")

#: the default latents a policy's latent corrects (the env's ``prior`` option; the projection adds it to every latent,
#: :attr:`HybridSpec.latent_prior`): per name the weights of :data:`FEATURES`, then the green-time latent (-1: the
#: minimum green). ``none``: no default (the zero latent weighs no feature, so the first feasible phase wins ties,
#: with the middle of the green-time range). ``greedy``: the zero latent is the ``greedy`` controller (the phase with
#: the largest share of the halting vehicles, at the minimum green: on grid3x5, seed 20000, the same 31.55 s delay,
#: 2,917 veh/h); ``pressure``: the same with the pressure feature (max-pressure's score, normalised).
PRIORS = {"none": None,
          "greedy": np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0]),
          "pressure": np.array([0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0])}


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
        derive: take ``min_green`` / ``max_green`` / ``max_red`` (and the checked yellow and all-red)
            from the network's own program where it does not keep the declared value, per light, and
            say so (:func:`intersection_rules`, :func:`rules_report`); False: the declared values
            hold everywhere (a program that breaks them is counted; an unmeetable max_red raises).
    """

    min_green: float = 5.0
    max_green: float = 60.0
    max_red: float = 120.0
    yellow_s: float | None = None
    allred_s: float | None = None
    decision_s: int = 5
    derive: bool = True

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


#: the two candidate sets of :class:`PhaseTable`
PHASES = ("all", "program")


def intersection_rules(inter: Intersection, rules: SignalRules,
                       timing: ProgramTiming | None = None) -> tuple[SignalRules, dict[str, str]]:
    """The rules light ``inter`` keeps, and why each differs from the declared one.

    With ``rules.derive`` (the default) a declared value the network's own program does not keep is
    replaced by the program's (:mod:`cps_lirl.domains.traffic.program`), so that the program itself
    passes the checker: ``min_green`` lowered to the program's shortest green of a served link,
    ``max_green`` raised to its longest unchanged green state, ``max_red`` raised to its longest red of
    a served link.  The notes (rule -> one line) say which and by how much; an empty dict: every
    declared value holds.  ``derive=False``: the declared values, no notes.
    """
    notes: dict[str, str] = {}
    if not rules.derive:
        return rules, notes
    t = timing or program_timing(inter)
    lo, hi, red = rules.min_green, rules.max_green, rules.max_red
    short = t.shortest_green[t.served]
    short = float(short.min()) if short.size and np.isfinite(short).any() else np.inf
    if short < lo:
        notes["min_green"] = f"the program shows a {short:g} s green (declared {lo:g} s)"
        lo = short
    if t.longest_green_state > hi:
        notes["max_green"] = f"the program holds a green state {t.longest_green_state:g} s (declared {hi:g} s)"
        hi = t.longest_green_state
    longest = float(t.longest_red[t.served].max()) if t.served.any() else 0.0
    if longest > red:
        notes["max_red"] = f"the program keeps a served link red {longest:g} s (declared {red:g} s)"
        red = longest
    return replace(rules, min_green=lo, max_green=hi, max_red=red), notes


class PhaseTable:
    """One intersection's candidate phases, its rules and the derived masks (built once per network).

    ``phases``: ``"program"`` -- the program's own green phases (its green states, in program
    order), or ``"all"`` -- those plus one split phase per approach and the pairwise unions of
    program greens (:func:`~cps_lirl.domains.traffic.network.candidate_phases`; compositions that may
    conflict, masked).  The default is ``"all"``, the set every caller had before the choice existed:
    an agent's spaces depend on it (the observation's phase one-hot and the parameterised view are
    padded to the largest ``k``), so a different default would silently change the spaces of every
    traffic run and invalidate saved policies; it is also the env option's default.  ``"program"``
    keeps a controller to the movements the network was designed to serve together (conflict-free
    under the junction's right of way, where a union of two greens can put a ``G`` against a foe)
    and is the action set of sumo-rl / RESCO: choose it to compare with those benchmarks.  The
    max-red schedule and the fallback use the program greens in either set.  In either set, a light
    with fewer than two conflict-free phases also gets the all-red phase ``"r" * n`` (serving no link,
    so no max-red deadline and not a program green): with none, it is the always-feasible fallback;
    with one, it is what the green switches to at ``max_green`` (see the module docstring; noted).

    ``rules``: the light's own rules (:func:`intersection_rules`), read by the spec and the monitor;
    ``notes`` says where they differ from the declared ones.  Yellow and all-red: the executed
    yellow is ``max(network yellow, declared yellow, 3 s)``, the all-red the network's (or the
    declared one); the checker holds a transition to the shorter of that and what the program
    itself shows (``yellow_check_s``, ``allred_check_s``), so both the program and this
    environment's transitions pass.  Pedestrian crossings have no yellow (``yellow_exempt``), nor
    have vehicle links the program takes from ``G``/``g`` to red with no yellow (noted).
    """

    def __init__(self, inter: Intersection, rules: SignalRules, phases: str = "all") -> None:
        if phases not in PHASES:
            raise ConfigError("env", "phases", f"is {phases!r}", PHASES)
        self.inter = inter
        self.mode = phases
        self.n = inter.n_links
        self.timing = program_timing(inter)
        declared = rules
        rules, self.notes = intersection_rules(inter, declared, self.timing)
        cands = list(inter.greens) if phases == "program" else candidate_phases(inter)
        self.phases: list[str] = cands
        self.green = np.array([green_of(p) for p in self.phases], dtype=bool)  # (k, n)
        self.conflicts = np.array([inter.conflicts(p) for p in self.phases], dtype=np.int64)
        n_free = int((self.conflicts == 0).sum())
        if n_free < 2:  # the fallback needs a conflict-free phase, and one to leave it for at max_green
            self.phases.append("r" * self.n)
            self.green = np.vstack([self.green, np.zeros(self.n, bool)])
            self.conflicts = np.append(self.conflicts, 0)
            if n_free == 0:
                self.notes["conflict"] = "every program green conflicts; all-red added as the fallback phase"
            else:
                self.notes["phases"] = ("one conflict-free green; all-red added so that it ends at max_green "
                                        "(green, yellow, red, green, as the program cycles)")
        self.k = len(self.phases)
        self.program = np.array([p in inter.greens for p in self.phases], dtype=bool)
        self.served = self.green[self.program].any(axis=0)  # links the program serves (max-red applies)
        ny = int(inter.yellow_s)
        if rules.yellow_s is not None and rules.yellow_s < ny:
            raise SumoInputError(f"traffic light {inter.tls_id!r}: yellow {rules.yellow_s} s is shorter than the "
                                 f"network's {ny} s")
        self.yellow_s = int(np.ceil(max(ny, rules.yellow_s or 0, 3)))
        self.allred_s = int(np.ceil(inter.allred_s if rules.allred_s is None else rules.allred_s))
        self.yellow_check_s = float(self.yellow_s)
        self.allred_check_s = float(self.allred_s)
        #: links the yellow rule does not apply to: pedestrian crossings (a walk signal has no yellow; SUMO ends
        #: it with red, the clearance is the next phase) and unused indices; with derive, the program's own
        self.yellow_exempt = ~inter.vehicle
        if rules.derive:
            if self.timing.shortest_yellow < self.yellow_s:
                self.yellow_check_s = self.timing.shortest_yellow
                self.notes["yellow"] = (f"the program shows a {self.timing.shortest_yellow:g} s yellow; "
                                        f"{self.yellow_s} s executed")
            if self.timing.clearance < self.allred_s:
                self.allred_check_s = self.timing.clearance
                self.notes["all_red"] = (f"the program gives a foe green {self.timing.clearance:g} s after a yellow; "
                                         f"{self.allred_s} s executed")
            skip = self.timing.no_yellow & inter.vehicle
            if skip.any():
                self.yellow_exempt = self.yellow_exempt | skip
                self.notes.setdefault("yellow", f"vehicle links {np.flatnonzero(skip).tolist()} go from green to red "
                                      "with no yellow in the program: exempt")
        self.switch_s = self.yellow_s + self.allred_s
        n_prog = int(self.program.sum())
        #: length of one future phase in the max-red schedule: decision, transition, minimum green
        self.cycle_step = float(rules.up(rules.min_green + self.switch_s))
        need = (n_prog + 1) * self.cycle_step + self.switch_s
        if rules.max_red < need:
            if not rules.derive:
                raise SumoInputError(f"traffic light {inter.tls_id!r}: max_red {rules.max_red} s cannot be met; a "
                                     f"cycle of its {n_prog} program greens at min green (decision period "
                                     f"{rules.decision_s} s) needs {need:g} s")
            self.notes["max_red"] = (f"a cycle of its {n_prog} program greens at min green needs {need:g} s "
                                     f"(declared {declared.max_red:g} s)")
            rules = replace(rules, max_red=need)
        if rules.down(rules.max_green + self.switch_s) - self.switch_s < rules.up(rules.min_green + self.switch_s) \
                - self.switch_s:
            raise SumoInputError(f"traffic light {inter.tls_id!r}: no green time in [{rules.min_green:g}, "
                                 f"{rules.max_green:g}] s ends on the {rules.decision_s} s decision grid after a "
                                 f"{self.switch_s} s transition")
        self.rules = rules
        self.declared = declared
        # the max-red schedule: per link, the program greens that serve it
        self.cover = [[int(q) for q in np.flatnonzero(self.program) if self.green[q, j]] for j in range(self.n)]
        #: ``cover`` as one array for the kernel: link ``j``'s greens are ``cover_idx[cover_ptr[j]:cover_ptr[j+1]]``
        self.cover_ptr = np.cumsum([0] + [len(c) for c in self.cover]).astype(np.int64)
        self.cover_idx = np.array([q for c in self.cover for q in c], dtype=np.int64)
        leaves = self.green[:, None, :] & ~self.green[None, :, :]
        self.leaves = leaves.any(axis=2)  # (k, k): some link loses green from phase a to phase b
        # lanes: link -> incoming lane index, outgoing lane index (crossings and unused indices: none)
        self.vehicle = inter.vehicle
        self.in_lanes = list(inter.in_lanes)
        self.out_lanes = list(inter.out_lanes)
        self.link_in = np.array([self.in_lanes.index(x) if v else 0 for x, v in zip(inter.link_from, self.vehicle)],
                                dtype=np.int64)
        self.link_out = np.array([self.out_lanes.index(x) if v else 0 for x, v in zip(inter.link_to, self.vehicle)],
                                 dtype=np.int64)
        lane_of = np.zeros((self.k, len(self.in_lanes)), dtype=bool)
        for p in range(self.k):
            lane_of[p, self.link_in[self.green[p] & self.vehicle]] = True
        self.phase_lanes = lane_of.astype(np.float64)  # (k, n_in): lanes with a green link in the phase
        self.prog_idx = np.flatnonzero(self.program)
        #: program order of the program greens (the fallback's "next phase")
        order = {st: i for i, st in enumerate(inter.greens)}
        self.prog_order = sorted(self.prog_idx.tolist(), key=lambda q: order[self.phases[q]])
        self.foes = inter.foes
        self.yields = inter.yields
        self.merge_yields = inter.merge_yields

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

    def __init__(self, rules: SignalRules | None = None, prior: str = "none") -> None:
        self.rules = rules or SignalRules()
        self.rules.validate()
        if prior not in PRIORS:
            raise ConfigError("env", "prior", f"is {prior!r}", list(PRIORS))
        self.latent_prior = PRIORS[prior]
        self.discrete = [NoConflictingGreens(), KeepWithinMaxGreen(self), MaxRed(self)]
        self.continuous = [GreenTime(self)]

    # -- the state-dependent bounds -----------------------------------------------------------------
    def _numbers(self, s: SignalState) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(ok, lb, ub, features)`` of every candidate phase: :func:`~cps_lirl.domains.traffic.kernels.phase_numbers`
        (the references' numbers, one compiled call), once per state."""
        out = s._cache.get("numbers")
        if out is None:
            t = s.table
            r = t.rules
            out = phase_numbers(t.green, t.served, t.leaves, t.cover_ptr, t.cover_idx, t.phase_lanes, t.vehicle,
                                t.link_in, t.link_out, int(s.current), float(s.elapsed), float(s.now),
                                np.asarray(s.red_since, dtype=np.float64), np.asarray(s.green_now, dtype=np.bool_),
                                np.asarray(s.lane_queue, dtype=np.float64), np.asarray(s.lane_count, dtype=np.float64),
                                np.asarray(s.out_count, dtype=np.float64), float(t.switch_s), float(t.cycle_step),
                                float(r.min_green), float(r.max_green), float(r.max_red), float(r.decision_s))
            s._cache["numbers"] = out
        return out

    def limits(self, s: SignalState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per candidate phase: admissible by the max-red rule, green-time lower and upper bound
        (:meth:`limits_reference`'s numbers, compiled)."""
        ok, lb, ub, _ = self._numbers(s)
        return ok, lb, ub

    def limits_reference(self, s: SignalState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per candidate phase: admissible by the max-red rule, green-time lower and upper bound.

        Phase ``p`` shows after a transition of ``sw`` s; its green ``d`` ends on the decision grid.
        Then, earliest deadline first, each waiting movement's program green follows at one
        ``cycle_step`` per phase (decision, transition, minimum green); of the program greens that
        serve it, the one serving the most urgent other waiting movements (lexicographically by
        deadline; serving the most of them, as before, let a later deadline crowd out an earlier one:
        arterial4x4 at 330 s, the random policy, 17 max-red breaches in 1,200 s).  The schedule's smallest
        slack, rounded down to the grid, is how much longer than its minimum ``p`` may stay green.
        """
        t = s.table
        r = t.rules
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
        # links as bits in urgency order (the earliest deadline highest): comparing two phases' masks as
        # integers then prefers the phase that serves the most urgent waiting links (lexicographically)
        n = t.n
        weight = [0] * n
        for rank, j in enumerate(order):
            weight[j] = 1 << (n - 1 - rank)
        um = [sum(weight[j] for j in np.flatnonzero(g)) for g in t.green]
        served_u = sum(weight[j] for j in np.flatnonzero(t.served))
        slack = np.full(k, np.inf)
        for p in range(k):
            ru = served_u & ~um[p]
            kk, sl = 0, np.inf
            while ru:
                j = order[n - ru.bit_length()]  # the most urgent link still waiting
                sl = min(sl, dl[j] - (e_min[p] + kk * step + S))
                q = max(t.cover[j], key=lambda q: um[q] & ru)
                ru &= ~um[q]
                kk += 1
            slack[p] = sl
        extra = np.where(np.isfinite(slack), r.down(np.where(np.isfinite(slack), slack, 0.0)), np.inf)
        ub = np.minimum(ub, lb + extra)
        ok = gain_ok & (slack >= -1e-9) & (ub >= lb - 1e-9)
        return ok, lb, np.maximum(ub, lb)

    def green_limit(self, s: SignalState, p: int) -> tuple[bool, float]:
        """(admissible by the max-red rule, largest green time) of phase ``p`` in state ``s``."""
        ok, _, ub = self.limits(s)
        return bool(ok[p]), float(ub[p])

    # -- never an empty feasible set -------------------------------------------------------------------
    def fallback(self, s: SignalState) -> int:
        """The phase shown when no candidate satisfies every rule (always conflict-free).

        In order: keep the current phase if it is conflict-free, serves a link and another minimum
        green fits under the maximum; else the program's next green after the current one (the
        transition the program itself makes; after a non-program phase, the program green serving the
        link that has waited longest); else the first conflict-free phase other than the current one
        (all-red where the program has a single green or none, see :class:`PhaseTable`: the fallback
        never holds a green past ``max_green``).  Why this order: the rules can only all fail through ``max_red`` (a
        movement past its deadline, e.g. after a raw or foreign controller starved it, or a declared
        ``max_red`` the derivation did not raise); then the round the program makes is the schedule
        that serves every waiting movement soonest without breaking the conflict and max-green
        rules, and it is what the network's engineers would show.  The checker still counts the
        ``max_red`` the choice does not repair (:meth:`MaxRed.violations` reads the strict rule).
        """
        t = s.table
        r = t.rules
        free = t.conflicts == 0
        cur = s.current
        if cur >= 0 and free[cur] and t.green[cur].any() and s.elapsed + float(r.up(r.min_green)) <= r.max_green + 1e-9:
            return cur
        order = [q for q in t.prog_order if free[q]]
        if order:
            if cur >= 0 and cur in t.prog_order:
                i = t.prog_order.index(cur)
                for q in t.prog_order[i + 1:] + t.prog_order[: i + 1]:
                    if free[q] and q != cur:
                        return q
            else:
                wait = np.where(s.green_now, -np.inf, s.now - s.red_since)
                return max(order, key=lambda q: (float(np.max(np.where(t.green[q], wait, -np.inf))), -order.index(q)))
        other = [int(q) for q in np.flatnonzero(free) if q != cur]
        return other[0] if other else int(np.flatnonzero(free)[0])

    def feasible_mask(self, state: SignalState, cands: Candidates) -> np.ndarray:
        """The rules' mask (AND of every discrete constraint's); where it is empty, only :meth:`fallback`."""
        ok = super().feasible_mask(state, cands)
        if not ok.any():
            ok = np.asarray(cands.tasks) == self.fallback(state)
        return ok

    def snap(self, s: SignalState, p: int, x: float) -> int:
        """The executed green time: the grid-compatible value of ``[lb, ub]`` nearest to ``x``."""
        _, lb, ub = self.limits(s)
        g = s.table.rules.decision_s
        d = lb[p] + np.round((float(x) - lb[p]) / g) * g
        return int(round(float(np.clip(d, lb[p], ub[p]))))

    def phase_features(self, s: SignalState) -> np.ndarray:
        """The :data:`FEATURES` of every candidate phase (:meth:`phase_features_reference`'s numbers, compiled)."""
        return self._numbers(s)[3]

    def phase_features_reference(self, s: SignalState) -> np.ndarray:
        t, r = s.table.rules, s.table
        q = r.phase_lanes @ s.lane_queue
        q_share = q / max(1.0, float(s.lane_queue.sum()))
        press_link = np.where(r.vehicle, s.lane_count[r.link_in] - s.out_count[r.link_out], 0.0)
        press = r.green.astype(np.float64) @ press_link
        press = press / (1.0 + float(np.abs(press_link).sum()))
        cur = (np.arange(r.k) == s.current).astype(np.float64)
        age = np.where(s.green_now, 0.0, s.now - s.red_since)
        red_age = np.where(r.green, age[None, :], 0.0).max(axis=1) / t.max_red
        _, lb, ub = self.limits_reference(s)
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
        r = s.table.rules
        keep = tasks == s.current
        return ~keep | (s.elapsed + r.up(r.min_green) <= r.max_green + 1e-9)

    def violations(self, s: SignalState, action: HybridAction) -> int:
        r = s.table.rules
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
            d = float(np.asarray(x).reshape(-1)[0]) if x is not None else s.table.rules.min_green
            bad += int((not ok) or d > dmax + 1e-6)
        return bad


class GreenTime(ContinuousConstraint):
    """The green time lies in ``[min_green, max_green]`` (finite)."""

    name = "min_green"

    def __init__(self, spec: TrafficSpec) -> None:
        self.spec = spec

    def violations(self, s: SignalState, action: HybridAction) -> int:
        r = s.table.rules
        bad = 0
        for x in action.x:
            d = float(np.asarray(x).reshape(-1)[0])
            bad += int((not np.isfinite(d)) or d < r.min_green - 1e-6)
        return bad


# ------------------------------------------------------------------------------------------------
# the rules each light keeps, as a table
# ------------------------------------------------------------------------------------------------
REPORT_FIELDS = ("tls_id", "rule", "value", "executed", "declared", "source", "note")


def rules_report(network: Any, rules: SignalRules | None = None, phases: str = "all") -> list[dict[str, Any]]:
    """One row per light and rule: what a controller must keep on ``network`` under ``rules``.

    Fields (:data:`REPORT_FIELDS`): ``tls_id``; ``rule`` (``conflict``, ``yellow``, ``all_red``,
    ``min_green``, ``max_green``, ``max_red``, ``phases``); ``value`` -- the limit the checker holds
    (seconds; for ``conflict`` the number of foe link pairs, for ``phases`` the number of candidate
    phases); ``executed`` -- the yellow / all-red this environment's own transitions show (None for
    the other rules); ``declared`` -- the declared value (None where the rule has none); ``source``
    -- ``declared``, ``network`` (read from the junction or the program's timing as is) or
    ``program`` (the declared value replaced because the program does not keep it); ``note`` -- why,
    in one line.  ``network``: a :class:`~cps_lirl.domains.traffic.network.SignalNetwork`.
    """
    rules = rules or SignalRules()
    rows: list[dict[str, Any]] = []
    for inter in network.intersections:
        t = PhaseTable(inter, rules, phases)
        n_foe = int(np.count_nonzero(np.triu(inter.foes, 1)))
        n_yield = int(np.count_nonzero(np.triu(inter.foes & (inter.yields | inter.yields.T), 1)))
        kinds = list(inter.link_kind) or ["vehicle"] * inter.n_links
        n_cross, n_none = kinds.count("crossing"), kinds.count("none")

        def row(rule: str, value: Any, executed: Any, declared: Any, source: str, note: str) -> None:
            rows.append(dict(zip(REPORT_FIELDS, (inter.tls_id, rule, value, executed, declared, source, note))))

        row("conflict", n_foe, None, None, "network",
            f"{inter.n_links} links ({n_cross} crossings, {n_none} unused); foe pairs from the junction's foes bits, "
            f"{n_yield} with a yield (a g that yields, or any s, is no conflict)" + _note(t, "conflict"))
        for rule, chk, ex, dec in (("yellow", t.yellow_check_s, t.yellow_s, rules.yellow_s),
                                   ("all_red", t.allred_check_s, t.allred_s, rules.allred_s)):
            src = "program" if rule in t.notes else ("declared" if dec is not None else "network")
            row(rule, float(chk), int(ex), dec, src, t.notes.get(rule, "the network's program" if dec is None
                                                                  else "declared"))
        for rule in ("min_green", "max_green", "max_red"):
            val, dec = float(getattr(t.rules, rule)), float(getattr(rules, rule))
            src = "program" if rule in t.notes else "declared"
            row(rule, val, None, dec, src, t.notes.get(rule, ""))
        row("phases", t.k, None, None, "network", f"{phases}: {int(t.program.sum())} program greens, "
            f"{int((t.conflicts == 0).sum())} conflict-free ({inter.program_type} program {inter.program_id!r})"
            + _note(t, "phases"))
    return rows


def _note(t: PhaseTable, rule: str) -> str:
    return f"; {t.notes[rule]}" if rule in t.notes else ""


def format_rules_report(rows: list[dict[str, Any]]) -> str:
    """The report as a plain text table (one line per row, columns aligned)."""
    def cell(v: Any) -> str:
        return "" if v is None else (f"{v:g}" if isinstance(v, float) else str(v))
    cols = [[f] + [cell(r[f]) for r in rows] for f in REPORT_FIELDS]
    width = [max(map(len, c)) for c in cols[:-1]]
    lines = []
    for i in range(len(rows) + 1):
        lines.append("  ".join(c[i].ljust(w) for c, w in zip(cols[:-1], width)) + "  " + cols[-1][i])
    return "\n".join(x.rstrip() for x in lines)


__all__ = [
    "FEATURES", "MONITORED", "PHASES", "REPORT_FIELDS", "GreenTime", "KeepWithinMaxGreen", "MaxRed",
    "NoConflictingGreens", "PhaseTable", "SignalMonitor", "SignalRules", "SignalState", "TrafficSpec", "MAJOR",
    "format_rules_report", "intersection_rules", "rules_report",
]
