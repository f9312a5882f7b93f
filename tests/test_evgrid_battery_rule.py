"""``edf`` / ``llf`` with a stationary battery (issue 20): ``--policy-opt battery=idle|price``; ``price`` charges in the
day's cheapest third of step tariffs, discharges up to the station's purchase in the dearest third, through the
projection (cps_lirl/domains/evgrid/controllers.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid.controllers import EDFPolicy, LLFPolicy, tariff_thirds
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.errors import ConfigError
from cps_lirl.registry import POLICIES
from tests.test_evgrid_battery import BATTERY
from tests.test_evgrid_env import write_sessions
from tests.test_evgrid_outcomes import hourly_station

#: 24 one-hour steps: 0.10 from 00:00, 0.20 from 08:00, 0.40 from 16:00
SPREAD = [0.1] * 8 + [0.2] * 8 + [0.4] * 8
#: two cars 16:00-22:00 wanting 44 kWh each (four hours at 11 kW) on the two 11 kW chargers
EVENING = [{"session_id": k, "arrival": 960, "departure": 1320, "energy_kwh": 44.0, "max_power_kw": 11,
            "connector": "type2"} for k in "AB"]


def _env(tmp_path, tariff=SPREAD) -> EVGridEnv:
    st = hourly_station()
    st["tariff"]["price_per_kwh_by_hour"] = list(tariff)
    st["battery"] = BATTERY  # 50 kW, 100 kWh, SoC 0.5 in [0.1, 0.9], round trip 0.95
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    return EVGridEnv(path, sessions=write_sessions(tmp_path / "day.csv", EVENING))


def _day(env: EVGridEnv, policy) -> tuple[dict, np.ndarray, np.ndarray]:
    """One day: the metrics, the battery's power and the chargers' total power per step."""
    policy.reset(env, 0)
    obs, _ = env.reset(seed=0)
    pb, pc = np.zeros(env.horizon), np.zeros(env.horizon)
    done = False
    while not done:
        t = env.state.t
        obs, _, done, _, info = env.step(policy.act(env, obs))
        assert info["cost"] == 0
        pb[t], pc[t] = info["battery_kw"], info["power_kw"]
    return info["episode_metrics"], pb, pc


def test_tariff_thirds():
    # 288 sorted steps, 96 of each price: the 1/3-quantile sits at 287 / 3 = 95.67 (between the 96th 0.1 and the
    # first 0.2), the 2/3-quantile at 191.33 (between the last 0.2 and the first 0.4)
    assert tariff_thirds(np.repeat(SPREAD, 12)) == pytest.approx((0.1 + (287 / 3 - 95) * 0.1,
                                                                 0.2 + (574 / 3 - 191) * 0.2))
    lo, hi = tariff_thirds(SPREAD)
    assert 0.1 < lo < 0.2 < hi < 0.4
    assert tariff_thirds([0.3] * 24) == (0.3, 0.3)  # flat: neither third


@pytest.mark.parametrize("policy", [EDFPolicy, LLFPolicy])
def test_price_charges_cheap_discharges_dear_and_saves(tmp_path, policy):
    env = _env(tmp_path)
    b = env.station.battery
    idle, pb0, pc0 = _day(env, policy())
    price, pb, pc = _day(env, policy(battery="price"))
    assert idle["battery_kwh_in"] == idle["battery_kwh_out"] == 0 and np.all(pb0 == 0)
    assert price["violations"] == 0 and price["violations/battery_soc"] == 0
    # cheap hours: it charges from SoC 0.5 to 0.9 (41.04 kW fill it in the first hour), then rests full; middle
    # hours idle
    assert pb[0] == pytest.approx((b.e_max - b.e_initial) / (b.eta * env.dt_h), rel=1e-6) and np.all(pb[:8] >= 0)
    assert np.sum(pb[:8]) * b.eta == pytest.approx(b.e_max - b.e_initial, rel=1e-6)
    assert np.all(pb[8:16] == 0)
    # dear hours: it discharges, never beyond what the chargers draw, until SoC 0.1
    assert np.all(pb[16:] <= 0) and np.all(-pb[16:] <= pc[16:] + 1e-9) and pb[16] == pytest.approx(-22.0, rel=1e-6)
    assert price["battery_soc_end"] == pytest.approx(b.soc_min, abs=1e-6)
    # the cars get the same powers as with the battery idle; the money it moved is its saving, by hand
    assert np.allclose(pc, pc0) and price["energy_delivered_kwh"] == pytest.approx(idle["energy_delivered_kwh"])
    bought = np.sum(pb[:8]) * 0.1
    offset = -np.sum(pb[16:]) * 0.4
    assert price["battery_savings"] == pytest.approx(offset - bought, rel=1e-6) and price["battery_savings"] > 5.0
    assert price["revenue"] == pytest.approx(idle["revenue"] + price["battery_savings"], rel=1e-9)


def test_a_flat_tariff_leaves_it_idle(tmp_path):
    m, pb, _ = _day(_env(tmp_path, [0.2] * 24), EDFPolicy(battery="price"))
    assert np.all(pb == 0) and m["battery_savings"] == 0


def test_the_option_is_checked():
    assert POLICIES.build("edf", battery="price").battery == "price"
    assert POLICIES.build("llf").battery == "idle"
    with pytest.raises(ConfigError) as e:
        POLICIES.build("edf", battery="arbitrage")
    assert "battery" in str(e.value) and "idle, price" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(ConfigError):
        EDFPolicy(battery="max")
