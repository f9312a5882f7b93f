"""A session-based upper bound on a day's EV-station revenue (Dantzig-Wolfe / Lagrangian).

The compact offline model (:func:`cps_lirl.domains.evgrid.offline.solve_offline`) is weak as an LP: a car
may occupy a fraction of a charger, and a half-full car may free half of its charger
(``E (o[t-1] - o[t]) <= e[t-1]``). This bound keeps each car's own rules integral and relaxes only
what couples the cars:

* a **session** of car ``c`` is a charger group ``g``, a plug-in step ``s`` within the car's waiting
  window, a leaving step ``l`` (the departure, or earlier only when the car is full by then) and a
  power profile on ``[s, l)`` (``0 <= p <= min(car max, charger limit)``, energy at most the request,
  exactly the request when ``l`` is before the departure);
* the rows that couple cars are the group's charger count (at most ``n_g`` sessions of ``g`` at a
  step) and the LinDistFlow grid rows with the base load's margins (the widest the simulator ever
  allows, as in the compact bound).

For any multipliers ``lam >= 0`` on the charger counts and ``mu >= 0`` on the grid rows,

    L(lam, mu) = sum_c max(0, max over sessions of c of [revenue - lam.occupancy - mu.(A p)])
                 + sum lam n_g + sum mu rhs

is an upper bound on the revenue of *any* controller of the day (weak duality; every simulator
trajectory is a choice of at most one session per car that satisfies the coupling rows). The inner
maximum is solved exactly per car (:func:`_best_session`: for a fixed ``(g, s, l)`` the powers are a
continuous knapsack, filled greedily by margin). The multipliers come from column generation: a
master LP over the sessions found so far (HiGHS), its duals price new sessions, and every round's
``L`` is a valid bound; the reported bound is the lowest. At convergence it is the Dantzig-Wolfe bound,
the LP over the convex hull of each car's sessions, never weaker than the compact LP.

The queue-size rows are dropped (as in the compact bound): a policy that turns cars away is still a
choice of sessions.

What it bounds (``objective``, as the offline plan's, :mod:`~cps_lirl.domains.evgrid.offline_model`):

* ``revenue`` (the default): the energy margin. With a PV plant the station owns (``pv.owner: station``) a
  kW at a step with output ``pv_t > 0`` is worth ``sell dt`` and the kW bought, ``y_t >= sum p_t - pv_t``
  (``y_t >= 0``), cost ``tariff_t dt``: the row ``sum p_t - y_t <= pv_t`` couples the cars; its multiplier
  ``nu_t`` lies in ``[0, tariff_t dt]`` (above it ``y_t`` would be worth buying without end), lowers the
  value of a kW at ``t`` by ``nu_t`` and adds ``nu_t pv_t`` to ``L``.
* ``net_revenue``: also ``session_fee`` per session (a constant of its value) and the demand charge: the rows
  ``sum p_t - peak <= -base_t`` at every step (``base_t`` the base load's import without losses, which never
  exceeds the exact import: the bound stays valid under the env's exact peak), ``peak >= 0`` at
  ``demand_charge_per_kw`` per kW; their multipliers ``rho_t >= 0`` with ``sum rho <= demand_charge_per_kw``
  lower a kW at ``t`` by ``rho_t`` and add ``- rho_t base_t`` to ``L``.

Both are columns of the master LP from its first round (``y_t``, ``peak``); the multipliers read from its duals
are clipped to the sets above, so every round's ``L`` stays a valid bound.

A stationary battery (:mod:`~cps_lirl.domains.evgrid.battery`) is the one resource shared across steps: its state
of charge links every step of the day, so it is no session of a car and is not relaxed. It is a block of its own,
an LP over the whole day (the plan's variables, :mod:`~cps_lirl.domains.evgrid.offline_model`): per step a charge
``bc_t`` and a discharge ``bd_t`` in ``[0, power_kw]`` and the stored energy ``bu_t`` above ``E_min`` in
``[0, E_max - E_min]``, ``bu_t = bu_{t-1} + eta dt bc_t - dt bd_t / eta``. Its signed power ``bc - bd`` is in the
coupling rows of its step: the grid rows (its column of ``A``, margins at its least bound
:func:`~cps_lirl.domains.evgrid.offline_model.battery_margin_kw`, the widest the simulator builds with it), the
peak rows, and the purchase rows, which with a battery exist at every step (``y_t >= sum p_t + bc_t - bd_t -
pv_t``, ``pv_t`` 0 without a station-owned plant: the env's ``max(0, charging - pv + p_b)``; a car's kW is then
worth ``sell dt`` and ``y_t`` costs ``tariff_t dt``). Under the multipliers a kW of the battery's signed power at
``t`` is worth ``w_t = -(mu_t A_b + nu_t + rho_t)``, and ``L`` adds the battery block's best value
``B(w) = max sum_t w_t (bc_t - bd_t)`` over its polytope, an LP solved exactly each round (HiGHS); ``B >= 0`` (idle
is in it). Every env trajectory of the battery is a point of the polytope (``bc, bd`` the positive and negative
parts of its power, the env's energy rule), so ``L`` stays an upper bound on any violation-free controller's
objective: weak duality, as for the cars. The relaxation lets ``bc`` and ``bd`` be positive at once, which only
enlarges the polytope. In the master LP the battery's variables are explicit columns with their energy rows (the
master holds its polytope exactly), so the master's value and its duals converge to the Dantzig-Wolfe bound with
the battery in it. With a battery the first round's ``nu`` is ``tariff dt`` (the no-battery value of a kW).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from cps_lirl._jit import njit
from cps_lirl.domains.evgrid._highs import quiet_highs
from cps_lirl.domains.evgrid.groups import central_env, charger_groups
from cps_lirl.domains.evgrid.offline_model import relaxed_rows

log = logging.getLogger(__name__)

#: a session that ends before the departure must deliver the request to within this share of a step
FULL_TOL = 1e-9


@njit
def _top_sum(buf: np.ndarray, n: int, q: float, clip: bool) -> float:
    """Sum of the largest ``q`` entries of the descending ``buf[:n]`` (a fractional last one); only
    positive entries when ``clip``."""
    fq = int(math.floor(q + 1e-12))
    tot = 0.0
    k = 0
    while k < fq and k < n:
        v = buf[k]
        if clip and v <= 0.0:
            return tot
        tot += v
        k += 1
    if k == fq and fq < n:
        v = buf[fq]
        if not (clip and v <= 0.0):
            tot += (q - fq) * v
    return tot


@njit
def _best_session(a: int, d: int, s_end: int, g_ok: np.ndarray, pm: np.ndarray, q: np.ndarray, marg: np.ndarray,
                  lam: np.ndarray, fee: float) -> tuple[float, int, int, int]:
    """The best session of one car under the multipliers: ``(value, g, s, l)``, ``g = -1`` for none.

    ``marg[g, t]`` is the value of one kW at step ``t`` on group ``g`` (revenue minus the grid rows'
    multipliers), ``lam[g, t]`` the price of occupying a charger of ``g`` at ``t``, ``pm[g]`` the car's
    power bound there and ``q[g] = E / (dt pm[g])`` the steps at full power that deliver the request;
    ``fee`` the value of a session beyond its energy (the session fee).
    """
    best, bg, bs, bl = 0.0, -1, -1, -1
    buf = np.empty(max(d - a, 1))
    for g in range(g_ok.shape[0]):
        if not g_ok[g]:
            continue
        for s in range(a, s_end):
            n = 0
            occ = 0.0
            for l in range(s + 1, d + 1):
                v = marg[g, l - 1]
                k = n
                while k > 0 and buf[k - 1] < v:  # insertion, descending
                    buf[k] = buf[k - 1]
                    k -= 1
                buf[k] = v
                n += 1
                occ += lam[g, l - 1]
                if l < d:
                    if n + FULL_TOL < q[g]:
                        continue  # cannot be full by l: it may not leave yet
                    val = pm[g] * _top_sum(buf, n, q[g], False) - occ + fee
                else:
                    val = pm[g] * _top_sum(buf, n, q[g], True) - occ + fee
                if val > best:
                    best, bg, bs, bl = val, g, s, l
    return best, bg, bs, bl


@dataclass
class _Day:
    """The day's data the bound needs, per car and per charger group."""

    arrival: np.ndarray  # (C,)
    depart: np.ndarray  # (C,) min(departure, horizon)
    s_end: np.ndarray  # (C,) first step the car can no longer be plugged in
    energy: np.ndarray  # (C,) kWh requested
    g_ok: np.ndarray  # (C, G) bool
    pm: np.ndarray  # (C, G) kW
    n_g: np.ndarray  # (G,)
    value: np.ndarray  # (G, H) revenue of one kW for one step
    A: np.ndarray  # (m, G) kW of grid row per kW of the group
    rhs: np.ndarray  # (H, m) kW
    dt: float
    pv_steps: np.ndarray  # steps with station-owned PV output (their kW are bought through y_t)
    pv_kw: np.ndarray  # (len(pv_steps),) that output
    buy: np.ndarray  # (len(pv_steps),) tariff_t dt: the cost of a kW bought for one step
    fee: float  # value of a session beyond its energy (net_revenue: the session fee)
    demand: float  # price per kW of the peak (net_revenue: the demand charge; 0: no peak rows)
    base_kw: np.ndarray  # (H,) the base load's import without losses [kW]
    battery: object = None  # the station's Battery, or None
    A_b: np.ndarray | None = None  # (m,) kW of grid row per kW of the battery's signed power


