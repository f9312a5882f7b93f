"""EV per-car outcomes (cars.csv, success_rate as cars that got their energy), violation sizes, feeder.csv's clock
times and limits, and the chargers' power limits (issue 20, part 2)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.feeder import SQRT3
from cps_lirl.domains.evgrid.grid import REL_TOL
from cps_lirl.domains.evgrid.outcomes import CAR_COLUMNS, FEEDER_COLUMNS, SATISFIED_TOL_KWH, clock
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.domains.evgrid.spec import charger_power_limits


def hourly_station(kva: float = 400.0, amps: float = 32.0, pf: float = 1.0, n: int = 2) -> dict:
    """A station of 24 one-hour steps: ``n`` 11 kW AC chargers on one cable, no base load, flat prices."""
    return {
        "name": "test/hourly", "time": {"step_minutes": 60, "steps": 24}, "currency": "CHF",
        "grid": {"voltage_kv": 0.4, "base_kva": 1000, "slack_voltage_pu": 1.0, "voltage_band_pu": [0.95, 1.05],
                 "transformer": {"kva": kva, "uk_percent": 4.0, "r_percent": 1.0, "lv_bus": "lv"},
                 "lines": [{"from": "lv", "to": "ac", "r_ohm": 0.002, "x_ohm": 0.001, "ampacity_a": 300}]},
        "chargers": [{"id": f"AC{k + 1}", "bus": "ac", "kind": "AC", "connectors": ["type2"], "max_power_kw": 11,
                      "max_current_a": amps, "power_factor": pf} for k in range(n)],
        "base_load": {"kw_by_hour": [0.0] * 24, "power_factor": 0.95, "bus_share": {"lv": 1.0}},
        "tariff": {"price_per_kwh_by_hour": [0.2] * 24},
        "selling_price_per_kwh": {"AC": 0.5},
        "connectors": {"type2": ["type2"]},
        "arrivals": {"rate_per_hour": [1.0] * 24, "max_wait_minutes": 120, "queue_size": 4,
                     "fleet": [{"name": "c", "share": 1.0, "connector": "type2", "max_power_kw": [11],
                                "energy_kwh": [5, 10], "dwell_hours": [1, 3]}]},
    }


def write_day(tmp_path: Path, station: dict, rows: list[tuple]) -> tuple[Path, Path]:
    sp, cp = tmp_path / "station.json", tmp_path / "day.csv"
    sp.write_text(json.dumps(station))
    with cp.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(("session_id", "arrival", "departure", "energy_kwh", "max_power_kw", "connector"))
        w.writerows(rows)
    return sp, cp


def run_full_power(env: EVGridEnv) -> dict:
    """Raw mode: every waiting car onto a free charger (FIFO), every charger at its rated power."""
    env.reset(seed=0)
    while True:
        s = env.state
        free = [r for r in range(env.R) if s.car_at[r] < 0]
        plug = {int(c): free.pop(0) for c in env.queue() if free}
        _, _, term, _, info = env.step(env.raw_action(plug))
        if term:
            return info["episode_metrics"]


def read_csv(path: Path) -> list[dict]:
    with path.open() as f:
        return list(csv.DictReader(f))


# -- a hand-worked day ------------------------------------------------------------------------------------
def test_hand_worked_day_cars_and_metrics(tmp_path):
    """Two 11 kW chargers, one-hour steps, tariff 0.2, price 0.5 (margin 0.3 per kWh):
    EV1 (01:00-04:00, 20 kWh, 11 kW) gets 11 + 9 kWh and leaves full after the 02:00 step;
    EV2 (01:00-03:00, 30 kWh, 7 kW) gets 7 + 7 = 14 kWh and departs 16 kWh short;
    EV3 (02:10-05:00, 15 kWh) waits while both chargers are busy, plugs into AC1 at 03:00 (50 min after it
    arrived) and gets 11 + 4 kWh. Revenue 0.3 per kWh: 6.0, 4.2, 4.5."""
    sp, cp = write_day(tmp_path, hourly_station(), [("EV1", 60, 240, 20, 11, "type2"), ("EV2", 60, 180, 30, 7, "type2"),
                                                    ("EV3", 130, 300, 15, 11, "type2")])
    env = EVGridEnv(sp, projection="raw", sessions=str(cp))
    m = run_full_power(env)
    assert m["violations"] == 0
    assert m["arrivals"] == 3 and m["served"] == 3
    assert m["success_rate"] == pytest.approx(2 / 3)
    assert m["started_rate"] == 1.0
    assert m["satisfied_cars"] == 2 and m["unsatisfied_cars"] == 1
    assert m["energy_delivered_kwh"] == pytest.approx(49.0)
    assert m["energy_unmet_kwh"] == pytest.approx(16.0)
    assert m["revenue"] == pytest.approx(14.7)
    assert m["mean_waiting_min"] == pytest.approx(50 / 3)
    assert env.currency == "CHF"
    out = tmp_path / "export"
    env.export_record(out)
    rows = read_csv(out / "cars.csv")
    assert tuple(rows[0]) == CAR_COLUMNS
    want = [
        ("EV1", "01:00", "60.000", "04:00", "240.000", 20, 20, 0, "yes", "AC1", "01:00", "0.000", 6.0, "full"),
        ("EV2", "01:00", "60.000", "03:00", "180.000", 30, 14, 16, "no", "AC2", "01:00", "0.000", 4.2,
         "departed short"),
        ("EV3", "02:10", "130.000", "05:00", "300.000", 15, 15, 0, "yes", "AC1", "03:00", "50.000", 4.5, "full"),
    ]
    assert len(rows) == 3
    for r, w in zip(rows, want):
        assert (r["session_id"], r["arrival"], r["arrival_min"], r["departure"], r["departure_min"]) == w[:5]
        assert float(r["requested_kwh"]) == pytest.approx(w[5])
        assert float(r["delivered_kwh"]) == pytest.approx(w[6])
        assert float(r["shortfall_kwh"]) == pytest.approx(w[7], abs=1e-9)
        assert (r["satisfied"], r["charger"], r["plug_in"], r["waiting_min"]) == w[8:12]
        assert float(r["revenue"]) == pytest.approx(w[12])
        assert (r["currency"], r["outcome"]) == ("CHF", w[13])
    meta = json.loads((out / "metrics.json").read_text())
    assert meta["currency"] == "CHF" and meta["satisfied_tolerance_kwh"] == SATISFIED_TOL_KWH
    # the cars' revenues add up to the episode's
    assert sum(float(r["revenue"]) for r in rows) == pytest.approx(meta["metrics"]["revenue"], abs=1e-9)


def test_cars_turned_away_or_giving_up(tmp_path):
    """One charger, queue of 1, 60-minute wait: EV1 charges from 00:00 to 04:00; EV2 (01:10) waits an hour and
    gives up, EV3 (01:20) finds the queue full."""
    st = hourly_station(n=1)
    st["arrivals"].update(max_wait_minutes=60, queue_size=1)
    sp, cp = write_day(tmp_path, st, [("EV1", 0, 600, 40, 11, "type2"), ("EV2", 70, 600, 5, 11, "type2"),
                                      ("EV3", 80, 600, 5, 11, "type2")])
    env = EVGridEnv(sp, projection="raw", sessions=str(cp))
    m = run_full_power(env)
    env.export_record(tmp_path / "x")
    rows = {r["session_id"]: r for r in read_csv(tmp_path / "x" / "cars.csv")}
    assert rows["EV1"]["outcome"] == "full"
    assert rows["EV2"]["outcome"] == "gave up waiting" and rows["EV2"]["waiting_min"] == ""
    assert rows["EV3"]["outcome"] == "turned away (queue full)"
    assert m["arrivals"] == 3 and m["balked"] == 1 and m["unsatisfied_cars"] == 2
    assert m["energy_unmet_kwh"] == pytest.approx(10.0)
    assert m["success_rate"] == pytest.approx(1 / 3) and m["started_rate"] == pytest.approx(1 / 3)


def test_default_currency_and_tariff_currency(tmp_path):
    st = hourly_station()
    del st["currency"]
    assert EVGridEnv(parse_station(st)).currency == "EUR"
    st["tariff"]["currency"] = "USD"
    assert EVGridEnv(parse_station(st)).currency == "USD"


# -- the 11 kW / 16 A charger ----------------------------------------------------------------------------
def test_11kw_16a_charger_limit_is_explained():
    """At pf 0.99 on 0.4 kV, 16 A carry 10.97 kW at 1.00 pu and 10.43 kW at 0.95 pu: 11 kW is never reached;
    at pf 1.0 it is reached from 0.9923 pu up; at 32 A the rating binds and there is no note."""
    for pf, reachable in ((0.99, False), (1.0, True)):
        env = EVGridEnv(parse_station(hourly_station(amps=16, pf=pf)))
        (lim, _) = charger_power_limits(env.station.grid, ["AC1", "AC2"])
        assert lim.kw_at_slack == pytest.approx(SQRT3 * 0.4 * 16 * pf)
        assert lim.kw_at_band_low == pytest.approx(SQRT3 * 0.4 * 0.95 * 16 * pf)
        assert lim.limit_kw == pytest.approx(SQRT3 * 0.4 * 0.95 * 16 * pf)
        assert lim.reachable is reachable
        assert lim.v_needed_pu == pytest.approx(11 / (SQRT3 * 0.4 * 16 * pf))
        limits = env.limits()["chargers"][0]
        assert limits["power_limit_kw"] == pytest.approx(lim.limit_kw)
        assert limits["max_power_reachable"] is reachable
        note = limits["power_limit_note"]
        assert f"{lim.limit_kw:.2f} kW" in note and "16 A" in note and "0.95 pu" in note
        assert ("never reachable" in note) is (not reachable)
    assert EVGridEnv(parse_station(hourly_station(pf=0.99))).limits()["chargers"][0]["power_limit_note"] == ""
    limit_pf099 = SQRT3 * 0.4 * 0.95 * 16 * 0.99
    assert limit_pf099 == pytest.approx(10.43, abs=5e-3)


# -- violation sizes ---------------------------------------------------------------------------------------
def test_violation_sizes_in_raw_mode(tmp_path):
    """Two 11 kW / 16 A chargers (pf 0.99) behind a 20 kVA transformer, driven at rated power unprojected: the
    transformer and the chargers' currents are over their limits; the largest excess in the metrics and in
    violations.csv is what the exported flow says (kVA over 20, A over 16)."""
    sp, cp = write_day(tmp_path, hourly_station(kva=20.0, amps=16, pf=0.99),
                       [("EV1", 0, 240, 40, 11, "type2"), ("EV2", 0, 240, 40, 11, "type2")])
    env = EVGridEnv(sp, projection="raw", sessions=str(cp))
    m = run_full_power(env)
    out = tmp_path / "export"
    env.export_record(out)
    feeder = read_csv(out / "feeder.csv")
    charging = read_csv(out / "charging.csv")
    kva_over = max(float(r["transformer_kva"]) - 20.0 for r in feeder)
    amp_over = max(float(r["current_a"]) - 16.0 for r in charging)
    assert kva_over > 0 and amp_over > 0
    assert m["violations/transformer"] > 0 and m["violations/charger_current"] > 0
    assert m["max_excess/transformer_kva"] == pytest.approx(kva_over, abs=1e-5)
    assert m["max_excess/charger_current_a"] == pytest.approx(amp_over, abs=1e-5)
    assert m["max_excess/voltage_pu"] == 0.0 and m["violations/voltage"] == 0
    viol = read_csv(out / "violations.csv")
    tr = [r for r in viol if r["kind"] == "transformer"]
    assert len(tr) == m["violations/transformer"]
    assert all(r["unit"] == "kVA" and r["where"] == "transformer" for r in tr)
    assert max(float(r["max_excess"]) for r in tr) == pytest.approx(kva_over, abs=1e-5)
    cur = [r for r in viol if r["kind"] == "charger_current"]
    assert {r["unit"] for r in cur} == {"A"} and {r["where"] for r in cur} <= {"charger AC1", "charger AC2"}
    assert sum(int(r["count"]) for r in cur) == m["violations/charger_current"]
    assert all(r["time"] == clock(int(r["step"]) * 60) for r in viol)
    # the lirl projection keeps every limit: no sizes to report
    env2 = EVGridEnv(sp, sessions=str(cp))
    env2.reset(seed=0)
    while True:
        _, _, term, _, info = env2.step(np.zeros(env2.action_space.shape, dtype=np.float32))
        if term:
            break
    m2 = info["episode_metrics"]
    assert m2["violations"] == 0 and all(v == 0.0 for k, v in m2.items() if k.startswith("max_excess/"))


# -- feeder.csv ----------------------------------------------------------------------------------------------
def test_feeder_csv_clock_times_and_limits(tmp_path):
    sp, cp = write_day(tmp_path, hourly_station(), [("EV1", 60, 240, 20, 11, "type2")])
    env = EVGridEnv(sp, projection="raw", sessions=str(cp))
    run_full_power(env)
    out = tmp_path / "export"
    env.export_record(out)
    rows = read_csv(out / "feeder.csv")
    assert tuple(rows[0]) == FEEDER_COLUMNS
    assert [int(r["step"]) for r in rows] == list(range(24))
    assert [r["time"] for r in rows[:3]] == ["00:00", "01:00", "02:00"] and rows[-1]["time"] == "23:00"
    assert [float(r["minute"]) for r in rows] == [60.0 * k for k in range(24)]
    for r in rows:
        assert float(r["transformer_kva"]) == pytest.approx(math.hypot(float(r["transformer_kw"]),
                                                                       float(r["transformer_kvar"])), rel=1e-6)
        assert float(r["transformer_kva_limit"]) == 400.0
        assert (float(r["voltage_low_pu"]), float(r["voltage_high_pu"])) == (0.95, 1.05)
        assert r["min_voltage_bus"] in ("lv", "ac") and r["max_voltage_bus"] in ("lv", "ac")
    loaded = rows[1]  # EV1 at 11 kW: the charger's bus is the lowest, the transformer's the highest
    assert float(loaded["transformer_kw"]) > 11.0
    assert (loaded["min_voltage_bus"], loaded["max_voltage_bus"]) == ("ac", "lv")
    assert loaded["max_line_loading_line"] == "lv-ac"
    lim = json.loads((out / "limits.json").read_text())
    assert lim["transformer_kva"] == 400.0 and lim["voltage_pu"] == [0.95, 1.05]
    assert lim["checker_relative_tolerance"] == REL_TOL and lim["currency"] == "CHF"
    assert lim["lines"] == [{"from": "lv", "to": "ac", "ampacity_a": 300.0}]
    assert lim["cars"]["satisfied_tolerance_kwh"] == SATISFIED_TOL_KWH
    assert lim["max_wait_minutes"] == 120 and lim["queue_size"] == 4


def test_clock_past_midnight():
    assert clock(0) == "00:00" and clock(59.9999999999) == "01:00" and clock(1530) == "25:30"
