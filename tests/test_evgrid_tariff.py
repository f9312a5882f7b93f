"""EV tariffs for a revenue study (issue 20): the peak-demand charge in the reward, session and idle fees, the
station file's validation of them, revenue_by_hour.csv / revenue_by_charger.csv, and the session bound under a
demand charge."""

from __future__ import annotations

import copy
import csv
import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid import offline as P
from cps_lirl.domains.evgrid.bounds import session_bound
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.outcomes import summary_lines
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.errors import ConfigError
from tests.test_evgrid_env import write_sessions
from tests.test_evgrid_outcomes import hourly_station

#: A (01:00-03:00, 11 kWh) and B (01:00-04:00, 5.5 kWh) on the two 11 kW chargers of the hourly station
ROWS = [{"session_id": "A", "arrival": 60, "departure": 180, "energy_kwh": 11.0, "max_power_kw": 11,
         "connector": "type2"},
        {"session_id": "B", "arrival": 60, "departure": 240, "energy_kwh": 5.5, "max_power_kw": 11,
         "connector": "type2"}]


def _env(tmp_path, horizon: int = 6, **tariff) -> EVGridEnv:
    st = hourly_station()
    leave = tariff.pop("leave_when_full", None)
    st["tariff"].update(tariff)
    if leave is not None:
        st["arrivals"]["leave_when_full"] = leave
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    return EVGridEnv(path, projection="raw", sessions=write_sessions(tmp_path / "day.csv", ROWS), horizon=horizon)


def _full_power_day(env: EVGridEnv) -> tuple[list[float], dict]:
    """Every waiting car onto a free charger, every charger at its rated power; the rewards and the metrics."""
    env.reset(seed=0)
    rewards = []
    while True:
        free = [r for r in range(env.R) if env.state.car_at[r] < 0]
        plug = {int(c): free.pop(0) for c in env.queue() if free}
        _, rew, term, _, info = env.step(env.raw_action(plug))
        rewards.append(rew)
        if term:
            return rewards, info["episode_metrics"]