def _day(e, objective: str = "revenue") -> _Day:  # noqa: ANN001 - the EVGridEnv
    st, s = e.station, e.state
    grid = st.grid
    H, W, dt = e.horizon, st.max_wait_steps, st.dt_h
    S = grid.feeder.s_base_kva
    grp = charger_groups(e)
    G = int(grp.max()) + 1
    rep = np.array([int(np.flatnonzero(grp == g)[0]) for g in range(G)])
    cars = [c for c in range(len(s.arrival)) if s.arrival[c] < H]
    C = len(cars)
    arrival = np.array([int(s.arrival[c]) for c in cars], dtype=np.int64)
    depart = np.array([int(min(s.departure[c], H)) for c in cars], dtype=np.int64)
    g_ok = np.zeros((C, G), dtype=np.bool_)
    pm = np.zeros((C, G))
    energy = np.array([float(s.energy_req[c]) for c in cars])
    for i, c in enumerate(cars):
        for g in range(G):
            if st.chargers[rep[g]].available and s.eligible[s.task_type[c], rep[g]]:  # the state's: pins
                pm[i, g] = float(min(s.max_power[c], grid.p_limit_kw[rep[g]], s.energy_req[c] / dt))
                g_ok[i, g] = pm[i, g] > 0.0 and depart[i] > arrival[i]
    credit = st.pv.station_kw[:H] if st.pv is not None else np.zeros(H)
    # with a battery every step's kW are bought through y_t (the battery's discharge offsets, never beyond)
    pv_steps = np.flatnonzero(credit > 0) if st.battery is None else np.arange(H)
    tariff = st.tariff[:H].copy()
    sold = tariff.copy()
    sold[pv_steps] = 0.0  # bought through y_t
    value = (st.sell_price[rep][:, None] - sold[None, :]) * dt
    rhs = relaxed_rows(st, H)  # the base load's margins (and the battery's least bound): the widest rows
    net = objective == "net_revenue"
    return _Day(arrival, depart, np.minimum(arrival + W, depart), energy, g_ok, pm,
                np.bincount(grp, minlength=G).astype(np.float64), value, grid.A_full[:, rep] * S, rhs, dt,
                pv_steps, credit[pv_steps].astype(np.float64), tariff[pv_steps] * dt,
                float(st.charges.session_fee) if net else 0.0, float(st.charges.demand_charge_per_kw) if net else 0.0,
                grid.base_p[:H].sum(axis=1) * S, st.battery,
                grid.A_full[:, grid.R] * S if st.battery is not None else None)


