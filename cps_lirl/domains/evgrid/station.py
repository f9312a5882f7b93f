"""The station file: chargers, fleet classes, tariff, the grid it sits on (validated field by field, one-line
errors naming the field). The day's sessions (sampled from the fleet classes, or read from a CSV or an ACN-Data
export) are :mod:`cps_lirl.domains.evgrid.sessions`; its names are importable from here as before."""

from __future__ import annotations

import copy
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cps_lirl.domains.evgrid.battery import BATTERY_FIELDS, Battery, parse_battery
from cps_lirl.domains.evgrid.der import PV, PV_FIELDS, parse_pv
from cps_lirl.domains.evgrid.feeder import Feeder
from cps_lirl.domains.evgrid.grid import ChargerData, GridModel
from cps_lirl.domains.evgrid.sessions import SESSION_COLUMNS, Sessions, read_sessions, sample_sessions
from cps_lirl.domains.evgrid.tariff import TARIFF_FIELDS, Charges, parse_charges
from cps_lirl.errors import ConfigError
from cps_lirl.errors import check_number as _num
from cps_lirl.io import read_json_file
from cps_lirl.paths import scenario_file

SLACK_BUS = "grid"
KINDS = ("AC", "DC")
EMPTY_CAR_KWH = 1e-6  # a car with less than this still to go has finished


# ------------------------------------------------------------------------------------------------
# station file
# ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Charger:
    id: str
    bus: str
    kind: str
    connectors: tuple[str, ...]
    max_power_kw: float
    max_current_a: float
    power_factor: float
    available: bool = True


@dataclass(frozen=True)
class FleetClass:
    name: str
    share: float
    connector: str
    max_power_kw: tuple[float, ...]
    energy_kwh: tuple[float, float]
    dwell_hours: tuple[float, float]


@dataclass
class Station:
    """A parsed, validated station file (see the module docstring for the format)."""

    name: str
    step_minutes: float
    steps: int
    bus_names: list[str]
    feeder: Feeder
    transformer_kva: float
    transformer_bus: int
    v0: float
    v_band: tuple[float, float]
    chargers: list[Charger]
    base_p_kw: np.ndarray  # (steps, B)
    base_q_kvar: np.ndarray  # (steps, B)
    tariff: np.ndarray  # (steps,)
    sell_price: np.ndarray  # (R,)
    connector_types: list[str]
    eligible: np.ndarray  # (n_types, R)
    rate_per_hour: np.ndarray  # (24,)
    max_wait_steps: int
    queue_size: int
    fleet: list[FleetClass]
    grid: GridModel
    lines: list[dict[str, Any]]
    path: Path | None = None
    raw: dict[str, Any] = field(default_factory=dict)
    charges: Charges = field(default_factory=Charges)  # demand charge, session and idle fees (tariff.py)
    leave_when_full: bool = True  # arrivals.leave_when_full: a full car unplugs at the end of its step
    pv: PV | None = None  # the pv block (der.py); base_p_kw / base_q_kvar are net of its output
    battery: Battery | None = None  # the battery block (battery.py); its power is the grid's last column

    @property
    def n_chargers(self) -> int:
        return len(self.chargers)

    @property
    def dt_h(self) -> float:
        return self.step_minutes / 60.0


def _int(where: str, name: str, value: Any, lo: int, hi: int) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or not (lo <= value <= hi):
        raise ConfigError(where, name, f"is {value!r}", f"an integer in [{lo}, {hi}]")
    return int(value)


