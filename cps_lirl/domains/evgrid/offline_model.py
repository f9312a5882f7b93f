"""The offline MILP of the EV station's day (the model part of :mod:`cps_lirl.domains.evgrid.offline`).

:func:`_build_model` writes the day as ``min cost x`` s.t. ``lo <= M x <= hi`` over the variables the offline
module's docstring defines (``o``, ``p``, ``s`` per car, charger group and step; ``e`` per car and step), grid
rows last with their rhs set per solve; :func:`_highs` solves one such model (or an LP) with HiGHS under the
deterministic node budget; :func:`_plan_from` reads a solution as plug-ins, powers and leaving steps;
:func:`_simulator_rhs` recomputes the rows the simulator will build along a plan (its margins from the
connected cars' bounds); :func:`_warm_start` writes a simulated day as a point of the model (a MIP start).

The objective (:data:`OBJECTIVES`): ``revenue`` is the energy margin, each kW of a car on group ``g`` at step ``t``
worth ``(sell_g - tariff_t) dt``. ``net_revenue`` adds what the station file's charges make of the plan:
``session_fee`` per plug-in (on ``s``), and the demand charge through one variable ``peak`` [kW] with
``peak >= import_t`` at every step of the day, ``import_t = base_t + sum p[., ., t]`` (kW at the transformer:
the base load net of PV, plus every charger; the chargers' own losses left out, see the offline module),
``peak >= 0``, objective ``- demand_charge_per_kw x peak``. The idle fee needs no term: the plan's full cars
leave (``leave_when_full``), so none idles. A PV plant the station owns (``pv.owner: station``) changes the
energy cost in both objectives: at a step with output ``pv_t > 0`` a kW is worth ``sell_g dt`` and a variable
``y_t >= sum p[., ., t] - pv_t``, ``y_t >= 0`` (the kW bought) costs ``tariff_t dt``: the station pays
``tariff x max(0, charging - pv)`` (:func:`~cps_lirl.domains.evgrid.tariff.charging_price`).

A stationary battery (:mod:`~cps_lirl.domains.evgrid.battery`, the station file's ``battery`` block) adds per step
``t`` a charge ``bc_t`` and a discharge ``bd_t`` (kW, grid side, each in ``[0, power_kw]``; the env's signed power
is ``p_b = bc - bd``) and the stored energy above the floor ``bu_t = E_t - E_min`` after the step (in
``[0, E_max - E_min]``), with the env's efficiency rule split over the two, ``bu_t = bu_{t-1} + eta dt bc_t -
dt bd_t / eta`` (``bu_{-1} = E_initial - E_min``). Its signed power enters, at its bus, every grid row of the step
(the rows' battery column), the peak rows (``import_t`` includes it) and the purchase: with a battery the kW bought
``y_t >= sum p[., ., t] + bc_t - bd_t - pv_t``, ``y_t >= 0`` exists at every step (``pv_t`` 0 without a
station-owned plant), so a car's kW is worth ``sell_g dt`` and ``y_t`` costs ``tariff_t dt``: the station pays
``tariff x max(0, charging - pv + p_b)`` as the env does, a discharge beyond the purchase earns nothing. Every env
trajectory is a point (``bc, bd`` its positive and negative parts), so the LP stays a relaxation; a point that
charges and discharges in one step (which the env cannot) is steered off by :data:`BATTERY_TIE_COST` on ``bc``
and ``bd`` in the plan's solves (:attr:`_Model.tie_cost`, never in the bounds'), and removed by the plan's
``one_way`` step (:func:`~cps_lirl.domains.evgrid.offline.solve_offline`). In a plan's powers the battery is the
"car" :data:`BATTERY` (as in the block, whose battery column is car ``-1``); :func:`battery_path` replays the env's
clipping of it to each step's range.
The search that drives them (starts, LNS windows, repairs, bounds) is :func:`~cps_lirl.domains.evgrid.offline.solve_offline`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp

from cps_lirl.domains.evgrid._highs import quiet_highs

#: the battery's "car" in a plan's ``power`` dict (``(BATTERY, t)``: its signed kW at step ``t``; the block's label
#: says car ``-1`` at the battery column too)
BATTERY = -1
#: cost per kW and step of the battery's charge and of its discharge in the plan's solves (a tie-break: the env's
#: battery charges or discharges, never both at once); the bounds' solves leave it out
BATTERY_TIE_COST = 1e-6
#: kW below which a step's charge and discharge at once count as rounding (above it the plan's ``one_way`` refits)
BATTERY_BOTH_KW = 1e-7
#: objective bonus per car plugged in (currency units), only to break ties in favour of serving
START_BONUS = 1e-3
#: what the plan maximises: the energy margin, or the net revenue (with the station file's demand charge and fees)
OBJECTIVES = ("revenue", "net_revenue")


#: a car with less than this still to go has finished (the simulator's threshold)
EMPTY_KWH = 1e-6
#: HiGHS solves stopped by the wall clock rather than by their gap or infeasibility (in this process); a plan
#: whose solves all ended on their own is the same on every run, one with clock stops can vary with the load
CLOCK_STOPS = [0]
#: the MILPs' deterministic budget (:func:`_highs`): nodes per second of their share of ``time_limit``, at least
#: ``MIN_NODES``; the wall clock is only a far guard, ``GUARD_MIN_S`` plus ``CLOCK_CAP`` times the share (measured:
#: no hit on evgrid/default or the analyst's station at ``time_limit`` 60 on a loaded machine, docs/evgrid.md);
#: its hits are counted in ``CLOCK_STOPS``
NODES_PER_S = 50
MIN_NODES = 20
CLOCK_CAP = 10.0
GUARD_MIN_S = 30.0
#: a MILP's work limit besides its nodes: HiGHS's limit checks (its MIP interrupt callback, which it calls at
#: deterministic points of the search, the root's cut rounds and heuristics included) per second of its share;
#: a root node that alone exceeds it ends there (HiGHS's ``simplex_iteration_limit`` does not bound a MIP)
CHECKS_PER_S = 10
#: the limit checks of the MILPs solved in this process (how much of their work budget they used)
CHECKS = [0]


@dataclass
class _Model:
    """The offline MILP of one day in ``scipy.optimize.milp`` form; the grid rows' rhs is set per solve."""

    cost: np.ndarray
    integrality: np.ndarray
    ub: np.ndarray
    M: Any  # sparse constraint matrix, grid rows last
    lo: np.ndarray
    hi: np.ndarray
    n_fixed_rows: int  # rows before the grid rows
    grid_rows: list[tuple[int, int]]  # (step, row k) of every grid row, in order
    idx_o: dict[tuple[int, int, int], int]
    idx_p: dict[tuple[int, int, int], int]
    idx_s: dict[tuple[int, int, int], int]
    pmax: dict[tuple[int, int], float]
    cars: list[int]
    M_stay: Any = None  # rows o[t] = o[t-1] + s[t] (no unplugging before departure): the restricted model
    queue_rows: Any = None  # indices of the queue-size rows
    objective: str = "revenue"  # one of OBJECTIVES
    idx_y: dict[int, int] | None = None  # step -> kW bought at the tariff (a station-owned PV plant's steps)
    credit_kw: Any = None  # (H,) the station-owned PV output of every step (0 without one)
    peak_col: int = -1  # the peak import [kW] (net_revenue with a demand charge), -1 for none
    peak_rows: Any = None  # (H,) row of ``sum p[t] - peak <= -base_t`` for every step t (empty without a peak)
    base_import_kw: Any = None  # (H,) the base load's import at every step without losses: the rows' default rhs
    bat_c: Any = None  # (H,) columns of the battery's charge [kW] per step (empty without a battery)
    bat_d: Any = None  # (H,) its discharge [kW]
    bat_u: Any = None  # (H,) its stored energy above E_min after each step [kWh]
    tie_cost: Any = None  # added to ``cost`` in the plan's solves (BATTERY_TIE_COST on bat_c, bat_d; else 0)


