"""A PV plant the station owns is credited in its energy cost (issue 20): ``pv.owner: station`` makes the station buy
only ``max(0, charging - pv)`` at the tariff; ``feeder`` (the default) leaves the cost as it was. The env, its
ledgers and the offline plan with its bounds price it the same way."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid.controllers import EDFPolicy
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.domains.evgrid.tariff import charging_price
from cps_lirl.errors import ConfigError
from cps_lirl.registry import POLICIES
from tests.test_evgrid_env import day, write_sessions
from tests.test_evgrid_outcomes import hourly_station


def test_charging_price_by_hand():
    """30 kW charging, 20 kW of the station's PV, 0.3 per kWh, 5 min: the station buys 10 kW, 0.25 (not 0.75)."""
    p = np.array([10.0, 10.0, 10.0])
    assert float(np.sum(p)) * charging_price(0.3, p, 20.0) * 5 / 60 == pytest.approx(0.25, abs=1e-12)
    assert float(np.sum(p)) * charging_price(0.3, p, 0.0) * 5 / 60 == pytest.approx(0.75, abs=1e-12)
    assert charging_price(0.3, p, 45.0) == 0.0  # the plant covers all of it; the surplus earns nothing
    assert charging_price(0.3, np.zeros(3), 20.0) == 0.3


def _five_minute_station(owner: str | None) -> dict:
    st = hourly_station(n=3)
    st["time"] = {"step_minutes": 5, "steps": 288}
    st["tariff"]["price_per_kwh_by_hour"] = [0.3] * 24
    st["pv"] = {"bus": "ac", "kwp": 20, "profile": [1.0] * 24}
    if owner is not None:
        st["pv"]["owner"] = owner
    return st


@pytest.mark.parametrize("owner,cost", [("station", 0.25), ("feeder", 0.75), (None, 0.75)])
def test_one_step_in_the_env(tmp_path, owner, cost):
    """The hand-worked step in the env: three cars at 10 kW each for one 5-minute step under 20 kW of PV."""
    path = tmp_path / "station.json"
    path.write_text(json.dumps(_five_minute_station(owner)))
    rows = [{"session_id": k, "arrival": 0, "departure": 60, "energy_kwh": 30.0, "max_power_kw": 11,
             "connector": "type2"} for k in "ABC"]
    env = EVGridEnv(path, projection="raw", sessions=write_sessions(tmp_path / "day.csv", rows), horizon=1)
    env.reset(seed=0)
    _, reward, term, _, info = env.step(env.raw_action({0: 0, 1: 1, 2: 2}, np.full(3, 10.0)))
    assert term
    m = info["episode_metrics"]
    assert m["energy_delivered_kwh"] == pytest.approx(2.5, abs=1e-5)
    assert m["energy_cost"] == pytest.approx(cost, abs=1e-6)
    assert m["revenue"] == pytest.approx(2.5 * 0.5 - cost, abs=1e-6)
    assert reward == pytest.approx(m["revenue"], abs=1e-12)
    env.export_record(tmp_path / "out")
    with open(tmp_path / "out" / "revenue_by_charger.csv", newline="") as f:
        by_charger = [r for r in csv.DictReader(f) if r["charger"] != "transformer"]
    assert [float(r["energy_cost"]) for r in by_charger] == pytest.approx([cost / 3] * 3, abs=1e-5)


def test_owner_is_validated():
    st = _five_minute_station("me")
    with pytest.raises(ConfigError, match=r"field 'pv.owner' is 'me' \(allowed: feeder, station\)"):
        parse_station(st)


def _sum_credit(env: EVGridEnv) -> float:
    """The energy cost a station-owned plant saves along the env's last day: tariff x min(charging, pv) x dt."""
    st = env.station
    kw = np.zeros(env.horizon)
    for t, _, _, p, _ in env._rec_charging:
        kw[t] += p
    return float(np.sum(st.tariff[:env.horizon] * np.minimum(kw, st.pv.power_kw[:env.horizon])) * st.dt_h)


def test_revenue_rises_on_the_default_station(tmp_path):
    """evgrid/default, 00:00-09:00 with a 100 kWp plant at the LV bus, EDF: the same day (the decisions do not read
    the owner), a higher revenue with ``owner: station``, by exactly the tariff of the kWh the plant covered."""
    runs = {}
    for owner in ("feeder", "station"):
        env = EVGridEnv("evgrid/default", horizon=108,
                        station_opt=[f'pv={{"bus": "lv", "kwp": 100, "owner": "{owner}"}}'])
        runs[owner] = (day(env, EDFPolicy(), 3), env)
    (mf, _), (ms, env_s) = runs["feeder"], runs["station"]
    assert ms["energy_delivered_kwh"] == pytest.approx(mf["energy_delivered_kwh"], abs=1e-9)
    saved = _sum_credit(env_s)
    assert saved > 1.0
    assert ms["revenue"] - mf["revenue"] == pytest.approx(saved, abs=1e-6)
    assert ms["energy_cost"] == pytest.approx(mf["energy_cost"] - saved, abs=1e-6)


def test_offline_plan_and_bounds_credit_the_plant(tmp_path):
    """One car 12:00-14:00 wanting 11 kWh (11 kW), a 5 kW plant all day, tariff 0.2, selling price 0.5. By hand:
    with ``owner: station`` the station buys ``max(0, p_t - 5)``; the best is 5.5 kW in each hour (any split with
    both hours >= 5 kW): 1 kWh bought, revenue 5.5 - 0.2 = 5.3; EDF charges 11 kW at once: 5.5 - 1.2 = 4.3.
    With ``feeder`` every split earns 5.5 - 2.2 = 3.3."""
    rows = [{"session_id": "A", "arrival": 720, "departure": 840, "energy_kwh": 11.0, "max_power_kw": 11,
             "connector": "type2"}]
    out = {}
    for owner in ("station", "feeder"):
        st = hourly_station()
        st["pv"] = {"bus": "ac", "kwp": 5, "profile": [1.0] * 24, "owner": owner}
        path = tmp_path / f"{owner}.json"
        path.write_text(json.dumps(st))
        ses = write_sessions(tmp_path / "day.csv", rows)
        pol = POLICIES.build("offline-plan", time_limit=5)
        m = day(EVGridEnv(path, sessions=ses, horizon=15), pol, 0)
        edf = day(EVGridEnv(path, sessions=ses, horizon=15), EDFPolicy(), 0)
        out[owner] = (pol.plan, m, edf)
    plan, m, edf = out["station"]
    assert m["violations"] == 0
    assert plan.objective == "revenue"
    assert m["revenue"] == pytest.approx(5.3, abs=1e-6)
    assert m["revenue"] == pytest.approx(plan.objective_revenue, rel=1e-7, abs=1e-6)  # the replay earns the plan
    assert plan.session_bound_revenue == pytest.approx(5.3, abs=1e-6)
    assert m["revenue"] <= plan.bound_revenue + 1e-9
    assert edf["revenue"] == pytest.approx(4.3, abs=1e-6)
    assert all(p >= 5.0 - 1e-6 for p in plan.power.values())
    plan_f, m_f, edf_f = out["feeder"]
    assert m_f["revenue"] == pytest.approx(3.3, abs=1e-6) and edf_f["revenue"] == pytest.approx(3.3, abs=1e-6)
    assert plan_f.session_bound_revenue == pytest.approx(3.3, abs=1e-6)
