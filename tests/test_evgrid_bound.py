"""The session (Dantzig-Wolfe) upper bound on a day's EV revenue: a hand-worked day where the compact LP
leaks and the session bound does not, and validity against the exact integer optimum of a small day."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.domains.evgrid import offline as P
from cps_lirl.domains.evgrid.bounds import session_bound
from cps_lirl.registry import POLICIES
from tests.test_evgrid_env import day, one_charger_station, write_sessions


def _station(tmp_path, chargers: int = 1, kva: float = 100.0):
    st = one_charger_station(base_load={"kw_by_hour": [0.0] * 24, "power_factor": 1.0, "bus_share": {"lv": 1.0}})
    for k in range(1, chargers):
        st["chargers"].append(dict(st["chargers"][0], id=f"DC{k + 1}"))
    st["grid"]["transformer"]["kva"] = kva
    path = tmp_path / "station.json"
    path.write_text(json.dumps(st))
    return path


def test_hand_worked_day_where_the_lp_frees_half_a_charger(tmp_path):
    """One 50 kW charger, no base load, 100 kVA (the grid rows never bind at 50 kW), margin 0.60 - 0.20 = 0.40.

    Car A: 00:00-02:00, 50 kWh (12 steps at 50 kW), worth 50 x 0.40 = 20. Car B: 00:30-01:30, 20 kWh
    (4.8 steps), worth 8, and it may wait 15 min (plug-in at step 6, 7 or 8). By hand: if A is plugged in
    (by step 2), it is full at step 12 at the earliest and may not leave before, so the charger is busy
    through B's window; B alone is worth less. Optimum 20.
    The compact LP: at step 6 A is half full, so ``E (o[5] - o[6]) <= e[5]`` lets it free half the charger;
    B takes that half at 25 kW (20 kWh in 9.6 steps, before 01:30) and A finishes at 25 kW by step 18: 28.
    Every session of A occupies steps 2..11 and every session of B step 8, so the session bound is 20.
    """
    path = _station(tmp_path)
    rows = [{"session_id": "A", "arrival": 0, "departure": 120, "energy_kwh": 50, "max_power_kw": 50,
             "connector": "ccs"},
            {"session_id": "B", "arrival": 30, "departure": 90, "energy_kwh": 20, "max_power_kw": 50,
             "connector": "ccs"}]
    ses = write_sessions(tmp_path / "s.csv", rows)
    env = EVGridEnv(path, sessions=ses, horizon=36)
    env.reset(seed=0)
    sb = session_bound(env)
    assert sb.converged
    assert sb.bound == pytest.approx(20.0, abs=1e-6)
    assert sb.master == pytest.approx(20.0, abs=1e-6)
    pol = POLICIES.build("offline-plan", time_limit=10)
    m = day(EVGridEnv(path, sessions=ses, horizon=36), pol, 0)
    plan = pol.plan
    assert plan.lp_bound_revenue == pytest.approx(28.0, abs=3e-3)  # + the start bonus of two plug-ins
    assert plan.session_bound_revenue == pytest.approx(20.0, abs=1e-6)
    assert plan.bound_revenue == pytest.approx(20.0, abs=1e-6)
    assert m["revenue"] == pytest.approx(20.0, abs=1e-6)
    assert plan.gap == pytest.approx(0.0, abs=1e-6)
    assert pol.episode_info()["offline/session_bound_revenue"] == pytest.approx(20.0, abs=1e-6)


def _exact_optimum(env) -> tuple[float, float]:
    """The relaxed compact model (no queue rows, the base load's margins) solved as a MILP to optimality, and
    its LP value: revenue without the start bonus."""
    e = env.unwrapped
    grid = e.station.grid
    grp = P.charger_groups(e)
    mdl = P._build_model(e, grp)
    rhs = np.stack([grid.rhs(t, np.zeros(grid.R)) for t in range(e.horizon)]) * grid.feeder.s_base_kva
    hi = mdl.hi.copy()
    hi[mdl.n_fixed_rows:] = [rhs[t, k] for t, k in mdl.grid_rows]
    lo = mdl.lo.copy()
    lo[mdl.queue_rows] = -np.inf
    bonus = np.zeros(len(mdl.cost))
    bonus[list(mdl.idx_s.values())] = P.START_BONUS
    cost = mdl.cost + bonus  # revenue only
    milp = P._highs(cost, mdl.integrality, mdl.ub, mdl.M, lo, hi, 120.0, 0.0)
    assert milp.status == "Optimal"
    lp = P._highs(cost, np.zeros(len(cost)), mdl.ub, mdl.M, lo, hi, 120.0, 0.0)
    return -milp.objective, -lp.objective


@pytest.mark.parametrize("kva, chargers", [(80.0, 2), (60.0, 3)])
def test_session_bound_lies_between_the_integer_optimum_and_the_lp(tmp_path, kva, chargers):
    """Eight cars, staggered, on 2-3 chargers behind a transformer that binds: the grid multipliers matter."""
    path = _station(tmp_path, chargers=chargers, kva=kva)
    rows = [{"session_id": f"c{k}", "arrival": 10 * k, "departure": 10 * k + 40 + 15 * (k % 3),
             "energy_kwh": 12 + 4 * k, "max_power_kw": 50, "connector": "ccs"} for k in range(8)]
    env = EVGridEnv(path, sessions=write_sessions(tmp_path / "s.csv", rows), horizon=36)
    env.reset(seed=0)
    opt, lp = _exact_optimum(env)
    sb = session_bound(env)
    assert sb.converged
    assert opt - 1e-6 <= sb.bound <= lp + 1e-6
    assert sb.master == pytest.approx(sb.bound, rel=1e-7, abs=1e-7)  # at convergence L equals the master LP
    edf = day(EVGridEnv(path, sessions=write_sessions(tmp_path / "s.csv", rows), horizon=36),
              POLICIES.build("edf"), 0)
    assert edf["revenue"] <= sb.bound + 1e-6


def test_every_round_is_a_bound(tmp_path):
    """Stopped after two rounds, the bound is looser but still above the exact optimum."""
    path = _station(tmp_path, chargers=2, kva=80.0)
    rows = [{"session_id": f"c{k}", "arrival": 10 * k, "departure": 10 * k + 60, "energy_kwh": 15 + 3 * k,
             "max_power_kw": 50, "connector": "ccs"} for k in range(8)]
    env = EVGridEnv(path, sessions=write_sessions(tmp_path / "s.csv", rows), horizon=36)
    env.reset(seed=0)
    opt, _ = _exact_optimum(env)
    short = session_bound(env, rounds=2)
    full = session_bound(env)
    assert not short.converged and full.converged
    assert short.bound >= full.bound - 1e-9 >= opt - 1e-6
    assert all(h >= opt - 1e-6 for h in short.history + full.history)
