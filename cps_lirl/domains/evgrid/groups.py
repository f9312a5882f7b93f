"""What the station-wide controllers and the offline bounds share: the central env they read, and the
chargers grouped by everything that makes them interchangeable."""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.errors import UserError


def central_env(env: Any) -> EVGridEnv:
    """The central :class:`~cps_lirl.domains.evgrid.env.EVGridEnv` the station-wide controllers read (a clear
    error for anything else, e.g. the per-charger PettingZoo view)."""
    e = env.unwrapped if hasattr(env, "unwrapped") else env
    if not isinstance(e, EVGridEnv):
        raise UserError(f"the EV controllers (edf, llf, equal-share, uncontrolled, offline-plan) are station-wide: "
                        f"they need the central env (evgrid/default, evgrid/large or a station file), not "
                        f"{type(e).__name__}")
    return e


def charger_groups(env: Any) -> np.ndarray:
    """Group index of every charger: identical bus, power factor, limit, connectors and price; a charger that a car
    of the day is pinned to (``pin=True``) is a group of its own (its cars may take no other)."""
    st = env.station
    keys: dict[tuple, int] = {}
    out = np.zeros(env.R, dtype=np.int64)
    ses = getattr(env, "sessions", None)
    pinned = set(ses.pinned[ses.pinned >= 0].tolist()) if ses is not None and len(ses.pinned) else set()
    for r, c in enumerate(st.chargers):
        k = (c.bus, c.power_factor, round(float(env.p_limit[r]), 9), c.connectors, float(st.sell_price[r]), c.available,
             r if r in pinned else -1)
        out[r] = keys.setdefault(k, len(keys))
    return out