def battery_margin_kw(battery: Any, dt_h: float) -> float:
    """The least ``|S|`` bound the simulator's margins ever give the battery: its block's ``max(ub, -lb)``
    (:meth:`~cps_lirl.domains.evgrid.battery.Battery.bounds`) minimised over the stored energy ``E`` in
    ``[E_min, E_max]``, where ``(E_max - E) / (eta dt) = (E - E_min) eta / dt``:
    ``min(power_kw, (E_max - E_min) / (dt (eta + 1 / eta)))``. The margins grow with every bound, so the rows with
    the battery at this bound are the widest the simulator builds with it."""
    eta = battery.eta
    return float(min(battery.power_kw, (battery.e_max - battery.e_min) / (dt_h * (eta + 1.0 / eta))))


def relaxed_rows(station: Any, horizon: int) -> np.ndarray:
    """``(horizon, m)`` rhs [kW] of the grid rows with the base load's margins alone (and a battery's least bound,
    :func:`battery_margin_kw`): the widest rows the simulator ever builds, those of both bounds."""
    grid = station.grid
    ub = np.zeros(grid.R)
    if station.battery is not None:
        ub = np.append(ub, battery_margin_kw(station.battery, station.dt_h))
    return np.stack([grid.rhs(t, ub) for t in range(horizon)]) * grid.feeder.s_base_kva