def _rows(path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_defaults_leave_revenue_as_it_was(tmp_path):
    rewards, m = _full_power_day(_env(tmp_path))
    # by hand: A takes 11 kWh and B 5.5 kWh in the 01:00 step, margin 0.5 - 0.2
    assert m["revenue"] == pytest.approx(16.5 * 0.3, abs=1e-9)
    assert m["demand_charge"] == 0.0 and m["fees"] == 0.0 and m["net_revenue"] == m["revenue"]
    assert sum(rewards) == pytest.approx(m["revenue"], abs=1e-12)
    assert m["peak_import_kw"] > 16.5  # the exact flow's import carries the losses


def test_demand_charge_and_session_fee_enter_the_reward(tmp_path):
    env = _env(tmp_path, demand_charge_per_kw=10.0, session_fee=1.5)
    rewards, m = _full_power_day(env)
    env.export_record(tmp_path / "out")
    peak = max(float(r["transformer_kw"]) for r in _rows(tmp_path / "out" / "feeder.csv"))
    assert m["peak_import_kw"] == pytest.approx(peak, abs=1e-5)  # feeder.csv rounds to 6 digits
    assert 16.5 < peak < 16.5 * 1.01
    assert m["demand_charge"] == pytest.approx(10.0 * m["peak_import_kw"], rel=1e-12)
    assert m["session_fees"] == pytest.approx(3.0) and m["idle_fees"] == 0.0 and m["fees"] == pytest.approx(3.0)
    assert m["net_revenue"] == pytest.approx(m["revenue"] + 3.0 - m["demand_charge"], abs=1e-9)
    assert sum(rewards) == pytest.approx(m["net_revenue"], abs=1e-9)
    assert m["return"] == pytest.approx(m["net_revenue"], abs=1e-9)
    # the 01:00 step is the only one with a decision: its reward is the whole day's net revenue
    assert rewards[0] == pytest.approx(m["net_revenue"], abs=1e-9)
    text = "\n".join(summary_lines(m, {"currency": "CHF", "charger_limits": []}))
    assert f"demand charge {m['demand_charge']:.2f}" in text and f"net revenue {m['net_revenue']:.2f} CHF" in text
    assert "tariff:" not in "\n".join(summary_lines(dict(m, fees=0.0, demand_charge=0.0), {"currency": "CHF",
                                                                                        "charger_limits": []}))


def test_running_peak_charges_each_growth_once(tmp_path):
    """A later, smaller load adds nothing; the base load before the first decision is charged in its reward."""
    st = hourly_station()
    st["tariff"]["demand_charge_per_kw"] = 2.0
    st["base_load"]["kw_by_hour"] = [20.0] + [1.0] * 23  # 20 kW at 00:00, before any car arrives
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    rows = [dict(ROWS[1], session_id="B", arrival=60, departure=240)]
    env = EVGridEnv(path, projection="raw", sessions=write_sessions(tmp_path / "d.csv", rows), horizon=6)
    rewards, m = _full_power_day(env)
    assert 20.0 < m["peak_import_kw"] < 20.5  # the 00:00 base load, not the 6.5 kW at 01:00
    assert rewards[0] == pytest.approx(5.5 * 0.3 - m["demand_charge"], abs=1e-9)
    assert sum(rewards[1:]) == 0.0


def test_idle_fee_counts_full_cars_that_stay(tmp_path):
    """With ``leave_when_full: false`` A (full after 01:00, leaves 03:00) idles 1 h and B (leaves 04:00) 2 h."""
    rewards, m = _full_power_day(_env(tmp_path, idle_fee_per_h=0.75, leave_when_full=False))
    assert m["idle_fees"] == pytest.approx(3 * 0.75)
    assert m["revenue"] == pytest.approx(16.5 * 0.3, abs=1e-9)
    assert sum(rewards) == pytest.approx(m["net_revenue"], abs=1e-12)
    _, m2 = _full_power_day(_env(tmp_path, idle_fee_per_h=0.75))  # default: a full car unplugs
    assert m2["idle_fees"] == 0.0


def test_revenue_by_hour_and_by_charger_sum_to_the_totals(tmp_path):
    env = EVGridEnv("evgrid/default", horizon=132,
                    station_opt=["tariff.demand_charge_per_kw=4", "tariff.session_fee=0.8"])
    rng = np.random.default_rng(1)
    env.reset(seed=1)
    while True:
        _, _, term, _, info = env.step(rng.uniform(-0.2, 0.2, env.action_space.shape).astype(np.float32))
        if term:
            m = info["episode_metrics"]
            break
    assert m["demand_charge"] > 0 and m["session_fees"] > 0
    env.export_record(tmp_path)
    hours = _rows(tmp_path / "revenue_by_hour.csv")
    chargers = _rows(tmp_path / "revenue_by_charger.csv")
    assert len(hours) == 11 and chargers[-1]["charger"] == "transformer"
    assert [c["charger"] for c in chargers[:-1]] == [c.id for c in env.station.chargers]
    tol = 1e-6 * (len(hours) + len(chargers))
    for rows in (hours, chargers):
        assert sum(float(r["net_revenue"]) for r in rows) == pytest.approx(m["net_revenue"], abs=tol)
        assert sum(float(r["energy_kwh"]) for r in rows) == pytest.approx(m["energy_delivered_kwh"], abs=tol)
        assert sum(float(r["sales"]) - float(r["energy_cost"]) for r in rows) == pytest.approx(m["revenue"], abs=tol)
        assert sum(float(r["fees"]) for r in rows) == pytest.approx(m["fees"], abs=tol)
    assert sum(float(r["demand_charge"]) for r in hours) == pytest.approx(m["demand_charge"], abs=tol)
    assert sum(float(r["revenue"]) for r in chargers) == pytest.approx(m["revenue"], abs=tol)


@pytest.mark.parametrize("field,value,needle", [
    ("demand_charge_per_kw", -1, "field 'tariff.demand_charge_per_kw' is -1 (allowed: a number in [0, inf))"),
    ("session_fee", "two", "field 'tariff.session_fee' is 'two', not a number"),
    ("idle_fee_per_h", float("inf"), "field 'tariff.idle_fee_per_h' is inf"),
    ("idle_fee_per_h", True, "field 'tariff.idle_fee_per_h' is True"),
])
def test_bad_tariff_fields_are_one_line_errors(field, value, needle):
    st = hourly_station()
    st["tariff"][field] = value
    with pytest.raises(ConfigError) as err:
        parse_station(st)
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_leave_when_full_is_validated_and_refused_by_the_offline_plan(tmp_path):
    st = hourly_station()
    st["arrivals"]["leave_when_full"] = "no"
    with pytest.raises(ConfigError, match="field 'arrivals.leave_when_full' is 'no'"):
        parse_station(copy.deepcopy(st))
    env = _env(tmp_path, leave_when_full=False)
    env.reset(seed=0)
    with pytest.raises(ConfigError, match="arrivals.leave_when_full"):
        P.solve_offline(env, time_limit=5.0)


def test_station_opt_sets_the_tariff_fields():
    env = EVGridEnv("evgrid/default", horizon=12,
                    station_opt=["tariff.session_fee=2", "arrivals.leave_when_full=false"])
    assert env.station.charges.session_fee == 2.0 and not env.station.leave_when_full
    with pytest.raises(ConfigError, match="not a field of tariff"):
        EVGridEnv("evgrid/default", horizon=12, station_opt=["tariff.demand_fee=2"])


def test_session_bound_stays_above_net_revenue_under_a_demand_charge(tmp_path):
    """The bound ignores the demand charge, which only subtracts: it bounds ``net_revenue`` from above."""
    env = _env(tmp_path, horizon=6, demand_charge_per_kw=10.0)
    _, m = _full_power_day(env)
    env.reset(seed=0)
    sb = session_bound(env)
    assert m["demand_charge"] > 0
    assert sb.bound >= m["revenue"] - 1e-9 >= m["net_revenue"]
    assert sb.bound == pytest.approx(16.5 * 0.3, abs=1e-6)  # both cars full in their first step is the optimum
