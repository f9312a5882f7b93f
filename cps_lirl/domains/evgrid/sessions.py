"""Charging sessions: the cars of a day, sampled from the station's fleet classes or read from a session file
(a CSV, or an ACN-Data JSON export), placed on the local clock and split into days.

Formats (told apart by content: a file whose first character is ``{`` or ``[`` is JSON, anything else CSV):

* CSV, one row per car: ``arrival``, ``departure``, ``energy_kwh`` (requested), ``max_power_kw``,
  ``connector`` (one of the station's car inlets); optional ``session_id`` and ``timezone``. Times are
  minutes from the start of the file's first day (a number), or date-times: RFC 1123
  (``Wed, 01 May 2019 14:10:03 GMT``, :func:`email.utils.parsedate_to_datetime`) or ISO 8601 (with ``Z``,
  an offset, or none). One file uses numbers or date-times, not both. Errors name the column or the row.
* ACN-Data JSON (the ACN-Data API's answer or the website's export): a top-level ``_items`` list (or a bare
  list) of sessions with ``sessionID``, ``connectionTime``, ``disconnectTime``, ``kWhDelivered``,
  ``stationID``, ``spaceID``, ``timezone`` and ``userInputs`` (null or a list of entries with
  ``kWhRequested``, ``minutesAvailable``, ``requestedDeparture``, ``modifiedAt``, ...). Per session, the
  departure and the energy come from the latest ``userInputs`` entry (by ``modifiedAt``) when it gives a
  departure after the connection (``requestedDeparture``, else ``connectionTime + minutesAvailable``) and a
  positive ``kWhRequested`` (``source=user``); otherwise from what was observed, ``disconnectTime`` and
  ``kWhDelivered`` (``source=observed``). ``doneChargingTime`` is not used. A session with no positive
  energy either way, or that disconnects before it connects, is dropped (counted in the log line).

Time zone: an aware time (RFC 1123, ISO with ``Z`` or an offset) is placed on the local clock of the
``timezone`` option (an IANA name, :mod:`zoneinfo`); without the option, of the file's own ``timezone``
field (ACN items, or a CSV ``timezone`` column; one zone per file), else UTC. A naive time is local
already. A car's arrival is its local wall-clock minute of the day (07:10 is 430 min, also on a daylight
saving day); its departure is the arrival plus the stay's elapsed minutes.

Days: the cars are split by the local day of their arrival; the file's days run from the first arrival's
day to the last's, every calendar day counted (a day without arrivals is a day without cars), labelled by
date (``2019-05-01``), or ``day0``, ``day1``, ... for minute times (day ``k`` holds arrivals in
``[1440 k, 1440 (k + 1))`` min). The ``days`` option picks and orders them (:func:`select_days`). A stay that
runs past its day's end is kept in its arrival's day with its departure as given: the episode ends with the
car still at the station (it is not carried into the next day); such stays are counted. A car arriving
after the station's day (``steps * step_minutes``) is dropped, counted.

Stations (ACN): without ``pin``, sessions are not pinned to chargers; the env plugs a waiting car into any
compatible free charger, as for sampled and CSV cars. Without ``station_map``, every ACN car gets the station's AC
connector type (the inlet of the first AC charger, see :func:`charger_inlet`) and, as its maximum power
(ACN does not give the car's), the ``max_power_kw`` of the fastest AC charger that inlet can use. With
``station_map=FILE.json`` -- ``{"<stationID or spaceID>": "<charger id>" | {"charger": id, "connector":
inlet}}``, ``stationID`` looked up first -- a car gets its mapped charger's inlet (or the one given) and
that charger's ``max_power_kw``; a session whose station is not in the map is dropped, counted.

Pinned cars (``pin=True``; default False): a car may only take the charger its session names -- an ACN session
the charger its ``stationID``/``spaceID`` is mapped to by ``station_map``, or, without a map, the charger whose
``id`` is its ``stationID`` (looked up first) or ``spaceID`` (it then gets that charger's inlet and
``max_power_kw``); a CSV row the charger id in its optional ``charger`` column (the row's ``connector`` must be
one that charger serves). Everything else is as without ``pin``: a session the map does not name is dropped, one
whose station is no charger id (no map) or a CSV row with an empty ``charger`` follows the unpinned rule (one
note in the log line counts them). A pinned car waits in the queue (FIFO, ``max_wait_minutes``) for its own
charger while that one is busy. The pin enters the discrete constraints through the car's type
(:func:`pinned_types`): the projection masks, the raw mode rejects and the checker counts (``eligibility``) a
pinned car on another charger. Default False because a map usually folds many parking spaces onto fewer
chargers (ACN's Caltech garage has 54 spaces): pinned, those cars queue for one charger while others stand
idle, a different study from the dispatcher's (any compatible free charger), and results without ``pin`` stay
as they were.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
from dataclasses import dataclass, field
from datetime import date, datetime, timedelta, timezone as dt_timezone
from email.utils import parsedate_to_datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

import numpy as np

from cps_lirl.errors import ConfigError, UserError, check_number
from cps_lirl.io import read_json_file

if TYPE_CHECKING:
    from cps_lirl.domains.evgrid.station import Charger, Station

log = logging.getLogger(__name__)

SESSION_COLUMNS = ("arrival", "departure", "energy_kwh", "max_power_kw", "connector")
#: ``Sessions.source``: where a car's departure and energy came from
SOURCES = ("sampled", "file", "user", "observed")
DAY_MINUTES = 1440.0
TIME_FORMATS = "minutes from the start of the first day, RFC 1123 (Wed, 01 May 2019 14:10:03 GMT) or ISO 8601"
DAYS_ALLOWED = "all, a date YYYY-MM-DD, FIRST:LAST (dates, inclusive), or day indices such as 0 or 0,2"


# ------------------------------------------------------------------------------------------------
# one day's cars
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
    source: list[str] = field(default_factory=list)  # per car, one of SOURCES (empty: all "sampled")
    day: str = ""  # the day's label (a date, ``day<k>``; empty for a sampled day)
    #: per car, the charger (index) it is pinned to, -1 none; empty: pinning off (``pin=False``, sampled days)
    pinned: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    def __len__(self) -> int:
        return len(self.ids)

    def steps(self, step_minutes: float) -> tuple[np.ndarray, np.ndarray]:
        a = np.floor(self.arrival_min / step_minutes).astype(np.int64)
        d = np.maximum(a + 1, np.floor(self.departure_min / step_minutes).astype(np.int64))
        return a, d

    def to_csv(self, connector_types: list[str], charger_ids: list[str] | None = None) -> str:
        """The replayed day as a session CSV (readable by :func:`read_sessions`) with its ``source`` and ``day``;
        with pinning on, a ``charger`` column (the pinned charger's id, empty where none; read back with
        ``pin=True``)."""
        pinned = len(self.pinned) > 0 and charger_ids is not None
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(("session_id",) + SESSION_COLUMNS + ("source", "day") + (("charger",) if pinned else ()))
        for k in range(len(self)):
            pin = (charger_ids[self.pinned[k]] if self.pinned[k] >= 0 else "",) if pinned else ()
            w.writerow((self.ids[k], f"{self.arrival_min[k]:.3f}", f"{self.departure_min[k]:.3f}",
                        f"{self.energy_kwh[k]:.6f}", f"{self.max_power_kw[k]:.6f}", connector_types[self.connector[k]],
                        self.source[k] if self.source else "sampled", self.day) + pin)
        return buf.getvalue()


def pinned_types(eligible: np.ndarray, connector: np.ndarray, pinned: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The cars' types and the eligibility matrix the discrete constraints read, pins included.

    Without a pinned car: ``connector`` and the station's ``eligible`` (``(n_types, R)``) unchanged. Otherwise R
    rows follow the station's, row ``n_types + r`` true at charger ``r`` only, and a car pinned to ``r`` has type
    ``n_types + r``: the generic eligibility constraint then allows it that charger alone (its own inlet serves it,
    :func:`read_session_file` checks), the projection masks every other one and the checker counts it."""
    connector = np.asarray(connector, dtype=np.int64)
    pinned = np.asarray(pinned, dtype=np.int64)
    if not len(pinned) or not np.any(pinned >= 0):
        return connector.copy(), eligible
    n, R = eligible.shape
    out = np.vstack([eligible, np.eye(R, dtype=bool)])
    return np.where(pinned >= 0, n + pinned, connector), out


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


