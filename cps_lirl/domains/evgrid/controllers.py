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
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl.agents.policies import Policy
from cps_lirl.logic.spec import Block
from cps_lirl.domains.evgrid.groups import central_env as _env
from cps_lirl.projection.projector import Preference

#: relative shrink of greedy points, so rounding never pushes them past a row
GREEDY_SHRINK = 1e-9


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


__all__ = ["EDFPolicy", "EqualSharePolicy", "LLFPolicy", "UncontrolledPolicy", "max_min_fill", "priority_fill"]
