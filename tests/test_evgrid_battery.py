"""A stationary battery at the EV station (issue 20): the station file's ``battery`` block, one more variable of the
projection's power block in the same grid rows, its state of charge, the checker's battery rows and its money."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cps_lirl.domains.evgrid.battery import Battery, BatteryLedger, parse_battery
from cps_lirl.domains.evgrid.controllers import EDFPolicy, LLFPolicy
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.spec import violation_excess
from cps_lirl.domains.evgrid.station import apply_station_opts, parse_station, resolve_station
from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import HybridAction
from tests.test_evgrid_env import day, write_sessions
from tests.test_evgrid_der import NOON, noon_env
from tests.test_evgrid_outcomes import hourly_station

BATTERY = {"bus": "lv", "power_kw": 50, "energy_kwh": 100, "soc_initial": 0.5, "soc_min": 0.1, "soc_max": 0.9,
           "efficiency": 0.95, "power_factor": 1.0}
def _noon_env(tmp_path, battery=None, kva: float = 15.0) -> EVGridEnv:
    return noon_env(tmp_path, kva, battery=battery)


# -- the block ---------------------------------------------------------------------------------------------
def test_the_block_is_parsed_with_its_defaults():
    b = parse_battery("s", {"bus": "lv", "power_kw": 20, "energy_kwh": 40}, ["grid", "lv", "ac"])
    assert b == Battery("lv", 20.0, 40.0, 0.5, 0.1, 0.9, 0.95, 1.0)
    assert b.eta == pytest.approx(math.sqrt(0.95))
    assert parse_battery("s", None, ["grid", "lv"]) is None


def test_station_opt_reaches_the_battery_fields():
    st = apply_station_opts(resolve_station("evgrid/default"), [f"battery={json.dumps(BATTERY)}"])
    assert st.battery.power_kw == 50 and st.grid.n_cols == st.n_chargers + 1
    st2 = apply_station_opts(st, ["battery.power_kw=80"])
    assert st2.battery.power_kw == 80.0 and st2.battery.energy_kwh == 100.0
    with pytest.raises(ConfigError, match=r"field 'battery.power_kw' is 0 \(allowed: a number in \(0, inf\]\)"):
        apply_station_opts(st, ["battery.power_kw=0"])
    with pytest.raises(ConfigError, match=r"'battery.capacity' has 'capacity', not a field of battery"):
        apply_station_opts(st, ["battery.capacity=3"])


@pytest.mark.parametrize("change,needle", [
    ({"bus": "nowhere"}, "field 'battery.bus' is 'nowhere' (allowed: lv, ac)"),
    ({"bus": "grid"}, "field 'battery.bus' is 'grid'"),
    ({"power_kw": 0}, "field 'battery.power_kw' is 0 (allowed: a number in (0, inf])"),
    ({"energy_kwh": "big"}, "field 'battery.energy_kwh' is 'big', not a number"),
    ({"soc_min": 0.5, "soc_max": 0.4}, "field 'battery.soc_max' is 0.4 (allowed: a number in (0.5, 1])"),
    ({"soc_initial": 0.95}, "field 'battery.soc_initial' is 0.95 (allowed: a number in [0.1, 0.9])"),
    ({"efficiency": 0}, "field 'battery.efficiency' is 0 (allowed: a number in (0, 1])"),
    ({"efficiency": 1.1}, "field 'battery.efficiency' is 1.1"),
    ({"power_factor": 0.3}, "field 'battery.power_factor' is 0.3 (allowed: a number in [0.5, 1])"),
    ({"chemistry": "LFP"}, "field 'battery.chemistry' is not a field of battery"),
])
def test_bad_battery_blocks_are_one_line_errors(change, needle):
    st = hourly_station()
    st["battery"] = {**BATTERY, "bus": "ac", **change}
    with pytest.raises(ConfigError) as err:
        parse_station(st)
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_a_factor_whose_angles_leave_the_half_plane_is_refused():
    """A charging battery at pf 0.8 draws kvar (angle 36.9 deg); discharging it delivers them (-143.1 deg). With a PV
    plant that absorbs kvar while exporting (angle above 90 deg) the powers span more than a half-plane."""
    st = hourly_station()
    st["pv"] = {"bus": "ac", "kwp": 5, "power_factor": 0.9}
    st["battery"] = {**BATTERY, "bus": "ac", "power_factor": 0.8}
    with pytest.raises(ConfigError, match=r"field 'battery.power_factor' is 0.8: the power-factor angles"):
        parse_station(st)


# -- state of charge and money ------------------------------------------------------------------------------
def test_soc_by_hand():
    """10 kW for one 5-minute step at one-way efficiency 0.95 (round trip 0.9025): 10 x 5/60 x 0.95 = 0.7917 kWh
    stored; discharging 10 kW for the step spends 10 x 5/60 / 0.95 = 0.8772 kWh."""
    b = Battery("lv", 50.0, 100.0, efficiency=0.95 ** 2)
    dt = 5 / 60
    assert b.energy_after(50.0, 10.0, dt) - 50.0 == pytest.approx(0.791667, abs=1e-6)
    assert 50.0 - b.energy_after(50.0, -10.0, dt) == pytest.approx(0.877193, abs=1e-6)
    # this step's range: charging until 90 kWh, discharging until 10 kWh (both at most 50 kW)
    assert b.bounds(50.0, dt) == pytest.approx((-50.0, 50.0))
    lb, ub = b.bounds(89.9, dt)
    assert ub == pytest.approx(0.1 / (0.95 * dt)) and b.energy_after(89.9, ub, dt) == pytest.approx(90.0)
    lb, ub = b.bounds(10.05, dt)
    assert lb == pytest.approx(-0.05 * 0.95 / dt) and b.energy_after(10.05, lb, dt) == pytest.approx(10.0)
    assert b.bounds(90.0, dt)[1] == 0.0 and b.bounds(10.0, dt)[0] == 0.0


def test_a_discharge_offsets_the_purchase_and_never_earns_beyond_it():
    led = BatteryLedger.new(Battery("lv", 50.0, 100.0))
    # the chargers draw 30 kW for an hour at 0.2: discharging 20 kW saves 20 kWh x 0.2
    assert led.execute(0, -20.0, 30.0, 1.0, 0.2) == pytest.approx(-4.0)
    # they draw 5 kW: a 20 kW discharge saves only the 5 kW it offsets (the rest is exported, unpaid)
    assert led.execute(1, -20.0, 5.0, 1.0, 0.2) == pytest.approx(-1.0)
    # charging 10 kW beside them costs 10 kWh x 0.2
    assert led.execute(2, 10.0, 5.0, 1.0, 0.2) == pytest.approx(2.0)
    assert led.savings == pytest.approx(4.0 + 1.0 - 2.0)
    assert led.kwh_out == pytest.approx(40.0) and led.kwh_in == pytest.approx(10.0)


def _battery_episode(kva: float, seed: int, horizon: int = 96, hostile: bool = False):
    env = EVGridEnv("evgrid/default", horizon=horizon,
                    station_opt=[f"battery={json.dumps(BATTERY)}", f"transformer.kva={kva}"])
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    e = env.station.battery.e_initial
    pbs, done, info = [], False, {}
    k = 0
    while not done:
        a = rng.uniform(-1, 1, env.action_space.shape)
        if hostile and k % 4 == 1:
            a[rng.integers(0, len(a), 3)] = rng.choice([np.nan, np.inf, -np.inf, 1e9])
        k += 1
        _, _, done, _, info = env.step(a)
        pb = info["battery_kw"]
        e = env.station.battery.energy_after(e, pb, env.dt_h)
        assert env.state.battery_kwh == pytest.approx(e, abs=1e-9)  # the SoC follows the executed power
        pbs.append(pb)
    return env, info["episode_metrics"], np.array(pbs), e


@pytest.mark.parametrize("kva,seed,hostile", [(250.0, 0, False), (250.0, 1, True), (315.0, 2, False)])
def test_every_projected_action_is_feasible_under_the_checker(kva, seed, hostile):
    env, m, pbs, e = _battery_episode(kva, seed, hostile=hostile)
    assert m["violations"] == 0 and m["decisions"] == 96  # every step is a decision with a battery
    assert m["violations/battery_power"] == 0 and m["violations/battery_soc"] == 0
    assert m["max_excess/battery_soc_kwh"] == 0 and m["max_excess/battery_power_kw"] == 0
    assert pbs.min() < -1.0 and pbs.max() > 1.0  # it charged and discharged
    b = env.station.battery
    assert b.e_min - 1e-6 <= e <= b.e_max + 1e-6
    assert m["battery_soc_end"] == pytest.approx(e / b.energy_kwh)
    dt = env.dt_h
    assert m["battery_kwh_in"] == pytest.approx(float(np.sum(np.maximum(pbs, 0)) * dt))
    assert m["battery_kwh_out"] == pytest.approx(float(-np.sum(np.minimum(pbs, 0)) * dt))


def test_a_discharge_raising_a_weak_feeder_above_the_band_is_cut(tmp_path):
    """A 150 kW battery at the end of a weak cable (0.5 pu resistance on the 1000 kVA base) would lift its bus to
    about 1.07 pu discharging at full power with no load: the upper-band rows keep the exact voltage within 1.05."""
    st = hourly_station(kva=1000.0)
    st["grid"]["lines"][0].update(r_ohm=0.08, x_ohm=0.02)
    st["battery"] = {**BATTERY, "bus": "ac", "power_kw": 150, "energy_kwh": 600}
    env = EVGridEnv(parse_station(st), sessions=write_sessions(tmp_path / "day.csv", NOON))  # no car before noon
    chk = env.station.grid.check(0, np.append(np.zeros(env.R), -150.0))
    assert chk.v_max > 1.05  # the uncut discharge
    env.reset(seed=0)
    z = np.zeros(env.action_space.shape)
    z[-1] = -1.0  # discharge at full power
    _, _, _, _, info = env.step(z)
    assert info["violations"]["voltage"] == 0 and info["cost"] == 0
    assert -150.0 < info["battery_kw"] < -20.0
    assert env.spec_logic.grid.check(0, np.append(np.zeros(env.R), info["battery_kw"])).v_max <= 1.05 * (1 + 1e-7)


def test_a_discharging_battery_lets_more_car_power_through_a_tight_transformer(tmp_path):
    """15 kVA for two 11 kW cars at noon: the transformer binds at about 14.5 kW of 22. A 10 kW battery at the
    chargers' bus, discharging, frees its power on the same row: the cars get more in the same state."""
    plain = _noon_env(tmp_path)
    bat = _noon_env(tmp_path, {**BATTERY, "bus": "ac", "power_kw": 10, "energy_kwh": 40})
    for env in (plain, bat):
        env.reset(seed=0)
        while env.state.t < 12:
            env.step(np.zeros(env.action_space.shape))
    assert bat.state.t == plain.state.t == 12
    _, _, _, _, i0 = plain.step(np.zeros(plain.action_space.shape))
    z = np.zeros(bat.action_space.shape)
    z[-1] = -1.0
    _, _, _, _, i1 = bat.step(z)
    assert i0["cost"] == 0 and i1["cost"] == 0
    assert i0["power_kw"] < 15.0 and i1["battery_kw"] < -5.0
    assert i1["power_kw"] > i0["power_kw"] + 5.0


