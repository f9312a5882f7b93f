"""The station's charges beyond the energy margin, and where the money came from: a peak-demand charge, session and
idle fees, revenue by hour and by charger.

Tariff fields of the station file (``tariff`` block; every one defaults to 0, which leaves a station's numbers as
they were):

* ``demand_charge_per_kw`` -- price per kW of the day's peak *active* power imported at the transformer (kW, not
  kVA: the exact flow's ``transformer_kw`` at the slack bus, losses included, ``max(P, 0)``), each value the
  mean over one env step (``time.step_minutes``, the averaging interval). ``demand_charge = price x peak_kw``;
  the peak counts every simulated step of the episode, also those simulated without a decision.
* ``session_fee`` -- charged once per car at the step it is plugged in.
* ``idle_fee_per_h`` -- per hour a car stays plugged in while full (its remaining energy at most
  ``EMPTY_CAR_KWH`` at the start of a step), counted in whole steps. The simulator unplugs a full car at the end
  of the step in which it became full unless ``arrivals.leave_when_full`` is ``false`` (then it stays until its
  departure, blocking the charger, as drivers do in ACN-Data's sessions); with the default there is no idle time.

Energy cost (:func:`charging_price`): a step's charging ``P`` kW (all chargers) costs ``tariff x P x dt``, or, with a
PV plant the station owns (``pv.owner: station``, :mod:`~cps_lirl.domains.evgrid.der`) making ``pv`` kW at that
step, ``tariff x max(0, P - pv) x dt``: the plant covers the station's own charging first, the station buys the
rest, a surplus earns nothing. Every charger's (and car's) kWh of the step is priced at the same
``tariff x max(0, P - pv) / P``, so the per-charger and per-car costs add up to the station's.

Reward (:class:`TariffLedger`): a step's reward is its energy margin plus the fees charged in it minus the
growth of the running demand charge, ``price x (peak after - peak before)``, where "after" includes the steps
simulated without a decision that follow it (and the first step's reward also those before the first decision).
The increments telescope, so an episode's rewards sum to ``net_revenue = revenue + fees - demand_charge``
(to rounding). Metrics: ``demand_charge``, ``peak_import_kw``, ``fees`` (``session_fees`` + ``idle_fees``),
``net_revenue``.

``revenue_by_hour.csv`` (hour from the day start; energy, sales, energy cost, fees, the demand charge's growth
in that hour, net) sums to the episode's totals; ``revenue_by_charger.csv`` (energy, sales, energy cost,
revenue, fees, net per charger) has the demand charge in a last row ``transformer`` (it is the transformer's,
not a charger's), so its ``net_revenue`` column also sums to the episode's ``net_revenue``.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from cps_lirl.errors import ConfigError

#: the tariff block's fields this module reads (besides ``price_per_kwh_by_hour`` and ``currency``)
TARIFF_FIELDS = ("demand_charge_per_kw", "session_fee", "idle_fee_per_h")


@dataclass(frozen=True)
class Charges:
    """The station's charges beyond the energy price (currency units)."""

    demand_charge_per_kw: float = 0.0
    """price per kW of the day's peak active import at the transformer (step-mean kW)"""
    session_fee: float = 0.0
    """per car, at the step it is plugged in"""
    idle_fee_per_h: float = 0.0
    """per hour a car stays plugged in while full (whole steps)"""


def parse_charges(where: str, tariff: dict[str, Any]) -> Charges:
    """The tariff block's charges; each a finite number >= 0 (a one-line :class:`ConfigError` naming the field)."""
    vals = {}
    for name in TARIFF_FIELDS:
        v = tariff.get(name, 0.0)
        try:
            if isinstance(v, bool):
                raise TypeError
            x = float(v)
        except (TypeError, ValueError):
            raise ConfigError(where, f"tariff.{name}", f"is {v!r}, not a number", "a number >= 0") from None
        if not math.isfinite(x) or x < 0:
            raise ConfigError(where, f"tariff.{name}", f"is {x:g}", "a number in [0, inf)")
        vals[name] = x
    return Charges(**vals)


def charging_price(tariff: float, p_kw: np.ndarray, pv_kw: float = 0.0) -> float:
    """The price per kWh of the step's charging ``p_kw`` (kW per charger): the ``tariff``, less the share that the
    station's own PV output ``pv_kw`` covers, ``tariff x max(0, P - pv) / P`` with ``P = sum(p_kw)`` (the tariff
    where ``P`` is 0 or there is no station-owned output)."""
    total = float(np.sum(p_kw))
    if pv_kw <= 0.0 or total <= 0.0:
        return float(tariff)
    return float(tariff) * max(total - float(pv_kw), 0.0) / total


