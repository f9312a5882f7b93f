"""The offline reference of the EV station (``offline-plan``): a MILP plan of the whole day, and its bounds.

``offline-plan`` (formerly ``offline-optimal``, still accepted with a deprecation line) has perfect knowledge
of the day's sessions: an integral plan of the whole day (a MILP over plug-ins and powers with HiGHS,
:func:`solve_offline`) that fits the simulator's own rows at every step, replayed exactly through a
:class:`~cps_lirl.projection.Preference`; it reports its revenue, an upper bound and the gap. It returns a
result on every valid input; its ``status`` (:data:`STATUSES`) says what it is: ``optimal`` only when the gap
to the bound is at most :data:`OPTIMAL_GAP`, ``feasible`` (a MILP plan that fits the simulator as solved),
``repaired`` (re-optimised under tighter rows until it fitted), ``fallback-edf`` (EDF's own day: no repaired
plan fitted, or it earned less than EDF), ``empty``. The plan starts from EDF's day and is never worse.
The rule-based controllers are :mod:`cps_lirl.domains.evgrid.controllers`.

Determinism: the plan is the same on every run for a given input and ``time_limit``. HiGHS runs with
``random_seed = 0`` and ``threads = 1``; it offers no work-unit limit, so every solve that can stop early stops
on a deterministic count: each MILP's share of ``time_limit`` becomes a node limit (:data:`NODES_PER_S` per
second) and a limit on HiGHS's own limit checks (``CHECKS_PER_S``, counted in its MIP interrupt callback, which
also bounds a long root node); the LNS windows run in order until their simplex iterations reach
:data:`LNS_ITERS_PER_S` per second of their share; the session bound stops at its round limit or convergence;
the LPs run to optimality. The wall clock is only a far guard (``GUARD_MIN_S`` + ``CLOCK_CAP`` x the share for a
MILP, :data:`LP_GUARD_S` for an LP, :data:`SESSION_MIN_S` or ``CLOCK_CAP`` x ``time_limit`` for the session
bound); a solve it stops is counted in ``offline/clock_stops`` (where > 0 the plan can differ under another
machine load). ``time_limit`` is thus a work budget: the wall time follows it on an idle machine and grows with
the load. An LNS window's improvement is kept only where it fits the simulator's rows (as solved, or repaired;
see :func:`solve_offline`), so one schedule that only the relaxed rows carry does not end the day on EDF's.

The offline model (:mod:`cps_lirl.domains.evgrid.offline_model`)
-----------------------------------------------------------------
Chargers with identical electrical data (bus, power factor, limit, connectors, price) form a group.
Variables per car ``c``, group ``g`` and step ``t`` of the car's stay: ``o`` (binary, the car occupies
a charger of ``g``), ``p`` (kW), ``s`` (binary, the car is plugged in at ``t``; only while it may still
wait) and per car and step ``e`` (energy delivered so far). Constraints, each the simulator's rule:
at most one plug-in per car, on one charger at a time; occupied from the plug-in on and without
gaps; unplugged before departure only when full (``E (o[t-1] - o[t]) <= e[t-1]``); at most ``n_g``
cars per group (charger exclusivity; connector compatibility and availability by construction);
``p <= min(car max, charger limit) o``; ``e <= E`` requested; the queue never holds more than its size
(so no arrival is turned away; the bound drops these rows); and at every step the projection's
LinDistFlow rows. Objective (``objective``, :data:`~cps_lirl.domains.evgrid.offline_model.OBJECTIVES`):
``revenue`` (energy sold times price minus tariff) or ``net_revenue`` (the default wherever the station file sets
a demand charge or a session fee): the revenue plus ``session_fee`` per plug-in minus
``demand_charge_per_kw x peak``, with ``peak >= import_t`` at every step (``import_t`` = base load net of PV plus
every charger's kW, at the transformer), each plus ``START_BONUS`` per car served (a tie-break). The idle fee
needs no term (the plan's full cars leave); a station-owned PV plant's output is credited in the energy cost of
both (:mod:`~cps_lirl.domains.evgrid.offline_model`). The plan, its LP bound and the session bound all maximise
the same objective (:attr:`OfflinePlan.objective`, in the output as ``offline/objective``); with ``revenue`` on a
station with charges, ``net_revenue <= bound + session_fee x cars served`` (the demand charge only subtracts).
A station with ``arrivals.leave_when_full: false`` is refused (the plan lets a full car leave early).

A stationary battery (the station file's ``battery`` block) is in the model: per step its charge and discharge
(the env's signed power is their difference) and its stored energy under the env's efficiency rule, its power in
the step's grid rows at its bus, in the peak rows and in the purchase ``max(0, charging - pv + p_b)``
(:mod:`~cps_lirl.domains.evgrid.offline_model`; the session bound's battery block,
:mod:`~cps_lirl.domains.evgrid.bounds`). The relaxed rows take the battery's least margin bound
(:func:`~cps_lirl.domains.evgrid.offline_model.battery_margin_kw`), the simulator's rows along a plan its bound
at the energy the plan leaves it, the worst-case rows its full power. The plan's battery charges or discharges
at each step, never both (``one_way``: where a solve's split variables do both, the direction of their net is
fixed and the powers re-optimised). Its powers are free in every LP and MILP of the plan, so the tightening
rounds and the repair re-optimise them with the cars' (the misfit check counts its load and its margin bound).
The replay hands it to the env as the block's battery entry (its preferred power, clipped to the step's range,
which the plan's stored energy keeps it inside to rounding); the plan's money is computed on that clipped power (:func:`~cps_lirl.domains.evgrid.offline_model.battery_path`), so the replay
earns it. With a battery EDF's fallback day is the better of its two battery rules (``idle``, ``price``).

The env prices the peak on the exact flow, losses included. The model's ``import_t`` leaves out the losses the
chargers add: the bounds take the base load's import without losses too (the exact import is never below the
lossless sum, so each stays an upper bound on ``net_revenue``), the plan the base load's exact import (its own
losses included); the plan's ``net_revenue`` (:attr:`OfflinePlan.objective_value`) is then computed on the exact
flow of every step along it, as its replay computes it, and the plan is compared with EDF and its bound on it.

The rows' right-hand sides carry the linearisation margins, and the simulator computes those from
the bounds of the cars connected *now* (more cars, less room). Hence two versions of the model:

* relaxed -- margins of the base load alone, the widest rows the simulator ever allows. Every
  trajectory of the simulator is one of its solutions (without the queue rows), so its LP value is an
  upper bound on the daily revenue of *any* controller;
* the plan -- solved on the relaxed rows, then checked against the rows the simulator will build
  along it (its margins recomputed from the plan's connected cars and remaining energy); where the
  plan does not fit, those rows are tightened to the simulator's and the plan's powers re-optimised
  with its plug-in schedule fixed (an LP), until it fits (worst-case margins -- every charger at its
  limit, the tightest the simulator ever builds -- as the last resort). Where even these leave no powers
  for the schedule (a car the plan unplugs early cannot be full by then), the *repair* keeps the plan's
  plug-ins (group and step) and re-optimises when each car leaves and its powers under the worst-case
  rows (a small MILP); where that fails too, or the fitted plan earns less than EDF's own day, the day
  is EDF's (``fallback-edf``). The plan then lies inside the simulator's rows at every step: its replay
  earns its revenue exactly.

The reported upper bound is the lower of that LP value and the *session bound*
(:mod:`cps_lirl.domains.evgrid.bounds`): column generation over each car's integral sessions (charger
group, plug-in step, leaving step, powers), with only the charger counts and the grid rows coupling the
cars. It removes the LP's fractional unplugging and is 1-2% tighter on ``evgrid/default``.

A day of ``evgrid/default`` has ~6,000 binaries and a weak LP relaxation (fractional occupancy), which
HiGHS does not close in minutes. The MILP is therefore solved from good starts: EDF's own day with
re-optimised powers (an LP), and the *restricted* model in which a car stays until departure; the
better seeds a large-neighbourhood search -- windows of ``LNS_WINDOW`` steps of arrivals, whose cars'
binaries are free while the rest stay at the incumbent, each a small MILP from the incumbent. The
plan is a feasible lower bound on the optimum; the report gives it, the bound and the gap between them.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np
import scipy.sparse as sp

from cps_lirl.agents.policies import Policy
from cps_lirl.logic.spec import Block
from cps_lirl.domains.evgrid.bounds import session_bound
from cps_lirl.domains.evgrid.controllers import EDFPolicy
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.groups import central_env as _env
from cps_lirl.domains.evgrid.groups import charger_groups
from cps_lirl.domains.evgrid.tariff import charging_price
from cps_lirl.errors import ConfigError
from cps_lirl.domains.evgrid.offline_model import (  # the model part (names kept importable from here too)
    BATTERY,
    BATTERY_BOTH_KW,
    CLOCK_CAP,
    CLOCK_STOPS,
    EMPTY_KWH,  # noqa: F401
    MIN_NODES,  # noqa: F401
    NODES_PER_S,  # noqa: F401
    OBJECTIVES,
    START_BONUS,  # noqa: F401
    _build_model,
    _highs,
    _Model,  # noqa: F401
    _plan_from,
    _simulator_rhs,  # solve_offline looks it up here: a monkeypatch on offline._simulator_rhs takes effect
    _Solved,  # noqa: F401
    _warm_start,
    battery_path,
    plan_battery_kw,
    relaxed_rows,
    worst_rows,
)
from cps_lirl.projection.projector import Preference

log = logging.getLogger(__name__)

#: what :attr:`OfflinePlan.status` says: ``optimal`` (gap to the bound at most :data:`OPTIMAL_GAP`), ``feasible``
#: (the MILP plan fits the simulator's rows as solved), ``repaired`` (its powers, or its leaving steps, were
#: re-optimised under tighter rows until it fitted), ``fallback-edf`` (no repaired plan fitted, or it earned less
#: than EDF: the day is EDF's own), ``empty`` (no car can be served)
STATUSES = ("optimal", "feasible", "repaired", "fallback-edf", "empty")


@dataclass
class OfflinePlan:
    """A day's integral plan and what is known about the optimum.

    ``plug`` maps a car to ``(charger group, step)`` of its plug-in; ``power`` maps ``(car, step)`` to kW, and
    with a battery ``(BATTERY, step)`` (car ``-1``) to its signed kW (+ charging).
    ``objective`` is what the plan maximises (``revenue`` or ``net_revenue``), ``objective_value`` the plan's
    value of it as its replay computes it; ``objective_revenue`` is the plan's revenue (energy margin; the replay
    reproduces it), ``net_revenue``, ``fees`` and ``peak_import_kw`` the replay's (exact flow). ``bound_revenue``
    is an upper bound on the ``objective`` of *any* controller on this day (the lower of the relaxed model's LP
    value and the session bound, never below the plan), ``lp_bound_revenue`` the LP value itself,
    ``session_bound_revenue`` the session (Dantzig-Wolfe) bound of :mod:`cps_lirl.domains.evgrid.bounds`
    (``nan`` when not computed), ``gap`` the relative gap ``(bound - objective_value) / bound``. ``edf_revenue``
    is EDF's revenue, ``edf_value`` its ``objective`` (with a battery EDF's better rule, ``edf_battery``).
    ``battery_savings`` is the plan's (the env's metric; ``nan`` without a battery). ``status`` is one of
    :data:`STATUSES`.
    """

    plug: dict[int, tuple[int, int]]
    power: dict[tuple[int, int], float]
    objective_revenue: float
    bound_revenue: float
    lp_bound_revenue: float
    status: str
    mip_gap: float
    solve_s: float
    n_binaries: int
    rounds: int
    charger_group: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    leave: dict[int, int] = field(default_factory=dict)  # car -> first step it no longer occupies a charger
    session_bound_revenue: float = float("nan")
    session_converged: bool = False
    edf_revenue: float = float("nan")  # the fallback controller's own day on the same sessions
    detail: str = ""  # how the plan was found (starts, LNS windows, repairs), or why the fallback was taken
    clock_stops: int = 0  # HiGHS solves of this plan stopped by the wall clock (0: the same plan on every run)
    objective: str = "revenue"  # what the plan and its bounds maximise (OBJECTIVES)
    objective_value: float = float("nan")  # the plan's objective (revenue or net_revenue) as its replay has it
    net_revenue: float = float("nan")  # revenue + fees - demand charge of the plan (exact flow)
    fees: float = 0.0  # session fees of the plan
    peak_import_kw: float = float("nan")  # the plan's peak import at the transformer (exact flow, kW)
    edf_value: float = float("nan")  # EDF's day's objective
    edf_battery: str = "idle"  # EDF's battery rule of the fallback day (with a battery the better of idle, price)
    battery_savings: float = float("nan")  # the plan's battery_savings as its replay has it (nan without a battery)

    def __post_init__(self) -> None:
        if not np.isfinite(self.objective_value) and self.objective == "revenue":
            self.objective_value = self.objective_revenue

    @property
    def gap(self) -> float:
        b = self.bound_revenue
        return float((b - self.objective_value) / abs(b)) if b and np.isfinite(b) else float("nan")


class PlanMoney(NamedTuple):
    """A plan's money as the env computes it along its replay."""

    revenue: float  # sales - energy cost (the station-owned PV credited: tariff.charging_price)
    fees: float  # session fees
    peak_import_kw: float  # the highest step-mean import at the transformer (exact flow, >= 0)
    net_revenue: float  # revenue + fees - demand_charge_per_kw x peak_import_kw
    battery_savings: float = 0.0  # what the battery changed in the energy cost (the env's battery_savings)


