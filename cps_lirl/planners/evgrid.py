"""EV-charging baselines and the offline reference, on the same simulator as the agents.

Policy names (``cps-lirl evaluate evgrid/default --policy NAME``):

* ``uncontrolled`` -- first come, maximum power, executed *raw* (no projection): every queued car is
  plugged into the free compatible charger with the highest power, every charger draws its rating
  (the car takes what it accepts). Shows what the limits prevent: violations > 0 at peak.
* ``equal-share`` -- plug in every waiting car that fits; the power is max-min fair (progressive
  filling: all connected cars rise together until a grid row or their own bound stops them).
* ``edf`` -- earliest departure first: cars are plugged in and served in order of departure, each
  getting as much as the grid rows left by the earlier ones allow.
* ``llf`` -- least laxity first (laxity = time to departure - remaining energy / achievable rate).
* ``offline-optimal`` -- perfect knowledge of the day's sessions: one model over the whole horizon
  (HiGHS via :func:`scipy.optimize.milp`; its LP relaxation by default, the MILP on request), replayed
  through the environment.

``equal-share``, ``edf``, ``llf`` and ``offline-optimal`` act through a
:class:`~cps_lirl.projection.Preference`: their wish is projected like any latent, so they are feasible
by construction; their greedy points are computed on the block's own rows, so the projection returns
them unchanged (to rounding).

The offline model
-----------------
Chargers with identical electrical data (bus, power factor, limit, connectors, price) form a group;
variables per car ``c``, group ``g`` and step ``t`` of the car's stay: ``o`` (binary, the car occupies
a charger of ``g``), ``p`` (kW) and ``s`` (binary, the car is plugged in at ``t``, only while it may
still wait). Constraints: one plug-in per car; occupied only after the plug-in and without gaps; at most
``n_g`` cars per group; ``p <= min(car max, charger limit) * o``; energy <= requested; a car leaves
its charger before departure only when full (the simulator unplugs exactly then); and at every step
the projection's LinDistFlow rows with the margins of the base load alone (the widest rows the
simulator ever allows). Every trajectory of the simulator satisfies all of that (its queue limit and
state-dependent margins only restrict it further), so the model is a relaxation: its LP value (or
HiGHS' dual bound for the MILP) is an upper bound on the daily revenue of *any* controller, learning or
not. Objective: revenue (energy sold times price minus tariff) plus ``START_BONUS`` per car served (a
tie-break, kept in the bound). The LP plan is fractional and its powers may exceed the simulator's
tighter rows, so the replay takes from it who is plugged in where (cars the LP serves, on the charger
group it uses most for them) and serves the connected cars earliest departure first, each as much as
the simulator's rows allow; the replayed metrics come from the simulator.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cps_lirl.agents.policies import Policy
from cps_lirl.logic.spec import Block
from cps_lirl.projection.projector import Preference

log = logging.getLogger(__name__)

#: objective bonus per car plugged in (currency units), only to break ties in favour of serving
START_BONUS = 1e-3
#: relative shrink of greedy points, so rounding never pushes them past a row
GREEDY_SHRINK = 1e-9


def _env(env: Any) -> Any:
    return env.unwrapped if hasattr(env, "unwrapped") else env


# ------------------------------------------------------------------------------------------------
# greedy allocations on a block's rows (A >= 0: every row is a load limit)
# ------------------------------------------------------------------------------------------------
def priority_fill(block: Block, order: np.ndarray) -> np.ndarray:
    """Serve the block's variables in ``order``, each as much as the rows left by the earlier ones allow."""
    A, ub = block.A, block.ub
    x = np.zeros(block.n)
    # a hair of slack per row, so rounding in the running sums never ends a hair past a row
    slack = block.b - 1e-12 * (np.abs(block.b) + 1e-3)
    for i in order:
        a = A[:, i]
        pos = a > 0
        cap = float(np.min(slack[pos] / a[pos])) if pos.any() else np.inf
        xi = max(0.0, min(float(ub[i]), cap * (1.0 - GREEDY_SHRINK)))
        x[i] = xi
        slack = slack - a * xi
    return x