def test_the_money_adds_up(tmp_path):
    env, m, pbs, _ = _battery_episode(250.0, 3, horizon=72)
    cars = sum(r.revenue for r in env.car_rows())
    assert m["revenue"] == pytest.approx(cars + m["battery_savings"], abs=1e-6)
    files = {p.name: p for p in env.export_record(tmp_path)}
    with files["feeder.csv"].open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 72 and float(rows[-1]["battery_soc"]) == pytest.approx(m["battery_soc_end"], abs=1e-7)
    assert np.allclose([float(r["battery_kw"]) for r in rows], pbs, atol=1e-6)
    with files["revenue_by_hour.csv"].open() as f:
        hours = list(csv.DictReader(f))
    assert sum(float(h["net_revenue"]) for h in hours) == pytest.approx(m["net_revenue"], abs=1e-4)
    with files["revenue_by_charger.csv"].open() as f:
        ch = list(csv.DictReader(f))
    assert ch[-1]["charger"] == "battery" and float(ch[-1]["net_revenue"]) == pytest.approx(m["battery_savings"],
                                                                                            abs=1e-5)
    assert sum(float(r["net_revenue"]) for r in ch) == pytest.approx(m["net_revenue"], abs=1e-4)
    assert json.loads(files["limits.json"].read_text())["battery"]["efficiency_one_way"] == pytest.approx(
        math.sqrt(0.95))