def worst_rows(station: Any, horizon: int) -> np.ndarray:
    """``(horizon, m)`` rhs [kW] with every charger (and the battery) at its limit: the tightest the simulator
    ever builds."""
    grid = station.grid
    ub = grid.p_limit_kw if station.battery is None else np.append(grid.p_limit_kw, station.battery.power_kw)
    return np.stack([grid.rhs(t, ub) for t in range(horizon)]) * grid.feeder.s_base_kva


def battery_path(battery: Any, planned_kw: np.ndarray, dt_h: float) -> tuple[np.ndarray, np.ndarray]:
    """The env's battery along planned signed powers ``planned_kw`` (H,): ``(executed kW, stored energy before each
    step)``, each step's power clipped to that step's range at the energy the env has then (as the replay's block
    clips it, :class:`~cps_lirl.domains.evgrid.offline.OfflinePlanPolicy`)."""
    e = battery.e_initial
    done = np.zeros(len(planned_kw))
    before = np.zeros(len(planned_kw))
    for t, p in enumerate(planned_kw):
        lb, ub = battery.bounds(e, dt_h)
        before[t] = e
        done[t] = min(max(float(p), lb), ub)
        e = battery.energy_after(e, done[t], dt_h)
    return done, before


def plan_battery_kw(power: dict, horizon: int) -> np.ndarray:
    """The battery's planned signed kW per step from a plan's ``power`` dict (``(BATTERY, t)`` entries; 0 elsewhere)."""
    out = np.zeros(horizon)
    for (c, t), p in power.items():
        if c == BATTERY and 0 <= t < horizon:
            out[t] = p
    return out