def max_min_fill(block: Block, iters: int = 60) -> np.ndarray:
    """Max-min fair point: a common level for every unfrozen variable, raised until a row or its bound binds.

    Progressive filling: find the largest level ``lam`` with ``x = min(ub, lam)`` on the free set feasible
    (bisection), freeze the variables of the rows that bind (and those at their bound), repeat.
    """
    A, b, ub = block.A, block.b, block.ub
    n = block.n
    x = np.zeros(n)
    free = ub > 0
    for _ in range(A.shape[0] + n + 1):
        if not free.any():
            break

        def point(lam: float) -> np.ndarray:
            y = x.copy()
            y[free] = np.minimum(ub[free], np.maximum(x[free], lam))
            return y

        lo, hi = float(np.min(x[free])), float(np.max(ub[free]))
        if np.all(A @ point(hi) <= b):
            x = point(hi)
            break
        for _ in range(iters):
            mid = 0.5 * (lo + hi)
            if np.all(A @ point(mid) <= b):
                lo = mid
            else:
                hi = mid
        x = point(lo) * (1.0 - GREEDY_SHRINK)
        slack = b - A @ x
        tight = slack <= 1e-9 * np.maximum(np.abs(b), 1e-9) + 1e-12
        blocked = (A[tight] > 0).any(axis=0) if tight.any() else np.zeros(n, dtype=bool)
        free &= ~blocked & (x < ub * (1.0 - 1e-12))
    return np.clip(x, block.lb, block.ub)


# ------------------------------------------------------------------------------------------------
# online rules
# ------------------------------------------------------------------------------------------------
class _RulePolicy(Policy):
    """Plug in every waiting car that fits (best-matching charger, priority cars first); a greedy power rule."""

    def priority(self, env: Any, cars: np.ndarray) -> np.ndarray:
        """Higher = served first (one value per car)."""
        raise NotImplementedError

    def power(self, env: Any, block: Block) -> np.ndarray:
        cars = block.label["cars"]
        return priority_fill(block, np.argsort(-self.priority(env, cars), kind="stable"))

    def scores(self, env: Any) -> np.ndarray:
        cands, _ = env.candidates()
        if len(cands) == 0:
            return np.zeros(0)
        pr = self.priority(env, cands.tasks)
        # rank within the queue -> [0, 1]; plug-in always positive; match: deliver what the car accepts,
        # waste little charger power
        span = float(np.ptp(pr)) if len(pr) else 0.0
        rank = (pr - np.min(pr)) / span if span > 0 else np.zeros_like(pr)
        f = cands.features
        return 1.0 + 0.3 * rank + 0.4 * f[:, 3] - 0.2 * f[:, 6]

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        e = _env(env)
        return Preference(scores=self.scores(e), continuous=lambda blocks: [self.power(e, b) for b in blocks])


class EqualSharePolicy(_RulePolicy):
    """Every waiting car that fits is plugged in (longest waiting first); power max-min fair."""

    def priority(self, env: Any, cars: np.ndarray) -> np.ndarray:
        s = env.state
        return (s.t - s.arrival[cars]).astype(np.float64)

    def power(self, env: Any, block: Block) -> np.ndarray:
        return max_min_fill(block)


class EDFPolicy(_RulePolicy):
    """Earliest departure first."""

    def priority(self, env: Any, cars: np.ndarray) -> np.ndarray:
        return -env.state.departure[cars].astype(np.float64)


class LLFPolicy(_RulePolicy):
    """Least laxity first: laxity = time to departure - remaining energy / the car's achievable rate."""

    def priority(self, env: Any, cars: np.ndarray) -> np.ndarray:
        s = env.state
        rate = np.minimum(s.max_power[cars], float(np.max(env.p_limit)))
        at = {int(c): r for r, c in enumerate(s.car_at) if c >= 0}  # plugged-in cars: their charger's rate
        rate = np.array([min(s.max_power[c], env.p_limit[at[int(c)]]) if int(c) in at else rate[k]
                         for k, c in enumerate(cars)])
        lax = (s.departure[cars] - s.t) * s.dt_h - s.energy_rem[cars] / np.maximum(rate, 1e-9)
        return -lax


