"""EV-charging rule-based baselines, on the same simulator as the agents.

Policy names (``cps-lirl evaluate evgrid/default --policy NAME``):

* ``uncontrolled`` -- first come, maximum power, executed *raw* (no projection): every queued car is
  plugged into the free compatible charger with the highest power, every charger draws its rating
  (the car takes what it accepts). Shows what the limits prevent: violations > 0 at peak.
* ``equal-share`` -- plug in every waiting car that fits; the power is max-min fair (progressive
  filling: all connected cars rise together until a grid row or their own bound stops them).
* ``edf`` -- earliest departure first: cars are plugged in and served in order of departure, each
  getting as much as the grid rows left by the earlier ones allow.
* ``llf`` -- least laxity first (laxity = time to departure - remaining energy / achievable rate).
* ``offline-plan`` -- perfect knowledge of the day's sessions, a MILP plan of the whole day replayed
  exactly: :mod:`cps_lirl.domains.evgrid.offline`.

``equal-share``, ``edf``, ``llf`` and ``offline-plan`` act through a
:class:`~cps_lirl.projection.Preference`: their wish is projected like any latent, so they are feasible
by construction; their points are computed on the block's own rows, so the projection returns them
unchanged (to rounding).

A stationary battery under ``edf`` / ``llf`` (``--policy-opt battery=idle|price``, default ``idle``: results as
before). The cars' powers are the rule's, computed with the battery at 0, in both modes. ``price`` then sets the
battery from the step's tariff ``c_t`` against the day's step tariffs ``c_0 .. c_{H-1}`` (``H`` the horizon), with
``lo``/``hi`` their 1/3- and 2/3-quantiles (:func:`tariff_thirds`):

* cheap (``c_t <= lo`` and ``c_t < hi``): charge ``min(ub_b, s_j / a_jb)`` over the rows ``j`` it loads
  (``a_jb > 0``; ``s = b - A x`` the slack the cars left), ``ub_b`` this step's state-of-charge bound;
* dear (``c_t >= hi`` and ``c_t > lo``): discharge ``min(-lb_b, max(P - pv, 0), s_j / -a_jb)`` over the rows it
  loads when discharging (``a_jb < 0``: the upper voltage band), ``P`` the cars' kW, ``pv`` a station-owned
  plant's output: never more than the station would buy (an export earns nothing, :mod:`~.battery`);
* otherwise idle (a flat tariff is neither: ``lo == hi``).

Both points lie on the block's rows (shrunk by :data:`GREEDY_SHRINK`) and go through the projection like the
cars'. The rule ignores the round-trip losses: with a spread between the thirds below ``1 / efficiency`` it loses
money, and what it discharges beyond what it charged comes from the initial state of charge (``battery_soc_end``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl.agents.policies import Policy
from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import Block
from cps_lirl.domains.evgrid.groups import central_env as _env
from cps_lirl.projection.projector import Preference

#: relative shrink of greedy points, so rounding never pushes them past a row
GREEDY_SHRINK = 1e-9
#: what ``edf`` / ``llf`` do with a stationary battery (``--policy-opt battery=``; the module docstring)
BATTERY_RULES = ("idle", "price")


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


def tariff_thirds(tariff: np.ndarray) -> tuple[float, float]:
    """The 1/3- and 2/3-quantiles (numpy's linear rule) of the day's step tariffs: ``c <= lo`` is the cheapest
    third, ``c >= hi`` the dearest (ties at a boundary join it)."""
    lo, hi = np.quantile(np.asarray(tariff, dtype=np.float64), [1.0 / 3.0, 2.0 / 3.0])
    return float(lo), float(hi)


def battery_by_price(block: Block, x: np.ndarray, tariff: float, thirds: tuple[float, float],
                     pv_kw: float = 0.0) -> float:
    """The battery's power [kW] under ``battery=price`` beside the cars' point ``x`` (its own entry 0): charge in
    the cheap third, discharge in the dear one, each as far as its bounds and the rows the cars left allow (the
    module docstring)."""
    k = int(block.label["battery"])
    lo, hi = thirds
    a = block.A[:, k]
    slack = block.b - block.A @ x - 1e-12 * (np.abs(block.b) + 1e-3)
    if tariff <= lo and tariff < hi:
        pos = a > 0
        cap = float(np.min(slack[pos] / a[pos])) if pos.any() else np.inf
        return max(0.0, min(float(block.ub[k]), cap) * (1.0 - GREEDY_SHRINK))
    if tariff >= hi and tariff > lo:
        neg = a < 0
        cap = float(np.min(slack[neg] / -a[neg])) if neg.any() else np.inf
        cars = np.arange(block.n) != k
        buy = max(float(np.sum(x[cars])) - pv_kw, 0.0)
        return -max(0.0, min(-float(block.lb[k]), buy, cap) * (1.0 - GREEDY_SHRINK))
    return 0.0


# ------------------------------------------------------------------------------------------------
# online rules
# ------------------------------------------------------------------------------------------------
class _RulePolicy(Policy):
    """Plug in every waiting car that fits (best-matching charger, priority cars first); a greedy power rule.

    ``battery``: ``idle`` (default) or ``price``, what a stationary battery does (the module docstring)."""

    def __init__(self, battery: str = "idle") -> None:
        if battery not in BATTERY_RULES:
            raise ConfigError(f"policy {type(self).__name__}", "battery", f"is {battery!r}", BATTERY_RULES)
        self.battery = battery
        self._thirds: tuple[Any, tuple[float, float]] | None = None

    def priority(self, env: Any, cars: np.ndarray) -> np.ndarray:
        """Higher = served first (one value per car)."""
        raise NotImplementedError

    def power(self, env: Any, block: Block) -> np.ndarray:
        cars = block.label["cars"]
        x = priority_fill(block, np.argsort(-self.priority(env, cars), kind="stable"))
        if self.battery == "price" and "battery" in block.label:
            st, t = env.station, env.state.t
            x[int(block.label["battery"])] = battery_by_price(
                block, x, float(env.state.tariff), self.thirds(env),
                float(st.pv.station_kw[t]) if st.pv is not None else 0.0)
        return x

    def thirds(self, env: Any) -> tuple[float, float]:
        """:func:`tariff_thirds` of the env's day (its first ``horizon`` step tariffs), kept per env and horizon."""
        key = (id(env.station), env.horizon)
        if self._thirds is None or self._thirds[0] != key:
            self._thirds = (key, tariff_thirds(env.station.tariff[:env.horizon]))
        return self._thirds[1]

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
    """Every waiting car that fits is plugged in (longest waiting first); power max-min fair (a battery's power is
    one more variable of the max-min fill: it charges with the cars; no ``battery`` option)."""

    def __init__(self) -> None:
        super().__init__()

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


__all__ = ["BATTERY_RULES", "EDFPolicy", "EqualSharePolicy", "LLFPolicy", "UncontrolledPolicy", "battery_by_price",
           "max_min_fill", "priority_fill", "tariff_thirds"]