HOUR_COLUMNS = ("hour", "energy_kwh", "sales", "energy_cost", "fees", "demand_charge", "net_revenue")
CHARGER_COLUMNS = ("charger", "energy_kwh", "sales", "energy_cost", "revenue", "fees", "net_revenue")


class TariffLedger:
    """One episode's money by hour and by charger, the running import peak, and what the rewards still owe.

    :meth:`energy` books a step's delivered energy, :meth:`fee` a fee, :meth:`flow` a simulated step's import;
    :meth:`take` returns the fees minus the demand charge's growth booked since its last call (the part of the
    reward beyond the energy margin)."""

    def __init__(self, charges: Charges, n_chargers: int, step_minutes: float, steps: int) -> None:
        self.charges = charges
        self.step_minutes = step_minutes
        n_hours = max(int(math.ceil(steps * step_minutes / 60.0)), 1)
        self.by_hour = np.zeros((n_hours, 5))  # energy, sales, cost, fees, demand
        self.by_charger = np.zeros((n_chargers, 4))  # energy, sales, cost, fees
        self.peak_kw = 0.0
        self.session_fees = 0.0
        self.idle_fees = 0.0
        self._owed = 0.0

    def _hour(self, t: int) -> int:
        return min(int(t * self.step_minutes // 60.0), self.by_hour.shape[0] - 1)

    def energy(self, t: int, p_kw: np.ndarray, dt_h: float, sell: np.ndarray, price: float) -> None:
        e = p_kw * dt_h
        self.by_charger[:, 0] += e
        self.by_charger[:, 1] += e * sell
        self.by_charger[:, 2] += e * price
        h = self._hour(t)
        self.by_hour[h, 0] += float(e.sum())
        self.by_hour[h, 1] += float(np.sum(e * sell))
        self.by_hour[h, 2] += float(e.sum() * price)

    def fee(self, t: int, charger: int, amount: float, idle: bool) -> None:
        if amount == 0.0:
            return
        self.by_charger[charger, 3] += amount
        self.by_hour[self._hour(t), 3] += amount
        if idle:
            self.idle_fees += amount
        else:
            self.session_fees += amount
        self._owed += amount

    def flow(self, t: int, transformer_kw: float) -> None:
        kw = max(float(transformer_kw), 0.0)
        if kw > self.peak_kw:
            grow = self.charges.demand_charge_per_kw * (kw - self.peak_kw)
            self.peak_kw = kw
            self.by_hour[self._hour(t), 4] += grow
            self._owed -= grow

    def take(self) -> float:
        out, self._owed = self._owed, 0.0
        return out

    @property
    def demand_charge(self) -> float:
        return self.charges.demand_charge_per_kw * self.peak_kw

    def metrics(self, revenue: float) -> dict[str, float]:
        fees = self.session_fees + self.idle_fees
        return {"demand_charge": self.demand_charge, "peak_import_kw": self.peak_kw, "session_fees": self.session_fees,
                "idle_fees": self.idle_fees, "fees": fees, "net_revenue": revenue + fees - self.demand_charge}

    def hour_csv(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(HOUR_COLUMNS)
        for h, (e, s, c, f, d) in enumerate(self.by_hour):
            w.writerow((h, f"{e:.6f}", f"{s:.6f}", f"{c:.6f}", f"{f:.6f}", f"{d:.6f}", f"{s - c + f - d:.6f}"))
        return buf.getvalue()

    def charger_csv(self, charger_ids: list[str]) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(CHARGER_COLUMNS)
        for cid, (e, s, c, f) in zip(charger_ids, self.by_charger):
            w.writerow((cid, f"{e:.6f}", f"{s:.6f}", f"{c:.6f}", f"{s - c:.6f}", f"{f:.6f}", f"{s - c + f:.6f}"))
        d = self.demand_charge
        w.writerow(("transformer", f"{0.0:.6f}", f"{0.0:.6f}", f"{0.0:.6f}", f"{0.0:.6f}", f"{0.0:.6f}", f"{-d:.6f}"))
        return buf.getvalue()


__all__ = ["CHARGER_COLUMNS", "HOUR_COLUMNS", "TARIFF_FIELDS", "Charges", "TariffLedger", "charging_price",
           "parse_charges"]