@dataclass
class SessionBound:
    """What :func:`session_bound` found: the bound, the master LP's value and how it got there."""

    bound: float  # the lowest L(lam, mu) over the rounds: an upper bound on any controller's revenue
    master: float  # the last master LP's value (a lower estimate of the Dantzig-Wolfe bound)
    rounds: int
    columns: int
    converged: bool  # no session priced out positive: bound == Dantzig-Wolfe bound (to tolerance)
    solve_s: float
    history: list[float]
    clock_stopped: bool = False  # stopped by the wall-clock guard (``time_limit``), not its rounds or convergence


def _profile(d: _Day, i: int, g: int, s: int, l: int, marg: np.ndarray) -> np.ndarray:
    """The powers [kW] on steps ``s..l-1`` of the session ``(g, s, l)`` of car ``i``: greedy by margin."""
    steps = np.arange(s, l)
    order = steps[np.argsort(-marg[g, s:l], kind="stable")]
    q = d.energy[i] / (d.dt * d.pm[i, g])
    p = np.zeros(l - s)
    left = q
    for t in order:
        if left <= 0.0 or (l == d.depart[i] and marg[g, t] <= 0.0):
            break
        share = min(1.0, left)
        p[t - s] = share * d.pm[i, g]
        left -= share
    return p


