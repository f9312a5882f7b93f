"""A stationary battery at the station: the optional ``battery`` block of the station file, its state of charge,
the bounds that state allows on its power this step, and the money it moves.

``battery``: ``{"bus": "lv", "power_kw": 50, "energy_kwh": 100, "soc_initial": 0.5, "soc_min": 0.1,
"soc_max": 0.9, "efficiency": 0.95, "power_factor": 1.0}`` (``bus``, ``power_kw`` and ``energy_kwh`` required).

Its power ``p_b`` [kW, grid side] is positive when it charges and negative when it discharges; it is one more
variable of the continuous block the projection solves with the cars' powers, at its bus, in the same
transformer, cable and voltage rows (:mod:`~cps_lirl.domains.evgrid.grid`). Its inverter holds ``power_factor``
(constant cos phi: ``q_b = tan(acos(pf)) p_b``, drawn while charging, delivered while discharging).

Efficiency: ``efficiency`` is the **round trip**, split equally each way, ``eta = sqrt(efficiency)``. Over a step
of ``dt`` hours the stored energy ``E`` [kWh] becomes

    ``E + eta p_b dt``   (charging, ``p_b >= 0``: the battery keeps ``eta`` of what it draws),
    ``E + p_b dt / eta`` (discharging, ``p_b < 0``: it spends ``1 / eta`` of what it delivers),

so 10 kW for one 5-minute step at ``eta = 0.95`` (``efficiency = 0.9025``) stores 0.7917 kWh. The state of
charge is ``soc = E / energy_kwh``, kept in ``[soc_min, soc_max]``: this step's bounds on ``p_b`` are

    ``ub = min(P, (E_max - E) / (eta dt))``, ``lb = -min(P, (E - E_min) eta / dt)``, with ``0`` in ``[lb, ub]``,

``P = power_kw``, ``E_min = soc_min energy_kwh``, ``E_max = soc_max energy_kwh``. The checker counts
``battery_power`` (``|p_b| > P``, size in kW) and ``battery_soc`` (the simulated ``E`` after the step outside
``[E_min, E_max]``, size in kWh) on the executed power.

Money: the station buys at the step's tariff what its chargers and the battery draw together, net of a
station-owned PV plant's output (``pv.owner = station``, :mod:`~cps_lirl.domains.evgrid.der`; 0 otherwise), and a
discharge offsets that purchase, never beyond it (an export earns nothing). With ``D = sum p_chargers - pv_station``
(what the station would buy without the battery, where positive):
``energy_cost = tariff dt max(D + p_b, 0)``, and the battery's saving in the step is
``tariff dt (max(D, 0) - max(D + p_b, 0))`` (negative while it charges from the grid, 0 while it charges from a
PV surplus). Its sum over the day is ``battery_savings``, so ``revenue`` = the cars' revenues (``cars.csv``) +
``battery_savings``. The demand charge sees the battery through the transformer's import (the exact flow includes
it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cps_lirl.domains.evgrid.der import block_bus
from cps_lirl.errors import ConfigError, check_number

BATTERY_FIELDS = ("bus", "power_kw", "energy_kwh", "soc_initial", "soc_min", "soc_max", "efficiency", "power_factor")
#: the checker's battery constraints and the unit of their size (beside ``spec.EXCESS_UNITS``)
BATTERY_EXCESS_UNITS = {"battery_power": "kW", "battery_soc": "kWh"}


@dataclass(frozen=True)
class Battery:
    """A stationary battery (the station file's ``battery`` block)."""

    bus: str
    """the bus it is connected to (not the slack)"""
    power_kw: float
    """largest charging and discharging power, grid side [kW]"""
    energy_kwh: float
    """usable capacity [kWh] (``soc`` 1)"""
    soc_initial: float = 0.5
    """state of charge at the start of every episode (in ``[soc_min, soc_max]``)"""
    soc_min: float = 0.1
    """lowest state of charge allowed"""
    soc_max: float = 0.9
    """highest state of charge allowed"""
    efficiency: float = 0.95
    """round-trip efficiency; each way ``sqrt(efficiency)``"""
    power_factor: float = 1.0
    """cos phi of its inverter (constant: kvar follow the sign of the power)"""

    @property
    def eta(self) -> float:
        """One-way efficiency ``sqrt(efficiency)``."""
        return math.sqrt(self.efficiency)

    @property
    def e_min(self) -> float:
        return self.soc_min * self.energy_kwh

    @property
    def e_max(self) -> float:
        return self.soc_max * self.energy_kwh

    @property
    def e_initial(self) -> float:
        return self.soc_initial * self.energy_kwh

    def bounds(self, e_kwh: float, dt_h: float) -> tuple[float, float]:
        """``(lb, ub)`` of ``p_b`` [kW] this step at stored energy ``e_kwh`` (the module docstring); ``lb <= 0 <= ub``."""
        eta = self.eta
        ub = min(self.power_kw, (self.e_max - e_kwh) / (eta * dt_h))
        lb = -min(self.power_kw, (e_kwh - self.e_min) * eta / dt_h)
        return min(lb, 0.0), max(ub, 0.0)

    def energy_after(self, e_kwh: float, p_kw: float, dt_h: float) -> float:
        """Stored energy [kWh] after ``p_kw`` for ``dt_h`` hours (the module docstring's efficiency rule)."""
        return e_kwh + (self.eta * p_kw if p_kw >= 0.0 else p_kw / self.eta) * dt_h


def parse_battery(where: str, raw: Any, buses: list[str]) -> Battery | None:
    """The ``battery`` block (``None`` when absent), each field checked with a one-line :class:`ConfigError`."""
    if raw is None:
        return None
    bus = block_bus(where, "battery", raw, BATTERY_FIELDS, "bus, power_kw, energy_kwh", buses)
    power = check_number(where, "battery.power_kw", raw.get("power_kw"), lo=0.0, lo_open=True)
    energy = check_number(where, "battery.energy_kwh", raw.get("energy_kwh"), lo=0.0, lo_open=True)
    soc_min = check_number(where, "battery.soc_min", raw.get("soc_min", 0.1), lo=0.0, hi=1.0)
    soc_max = check_number(where, "battery.soc_max", raw.get("soc_max", 0.9), lo=soc_min, hi=1.0, lo_open=True)
    soc0 = check_number(where, "battery.soc_initial", raw.get("soc_initial", 0.5), lo=soc_min, hi=soc_max)
    eff = check_number(where, "battery.efficiency", raw.get("efficiency", 0.95), lo=0.0, hi=1.0, lo_open=True)
    pf = check_number(where, "battery.power_factor", raw.get("power_factor", 1.0), lo=0.5, hi=1.0)
    return Battery(bus, power, energy, soc0, soc_min, soc_max, eff, pf)


@dataclass
class BatteryLedger:
    """One episode of the battery: its stored energy, energy in and out (grid side), the money it saved, and
    one record per executed step ``(step, p_kw, soc after)`` for ``feeder.csv``."""

    battery: Battery
    e_kwh: float
    kwh_in: float = 0.0
    kwh_out: float = 0.0
    savings: float = 0.0
    records: dict[int, tuple[float, float]] | None = None

    @classmethod
    def new(cls, battery: Battery) -> "BatteryLedger":
        return cls(battery, battery.e_initial, records={})

    def execute(self, t: int, p_kw: float, demand_kw: float, dt_h: float, tariff: float) -> float:
        """Run the battery at ``p_kw`` for one step where the station would buy ``demand_kw`` without it (its
        chargers' power less a station-owned PV output; may be negative); returns what the battery changes in the
        step's energy cost, ``tariff dt (max(D + p_kw, 0) - max(D, 0))`` (minus its saving)."""
        delta = tariff * dt_h * (max(demand_kw + p_kw, 0.0) - max(demand_kw, 0.0))
        self.savings -= delta
        if p_kw >= 0.0:
            self.kwh_in += p_kw * dt_h
        else:
            self.kwh_out -= p_kw * dt_h
        self.e_kwh = self.battery.energy_after(self.e_kwh, p_kw, dt_h)
        self.records[int(t)] = (float(p_kw), self.soc)
        return delta

    @property
    def soc(self) -> float:
        return self.e_kwh / self.battery.energy_kwh

    def metrics(self) -> dict[str, float]:
        """``battery_kwh_in`` / ``battery_kwh_out`` (grid side), ``battery_soc_end``, ``battery_savings``."""
        return {"battery_kwh_in": self.kwh_in, "battery_kwh_out": self.kwh_out, "battery_soc_end": self.soc,
                "battery_savings": self.savings}


def hour_of(t: int, step_minutes: float, n_hours: int) -> int:
    """The hour row (from the day start) of step ``t`` in ``revenue_by_hour.csv``."""
    return min(int(t * step_minutes // 60.0), n_hours - 1)


__all__ = ["BATTERY_EXCESS_UNITS", "BATTERY_FIELDS", "Battery", "BatteryLedger", "hour_of", "parse_battery"]