def _plan_money(e: Any, plan: tuple[dict, dict, dict], grp: np.ndarray) -> PlanMoney:
    """The plan's money, each step's powers put on its cars' charger groups and the exact flow solved at every step
    of the day (the chargers of a group share bus and power factor, so which member a car takes is immaterial).
    With a battery its planned power, clipped as the replay clips it (:func:`battery_path`), joins the purchase
    ``tariff dt max(0, charging - pv + p_b)`` and the flow, as in the env."""
    st = e.station
    grid, H, dt = st.grid, e.horizon, st.dt_h
    plug, power, leave = plan
    members = {g: list(np.flatnonzero(grp == g)) for g in range(int(grp.max()) + 1)}
    P = np.zeros((H, grid.R))
    used: dict[tuple[int, int], int] = {}
    for (c, t), p in sorted(power.items()):
        if c == BATTERY:
            continue
        g, t0 = plug[c]
        if not t0 <= t < leave.get(c, H):  # the replay connects a car from its plug-in to its leaving step only
            continue
        k = used.get((t, g), 0)
        used[(t, g)] = k + 1
        P[t, members[g][min(k, len(members[g]) - 1)]] += p
    credit = st.pv.station_kw if st.pv is not None else np.zeros(H)
    pb = battery_path(st.battery, plan_battery_kw(power, H), dt)[0] if st.battery is not None else None
    revenue = 0.0
    peak = 0.0
    saved = 0.0
    for t in range(H):
        price = charging_price(float(st.tariff[t]), P[t], float(credit[t]))
        cost = float(np.sum(P[t]) * price * dt)
        if pb is not None:  # the chargers and the battery buy together (battery.py)
            demand = float(np.sum(P[t])) - float(credit[t])
            delta = float(st.tariff[t]) * dt * (max(demand + pb[t], 0.0) - max(demand, 0.0))
            cost += delta
            saved -= delta
        revenue += float(np.sum(P[t] * st.sell_price) * dt) - cost
        peak = max(peak, float(grid.check(t, P[t] if pb is None else np.append(P[t], pb[t])).transformer_kw))
    fees = st.charges.session_fee * len(plug)
    return PlanMoney(revenue, fees, peak, revenue + fees - st.charges.demand_charge_per_kw * peak, saved)



