"""What happened to each car, and how far past a limit each violation went: the EV env's per-car ledger, its
metrics, and the rows of ``cars.csv``, ``feeder.csv`` and ``violations.csv``.

Per car (``cars.csv``, one row per car that arrived within the episode):

* ``delivered_kwh`` = sum over its steps of ``p dt`` (what its charger gave it), ``shortfall_kwh`` =
  ``max(requested - delivered, 0)``; ``satisfied`` = ``shortfall <= SATISFIED_TOL_KWH`` (0.01 kWh);
* ``revenue`` = sum over its steps of ``p dt (selling price of its charger - tariff of the step)`` (the cars'
  revenues add up to the episode's ``revenue``), in the station's ``currency``;
* ``plug_in`` = the start of the step it was plugged in, or its arrival if later (a step is the simulator's
  time resolution); ``waiting_min`` = ``plug_in - arrival`` in minutes (0: plugged in during the step it
  arrived; empty for a car never plugged in);
* ``outcome``: ``full`` (left satisfied), ``departed short`` (left at its departure without its energy),
  ``plugged in at the end`` (still charging when the episode ended), ``gave up waiting`` (waited
  ``max_wait_minutes`` unplugged), ``departed while waiting``, ``waiting at the end``, ``turned away (queue
  full)``.

Clock times: step ``t`` starts at ``t x step_minutes`` after the station's day start, 00:00 (the hour 0 of
its hourly profiles), written ``HH:MM`` with hours past 24 for the next day (``25:30``, as GTFS does).

Metrics (:func:`car_metrics`): ``success_rate`` = cars satisfied / arrivals (before issue 20 it counted the
cars that *started* charging; that is now ``started_rate``), ``unsatisfied_cars`` = arrivals - satisfied,
``energy_unmet_kwh`` = sum of the shortfalls.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from cps_lirl.domains.evgrid.battery import BATTERY_EXCESS_UNITS
from cps_lirl.domains.evgrid.grid import REL_TOL, SAFETY_PU
from cps_lirl.domains.evgrid.spec import EXCESS_UNITS, charger_power_limits
from cps_lirl.domains.evgrid.station import apply_station_opts, resolve_station
from cps_lirl.errors import ConfigError

#: a car short of its request by at most this much [kWh] counts as satisfied
SATISFIED_TOL_KWH = 0.01
#: the currency of a station file without a ``currency`` field (top level, or ``tariff.currency``)
DEFAULT_CURRENCY = "EUR"


def currency_of(raw: dict[str, Any], where: str = "station") -> str:
    """The station file's currency: its top-level ``currency``, else ``tariff.currency``, else
    :data:`DEFAULT_CURRENCY`; a non-string or empty value is a one-line error."""
    tariff = raw.get("tariff") if isinstance(raw.get("tariff"), dict) else {}
    key, value = ("currency", raw["currency"]) if "currency" in raw else ("tariff.currency", tariff.get("currency"))
    if value is None:
        return DEFAULT_CURRENCY
    if not isinstance(value, str) or not value.strip():
        raise ConfigError(where, key, f"is {value!r}", "a currency name such as EUR")
    return value.strip()


def clock(minutes: float) -> str:
    """``HH:MM`` from the day start (00:00); hours past 24 for the next day."""
    m = int(math.floor(minutes + 1e-9))
    return f"{m // 60:02d}:{m % 60:02d}"


@dataclass
class CarLedger:
    """Per car of the day: plug-in step and charger (-1: none), energy delivered, revenue, turned away."""

    plug_step: np.ndarray
    charger: np.ndarray
    kwh: np.ndarray
    revenue: np.ndarray
    balked: np.ndarray

    @classmethod
    def new(cls, n_cars: int) -> "CarLedger":
        return cls(np.full(n_cars, -1, dtype=np.int64), np.full(n_cars, -1, dtype=np.int64), np.zeros(n_cars),
                   np.zeros(n_cars), np.zeros(n_cars, dtype=bool))

    def plug(self, car: int, charger: int, t: int) -> None:
        self.plug_step[car] = t
        self.charger[car] = charger

    def deliver(self, car_at: np.ndarray, p: np.ndarray, dt_h: float, sell: np.ndarray, tariff: float) -> None:
        """One step of ``p`` [kW per charger] to the cars plugged in (``car_at``)."""
        has = car_at >= 0
        c = car_at[has]
        e = p[has] * dt_h
        self.kwh[c] += e
        self.revenue[c] += e * (sell[has] - tariff)


class CarRow(NamedTuple):
    """One row of ``cars.csv`` (see the module docstring)."""

    session_id: str
    arrival_min: float
    departure_min: float
    requested_kwh: float
    delivered_kwh: float
    shortfall_kwh: float
    satisfied: bool
    charger: str
    plug_in_min: float  # nan: never plugged in
    waiting_min: float  # nan: never plugged in
    revenue: float
    outcome: str
    pinned_to: str = ""  # the charger a pinned car may take (pin=True), empty: any


def car_rows(ledger: CarLedger, state: Any, sessions: Any, charger_ids: list[str], step_minutes: float,
             max_wait_steps: int, horizon: int) -> list[CarRow]:
    """The rows of the cars that arrived before the episode's last step (``state.t``, at most ``horizon``)."""
    end = min(state.t, horizon)
    rows = []
    for c in np.flatnonzero(state.arrival < end):
        req, got = float(state.energy_req[c]), float(ledger.kwh[c])
        short = max(req - got, 0.0)
        plugged = ledger.plug_step[c] >= 0
        if ledger.balked[c]:
            outcome = "turned away (queue full)"
        elif plugged:
            outcome = ("plugged in at the end" if np.any(state.car_at == c) else
                       "full" if short <= SATISFIED_TOL_KWH else "departed short")
        elif state.waiting[c]:
            outcome = "waiting at the end"
        else:
            outcome = ("departed while waiting" if state.departure[c] <= state.arrival[c] + max_wait_steps
                       else "gave up waiting")
        plug_min = max(ledger.plug_step[c] * step_minutes, float(sessions.arrival_min[c])) if plugged else math.nan
        wait = plug_min - float(sessions.arrival_min[c]) if plugged else math.nan
        pin = int(sessions.pinned[c]) if len(sessions.pinned) else -1
        rows.append(CarRow(sessions.ids[c], float(sessions.arrival_min[c]), float(sessions.departure_min[c]), req, got,
                           short, short <= SATISFIED_TOL_KWH, charger_ids[ledger.charger[c]] if plugged else "",
                           float(plug_min), float(wait), float(ledger.revenue[c]), outcome,
                           charger_ids[pin] if pin >= 0 else ""))
    return rows


