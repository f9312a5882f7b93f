"""The offline plan and both upper bounds with a stationary battery (issue 20): the battery's charge, discharge and
stored energy in the plan's MILP and in the LP bound, the battery as a block of its own in the session bound; the
plan's replay runs the battery as planned with zero violations, and no controller earns more than the bound."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid import offline as P
from cps_lirl.domains.evgrid import offline_model
from cps_lirl.domains.evgrid.battery import Battery
from cps_lirl.domains.evgrid.bounds import session_bound
from cps_lirl.domains.evgrid.controllers import EDFPolicy
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.offline_model import BATTERY, battery_margin_kw, battery_path
from cps_lirl.domains.evgrid.station import parse_station
from cps_lirl.errors import ConfigError
from cps_lirl.registry import POLICIES
from tests.test_evgrid_battery import BATTERY as BATTERY_BLOCK
from tests.test_evgrid_der import noon_env
from tests.test_evgrid_env import day, write_sessions
from tests.test_evgrid_outcomes import hourly_station

_spec = importlib.util.spec_from_file_location("make_user_station",
                                               Path(__file__).resolve().parents[1] / "scripts" / "make_user_station.py")
mus = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mus)

#: the hand-worked day's battery: 10 kW, 40 kWh, empty at the start, one-way efficiency 0.9
HAND_BATTERY = {"bus": "lv", "power_kw": 10, "energy_kwh": 40, "soc_initial": 0.0, "soc_min": 0.0, "soc_max": 1.0,
                "efficiency": 0.81}


def _hand_env(tmp_path: Path, battery: dict | None) -> EVGridEnv:
    """One-hour steps, tariff 0.4 except 0.1 in hour 11, price 0.5; one car 12:00-13:00 wanting 11 kWh at 11 kW."""
    st = hourly_station()
    st["tariff"]["price_per_kwh_by_hour"] = [0.4] * 11 + [0.1] + [0.4] * 12
    if battery is not None:
        st["battery"] = battery
    path = tmp_path / ("hand_b.json" if battery else "hand.json")
    path.write_text(json.dumps(st))
    car = [{"session_id": "A", "arrival": 720, "departure": 780, "energy_kwh": 11.0, "max_power_kw": 11,
            "connector": "type2"}]
    return EVGridEnv(path, sessions=write_sessions(tmp_path / "hand.csv", car))


def _replayed(env: EVGridEnv, time_limit: float = 5.0) -> tuple[dict, P.OfflinePlan, EVGridEnv]:
    pol = POLICIES.build("offline-plan", time_limit=time_limit)
    m = day(env, pol, 0)
    return m, pol.plan, env


def _check_replay(m: dict, plan: P.OfflinePlan, env: EVGridEnv) -> None:
    """Zero violations; the replay earns the plan's objective; its battery ran the plan's powers."""
    assert m["violations"] == 0
    assert m[plan.objective] == pytest.approx(plan.objective_value, rel=1e-7, abs=1e-6)
    assert m[plan.objective] <= plan.bound_revenue + 1e-9
    if plan.status != "fallback-edf":
        H = env.horizon
        planned = np.zeros(H)
        for (c, t), p in plan.power.items():
            if c == BATTERY:
                planned[t] = p
        ran = np.array([env._battery.records.get(t, (0.0, 0.0))[0] for t in range(H)])
        assert np.allclose(ran, planned, atol=1e-7)
        assert m["battery_savings"] == pytest.approx(plan.battery_savings, abs=1e-6)


# -- a hand-worked day ------------------------------------------------------------------------------------------
def test_hand_worked_arbitrage_day(tmp_path):
    """By hand: the car's 11 kWh sell at 0.5 (5.5). Without a battery they are bought at 0.4 (4.4): revenue 1.1.
    With it the battery charges at its 10 kW in the cheap hour 11 (cost 1.0) and stores 0.9 x 10 = 9 kWh, then
    discharges them in hour 12 beside the car: 9 x 0.9 = 8.1 kW reach the grid side, so the station buys only
    11 - 8.1 = 2.9 kWh at 0.4 (1.16): revenue 5.5 - 1.0 - 1.16 = 3.34, the battery saving 8.1 x 0.4 - 1.0 = 2.24.
    Charging at 0.4 to discharge at 0.4 loses 19% and a larger discharge needs more than the cheap hour stores,
    so this is the only optimum: SoC 0 until 11:00, 9/40 = 0.225 after hour 11, 0 after hour 12."""
    m0, plan0, _ = _replayed(_hand_env(tmp_path, None))
    assert plan0.objective_value == pytest.approx(1.1, abs=1e-9)
    m, plan, env = _replayed(_hand_env(tmp_path, HAND_BATTERY))
    _check_replay(m, plan, env)
    assert plan.status == "optimal"
    assert plan.objective_value == pytest.approx(3.34, abs=1e-7)
    assert plan.battery_savings == pytest.approx(2.24, abs=1e-7)
    battery = {t: p for (c, t), p in plan.power.items() if c == BATTERY}
    assert battery.keys() == {11, 12}
    assert battery[11] == pytest.approx(10.0, abs=1e-7) and battery[12] == pytest.approx(-8.1, abs=1e-7)
    soc = [env._battery.records[t][1] for t in range(24)]
    assert np.allclose(soc, [0.0] * 11 + [0.225] + [0.0] * 12, atol=1e-9)
    # both bounds see the arbitrage (without the battery they would stop at 1.1 + the tie-break bonus)
    assert plan.session_bound_revenue == pytest.approx(3.34, abs=1e-6)
    assert plan.lp_bound_revenue >= 3.34 - 1e-9
    assert plan.bound_revenue == pytest.approx(3.34, abs=1e-6)


def test_a_solve_that_charges_and_discharges_at_once_is_refitted_one_way(tmp_path, monkeypatch, caplog):
    """The env's battery has one signed power per step; the model's split lets a solve charge and discharge at
    once. Forced here: every solve but the refits comes back with 2 kW of charge and 1 kW of discharge added at
    03:00 (its energy rows no longer hold; run as planned, the extra kW would cost 0.4 and leave 3.34 - 0.4). The
    plan refits such a point one way (the net's direction fixed, the powers re-optimised) and ends at the
    hand-worked optimum, its replay exact."""
    seen: dict = {}
    real_build, real_highs = P._build_model, P._highs

    def build(*a, **k):
        seen["mdl"] = real_build(*a, **k)
        return seen["mdl"]

    def highs(cost, integrality, ub, *a, **k):
        r = real_highs(cost, integrality, ub, *a, **k)
        mdl = seen["mdl"]
        refit = ub[mdl.bat_c[3]] == 0.0 or ub[mdl.bat_d[3]] == 0.0  # one_way's LP: one direction closed at 03:00
        if r.x is not None and not refit:
            r.x = r.x.copy()
            r.x[mdl.bat_c[3]] += 2.0
            r.x[mdl.bat_d[3]] += 1.0
        return r

    monkeypatch.setattr(P, "_build_model", build)
    monkeypatch.setattr(P, "_highs", highs)
    with caplog.at_level("DEBUG", logger="cps_lirl.domains.evgrid.offline"):
        m, plan, env = _replayed(_hand_env(tmp_path, HAND_BATTERY))
    assert any("refitted one way" in r.getMessage() for r in caplog.records)
    _check_replay(m, plan, env)
    assert plan.objective_value == pytest.approx(3.34, abs=1e-7)
    assert {t for (c, t) in plan.power if c == BATTERY} == {11, 12}


def test_battery_path_clips_as_the_env_does():
    """The replay's battery: a planned power beyond the step's range (from the energy the env has then) is cut to
    it, and the energy follows the efficiency split each way."""
    b = Battery("lv", 10.0, 40.0, soc_initial=0.0, soc_min=0.0, soc_max=1.0, efficiency=0.81)
    done, before = battery_path(b, np.array([10.0, -20.0, -5.0, 10.0]), 1.0)
    assert done == pytest.approx([10.0, -8.1, 0.0, 10.0])  # 9 kWh stored deliver 8.1 kW; then it is empty
    assert before == pytest.approx([0.0, 9.0, 0.0, 0.0])
    # the least |S| bound the margins ever give it: at 10 kW for an hour its 40 kWh never limit it
    assert battery_margin_kw(b, 1.0) == 10.0
    assert battery_margin_kw(b, 100.0) == pytest.approx(40.0 / (100.0 * (0.9 + 1 / 0.9)))


# -- a transformer-limited day: the battery lets more energy through -----------------------------------------------
def test_tight_transformer_day_replays_and_bounds_every_controller(tmp_path, monkeypatch):
    """15 kVA for two 11 kW chargers (tests/test_evgrid_der.py's noon day): the battery at the transformer's bus,
    discharging beside the cars, raises what they can draw. The plan's replay has zero violations and runs the
    planned battery powers; it earns at least EDF with either battery rule, and the bound is above the plan, EDF
    and random latents. The same input gives the same plan (the MILPs' clock cap lifted, as in
    tests/test_evgrid_offline.py: node limits only)."""
    monkeypatch.setattr(offline_model, "CLOCK_CAP", 1000.0)
    env = noon_env(tmp_path, 15.0, battery=BATTERY_BLOCK)
    m, plan, env = _replayed(env)
    _check_replay(m, plan, env)
    again = _replayed(noon_env(tmp_path, 15.0, battery=BATTERY_BLOCK))[1]
    assert again.plug == plan.plug and again.power.keys() == plan.power.keys()
    assert all(again.power[k] == pytest.approx(v, abs=1e-9) for k, v in plan.power.items())
    m0, plan0, _ = _replayed(noon_env(tmp_path, 15.0))
    assert m["energy_delivered_kwh"] > m0["energy_delivered_kwh"] + 1.0  # the battery made room for the cars
    for rule in ("idle", "price"):
        e = day(noon_env(tmp_path, 15.0, battery=BATTERY_BLOCK), EDFPolicy(battery=rule), 0)
        assert e["violations"] == 0
        assert e["revenue"] <= m["revenue"] + 1e-6 <= plan.bound_revenue + 2e-6
    for seed in range(2):
        r = day(noon_env(tmp_path, 15.0, battery=BATTERY_BLOCK), POLICIES.build("random"), seed)
        assert r["violations"] == 0 and r["revenue"] <= plan.bound_revenue + 1e-9


@pytest.mark.parametrize("k", [0, 1, 2])
def test_generated_battery_stations(tmp_path, k):
    """Generated stations (scripts/make_user_station.py's family, 12 sessions) with a battery; the third with a
    demand charge and a session fee (net_revenue)."""
    station, rows, sp, cp = _family_battery(tmp_path, k, 12)
    _check_family(sp, cp, time_limit=5.0)


def test_session_bound_every_round_is_a_bound(tmp_path):
    """With a battery every round's L is an upper bound: each stays above the plan's objective, and the lowest
    (the reported bound) is the last master's value at convergence."""
    station, rows, sp, cp = _family_battery(tmp_path, 1, 12)
    env = EVGridEnv(sp, sessions=str(cp))
    env.reset(seed=0)
    plan = P.solve_offline(env, time_limit=5.0)
    sb = session_bound(env, objective=plan.objective)
    assert all(h >= plan.objective_value - 1e-6 for h in sb.history)
    assert sb.bound == min(sb.history)
    if sb.converged:
        assert sb.bound == pytest.approx(sb.master, rel=1e-6, abs=1e-6)


def _family_battery(tmp_path: Path, k: int, n_rows: int | None) -> tuple[dict, list, Path, Path]:
    """Family member ``k`` with a battery (at the AC cable's end for odd ``k``, at the transformer otherwise; three
    sizes in turn); every third with a demand charge and a session fee. Where the station's base load no longer
    fits beside every charger and the battery at full power (a battery widens the transformer's facet set), the
    battery's power is halved, at most three times, then the base load scaled by 0.8 until it fits (as the
    family's own builder scales it)."""
    station, rows = mus.family_case(k)
    bus = "ac" if k % 2 and any(ln["to"] == "ac" for ln in station["grid"]["lines"]) else "lv"
    power = float([20, 50, 30][k % 3])
    for _ in range(40):
        station["battery"] = {"bus": bus, "power_kw": power, "energy_kwh": [40, 100, 60][k % 3], "soc_initial": 0.5}
        try:
            parse_station(station)
            break
        except ConfigError:
            if power > [20, 50, 30][k % 3] / 8:
                power /= 2
            else:
                load = station["base_load"]
                load["kw_by_hour"] = [0.8 * v for v in load["kw_by_hour"]]
    else:
        raise AssertionError(f"family member {k} takes no battery")
    if k % 3 == 2:
        station["tariff"].update({"demand_charge_per_kw": 5.0, "session_fee": 1.0})
    rows = rows if n_rows is None else rows[:n_rows]
    sp = tmp_path / f"fb{k}.json"
    sp.write_text(json.dumps(station))
    return station, rows, sp, mus.write_csv(tmp_path / f"fb{k}.csv", rows)


def _check_family(sp: Path, cp: Path, time_limit: float) -> None:
    env = EVGridEnv(sp, sessions=str(cp))
    m, plan, env = _replayed(env, time_limit)
    assert plan.status in P.STATUSES
    _check_replay(m, plan, env)
    obj = plan.objective
    best_edf = -np.inf
    for rule in ("idle", "price"):
        e = day(EVGridEnv(sp, sessions=str(cp)), EDFPolicy(battery=rule), 0)
        assert e["violations"] == 0 and e[obj] <= plan.bound_revenue + 1e-6
        best_edf = max(best_edf, e[obj])
    assert m[obj] >= best_edf - 1e-6  # the plan starts from the better EDF day and is never worse
    assert plan.edf_value == pytest.approx(best_edf, abs=1e-9)
    assert 0.0 <= plan.gap <= 1.0


@pytest.mark.slow
@pytest.mark.parametrize("case", ["user-40"] + [f"family-{k}" for k in range(12)])
def test_battery_plan_on_the_family(tmp_path, case):
    """Full-size days: the analyst's station of 40 sessions with a 50 kW / 100 kWh battery at its transformer,
    and 12 generated stations and days (weak cables, tight transformers, few chargers) with one; every property
    of the fast tests."""
    if case == "user-40":
        station, rows = mus.user_case(seed=0)
        station["battery"] = dict(BATTERY_BLOCK, bus=station["grid"]["transformer"]["lv_bus"])
        sp = tmp_path / "user.json"
        sp.write_text(json.dumps(station))
        cp = mus.write_csv(tmp_path / "user.csv", rows)
    else:
        _, _, sp, cp = _family_battery(tmp_path, int(case.split("-")[1]), None)
    _check_family(sp, cp, time_limit=5.0)


# -- without a battery nothing changed ----------------------------------------------------------------------------
def test_no_battery_numbers_are_those_before_the_battery(tmp_path, monkeypatch):
    """A station without a battery builds the model it built before (the battery's columns and rows exist only with
    one): the numbers the code before the battery (commit b6e9316) computed on the analyst's station with 12
    sessions, stored here: LP bound 73.5654529632001, session bound and optimal plan 64.551232666667 (to 1e-7, the
    LPs' tolerance). The MILPs' wall-clock cap is lifted as in tests/test_evgrid_offline.py (node limits only)."""
    monkeypatch.setattr(offline_model, "CLOCK_CAP", 1000.0)
    station, rows = mus.user_case(seed=1, n_sessions=12)
    sp = tmp_path / "u12.json"
    sp.write_text(json.dumps(station))
    env = EVGridEnv(sp, sessions=str(mus.write_csv(tmp_path / "u12.csv", rows)))
    env.reset(seed=0)
    plan = P.solve_offline(env, time_limit=10.0)
    assert plan.lp_bound_revenue == pytest.approx(73.5654529632001, rel=1e-7)
    assert plan.session_bound_revenue == pytest.approx(64.55123266666666, rel=1e-7)
    assert plan.status == "optimal" and plan.objective_value == pytest.approx(64.55123266666664, rel=1e-7)
    assert not any(c == BATTERY for c, _ in plan.power)
    pol = POLICIES.build("offline-plan")
    pol.plan = plan
    assert not np.isfinite(plan.battery_savings) and "offline/plan_battery_savings" not in pol.episode_info()
