"""PV on the EV station's feeder (issue 20): the station file's ``pv`` block, a negative load in the projection's
rows and in the checker's power flow; it frees headroom (a transformer-limited day delivers more energy)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cps_lirl.domains.evgrid.controllers import EDFPolicy
from cps_lirl.domains.evgrid.der import PV_PROFILES
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.errors import ConfigError
from cps_lirl.registry import POLICIES
from tests.test_evgrid_env import day, write_sessions
from tests.test_evgrid_outcomes import hourly_station

#: two cars 12:00-14:00 wanting 22 kWh each (2 h at 11 kW) on the two 11 kW chargers
NOON = [{"session_id": k, "arrival": 720, "departure": 840, "energy_kwh": 22.0, "max_power_kw": 11,
         "connector": "type2"} for k in "AB"]


def noon_env(tmp_path, kva: float = 15.0, **blocks) -> EVGridEnv:
    """The hourly test station at ``kva`` with the optional blocks given (``pv=...``, ``battery=...``; None: left
    out), replaying the two :data:`NOON` cars."""
    st = hourly_station(kva=kva)
    st.update({k: v for k, v in blocks.items() if v is not None})
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    return EVGridEnv(path, sessions=write_sessions(tmp_path / "day.csv", NOON))


def _env(tmp_path, pv=None, kva: float = 15.0) -> EVGridEnv:
    return noon_env(tmp_path, kva, pv=pv)


def test_clear_sky_profile():
    p = PV_PROFILES["clear_sky"]
    assert p[:6].sum() == 0 and p[20:].sum() == 0 and p.max() <= 1.0
    assert p[12] == pytest.approx(math.sin(math.pi * 6.5 / 14))
    assert np.allclose(p[6:20], p[6:20][::-1])  # symmetric about 13:00


def test_pv_raises_the_headroom_of_a_transformer_limited_day(tmp_path):
    """15 kVA for two 11 kW chargers: without PV the transformer binds (about 14.5 kW of 22); with a 12 kWp plant
    at the chargers' bus (11.9 kW at 12:00, 11.6 kW at 13:00) both cars get their 22 kWh."""
    m0 = day(_env(tmp_path), EDFPolicy(), 0)
    m1 = day(_env(tmp_path, {"bus": "ac", "kwp": 12}), EDFPolicy(), 0)
    assert m0["violations"] == 0 and m1["violations"] == 0
    assert m0["energy_delivered_kwh"] < 30.0 and m0["peak_transformer_loading"] > 0.95
    assert m1["energy_delivered_kwh"] == pytest.approx(44.0, abs=1e-6)
    assert m1["peak_import_kw"] < m0["peak_import_kw"]


def test_pv_is_a_negative_load_in_the_checker(tmp_path):
    env = _env(tmp_path, {"bus": "ac", "kwp": 12})
    st = env.station
    chk = st.grid.check(12, np.zeros(env.R))  # no base load: the transformer exports the plant's output
    pv_kw = 12 * PV_PROFILES["clear_sky"][12]
    assert chk.transformer_kw < 0
    assert -chk.transformer_kw == pytest.approx(pv_kw, rel=1e-2)  # less the losses (the 15 kVA transformer's r 1%)
    assert -chk.transformer_kw < pv_kw
    assert chk.v_max > st.v0  # the plant lifts its bus above the slack
    assert st.pv.power_kw[12] == pytest.approx(pv_kw)
    # with PV the projection writes a lower-band row at every bus, not only at the leaves
    assert sum(k[0] == "voltage" for k in st.grid.kind) == len(st.bus_names) - 1


@pytest.mark.parametrize("seed", [0, 1])
def test_random_latents_stay_feasible_with_pv(seed):
    env = EVGridEnv("evgrid/default", horizon=72,
                    station_opt={"pv": {"bus": "lv", "kwp": 120, "profile": [0.9, 0.6, 0.3, 0.0] * 6}})
    m = day(env, POLICIES.build("random"), seed)
    assert m["decisions"] > 0 and m["violations"] == 0


@pytest.mark.parametrize("pv,needle", [
    ({"bus": "nowhere", "kwp": 5}, "field 'pv.bus' is 'nowhere'"),
    ({"bus": "ac", "kwp": -1}, "field 'pv.kwp' is -1"),
    ({"bus": "ac", "kwp": 5, "profile": "cloudy"}, "field 'pv.profile' is 'cloudy'"),
    ({"bus": "ac", "kwp": 5, "profile": [0.5] * 23}, "field 'pv.profile' has 23 entries"),
    ({"bus": "ac", "kwp": 5, "profile": [1.5] * 24}, "field 'pv.profile[0]' is 1.5"),
    ({"bus": "ac", "kwp": 5, "tilt": 30}, "field 'pv.tilt' is not a field of pv"),
])
def test_bad_pv_blocks_are_one_line_errors(pv, needle):
    st = hourly_station()
    st["pv"] = pv
    with pytest.raises(ConfigError) as err:
        parse_station(st)
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_a_plant_that_lifts_the_voltage_above_the_band_is_refused():
    st = hourly_station(kva=1000.0)
    st["grid"]["lines"][0].update(r_ohm=0.08, x_ohm=0.02)
    st["pv"] = {"bus": "ac", "kwp": 150}
    with pytest.raises(ConfigError, match=r"field 'pv.kwp' raises bus ac to 1\.0[5-9]\d* pu at \d\d\.00 h"):
        parse_station(st)


def test_a_plant_that_exports_more_than_the_transformer_carries_is_refused():
    st = hourly_station(kva=15.0)
    st["pv"] = {"bus": "ac", "kwp": 20}
    with pytest.raises(ConfigError, match=r"net of the pv block's output\) leaves no room on the transformer"):
        parse_station(st)