def car_metrics(rows: list[CarRow], arrivals: int, started: int) -> dict[str, float]:
    """``success_rate`` (satisfied / arrivals), ``started_rate`` (plugged in / arrivals), ``satisfied_cars``,
    ``unsatisfied_cars``, ``energy_unmet_kwh``, ``mean_waiting_min`` (over the cars plugged in)."""
    sat = sum(r.satisfied for r in rows)
    waits = [r.waiting_min for r in rows if not math.isnan(r.waiting_min)]
    return {
        "success_rate": sat / arrivals if arrivals else 1.0,
        "started_rate": started / arrivals if arrivals else 1.0,
        "satisfied_cars": float(sat), "unsatisfied_cars": float(arrivals - sat),
        "energy_unmet_kwh": float(sum(r.shortfall_kwh for r in rows)),
        "mean_waiting_min": float(np.mean(waits)) if waits else 0.0,
    }


CAR_COLUMNS = ("session_id", "arrival", "arrival_min", "departure", "departure_min", "requested_kwh", "delivered_kwh",
               "shortfall_kwh", "satisfied", "charger", "plug_in", "waiting_min", "revenue", "currency", "outcome")


def _opt(v: float, fmt: str) -> str:
    return "" if math.isnan(v) else format(v, fmt)


def cars_csv(rows: list[CarRow], currency: str, pinned: bool = False) -> str:
    """``cars.csv``; with ``pinned`` (the env's ``pin``) a last column ``pinned_to``: the charger a pinned car may
    take (also where it waited for it and never got it), empty for a car that may take any."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CAR_COLUMNS + (("pinned_to",) if pinned else ()))
    for r in rows:
        plug_in = "" if math.isnan(r.plug_in_min) else clock(r.plug_in_min)
        w.writerow((r.session_id, clock(r.arrival_min), f"{r.arrival_min:.3f}", clock(r.departure_min),
                    f"{r.departure_min:.3f}", f"{r.requested_kwh:.6f}", f"{r.delivered_kwh:.6f}",
                    f"{r.shortfall_kwh:.6f}", "yes" if r.satisfied else "no", r.charger, plug_in,
                    _opt(r.waiting_min, ".3f"), f"{r.revenue:.6f}", currency, r.outcome)
                   + ((r.pinned_to,) if pinned else ()))
    return buf.getvalue()


# -- the feeder, step by step ----------------------------------------------------------------------------
class FeederRow(NamedTuple):
    step: int
    kw: float
    kvar: float
    kva: float
    v_min: float
    v_min_bus: int
    v_max: float
    v_max_bus: int
    line_loading: float
    line: int  # child bus of the most loaded cable (-1: none)


def feeder_row(t: int, chk: Any, transformer_branch: int) -> FeederRow:
    """One step of the exact flow (a :class:`~cps_lirl.domains.evgrid.grid.GridCheck`) as a ``feeder.csv`` row."""
    vm = np.asarray(chk.flow.v_mag)[1:]
    lo, hi = int(np.argmin(vm)) + 1, int(np.argmax(vm)) + 1
    ll = np.array(chk.line_loading, dtype=np.float64)
    ll[transformer_branch] = np.nan
    fin = np.isfinite(ll)
    line = int(np.flatnonzero(fin)[np.argmax(ll[fin])]) if fin.any() else -1
    return FeederRow(int(t), chk.transformer_kw, chk.transformer_kvar, chk.transformer_kva, float(vm[lo - 1]), lo,
                     float(vm[hi - 1]), hi, float(ll[line]) if line >= 0 else 0.0, line)


FEEDER_COLUMNS = ("step", "time", "minute", "transformer_kw", "transformer_kvar", "transformer_kva",
                  "transformer_kva_limit", "min_voltage_pu", "min_voltage_bus", "max_voltage_pu", "max_voltage_bus",
                  "voltage_low_pu", "voltage_high_pu", "max_line_loading", "max_line_loading_line")


def line_name(bus_names: list[str], parent: Any, child: int) -> str:
    return f"{bus_names[int(parent[child])]}-{bus_names[child]}" if child >= 0 else ""


#: the columns ``feeder.csv`` adds after :data:`FEEDER_COLUMNS` for a station with a battery: its executed power
#: (kW, + charging) and its state of charge at the end of the step
BATTERY_FEEDER_COLUMNS = ("battery_kw", "battery_soc")


def feeder_csv(rows: list[FeederRow], step_minutes: float, kva: float, v_band: tuple[float, float],
               bus_names: list[str], parent: Any, battery: dict[int, tuple[float, float]] | None = None) -> str:
    """``feeder.csv``; with ``battery`` (step -> (kW, soc after), :class:`~.battery.BatteryLedger`) also
    :data:`BATTERY_FEEDER_COLUMNS`."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(FEEDER_COLUMNS + (BATTERY_FEEDER_COLUMNS if battery is not None else ()))
    for r in rows:
        m = r.step * step_minutes
        row = (r.step, clock(m), f"{m:g}", f"{r.kw:.6f}", f"{r.kvar:.6f}", f"{r.kva:.6f}", f"{kva:g}",
               f"{r.v_min:.8f}", bus_names[r.v_min_bus], f"{r.v_max:.8f}", bus_names[r.v_max_bus],
               f"{v_band[0]:g}", f"{v_band[1]:g}", f"{r.line_loading:.8f}", line_name(bus_names, parent, r.line))
        if battery is not None:
            pb, soc = battery.get(r.step, (0.0, math.nan))
            row += (f"{pb:.6f}", _opt(soc, ".8f"))
        w.writerow(row)
    return buf.getvalue()