class UncontrolledPolicy(Policy):
    """First come, maximum power, executed raw (unprojected): the limits are not respected."""

    env_options = {"projection": "raw"}

    def act(self, env: Any, obs: Any, agent: Any = None) -> np.ndarray:
        e = _env(env)
        s = e.state
        free = (s.load == 0) & s.available
        rated = np.array([c.max_power_kw for c in e.station.chargers])
        plug: dict[int, int] = {}
        for c in e.queue():  # FIFO
            ok = np.flatnonzero(free & s.eligible[s.task_type[c]])
            if ok.size:
                r = int(ok[np.argmax(rated[ok])])
                plug[int(c)] = r
                free[r] = False
        return e.raw_action(plug, None)


# ------------------------------------------------------------------------------------------------
# offline optimum
# ------------------------------------------------------------------------------------------------
@dataclass
class OfflinePlan:
    """A day's plan: plug-in mass per (car, group, step) (0/1 for the MILP), power per (car, step) in kW."""

    start_mass: dict[tuple[int, int, int], float]
    power: dict[tuple[int, int], float]
    objective_revenue: float  # revenue of the plan under the model
    bound_revenue: float  # upper bound on any controller's revenue (the LP value, or HiGHS' dual bound)
    status: str
    mip_gap: float
    solve_s: float
    n_binaries: int
    relaxed: bool
    charger_group: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))


def charger_groups(env: Any) -> np.ndarray:
    """Group index of every charger: identical bus, power factor, limit, connectors and price."""
    st = env.station
    keys: dict[tuple, int] = {}
    out = np.zeros(env.R, dtype=np.int64)
    for r, c in enumerate(st.chargers):
        k = (c.bus, c.power_factor, round(float(env.p_limit[r]), 9), c.connectors, float(st.sell_price[r]), c.available)
        out[r] = keys.setdefault(k, len(keys))
    return out