def _build_model(e: Any, grp: np.ndarray, objective: str = "revenue") -> _Model:
    """The day's model for ``objective`` (:data:`OBJECTIVES`; see the module docstring)."""
    st, s = e.station, e.state
    grid = st.grid
    H, W, dt, Q = e.horizon, st.max_wait_steps, st.dt_h, st.queue_size
    S = grid.feeder.s_base_kva
    G = int(grp.max()) + 1
    rep = np.array([int(np.flatnonzero(grp == g)[0]) for g in range(G)])
    n_g = np.bincount(grp, minlength=G)
    avail_g = np.array([st.chargers[r].available for r in rep])
    elig_g = s.eligible[:, rep]  # the state's: a pinned car's type allows its own charger only
    A_g = grid.A_full[:, rep] * S  # kW of row per kW of a group's charger
    price_g = st.sell_price[rep]
    tariff = st.tariff[:H]
    credit = st.pv.station_kw[:H].copy() if st.pv is not None else np.zeros(H)
    net = objective == "net_revenue"
    fee = st.charges.session_fee if net else 0.0
    cars = [c for c in range(len(s.arrival)) if s.arrival[c] < H]
    bat = st.battery
    buys = (credit > 0) | (bat is not None)  # steps whose kW are bought through y_t (below), not in p's cost
    idx_o: dict[tuple[int, int, int], int] = {}
    idx_p: dict[tuple[int, int, int], int] = {}
    idx_s: dict[tuple[int, int, int], int] = {}
    ub: list[float] = []
    cost: list[float] = []
    integ: list[int] = []
    pmax: dict[tuple[int, int], float] = {}

    def new(u: float, c_: float, binary: bool) -> int:
        ub.append(u)
        cost.append(c_)
        integ.append(int(binary))
        return len(ub) - 1

    for c in cars:
        a, d = int(s.arrival[c]), int(min(s.departure[c], H))
        for g in range(G):
            if not (avail_g[g] and elig_g[s.task_type[c], g]):
                continue
            pm = float(min(s.max_power[c], grid.p_limit_kw[rep[g]], s.energy_req[c] / dt))
            pmax[(c, g)] = pm
            for t in range(a, d):
                idx_o[(c, g, t)] = new(1.0, 0.0, True)
                # with station-owned PV output at t (or a battery) the energy is bought through y_t (below)
                idx_p[(c, g, t)] = new(pm, -(price_g[g] - (0.0 if buys[t] else tariff[t])) * dt, False)
                if t < a + W:
                    idx_s[(c, g, t)] = new(1.0, -(START_BONUS + fee), True)
    # the battery: charge, discharge [kW] and stored energy above its floor [kWh] after each step
    no_cols = np.zeros(0, dtype=np.int64)
    bat_c = bat_d = bat_u = no_cols
    if bat is not None:
        bat_c = np.array([new(bat.power_kw, 0.0, False) for _ in range(H)], dtype=np.int64)
        bat_d = np.array([new(bat.power_kw, 0.0, False) for _ in range(H)], dtype=np.int64)
        bat_u = np.array([new(bat.e_max - bat.e_min, 0.0, False) for _ in range(H)], dtype=np.int64)
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    lo: list[float] = []
    hi: list[float] = []
    r_ = [0]

    def row(entries: list[tuple[int, float]], l: float, u: float) -> None:
        for j, v in entries:
            rows.append(r_[0])
            cols.append(j)
            vals.append(v)
        lo.append(l)
        hi.append(u)
        r_[0] += 1

    # delivered energy through step t, one chain per car (keeps the "unplugged only when full" rows short)
    idx_e: dict[tuple[int, int], int] = {}
    for c in cars:
        a, d = int(s.arrival[c]), int(min(s.departure[c], H))
        if any((c, g, a) in idx_o for g in range(G)):
            for t in range(a, d):
                idx_e[(c, t)] = new(float(s.energy_req[c]), 0.0, False)  # ub: no more than requested
    by_car: dict[int, list[tuple[int, int, int]]] = {}
    for key in idx_o:
        by_car.setdefault(key[0], []).append(key)
    for c, keys in by_car.items():
        a, E = int(s.arrival[c]), float(s.energy_req[c])
        row([(idx_s[k], 1.0) for k in keys if k in idx_s], -np.inf, 1.0)  # at most one plug-in
        ts = sorted({k[2] for k in keys})
        for t in ts:
            here = [(c, g, tt) for (_, g, tt) in keys if tt == t]
            row([(idx_o[k], 1.0) for k in here], -np.inf, 1.0)  # one charger at a time
            ent = [(idx_e[(c, t)], 1.0)] + [(idx_p[k], -dt) for k in here]
            if (c, t - 1) in idx_e:
                ent.append((idx_e[(c, t - 1)], -1.0))
            row(ent, 0.0, 0.0)  # e[t] = e[t-1] + dt * p[t]
        for (c_, g, t) in keys:
            o, p = idx_o[(c, g, t)], idx_p[(c, g, t)]
            row([(p, 1.0), (o, -pmax[(c, g)])], -np.inf, 0.0)  # power only while plugged in
            prev = idx_o.get((c, g, t - 1))
            ent = [(o, 1.0)] + ([(prev, -1.0)] if prev is not None else [])
            if (c, g, t) in idx_s:
                ent.append((idx_s[(c, g, t)], -1.0))
            row(ent, -np.inf, 0.0)  # occupied only if occupied before or plugged in now
            if (c, g, t) in idx_s:
                row([(idx_s[(c, g, t)], 1.0), (o, -1.0)], -np.inf, 0.0)  # a car plugged in occupies its charger
            if prev is not None:  # unplugged before departure only when full: E (o[t-1] - o[t]) <= e[t-1]
                row([(prev, E), (o, -E), (idx_e[(c, t - 1)], -1.0)], -np.inf, 0.0)
    # charger exclusivity: at most n_g cars in a group at a time
    occ: dict[tuple[int, int], list[int]] = {}
    for (c, g, t), j in idx_o.items():
        occ.setdefault((g, t), []).append(j)
    for (g, t), js in occ.items():
        row([(j, 1.0) for j in js], -np.inf, float(n_g[g]))
    # the queue never overflows (the simulator turns an arrival away at a full queue): cars in their
    # waiting window at t that were not plugged in before t number at most Q. (A restriction of the
    # simulator, which may turn cars away: the bound drops these rows.)
    q_first = r_[0]
    for t in range(H):
        in_win = [c for c in cars if s.arrival[c] <= t < min(s.arrival[c] + W, s.departure[c])]
        if len(in_win) > Q:
            ent = [(j, 1.0) for c in in_win for (cc, g, tt), j in idx_s.items() if cc == c and tt < t]
            row(ent, float(len(in_win) - Q), np.inf)
    queue_rows = np.arange(q_first, r_[0])
    flows: dict[int, list[tuple[int, int]]] = {}
    for (c, g, t), j in idx_p.items():
        flows.setdefault(t, []).append((j, g))
    # the battery's signed power at t: +1 on its charge, -1 on its discharge (none without a battery)
    bat_at = (lambda t_: [(int(bat_c[t_]), 1.0), (int(bat_d[t_]), -1.0)]) if bat is not None else (lambda t_: [])
    if bat is not None:  # stored energy: bu_t - bu_{t-1} - eta dt bc_t + dt bd_t / eta = 0 (bu_{-1} the initial)
        eta = bat.eta
        for t in range(H):
            ent = [(int(bat_u[t]), 1.0), (int(bat_c[t]), -eta * dt), (int(bat_d[t]), dt / eta)]
            u0 = bat.e_initial - bat.e_min if t == 0 else 0.0
            row(ent + ([(int(bat_u[t - 1]), -1.0)] if t else []), u0, u0)
    # a station-owned PV plant (or a battery): the kW bought at t, y_t >= sum p[t] + p_b,t - pv_t (y_t >= 0)
    idx_y: dict[int, int] = {}
    for t in (range(H) if bat is not None else sorted(flows)):
        if buys[t]:
            idx_y[t] = new(np.inf, float(tariff[t]) * dt, False)
            row([(j, 1.0) for j, _ in flows.get(t, [])] + bat_at(t) + [(idx_y[t], -1.0)], -np.inf, float(credit[t]))
    # the demand charge: peak >= base_t + sum p[t] at every step (rhs -base_t, the lossless default; set per solve)
    base_import = grid.base_p[:H].sum(axis=1) * S
    peak_col = -1
    peak_rows = np.zeros(0, dtype=np.int64)
    if net and st.charges.demand_charge_per_kw > 0:
        peak_col = new(np.inf, float(st.charges.demand_charge_per_kw), False)
        first = r_[0]
        for t in range(H):
            row([(j, 1.0) for j, _ in flows.get(t, [])] + bat_at(t) + [(peak_col, -1.0)], -np.inf,
                -float(base_import[t]))
        peak_rows = np.arange(first, r_[0])
    n_fixed = r_[0]
    grid_rows: list[tuple[int, int]] = []
    A_b = grid.A_full[:, grid.R] * S if bat is not None else np.zeros(A_g.shape[0])  # kW of row per kW of battery
    for t in (range(H) if bat is not None else sorted(flows)):
        for k in range(A_g.shape[0]):
            ent = [(j, float(A_g[k, g])) for j, g in flows.get(t, []) if A_g[k, g] != 0.0]
            if A_b[k] != 0.0:
                ent += [(j, float(A_b[k]) * v) for j, v in bat_at(t)]
            if ent:
                row(ent, -np.inf, 0.0)  # rhs set per solve
                grid_rows.append((t, k))
    M = sp.csr_matrix((vals, (rows, cols)), shape=(r_[0], len(ub)))
    srows, scols, svals = [], [], []
    for k_, ((c, g, t), o) in enumerate(idx_o.items()):
        ent = [(o, 1.0)]
        if (c, g, t - 1) in idx_o:
            ent.append((idx_o[(c, g, t - 1)], -1.0))
        if (c, g, t) in idx_s:
            ent.append((idx_s[(c, g, t)], -1.0))
        for j, v in ent:
            srows.append(k_), scols.append(j), svals.append(v)
    M_stay = sp.csr_matrix((svals, (srows, scols)), shape=(len(idx_o), len(ub)))
    tie = np.zeros(len(ub))
    tie[bat_c] = tie[bat_d] = BATTERY_TIE_COST
    return _Model(np.asarray(cost), np.asarray(integ), np.asarray(ub), M, np.asarray(lo), np.asarray(hi), n_fixed,
                  grid_rows, idx_o, idx_p, idx_s, pmax, cars, M_stay, queue_rows, objective, idx_y, credit, peak_col,
                  peak_rows, base_import, bat_c, bat_d, bat_u, tie)