@pytest.mark.parametrize("policy", [EDFPolicy, LLFPolicy])
def test_rule_controllers_run_with_the_battery_idle(policy):
    env = EVGridEnv("evgrid/default", horizon=96, station_opt=[f"battery={json.dumps(BATTERY)}"])
    m = day(env, policy(), 0)
    assert m["violations"] == 0 and m["energy_delivered_kwh"] > 0
    assert m["battery_kwh_in"] == 0 and m["battery_kwh_out"] == 0 and m["battery_soc_end"] == 0.5


def test_check_env_on_a_battery_station():
    env = EVGridEnv("evgrid/default", horizon=48, station_opt=[f"battery={json.dumps(BATTERY)}"])
    check_env(env, skip_render_check=True)
    assert env.action_space.shape == (13,) and env.observation_space["battery"].shape == (2,)


def test_a_station_without_the_block_is_unchanged():
    """No battery: the 12-entry latent, no battery observation, metric or constraint, the grid's rows over the
    chargers alone (lower-band rows at the leaves only, no upper-band rows)."""
    env = EVGridEnv("evgrid/default", horizon=48)
    g = env.station.grid
    assert env.action_space.shape == (12,) and "battery" not in env.observation_space.spaces
    assert g.n_cols == env.R and g.A_full.shape[1] == env.R
    assert not any(k[0] == "voltage_high" for k in g.kind)
    assert sorted(k[1] for k in g.kind if k[0] == "voltage") == sorted(g.feeder.leaves.tolist())
    m = day(env, EDFPolicy(), 0)
    assert not any("battery" in k for k in m)
    assert "battery_power" not in env.checker.names