def _master(n_rows: int, row_ub: np.ndarray):  # noqa: ANN202 - a highspy.Highs
    """An empty master LP ``max v.x`` s.t. ``M x <= row_ub``, ``x >= 0``; columns are added per round, and
    each solve starts from the last basis."""
    import highspy  # lazy: optional extra [planners]

    h = quiet_highs()
    h.setOptionValue("threads", 1)
    h.setOptionValue("random_seed", 0)
    h.setOptionValue("presolve", "off")  # keep the basis between rounds
    h.setOptionValue("solver", "simplex")
    h.setOptionValue("simplex_strategy", 4)  # primal: a basis stays feasible when columns are added
    inf = highspy.kHighsInf
    h.addRows(n_rows, np.full(n_rows, -inf), np.asarray(row_ub, dtype=np.float64), 0, np.zeros(0, dtype=np.int32),
              np.zeros(0, dtype=np.int32), np.zeros(0))
    h.changeObjectiveSense(highspy.ObjSense.kMaximize)
    return h


def _battery_lp(d: _Day, H: int):  # noqa: ANN202 - a highspy.Highs
    """The battery block's LP over the day, ``max w.(bc - bd)`` over its polytope (module docstring), columns
    ``bc_0..bc_{H-1}, bd_0.., bu_0..``; the costs are set per round (:func:`_battery_value`)."""
    import highspy  # lazy: optional extra [planners]

    h = quiet_highs()
    h.setOptionValue("threads", 1)
    h.setOptionValue("random_seed", 0)
    h.changeObjectiveSense(highspy.ObjSense.kMaximize)
    _add_battery(h, d, H, row0=0, coupling=False)
    return h


def _add_battery(h, d: _Day, H: int, row0: int, coupling: bool, **rows: int) -> None:  # noqa: ANN001 - highspy
    """The battery's energy rows (rows ``row0 ..``, appended to ``h``'s) and its columns (:func:`_battery_columns`,
    with ``rows``' coupling rows where ``coupling``), at cost 0."""
    e0 = np.zeros(H)
    e0[0] = d.battery.e_initial - d.battery.e_min
    h.addRows(H, e0, e0, 0, np.zeros(0, dtype=np.int32), np.zeros(0, dtype=np.int32), np.zeros(0))
    for lo, hi, idx, val in _battery_columns(d, H, row0, coupling, **rows):
        h.addCols(1, np.zeros(1), np.array([lo]), np.array([hi]), len(idx), np.zeros(1, dtype=np.int32),
                  np.asarray(idx, dtype=np.int32), np.asarray(val, dtype=np.float64))