def battery_charger_row(ledger: Any) -> str:
    """The ``battery`` row appended to ``revenue_by_charger.csv`` (its columns): ``energy_kwh`` the grid-side energy
    it took less what it gave back, ``energy_cost`` minus its savings, ``revenue`` and ``net_revenue`` its savings
    (so the ``net_revenue`` column still sums to the episode's)."""
    e, sv = ledger.kwh_in - ledger.kwh_out, ledger.savings
    return f"battery,{e:.6f},{0.0:.6f},{-sv:.6f},{sv:.6f},{0.0:.6f},{sv:.6f}\n"


def station_limits(st: Any, currency: str) -> dict[str, Any]:
    """Every limit the projection and the checker use (``limits.json``) of station ``st``, with the chargers' power
    limits and why a charger's falls short of its rating (:func:`~cps_lirl.domains.evgrid.spec.charger_power_limits`),
    and the battery's where the station has one."""
    cl = charger_power_limits(st.grid, [c.id for c in st.chargers])
    return {
        "transformer_kva": st.transformer_kva,
        "voltage_pu": list(st.v_band),
        "slack_voltage_pu": st.v0,
        "chargers": [{"id": c.id, "bus": c.bus, "kind": c.kind, "max_current_a": c.max_current_a,
                      "max_power_kw": c.max_power_kw, "power_factor": c.power_factor,
                      "power_limit_kw": lim.limit_kw, "power_at_max_current_kw": {
                          "slack_voltage": lim.kw_at_slack, "band_low_voltage": lim.kw_at_band_low},
                      "voltage_for_max_power_pu": lim.v_needed_pu, "max_power_reachable": lim.reachable,
                      "available": c.available, "power_limit_note": lim.note}
                     for c, lim in zip(st.chargers, cl)],
        "lines": [{"from": ln["from"], "to": ln["to"], "ampacity_a": ln["ampacity_a"]} for ln in st.lines],
        "nominal_voltage_kv": st.feeder.v_base_kv,
        "cars": {"max_power_kw": "each car's own (sessions.csv max_power_kw)",
                 "energy_kwh": "each car's request (sessions.csv energy_kwh)",
                 "satisfied_tolerance_kwh": SATISFIED_TOL_KWH},
        "queue_size": st.queue_size,
        "max_wait_minutes": st.max_wait_steps * st.step_minutes,
        "step_minutes": st.step_minutes,
        "checker_relative_tolerance": REL_TOL,
        "projection_row_safety_pu": SAFETY_PU,
        "currency": currency,
        **({"battery": {"bus": st.battery.bus, "power_kw": st.battery.power_kw,
                        "energy_kwh": st.battery.energy_kwh, "soc_min": st.battery.soc_min,
                        "soc_max": st.battery.soc_max, "soc_initial": st.battery.soc_initial,
                        "efficiency_round_trip": st.battery.efficiency, "efficiency_one_way": st.battery.eta,
                        "power_factor": st.battery.power_factor}} if st.battery is not None else {}),
        "notes": ("limits checked on the nonlinear backward/forward sweep; the projection uses LinDistFlow rows "
                  "with margins from a bound on the dropped loss terms (cps_lirl/domains/evgrid/grid.py); "
                  "power_limit_kw = min(max_power_kw, sqrt(3) V_nom v_low max_current_a power_factor), the "
                  "checker allows max_current_a at the exact bus voltage (power_limit_note says where a "
                  "charger cannot reach max_power_kw, and why)"),
    }




