"""Generate the EV-charging station files ``scenarios/evgrid/{default,large}.json``.

Usage::

    python scripts/make_evgrid_scenarios.py [--check]

Everything a station file holds is written out below, with where the numbers come from:

* chargers: AC 22 kW at 32 A three-phase 400 V (IEC 61851 mode 3, Type 2), DC 50 / 100 / 150 kW
  (CCS, the 50 kW ones also CHAdeMO) with their input current at 400 V and power factor;
* cables: Al NAYY 4x50 / 4x95 / 4x150 / 4x240 mm^2 (r = 0.641 / 0.320 / 0.206 / 0.125 ohm/km,
  x ~ 0.08 ohm/km, ampacity in ground ~ 144 / 215 / 275 / 364 A), lengths of a car park;
* transformer: 10/0.4 kV distribution units (uk 4 %, copper losses ~1.1 %);
* base load: a shop and office building on the station's transformer (daytime peak);
* tariff: a three-level time-of-use energy price per kWh; selling price per kWh AC / DC;
* arrivals: a time-of-day Poisson rate (morning and evening peaks) and three vehicle classes.

The numbers are chosen so that the grid binds at peak (the transformer, with the base load, cannot
carry every charger at full power; the far DC bus sits near the voltage floor) while a good
controller can still start >= 90 % of the arriving cars. ``--check`` loads each file back through
the station validator and prints what the feeder could carry.
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from cps_lirl.io import atomic_write_json

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "scenarios" / "evgrid"

# Al NAYY cables: (r ohm/km, x ohm/km, ampacity A)
CABLES = {"4x50": (0.641, 0.085, 144.0), "4x95": (0.320, 0.082, 215.0), "4x150": (0.206, 0.080, 275.0),
          "4x240": (0.125, 0.079, 364.0)}


def line(a: str, b: str, cable: str, metres: float, parallel: int = 1) -> dict:
    r, x, amp = CABLES[cable]
    km = metres / 1000.0
    return {"from": a, "to": b, "r_ohm": round(r * km / parallel, 6), "x_ohm": round(x * km / parallel, 6),
            "ampacity_a": amp * parallel, "cable": f"{parallel}x NAYY {cable}, {metres:g} m"}


def ac(cid: str, bus: str) -> dict:
    return {"id": cid, "bus": bus, "kind": "AC", "connectors": ["type2"], "max_power_kw": 22.0, "max_current_a": 32.0,
            "power_factor": 0.99}


def dc(cid: str, bus: str, kw: float) -> dict:
    # input current at 400 V, pf 0.98, with ~5 % headroom over the rated power
    amps = {50.0: 80.0, 100.0: 155.0, 150.0: 230.0}[kw]
    cons = ["ccs", "chademo"] if kw <= 50 else ["ccs"]
    return {"id": cid, "bus": bus, "kind": "DC", "connectors": cons, "max_power_kw": kw, "max_current_a": amps,
            "power_factor": 0.98}


COMMON = {
    "time": {"step_minutes": 5, "steps": 288},
    "tariff": {"price_per_kwh_by_hour": [0.12] * 6 + [0.20] * 2 + [0.26] * 3 + [0.22] * 5 + [0.34] * 4 + [0.24] * 2
               + [0.14] * 2, "currency": "EUR"},
    "selling_price_per_kwh": {"AC": 0.45, "DC": 0.62},
    "connectors": {"type2": ["type2"], "ccs": ["ccs", "type2"], "chademo": ["chademo", "type2"]},
}

FLEET = [
    {"name": "city (AC only)", "share": 0.3, "connector": "type2", "max_power_kw": [7.4, 11.0, 22.0],
     "energy_kwh": [6.0, 25.0], "dwell_hours": [0.75, 4.0]},
    {"name": "CCS", "share": 0.6, "connector": "ccs", "max_power_kw": [50.0, 100.0, 150.0],
     "energy_kwh": [15.0, 55.0], "dwell_hours": [0.5, 2.5]},
    {"name": "CHAdeMO", "share": 0.1, "connector": "chademo", "max_power_kw": [50.0],
     "energy_kwh": [10.0, 35.0], "dwell_hours": [0.5, 2.0]},
]

# cars per hour, 00:00 .. 23:00 (morning and evening peaks)
RATE = [0.3, 0.2, 0.2, 0.2, 0.3, 0.8, 2.5, 5.5, 7.0, 6.0, 5.0, 5.0, 5.5, 5.0, 4.5, 5.0, 6.5, 7.5, 7.0, 5.0, 3.5,
        2.5, 1.5, 0.8]
# shop and office building [kW], 00:00 .. 23:00
BASE = [35, 33, 32, 32, 33, 38, 55, 80, 100, 110, 115, 118, 120, 118, 115, 112, 110, 105, 95, 80, 65, 52, 44, 38]


def default() -> dict:
    lines = [
        line("lv", "ac_a", "4x95", 60), line("ac_a", "ac_b", "4x50", 40),
        line("lv", "dc_a", "4x150", 30), line("lv", "dc_b", "4x240", 90, parallel=1),
    ]
    chargers = [ac(f"AC{i + 1}", "ac_a") for i in range(3)] + [ac(f"AC{i + 4}", "ac_b") for i in range(3)]
    chargers += [dc("DC1", "dc_a", 50.0), dc("DC2", "dc_a", 50.0), dc("DC3", "dc_b", 100.0), dc("DC4", "dc_b", 150.0)]
    return {
        "name": "evgrid/default",
        "description": "10 chargers (6 AC 22 kW, DC 2x50 + 100 + 150 kW) on a 315 kVA transformer shared with a shop",
        **COMMON,
        "grid": {"voltage_kv": 0.4, "base_kva": 1000.0, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
                 "transformer": {"kva": 315.0, "uk_percent": 4.0, "r_percent": 1.1, "lv_bus": "lv"},
                 "lines": lines},
        "chargers": chargers,
        "base_load": {"kw_by_hour": BASE, "power_factor": 0.95, "bus_share": {"lv": 1.0}},
        "arrivals": {"rate_per_hour": RATE, "max_wait_minutes": 15, "queue_size": 10, "fleet": FLEET},
    }


def large() -> dict:
    lines = [
        line("lv", "p1", "4x240", 40, parallel=2), line("p1", "ac_a", "4x95", 40), line("p1", "ac_b", "4x95", 70),
        line("ac_b", "ac_c", "4x50", 35),
        line("lv", "p2", "4x240", 50, parallel=2), line("p2", "ac_d", "4x95", 50), line("p2", "ac_e", "4x95", 60),
        line("lv", "dc_a", "4x240", 30), line("lv", "dc_b", "4x240", 60, parallel=2),
        line("dc_b", "dc_c", "4x240", 40),
    ]
    chargers = []
    k = 1
    for bus, n in (("ac_a", 4), ("ac_b", 4), ("ac_c", 4), ("ac_d", 4), ("ac_e", 4)):
        for _ in range(n):
            chargers.append(ac(f"AC{k:02d}", bus))
            k += 1
    chargers += [dc(f"DC{i + 1:02d}", "dc_a", 50.0) for i in range(4)]
    chargers += [dc("DC05", "dc_b", 100.0), dc("DC06", "dc_b", 100.0), dc("DC07", "dc_b", 150.0), dc("DC08", "dc_b", 150.0)]
    chargers += [dc("DC09", "dc_c", 100.0), dc("DC10", "dc_c", 150.0), dc("DC11", "dc_c", 150.0), dc("DC12", "dc_c", 50.0)]
    return {
        "name": "evgrid/large",
        "description": "32 chargers (20 AC 22 kW, 12 DC 50-150 kW) on an 800 kVA transformer shared with a shopping centre",
        **COMMON,
        "grid": {"voltage_kv": 0.4, "base_kva": 1000.0, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
                 "transformer": {"kva": 800.0, "uk_percent": 6.0, "r_percent": 1.0, "lv_bus": "lv"},
                 "lines": lines},
        "chargers": chargers,
        "base_load": {"kw_by_hour": [round(2.4 * b, 1) for b in BASE], "power_factor": 0.95,
                      "bus_share": {"lv": 0.8, "p1": 0.1, "p2": 0.1}},
        "arrivals": {"rate_per_hour": [round(3.2 * r, 2) for r in RATE], "max_wait_minutes": 15, "queue_size": 24,
                     "fleet": FLEET},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="load each file back and print its grid rows")
    args = ap.parse_args()
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for name, make in (("default", default), ("large", large)):
        path = atomic_write_json(OUT / f"{name}.json", make())
        logging.info("wrote %s", path.relative_to(ROOT))
        if args.check:
            from cps_lirl.domains.evgrid.station import load_station

            st = load_station(path)
            g = st.grid
            logging.info("  %d chargers, %d buses, %d rows (%s); charger limits %s kW", st.n_chargers, st.feeder.n_bus,
                         g.m, ", ".join(k[0] for k in g.kind), [round(float(p), 1) for p in g.p_limit_kw])


if __name__ == "__main__":
    main()