#: share of the time limit for the restricted model (no unplugging before departure); the rest is for the LNS
RESTRICTED_SHARE = 0.2
#: LNS window (steps of arrival whose cars' binaries are free) and its stride
LNS_WINDOW = 24
LNS_STRIDE = 12
#: kW every grid row of the offline model keeps free, so that the plan lies strictly inside the simulator's rows
PLAN_SLACK_KW = 1e-4

#: wall-clock guard [s] of the LPs (bound, power re-optimisation): they run to optimality, not to ``time_limit``
#: (an LP stopped early would leave no bound, or no powers, for a reason that is only the machine's load)
LP_GUARD_S = 600.0
#: the LNS's deterministic work budget: simplex iterations per second of its share of ``time_limit`` (the windows
#: run in order until their iterations reach it; a window's own solve is bounded by its node limit)
LNS_ITERS_PER_S = 4000
#: the session bound stops at its round limit or convergence; its wall clock is a far guard of this many seconds
#: (at least), or ``CLOCK_CAP`` times ``time_limit``; a stop by it is counted in ``clock_stops``
SESSION_MIN_S = 60.0
#: relative gap below which the plan is reported ``optimal`` (HiGHS's own default ``mip_rel_gap``)
OPTIMAL_GAP = 1e-4


def _policy_day(e: Any, policy: Policy) -> EVGridEnv:
    """``policy``'s day on a fresh copy of the simulator (the same sessions), run to the end."""
    sim = EVGridEnv(e.station, horizon=e.horizon)
    obs, _ = sim.reset(seed=0, options={"sessions": e.sessions})
    policy.reset(sim, 0)
    while True:
        obs, _, term, _, _ = sim.step(policy.act(sim, obs))
        if term:
            break
    return sim