def solve_offline(env: Any, time_limit_s: float = 120.0, mip_rel_gap: float = 1e-3, relax: bool = True) -> OfflinePlan:
    """The model of the module docstring for the env's current day (call after ``reset``).

    ``relax=True`` solves its LP relaxation (binaries in [0, 1]): fast, and its value is an upper bound
    on the model's revenue; the plan it returns is fractional (``start_mass``). ``relax=False`` solves
    the MILP with HiGHS under ``time_limit_s`` / ``mip_rel_gap`` (a day of evgrid/default has ~10^4
    binaries; HiGHS does not close the gap in minutes).
    """
    import scipy.sparse as sp
    from scipy.optimize import Bounds, LinearConstraint, milp

    e = _env(env)
    st, s = e.station, e.state
    grid = st.grid
    H, W, dt = e.horizon, st.max_wait_steps, st.dt_h
    grp = charger_groups(e)
    G = int(grp.max()) + 1
    rep = np.array([int(np.flatnonzero(grp == g)[0]) for g in range(G)])
    n_g = np.bincount(grp, minlength=G)
    avail_g = np.array([st.chargers[r].available for r in rep])
    elig_g = st.eligible[:, rep]  # (types, G)
    # the rows with the margins of no charger at all: the widest the simulator ever allows, so every
    # trajectory of the simulator satisfies them (the model is a relaxation of the simulator)
    A_g = grid.A_full[:, rep]  # (m, G)
    b_t = np.stack([grid.rhs(t, np.zeros(grid.R)) for t in range(H)])  # (H, m)
    price_g = st.sell_price[rep]
    tariff = st.tariff[:H]
    cars = [c for c in range(len(s.arrival)) if s.arrival[c] < H]
    # variable index: o, p per (c, g, t); s per (c, g, t) in the wait window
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
                idx_p[(c, g, t)] = new(pm, -(price_g[g] - tariff[t]) * dt, False)
                if t < a + W:
                    idx_s[(c, g, t)] = new(1.0, -START_BONUS, True)
    nv = len(ub)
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

    by_car: dict[int, list[tuple[int, int, int]]] = {}
    for key in idx_o:
        by_car.setdefault(key[0], []).append(key)
    for c, keys in by_car.items():
        a, E = int(s.arrival[c]), float(s.energy_req[c])
        row([(idx_s[k], 1.0) for k in keys if k in idx_s], -np.inf, 1.0)  # one plug-in
        row([(idx_p[k], dt) for k in keys], -np.inf, E)  # energy
        for (c_, g, t) in keys:
            o, p = idx_o[(c, g, t)], idx_p[(c, g, t)]
            row([(p, 1.0), (o, -pmax[(c, g)])], -np.inf, 0.0)  # power only while plugged in
            prev = idx_o.get((c, g, t - 1))
            ent = [(o, 1.0)] + ([(prev, -1.0)] if prev is not None else [])
            if (c, g, t) in idx_s:
                ent.append((idx_s[(c, g, t)], -1.0))
            row(ent, -np.inf, 0.0)  # occupied only if occupied before or plugged in now
            if prev is not None:  # leaving before departure only when full: E (o[t-1] - o[t]) <= delivered
                ent = [(prev, E), (o, -E)] + [(idx_p[(c, g, tt)], -dt) for tt in range(a, t)]
                row(ent, -np.inf, 0.0)
    occ: dict[tuple[int, int], list[int]] = {}
    for (c, g, t), j in idx_o.items():
        occ.setdefault((g, t), []).append(j)
    for (g, t), js in occ.items():
        row([(j, 1.0) for j in js], -np.inf, float(n_g[g]))
    flows: dict[int, list[tuple[int, int]]] = {}
    for (c, g, t), j in idx_p.items():
        flows.setdefault(t, []).append((j, g))
    for t, lst in flows.items():
        for k in range(A_g.shape[0]):
            row([(j, float(A_g[k, g])) for j, g in lst if A_g[k, g] != 0.0], -np.inf, float(b_t[t, k]))
    t0 = time.perf_counter()
    if nv == 0:
        return OfflinePlan({}, {}, 0.0, 0.0, "empty", 0.0, 0.0, 0, relax, grp)
    M = sp.csr_matrix((vals, (rows, cols)), shape=(r_[0], nv))
    res = milp(np.asarray(cost), integrality=np.zeros(nv) if relax else np.asarray(integ), bounds=Bounds(np.zeros(nv), np.asarray(ub)),
               constraints=LinearConstraint(M, np.asarray(lo), np.asarray(hi)),
               options={"time_limit": float(time_limit_s), "mip_rel_gap": float(mip_rel_gap), "disp": False})
    solve_s = time.perf_counter() - t0
    if res.x is None:
        raise RuntimeError(f"offline-optimal: HiGHS found no plan ({res.message})")
    x = res.x
    start_mass: dict[tuple[int, int, int], float] = {}
    power: dict[tuple[int, int], float] = {}
    for (c, g, t), j in idx_s.items():
        if x[j] > 1e-9:
            start_mass[(c, g, t)] = float(x[j])
    for (c, g, t), j in idx_p.items():
        if x[j] > 1e-9:
            power[(c, t)] = power.get((c, t), 0.0) + float(x[j])
    n_start = float(sum(x[j] for j in idx_s.values()))
    revenue = float(-res.fun) - START_BONUS * n_start
    # the bound keeps the start bonus: max(revenue + bonus * starts) >= any trajectory's revenue
    if relax:
        bound_rev, gap = float(-res.fun), 0.0
    else:
        bound = getattr(res, "mip_dual_bound", None)
        bound_rev = float(-bound) if bound is not None and np.isfinite(bound) else float("nan")
        gap = float(getattr(res, "mip_gap", float("nan")))
    log.info("offline-optimal (%s): %d cars, %d variables (%d binary in the MILP), %s in %.1f s, plan revenue %.3f, "
             "upper bound %.3f", "LP relaxation" if relax else "MILP", len(cars), nv, int(sum(integ)), res.message, solve_s,
             revenue, bound_rev)
    return OfflinePlan(start_mass, power, revenue, bound_rev, str(res.message), gap, solve_s, int(sum(integ)), relax,
                       grp)


