"""Assembly planners: feasible exports, independent schedule checks, solver bounds, a hand-worked optimum."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from cps_lirl.domains.assembly.env import AssemblyEnv
from cps_lirl.domains.assembly.scenario import N_OPS, parse_scenario
from cps_lirl.experiments.run import evaluate
from cps_lirl.paths import scenario_file
from cps_lirl.domains.assembly.planners import CPSatRefPolicy, TimeOptPolicy
from cps_lirl.domains.assembly.schedule import solve_schedule
from cps_lirl.domains.assembly.modes import mode_table
from cps_lirl.registry import POLICIES

PLANNERS = ("energy-opt", "time-opt", "cpsat-ref", "dispatch")
TOL = 1e-6


def check_schedule(schedule: dict, jobs: int, robots: int) -> None:
    """Precedence, capacity and pose continuity read from schedule.json alone."""
    ops = schedule["operations"]
    assert len(ops) == jobs * N_OPS
    by_job: dict[int, dict[int, dict]] = {}
    for o in ops:
        assert o["op"] not in by_job.setdefault(o["job"], {}), "an operation ran twice"
        by_job[o["job"]][o["op"]] = o
        assert 0 <= o["robot"] < robots
        seg_T = sum(s["T"] for s in o["trajectory"]["segments"])
        assert o["end"] - o["start"] == pytest.approx(seg_T, abs=1e-9)
    for j, d in by_job.items():
        assert sorted(d) == list(range(N_OPS))
        for k in range(1, N_OPS):
            assert d[k]["start"] >= d[k - 1]["end"] - TOL, f"job {j}: op {k} starts before op {k - 1} ends"
    for r in range(robots):
        seq = sorted((o for o in ops if o["robot"] == r), key=lambda o: o["start"])
        for a, b in zip(seq, seq[1:]):
            assert b["start"] >= a["end"] - TOL, f"workcell {r} runs two operations at once"
            assert np.allclose(b["q_start"], a["q_goal"]), "an approach must start where the arm stands"
    assert schedule["makespan"] == pytest.approx(max(o["end"] for o in ops), abs=1e-9)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    out = {}
    for name in PLANNERS:
        d = tmp_path_factory.mktemp(name)
        opts = {} if name == "dispatch" else {"time_limit": 6.0}
        res = evaluate("assembly/J10R3", policy=name, episodes=1, alpha=0.5, export=d,
                       env_options={"physical_check": True}, policy_options=opts)
        out[name] = (res.episodes[0], json.loads((d / "schedule.json").read_text()))
    return out


@pytest.mark.parametrize("name", PLANNERS)
def test_planner_schedule_passes_checker_and_independent_checks(exported, name):
    metrics, schedule = exported[name]
    assert name in POLICIES
    assert metrics["completed"] == 1.0
    assert metrics["violations"] == 0.0
    check_schedule(schedule, jobs=10, robots=3)
    assert schedule["makespan"] == pytest.approx(metrics["makespan"])


@pytest.mark.parametrize("name", ("energy-opt", "time-opt", "cpsat-ref"))
def test_planner_reports_status_and_follows_its_plan(exported, name):
    m, _ = exported[name]
    # on a loaded machine CP-SAT may still be in presolve at the limit: then its hint is the plan
    assert m["planner/status"] in ("OPTIMAL", "FEASIBLE", "UNKNOWN:hint")
    assert np.isfinite(m["planner/model_objective"]) and np.isfinite(m["planner/model_bound"])
    assert m["planner/model_bound"] <= m["planner/model_objective"] + 1e-9
    assert m["planner/gap"] >= 0.0
    assert m["planner/deviations"] == 0.0
    assert m["planner/plan_s"] <= 6.0 + 0.5  # the limit; the mode tables before it are reported apart
    assert m["planner/wall_s"] >= m["planner/plan_s"] and m["planner/modes_s"] >= 0.0
    # semi-active execution of exact (rounded-up) durations never ends later than the plan
    assert m["makespan"] <= m["planner/plan_makespan"] + 1e-6


def test_hierarchical_tradeoff_and_reference(exported):
    """Time-opt is fastest, energy-opt spends least on motions; cpsat-ref's executed objective agrees
    with its model (same physics, durations rounded to the 10 ms grid)."""
    e, t, c = exported["energy-opt"][0], exported["time-opt"][0], exported["cpsat-ref"][0]
    assert t["makespan"] < e["makespan"]
    assert e["energy_ops"] < t["energy_ops"]
    assert c["objective"] == pytest.approx(c["planner/model_env_objective"], abs=0.05 * abs(c["objective"]))
    assert c["planner/model_env_bound"] >= c["planner/model_env_objective"] - 1e-9


def tiny_env(jobs: int = 2, alpha: float = 0.5) -> AssemblyEnv:
    data = json.loads(scenario_file("assembly/J10R3").read_text())
    data["jobs"] = jobs
    data["workcells"] = data["workcells"][:1]
    data["name"] = f"assembly/tiny-J{jobs}R1"
    return AssemblyEnv(parse_scenario(data), alpha=alpha, allow_idle=True, physical_check=True)


def brute_force(table, cost) -> tuple[float, tuple[int, ...]]:
    """Best interleaving of two 5-op jobs on one workcell (no idle time on a single cell)."""
    best = (np.inf, ())
    for firsts in itertools.combinations(range(2 * N_OPS), N_OPS):
        order, nxt, pose, total = [], [0, 0], 0, 0.0
        for i in range(2 * N_OPS):
            j = 0 if i in firsts else 1
            k = nxt[j]
            total += cost(pose, k)
            pose, nxt[j] = k + 1, k + 1
            order.append(j)
        best = min(best, (total, tuple(order)))
    return best


def test_hand_worked_time_optimal_makespan():
    """Two jobs, one workcell: the makespan is the sum of the sequence-dependent durations; the
    best of all 252 interleavings is the CP-SAT optimum (on its 10 ms grid)."""
    env = tiny_env()
    table = mode_table(env.spec_logic, "time")
    Dint = np.ceil(table.duration[0, :, :, 0] / 0.01 - 1e-9)
    opt, _ = brute_force(table, lambda p, k: Dint[p, k])
    plan = solve_schedule(env, table, "makespan", time_limit=20.0, setup="exact")
    assert plan.info["planner/status"] == "OPTIMAL"
    assert plan.info["planner/model_objective"] == pytest.approx(opt * 0.01, abs=1e-9)
    # executed through the env: the same number up to the grid rounding
    pol = TimeOptPolicy(time_limit=20.0)
    obs, _ = env.reset(seed=0)
    pol.reset(env, 0)
    done = False
    while not done:
        obs, _, done, trunc, info = env.step(pol.act(env, obs))
        assert info["cost"] == 0 and not trunc
    ms = info["episode_metrics"]["makespan"]
    assert opt * 0.01 - 0.01 * 2 * N_OPS <= ms <= opt * 0.01 + 1e-9


def test_hand_worked_weighted_optimum():
    """Same instance, cpsat-ref: with one workcell nothing idles, so the weighted objective is a sum
    over the sequence of each operation's best mode; brute force over interleavings x modes."""
    env = tiny_env(alpha=0.7)
    pol = CPSatRefPolicy(time_limit=30.0, setup="exact")
    table = mode_table(env.spec_logic, "grid", 8)
    mc, sc_, me, se = env.norm
    a = env.alpha
    Dint = np.ceil(table.duration[0] / 0.01 - 1e-9) * 0.01
    Eint = np.round(table.energy[0] / 0.01) * 0.01
    per_op = a / sc_ * Dint + (1 - a) / se * Eint  # (P, K, M)
    opt, _ = brute_force(table, lambda p, k: per_op[p, k].min())
    plan = solve_schedule(env, table, "weighted", time_limit=30.0, setup="exact")
    assert plan.info["planner/status"] == "OPTIMAL"
    assert plan.info["planner/model_objective"] == pytest.approx(opt, rel=1e-6)
    assert plan.info["planner/model_bound"] <= plan.info["planner/model_objective"] + 1e-9
    assert pol.n_modes >= 8 and table.n_modes >= 8
    # the modes span the feasible durations: first the time-optimal, last T_max
    path = env.spec_logic.path(0, 0, 0)
    assert table.duration[0, 0, 0, 0] == pytest.approx(path.T_min, rel=1e-6)
    assert table.duration[0, 0, 0, -1] == pytest.approx(path.T_max, rel=1e-6)