def default_objective(station: Any) -> str:
    """``net_revenue`` where the station file sets a demand charge or a session fee, else ``revenue``."""
    ch = station.charges
    return "net_revenue" if ch.demand_charge_per_kw > 0 or ch.session_fee > 0 else "revenue"


def solve_offline(env: Any, time_limit: float = 60.0, mip_rel_gap: float = 1e-3, max_rounds: int = 5,
                  objective: str | None = None) -> OfflinePlan:
    """The perfect-knowledge optimum of the env's current day (call after ``reset``), see the module docstring.

    ``time_limit`` [s] bounds the MILP solves (``RESTRICTED_SHARE`` of it for the restricted model, the rest
    shared by the LNS windows, each as a node limit, :func:`_highs`); the LPs (bound, power re-optimisation)
    run to optimality on top, the session bound for at least :data:`SESSION_MIN_S`. ``objective``
    (:data:`~cps_lirl.domains.evgrid.offline_model.OBJECTIVES`, default :func:`default_objective`): what the plan
    and its bounds maximise.
    """
    e = _env(env)
    st = e.station
    if not st.leave_when_full:  # the plan unplugs a full car early; the simulator would keep it plugged in
        raise ConfigError(st.name, "arrivals.leave_when_full", "is false: the offline plan lets full cars leave",
                          "true (the default) for offline-plan")
    objective = default_objective(st) if objective is None else objective
    if objective not in OBJECTIVES:
        raise ConfigError("offline-plan", "objective", f"is {objective!r}", OBJECTIVES)
    grid = st.grid
    H = e.horizon
    S = grid.feeder.s_base_kva
    grp = charger_groups(e)
    t0 = time.perf_counter()
    mdl = _build_model(e, grp, objective)
    nv = len(mdl.cost)
    bat = st.battery
    cost_plan = mdl.cost + mdl.tie_cost  # the plan's solves: a battery that charges and discharges at once costs
    if not mdl.idx_o and bat is None:  # no car can be served (the model's only column may be the peak)
        empty = _plan_money(e, ({}, {}, {}), grp)
        value = empty.net_revenue if objective == "net_revenue" else 0.0
        return OfflinePlan({}, {}, 0.0, value, value, "empty", 0.0, 0.0, 0, 0, grp, edf_revenue=0.0,
                           objective=objective, objective_value=value, net_revenue=empty.net_revenue,
                           peak_import_kw=empty.peak_import_kw, edf_value=value)
    tt = np.array([t for t, _ in mdl.grid_rows], dtype=np.int64)
    kk = np.array([k for _, k in mdl.grid_rows], dtype=np.int64)
    relaxed_rhs = relaxed_rows(st, H)  # the widest rows
    worst_rhs = worst_rows(st, H)  # every charger (and the battery) at its limit
    n_stay = mdl.M_stay.shape[0]
    M_restricted = sp.vstack([mdl.M, mdl.M_stay]).tocsr()
    lo_restricted = np.concatenate([mdl.lo, np.zeros(n_stay)])
    A_kw = grid.A_full * S
    is_int = mdl.integrality.astype(bool)
    no_int = np.zeros(nv)
    # the peak rows: the bounds keep the model's lossless base import, the plan takes the base load's exact one
    plan_base = np.zeros(H)
    hi_plan = mdl.hi.copy()
    if mdl.peak_col >= 0:
        plan_base = np.array([grid.check(t, np.zeros(grid.R)).transformer_kw for t in range(H)])
        hi_plan[mdl.peak_rows] = -plan_base

    def grid_hi(rhs: np.ndarray, base: np.ndarray = hi_plan) -> np.ndarray:
        hi = base.copy()
        hi[mdl.n_fixed_rows:] = rhs[tt, kk] - PLAN_SLACK_KW
        return hi

    def revenue_of(x: np.ndarray | None) -> float:
        return -np.inf if x is None else float(-(mdl.cost @ x))

    def powers_for(x: np.ndarray, rhs: np.ndarray, ub0: np.ndarray | None = None) -> np.ndarray | None:
        """The best powers for ``x``'s plug-in schedule (its binaries fixed) under the rows ``rhs``: an LP
        (``ub0``: the columns' upper bounds, default the model's)."""
        lb = np.zeros(nv)
        ub = (mdl.ub if ub0 is None else ub0).copy()
        lb[is_int] = ub[is_int] = np.round(x[is_int])
        xx = _highs(cost_plan, no_int, ub, mdl.M, mdl.lo, grid_hi(rhs), LP_GUARD_S, mip_rel_gap, lb=lb).x
        return xx if ub0 is not None else one_way(xx, rhs)

    def one_way(x: np.ndarray | None, rhs: np.ndarray) -> np.ndarray | None:
        """``x`` with the battery charging or discharging at each step, never both (the env's battery has one
        signed power): at a step where the split variables do both beyond rounding, the direction of their net is
        fixed (the other's bound set to 0) and the powers re-optimised under ``rhs`` (an LP, the plug-in schedule
        fixed); ``None`` where that leaves no powers."""
        if x is None or bat is None:
            return x
        c, d = x[mdl.bat_c], x[mdl.bat_d]
        both = np.minimum(c, d) > BATTERY_BOTH_KW
        if not both.any():
            return x
        ub = mdl.ub.copy()
        ub[mdl.bat_d[both & (c >= d)]] = 0.0
        ub[mdl.bat_c[both & (c < d)]] = 0.0
        log.debug("offline-plan: the battery charges and discharges at once at %d step(s): refitted one way",
                  int(both.sum()))
        return powers_for(x, rhs, ub)

    # the bound: LP relaxation of the relaxed model (no queue rows) -- every simulator trajectory is one of
    # its solutions
    lo_bound = mdl.lo.copy()
    lo_bound[mdl.queue_rows] = -np.inf
    lp = _highs(mdl.cost, no_int, mdl.ub, mdl.M, lo_bound, grid_hi(relaxed_rhs, mdl.hi), LP_GUARD_S, mip_rel_gap)
    lp_bound = -lp.objective if lp.x is not None else float("inf")
    # the session bound: each car's rules integral, only the charger counts and the grid rows relaxed
    sb = session_bound(e, time_limit=max(CLOCK_CAP * time_limit, SESSION_MIN_S), objective=objective)
    bound = min(lp_bound, sb.bound)
    log.debug("offline-plan: LP bound %.3f, session bound %.3f (%s, %d rounds, %.1f s)", lp_bound, sb.bound,
              "converged" if sb.converged else "stopped", sb.rounds, sb.solve_s)
    # the fallback: EDF's own day on the simulator (feasible by construction); the plan starts from it and is
    # never worse. With a battery, the better of EDF's two battery rules (idle, price)
    edf_rule, edf_sim = "idle", _policy_day(e, EDFPolicy())
    if bat is not None:
        priced = _policy_day(e, EDFPolicy(battery="price"))
        if priced.episode_metrics()[objective] > edf_sim.episode_metrics()[objective]:
            edf_rule, edf_sim = "price", priced
    edf_m = edf_sim.episode_metrics()
    edf_revenue = float(edf_m["revenue"])
    edf_value = float(edf_m[objective])
    x_edf = _warm_start(e, mdl, grp, edf_sim, plan_base)
    clock0 = CLOCK_STOPS[0] - int(sb.clock_stopped)  # the session bound's guard counts as a clock stop

    def fallback(why: str) -> OfflinePlan:
        log.info("offline-plan: fallback-edf: %s; the plan is EDF's own day: %s %.3f, upper bound %.3f (LP %.3f, "
                 "sessions %.3f)", why, objective, edf_value, max(bound, edf_value), lp_bound, sb.bound)
        plug, power, leave = _plan_from(e, mdl, x_edf, grp) if x_edf is not None else ({}, {}, {})
        return OfflinePlan(plug, power, edf_revenue, max(bound, edf_value), lp_bound, "fallback-edf", float("nan"),
                           time.perf_counter() - t0, int(mdl.integrality.sum()), 0, grp, leave, sb.bound,
                           sb.converged, edf_revenue=edf_revenue, detail=why, clock_stops=CLOCK_STOPS[0] - clock0,
                           objective=objective, objective_value=edf_value, net_revenue=float(edf_m["net_revenue"]),
                           fees=float(edf_m["fees"]), peak_import_kw=float(edf_m["peak_import_kw"]),
                           edf_value=edf_value, edf_battery=edf_rule,
                           battery_savings=float(edf_m.get("battery_savings", float("nan"))))

    # starts: EDF's day with re-optimised powers; the restricted model (no unplugging before departure)
    starts: list[tuple[str, np.ndarray]] = []
    if x_edf is not None:
        x_edf_lp = powers_for(x_edf, relaxed_rhs)
        log.debug("offline-plan: EDF %.3f, with optimal powers %.3f", revenue_of(x_edf), revenue_of(x_edf_lp))
        starts += [("edf", x_edf)] + ([("edf+lp", x_edf_lp)] if x_edf_lp is not None else [])
    hi = grid_hi(relaxed_rhs)
    ta = time.perf_counter()
    a = _highs(cost_plan, mdl.integrality, mdl.ub, M_restricted, lo_restricted, np.concatenate([hi, np.zeros(n_stay)]),
               RESTRICTED_SHARE * time_limit, mip_rel_gap, nodes_for=RESTRICTED_SHARE * time_limit)
    x_a = one_way(a.x, relaxed_rhs)
    if x_a is not None:
        starts.append(("restricted", x_a))
    log.debug("offline-plan: restricted model %s %.3f in %.1f s", a.status, revenue_of(a.x), time.perf_counter() - ta)
    if not starts:
        return fallback(f"HiGHS found no plan ({a.status}) and EDF's day is not a point of the model")
    best_name, x = max(starts, key=lambda kv: revenue_of(kv[1]))
    def misfit(xx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The simulator's rows along ``xx``'s plan and where the plan's load exceeds them (steps x rows)."""
        cand = _plan_from(e, mdl, xx, grp)
        sim = _simulator_rhs(e, cand, grp)
        load = np.zeros((H, grid.m))
        for (c, t), p in cand[1].items():
            if c != BATTERY:
                load[t] += A_kw[:, np.flatnonzero(grp == cand[0][c][0])[0]] * p
        if bat is not None:  # the battery as the replay runs it (clipped to each step's range)
            load += battery_path(bat, plan_battery_kw(cand[1], H), st.dt_h)[0][:, None] * A_kw[:, grid.R][None, :]
        return sim, load > sim

    def fit(x: np.ndarray) -> tuple[np.ndarray, bool, int, str] | str:
        """``x`` fitted to the simulator's rows: (plan, repaired, rounds, note), or why no fit was found.

        The simulator's margins read the connected cars' bounds: where they are wider than the model's along the
        plan, tighten the rows and re-optimise the plan's powers (its plug-in schedule fixed); failing that, the
        repair: the plan's plug-ins (charger group, step) kept, when each car leaves and its powers re-optimised
        (a MILP) under the worst-case rows (every charger at its limit: the tightest margins the simulator ever
        builds, so whatever fits them fits the simulator's rows)."""
        rhs = relaxed_rhs.copy()
        rounds = 0
        for rounds in range(1, max_rounds + 2):
            sim, bad = misfit(x)
            if not bad.any():
                return x, rounds > 1, rounds, ""
            if rounds > max_rounds:
                break
            log.debug("offline-plan: round %d: the simulator's margins are wider at %d step(s); tightening", rounds,
                      int(bad.any(axis=1).sum()))
            rhs = np.minimum(rhs, sim) if rounds < max_rounds else np.minimum(rhs, worst_rhs)
            x_new = powers_for(x, rhs)
            if x_new is None:  # the schedule needs more than the tightened rows give: the worst-case rows
                rhs = np.minimum(rhs, worst_rhs)
                x_new = powers_for(x, rhs)
                if x_new is None:
                    break
            x = x_new
        plug = _plan_from(e, mdl, x, grp)[0]
        lb = np.zeros(nv)
        ub = mdl.ub.copy()
        for (c, g, t), j in mdl.idx_s.items():
            lb[j] = ub[j] = 1.0 if plug.get(c) == (g, t) else 0.0
        for (c, g, t), j in mdl.idx_o.items():
            if plug.get(c, (-1,))[0] != g:
                ub[j] = ub[mdl.idx_p[(c, g, t)]] = 0.0
        rep_ = _highs(cost_plan, mdl.integrality, ub, mdl.M, mdl.lo, grid_hi(np.minimum(relaxed_rhs, worst_rhs)),
                      RESTRICTED_SHARE * time_limit, mip_rel_gap, lb=lb, nodes_for=RESTRICTED_SHARE * time_limit)
        x_rep = one_way(rep_.x, np.minimum(relaxed_rhs, worst_rhs))
        log.debug("offline-plan: repair of the plug-in schedule under the worst-case rows: %s %.3f", rep_.status,
                  revenue_of(x_rep))
        if x_rep is None or misfit(x_rep)[1].any():
            return (f"no powers fit the plan's schedule under the simulator's rows after {rounds} round(s), and the "
                    f"repair under the worst-case rows found none ({rep_.status})")
        return x_rep, True, rounds, "; leaving steps and powers re-optimised under the worst-case rows"

    def fitted(xx: np.ndarray) -> tuple | str:
        """``fit(xx)`` with the fitted plan's money, or why it has none (no fit, or less than EDF's day)."""
        got = fit(xx)
        if isinstance(got, str):
            return got
        plan_ = _plan_from(e, mdl, got[0], grp)
        money_ = _plan_money(e, plan_, grp)
        value_ = money_.net_revenue if objective == "net_revenue" else money_.revenue
        if value_ < edf_value - 1e-6:
            return f"the plan fitted to the simulator's rows earns {objective} {value_:.3f}, less than EDF"
        return (*got, plan_, money_, value_)

    # large-neighbourhood search: the binaries of the cars arriving in one window are free, the rest fixed
    # to the incumbent; a small MILP each, from the incumbent, windows sliding over the day
    car_of_col = np.full(nv, -1, dtype=np.int64)
    arr_of_col = np.full(nv, -1, dtype=np.int64)
    for (c, g, t), j in (*mdl.idx_o.items(), *mdl.idx_s.items()):
        car_of_col[j], arr_of_col[j] = c, int(e.state.arrival[c])
    windows = list(range(0, H, LNS_STRIDE))
    per = (1.0 - RESTRICTED_SHARE) * time_limit / max(len(windows), 1)
    budget = LNS_ITERS_PER_S * (1.0 - RESTRICTED_SHARE) * time_limit
    improved = used = visited = unfit = 0
    why: list[str] = []
    best = fitted(x)  # the incumbent fitted to the simulator's rows (its plan, money and value)
    if isinstance(best, str):
        why.append(f"{best_name}: {best}")
        best = None
    for w in windows:
        free = is_int & (arr_of_col >= w) & (arr_of_col < w + LNS_WINDOW)
        if not free.any():
            continue
        if used >= budget:
            break
        visited += 1
        lb = np.zeros(nv)
        ub = mdl.ub.copy()
        fix = is_int & ~free
        lb[fix] = ub[fix] = np.round(x[fix])
        sub = _highs(cost_plan, mdl.integrality, ub, mdl.M, mdl.lo, hi, per, mip_rel_gap, x0=x, lb=lb, nodes_for=per)
        used += sub.iterations
        x_sub = one_way(sub.x, relaxed_rhs)
        log.debug("offline-plan: LNS window %d: %d free binaries, %s %.3f (window bound %.3f)", w,
                  int(free.sum()), sub.status, revenue_of(x_sub), -sub.dual_bound)
        if x_sub is not None and revenue_of(x_sub) > revenue_of(x) + 1e-6:
            # an improvement counts only where it fits the simulator's rows (as solved or repaired), unless
            # nothing has yet: a schedule only the relaxed rows carry would end the day on EDF's
            got = fitted(x_sub)
            if isinstance(got, str) and best is not None:
                unfit += 1
                log.debug("offline-plan: LNS window %d: its improvement does not fit (%s); kept the incumbent", w,
                          got)
                continue
            if isinstance(got, str):
                why.append(f"window {w}: {got}")
            elif best is None or got[-1] >= best[-1] - 1e-9:
                best = got
            x = x_sub
            improved += 1
    log.debug("offline-plan: from %s, %d of %d windows improved the plan to %.3f (%.1f s)", best_name, improved,
              len(windows), revenue_of(x), time.perf_counter() - ta)
    n_win = sum(bool((is_int & (arr_of_col >= w) & (arr_of_col < w + LNS_WINDOW)).any()) for w in windows)
    detail = f"LNS from {best_name}: {improved} improving windows" + (
        f" ({visited} of {n_win} windows within the iteration budget)" if visited < n_win else "") + (
        f", {unfit} improvement(s) that fit the simulator's rows neither as solved nor repaired left out" if unfit
        else "")

    if best is None:
        return fallback(f"{detail}; " + "; ".join(why))
    x, repaired, rounds, note, plan, money, value = best
    detail += note
    bound = max(bound, value)  # a bound below a feasible plan would be solver rounding
    gap = (bound - value) / abs(bound) if bound else 0.0
    status = "optimal" if gap <= OPTIMAL_GAP else ("repaired" if repaired else "feasible")
    solve_s = time.perf_counter() - t0
    log.info("offline-plan: %d cars, %d variables (%d binary), %s (%s), %d round(s), %.1f s: plan %s %.3f "
             "(revenue %.3f, peak import %.2f kW), upper bound %.3f (LP %.3f, sessions %.3f), gap %.2f%%, EDF %.3f",
             len(mdl.cars), nv, int(mdl.integrality.sum()), status, detail, rounds, solve_s, objective, value,
             money.revenue, money.peak_import_kw, bound, lp_bound, sb.bound, 100 * gap, edf_value)
    return OfflinePlan(plan[0], plan[1], money.revenue, bound, lp_bound, status, float("nan"), solve_s,
                       int(mdl.integrality.sum()), rounds, grp, plan[2], sb.bound, sb.converged,
                       edf_revenue=edf_revenue, detail=detail, clock_stops=CLOCK_STOPS[0] - clock0,
                       objective=objective, objective_value=value, net_revenue=money.net_revenue, fees=money.fees,
                       peak_import_kw=money.peak_import_kw, edf_value=edf_value, edf_battery=edf_rule,
                       battery_savings=money.battery_savings if bat is not None else float("nan"))


class OfflinePlanPolicy(Policy):
    """Perfect knowledge of the day (``offline-plan``): the offline MILP's plan, executed through the projection.

    At each decision step a car the plan plugs in now (or earlier, if it still waits) scores positive
    on the free chargers of its planned group, every other pair negative; each connected car's
    preliminary set-point is its planned power (clipped to its bound), and a battery's its planned power (clipped
    to the step's range). The plan lies inside the
    simulator's rows at every step (see :func:`solve_offline`), so the projection returns it unchanged
    and the replay earns the plan's revenue; the simulator's checker still grades every step. With the
    status ``fallback-edf`` the day is EDF's own (this policy acts as :class:`EDFPolicy`, with the plan's
    ``edf_battery`` rule).

    Args:
        time_limit: HiGHS time limit [s] per day (shared by the solves of the rounds).
        mip_rel_gap: relative MIP gap at which HiGHS stops.
        max_rounds: margin-tightening rounds before the worst-case margins and the repair.
        objective: ``revenue`` or ``net_revenue`` (what the plan maximises); ``None``: ``net_revenue`` where the
            station file sets a demand charge or a session fee, else ``revenue`` (:func:`default_objective`).
    """

    def __init__(self, time_limit: float = 60.0, mip_rel_gap: float = 1e-3, max_rounds: int = 5,
                 objective: str | None = None) -> None:
        if objective is not None and objective not in OBJECTIVES:
            raise ConfigError("offline-plan", "objective", f"is {objective!r}", OBJECTIVES)
        self.time_limit = float(time_limit)
        self.mip_rel_gap = float(mip_rel_gap)
        self.max_rounds = int(max_rounds)
        self.objective = objective
        self.plan: OfflinePlan | None = None
        self.plans: list[OfflinePlan] = []
        self._day: Any = None
        self._edf = EDFPolicy()

    def _ensure_plan(self, env: Any) -> OfflinePlan:
        if self._day is not env.sessions or self.plan is None:
            self.plan = solve_offline(env, self.time_limit, self.mip_rel_gap, self.max_rounds, self.objective)
            self.plans.append(self.plan)
            self._day = env.sessions
            self._edf = EDFPolicy(battery=self.plan.edf_battery)  # the fallback day's own battery rule
            self._edf.reset(env, 0)
        return self.plan

    def episode_info(self) -> dict[str, Any]:
        """The plan's objective (its name and value), revenue, net revenue and peak, its bounds on the objective (the
        lower of LP and session bound; each) and gap, EDF's day, status."""
        p = self.plan
        if p is None:
            return {}
        return {"offline/status": p.status, "offline/objective": p.objective, "offline/plan_value": p.objective_value,
                "offline/plan_revenue": p.objective_revenue, "offline/plan_net_revenue": p.net_revenue,
                "offline/plan_peak_import_kw": p.peak_import_kw, "offline/edf_value": p.edf_value,
                "offline/bound_revenue": p.bound_revenue, "offline/lp_bound_revenue": p.lp_bound_revenue,
                "offline/session_bound_revenue": p.session_bound_revenue, "offline/gap": p.gap,
                "offline/edf_revenue": p.edf_revenue, "offline/solve_s": p.solve_s, "offline/rounds": float(p.rounds),
                "offline/clock_stops": float(p.clock_stops),
                **({"offline/plan_battery_savings": p.battery_savings} if np.isfinite(p.battery_savings) else {})}

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        e = _env(env)
        plan = self._ensure_plan(e)
        if plan.status == "fallback-edf":
            return self._edf.act(e, obs)
        s = e.state
        t = s.t
        cands, _ = e.candidates()
        grp = plan.charger_group
        sc = np.full(len(cands), -1.0)
        for k, (c, r) in enumerate(zip(cands.tasks, cands.resources)):
            pl = plan.plug.get(int(c))
            if pl is not None and pl[1] <= t and grp[r] == pl[0]:
                sc[k] = 1.0

        def power(blocks: list[Block]) -> list[np.ndarray]:
            out = []
            for b in blocks:  # the cars' planned kW, then (with a battery) its planned kW, each within its bounds
                x = [plan.power.get((int(c), t), 0.0) for c in b.label["cars"]]
                if "battery" in b.label:
                    x.append(plan.power.get((BATTERY, t), 0.0))
                out.append(np.clip(x, b.lb, b.ub))
            return out

        return Preference(scores=sc, continuous=power)


class OfflineOptimalPolicy(OfflinePlanPolicy):
    """``offline-optimal``: the deprecated name of ``offline-plan`` (the plan is optimal only when its status says so)."""

    def __init__(self, time_limit: float = 60.0, mip_rel_gap: float = 1e-3, max_rounds: int = 5,
                 objective: str | None = None) -> None:
        log.warning("the policy name offline-optimal is deprecated: use offline-plan (the same plan; its status says "
                    "whether it is optimal)")
        super().__init__(time_limit, mip_rel_gap, max_rounds, objective)


__all__ = ["OfflineOptimalPolicy", "OfflinePlan", "OfflinePlanPolicy", "PlanMoney", "STATUSES", "default_objective",
           "solve_offline"]