# ------------------------------------------------------------------------------------------------
# times and zones
# ------------------------------------------------------------------------------------------------
def zone(name: Any, where: str = "env", field_name: str = "timezone") -> ZoneInfo:
    """An IANA time zone; a one-line :class:`ConfigError` naming ``field_name`` otherwise."""
    try:
        if not isinstance(name, str) or not name.strip():
            raise ValueError
        return ZoneInfo(name.strip())
    except (ZoneInfoNotFoundError, ValueError, TypeError):
        raise ConfigError(where, field_name, f"is {name!r}, not a known time zone",
                          "an IANA name such as America/Los_Angeles, Europe/Berlin or UTC") from None


def parse_datetime(value: Any) -> datetime:
    """RFC 1123 or ISO 8601 (``Z``, an offset, or naive); ``ValueError`` for anything else."""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(value)
    v = value.strip()
    try:
        return datetime.fromisoformat(v.replace("Z", "+00:00") if v.endswith("Z") else v)
    except ValueError:
        pass
    try:
        dt = parsedate_to_datetime(v)
    except (TypeError, ValueError, IndexError):
        raise ValueError(value) from None
    if dt is None:
        raise ValueError(value)
    return dt


class _Stay(NamedTuple):
    """One car before it is split into days: its day and minutes on that day's local clock."""

    day: date | int
    arrival_min: float
    departure_min: float