def test_alpha_sweep_is_resumable_and_tabulates(tmp_path):
    from cps_lirl.experiments.sweep import SweepConfig, run_sweep, weighted_cost

    cfg = SweepConfig(scales=("J10R3",), alphas=(0.3, 0.7), methods=("lirl-ddpg", "dispatch"), seeds=1, episodes=1,
                      agent_options={"learning_starts": 10_000})
    run_sweep(cfg, tmp_path, progress=False)
    cells = sorted((tmp_path / "cells").glob("*.json"))
    assert len(cells) == 4
    stamps = [p.stat().st_mtime_ns for p in cells]
    run_sweep(cfg, tmp_path, progress=False)  # every cell is done: nothing re-runs
    assert [p.stat().st_mtime_ns for p in cells] == stamps
    import csv

    rows = list(csv.DictReader((tmp_path / "results.csv").open()))
    assert {(r["alpha"], r["method"]) for r in rows} == {(a, m) for a in ("0.3", "0.7") for m in ("lirl-ddpg", "dispatch")}
    for r in rows:
        assert float(r["violations"]) == 0.0
        if r["method"] == "lirl-ddpg":
            d = next(q for q in rows if q["method"] == "dispatch" and q["alpha"] == r["alpha"])
            J_l, J_d = float(r["cost_J"]), float(d["cost_J"])
            assert float(r["improvement_vs_dispatch_%"]) == pytest.approx(100 * (J_d - J_l) / J_d)
            cell = json.loads((tmp_path / "cells" / f"J10R3__a{float(r['alpha']):.2f}__lirl-ddpg__s0.json").read_text())
            env = AssemblyEnv("assembly/J10R3")
            assert J_l == pytest.approx(weighted_cost(cell["metrics"], float(r["alpha"]), env.norm))
    assert (tmp_path / "objective_vs_alpha.png").stat().st_size > 1000
    assert "| J10R3 |" in (tmp_path / "results.md").read_text()