class OfflineOptimalPolicy(Policy):
    """Perfect knowledge of the day: the offline plan, replayed through the projection.

    The plan's upper bound is on :attr:`plan` (``bound_revenue``); the replay's metrics come from the
    simulator. Replay: a waiting car whose plug-in mass in the plan is at least ``min_start_mass`` is
    plugged in as soon as a charger fits, preferring the charger group the plan uses most for it; the
    connected cars are served earliest departure first (ties: most planned power now), each as much as
    the simulator's rows allow.

    Args:
        relax: solve the LP relaxation (default) instead of the MILP.
        time_limit_s, mip_rel_gap: HiGHS limits for the MILP.
        min_start_mass: least plug-in mass (LP) at which the replay plugs a car in.
    """

    def __init__(self, relax: bool = True, time_limit_s: float = 120.0, mip_rel_gap: float = 1e-3,
                 min_start_mass: float = 0.25) -> None:
        self.relax = bool(relax)
        self.time_limit_s = float(time_limit_s)
        self.mip_rel_gap = float(mip_rel_gap)
        self.min_start_mass = float(min_start_mass)
        self.plan: OfflinePlan | None = None
        self.plans: list[OfflinePlan] = []
        self._day: Any = None
        self._cum: dict[tuple[int, int], list[tuple[int, float]]] = {}
        self._served: dict[int, float] = {}

    def _ensure_plan(self, env: Any) -> OfflinePlan:
        if self._day is not env.sessions or self.plan is None:
            self.plan = solve_offline(env, self.time_limit_s, self.mip_rel_gap, self.relax)
            self.plans.append(self.plan)
            self._day = env.sessions
            cum: dict[tuple[int, int], list[tuple[int, float]]] = {}
            for (c, g, t), m in sorted(self.plan.start_mass.items(), key=lambda kv: kv[0][2]):
                lst = cum.setdefault((c, g), [])
                lst.append((t, (lst[-1][1] if lst else 0.0) + m))
            self._cum = cum
            served: dict[int, float] = {}
            for (c, g, t), m in self.plan.start_mass.items():
                served[c] = served.get(c, 0.0) + m
            self._served = served
        return self.plan

    def _mass(self, c: int, g: int, t: int) -> float:
        m = 0.0
        for tt, cm in self._cum.get((c, g), []):
            if tt > t:
                break
            m = cm
        return m

    def act(self, env: Any, obs: Any, agent: Any = None) -> Preference:
        e = _env(env)
        plan = self._ensure_plan(e)
        s = e.state
        t = s.t
        cands, _ = e.candidates()
        grp = plan.charger_group
        f = cands.features
        sc = np.full(len(cands), -1.0)
        for k, (c, r) in enumerate(zip(cands.tasks, cands.resources)):
            served = self._served.get(int(c), 0.0)
            if served >= self.min_start_mass:
                # the group the plan uses most for this car, else the best-matching charger
                sc[k] = 1.0 + self._mass(int(c), int(grp[r]), e.horizon) + 0.4 * f[k, 3] - 0.2 * f[k, 6]

        def power(blocks: list[Block]) -> list[np.ndarray]:
            out = []
            for b in blocks:
                cars = b.label["cars"]
                planned = np.array([plan.power.get((int(c), t), 0.0) for c in cars])
                # earliest departure first, then the plan's order (most planned power now first); the
                # plan's own powers come from a relaxation and are not followed (that replays worse)
                order = np.lexsort((-planned, s.departure[cars]))
                out.append(priority_fill(b, order))
            return out

        return Preference(scores=sc, continuous=power)


__all__ = ["EDFPolicy", "EqualSharePolicy", "LLFPolicy", "OfflineOptimalPolicy", "OfflinePlan", "UncontrolledPolicy",
           "charger_groups", "max_min_fill", "priority_fill", "solve_offline"]