def _obj(where: str, name: str, value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ConfigError(where, name, "is missing or not an object")
    return value


def _profile(where: str, name: str, value: Any, steps: int, step_minutes: float, lo: float = 0.0) -> np.ndarray:
    """24 hourly values (or one per step) -> one value per step."""
    if not isinstance(value, list) or len(value) not in (24, steps):
        raise ConfigError(where, name, f"has {len(value) if isinstance(value, list) else 'no'} entries",
                          f"a list of 24 hourly values or {steps} per-step values")
    arr = np.array([_num(where, f"{name}[{i}]", v, lo=lo) for i, v in enumerate(value)])
    if len(arr) == steps:
        return arr
    hours = (np.arange(steps) * step_minutes / 60.0).astype(np.int64) % 24
    return arr[hours]


def parse_station(data: Any, where: str = "station", path: Path | None = None) -> Station:
    """Validate a station dict; raises :class:`ConfigError` naming the first bad field."""
    if not isinstance(data, dict):
        raise ConfigError(where, "<root>", "is not a JSON object")
    for key in ("name", "grid", "chargers", "base_load", "tariff", "selling_price_per_kwh", "connectors", "arrivals"):
        if key not in data:
            raise ConfigError(where, key, "is missing", "see cps_lirl/domains/evgrid/env.py")
    name = str(data["name"])
    tm = data.get("time", {}) or {}
    step_minutes = _num(where, "time.step_minutes", tm.get("step_minutes", 5), lo=0.0, hi=60.0, lo_open=True)
    steps = _int(where, "time.steps", tm.get("steps", 288), 1, 100_000)
    # -- grid --------------------------------------------------------------------------------------
    g = _obj(where, "grid", data["grid"])
    v_kv = _num(where, "grid.voltage_kv", g.get("voltage_kv"), lo=0.0, lo_open=True)
    base_kva = _num(where, "grid.base_kva", g.get("base_kva", 1000.0), lo=0.0, lo_open=True)
    v0 = _num(where, "grid.slack_voltage_pu", g.get("slack_voltage_pu", 1.0), lo=0.5, hi=1.5)
    band = g.get("voltage_band_pu", [0.95, 1.05])
    if not isinstance(band, list) or len(band) != 2:
        raise ConfigError(where, "grid.voltage_band_pu", f"is {band!r}", "[low, high]")
    v_lo = _num(where, "grid.voltage_band_pu[0]", band[0], lo=0.5, hi=1.0)
    v_hi = _num(where, "grid.voltage_band_pu[1]", band[1], lo=1.0, hi=1.5)
    if not (v_lo < v0 <= v_hi):
        raise ConfigError(where, "grid.slack_voltage_pu", f"is {v0:g}", f"a value in ({v_lo:g}, {v_hi:g}]")
    tr = _obj(where, "grid.transformer", g.get("transformer"))
    kva = _num(where, "grid.transformer.kva", tr.get("kva"), lo=0.0, lo_open=True)
    uk = _num(where, "grid.transformer.uk_percent", tr.get("uk_percent"), lo=0.0, hi=50.0, lo_open=True)
    rk = _num(where, "grid.transformer.r_percent", tr.get("r_percent", 0.0), lo=0.0, hi=uk)
    lv_bus = str(tr.get("lv_bus", "lv"))
    z_t = uk / 100.0 * v_kv ** 2 / (kva / 1000.0)
    r_t = rk / 100.0 * v_kv ** 2 / (kva / 1000.0)
    x_t = math.sqrt(max(z_t ** 2 - r_t ** 2, 0.0))
    bus_names = [SLACK_BUS, lv_bus]
    parent_of = {lv_bus: SLACK_BUS}
    r_of, x_of, amp_of = {lv_bus: r_t}, {lv_bus: x_t}, {lv_bus: math.inf}
    lines_raw = g.get("lines", [])
    if not isinstance(lines_raw, list):
        raise ConfigError(where, "grid.lines", "is not a list")
    lines = []
    for i, ln in enumerate(lines_raw):
        w = f"{where}: grid.lines[{i}]"
        ln = _obj(w, "<entry>", ln)
        a, b = str(ln.get("from", "")), str(ln.get("to", ""))
        if a not in parent_of and a != lv_bus:
            raise ConfigError(w, "from", f"is {a!r}, a bus not fed yet (list lines from the transformer outwards)",
                              sorted(parent_of))
        if b in parent_of or b == SLACK_BUS or not b:
            raise ConfigError(w, "to", f"is {b!r}, already fed or reserved (the feeder must be radial)")
        r = _num(w, "r_ohm", ln.get("r_ohm"), lo=0.0)
        x = _num(w, "x_ohm", ln.get("x_ohm"), lo=0.0)
        amp = _num(w, "ampacity_a", ln.get("ampacity_a"), lo=0.0, lo_open=True)
        parent_of[b] = a
        r_of[b], x_of[b], amp_of[b] = r, x, amp
        bus_names.append(b)
        lines.append({"from": a, "to": b, "r_ohm": r, "x_ohm": x, "ampacity_a": amp})
    idx = {n: k for k, n in enumerate(bus_names)}
    parent = [-1] + [idx[parent_of[n]] for n in bus_names[1:]]
    feeder = Feeder(parent, [0.0] + [r_of[n] for n in bus_names[1:]], [0.0] + [x_of[n] for n in bus_names[1:]],
                    [math.inf] + [amp_of[n] for n in bus_names[1:]], v_base_kv=v_kv, s_base_kva=base_kva,
                    names=bus_names)
    # -- connectors and chargers --------------------------------------------------------------------
    conn = _obj(where, "connectors", data["connectors"])
    connector_types = sorted(conn)
    if not connector_types:
        raise ConfigError(where, "connectors", "is empty", "car inlet -> list of charger connectors")
    charger_connectors: set[str] = set()
    for k in connector_types:
        if not isinstance(conn[k], list) or not conn[k]:
            raise ConfigError(where, f"connectors.{k}", "is not a non-empty list of charger connectors")
        charger_connectors.update(str(c) for c in conn[k])
    ch_raw = data["chargers"]
    if not isinstance(ch_raw, list) or not ch_raw:
        raise ConfigError(where, "chargers", "is empty or not a list")
    chargers: list[Charger] = []
    seen: set[str] = set()
    for i, c in enumerate(ch_raw):
        w = f"{where}: chargers[{i}]"
        c = _obj(w, "<entry>", c)
        cid = str(c.get("id", f"C{i}"))
        if cid in seen:
            raise ConfigError(w, "id", f"is {cid!r}, used twice")
        seen.add(cid)
        bus = str(c.get("bus", ""))
        if bus not in idx or bus == SLACK_BUS:
            raise ConfigError(w, "bus", f"is {bus!r}", bus_names[1:])
        kind = str(c.get("kind", ""))
        if kind not in KINDS:
            raise ConfigError(w, "kind", f"is {kind!r}", KINDS)
        cons = c.get("connectors")
        if not isinstance(cons, list) or not cons or any(str(x) not in charger_connectors for x in cons):
            raise ConfigError(w, "connectors", f"is {cons!r}", sorted(charger_connectors))
        chargers.append(Charger(
            cid, bus, kind, tuple(str(x) for x in cons),
            _num(w, "max_power_kw", c.get("max_power_kw"), lo=0.0, lo_open=True),
            _num(w, "max_current_a", c.get("max_current_a"), lo=0.0, lo_open=True),
            _num(w, "power_factor", c.get("power_factor", 1.0), lo=0.5, hi=1.0),
            bool(c.get("available", True)),
        ))
    R = len(chargers)
    eligible = np.zeros((len(connector_types), R), dtype=bool)
    for k, ct in enumerate(connector_types):
        ok = set(str(x) for x in conn[ct])
        for r, ch in enumerate(chargers):
            eligible[k, r] = bool(ok.intersection(ch.connectors))
    # -- base load, tariff, prices ----------------------------------------------------------------------
    bl = _obj(where, "base_load", data["base_load"])
    base_kw = _profile(where, "base_load.kw_by_hour", bl.get("kw_by_hour"), steps, step_minutes)
    base_pf = _num(where, "base_load.power_factor", bl.get("power_factor", 1.0), lo=0.3, hi=1.0)
    share = _obj(where, "base_load.bus_share", bl.get("bus_share", {lv_bus: 1.0}))
    B = len(bus_names)
    share_vec = np.zeros(B)
    for bname, sv in share.items():
        if bname not in idx or bname == SLACK_BUS:
            raise ConfigError(where, f"base_load.bus_share.{bname}", "names an unknown bus", bus_names[1:])
        share_vec[idx[bname]] = _num(where, f"base_load.bus_share.{bname}", sv, lo=0.0)
    if not math.isclose(float(share_vec.sum()), 1.0, rel_tol=1e-6):
        raise ConfigError(where, "base_load.bus_share", f"sums to {share_vec.sum():g}", "shares summing to 1")
    base_p = base_kw[:, None] * share_vec[None, :]
    base_q = base_p * math.tan(math.acos(base_pf))
    pv = parse_pv(where, data.get("pv"), bus_names, steps, step_minutes)
    if pv is not None:  # a negative load at its bus (der.py)
        base_p[:, idx[pv.bus]] -= pv.power_kw
        base_q[:, idx[pv.bus]] += pv.q_kvar
    tf = _obj(where, "tariff", data["tariff"])
    tariff = _profile(where, "tariff.price_per_kwh_by_hour", tf.get("price_per_kwh_by_hour"), steps, step_minutes)
    charges = parse_charges(where, tf)
    sp = data["selling_price_per_kwh"]
    if isinstance(sp, dict):
        prices = {}
        for k in KINDS:
            if any(ch.kind == k for ch in chargers):
                if k not in sp:
                    raise ConfigError(where, f"selling_price_per_kwh.{k}", "is missing", "a price per charger kind")
                prices[k] = _num(where, f"selling_price_per_kwh.{k}", sp[k], lo=0.0)
        sell = np.array([prices[ch.kind] for ch in chargers])
    else:
        sell = np.full(R, _num(where, "selling_price_per_kwh", sp, lo=0.0))
    # -- arrivals ---------------------------------------------------------------------------------------
    ar = _obj(where, "arrivals", data["arrivals"])
    rate = _profile(where, "arrivals.rate_per_hour", ar.get("rate_per_hour"), 24, 60.0)
    max_wait_min = _num(where, "arrivals.max_wait_minutes", ar.get("max_wait_minutes", 15), lo=0.0)
    max_wait_steps = max(1, int(round(max_wait_min / step_minutes)))
    queue_size = _int(where, "arrivals.queue_size", ar.get("queue_size", R), 1, 10_000)
    leave_full = ar.get("leave_when_full", True)
    if not isinstance(leave_full, bool):
        raise ConfigError(where, "arrivals.leave_when_full", f"is {leave_full!r}", "true or false")
    fleet = []
    fl_raw = ar.get("fleet", [])
    if not isinstance(fl_raw, list) or not fl_raw:
        raise ConfigError(where, "arrivals.fleet", "is empty or not a list", "a list of vehicle classes")
    for i, fc in enumerate(fl_raw):
        w = f"{where}: arrivals.fleet[{i}]"
        fc = _obj(w, "<entry>", fc)
        cn = str(fc.get("connector", ""))
        if cn not in conn:
            raise ConfigError(w, "connector", f"is {cn!r}", connector_types)
        mp = fc.get("max_power_kw")
        mp = mp if isinstance(mp, list) else [mp]
        mps = tuple(_num(w, f"max_power_kw[{k}]", v, lo=0.0, lo_open=True) for k, v in enumerate(mp))
        def _range(key: str) -> tuple[float, float]:
            v = fc.get(key)
            if not isinstance(v, list) or len(v) != 2:
                raise ConfigError(w, key, f"is {v!r}", "[low, high]")
            lo_ = _num(w, f"{key}[0]", v[0], lo=0.0, lo_open=True)
            hi_ = _num(w, f"{key}[1]", v[1], lo=lo_)
            return lo_, hi_
        fleet.append(FleetClass(str(fc.get("name", f"class{i}")), _num(w, "share", fc.get("share"), lo=0.0),
                                cn, mps, _range("energy_kwh"), _range("dwell_hours")))
    if sum(f.share for f in fleet) <= 0:
        raise ConfigError(where, "arrivals.fleet", "has no class with a positive share")
    # -- the grid model and what it can carry -------------------------------------------------------------
    chd = ChargerData(np.array([idx[c.bus] for c in chargers]), np.array([c.power_factor for c in chargers]),
                      np.array([c.max_power_kw for c in chargers]), np.array([c.max_current_a for c in chargers]))
    battery = parse_battery(where, data.get("battery"), bus_names)
    try:
        grid = GridModel(feeder, chd, idx[lv_bus], kva, v0, (v_lo, v_hi), base_p, base_q,
                         battery_bus=None if battery is None else idx[battery.bus],
                         battery_pf=1.0 if battery is None else battery.power_factor)
    except ValueError as e:  # only a battery's angles can leave the half-plane
        raise ConfigError(where, "battery.power_factor", f"is {battery.power_factor:g}: {e} with the loads and the pv "
                          "block", "1.0, or a factor whose kvar keep every device's angle within a half-plane") from None
    _check_capacity(where, grid, chargers, bus_names, step_minutes, battery)
    if pv is not None:
        _check_overvoltage(where, grid, bus_names, step_minutes)
    return Station(name, step_minutes, steps, bus_names, feeder, kva, idx[lv_bus], v0, (v_lo, v_hi), chargers, base_p,
                   base_q, tariff, sell, connector_types, eligible, rate, max_wait_steps, queue_size, fleet, grid,
                   lines, path, data, charges, leave_full, pv, battery)


def _row_name(grid: GridModel, k: int, bus_names: list[str]) -> str:
    kind = grid.kind[k]
    if kind[0] == "transformer":
        return f"the transformer ({grid.kva:g} kVA)"
    if kind[0] == "line":
        l = kind[1]
        amp = grid.feeder.ampacity_a[l]
        return f"line {bus_names[grid.feeder.parent[l]]}-{bus_names[l]} ({amp:g} A)"
    if kind[0] == "voltage_high":
        return f"the voltage band's top at bus {bus_names[kind[1]]} (<= {grid.v_hi:g} pu, battery discharging)"
    return f"the voltage band at bus {bus_names[kind[1]]} (>= {grid.v_lo:g} pu)"


def _check_capacity(where: str, grid: GridModel, chargers: list[Charger], bus_names: list[str], step_minutes: float,
                    battery: Battery | None = None) -> None:
    """The base load alone must fit everywhere (the margins with every charger, and a battery, at full power); every
    charger alone must reach its limit somewhere in the day."""
    R = len(chargers)
    worst = grid.p_limit_kw.copy() if battery is None else np.append(grid.p_limit_kw, battery.power_kw)
    for t in range(grid.steps):
        b = grid.rhs(t, worst)
        if np.any(b <= 0):
            k = int(np.argmin(b))
            hour = t * step_minutes / 60.0
            net = " (net of the pv block's output)" if np.any(grid.base_p[t] < 0) else ""
            raise ConfigError(where, "base_load", f"at {hour:05.2f} h{net} leaves no room on "
                              f"{_row_name(grid, k, bus_names)} once the linearisation margins for every charger at "
                              "full power are kept")
    for i, ch in enumerate(chargers):
        ub = np.zeros(R)
        ub[i] = grid.p_limit_kw[i]
        best = 0.0
        binding = 0
        for t in range(grid.steps):
            b = grid.rhs(t, ub)
            a = grid.A_full[:, i]
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = np.where(a > 0, b / a, np.inf)
            k = int(np.argmin(ratio))
            cap = float(ratio[k])
            if cap > best:
                best, binding = cap, k
        if best < grid.p_limit_kw[i] * (1 - 1e-9):
            raise ConfigError(f"{where}: chargers[{i}] ({ch.id})", "max_power_kw",
                              f"is {ch.max_power_kw:g} kW but the feeder can never carry more than {best:.1f} kW at "
                              f"bus {ch.bus}, even alone ({_row_name(grid, binding, bus_names)} binds)",
                              f"at most {best:.1f} kW, or a stronger feeder")


def _check_overvoltage(where: str, grid: GridModel, bus_names: list[str], step_minutes: float) -> None:
    """With PV and every charger off, every bus must stay at or below the band's top (charging only lowers it)."""
    for t in range(grid.steps):
        chk = grid.check(t, np.zeros(grid.R))
        if chk.v_max > grid.v_hi:
            j = 1 + int(np.argmax(chk.flow.v_mag[1:]))
            raise ConfigError(where, "pv.kwp", f"raises bus {bus_names[j]} to {chk.v_max:.4f} pu at "
                              f"{t * step_minutes / 60.0:05.2f} h with every charger off",
                              f"a plant that keeps the voltage at most {grid.v_hi:g} pu")


def load_station(path: str | Path) -> Station:
    path = Path(path)
    return parse_station(read_json_file(path, "station"), where=str(path), path=path)


def resolve_station(scenario: str | Path | Station) -> Station:
    if isinstance(scenario, Station):
        return scenario
    p = Path(str(scenario))
    if p.suffix == ".json" and p.exists():
        return load_station(p)
    return load_station(scenario_file(str(scenario)))


# ------------------------------------------------------------------------------------------------
# overrides of the station file's fields (--station-opt KEY=VALUE)
# ------------------------------------------------------------------------------------------------
#: the fields :func:`parse_station` reads, per level of the station file (``[]``: every entry of a list); a level
#: not named here (``connectors``, ``selling_price_per_kwh``, ``base_load.bus_share``) takes any key
STATION_FIELDS: dict[str, tuple[str, ...]] = {
    "": ("name", "description", "time", "grid", "chargers", "base_load", "tariff", "selling_price_per_kwh",
         "connectors", "arrivals", "currency", "pv", "battery"),
    "time": ("step_minutes", "steps"),
    "grid": ("voltage_kv", "base_kva", "slack_voltage_pu", "voltage_band_pu", "transformer", "lines"),
    "grid.transformer": ("kva", "uk_percent", "r_percent", "lv_bus"),
    "grid.lines[]": ("from", "to", "r_ohm", "x_ohm", "ampacity_a", "cable"),
    "chargers[]": ("id", "bus", "kind", "connectors", "max_power_kw", "max_current_a", "power_factor", "available"),
    "base_load": ("kw_by_hour", "power_factor", "bus_share"),
    "pv": PV_FIELDS,
    "battery": BATTERY_FIELDS,
    "tariff": ("price_per_kwh_by_hour", "currency") + TARIFF_FIELDS,
    "arrivals": ("rate_per_hour", "max_wait_minutes", "queue_size", "fleet", "leave_when_full"),
    "arrivals.fleet[]": ("name", "share", "connector", "max_power_kw", "energy_kwh", "dwell_hours"),
}
_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_KEY = re.compile(rf"{_NAME}(\[[^\[\]]+\])*(\.{_NAME}(\[[^\[\]]+\])*)*")
_PART = re.compile(rf"{_NAME}|\[[^\[\]]+\]")


def _key_parts(key: str, where: str) -> list[str | int]:
    """``chargers[2].max_power_kw`` -> ``["chargers", 2, "max_power_kw"]``; ``chargers[AC2]`` -> ``[..., "[AC2", ...]``
    (an id, resolved against the list's entries)."""
    if not _KEY.fullmatch(key):
        raise ConfigError(where, key, "is not a key of the station file",
                          "dotted names with [index] or [id], e.g. transformer.kva, chargers[2].max_power_kw")
    parts: list[str | int] = []
    for tok in _PART.findall(key):
        if tok.startswith("["):
            inner = tok[1:-1].strip()
            parts.append(int(inner) if inner.isdigit() else "[" + inner)
        else:
            parts.append(tok)
    return parts


def _set_field(data: dict[str, Any], key: str, value: Any, where: str) -> None:
    parts = _key_parts(key, where)
    if parts[0] not in STATION_FIELDS[""] and parts[0] in STATION_FIELDS["grid"]:
        parts = ["grid"] + parts  # the grid's fields by their own name: transformer.kva, lines[0].ampacity_a
    node: Any = data
    level, shown = "", ""
    for k, part in enumerate(parts):
        last = k == len(parts) - 1
        if isinstance(part, str) and not part.startswith("["):
            shown = f"{shown}.{part}" if shown else part
            if not isinstance(node, dict):
                raise ConfigError(where, key, f"names a field of {shown.rsplit('.', 1)[0]!r}, which is not an object")
            allowed = STATION_FIELDS.get(level)
            if allowed is not None and part not in allowed and part not in node:
                raise ConfigError(where, key, f"has {part!r}, not a field of {level or 'the station file'}",
                                  sorted(set(allowed) | set(node)))
            if last:
                node[part] = value
                return
            if part not in node:
                node[part] = {}
            node, level = node[part], f"{level}.{part}" if level else part
            continue
        if not isinstance(node, list):
            raise ConfigError(where, key, f"indexes {shown!r}, which is not a list")
        if isinstance(part, str):  # [id]
            ids = [str(e.get("id")) for e in node if isinstance(e, dict)]
            if part[1:] not in ids:
                raise ConfigError(where, key, f"names {part[1:]!r}, not an id in {shown}", ids)
            i = ids.index(part[1:])
        else:
            i = part
        if not 0 <= i < len(node):
            raise ConfigError(where, key, f"indexes entry {i} of {shown}, which has {len(node)}",
                              f"an index in 0..{len(node) - 1}" if node else "no index (the list is empty)")
        shown = f"{shown}[{i}]"
        if last:
            node[i] = value
            return
        node, level = node[i], f"{level}[]"


def _opt_value(text: Any) -> Any:
    if not isinstance(text, str):
        return text
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def apply_station_opts(station: Station, items: Any) -> Station:
    """The station with ``items`` applied: ``KEY=VALUE`` strings (or a dict) naming the station file's fields by
    their dotted keys (``grid.transformer.kva=200``; the grid's own fields also without ``grid.``:
    ``transformer.kva=200``, ``lines[0].ampacity_a=150``; list entries by index or id: ``chargers[2].max_power_kw=22``,
    ``chargers[AC2].available=false``), values read as JSON where they parse (``[0.94, 1.06]``, ``false``) and as
    strings otherwise. The edited file goes through :func:`parse_station` again, so a bad value is the same
    one-line error the file would give; an unknown key names the level's fields. Its ``path`` is None (the
    export writes the edited file)."""
    if not items:
        return station
    if not isinstance(items, (str, list, tuple, dict)):
        raise ConfigError("env", "station_opt", f"is {items!r}",
                          "a list of KEY=VALUE strings, or a KEY -> VALUE object")
    pairs = list(items.items()) if isinstance(items, dict) else []
    if not isinstance(items, dict):
        for it in ([items] if isinstance(items, str) else list(items)):
            key, sep, val = str(it).partition("=")
            if not sep or not key.strip():
                raise ConfigError("--station-opt", str(it), "is not KEY=VALUE", "e.g. transformer.kva=200")
            pairs.append((key.strip(), val.strip()))
    where = f"--station-opt on {station.path or station.name}"
    data = copy.deepcopy(station.raw)
    for key, val in pairs:
        _set_field(data, key, _opt_value(val), where)
    return parse_station(data, where=where, path=None)


__all__ = ["EMPTY_CAR_KWH", "KINDS", "SESSION_COLUMNS", "SLACK_BUS", "STATION_FIELDS", "Charger", "FleetClass",
           "Sessions", "Station", "apply_station_opts", "load_station", "parse_station", "read_sessions",
           "resolve_station", "sample_sessions"]