def _fill_aux(mdl: _Model, x: np.ndarray, base_import: np.ndarray) -> np.ndarray:
    """``x`` with its kW bought (``y``) and its peak set to the least its powers need (a feasible MIP start);
    ``base_import`` [kW] per step is the peak rows' rhs (negated) of the solves it starts."""
    if not mdl.idx_y and mdl.peak_col < 0:
        return x
    P = np.zeros(len(mdl.credit_kw))
    for (_, _, t), j in mdl.idx_p.items():
        P[t] += x[j]
    if len(mdl.bat_c):  # the battery's signed power joins the purchase and the import
        P += x[mdl.bat_c] - x[mdl.bat_d]
    for t, j in mdl.idx_y.items():
        x[j] = max(P[t] - mdl.credit_kw[t], 0.0)
    if mdl.peak_col >= 0:
        x[mdl.peak_col] = max(float(np.max(P + base_import)), 0.0)
    return x


@dataclass
class _Solved:
    x: np.ndarray | None
    objective: float
    dual_bound: float
    gap: float
    status: str
    iterations: int = 0  # simplex iterations (deterministic for a given model and options)


def _highs(cost: np.ndarray, integrality: np.ndarray, ub: np.ndarray, M: Any, lo: np.ndarray, hi: np.ndarray,
           time_limit: float, mip_rel_gap: float, x0: np.ndarray | None = None, lb: np.ndarray | None = None,
           nodes_for: float | None = None) -> _Solved:
    """``min cost x`` s.t. ``lo <= M x <= hi``, ``lb <= x <= ub`` (``lb`` default 0) with HiGHS (highspy),
    optionally from the MIP start ``x0``.

    ``nodes_for`` [s]: a MILP's deterministic budget, :data:`NODES_PER_S` branch-and-bound nodes per second of
    it (at least :data:`MIN_NODES`), under the far wall-clock guard :data:`GUARD_MIN_S` + :data:`CLOCK_CAP` times
    it; without it ``time_limit`` is the wall-clock guard. With ``threads = 1`` and ``random_seed = 0`` HiGHS's
    branch and bound is the same on every run up to a clock stop (it reads the clock only for ``time_limit``), so
    a solve that ends on its gap, node limit or infeasibility returns the same point. ``iterations``: the
    simplex iterations it took (a deterministic work count, :func:`~cps_lirl.domains.evgrid.offline.solve_offline`'s
    LNS budget)."""
    import highspy  # lazy: optional solver (HiGHS)

    inf = highspy.kHighsInf
    M = M.tocsr()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = int(M.shape[1]), int(M.shape[0])
    lp.col_cost_ = np.asarray(cost, dtype=np.float64)
    lp.col_lower_ = np.zeros(M.shape[1]) if lb is None else np.asarray(lb, dtype=np.float64)
    lp.col_upper_ = np.asarray(ub, dtype=np.float64)
    lp.row_lower_ = np.where(np.isfinite(lo), lo, -inf)
    lp.row_upper_ = np.where(np.isfinite(hi), hi, inf)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_ = M.indptr.astype(np.int32)
    lp.a_matrix_.index_ = M.indices.astype(np.int32)
    lp.a_matrix_.value_ = M.data.astype(np.float64)
    lp.a_matrix_.num_col_, lp.a_matrix_.num_row_ = lp.num_col_, lp.num_row_
    is_mip = bool(np.any(integrality))
    if is_mip:
        lp.integrality_ = [highspy.HighsVarType.kInteger if v else highspy.HighsVarType.kContinuous
                           for v in integrality]
    h = quiet_highs()
    checks = [0]
    if nodes_for is not None and is_mip:
        h.setOptionValue("mip_max_nodes", max(MIN_NODES, int(NODES_PER_S * nodes_for)))
        time_limit = GUARD_MIN_S + CLOCK_CAP * nodes_for
        max_checks = max(MIN_NODES, int(CHECKS_PER_S * nodes_for))

        def work(ev: Any) -> None:
            checks[0] += 1
            if checks[0] >= max_checks:
                ev.interrupt()

        h.cbMipInterrupt.subscribe(work)
    h.setOptionValue("time_limit", max(float(time_limit), 1.0))
    h.setOptionValue("mip_rel_gap", float(mip_rel_gap))
    h.setOptionValue("random_seed", 0)
    h.setOptionValue("threads", 1)
    h.passModel(lp)
    if x0 is not None and is_mip:
        sol = highspy.HighsSolution()
        sol.col_value = list(np.asarray(x0, dtype=np.float64))
        sol.value_valid = True
        h.setSolution(sol)
    h.run()
    CHECKS[0] += checks[0]
    status = h.modelStatusToString(h.getModelStatus())
    if h.getModelStatus() == highspy.HighsModelStatus.kTimeLimit:
        CLOCK_STOPS[0] += 1
    info = h.getInfo()
    iterations = max(int(info.simplex_iteration_count), 0)
    if info.primal_solution_status < 1:  # no feasible point
        return _Solved(None, float("nan"), float("nan"), float("nan"), status, iterations)
    x = np.asarray(h.getSolution().col_value)
    obj = float(info.objective_function_value)
    db = float(info.mip_dual_bound) if is_mip else obj
    gap = float(info.mip_gap) if is_mip else 0.0
    return _Solved(x, obj, db, gap, status, iterations)


