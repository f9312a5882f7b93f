"""``scripts/ev_study.py`` (issue 20's revenue study): its configuration is valid and builds every cell, the
analyst's station generates the same files every time, its held-out days are what the docs say (the station's
sampler: a new day per evaluation seed; the one-day CSV: the same day every episode), and a tiny study (two hours
of a busy night, one seed, one training episode) runs through compare's runner into its per-day table, its shares
of the session bound and the analyst's day."""

from __future__ import annotations

import csv
import importlib.util
import math
from pathlib import Path

import pytest

from cps_lirl.domains.evgrid.offline import STATUSES
from cps_lirl.experiments.compare import EVAL_SEED, plan, run_compare
from cps_lirl.experiments.compare_tables import BOUND
from cps_lirl.experiments.run import build_env
from cps_lirl.registry import SCENARIOS

_spec = importlib.util.spec_from_file_location("ev_study",
                                               Path(__file__).resolve().parents[1] / "scripts" / "ev_study.py")
evs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(evs)


def _cars(env) -> list[tuple]:  # noqa: ANN001
    raw = env.unwrapped if hasattr(env, "unwrapped") else env
    s = raw.sessions
    return [(round(float(a), 6), round(float(e), 6)) for a, e in zip(s.arrival_min, s.energy_kwh)]


@pytest.fixture(scope="module")
def station(tmp_path_factory) -> tuple[Path, Path]:
    return evs.make_station(tmp_path_factory.mktemp("evstudy"))


def test_station_generates_the_same_files(station, tmp_path):
    st, day = station
    assert SCENARIOS.entry(str(st)).domain == "evgrid"
    with day.open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 40 and {r["connector"] for r in rows} == {"type2", "ccs"}
    st2, day2 = evs.make_station(tmp_path)
    assert st2.read_bytes() == st.read_bytes() and day2.read_bytes() == day.read_bytes()


def test_config_is_valid_and_builds_every_cell(station):
    st, _ = station
    cfg = evs.study_config(st)
    assert cfg.scenarios == ["evgrid/default", str(st)] and cfg.env_options == {"*": {}}  # whole days, sampled
    cells = plan(cfg, quiet=True)
    methods = [*evs.POLICIES, *evs.LEARNERS, BOUND]
    assert len(cells) == 2 * len(methods) * evs.SEEDS
    assert {c[0] for c in cells} == set(methods)
    assert cfg.budget("lirl-ppo") == 200 and cfg.budget("lirl-ddpg") == 50 and cfg.budget("edf") is None
    assert evs.study_config(st, episodes=3).budget("lirl-ddpg") == 3
    with pytest.raises(SystemExit, match="allowed"):
        evs.study_config(st, methods=["edf", "pdqn"])


def test_held_out_days(station):
    """The station's sampler draws another day for every evaluation seed (and for a training seed), while its
    one-day CSV replays the same cars every episode (why the study evaluates on sampled days)."""
    st, day = station
    env = build_env(str(st), None)
    days = []
    for seed in (0, EVAL_SEED, EVAL_SEED + 1):
        env.reset(seed=seed)
        days.append(_cars(env))
    assert all(days) and len({tuple(d) for d in days}) == 3
    replay = build_env(str(st), None, sessions=str(day))
    replay.reset(seed=EVAL_SEED)
    a = _cars(replay)
    replay.reset(seed=EVAL_SEED + 1)
    assert _cars(replay) == a and len(a) == 40


def test_tiny_study_runs_into_its_tables(station, tmp_path):
    st, day = station
    cfg = evs.study_config(st, seeds=1, episodes=1, eval_episodes=1, jobs=1, horizon=24,
                           methods=["edf", "offline-plan", "lirl-ppo"], scenarios=[st.stem],
                           env_options={"arrival_scale": 40.0})
    run_compare(cfg, tmp_path, progress=False)
    rows, sh = evs.write_days(tmp_path, cfg)
    (r,) = rows
    assert r["day"] == EVAL_SEED and r["plan_status"] in STATUSES
    bound = r["session_bound"]
    assert bound > 0, "the busy night has cars"
    for key in ("plan_revenue", "edf", "lirl-ppo"):
        assert not math.isnan(r[key]) and r[key] <= bound + 1e-6 * max(1.0, bound)
    assert r["plan_session_bound"] >= r["plan_revenue"] - 1e-6
    assert {x["method"] for x in sh} == {"edf", "offline-plan", "lirl-ppo"}
    for x in sh:
        assert 0.0 <= x["share"] <= 1.0 + 1e-9 and x["within"] == (x["share"] >= evs.TARGET)
    assert "| user-office-160kva | 10000 |" in (tmp_path / "days.md").read_text()
    got = evs.analyst_day(tmp_path, cfg, st, day)
    assert [g["method"] for g in got] == ["edf", "offline-plan", "lirl-ppo", BOUND]
    assert (tmp_path / "analyst-day.md").is_file()