def test_makespan_plan_is_reused_across_alpha_and_only_for_its_settings(tmp_path, exported):
    """energy-opt's plan has no alpha: a plan file written at alpha 0.3 is executed again at 0.7 (same
    schedule, the objective re-weighted); other settings solve anew; alpha-dependent planners refuse it."""
    from cps_lirl.errors import ConfigError

    plan = tmp_path / "plan.json"
    runs = {}
    for alpha in (0.3, 0.7):
        d = tmp_path / f"a{alpha}"
        res = evaluate("assembly/J10R3", policy="energy-opt", episodes=1, alpha=alpha, export=d,
                       env_options={"physical_check": True}, policy_options={"time_limit": 6.0, "plan_file": str(plan)})
        runs[alpha] = (res.episodes[0], json.loads((d / "schedule.json").read_text()))
    (m3, s3), (m7, s7) = runs[0.3], runs[0.7]
    assert "planner/reused" not in m3 and m7["planner/reused"] == 1.0
    assert m3["violations"] == m7["violations"] == 0
    assert [(o["job"], o["op"], o["robot"], o["start"]) for o in s3["operations"]] == \
        [(o["job"], o["op"], o["robot"], o["start"]) for o in s7["operations"]]
    assert m3["makespan"] == m7["makespan"] and m3["energy"] == m7["energy"]
    assert m3["objective"] != m7["objective"]
    stamp = plan.stat().st_mtime_ns
    res = evaluate("assembly/J10R3", policy="energy-opt", episodes=1, alpha=0.5,
                   policy_options={"time_limit": 5.0, "plan_file": str(plan)})  # another time limit: solved
    assert "planner/reused" not in res.episodes[0] and plan.stat().st_mtime_ns != stamp
    with pytest.raises(ConfigError, match="plan_file"):
        POLICIES.build("cpsat-ref", plan_file=str(plan))


def test_alpha_sweep_options_are_validated():
    from cps_lirl.cli_experiments import _episodes
    from cps_lirl.errors import ConfigError, UserError
    from cps_lirl.experiments.sweep import SweepConfig, _cells, _order, validate

    cfg = SweepConfig(scales=("J10R3", "J20R3"), alphas=(0.3, 0.7), episodes={"*": 50, "J20R3": 20})
    assert (cfg.episodes_for("J10R3"), cfg.episodes_for("J20R3")) == (50, 20)
    assert _episodes("200") == 200 and _episodes("200,J100R5=30") == {"*": 200, "J100R5": 30}
    with pytest.raises(UserError, match="--episodes"):
        _episodes("200,J100R5=many")
    for bad, field in ((dict(episodes={"J99R9": 5, "*": 1}), "episodes"), (dict(episodes={"J10R3": 5}), "episodes"),
                       (dict(episodes=0), "episodes"), (dict(jobs=0), "jobs"), (dict(torch_threads=1.5), "torch_threads")):
        with pytest.raises(ConfigError, match=field):
            validate(SweepConfig(**{"scales": ("J10R3", "J20R3"), **bad}))
    order = _order(_cells(cfg))
    # each scale's alpha-free planners come first (once), so their plans exist before the other alphas run
    assert [(c[0], c[2]) for c in order[:4]] == [("J10R3", "energy-opt"), ("J10R3", "time-opt"),
                                                ("J20R3", "energy-opt"), ("J20R3", "time-opt")]
    assert sorted(order) == sorted(_cells(cfg))


def test_alpha_sweep_in_two_processes_matches_one(tmp_path):
    """``jobs=2`` runs the cells in worker processes: the same cell files as one process (deterministic
    methods), every exported schedule checked, and the reused plan file written."""
    from cps_lirl.experiments.sweep import SweepConfig, run_sweep

    rows = {}
    for jobs in (1, 2):
        cfg = SweepConfig(scales=("J10R3",), alphas=(0.3, 0.7), methods=("dispatch", "energy-opt"), seeds=1,
                          time_limit=3.0, jobs=jobs)
        out = tmp_path / f"j{jobs}"
        run_sweep(cfg, out, progress=False)
        assert (out / "plans" / "J10R3__energy-opt.json").is_file()
        cells = {p.name: json.loads(p.read_text()) for p in (out / "cells").glob("*.json")}
        assert len(cells) == 4 and all(c["metrics"]["violations"] == 0 for c in cells.values())
        for c in cells.values():
            check_schedule(json.loads(open(c["export"]).read()), 10, 3)
        rows[jobs] = cells
    for name, c in rows[1].items():
        if "dispatch" in name:
            assert rows[2][name]["metrics"]["objective"] == c["metrics"]["objective"]