def _battery_columns(d: _Day, H: int, row0: int, coupling: bool, r_grid: int = 0, r_pv: int = 0,
                     r_peak: int = -1) -> list[tuple[float, float, list[int], list[float]]]:
    """The battery's columns ``(lower, upper, rows, values)`` in the order ``bc_t, bd_t, bu_t`` (each ``t``):
    its energy row of step ``t`` is ``row0 + t``; with ``coupling`` also its signed power in the grid rows (from
    ``r_grid``, ``m`` per step), the purchase row ``r_pv + t`` and the peak row ``r_peak + t`` (``r_peak < 0``:
    none)."""
    b = d.battery
    eta, dt = b.eta, d.dt
    m = d.rhs.shape[1]
    nz = np.flatnonzero(d.A_b) if coupling else np.zeros(0, dtype=np.int64)
    out: list[tuple[float, float, list[int], list[float]]] = []
    for sign, soc in ((1.0, -eta * dt), (-1.0, dt / eta)):
        for t in range(H):
            rows = [row0 + t]
            vals = [soc]
            if coupling:
                rows += [r_grid + t * m + int(k) for k in nz] + [r_pv + t] + ([r_peak + t] if r_peak >= 0 else [])
                vals += [sign * float(d.A_b[k]) for k in nz] + [sign] + ([sign] if r_peak >= 0 else [])
            order = np.argsort(rows, kind="stable")
            out.append((0.0, float(b.power_kw), [rows[i] for i in order], [vals[i] for i in order]))
    for t in range(H):
        rows, vals = [row0 + t], [1.0]
        if t + 1 < H:
            rows.append(row0 + t + 1)
            vals.append(-1.0)
        out.append((0.0, float(b.e_max - b.e_min), rows, vals))
    return out


def _battery_value(h, w: np.ndarray) -> float:  # noqa: ANN001 - a highspy.Highs from _battery_lp
    """``B(w)``: the battery block's best value when a kW of its signed power at step ``t`` is worth ``w[t]``;
    ``inf`` where HiGHS does not report it optimal (that round's ``L`` then bounds nothing)."""
    H = len(w)
    h.changeColsCost(2 * H, np.arange(2 * H, dtype=np.int32), np.concatenate([w, -w]).astype(np.float64))
    h.run()
    status = h.modelStatusToString(h.getModelStatus())
    if status != "Optimal":
        log.warning("session bound: the battery's LP ended %s; this round's L is no bound", status)
        return math.inf
    return max(float(h.getInfo().objective_function_value), 0.0)


