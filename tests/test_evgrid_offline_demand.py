"""The offline plan prices the demand charge and the session fee (issue 20): it maximises ``net_revenue`` wherever the
station file sets either, its bounds bound the same objective, and with no charge the plan is the energy-margin
plan it always was.

The hand-worked day: two 11 kW chargers, no base load, selling price 0.5, tariff 0.1 / 0.2 / 0.3 in the hours
01:00 / 02:00 / 03:00, so a kWh earns 0.4 / 0.3 / 0.2 there. Car A (01:00-03:00) wants 11 kWh, car B
(01:00-04:00) 5.5 kWh; demand charge 0.2 per kW of the peak. With ``x_t`` the station's kW in hour ``t``:

* energy margin alone: everything at 01:00 (``x_1 = 16.5``), revenue 16.5 x 0.4 = 6.6, peak 16.5 kW,
  net 6.6 - 0.2 x 16.5 = 3.3;
* with the peak priced, for a peak ``P`` in [8.25, 16.5]: ``x_1 = P``, ``x_2 = 16.5 - P``, worth
  ``4.95 + (0.1 - 0.2) P``; for ``P`` in [5.5, 8.25]: ``x_1 = x_2 = P``, ``x_3 = 16.5 - 2P``, worth
  ``3.3 + (0.3 - 0.2) P``: the optimum is ``P = 8.25`` (01:00 and 02:00 at 8.25 kW), revenue 0.7 x 8.25 = 5.775,
  net 5.775 - 0.2 x 8.25 = 4.125, which the session bound reaches. The env prices the exact flow's peak (losses
  included, a little above 8.25), so the replayed net is a little below 4.125.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid import offline as P
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid.groups import charger_groups
from cps_lirl.domains.evgrid.offline_model import _build_model
from cps_lirl.errors import ConfigError
from cps_lirl.registry import POLICIES
from tests.test_evgrid_env import day, write_sessions
from tests.test_evgrid_outcomes import hourly_station

ROWS = [{"session_id": "A", "arrival": 60, "departure": 180, "energy_kwh": 11.0, "max_power_kw": 11,
         "connector": "type2"},
        {"session_id": "B", "arrival": 60, "departure": 240, "energy_kwh": 5.5, "max_power_kw": 11,
         "connector": "type2"}]


def _files(tmp_path, **tariff):
    st = hourly_station()
    st["tariff"]["price_per_kwh_by_hour"] = [0.2, 0.1, 0.2, 0.3] + [0.2] * 20
    st["tariff"].update(tariff)
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    return path, write_sessions(tmp_path / "day.csv", ROWS)


def _plan_day(path, ses, objective=None):
    pol = POLICIES.build("offline-plan", time_limit=5, objective=objective)
    m = day(EVGridEnv(path, sessions=ses, horizon=6), pol, 0)
    return pol, m


def _station_kw(plan) -> dict[int, float]:
    out: dict[int, float] = {}
    for (_, t), p in plan.power.items():
        out[t] = out.get(t, 0.0) + p
    return out


def test_the_plan_prices_the_peak(tmp_path):
    path, ses = _files(tmp_path, demand_charge_per_kw=0.2)
    old, m_old = _plan_day(path, ses, objective="revenue")  # the energy-margin plan (the plan before issue 20's E2)
    new, m_new = _plan_day(path, ses)  # the default objective under a demand charge
    assert old.plan.objective == "revenue" and new.plan.objective == "net_revenue"
    assert new.episode_info()["offline/objective"] == "net_revenue"
    assert m_old["violations"] == 0 and m_new["violations"] == 0
    # by hand (module docstring)
    assert _station_kw(old.plan) == {1: pytest.approx(16.5)}
    kw = _station_kw(new.plan)
    assert kw[1] == pytest.approx(8.25, abs=1e-6) and kw[2] == pytest.approx(8.25, abs=1e-6)
    assert sum(kw.values()) == pytest.approx(16.5, abs=1e-6)
    assert m_old["revenue"] == pytest.approx(6.6, abs=1e-6) and m_new["revenue"] == pytest.approx(5.775, abs=1e-6)
    # the peak falls, the net revenue rises; the plan's figures are its replay's
    assert m_new["peak_import_kw"] < 8.25 * 1.01 < 16.5 < m_old["peak_import_kw"]
    assert m_new["net_revenue"] > m_old["net_revenue"] + 0.8
    assert m_new["net_revenue"] == pytest.approx(5.775 - 0.2 * m_new["peak_import_kw"], abs=1e-9)
    for pol, m in ((old, m_old), (new, m_new)):
        assert m["revenue"] == pytest.approx(pol.plan.objective_revenue, rel=1e-7, abs=1e-6)
        assert m["net_revenue"] == pytest.approx(pol.plan.net_revenue, rel=1e-7, abs=1e-6)
        assert m["peak_import_kw"] == pytest.approx(pol.plan.peak_import_kw, rel=1e-9)
    assert new.plan.objective_value == pytest.approx(m_new["net_revenue"], abs=1e-6)
    # the bounds are on net_revenue: the session bound is the hand-worked optimum; nothing beats the bound
    assert new.plan.session_bound_revenue == pytest.approx(4.125, abs=1e-6)
    assert new.plan.lp_bound_revenue >= new.plan.bound_revenue - 1e-9
    edf = day(EVGridEnv(path, sessions=ses, horizon=6), POLICIES.build("edf"), 0)
    for net in (m_new["net_revenue"], m_old["net_revenue"], edf["net_revenue"]):
        assert net <= new.plan.bound_revenue + 1e-9
    assert new.plan.edf_value == pytest.approx(edf["net_revenue"], abs=1e-9)
    assert 0.0 <= new.plan.gap < 2e-3  # only the losses the model leaves out of the peak
    # the energy-margin plan's bounds are on revenue
    assert old.plan.bound_revenue == pytest.approx(6.6, abs=1e-6)
    again, _ = _plan_day(path, ses)  # deterministic
    assert again.plan.plug == new.plan.plug and again.plan.power.keys() == new.plan.power.keys()
    assert all(again.plan.power[k] == pytest.approx(v, abs=1e-9) for k, v in new.plan.power.items())


def test_no_charge_leaves_the_plan_unchanged(tmp_path):
    """With ``demand_charge_per_kw = 0`` (and no fee) the model has no term beyond the energy margin, and its plan is
    the energy-margin plan of the same day under a demand charge."""
    path0, ses = _files(tmp_path, demand_charge_per_kw=0.0)
    env = EVGridEnv(path0, sessions=ses, horizon=6)
    env.reset(seed=0)
    grp = charger_groups(env)
    a, b = _build_model(env, grp, "revenue"), _build_model(env, grp, "net_revenue")
    assert b.peak_col == -1 and not b.idx_y
    assert np.array_equal(a.cost, b.cost) and (a.M != b.M).nnz == 0 and np.array_equal(a.hi, b.hi)
    zero, m0 = _plan_day(path0, ses)
    assert zero.plan.objective == "revenue"
    priced = tmp_path / "priced"
    priced.mkdir()
    path1, ses1 = _files(priced, demand_charge_per_kw=0.2)
    forced, m1 = _plan_day(path1, ses1, objective="revenue")
    assert zero.plan.plug == forced.plan.plug
    assert zero.plan.power.keys() == forced.plan.power.keys()
    assert all(forced.plan.power[k] == pytest.approx(v, abs=1e-9) for k, v in zero.plan.power.items())
    assert m0["revenue"] == pytest.approx(m1["revenue"], abs=1e-9)
    assert zero.plan.objective_value == zero.plan.objective_revenue


def test_session_fee_is_part_of_the_objective(tmp_path):
    """A session fee alone: the plan maximises revenue + fees (both cars plugged in: + 2 fees), its bounds too."""
    path, ses = _files(tmp_path, session_fee=1.5)
    pol, m = _plan_day(path, ses)
    plan = pol.plan
    assert plan.objective == "net_revenue"
    assert m["fees"] == pytest.approx(3.0) and plan.fees == pytest.approx(3.0)
    assert m["net_revenue"] == pytest.approx(6.6 + 3.0, abs=1e-6)
    assert plan.objective_value == pytest.approx(m["net_revenue"], abs=1e-6)
    assert plan.session_bound_revenue == pytest.approx(9.6, abs=1e-6)
    assert m["net_revenue"] <= plan.bound_revenue + 1e-9


def test_objective_is_validated_and_printed(tmp_path, capsys):
    with pytest.raises(ConfigError, match="objective") as err:
        POLICIES.build("offline-plan", objective="profit")
    assert "\n" not in str(err.value) and "net_revenue" in str(err.value)
    path, ses = _files(tmp_path, demand_charge_per_kw=0.2)
    env = EVGridEnv(path, sessions=ses, horizon=6)
    env.reset(seed=0)
    with pytest.raises(ConfigError, match="objective"):
        P.solve_offline(env, time_limit=5, objective="profit")
    from cps_lirl.cli import main  # lazy: the CLI only for this test

    assert main(["evaluate", str(path), "--policy", "offline-plan", "--episodes", "1", "--time-limit", "5",
                 "--env-opt", f"sessions={ses}", "--env-opt", "horizon=6"]) == 0
    line = next(ln for ln in capsys.readouterr().out.splitlines() if "offline plan" in ln)
    assert "net_revenue 4.12" in line and "peak import 8.2" in line and "bound 4.12" in line


@pytest.mark.slow
@pytest.mark.parametrize("case", ["user-12"] + [f"family-{k}" for k in range(6)])
def test_priced_plan_on_the_family(tmp_path, case):
    """The analyst's station and generated ones (12 sessions each) with a demand charge of 5 per kW and a session fee
    of 1: the plan returns, its replay has zero violations and earns the plan's net revenue, at least EDF's, never
    more than its bound. (Measured: 20-36 s a case, gaps 1.1-2.7%, the plan's peak 73 kW against EDF's 74-161.)"""
    from tests.test_evgrid_offline import _files, mus  # lazy: the family generator lives with the offline tests

    station, rows = mus.user_case(seed=1, n_sessions=12) if case == "user-12" else mus.family_case(int(case[7:]))
    station["tariff"].update({"demand_charge_per_kw": 5.0, "session_fee": 1.0})
    sp, cp = _files(tmp_path, station, rows[:12], case)
    pol = POLICIES.build("offline-plan", time_limit=5)
    m = day(EVGridEnv(sp, sessions=str(cp)), pol, 0)
    edf = day(EVGridEnv(sp, sessions=str(cp)), POLICIES.build("edf"), 0)
    plan = pol.plan
    assert plan.status in P.STATUSES and plan.objective == "net_revenue"
    assert m["violations"] == 0
    assert m["net_revenue"] == pytest.approx(plan.objective_value, rel=1e-7, abs=1e-6)
    assert edf["net_revenue"] - 1e-6 <= m["net_revenue"] <= plan.bound_revenue + 1e-9
    assert 0.0 <= plan.gap <= 1.0


def test_a_battery_station_gets_a_plan():
    """Once refused ("the offline plan does not model a stationary battery"); now the battery is in the plan and
    its bounds (tests/test_evgrid_offline_battery.py), here with the demand charge priced on a short day."""
    env = EVGridEnv("evgrid/default", horizon=12,
                    station_opt=['battery={"bus": "lv", "power_kw": 50, "energy_kwh": 100}',
                                 "tariff.demand_charge_per_kw=5"])
    env.reset(seed=0)
    plan = P.solve_offline(env, time_limit=5)
    assert plan.status in P.STATUSES and plan.objective == "net_revenue"
    assert plan.objective_value <= plan.bound_revenue + 1e-9 and np.isfinite(plan.battery_savings)
