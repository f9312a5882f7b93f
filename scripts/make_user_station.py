"""A station built like issue 20's analyst's, and a family of harder stations and days (for the offline tests).

The user station: 4 x 11 kW / 16 A AC chargers on one cable, 2 x 75 kW DC chargers on another, a 160 kVA
transformer shared with an office load; one day of 40 sessions (office commuters on AC, visitors on DC).
Both files are in the documented formats only (the station JSON of ``cps_lirl/domains/evgrid/station.py``,
the session CSV columns ``session_id, arrival, departure, energy_kwh, max_power_kw, connector`` with times
in minutes from the start of the day), drawn deterministically from ``--seed``::

    python scripts/make_user_station.py --seed 0 --out DIR     # DIR/station.json, DIR/day.csv

:func:`family_case` draws one member of a family of stations and days (weak grids: thin cables and a
transformer from 50 to 250 kVA, at least 1.25 times the largest charger; few chargers: 1-6 AC and 0-3 DC; days of 10-60 sessions) from a seed; a
drawn station whose office load leaves no room once every charger's margin is kept (the station file's
own capacity check) has its office load scaled by 0.8 until it loads, so every member is a valid input.
A car's request is capped at what its own maximum power delivers in 90% of its stay, as the station's
sampler does.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

SQRT3 = math.sqrt(3.0)
#: office load [kW] by hour (a weekday: low at night, ~70 kW from 09:00 to 17:00)
OFFICE_KW = [14, 13, 13, 13, 14, 16, 24, 42, 62, 70, 72, 72, 66, 70, 72, 70, 64, 48, 30, 22, 18, 16, 15, 14]
#: energy tariff [currency/kWh] by hour
TARIFF = [0.14] * 6 + [0.22] * 2 + [0.28] * 3 + [0.24] * 5 + [0.32] * 4 + [0.22] * 2 + [0.16] * 2
#: an NAYY cable's resistance and reactance [ohm/km] and ampacity [A] by cross-section [mm^2]
CABLES = {25: (1.2, 0.085, 102.0), 35: (0.868, 0.083, 123.0), 50: (0.641, 0.083, 144.0), 95: (0.32, 0.082, 215.0),
          120: (0.253, 0.08, 245.0), 150: (0.206, 0.08, 275.0)}


def _line(frm: str, to: str, mm2: int, metres: float) -> dict[str, Any]:
    r, x, amp = CABLES[mm2]
    return {"from": frm, "to": to, "r_ohm": round(r * metres / 1000.0, 6), "x_ohm": round(x * metres / 1000.0, 6),
            "ampacity_a": amp, "cable": f"1x NAYY 4x{mm2}, {metres:g} m"}


def station_dict(n_ac: int = 4, ac_kw: float = 11.0, ac_a: float = 16.0, n_dc: int = 2, dc_kw: float = 75.0,
                 kva: float = 160.0, ac_cable: tuple[int, float] = (35, 50.0), dc_cable: tuple[int, float] = (120, 40.0),
                 office_scale: float = 1.0, name: str = "user/office-160kva") -> dict[str, Any]:
    """A station file: ``n_ac`` AC chargers on one cable (bus ``ac``), ``n_dc`` DC chargers on another (``dc``)."""
    chargers = [{"id": f"AC{k + 1}", "bus": "ac", "kind": "AC", "connectors": ["type2"], "max_power_kw": ac_kw,
                 "max_current_a": ac_a, "power_factor": 0.99} for k in range(n_ac)]
    dc_a = math.ceil(dc_kw / (SQRT3 * 0.4 * 0.98) * 1.15)  # the rectifier's current at 0.4 kV with 15% headroom
    chargers += [{"id": f"DC{k + 1}", "bus": "dc", "kind": "DC", "connectors": ["ccs"], "max_power_kw": dc_kw,
                  "max_current_a": float(dc_a), "power_factor": 0.98} for k in range(n_dc)]
    lines = [_line("lv", "ac", *ac_cable)] if n_ac else []
    lines += [_line("lv", "dc", *dc_cable)] if n_dc else []
    return {
        "name": name,
        "description": f"{n_ac} x {ac_kw:g} kW / {ac_a:g} A AC on one cable, {n_dc} x {dc_kw:g} kW DC on another, "
                       f"a {kva:g} kVA transformer shared with an office",
        "time": {"step_minutes": 5, "steps": 288},
        "tariff": {"price_per_kwh_by_hour": TARIFF, "currency": "EUR"},
        "selling_price_per_kwh": {"AC": 0.42, "DC": 0.59},
        "connectors": {"type2": ["type2"], "ccs": ["ccs", "type2"]},
        "grid": {"voltage_kv": 0.4, "base_kva": 1000.0, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
                 "transformer": {"kva": float(kva), "uk_percent": 4.0, "r_percent": 1.2, "lv_bus": "lv"},
                 "lines": lines},
        "chargers": chargers,
        "base_load": {"kw_by_hour": [round(v * office_scale, 3) for v in OFFICE_KW], "power_factor": 0.95,
                      "bus_share": {"lv": 1.0}},
        "arrivals": {"rate_per_hour": [0.1] * 6 + [1.5, 4.0, 4.0, 2.0] + [1.5] * 7 + [1.0] * 3 + [0.3] * 4,
                     "max_wait_minutes": 15, "queue_size": max(2, n_ac + n_dc),
                     "fleet": [{"name": "commuter (AC)", "share": 0.5, "connector": "type2",
                                "max_power_kw": [7.4, 11.0], "energy_kwh": [8.0, 35.0], "dwell_hours": [3.0, 9.0]},
                               {"name": "visitor (CCS)", "share": 0.5, "connector": "ccs",
                                "max_power_kw": [50.0, 100.0, 150.0], "energy_kwh": [12.0, 50.0],
                                "dwell_hours": [0.4, 1.5]}]},
    }


def day_rows(rng: np.random.Generator, n: int, ac_share: float = 0.55) -> list[dict[str, Any]]:
    """``n`` sessions of an office day: commuters (AC, arriving 06:30-10:00, staying 3-9 h) and visitors (CCS,
    07:00-20:00, 25-90 min); requests capped at 90% of what the car's own maximum gives in its stay."""
    rows = []
    for k in range(n):
        if rng.uniform() < ac_share:
            arr = rng.uniform(390.0, 600.0)
            stay = rng.uniform(180.0, 540.0)
            pmax = float(rng.choice([7.4, 11.0]))
            energy = rng.uniform(8.0, 35.0)
            conn = "type2"
        else:
            arr = rng.uniform(420.0, 1200.0)
            stay = rng.uniform(25.0, 90.0)
            pmax = float(rng.choice([50.0, 100.0, 150.0]))
            energy = rng.uniform(12.0, 50.0)
            conn = "ccs"
        dep = min(arr + stay, 1439.0)
        energy = min(energy, 0.9 * pmax * (dep - arr) / 60.0)
        rows.append({"session_id": f"S{k:03d}", "arrival": round(arr, 3), "departure": round(dep, 3),
                     "energy_kwh": round(energy, 4), "max_power_kw": pmax, "connector": conn})
    rows.sort(key=lambda r: (r["arrival"], r["session_id"]))
    return rows