def _stay(arr: datetime, dep: datetime, tz: ZoneInfo) -> _Stay:
    """A date-time stay on the local clock: naive times are local already, aware ones are converted."""
    arr = arr.replace(tzinfo=tz) if arr.tzinfo is None else arr
    dep = dep.replace(tzinfo=tz) if dep.tzinfo is None else dep
    local = arr.astimezone(tz)
    a = local.hour * 60.0 + local.minute + (local.second + local.microsecond / 1e6) / 60.0
    return _Stay(local.date(), a, a + (dep - arr).total_seconds() / 60.0)


# ------------------------------------------------------------------------------------------------
# the station's chargers (ACN)
# ------------------------------------------------------------------------------------------------
def charger_inlet(station: Station, r: int) -> int:
    """The car inlet of charger ``r``: the inlet named like its first connector if that inlet may use it, else
    the inlet that may use it and the fewest other chargers (ties: the station's order)."""
    ok = [k for k in range(len(station.connector_types)) if station.eligible[k, r]]
    if not ok:
        raise ConfigError(f"{station.name}: chargers[{r}]", "connectors", "serves no car inlet")
    first = station.chargers[r].connectors[0]
    if first in station.connector_types and station.connector_types.index(first) in ok:
        return station.connector_types.index(first)
    return min(ok, key=lambda k: (int(station.eligible[k].sum()), k))


@dataclass(frozen=True)
class _Placement:
    """What an ACN session gets from the station: a car inlet, a maximum power and the charger it is pinned to
    (-1: none)."""

    connector: int
    max_power_kw: float
    charger: int = -1


