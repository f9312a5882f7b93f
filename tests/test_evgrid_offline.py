"""``offline-plan`` returns a result on every valid input (issue 20): on a station built like the analyst's and on
a family of generated stations and days (weak grids, tight transformers, few chargers) it returns, never beats
its own bound, its replay has zero violations, it earns at least EDF's day, and the same input gives the same
plan. The fallback path (no plan fits the simulator's rows) is forced and checked too."""

from __future__ import annotations

import importlib.util
import json
import logging
import multiprocessing
import os
import time
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.domains.evgrid import offline as P
from cps_lirl.domains.evgrid import offline_model
from cps_lirl.domains.evgrid.env import EVGridEnv
from cps_lirl.registry import POLICIES
from tests.test_evgrid_env import day

_spec = importlib.util.spec_from_file_location("make_user_station",
                                               Path(__file__).resolve().parents[1] / "scripts" / "make_user_station.py")
mus = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mus)


def _files(tmp_path: Path, station: dict, rows: list[dict], tag: str) -> tuple[Path, Path]:
    sp = tmp_path / f"{tag}.json"
    sp.write_text(json.dumps(station))
    return sp, mus.write_csv(tmp_path / f"{tag}.csv", rows)


def _check_case(station_path: Path, sessions: Path, time_limit: float, horizon: int | None = None):
    """Run offline-plan and EDF on one day; the properties every result must have. Returns the plan."""
    pol = POLICIES.build("offline-plan", time_limit=time_limit)
    m = day(EVGridEnv(station_path, sessions=str(sessions), horizon=horizon), pol, 0)
    plan = pol.plan
    info = pol.episode_info()
    edf = day(EVGridEnv(station_path, sessions=str(sessions), horizon=horizon), POLICIES.build("edf"), 0)
    assert plan.status in P.STATUSES
    assert info["offline/status"] == plan.status
    for k in ("offline/plan_revenue", "offline/bound_revenue", "offline/lp_bound_revenue",
              "offline/session_bound_revenue", "offline/gap", "offline/edf_revenue"):
        assert np.isfinite(info[k]), k
    assert m["violations"] == 0
    assert m["revenue"] <= plan.bound_revenue * (1 + 1e-9) + 1e-9
    assert m["revenue"] >= edf["revenue"] - 1e-6
    assert plan.edf_revenue == pytest.approx(edf["revenue"], abs=1e-9)
    assert m["revenue"] == pytest.approx(plan.objective_revenue, rel=1e-7, abs=1e-6)  # the replay earns the plan
    assert 0.0 <= plan.gap <= 1.0
    if plan.status == "optimal":
        assert plan.gap <= P.OPTIMAL_GAP
    return plan, m


