"""EV charging station on a radial low-voltage feeder: which car gets which charger, and how much power.

Description:
    A day of ``steps`` (288) steps of ``step_minutes`` (5). Cars arrive (a seeded Poisson process with
    a time-of-day rate, or a replayed session log) and join a FIFO queue; each step, waiting cars
    are plugged into compatible free chargers (several at once: a linear assignment) and every
    plugged-in car gets a power set-point. A car leaves when its requested energy is delivered or at
    its departure; a waiting car leaves unserved after ``max_wait_minutes`` (or at its departure).
    The chargers hang on a radial feeder behind one transformer (:mod:`cps_lirl.domains.evgrid.feeder`);
    the limits -- transformer kVA, charger current, cable ampacity, bus voltage band, the car's own
    maximum power and remaining energy -- are declared in :mod:`cps_lirl.domains.evgrid.spec`, enforced by
    the projection (one QP over all set-points, LinDistFlow rows with a certified margin) and
    checked on the *nonlinear* power flow by the independent checker. Steps in which nothing can be
    decided (no car plugged in and no feasible plug-in) are simulated without asking the agent.

Hybrid action (lirl mode):
    latent ``z in [-1, 1]^12``: 7 weights over per-(car, charger) features (a pair is plugged in
    where its score is positive) and 5 weights over per-car features decoded into preliminary
    set-points (see :class:`~cps_lirl.domains.evgrid.spec.EVSpec`); the latent size does not depend on the
    station. ``z`` is a correction to the spec's default latent ``EVSpec.LATENT_PRIOR`` (``z = 0``:
    plug a waiting car into a charger where the pair scores above 0 -- large charger power, acceptance
    delivered, waited long -- and ask every connected car for more than full power, earliest departure
    first; a constant latent fitted on training days, see the spec), added before the projection. A :class:`~cps_lirl.projection.Preference` (baselines) is projected the same way.

Raw mode (``projection="raw"``):
    ``a in [-1, 1]^(Q + R)`` (Q queue slots, R chargers): ``a[q]`` picks the charger of the q-th
    waiting car (``floor((a + 1) / 2 * (R + 1)) - 1``; -1 = keep waiting), ``a[Q + r]`` charger r's
    power as a fraction of its rated power. Executed unprojected: a plug-in onto a busy,
    incompatible or out-of-service charger is rejected (the car keeps waiting); powers are drawn as
    commanded, except that the car itself takes no more than its maximum power and remaining
    energy. Every violation is counted.

Observation (``Dict``, all parts in [0, 1] unless noted):
    ``chargers`` (R, 5): plugged in, remaining energy / energy scale, time to departure / 12 h, the
    car's maximum power / the charger's limit, last set-point / the charger's limit;
    ``queue`` (Q, 4): slot used, energy requested / energy scale, waited / maximum wait, time to
    departure / 12 h; ``queue_compat`` (Q, R): the slot's car may use the charger (and it is free);
    ``time`` (4,) in [-1, 1]: sin and cos of the time of day, tariff / highest tariff, base load /
    transformer rating; ``grid`` (3,) in [0, 2]: last step's transformer loading, minimum voltage
    (``(v - 0.9) / 0.1``), largest cable loading, from the exact flow.

Reward:
    the step's revenue: energy sold times (selling price - tariff), in currency units.

Episode end:
    terminated at the end of the day (``horizon`` steps); there is no truncation.

Metrics (``info["episode_metrics"]``):
    ``revenue``, ``sales``, ``energy_cost``, ``energy_delivered_kwh``, ``energy_requested_kwh``,
    ``energy_fraction`` (delivered / requested by every arriving car), ``avg_power_kw`` (mean station
    power over the day), ``utilisation`` (time-averaged fraction of chargers with a car plugged in),
    ``arrivals``, ``served``, ``success_rate`` (arriving cars that start charging), ``completed``
    (cars that got all they asked), ``violations`` (total count), ``violation_rate`` (fraction of the
    day's steps with at least one violation), ``peak_transformer_loading``, ``min_voltage_pu``,
    ``max_line_loading`` (exact flow), ``return``, ``decisions``.

Arguments:
    scenario: ``evgrid/default``, ``evgrid/large`` or the path of a station file.
    projection: ``"lirl"`` or ``"raw"``.
    qp_backend: ``"osqp"`` or ``"piqp"``.
    horizon: steps per episode (default: the station's, a day).
    sessions: path of a session CSV to replay instead of sampling arrivals (see :func:`read_sessions`).
    arrival_scale: multiplies the arrival rate.

Station file (JSON, ``scenarios/evgrid/*.json``)::

    {"name": "evgrid/default", "time": {"step_minutes": 5, "steps": 288},
     "grid": {"voltage_kv": 0.4, "base_kva": 1000, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
              "transformer": {"kva": 315, "uk_percent": 4.0, "r_percent": 1.1, "lv_bus": "lv"},
              "lines": [{"from": "lv", "to": "dc", "r_ohm": 0.01, "x_ohm": 0.005, "ampacity_a": 400}, ...]},
     "chargers": [{"id": "AC1", "bus": "ac", "kind": "AC", "connectors": ["type2"], "max_power_kw": 22,
                   "max_current_a": 32, "power_factor": 0.99}, ...],
     "base_load": {"kw_by_hour": [24 numbers], "power_factor": 0.95, "bus_share": {"lv": 1.0}},
     "tariff": {"price_per_kwh_by_hour": [24 numbers]},
     "selling_price_per_kwh": {"AC": 0.45, "DC": 0.65},
     "connectors": {"type2": ["type2"], "ccs": ["ccs", "type2"]},      # car inlet -> charger connectors
     "arrivals": {"rate_per_hour": [24 numbers], "max_wait_minutes": 15, "queue_size": 10,
                  "fleet": [{"name": "city", "share": 0.4, "connector": "type2", "max_power_kw": [7.4, 11],
                             "energy_kwh": [8, 25], "dwell_hours": [1, 6]}, ...]}}
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from cps_lirl.errors import ConfigError, UserError
from cps_lirl.domains.evgrid.spec import ChargerData, EVSpec, EVState, GridModel, StationLogic, cars_after, full_power
from cps_lirl.domains.base import ProjectedEnv, ViolationLedger, check_projection_mode, projection_info
from cps_lirl.domains.evgrid.feeder import Feeder
from cps_lirl.logic.spec import HybridAction
from cps_lirl.projection.projector import ProjectionResult, Projector

SLACK_BUS = "grid"
KINDS = ("AC", "DC")
SESSION_COLUMNS = ("arrival", "departure", "energy_kwh", "max_power_kw", "connector")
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

    @property
    def n_chargers(self) -> int:
        return len(self.chargers)

    @property
    def dt_h(self) -> float:
        return self.step_minutes / 60.0


def _num(where: str, name: str, value: Any, lo: float | None = None, hi: float | None = None,
         lo_open: bool = False) -> float:
    try:
        if isinstance(value, bool):
            raise TypeError
        v = float(value)
    except (TypeError, ValueError):
        raise ConfigError(where, name, f"is {value!r}, not a number") from None
    bad = not math.isfinite(v) or (lo is not None and (v <= lo if lo_open else v < lo)) or (hi is not None and v > hi)
    if bad:
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        raise ConfigError(where, name, f"is {v:g}", f"a number in {'(' if lo_open else '['}{lo_s}, {hi_s}]")
    return v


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
    tf = _obj(where, "tariff", data["tariff"])
    tariff = _profile(where, "tariff.price_per_kwh_by_hour", tf.get("price_per_kwh_by_hour"), steps, step_minutes)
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
    grid = GridModel(feeder, chd, idx[lv_bus], kva, v0, (v_lo, v_hi), base_p, base_q)
    _check_capacity(where, grid, chargers, bus_names, step_minutes)
    return Station(name, step_minutes, steps, bus_names, feeder, kva, idx[lv_bus], v0, (v_lo, v_hi), chargers, base_p,
                   base_q, tariff, sell, connector_types, eligible, rate, max_wait_steps, queue_size, fleet, grid,
                   lines, path, data)


def _row_name(grid: GridModel, k: int, bus_names: list[str]) -> str:
    kind = grid.kind[k]
    if kind[0] == "transformer":
        return f"the transformer ({grid.kva:g} kVA)"
    if kind[0] == "line":
        l = kind[1]
        amp = grid.feeder.ampacity_a[l]
        return f"line {bus_names[grid.feeder.parent[l]]}-{bus_names[l]} ({amp:g} A)"
    return f"the voltage band at bus {bus_names[kind[1]]} (>= {grid.v_lo:g} pu)"


def _check_capacity(where: str, grid: GridModel, chargers: list[Charger], bus_names: list[str], step_minutes: float) -> None:
    """The base load alone must fit everywhere; every charger alone must reach its limit somewhere in the day."""
    R = len(chargers)
    worst = grid.p_limit_kw.copy()
    for t in range(grid.steps):
        b = grid.rhs(t, worst)
        if np.any(b <= 0):
            k = int(np.argmin(b))
            hour = t * step_minutes / 60.0
            raise ConfigError(where, "base_load", f"at {hour:05.2f} h leaves no room on {_row_name(grid, k, bus_names)} "
                              "once the linearisation margins for every charger at full power are kept")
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


def load_station(path: str | Path) -> Station:
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise UserError(f"station file {path} not found") from None
    except json.JSONDecodeError as e:
        raise UserError(f"{path}: not valid JSON ({e})") from None
    return parse_station(data, where=str(path), path=path)


def resolve_station(scenario: str | Path | Station) -> Station:
    if isinstance(scenario, Station):
        return scenario
    p = Path(str(scenario))
    if p.suffix == ".json" and p.exists():
        return load_station(p)
    from cps_lirl.paths import scenario_file

    return load_station(scenario_file(str(scenario)))


# ------------------------------------------------------------------------------------------------
# sessions (arrivals)
# ------------------------------------------------------------------------------------------------
@dataclass
class Sessions:
    """The cars of one day, sorted by arrival. Times in minutes from the start of the day."""

    ids: list[str]
    arrival_min: np.ndarray
    departure_min: np.ndarray
    energy_kwh: np.ndarray
    max_power_kw: np.ndarray
    connector: np.ndarray  # index into the station's connector types

    def __len__(self) -> int:
        return len(self.ids)

    def steps(self, step_minutes: float) -> tuple[np.ndarray, np.ndarray]:
        a = np.floor(self.arrival_min / step_minutes).astype(np.int64)
        d = np.maximum(a + 1, np.floor(self.departure_min / step_minutes).astype(np.int64))
        return a, d

    def to_csv(self, connector_types: list[str]) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(("session_id",) + SESSION_COLUMNS)
        for k in range(len(self)):
            w.writerow((self.ids[k], f"{self.arrival_min[k]:.3f}", f"{self.departure_min[k]:.3f}",
                        f"{self.energy_kwh[k]:.6f}", f"{self.max_power_kw[k]:.6f}", connector_types[self.connector[k]]))
        return buf.getvalue()


def sample_sessions(station: Station, rng: np.random.Generator, scale: float = 1.0) -> Sessions:
    """A seeded non-homogeneous Poisson day: per step ``Poisson(rate(hour) * dt)`` arrivals, uniform within the step."""
    sm = station.step_minutes
    hours = (np.arange(station.steps) * sm / 60.0).astype(np.int64) % 24
    lam = station.rate_per_hour[hours] * sm / 60.0 * scale
    counts = rng.poisson(lam)
    n = int(counts.sum())
    t0 = np.repeat(np.arange(station.steps), counts)
    arrival = (t0 + rng.uniform(0.0, 1.0, n)) * sm
    shares = np.array([f.share for f in station.fleet], dtype=np.float64)
    cls = rng.choice(len(station.fleet), size=n, p=shares / shares.sum())
    dep = np.empty(n)
    energy = np.empty(n)
    pmax = np.empty(n)
    conn = np.empty(n, dtype=np.int64)
    ctype = {c: k for k, c in enumerate(station.connector_types)}
    for k in range(n):
        fc = station.fleet[cls[k]]
        pmax[k] = fc.max_power_kw[int(rng.integers(len(fc.max_power_kw)))]
        dwell = rng.uniform(*fc.dwell_hours)
        dep[k] = arrival[k] + dwell * 60.0
        # what the car could take in its dwell at its own maximum (a request it could never get is capped)
        energy[k] = min(rng.uniform(*fc.energy_kwh), 0.9 * pmax[k] * dwell)
        conn[k] = ctype[fc.connector]
    order = np.argsort(arrival, kind="stable")
    return Sessions([f"EV{k:04d}" for k in range(n)], arrival[order], dep[order], energy[order], pmax[order], conn[order])


def _parse_time(value: str, origin: list[datetime | None]) -> float:
    """Minutes from the start of the day: a number of minutes, or an ISO date-time (day of the first row)."""
    v = value.strip()
    try:
        return float(v)
    except ValueError:
        pass
    dt = datetime.fromisoformat(v.replace("Z", "+00:00"))
    if origin[0] is None:
        origin[0] = dt.replace(hour=0, minute=0, second=0, microsecond=0)
    return (dt - origin[0]).total_seconds() / 60.0


def read_sessions(path: str | Path, station: Station) -> Sessions:
    """A session log in ACN-Data style: one row per car.

    Columns: ``arrival``, ``departure`` (minutes from the start of the day, or ISO date-times, the day
    being that of the first row), ``energy_kwh`` (requested), ``max_power_kw``, ``connector`` (one of
    the station's car inlets); optional ``session_id``. Errors name the column or the row.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise UserError(f"session file {path} not found") from None
    reader = csv.DictReader(io.StringIO(text))
    cols = [c.strip() for c in (reader.fieldnames or [])]
    missing = [c for c in SESSION_COLUMNS if c not in cols]
    if missing:
        raise ConfigError(str(path), ",".join(missing), "is missing (column)", ", ".join(SESSION_COLUMNS) + " [, session_id]")
    ids, arr, dep, en, pm, cn = [], [], [], [], [], []
    origin: list[datetime | None] = [None]
    ctype = {c: k for k, c in enumerate(station.connector_types)}
    for i, row in enumerate(reader, start=2):  # row 1 is the header
        row = {k.strip(): (v or "").strip() for k, v in row.items() if k is not None}
        sid = row.get("session_id") or f"row{i}"
        w = f"{path}: row {i} (session {sid})"
        try:
            a = _parse_time(row["arrival"], origin)
            d = _parse_time(row["departure"], origin)
        except ValueError:
            raise ConfigError(w, "arrival/departure", f"is {row['arrival']!r}/{row['departure']!r}",
                              "minutes from the start of the day or ISO date-times") from None
        if not (math.isfinite(a) and math.isfinite(d)) or a < 0:
            raise ConfigError(w, "arrival", f"is {a:g} min", "a time on or after the start of the day")
        if d <= a:
            raise ConfigError(w, "departure", f"({row['departure']}) is not after arrival ({row['arrival']})")
        e = _num(w, "energy_kwh", row["energy_kwh"], lo=0.0, lo_open=True)
        p = _num(w, "max_power_kw", row["max_power_kw"], lo=0.0, lo_open=True)
        c = row["connector"]
        if c not in ctype:
            raise ConfigError(w, "connector", f"is {c!r}", station.connector_types)
        ids.append(sid), arr.append(a), dep.append(d), en.append(e), pm.append(p), cn.append(ctype[c])
    order = np.argsort(np.asarray(arr, dtype=np.float64), kind="stable")
    return Sessions([ids[k] for k in order], np.asarray(arr)[order], np.asarray(dep)[order], np.asarray(en)[order],
                    np.asarray(pm)[order], np.asarray(cn, dtype=np.int64)[order])


# ------------------------------------------------------------------------------------------------
# environment
# ------------------------------------------------------------------------------------------------
class EVGridEnv(ProjectedEnv, gym.Env):
    __doc__ = __doc__
    metadata = {"render_modes": []}

    def __init__(self, scenario: str | Path | Station = "evgrid/default", projection: str = "lirl",
                 qp_backend: str = "osqp", horizon: int | None = None, sessions: str | Path | None = None,
                 arrival_scale: float = 1.0) -> None:
        super().__init__()
        check_projection_mode(projection)
        self.station = st = resolve_station(scenario)
        self.scenario_name = st.name
        self.horizon = st.steps if horizon is None else int(_int("env", "horizon", horizon, 1, st.steps))
        self.arrival_scale = _num("env", "arrival_scale", arrival_scale, lo=0.0)
        self._sessions_path = Path(sessions) if sessions is not None else None
        self._fixed_sessions = read_sessions(sessions, st) if sessions is not None else None
        R, Q = st.n_chargers, st.queue_size
        self.R, self.Q = R, Q
        self.dt_h = st.dt_h
        e_scale = float(max(max(f.energy_kwh[1] for f in st.fleet), 1.0))
        self.e_scale = e_scale
        info = StationLogic(st.sell_price, float(np.max(st.tariff)), e_scale, laxity_scale_h=2.0,
                            max_wait_steps=st.max_wait_steps)
        self._init_projection(EVSpec(st.grid, info), projection, qp_backend)
        self.qp_backend = qp_backend
        self.p_limit = st.grid.p_limit_kw
        self.observation_space = spaces.Dict({
            "chargers": spaces.Box(0.0, 1.0, (R, 5), np.float32),
            "queue": spaces.Box(0.0, 1.0, (Q, 4), np.float32),
            "queue_compat": spaces.Box(0.0, 1.0, (Q, R), np.float32),
            "time": spaces.Box(-1.0, 1.0, (4,), np.float32),
            "grid": spaces.Box(0.0, 2.0, (3,), np.float32),
        })
        dim = self.spec_logic.latent_dim if projection == "lirl" else Q + R
        self.action_space = spaces.Box(-1.0, 1.0, (dim,), np.float32)
        self.state: EVState | None = None
        self.sessions: Sessions | None = None

    # -- helpers -----------------------------------------------------------------------------------------
    def decision_state(self) -> EVState:
        assert self.state is not None, "call reset() first"
        return self.state

    def candidates(self):
        """The current decision point's candidates and their feasibility mask (what a Preference scores)."""
        return self._cands

    def queue(self) -> np.ndarray:
        """Waiting cars in FIFO order (the raw action's queue slots)."""
        return np.flatnonzero(self.state.waiting)[: self.Q]

    def _set_step(self, t: int) -> None:
        s, st = self.state, self.station
        s.t = t
        if t < st.steps:
            s.tariff = float(st.tariff[t])
            s.base_p = st.grid.base_p[t]
            s.base_q = st.grid.base_q[t]
        # arrivals of this step join the queue (a full queue turns them away)
        new = np.flatnonzero(s.arrival == t) if t < self.horizon else np.zeros(0, dtype=np.int64)
        for c in new:
            if int(np.count_nonzero(s.waiting)) >= self.Q:
                self._balked += 1
                continue
            s.waiting[c] = True
        self._arrivals += len(new)
        cands = self.spec_logic.candidates(s)
        feas = self.spec_logic.feasible_mask(s, cands)
        self._cands = (cands, feas)

    def _has_decision(self) -> bool:
        return bool(np.any(self.state.car_at >= 0)) or bool(self._cands[1].any())

    def _obs(self) -> dict[str, np.ndarray]:
        s, st = self.state, self.station
        R, Q = self.R, self.Q
        t = min(s.t, st.steps - 1)
        ch = np.zeros((R, 5), dtype=np.float32)
        has = s.car_at >= 0
        c = s.car_at[has]
        lim = self.p_limit[has]
        ch[has, 0] = 1.0
        ch[has, 1] = np.clip(s.energy_rem[c] / self.e_scale, 0, 1)
        ch[has, 2] = np.clip((s.departure[c] - s.t) * self.dt_h / 12.0, 0, 1)
        ch[has, 3] = np.clip(s.max_power[c] / lim, 0, 1)
        ch[:, 4] = np.clip(self._last_p / self.p_limit, 0, 1)
        qu = np.zeros((Q, 4), dtype=np.float32)
        comp = np.zeros((Q, R), dtype=np.float32)
        cars = self.queue()
        n = len(cars)
        if n:
            qu[:n, 0] = 1.0
            qu[:n, 1] = np.clip(s.energy_req[cars] / self.e_scale, 0, 1)
            qu[:n, 2] = np.clip((s.t - s.arrival[cars]) / st.max_wait_steps, 0, 1)
            qu[:n, 3] = np.clip((s.departure[cars] - s.t) * self.dt_h / 12.0, 0, 1)
            free = (s.load == 0) & s.available
            comp[:n] = (s.eligible[s.task_type[cars]] & free[None, :]).astype(np.float32)
        hour = 2 * np.pi * (s.t * st.step_minutes / 60.0) / 24.0
        base_kva = float(np.hypot(st.base_p_kw[t].sum(), st.base_q_kvar[t].sum()))
        tm = np.array([np.sin(hour), np.cos(hour), st.tariff[t] / max(np.max(st.tariff), 1e-9),
                       min(base_kva / st.transformer_kva, 1.0)], dtype=np.float32)
        gr = np.clip(np.array([self._last_grid[0], (self._last_grid[1] - 0.9) / 0.1, self._last_grid[2]]), 0, 2)
        return {"chargers": ch, "queue": qu, "queue_compat": comp, "time": np.clip(tm, -1, 1),
                "grid": gr.astype(np.float32)}

    # -- gym API --------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        st = self.station
        options = options or {}
        if "sessions" in options:
            ses = options["sessions"]
            ses = ses if isinstance(ses, Sessions) else read_sessions(ses, st)
        elif self._fixed_sessions is not None:
            ses = self._fixed_sessions
        else:
            ses = sample_sessions(st, self.np_random, self.arrival_scale)
        self.sessions = ses
        # a fresh projector per day: its QP solvers warm-start from their last solution, so a day then
        # depends on its seed alone, not on the days before
        self.projector = Projector(self.spec_logic, backend=self.qp_backend)
        a, d = ses.steps(st.step_minutes)
        T, R = len(ses), self.R
        self.state = EVState(
            t=0, dt_h=self.dt_h, load=np.zeros(R, dtype=np.int64), capacity=np.ones(R, dtype=np.int64),
            available=np.array([c.available for c in st.chargers], dtype=bool), task_type=ses.connector.copy(),
            eligible=st.eligible, waiting=np.zeros(T, dtype=bool), car_at=np.full(R, -1, dtype=np.int64),
            arrival=a, departure=d, energy_req=ses.energy_kwh.copy(), energy_rem=ses.energy_kwh.copy(),
            max_power=ses.max_power_kw.copy(), tariff=float(st.tariff[0]), base_p=st.grid.base_p[0],
            base_q=st.grid.base_q[0],
        )
        self._served = np.zeros(T, dtype=bool)
        self._arrivals = 0
        self._balked = 0
        self._last_p = np.zeros(R)
        self._last_grid = (0.0, 1.0, 0.0)
        self._m = {"revenue": 0.0, "sales": 0.0, "energy_cost": 0.0, "energy_kwh": 0.0, "occupied": 0.0,
                   "violations": 0, "viol_steps": 0, "steps": 0, "decisions": 0, "return": 0.0,
                   "peak_tr": 0.0, "v_min": np.inf, "line_max": 0.0, "completed": 0}
        self.ledger = ViolationLedger({n: 0 for n in self.checker.names})
        self._rec_charging: list[tuple] = []
        self._rec_feeder: list[tuple] = []
        self.proj_times: list[float] = []
        self._set_step(0)
        self._skip()
        return self._obs(), {"step": self.state.t}

    def _project(self, action: Any) -> ProjectionResult:
        """The projection of the policy's latent (the spec's default added) or of a controller's preference;
        the power block is projected at every step with a connected car (``blocks_without_pairs``)."""
        t0 = time.perf_counter()
        res = self.project(self.state, action, *self._cands)  # adds the spec's latent prior
        res.solve_time_s = time.perf_counter() - t0
        return res

    def raw_action(self, plug: dict[int, int] | None = None, power_kw: np.ndarray | None = None) -> np.ndarray:
        """Encode a raw action: ``plug`` car -> charger for queued cars, ``power_kw`` per charger (rated max if None)."""
        a = np.full(self.Q + self.R, -1.0, dtype=np.float32)
        q = {int(c): k for k, c in enumerate(self.queue())}
        for c, r in (plug or {}).items():
            if int(c) in q:
                a[q[int(c)]] = 2.0 * (r + 1 + 0.5) / (self.R + 1) - 1.0
        rated = np.array([c.max_power_kw for c in self.station.chargers])
        p = rated if power_kw is None else np.clip(np.asarray(power_kw, dtype=np.float64), 0.0, rated)
        a[self.Q:] = 2.0 * p / rated - 1.0
        return np.clip(a, -1.0, 1.0)

    def _decode_raw(self, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        a = np.clip(np.nan_to_num(np.asarray(a, dtype=np.float64).reshape(-1), nan=-1.0), -1.0, 1.0)
        if a.shape[0] != self.Q + self.R:
            raise ValueError(f"raw action has {a.shape[0]} entries, expected {self.Q + self.R}")
        cars = self.queue()
        pick = np.minimum(np.floor((a[: self.Q] + 1.0) / 2.0 * (self.R + 1)).astype(np.int64) - 1, self.R - 1)
        pairs = np.array([[c, pick[k]] for k, c in enumerate(cars) if pick[k] >= 0], dtype=np.int64).reshape(-1, 2)
        rated = np.array([c.max_power_kw for c in self.station.chargers])
        p = (a[self.Q:] + 1.0) / 2.0 * rated
        return pairs, p

    def step(self, action: Any):
        assert self.state is not None, "call reset() first"
        s, st = self.state, self.station
        info: dict[str, Any] = {}
        if s.t >= self.horizon:  # a day without any decision
            return self._finish(0.0, {"cost": 0, "violations": dict(self.ledger.by_name)})
        if self.projects(action):
            res = self._project(action)
            pairs = res.action.pairs
            p = full_power(res.action.blocks[0], res.action.x[0], self.R) if res.action.blocks else np.zeros(self.R)
            # timings stay off info (deterministic); the full result is on last_projection
            info["projection"] = projection_info(res)
            self.proj_times.append(res.solve_time_s)
            executed_pairs = pairs
        else:
            self.last_projection = None
            pairs, p_cmd = self._decode_raw(action)
            # discretely infeasible plug-ins are rejected (the car keeps waiting); counted below
            ok = np.array([self._pair_ok(c, r, pairs[:k]) for k, (c, r) in enumerate(pairs)], dtype=bool)
            executed_pairs = pairs[ok] if len(pairs) else pairs
            self.ledger.rejected += int(np.sum(~ok))
            car = cars_after(s, executed_pairs)
            has = car >= 0
            cc = np.maximum(car, 0)
            # the car's own battery management takes no more than it accepts / still wants
            p = np.where(has, np.minimum(p_cmd, np.minimum(s.max_power[cc], s.energy_rem[cc] / s.dt_h)), 0.0)
        action_exec = HybridAction(pairs, [p])
        violations = self.checker.violations(s, action_exec)
        cost = self.ledger.add(violations)
        reward = self._execute(executed_pairs, p, cost)
        info.update({"cost": cost, "violations": violations, "revenue": reward, "power_kw": float(p.sum())})
        self._advance()
        self._skip()
        return self._finish(reward, info)

    def _finish(self, reward: float, info: dict[str, Any]):
        self._m["return"] += reward
        terminated = self.state.t >= self.horizon
        info["step"] = self.state.t
        if terminated:
            info["episode_metrics"] = self.episode_metrics()
        return self._obs(), float(reward), terminated, False, info

    def _pair_ok(self, c: int, r: int, earlier: np.ndarray) -> bool:
        s = self.state
        if not (0 <= r < self.R) or s.load[r] > 0 or not s.available[r] or not s.waiting[c]:
            return False
        if not s.eligible[s.task_type[c], r]:
            return False
        return not np.any(earlier[:, 1] == r) if len(earlier) else True

    def _execute(self, pairs: np.ndarray, p: np.ndarray, cost: int) -> float:
        """Plug in, deliver one step of energy, record the exact flow; returns the step's revenue."""
        s, st = self.state, self.station
        for c, r in pairs:
            c, r = int(c), int(r)
            s.car_at[r] = c
            s.load[r] = 1
            s.waiting[c] = False
            self._served[c] = True
        has = s.car_at >= 0
        p = np.where(has & np.isfinite(p), p, 0.0)
        c = s.car_at[has]
        e = p[has] * s.dt_h
        s.energy_rem[c] = np.maximum(s.energy_rem[c] - e, 0.0)
        sales = float(np.sum(p * st.sell_price) * s.dt_h)
        cost_e = float(np.sum(p) * s.tariff * s.dt_h)
        m = self._m
        m["sales"] += sales
        m["energy_cost"] += cost_e
        m["revenue"] += sales - cost_e
        m["energy_kwh"] += float(np.sum(p) * s.dt_h)
        m["decisions"] += 1
        m["violations"] += cost
        m["viol_steps"] += int(cost > 0)
        chk = self.spec_logic.grid_check(s, p)
        for r in range(self.R):
            car = s.car_at[r]
            self._rec_charging.append((s.t, st.chargers[r].id, self.sessions.ids[car] if car >= 0 else "",
                                       float(p[r]), float(chk.charger_current_a[r])))
        self._record_flow(chk)
        self._last_p = p
        return sales - cost_e

    def _record_flow(self, chk) -> None:
        s = self.state
        lmax = float(np.nanmax(chk.line_loading)) if np.any(np.isfinite(chk.line_loading)) else 0.0
        self._rec_feeder.append((s.t, chk.transformer_kw, chk.transformer_kvar, chk.v_min, chk.v_max, lmax))
        m = self._m
        m["steps"] += 1
        m["occupied"] += float(np.count_nonzero(s.car_at >= 0)) / self.R
        m["peak_tr"] = max(m["peak_tr"], chk.transformer_kva / self.station.transformer_kva)
        m["v_min"] = min(m["v_min"], chk.v_min)
        m["line_max"] = max(m["line_max"], lmax)
        self._last_grid = (chk.transformer_kva / self.station.transformer_kva, chk.v_min, lmax)

    def _advance(self) -> None:
        """End of the step: finished or departing cars unplug, cars waiting too long leave; next step starts."""
        s = self.state
        t_next = s.t + 1
        for r in np.flatnonzero(s.car_at >= 0):
            c = s.car_at[r]
            full = s.energy_rem[c] <= EMPTY_CAR_KWH
            if full or s.departure[c] <= t_next:
                self._m["completed"] += int(full)
                s.car_at[r] = -1
                s.load[r] = 0
        gone = s.waiting & ((t_next - s.arrival >= self.station.max_wait_steps) | (s.departure <= t_next))
        s.waiting[gone] = False
        self._set_step(t_next)

    def _skip(self) -> None:
        """Simulate steps without a decision (base load only) up to the next decision point or the horizon."""
        while self.state.t < self.horizon and not self._has_decision():
            chk = self.spec_logic.grid_check(self.state, np.zeros(self.R))
            for r in range(self.R):
                self._rec_charging.append((self.state.t, self.station.chargers[r].id, "", 0.0, 0.0))
            self._record_flow(chk)
            self._last_p = np.zeros(self.R)
            self._advance()

    # -- metrics and export ---------------------------------------------------------------------------------
    def episode_metrics(self) -> dict[str, float]:
        m, s = self._m, self.state
        steps = max(m["steps"], 1)
        arrivals = max(self._arrivals, 0)
        arrived = s.arrival < min(s.t, self.horizon)
        requested = float(np.sum(s.energy_req[arrived]))
        served = int(np.count_nonzero(self._served))
        out = {
            "revenue": m["revenue"], "sales": m["sales"], "energy_cost": m["energy_cost"],
            "energy_delivered_kwh": m["energy_kwh"], "energy_requested_kwh": requested,
            "energy_fraction": m["energy_kwh"] / requested if requested > 0 else 1.0,
            "avg_power_kw": m["energy_kwh"] / (steps * self.dt_h),
            "utilisation": m["occupied"] / steps,
            "arrivals": float(arrivals), "served": float(served),
            "success_rate": served / arrivals if arrivals else 1.0,
            "completed": float(m["completed"]), "balked": float(self._balked),
            "violations": float(m["violations"]), "violation_rate": m["viol_steps"] / steps,
            "rejected": float(self.ledger.rejected),
            "peak_transformer_loading": m["peak_tr"],
            "min_voltage_pu": m["v_min"] if np.isfinite(m["v_min"]) else 1.0,
            "max_line_loading": m["line_max"], "return": m["return"], "decisions": float(m["decisions"]),
            "steps": float(m["steps"]),
        }
        for k, v in self.ledger.by_name.items():
            out[f"violations/{k}"] = float(v)
        return {k: float(v) for k, v in out.items()}

    def limits(self) -> dict[str, Any]:
        st = self.station
        g = st.grid
        return {
            "transformer_kva": st.transformer_kva,
            "voltage_pu": list(st.v_band),
            "chargers": [{"id": c.id, "bus": c.bus, "kind": c.kind, "max_current_a": c.max_current_a,
                          "max_power_kw": c.max_power_kw, "power_factor": c.power_factor,
                          "power_limit_kw": float(g.p_limit_kw[i])} for i, c in enumerate(st.chargers)],
            "lines": [{"from": ln["from"], "to": ln["to"], "ampacity_a": ln["ampacity_a"]} for ln in st.lines],
            "nominal_voltage_kv": st.feeder.v_base_kv,
            "notes": ("limits checked on the nonlinear backward/forward sweep; the projection uses LinDistFlow rows "
                      "with margins from a bound on the dropped loss terms (cps_lirl/domains/evgrid/spec.py); "
                      "power_limit_kw = min(max_power_kw, sqrt(3) V_nom v_low max_current_a power_factor)"),
        }

    def export_record(self, directory: str | Path) -> list[Path]:
        """Write ``charging.csv``, ``feeder.csv``, ``limits.json``, ``metrics.json``, ``sessions.csv`` and the
        station file of the most recent episode. Everything is rendered first, then each file is written
        atomically (temp file + ``os.replace``)."""
        from cps_lirl.io import atomic_write_bytes

        if self.state is None:
            raise UserError("export_record: no episode has been run")
        st = self.station

        def csv_text(header, rows, fmt) -> str:
            buf = io.StringIO()
            w = csv.writer(buf, lineterminator="\n")
            w.writerow(header)
            for row in rows:
                w.writerow(fmt(row))
            return buf.getvalue()

        files = {
            "charging.csv": csv_text(("step", "charger", "vehicle", "power_kw", "current_a"), self._rec_charging,
                                     lambda r: (r[0], r[1], r[2], f"{r[3]:.6f}", f"{r[4]:.6f}")),
            "feeder.csv": csv_text(("step", "transformer_kw", "transformer_kvar", "min_voltage_pu", "max_voltage_pu",
                                    "max_line_loading"), self._rec_feeder,
                                   lambda r: (r[0], f"{r[1]:.6f}", f"{r[2]:.6f}", f"{r[3]:.8f}", f"{r[4]:.8f}",
                                              f"{r[5]:.8f}")),
            "limits.json": json.dumps(self.limits(), indent=1) + "\n",
            "metrics.json": json.dumps({"scenario": self.scenario_name, "mode": self.mode,
                                        "metrics": self.episode_metrics()}, indent=1) + "\n",
            "sessions.csv": self.sessions.to_csv(st.connector_types),
        }
        station_bytes = st.path.read_bytes() if st.path is not None else (json.dumps(st.raw, indent=1) + "\n").encode()
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        out = [atomic_write_bytes(directory / name, text.encode()) for name, text in files.items()]
        out.append(atomic_write_bytes(directory / "station.json", station_bytes))
        return out


__all__ = ["Charger", "EVGridEnv", "FleetClass", "Sessions", "Station", "load_station", "parse_station",
           "read_sessions", "resolve_station", "sample_sessions"]