def _default_placement(station: Station) -> tuple[_Placement, str]:
    ac = [r for r, c in enumerate(station.chargers) if c.kind == "AC" and c.available]
    if not ac:
        raise ConfigError(station.name, "chargers", "has no available AC charger for ACN sessions "
                          "(their connector and maximum power default to the AC chargers')",
                          "an AC charger, or station_map=FILE.json")
    k = charger_inlet(station, ac[0])
    pmax = max(station.chargers[r].max_power_kw for r in ac if station.eligible[k, r])
    name = station.connector_types[k]
    return _Placement(k, pmax), f"connector {name}, max power {pmax:g} kW (the fastest AC charger for {name})"


def read_station_map(path: str | Path, station: Station) -> dict[str, _Placement]:
    """``station_map=FILE.json``: ACN ``stationID``/``spaceID`` -> the station's charger (and inlet)."""
    path = Path(path)
    where = f"station_map {path}"
    data = read_json_file(path, "station_map")
    if not isinstance(data, dict) or not data:
        raise ConfigError(where, "<root>", "is not a non-empty JSON object",
                          '{"<stationID or spaceID>": "<charger id>" | {"charger": id, "connector": inlet}}')
    ids = {c.id: r for r, c in enumerate(station.chargers)}
    out = {}
    for key, val in data.items():
        ent = val if isinstance(val, dict) else {"charger": val}
        cid = ent.get("charger")
        if cid not in ids:
            raise ConfigError(where, f"{key}.charger" if isinstance(val, dict) else key, f"is {cid!r}", sorted(ids))
        r = ids[cid]
        inlet = ent.get("connector")
        if inlet is None:
            k = charger_inlet(station, r)
        else:
            usable = [c for i, c in enumerate(station.connector_types) if station.eligible[i, r]]
            if inlet not in usable:
                raise ConfigError(where, f"{key}.connector", f"is {inlet!r}, not an inlet charger {cid} serves", usable)
            k = station.connector_types.index(inlet)
        out[str(key)] = _Placement(k, station.chargers[r].max_power_kw, r)
    return out


def _charger_placements(station: Station) -> dict[str, _Placement]:
    """``pin=True`` without a map: every charger by its own ``id``, with its inlet and ``max_power_kw``."""
    return {c.id: _Placement(charger_inlet(station, r), c.max_power_kw, r) for r, c in enumerate(station.chargers)
            if any(station.eligible[:, r])}


# ------------------------------------------------------------------------------------------------
# reading a file
# ------------------------------------------------------------------------------------------------
@dataclass
class _Car:
    sid: str
    stay: _Stay
    energy: float
    pmax: float
    connector: int
    source: str
    charger: int = -1  # pinned to (pin=True), -1 none


@dataclass
class _Read:
    """A file's cars before the split into days, and what was dropped (reason -> count)."""

    cars: list[_Car]
    zone_name: str
    zone_from: str
    dropped: dict[str, int] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def drop(self, why: str) -> None:
        self.dropped[why] = self.dropped.get(why, 0) + 1


def _file_zone(where: str, names: set[str], option_tz: str | None, field_name: str) -> tuple[ZoneInfo, str, str]:
    if option_tz is not None:
        return zone(option_tz), str(option_tz), "the timezone option"
    names = {n for n in names if n}
    if len(names) > 1:
        raise ConfigError(where, field_name, f"names {len(names)} zones ({', '.join(sorted(names))})",
                          "one zone per file, or the timezone option")
    if names:
        name = names.pop()
        return zone(name, where, field_name), name, f"the file's {field_name}"
    return ZoneInfo("UTC"), "UTC", "no zone given"