# -- violation sizes -------------------------------------------------------------------------------------
class ViolationRow(NamedTuple):
    step: int
    kind: str
    count: int
    excess: float  # nan for a discrete constraint (a count only)
    unit: str
    where: str


VIOLATION_COLUMNS = ("step", "time", "kind", "count", "max_excess", "unit", "where")


def violations_csv(rows: list[ViolationRow], step_minutes: float) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(VIOLATION_COLUMNS)
    for r in rows:
        w.writerow((r.step, clock(r.step * step_minutes), r.kind, r.count, _opt(r.excess, ".6f"), r.unit, r.where))
    return buf.getvalue()


def excess_metrics(rows: list[ViolationRow], units: dict[str, str]) -> dict[str, float]:
    """``max_excess/<constraint>_<unit>``: the largest excess over the episode of each sized constraint (0: none)."""
    out = {}
    for name, unit in units.items():
        ex = [r.excess for r in rows if r.kind == name and not math.isnan(r.excess)]
        out[f"max_excess/{name}_{unit.lower()}"] = float(max(ex)) if ex else 0.0
    return out


# -- the printed summary -----------------------------------------------------------------------------------
def station_summary(scenario: Any, station_opt: Any = None) -> dict[str, Any]:
    """What the evaluation summary says about the station besides the metrics: its ``currency`` and
    ``charger_limits``, one line per group of chargers whose power limit falls short of their rating (why, with
    the numbers: :func:`~cps_lirl.domains.evgrid.spec.charger_power_limits`)."""
    st = apply_station_opts(resolve_station(scenario), station_opt)
    groups: dict[str, list[str]] = {}
    for c, lim in zip(st.chargers, charger_power_limits(st.grid)):
        if lim.note:
            groups.setdefault(lim.note, []).append(c.id)
    return {"currency": currency_of(st.raw, st.name),
            "charger_limits": [f"{', '.join(ids)}: {note}" for note, ids in groups.items()]}