def _plan_from(e: Any, mdl: _Model, x: np.ndarray, grp: np.ndarray) -> tuple[dict, dict, dict]:
    plug: dict[int, tuple[int, int]] = {}
    for (c, g, t), j in mdl.idx_s.items():
        if x[j] > 0.5:
            plug[c] = (g, t)
    power: dict[tuple[int, int], float] = {}
    for (c, g, t), j in mdl.idx_p.items():
        if c in plug and plug[c][0] == g and x[j] > 1e-9:
            power[(c, t)] = float(x[j])
    for t, (jc, jd) in enumerate(zip(mdl.bat_c, mdl.bat_d)):  # the battery: its signed kW (car BATTERY)
        if abs(x[jc] - x[jd]) > 1e-9:
            power[(BATTERY, t)] = float(x[jc] - x[jd])
    leave: dict[int, int] = {}
    for c, (g, t0) in plug.items():
        t = t0
        while (c, g, t) in mdl.idx_o and x[mdl.idx_o[(c, g, t)]] > 0.5:
            t += 1
        leave[c] = t
    return plug, power, leave


def _simulator_rhs(e: Any, plan: tuple[dict, dict, dict], grp: np.ndarray) -> np.ndarray:
    """The simulator's grid-row rhs [kW] at every step along the plan (its margins read the connected cars' bounds)."""
    st, s = e.station, e.state
    grid = st.grid
    dt, H = st.dt_h, e.horizon
    S = grid.feeder.s_base_kva
    plug, power, leave = plan
    delivered = {c: 0.0 for c in plug}
    out = np.zeros((H, grid.m))
    members = {g: list(np.flatnonzero(grp == g)) for g in range(int(grp.max()) + 1)}
    bat = st.battery
    if bat is not None:  # the battery's |S| bound in the margins: max(ub, -lb) at the energy the env has then
        e_before = battery_path(bat, plan_battery_kw(power, H), dt)[1]
    for t in range(H):
        ub = np.zeros(grid.R)
        used = {g: 0 for g in members}
        for c, (g, t0) in plug.items():
            if t0 <= t < min(leave[c], int(s.departure[c])):
                rem = float(s.energy_req[c]) - delivered[c]
                if rem <= EMPTY_KWH:
                    continue  # the simulator has unplugged it
                r = members[g][used[g]]
                used[g] += 1
                ub[r] = max(0.0, min(grid.p_limit_kw[r], float(s.max_power[c]), rem / dt))
        if bat is not None:
            lb_b, ub_b = bat.bounds(float(e_before[t]), dt)
            ub = np.append(ub, max(ub_b, -lb_b))
        out[t] = grid.rhs(t, ub) * S
        for c in plug:
            delivered[c] += power.get((c, t), 0.0) * dt
    return out