def _read_csv(path: Path, text: str, station: Station, tz_option: str | None, pin: bool = False) -> _Read:
    reader = csv.DictReader(io.StringIO(text))
    cols = [c.strip() for c in (reader.fieldnames or [])]
    missing = [c for c in SESSION_COLUMNS if c not in cols]
    if missing:
        raise ConfigError(str(path), ",".join(missing), "is missing (column)",
                          ", ".join(SESSION_COLUMNS) + " [, session_id, timezone, charger]")
    if pin and "charger" not in cols:
        raise ConfigError(str(path), "charger", "is missing (column), and pin=true pins a CSV row to its charger",
                          "a charger column (a charger id per row, empty: not pinned), or pin=false")
    charger_ids = {c.id: r for r, c in enumerate(station.chargers)}
    rows = [{k.strip(): (v or "").strip() for k, v in row.items() if k is not None} for row in reader]
    tz, tz_name, tz_from = _file_zone(str(path), {r.get("timezone", "") for r in rows}, tz_option, "timezone")
    ctype = {c: k for k, c in enumerate(station.connector_types)}
    out = _Read([], tz_name, tz_from)
    kinds: set[str] = set()
    for i, row in enumerate(rows, start=2):  # row 1 is the header
        sid = row.get("session_id") or f"row{i}"
        w = f"{path}: row {i} (session {sid})"
        try:
            a, d = float(row["arrival"]), float(row["departure"])
            kind = "minutes"
        except ValueError:
            try:
                a_dt, d_dt = parse_datetime(row["arrival"]), parse_datetime(row["departure"])
            except ValueError:
                raise ConfigError(w, "arrival/departure", f"is {row['arrival']!r}/{row['departure']!r}",
                                  TIME_FORMATS) from None
            kind = "date-times"
        kinds.add(kind)
        if len(kinds) > 1:
            raise ConfigError(w, "arrival/departure", f"is {row['arrival']!r}/{row['departure']!r}, but earlier rows "
                              f"give {'date-times' if kind == 'minutes' else 'minutes'}", "one kind of time per file")
        if kind == "minutes":
            if not (math.isfinite(a) and math.isfinite(d)) or a < 0:
                raise ConfigError(w, "arrival", f"is {a:g} min", "a time on or after the start of the day")
            day = int(a // DAY_MINUTES)
            stay = _Stay(day, a - day * DAY_MINUTES, d - day * DAY_MINUTES)
        else:
            stay = _stay(a_dt, d_dt, tz)
        if stay.departure_min <= stay.arrival_min:
            raise ConfigError(w, "departure", f"({row['departure']}) is not after arrival ({row['arrival']})")
        e = check_number(w, "energy_kwh", row["energy_kwh"], lo=0.0, lo_open=True)
        p = check_number(w, "max_power_kw", row["max_power_kw"], lo=0.0, lo_open=True)
        c = row["connector"]
        if c not in ctype:
            raise ConfigError(w, "connector", f"is {c!r}", station.connector_types)
        r = -1
        if pin and row.get("charger"):
            cid = row["charger"]
            if cid not in charger_ids:
                raise ConfigError(w, "charger", f"is {cid!r}", sorted(charger_ids))
            r = charger_ids[cid]
            if not station.eligible[ctype[c], r]:
                raise ConfigError(w, "connector", f"is {c!r}, not an inlet charger {cid} serves",
                                  [t for k, t in enumerate(station.connector_types) if station.eligible[k, r]])
        out.cars.append(_Car(sid, stay, e, p, ctype[c], "file", r))
    if kinds == {"minutes"}:
        out.zone_name, out.zone_from = "-", "minute times"
    if pin:
        n = sum(car.charger >= 0 for car in out.cars)
        out.notes.append(f"pinned {n} cars to the charger of their row's charger column, {len(out.cars) - n} "
                         "rows without one not pinned (any compatible free charger)")
    return out


def _latest_input(inputs: list[Any]) -> dict[str, Any] | None:
    """The ``userInputs`` entry modified last (by ``modifiedAt``; the list's order where it is missing)."""
    best, key = None, None
    for i, ent in enumerate(inputs):
        if not isinstance(ent, dict):
            continue
        try:
            m = parse_datetime(ent.get("modifiedAt"))
            m = m.replace(tzinfo=dt_timezone.utc) if m.tzinfo is None else m
            k = (1, m.timestamp(), i)
        except ValueError:
            k = (0, 0.0, i)
        if key is None or k >= key:
            best, key = ent, k
    return best


def _user_stay(ent: dict[str, Any], arr: datetime, tz: ZoneInfo) -> tuple[datetime, float] | None:
    """Departure and energy requested in one ``userInputs`` entry; ``None`` where it gives no usable pair."""
    try:
        dep = parse_datetime(ent.get("requestedDeparture"))
    except ValueError:
        m = ent.get("minutesAvailable")
        if isinstance(m, bool) or not isinstance(m, (int, float)) or not math.isfinite(m):
            return None
        dep = arr + timedelta(minutes=float(m))
    e = ent.get("kWhRequested")
    if isinstance(e, bool) or not isinstance(e, (int, float)) or not (math.isfinite(e) and e > 0):
        return None
    s = _stay(arr, dep, tz)
    return (dep, float(e)) if s.departure_min > s.arrival_min else None


def _acn_time(where: str, item: dict[str, Any], name: str) -> datetime:
    try:
        return parse_datetime(item.get(name))
    except ValueError:
        raise ConfigError(where, name, f"is {item.get(name)!r}", "RFC 1123 or ISO 8601 date-times") from None


def _read_acn(path: Path, data: Any, station: Station, tz_option: str | None, station_map: str | Path | None,
              pin: bool = False) -> _Read:
    items = data.get("_items") if isinstance(data, dict) else data
    if not isinstance(items, list):
        raise ConfigError(str(path), "_items", "is missing or not a list",
                          "an ACN-Data JSON export ({\"_items\": [...]}) or a list of sessions")
    for i, it in enumerate(items):
        if not isinstance(it, dict):
            raise ConfigError(f"{path}: _items[{i}]", "<entry>", "is not an object")
    tz, tz_name, tz_from = _file_zone(str(path), {str(it.get("timezone") or "") for it in items}, tz_option,
                                      "timezone")
    if station_map is not None:
        placements = read_station_map(station_map, station)
        default, placed = None, f"connector and max power from station_map {station_map}"
    else:
        placements = _charger_placements(station) if pin else {}
        d, text = _default_placement(station)
        default, placed = d, text
    out = _Read([], tz_name, tz_from, notes=[placed])
    by_id = 0  # pin=True without a map: sessions whose station is a charger id
    for i, it in enumerate(items):
        sid = str(it.get("sessionID") or it.get("_id") or f"item{i}")
        w = f"{path}: _items[{i}] (session {sid})"
        arr, obs_dep = _acn_time(w, it, "connectionTime"), _acn_time(w, it, "disconnectTime")
        pl = placements.get(str(it.get("stationID")), placements.get(str(it.get("spaceID"))))
        if default is None and pl is None:
            out.drop("station not in station_map")
            continue
        if pl is None:
            pl = default
        elif default is not None:
            by_id += 1
        inputs = it.get("userInputs")
        if inputs is not None and not isinstance(inputs, list):
            raise ConfigError(w, "userInputs", f"is {type(inputs).__name__}", "a list of entries or null")
        ent = _latest_input(inputs or [])
        user = _user_stay(ent, arr, tz) if ent is not None else None
        if user is not None:
            dep, energy, source = user[0], user[1], "user"
        else:
            e = it.get("kWhDelivered")
            energy = float(e) if isinstance(e, (int, float)) and not isinstance(e, bool) else math.nan
            dep, source = obs_dep, "observed"
            if not (math.isfinite(energy) and energy > 0):
                out.drop("no energy delivered and no usable request")
                continue
        stay = _stay(arr, dep, tz)
        if stay.departure_min <= stay.arrival_min:
            out.drop("disconnects before it connects")
            continue
        out.cars.append(_Car(sid, stay, energy, pl.max_power_kw, pl.connector, source, pl.charger if pin else -1))
    if not pin:
        out.notes.append("not pinned to chargers (the env plugs a car into any compatible free charger)")
    elif default is None:
        out.notes.append(f"pinned {len(out.cars)} cars to their station_map charger (sessions not in the map "
                         "dropped, as without pin)")
    else:
        if not by_id and out.cars:
            raise ConfigError(str(path), "stationID/spaceID", "names no charger id of the station, and pin=true "
                              "without station_map pins a session to the charger of that id",
                              "station_map=FILE.json, chargers named by ACN stationID or spaceID, or pin=false")
        out.notes.append(f"pinned {by_id} cars to the charger named by their stationID/spaceID, "
                         f"{len(out.cars) - by_id} whose station is no charger id not pinned (any compatible free "
                         "charger, the connector and max power above)")
    return out


# ------------------------------------------------------------------------------------------------
# days
# ------------------------------------------------------------------------------------------------
def select_days(spec: Any, labels: list[str], where: str = "env") -> list[int]:
    """Indices of the days ``spec`` picks, in its order: ``all`` (or None), a date ``YYYY-MM-DD``, ``FIRST:LAST``
    (dates, inclusive), or day indices (``0``, ``0,2``, a list of integers; 0 is the file's first day)."""
    n = len(labels)
    span = f"the file's days: {labels[0]}..{labels[-1]}, indices 0..{n - 1}" if n else "the file has no days"
    bad = lambda why: ConfigError(where, "days", f"is {spec!r}: {why}", f"{DAYS_ALLOWED}; {span}")  # noqa: E731
    if spec is None or (isinstance(spec, str) and spec.strip().lower() in ("", "all")):
        return list(range(n))
    if isinstance(spec, bool):
        raise bad("not a day")
    if isinstance(spec, int):
        spec = [spec]
    if isinstance(spec, str):
        s = spec.strip().strip("[]")
        if all(p.strip().lstrip("-").isdigit() for p in s.split(",")):
            spec = [int(p) for p in s.split(",")]
        else:
            first, sep, last = s.partition(":")
            try:
                d0 = date.fromisoformat(first.strip())
                d1 = date.fromisoformat(last.strip()) if sep else d0
            except ValueError:
                raise bad("not a day") from None
            if not labels or not labels[0][:1].isdigit():
                raise bad("dates pick days of a file with date-times")
            if d1 < d0:
                raise bad("the last day is before the first")
            idx = [k for k, lab in enumerate(labels) if d0 <= date.fromisoformat(lab) <= d1]
            if not idx:
                raise bad("no day of the file in it")
            return idx
    if isinstance(spec, (list, tuple)) and spec and all(isinstance(k, int) and not isinstance(k, bool) for k in spec):
        out = [int(k) for k in spec]
        if any(not (0 <= k < n) for k in out):
            raise bad("an index outside the file's days")
        return out
    raise bad("not a day")


@dataclass
class SessionLog:
    """A session file split by local day: the picked days in order, each one episode's cars."""

    path: Path
    days: list[Sessions]
    labels: list[str]  # every day of the file
    picked: list[int]  # the days replayed, in order (indices into labels)
    timezone: str
    summary: str  # what the log line says

    def __len__(self) -> int:
        return len(self.days)


def read_session_file(path: str | Path, station: Station, timezone: str | None = None,
                      station_map: str | Path | None = None, days: Any = "all", where: str = "env",
                      pin: bool = False) -> SessionLog:
    """Read a session CSV or an ACN-Data JSON export (see the module docstring), split it by local day and pick
    ``days``; logs one line with the counts (sources, stays past the day's end, drops and why, pins). ``pin``:
    every car the file ties to a charger may take that charger alone (``Sessions.pinned``)."""
    path = Path(path)
    if timezone is not None:
        zone(timezone, where)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise UserError(f"session file {path} not found") from None
    if text.lstrip()[:1] in ("{", "["):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise UserError(f"{path}: not valid JSON ({e})") from None
        got = _read_acn(path, data, station, timezone, station_map, pin)
        kind = "ACN-Data JSON"
    else:
        if station_map is not None:
            raise ConfigError(where, "station_map", f"is given, but {path} is a CSV (its rows name their connector "
                              "and max_power_kw)", "station_map with an ACN-Data JSON file only")
        got = _read_csv(path, text, station, timezone, pin)
        kind = "CSV"
    day_len = station.steps * station.step_minutes
    cars = []
    for c in got.cars:
        if c.stay.arrival_min >= day_len:
            got.drop(f"arrives after the station's day ({day_len:g} min)")
        else:
            cars.append(c)
    if not cars:
        labels: list[str] = []
        keys: list[Any] = []
    elif isinstance(cars[0].stay.day, date):
        d0, d1 = min(c.stay.day for c in cars), max(c.stay.day for c in cars)
        keys = [d0 + timedelta(days=k) for k in range((d1 - d0).days + 1)]
        labels = [k.isoformat() for k in keys]
    else:
        keys = list(range(max(int(c.stay.day) for c in cars) + 1))
        labels = [f"day{k}" for k in keys]
    picked = select_days(days, labels, where)
    by_day: dict[Any, list[_Car]] = {k: [] for k in keys}
    for c in cars:
        by_day[c.stay.day].append(c)
    out = []
    for k in picked:
        day_cars = sorted(by_day[keys[k]], key=lambda c: c.stay.arrival_min)
        out.append(Sessions([c.sid for c in day_cars], np.array([c.stay.arrival_min for c in day_cars], dtype=float),
                            np.array([c.stay.departure_min for c in day_cars], dtype=float),
                            np.array([c.energy for c in day_cars], dtype=float),
                            np.array([c.pmax for c in day_cars], dtype=float),
                            np.array([c.connector for c in day_cars], dtype=np.int64),
                            [c.source for c in day_cars], labels[k],
                            np.array([c.charger for c in day_cars], dtype=np.int64) if pin else np.zeros(0, np.int64)))
    replayed = [c for k in picked for c in by_day[keys[k]]]
    src = {s: sum(c.source == s for c in replayed) for s in SOURCES}
    past = sum(c.stay.departure_min > day_len for c in replayed)
    skipped = len(cars) - len(replayed)
    span = f"{labels[0]}..{labels[-1]}" if labels else "none"
    parts = [f"sessions {path} ({kind}): {len(got.cars) + sum(got.dropped.values())} sessions, {len(labels)} days "
             f"({span}), replaying {len(picked)} day{'s' if len(picked) != 1 else ''} with {len(replayed)} cars "
             f"(days={days if days is not None else 'all'})",
             f"time zone {got.zone_name} ({got.zone_from})",
             ", ".join(f"source={s} {n}" for s, n in src.items() if n) or "no cars",
             f"{past} stays past the day's end kept in their arrival's day"]
    if skipped:
        parts.append(f"{skipped} on days not picked")
    parts.append("dropped " + (", ".join(f"{n} ({why})" for why, n in got.dropped.items()) if got.dropped else "none"))
    summary = "; ".join(parts + got.notes)
    log.info("%s", summary)
    return SessionLog(path, out, labels, picked, got.zone_name, summary)


def read_sessions(path: str | Path, station: Station, timezone: str | None = None,
                  station_map: str | Path | None = None, days: Any = "all", pin: bool = False) -> Sessions:
    """The cars of a one-day session file (or of the one day ``days`` picks); see :func:`read_session_file`.
    A file of several days is an error here: the env's ``sessions=`` option replays them one episode each."""
    got = read_session_file(path, station, timezone, station_map, days, pin=pin)
    if len(got.days) != 1:
        raise UserError(f"session file {path}: {len(got.days)} days picked ({', '.join(got.labels[k] for k in got.picked)}); "
                        "pick one with days=DAY, or replay them all with the env option sessions=")
    return got.days[0]


__all__ = ["DAY_MINUTES", "SESSION_COLUMNS", "SOURCES", "SessionLog", "Sessions", "charger_inlet", "parse_datetime",
           "pinned_types", "read_session_file", "read_sessions", "read_station_map", "sample_sessions", "select_days",
           "zone"]