def summary_lines(mean: dict[str, float], station: dict[str, Any]) -> list[str]:
    """The EV lines of the printed evaluation summary (means over the episodes): cars satisfied and short, energy
    delivered and unmet, revenue with its currency, fees, demand charge and net revenue, the battery's energy and
    savings, violations with their largest excess, charger limits."""
    g = mean.get
    out = [f"cars: {g('satisfied_cars', 0):.4g} of {g('arrivals', 0):.4g} got their energy (success_rate "
           f"{g('success_rate', 0):.3f}, within {SATISFIED_TOL_KWH:g} kWh), {g('unsatisfied_cars', 0):.4g} "
           f"unsatisfied, started_rate {g('started_rate', 0):.3f}; energy delivered {g('energy_delivered_kwh', 0):.1f} kWh, unmet "
           f"{g('energy_unmet_kwh', 0):.1f} kWh; revenue {g('revenue', 0):.2f} {station['currency']}"]
    if g("fees", 0.0) or g("demand_charge", 0.0):  # a station with charges (tariff.py)
        out.append(f"tariff: fees {g('fees', 0):.2f}, demand charge {g('demand_charge', 0):.2f} (peak import "
                   f"{g('peak_import_kw', 0):.1f} kW), net revenue {g('net_revenue', 0):.2f} {station['currency']}")
    if "battery_soc_end" in mean:  # a station with a battery (battery.py)
        out.append(f"battery: charged {g('battery_kwh_in', 0):.1f} kWh, discharged {g('battery_kwh_out', 0):.1f} kWh "
                   f"(grid side), state of charge at the end {g('battery_soc_end', 0):.3f}, saved "
                   f"{g('battery_savings', 0):.2f} {station['currency']} (in the revenue)")
    sized = []
    for name, unit in {**EXCESS_UNITS, **BATTERY_EXCESS_UNITS}.items():
        n = g(f"violations/{name}", 0.0)
        if n:
            sized.append(f"{name} {n:.4g} (largest {g(f'max_excess/{name}_{unit.lower()}', 0.0):.4g} {unit} over)")
    others = [f"{k.split('/', 1)[1]} {v:.4g}" for k, v in mean.items() if k.startswith("violations/") and v
              and k.split("/", 1)[1] not in EXCESS_UNITS and k.split("/", 1)[1] not in BATTERY_EXCESS_UNITS]
    if sized or others:
        out.append("violations: " + ", ".join(sized + others))
    out += [f"charger power limit: {line}" for line in station["charger_limits"]]
    return out


__all__ = ["BATTERY_FEEDER_COLUMNS", "CAR_COLUMNS", "DEFAULT_CURRENCY", "FEEDER_COLUMNS", "SATISFIED_TOL_KWH",
           "VIOLATION_COLUMNS", "CarLedger", "CarRow", "FeederRow", "ViolationRow", "battery_charger_row", "car_metrics",
           "car_rows", "cars_csv", "clock", "currency_of", "excess_metrics", "feeder_csv", "feeder_row", "line_name",
           "station_limits", "station_summary", "summary_lines", "violations_csv"]