#: the session CSV's columns (the format documented in cps_lirl/domains/evgrid/sessions.py)
SESSION_COLUMNS = ("session_id", "arrival", "departure", "energy_kwh", "max_power_kw", "connector")


def write_csv(path: Path, rows: list[dict[str, Any]]) -> Path:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SESSION_COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return path


def user_case(seed: int = 0, n_sessions: int = 40) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """Issue 20's station and one day of ``n_sessions`` sessions drawn from ``seed``."""
    return station_dict(), day_rows(np.random.default_rng(seed), n_sessions)


def _loads(st: dict[str, Any]) -> bool:
    from cps_lirl.domains.evgrid.station import parse_station
    from cps_lirl.errors import ConfigError

    try:
        parse_station(st)
    except ConfigError:
        return False
    return True


def family_case(seed: int) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """One member of the family (see the module docstring): a valid station file and a day of 10-60 sessions."""
    rng = np.random.default_rng(10_000 + seed)
    n_ac = int(rng.integers(1, 7))
    n_dc = int(rng.integers(0, 4))
    ac_kw, dc_kw = float(rng.choice([7.4, 11.0, 22.0])), float(rng.choice([50.0, 75.0]))
    biggest = max(ac_kw, dc_kw if n_dc else 0.0)
    kvas = [k for k in (50.0, 80.0, 100.0, 160.0, 250.0) if k >= 1.25 * biggest]  # one charger alone fits
    kw = dict(n_ac=n_ac, n_dc=n_dc, ac_kw=ac_kw, dc_kw=dc_kw, kva=float(rng.choice(kvas)),
              ac_cable=(int(rng.choice([25, 35, 50])), float(rng.uniform(30.0, 120.0))),
              dc_cable=(int(rng.choice([95, 120, 150])), float(rng.uniform(20.0, 80.0))),
              name=f"family/{seed}")
    kw["ac_a"] = 32.0 if kw["ac_kw"] > 11.0 else 16.0
    scale = 1.0
    st = station_dict(office_scale=scale, **kw)
    while not _loads(st):
        scale *= 0.8
        if scale < 1e-3:  # not reached by the ranges above; an explicit refusal rather than a silent loop
            raise ValueError(f"family case {seed}: the drawn station cannot carry its chargers even without load")
        st = station_dict(office_scale=scale, **kw)
    n = int(rng.integers(10, 61))
    ac_share = 1.0 if n_dc == 0 else (0.55 if n_ac else 0.0)
    return st, day_rows(rng, n, ac_share)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0, help="seed of the day's sessions")
    ap.add_argument("--out", type=Path, required=True, help="folder for station.json and day.csv")
    ap.add_argument("--sessions", type=int, default=40, help="sessions in the day (default 40)")
    ap.add_argument("--family", type=int, default=None, help="write family member N instead of the user station")
    a = ap.parse_args(argv)
    st, rows = user_case(a.seed, a.sessions) if a.family is None else family_case(a.family)
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "station.json").write_text(json.dumps(st, indent=1) + "\n")
    write_csv(a.out / "day.csv", rows)
    print(f"{a.out / 'station.json'}: {st['description']}\n{a.out / 'day.csv'}: {len(rows)} sessions")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
