"""Distributed generation on the station's feeder: a PV plant, read from the station file's optional ``pv`` block.

``pv``: ``{"bus": "lv", "kwp": 60, "profile": "clear_sky" | [24 hourly per-unit values] | [one per step],
"power_factor": 1.0, "owner": "feeder" | "station"}``. Its output is ``kwp x profile`` kW at each step (a per-unit value in [0, 1] of the
peak power, the mean over the step), injected at unit power factor unless ``power_factor`` < 1 (then it also
*absorbs* ``tan(acos(pf))`` kvar per kW, as grid codes ask of inverters). It is no decision: it enters the
grid as a negative load at its bus, in the base load the projection's rows and the checker's power flow both
read (:class:`~cps_lirl.domains.evgrid.grid.GridModel`), so it frees transformer, cable and voltage headroom for
the chargers and lowers the import the demand charge is priced on.

Whose money it is (``owner``, default ``feeder``): a ``feeder`` plant is the feeder's, so the station pays the
tariff for every kWh its chargers take (``energy_cost = tariff x energy delivered``, as without PV) and only the
demand charge sees the plant, through the transformer's import. A ``station`` plant's output first covers the
station's own charging at the same step: the station buys ``max(0, charging - pv)`` kW at the tariff
(:func:`~cps_lirl.domains.evgrid.tariff.charging_price`); what the plant makes beyond the charging flows into the
feeder and earns nothing (no export price). The grid sees the plant the same way for both owners.

``clear_sky`` (the named default profile): ``max(0, sin(pi (h + 0.5 - 6) / 14))`` for the hour ``h`` of the day,
sunrise 06:00, sunset 20:00, peak 1.0 at 13:00; a clear summer day at mid latitudes, without clouds.

With injection the projection's voltage rows are written at every bus, not only at the leaves (a bus above a
PV plant can be lower than the leaf below it), and the station check asks the base load with PV and every
charger off to keep every bus at or below the band's top: charging only lowers voltages, so no decision can
then push a bus above it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cps_lirl.errors import ConfigError, check_number

#: the named PV profiles (24 hourly per-unit values)
PV_PROFILES: dict[str, np.ndarray] = {
    "clear_sky": np.array([max(0.0, math.sin(math.pi * (h + 0.5 - 6.0) / 14.0)) if 6 <= h < 20 else 0.0
                           for h in range(24)]),
}
PV_FIELDS = ("bus", "kwp", "profile", "power_factor", "owner")
#: who the plant's output belongs to: ``feeder`` (the station pays the tariff for all its charging) or ``station``
#: (the output first covers the station's charging at the same step)
PV_OWNERS = ("feeder", "station")


@dataclass(frozen=True)
class PV:
    """A PV plant on the feeder."""

    bus: str
    """the bus it feeds into (not the slack)"""
    kwp: float
    """peak power [kW]"""
    power_kw: np.ndarray
    """its output at every step [kW] (``kwp x profile``)"""
    power_factor: float = 1.0
    """cos phi of its output; below 1 it absorbs reactive power"""
    owner: str = "feeder"
    """``feeder`` (the station pays the tariff for all its charging) or ``station`` (the output first covers the
    station's charging at the same step, :data:`PV_OWNERS`)"""

    @property
    def station_kw(self) -> np.ndarray:
        """The output credited to the station's charging at every step [kW]: all of it for ``owner: station``,
        none for ``feeder``."""
        return self.power_kw if self.owner == "station" else np.zeros_like(self.power_kw)

    @property
    def q_kvar(self) -> np.ndarray:
        """Reactive power it *draws* at every step [kvar] (>= 0: absorbed)."""
        return self.power_kw * math.tan(math.acos(self.power_factor))


def block_bus(where: str, name: str, raw: Any, fields: tuple[str, ...], shape: str, buses: list[str]) -> str:
    """A device block's common checks (an object, only its ``fields``, a ``bus`` below the slack: ``buses[1:]``),
    each a one-line :class:`ConfigError`; returns the bus. ``shape`` says what the object holds."""
    if not isinstance(raw, dict):
        raise ConfigError(where, name, f"is {raw!r}", f"an object with {shape}")
    for k in raw:
        if k not in fields:
            raise ConfigError(where, f"{name}.{k}", f"is not a field of {name}", fields)
    bus = str(raw.get("bus", ""))
    if bus not in buses[1:]:
        raise ConfigError(where, f"{name}.bus", f"is {bus!r}", buses[1:])
    return bus


def parse_pv(where: str, raw: Any, buses: list[str], steps: int, step_minutes: float) -> PV | None:
    """The ``pv`` block (``None`` when absent), each field checked with a one-line :class:`ConfigError`."""
    if raw is None:
        return None
    bus = block_bus(where, "pv", raw, PV_FIELDS, "bus, kwp, profile", buses)
    kwp = check_number(where, "pv.kwp", raw.get("kwp"), lo=0.0, hi=math.inf)
    pf = check_number(where, "pv.power_factor", raw.get("power_factor", 1.0), lo=0.5, hi=1.0)
    owner = raw.get("owner", "feeder")
    if owner not in PV_OWNERS:
        raise ConfigError(where, "pv.owner", f"is {owner!r}", PV_OWNERS)
    prof = raw.get("profile", "clear_sky")
    if isinstance(prof, str):
        if prof not in PV_PROFILES:
            raise ConfigError(where, "pv.profile", f"is {prof!r}", sorted(PV_PROFILES) + ["a list of values"])
        values = PV_PROFILES[prof]
    elif isinstance(prof, list) and len(prof) in (24, steps):
        values = np.array([check_number(where, f"pv.profile[{i}]", v, lo=0.0, hi=1.0) for i, v in enumerate(prof)])
    else:
        raise ConfigError(where, "pv.profile", f"has {len(prof) if isinstance(prof, list) else 'no'} entries",
                          f"a named profile {sorted(PV_PROFILES)}, 24 hourly values or {steps} per-step values")
    if not (isinstance(prof, list) and len(prof) == steps):  # 24 hourly values -> one per step
        values = values[(np.arange(steps) * step_minutes / 60.0).astype(np.int64) % 24]
    return PV(bus, kwp, kwp * np.asarray(values, dtype=np.float64), pf, owner)


__all__ = ["PV", "PV_FIELDS", "PV_OWNERS", "PV_PROFILES", "parse_pv"]
