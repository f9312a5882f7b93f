"""Options of the EV station envs (``--env-opt``) and of the edf, llf and offline-plan policies (``--policy-opt``).

One dataclass per constructor, field for field (``tests/test_options.py`` keeps the names equal to the
constructor's parameters); :mod:`cps_lirl.options` checks type, range and allowed values before anything
is built. Bounds that depend on the station (``horizon`` at most its steps per day) stay the env's.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cps_lirl.options import option

#: the QP backends (``cps_lirl.projection.qp.BACKENDS``)
QP_BACKENDS = ("osqp", "piqp")


@dataclass
class EVGridEnvOptions:
    """:class:`~cps_lirl.domains.evgrid.env.EVGridEnv`'s keyword arguments."""

    scenario: Any = option("evgrid/default", set_by="the SCENARIO argument")
    """``evgrid/default``, ``evgrid/large`` or the path of a station file."""
    projection: str = option("lirl", choices=("lirl", "raw"))
    """``lirl``: latents projected onto the feasible set; ``raw``: raw actions executed or rejected, counted."""
    qp_backend: str = option("osqp", choices=QP_BACKENDS)
    """QP solver of the projection's continuous part."""
    horizon: int | None = option(None, low=1)
    """Steps per episode, at most the station's (none: the station's, a day)."""
    sessions: str | None = option(None)
    """Path of a session file replayed instead of sampled arrivals: a CSV or an ACN-Data JSON export, one episode per
    local day of arrival, in order (docs/evgrid.md)."""
    arrival_scale: float = option(1.0, low=0)
    """Multiplies the arrival rate."""
    latent: str = option("default", choices=("default", "extended"))  # latent_ext.LATENTS
    """The latent the policy acts in: default (12 weights, 13 with a battery) or extended (15, 16 with a battery:
    the default's and three more, 0 in its prior, for a cheaper tariff within a car's slack, a dearer one before it
    leaves, and fast chargers kept for the arrivals of the next hour; docs/evgrid.md)."""
    timezone: str | None = option(None)
    """IANA time zone of the session file's local clock (none: the file's own timezone field, else UTC)."""
    station_map: str | None = option(None)
    """JSON file mapping ACN stationID/spaceID onto the station's chargers (none: every ACN car gets the AC
    connector type and the fastest AC charger's power)."""
    days: Any = option("all")
    """Days of the session file replayed, in order: all, a date YYYY-MM-DD, FIRST:LAST, or day indices such as 0,2."""
    pin: bool = option(False)
    """A replayed car takes only the charger its session names (station_map's, the charger whose id is its ACN
    stationID/spaceID, a CSV charger column) and waits for it; false: any compatible free charger (a map often folds
    many parking spaces onto fewer chargers; results stay as they were)."""
    station_opt: Any = option(None)
    """Overrides of the station file's fields: a list of KEY=VALUE strings (transformer.kva=200,
    chargers[2].max_power_kw=22), one such string, or a KEY -> VALUE object; checked by the station file's parser
    when the env is built (also --station-opt)."""


@dataclass
class EVGridParallelEnvOptions(EVGridEnvOptions):
    """:class:`~cps_lirl.domains.evgrid.parallel.EVGridParallelEnv`'s keyword arguments (projected only)."""

    projection: str = option("lirl", choices=("lirl",))
    """The per-charger view is projected only (the raw mode is the central env's)."""
    latent: str = option("default", choices=("default",))
    """The per-charger view reads the default latent only (its agents' candidate features are the default's)."""


@dataclass
class RulePolicyOptions:
    """``edf`` and ``llf`` (:mod:`~cps_lirl.domains.evgrid.controllers`)."""

    battery: str = option("idle", choices=("idle", "price"))  # controllers.BATTERY_RULES
    """What a stationary battery does: idle (stays at 0, results as before) or price (charges in the day's cheapest
    third of step tariffs, discharges up to the station's purchase in the dearest third, through the projection)."""


@dataclass
class OfflineOptimalOptions:
    """``offline-plan`` (alias ``offline-optimal``): the day's MILP (HiGHS)."""

    time_limit: float = option(60.0, low=0, low_open=True)
    """HiGHS time limit [s] per day (also ``--time-limit``)."""
    mip_rel_gap: float = option(1e-3, low=0)
    """Relative MIP gap at which HiGHS stops."""
    max_rounds: int = option(5, low=1)
    """Margin-tightening rounds before falling back to the worst-case margins."""
    objective: str | None = option(None, choices=("revenue", "net_revenue"))  # offline_model.OBJECTIVES
    """What the plan and its bounds maximise: revenue (the energy margin) or net_revenue (revenue + session fees -
    demand charge); none: net_revenue where the station file sets a demand charge or a session fee, else revenue."""


__all__ = ["EVGridEnvOptions", "EVGridParallelEnvOptions", "OfflineOptimalOptions", "RulePolicyOptions"]