def test_the_checker_counts_battery_violations():
    env = EVGridEnv("evgrid/default", horizon=48, station_opt=[f"battery={json.dumps(BATTERY)}"])
    env.reset(seed=0)
    s, R = env.state, env.R
    ok = HybridAction(np.zeros((0, 2), dtype=np.int64), [np.append(np.zeros(R), -20.0)])
    assert env.checker.violations(s, ok)["battery_power"] == 0
    over = HybridAction(ok.pairs, [np.append(np.zeros(R), 60.0)])
    v = env.checker.violations(s, over)
    assert v["battery_power"] == 1 and v["battery_soc"] == 0  # 5 kWh of the 40 left below the top
    s.battery_kwh = 89.5
    v = env.checker.violations(s, over)
    assert v["battery_soc"] == 1  # 60 kW x 5 min x 0.975 = 4.87 kWh > 0.5 kWh
    ex = violation_excess(env.spec_logic, s, over, ["battery_power", "battery_soc"])
    assert ex["battery_power"].amount == pytest.approx(10.0) and ex["battery_power"].unit == "kW"
    assert ex["battery_soc"].amount == pytest.approx(89.5 + 60 / 12 * math.sqrt(0.95) - 90.0)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_latents_on_a_weak_feeder_with_pv_and_battery(tmp_path, seed):
    """A weak cable (0.35 ohm, 32 A), a 20 kVA transformer, a PV plant and a 20 kW battery at the chargers' bus,
    two cars at noon: every random latent's step has zero violations under the exact flow, with the voltage
    driven close to both ends of the band (the battery's discharge lifts it, charging lowers it)."""
    st = hourly_station(kva=20.0)
    st["grid"]["lines"][0].update(r_ohm=0.35, x_ohm=0.05, ampacity_a=32)
    st["pv"] = {"bus": "ac", "kwp": 10}
    st["battery"] = {**BATTERY, "bus": "ac", "power_kw": 20, "energy_kwh": 30}
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    env = EVGridEnv(path, sessions=write_sessions(tmp_path / "day.csv", NOON))
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    done, pbs = False, []
    while not done:
        _, _, done, _, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
        assert info["cost"] == 0, info["violations"]
        pbs.append(info["battery_kw"])
    m = info["episode_metrics"]
    assert m["violations"] == 0 and m["energy_delivered_kwh"] > 0 and min(pbs) < 0 < max(pbs)
    assert m["min_voltage_pu"] < 0.97 and max(r.v_max for r in env._rec_feeder) > 1.03


def test_the_per_charger_view_refuses_a_battery_station_in_one_line():
    from cps_lirl.domains.evgrid.parallel import EVGridParallelEnv

    with pytest.raises(ConfigError, match="battery.*per-charger view"):
        EVGridParallelEnv("evgrid/default", horizon=12, station_opt=[f"battery={json.dumps(BATTERY)}"])