def _warm_start(e: Any, mdl: _Model, grp: np.ndarray, sim: Any, base_import: np.ndarray | None = None
                ) -> np.ndarray | None:
    """A simulated day ``sim`` (:func:`_policy_day`) written as a point of the model (a MIP start); ``None``
    where the day is not a point of the model (a car on a charger or at a step the model has no column for).
    ``base_import``: the peak rows' base import [kW] per step (default the model's own, lossless)."""
    car_of = {sid: k for k, sid in enumerate(e.sessions.ids)}
    rid = {ch.id: r for r, ch in enumerate(e.station.chargers)}
    x = np.zeros(len(mdl.cost))
    first: dict[int, tuple[int, int]] = {}
    last_t: dict[int, int] = {}
    for t, ch, veh, p, _ in sim._rec_charging:
        if not veh:
            continue
        c, g = car_of[veh], int(grp[rid[ch]])
        if (c, g, t) not in mdl.idx_o:
            return None
        first.setdefault(c, (g, t))
        last_t[c] = t
        x[mdl.idx_o[(c, g, t)]] = 1.0
        x[mdl.idx_p[(c, g, t)]] = min(float(p), mdl.ub[mdl.idx_p[(c, g, t)]])
    dt = e.station.dt_h
    for c, (g, t0) in first.items():
        if (c, g, t0) not in mdl.idx_s:
            return None
        x[mdl.idx_s[(c, g, t0)]] = 1.0
        # a car the simulator unplugged when full got all it asked (to its threshold): close the rounding
        j = mdl.idx_p[(c, g, last_t[c])]
        got = sum(x[mdl.idx_p[(c, g, t)]] for t in range(t0, last_t[c] + 1)) * dt
        short = float(e.state.energy_req[c]) - got
        if 0.0 < short <= 10 * EMPTY_KWH:
            x[j] = min(x[j] + short / dt, mdl.ub[j])
    bat = e.station.battery
    if bat is not None:  # the battery's executed powers (its ledger's records), its energy by the model's rows
        rec = sim._battery.records
        u = bat.e_initial - bat.e_min
        eta = bat.eta
        for t, (jc, jd, ju) in enumerate(zip(mdl.bat_c, mdl.bat_d, mdl.bat_u)):
            pb = float(rec[t][0]) if t in rec else 0.0
            x[jc], x[jd] = max(pb, 0.0), max(-pb, 0.0)
            u += (eta * x[jc] - x[jd] / eta) * dt
            x[ju] = u
    return _fill_aux(mdl, x, mdl.base_import_kw if base_import is None else base_import)


__all__ = ["BATTERY", "BATTERY_BOTH_KW", "BATTERY_TIE_COST", "CLOCK_CAP", "CLOCK_STOPS", "EMPTY_KWH", "GUARD_MIN_S",
           "MIN_NODES", "NODES_PER_S", "OBJECTIVES", "START_BONUS", "battery_margin_kw", "battery_path", "plan_battery_kw",
           "relaxed_rows", "worst_rows"]