def test_user_station_files_are_deterministic_and_load(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert mus.main(["--seed", "3", "--out", str(a)]) == 0
    assert mus.main(["--seed", "3", "--out", str(b)]) == 0
    assert (a / "station.json").read_text() == (b / "station.json").read_text()
    assert (a / "day.csv").read_text() == (b / "day.csv").read_text()
    env = EVGridEnv(a / "station.json", sessions=str(a / "day.csv"))
    env.reset(seed=0)
    st = env.station
    assert [c.max_power_kw for c in st.chargers] == [11.0] * 4 + [75.0] * 2
    assert st.transformer_kva == 160.0
    assert len(env.sessions) == 40
    for k in range(12):  # every family member is a valid station with 10-60 sessions
        s, rows = mus.family_case(k)
        sp, cp = _files(tmp_path, s, rows, f"f{k}")
        e = EVGridEnv(sp, sessions=str(cp))
        e.reset(seed=0)
        assert 10 <= len(e.sessions) <= 60


def _busy(seconds: float) -> None:
    """A CPU hog: spins for ``seconds``."""
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


def test_offline_plan_is_the_same_under_a_cpu_hog(tmp_path):
    """The plan depends on the input and ``time_limit`` only, not on the machine's load: every solve that can stop
    early stops on a node, iteration or round count (the wall clock is only a far guard, never reached here), so
    a second solve with busy loops in other processes (more of them than cores) returns the same plan and
    revenue. Nothing is monkeypatched."""
    station, rows = mus.user_case(seed=1, n_sessions=12)
    sp, cp = _files(tmp_path, station, rows, "hog")
    plan, m = _check_case(sp, cp, time_limit=10.0)
    ctx = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn")
    hogs = [ctx.Process(target=_busy, args=(120.0,), daemon=True) for _ in range((os.cpu_count() or 1) + 1)]
    for h in hogs:
        h.start()
    try:
        again, m2 = _check_case(sp, cp, time_limit=10.0)
    finally:
        for h in hogs:
            h.terminate()
            h.join()
    assert plan.clock_stops == 0 and again.clock_stops == 0
    assert (again.status, again.detail) == (plan.status, plan.detail)
    assert again.plug == plan.plug
    assert again.power.keys() == plan.power.keys()
    assert all(again.power[k] == pytest.approx(v, abs=1e-9) for k, v in plan.power.items())
    assert again.objective_value == pytest.approx(plan.objective_value, abs=1e-9)
    assert m2["revenue"] == pytest.approx(m["revenue"], abs=1e-9)


@pytest.mark.parametrize("case", ["user-12", "family-5", "family-0"])
def test_offline_plan_returns_fits_and_is_deterministic(tmp_path, case, monkeypatch):
    """Small days: all properties, and the same plan twice. The MILPs' node limits are what makes a plan
    reproducible; their far wall-clock guard is lifted here all the same, so that every solve ends on its gap or
    its nodes whatever the load."""
    monkeypatch.setattr(offline_model, "CLOCK_CAP", 1000.0)
    if case == "user-12":
        station, rows = mus.user_case(seed=1, n_sessions=12)
    else:
        station, rows = mus.family_case(int(case.split("-")[1]))
        rows = rows[:12]
    sp, cp = _files(tmp_path, station, rows, case)
    plan, m = _check_case(sp, cp, time_limit=20.0)
    again, m2 = _check_case(sp, cp, time_limit=20.0)
    assert plan.clock_stops == 0 and again.clock_stops == 0  # what makes the plan reproducible
    assert again.status == plan.status
    assert again.plug == plan.plug
    assert again.power.keys() == plan.power.keys()
    assert all(again.power[k] == pytest.approx(v, abs=1e-9) for k, v in plan.power.items())
    assert m2["revenue"] == pytest.approx(m["revenue"], abs=1e-9)


def test_no_fitting_plan_falls_back_to_edf(tmp_path, monkeypatch):
    """Where no plan fits the simulator's rows (forced: every row of the simulator 1 MW tighter than it is),
    the result is EDF's own day with the status fallback-edf, its bounds still reported; no traceback."""
    station, rows = mus.user_case(seed=2, n_sessions=10)
    sp, cp = _files(tmp_path, station, rows, "fb")
    real = P._simulator_rhs
    monkeypatch.setattr(P, "_simulator_rhs", lambda e, plan, grp: real(e, plan, grp) - 1e3)
    pol = POLICIES.build("offline-plan", time_limit=10)
    m = day(EVGridEnv(sp, sessions=str(cp)), pol, 0)
    edf = day(EVGridEnv(sp, sessions=str(cp)), POLICIES.build("edf"), 0)
    assert pol.plan.status == "fallback-edf"
    assert "no powers fit" in pol.plan.detail
    assert m["violations"] == 0
    assert m["revenue"] == pytest.approx(edf["revenue"], abs=1e-9)
    info = pol.episode_info()
    assert info["offline/plan_revenue"] == pytest.approx(edf["revenue"], abs=1e-9)
    assert info["offline/bound_revenue"] >= m["revenue"]
    assert np.isfinite(info["offline/gap"])


def test_offline_optimal_is_a_deprecated_alias(caplog):
    with caplog.at_level(logging.WARNING, logger="cps_lirl.domains.evgrid.offline"):
        pol = POLICIES.build("offline-optimal", time_limit=5)
    assert isinstance(pol, P.OfflinePlanPolicy) and pol.time_limit == 5.0
    assert sum("deprecated" in r.getMessage() for r in caplog.records) == 1


@pytest.mark.slow
@pytest.mark.parametrize("case", ["user-40"] + [f"family-{k}" for k in range(8)])
def test_offline_plan_on_the_family(tmp_path, case):
    """The analyst's day of 40 sessions and 8 generated stations and days, full size: every property (the exact
    repetition is checked on the small days and under a CPU hog above)."""
    station, rows = mus.user_case(seed=0) if case == "user-40" else mus.family_case(int(case.split("-")[1]))
    sp, cp = _files(tmp_path, station, rows, case)
    _check_case(sp, cp, time_limit=5.0)


def test_evaluate_prints_the_plan_its_bounds_and_gap(tmp_path, capsys):
    from cps_lirl.cli import main

    station, rows = mus.user_case(seed=1, n_sessions=8)
    sp, cp = _files(tmp_path, station, rows, "cli")
    assert main(["evaluate", str(sp), "--policy", "offline-plan", "--episodes", "1", "--time-limit", "5",
                 "--env-opt", f"sessions={cp}"]) == 0
    out = capsys.readouterr().out
    line = next(ln for ln in out.splitlines() if "offline plan" in ln)
    status = line.split("offline plan ")[1].split(",")[0]
    assert status in P.STATUSES
    assert "bound" in line and "LP" in line and "sessions" in line and "gap" in line and "EDF" in line