def session_bound(env, rounds: int = 300, tol: float = 1e-6, time_limit: float = 120.0,  # noqa: ANN001
                  objective: str = "revenue") -> SessionBound:
    """The session (Dantzig-Wolfe) upper bound on the ``objective`` (``revenue`` or ``net_revenue``, see the
    module docstring) of the env's current day (after ``reset``).

    Column generation for at most ``rounds`` rounds (the same bound on every run), with ``time_limit`` seconds as
    a wall-clock guard (``clock_stopped``); the bound is valid whenever it stops (``converged`` says whether it
    reached the Dantzig-Wolfe bound).
    """
    t0 = time.perf_counter()
    d = _day(central_env(env), objective)
    C, G = d.g_ok.shape
    H, m = d.rhs.shape
    q = np.where(d.pm > 0, d.energy[:, None] / (d.dt * np.maximum(d.pm, 1e-300)), 0.0)
    lam = np.zeros((G, H))
    mu = np.zeros((H, m))
    pi = np.zeros(C)
    K = len(d.pv_steps)
    nu = np.zeros(K) if d.battery is None else d.buy.copy()  # the PV (purchase) rows' multipliers, in [0, tariff dt]
    n_peak = H if d.demand > 0 else 0
    rho = np.zeros(n_peak)  # the peak rows' multipliers, sum <= demand charge
    pv_pos = np.full(H, -1, dtype=np.int64)
    pv_pos[d.pv_steps] = np.arange(K)
    seen: set[tuple[int, int, int, int, bytes]] = set()
    r_pv = C + G * H + H * m  # first PV row, then the peak rows
    r_peak = r_pv + K
    n_rows = r_peak + n_peak
    h = _master(n_rows, np.concatenate([np.ones(C), np.repeat(d.n_g, H), d.rhs.reshape(-1), d.pv_kw,
                                        -d.base_kw[:n_peak]]))
    h_bat = None
    if d.battery is not None:  # its energy rows (after the coupling rows) and its explicit columns
        _add_battery(h, d, H, n_rows, True, r_grid=C + G * H, r_pv=r_pv, r_peak=r_peak if n_peak else -1)
        h_bat = _battery_lp(d, H)
    if K:  # y_t: kW bought at the tariff, -1 in its PV row
        h.addCols(K, -d.buy, np.zeros(K), np.full(K, np.inf), K, np.arange(K, dtype=np.int32),
                  np.arange(r_pv, r_peak, dtype=np.int32), -np.ones(K))
    if n_peak:  # the peak [kW]: -1 in every peak row
        h.addCols(1, np.array([-d.demand]), np.zeros(1), np.full(1, np.inf), n_peak, np.zeros(1, dtype=np.int32),
                  np.arange(r_peak, n_rows, dtype=np.int32), -np.ones(n_peak))
    best_bound = math.inf
    history: list[float] = []
    master = 0.0
    converged = clock_stopped = False
    n_cols = 0
    r = 0
    for r in range(1, rounds + 1):
        per_kw = np.zeros(H)  # what the PV and peak rows' multipliers charge one kW at each step
        per_kw[d.pv_steps] += nu
        per_kw[:n_peak] += rho
        marg = d.value - (mu @ d.A).T - per_kw[None, :]  # (G, H)
        total = float(np.sum(lam * d.n_g[:, None]) + np.sum(mu * d.rhs) + np.dot(nu, d.pv_kw)
                      - np.dot(rho, d.base_kw[:n_peak]))
        if h_bat is not None:  # the battery block's best value under the same multipliers
            total += _battery_value(h_bat, -(mu @ d.A_b) - per_kw)
        vals: list[float] = []
        starts: list[int] = []
        idx: list[np.ndarray] = []
        coef: list[np.ndarray] = []
        nnz = 0
        for i in range(C):
            val, g, s, l = _best_session(int(d.arrival[i]), int(d.depart[i]), int(d.s_end[i]), d.g_ok[i], d.pm[i],
                                         q[i], marg, lam, d.fee)
            total += val
            if g < 0 or val <= pi[i] + tol:
                continue
            p = _profile(d, i, g, s, l, marg)
            key = (i, g, s, l, np.round(p, 9).tobytes())
            if key in seen:
                continue
            seen.add(key)
            steps = np.arange(s, l)
            A_p = d.A[:, g][None, :] * p[:, None]  # (steps, m): the session's load on every grid row
            nz = np.nonzero(A_p)
            on = p > 0
            pv_k = pv_pos[steps[on]]
            in_pv = pv_k >= 0
            rows = np.concatenate([[i], C + g * H + steps, C + G * H + steps[nz[0]] * m + nz[1], r_pv + pv_k[in_pv],
                                   r_peak + steps[on] if n_peak else np.zeros(0, dtype=np.int64)])
            order = np.argsort(rows, kind="stable")
            starts.append(nnz)
            idx.append(rows[order].astype(np.int32))
            coef.append(np.concatenate([[1.0], np.ones(l - s), A_p[nz], p[on][in_pv],
                                        p[on] if n_peak else np.zeros(0)])[order])
            nnz += len(rows)
            vals.append(float(np.dot(d.value[g, s:l], p)) + d.fee)
        best_bound = min(best_bound, total)
        history.append(total)
        if not vals:
            converged = True
            break
        if time.perf_counter() - t0 > time_limit:  # a far guard: rounds and convergence are the deterministic stops
            clock_stopped = True
            break
        k = len(vals)
        h.addCols(k, np.asarray(vals), np.zeros(k), np.full(k, np.inf), nnz, np.asarray(starts, dtype=np.int32),
                  np.concatenate(idx), np.concatenate(coef))
        n_cols += k
        h.run()
        status = h.modelStatusToString(h.getModelStatus())
        if status != "Optimal":
            raise RuntimeError(f"session bound: master LP {status}")
        master = float(h.getInfo().objective_function_value)
        y = np.maximum(np.asarray(h.getSolution().row_dual), 0.0)  # duals of the <= rows of the maximisation
        pi = y[:C]
        lam = y[C:C + G * H].reshape(G, H)
        mu = y[C + G * H:r_pv].reshape(H, m)
        nu = np.minimum(y[r_pv:r_peak], d.buy)  # within [0, tariff dt]: L stays a bound
        rho = y[r_peak:n_rows]  # (the battery's energy rows follow: their duals are no multipliers of L)
        if rho.sum() > d.demand:  # sum rho <= demand charge: L stays a bound
            rho = rho * (d.demand / rho.sum())
        log.debug("session bound: round %d, %d columns, master %.3f, L %.3f", r, n_cols, master, total)
    return SessionBound(best_bound, master, r, n_cols, converged, time.perf_counter() - t0, history, clock_stopped)


__all__ = ["SessionBound", "session_bound"]
