"""``cps-lirl compare``'s best-known references: the normalised score's 1 per domain (assembly: the best of
``cpsat-ref`` and the methods; evgrid: the session bound of the same days, never exceeded; traffic: the best of
``max-pressure`` and the methods; other domains: the best method measured), run as reference cells by
``plan()``, and ``--no-reference`` (today's rule: the best method measured)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from cps_lirl import cli
from cps_lirl.experiments import compare, compare_tables
from cps_lirl.experiments.compare import CompareConfig, MethodConfig, plan, validate
from cps_lirl.experiments.compare_tables import (BOUND, NORMALISATION, NORMALISATION_MEASURED, Reference,
                                                 normalised_scores)

#: a tiny real comparison: an assembly method, two EV controllers (random and the references added by the
#: comparison), two seeds x two evaluation episodes: four EV days, on which the controllers stay below the bound
ARGS = ["compare", "--methods", "dispatch,edf,equal-share", "--scenarios", "assembly/J10R3,evgrid/default",
        "--seeds", "2", "--eval-episodes", "2", "--no-progress"]
#: one full EV day, one seed: the default run's real check of the bound (about 10 s)
EV_ARGS = ["compare", "--methods", "edf,equal-share", "--scenarios", "evgrid/default", "--seeds", "1",
           "--eval-episodes", "2", "--no-progress"]
#: cpsat-ref's reference time limit in these tests (the comparison's own is REFERENCES["assembly"], 10 s)
TEST_LIMIT = 2.0


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("refs") / "cmp"
    mp = pytest.MonkeyPatch()
    mp.setitem(compare_tables.REFERENCES, "assembly", Reference("cpsat-ref", "best-of", {"time_limit": TEST_LIMIT}))
    try:
        assert cli.main(ARGS + ["--out", str(out)]) == 0
    finally:
        mp.undo()
    return out


def _cells(out: Path) -> list[dict]:
    return [json.loads(p.read_text()) for p in sorted((out / "cells").glob("*.json"))]


def _means(cells: list[dict], scenario: str, metric: str) -> dict[str, float]:
    out: dict[str, list[float]] = {}
    for c in cells:
        if c["scenario"] == scenario:
            out.setdefault(c["method"], []).append(c["eval"][metric])
    return {m: float(np.mean(v)) for m, v in out.items()}


def _task(agg: dict, scenario: str) -> dict:
    return next(t for t in agg["tasks"] if t["scenario"] == scenario)


def test_plan_adds_each_domains_reference_once_and_none_without_references():
    scenarios = ["assembly/J10R3", "evgrid/default", "traffic/grid3x5", "platform/platform"]
    cfg = CompareConfig(methods=[MethodConfig("dispatch"), MethodConfig("edf")], scenarios=scenarios, seeds=2)
    validate(cfg)
    got = {(m, s) for m, s, *_ in plan(cfg)}
    refs = {("random", s) for s in scenarios} | {("cpsat-ref", "assembly/J10R3"), (BOUND, "evgrid/default"),
                                                  ("max-pressure", "traffic/grid3x5")}
    assert got == refs | {("dispatch", "assembly/J10R3"), ("edf", "evgrid/default")}  # platform: no reference
    assert len(plan(cfg)) == 2 * len(got)  # every cell on both seeds
    cfg.references = False
    assert {(m, s) for m, s, *_ in plan(cfg)} == {("random", s) for s in scenarios} | {
        ("dispatch", "assembly/J10R3"), ("edf", "evgrid/default")}
    cfg = CompareConfig(methods=[MethodConfig("cpsat-ref", options={"time_limit": 5.0})], scenarios=scenarios[:1])
    validate(cfg)  # among the methods: run once, with the method's own options, not as a reference
    assert [m for m, *_ in plan(cfg)].count("cpsat-ref") == cfg.seeds
    assert compare.reference_cells(cfg, "assembly/J10R3") == ["random"]


def test_toml_references_false_and_a_bad_value(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('scenarios = ["assembly/J10R3"]\nreferences = false\n[methods.dispatch]\n')
    cfg = CompareConfig(**compare.load_toml(p))
    validate(cfg)
    assert cfg.references is False and {m for m, *_ in plan(cfg)} == {"dispatch", "random"}
    cfg.references = "no"
    with pytest.raises(Exception, match="'references' is 'no'"):
        plan(cfg)


@pytest.mark.slow  # the grid: ~1 min of cells (cpsat-ref ~5 s each), more on a cold JIT cache
def test_reference_cells_are_flagged_and_marked_in_the_tables(grid):
    cells = {(c["method"], c["scenario"], c["seed"]): c for c in _cells(grid)}
    for s in ("assembly/J10R3", "evgrid/default"):
        for seed in (0, 1):
            assert cells[("random", s, seed)]["reference"] is True
    for seed in (0, 1):
        ref = cells[("cpsat-ref", "assembly/J10R3", seed)]
        assert ref["reference"] is True and ref["identity"]["options"] == {"time_limit": TEST_LIMIT}
        assert ref["eval"]["planner/time_limit_s"] <= TEST_LIMIT  # the stated limit reached the planner
        bound = cells[(BOUND, "evgrid/default", seed)]
        assert bound["reference"] is True and bound["kind"] == "bound"
        assert bound["eval_seed"] == cells[("edf", "evgrid/default", seed)]["eval_seed"] == 10_000 + 1000 * seed
        for m in ("dispatch", "edf", "equal-share"):
            assert cells[(m, "assembly/J10R3" if m == "dispatch" else "evgrid/default", seed)]["reference"] is False
    md = (grid / "tables.md").read_text()
    assert "| cpsat-ref *(reference)* |" in md and f"| {BOUND} *(reference)* |" in md
    assert "| random *(reference)* |" in md and "| dispatch |" in md
    with (grid / "tables.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert {r["method"] for r in rows if r["reference"] == "True"} == {"random", "cpsat-ref", BOUND}


@pytest.mark.slow  # the grid: ~1 min of cells (cpsat-ref ~5 s each), more on a cold JIT cache
def test_assembly_one_is_the_best_of_cpsat_ref_and_the_methods(grid):
    agg = json.loads((grid / "aggregate.json").read_text())
    assert agg["normalisation"] == NORMALISATION and agg["references"] is True
    means = _means(_cells(grid), "assembly/J10R3", "objective")
    assert set(means) == {"dispatch", "random", "cpsat-ref"}
    t = _task(agg, "assembly/J10R3")
    assert t["rule"] == "best-of" and t["reference"] == "cpsat-ref"
    assert t["reference_value"] == pytest.approx(means["cpsat-ref"], rel=1e-12)
    assert t["one"] == pytest.approx(max(means.values()), rel=1e-12)
    assert t["one_from"] == max(means, key=means.get) and t["zero"] == pytest.approx(means["random"], rel=1e-12)
    assert t["beats_reference"] == sorted(m for m in means if means[m] > means["cpsat-ref"])
    score = {m: np.mean([s["score"] for s in agg["scores"] if (s["method"], s["scenario"]) == (m, "assembly/J10R3")])
             for m in means}
    assert score[t["one_from"]] == pytest.approx(1.0, abs=1e-12) and score["random"] == pytest.approx(0.0, abs=1e-12)
    assert max(score.values()) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.slow  # the grid: ~1 min of cells (cpsat-ref ~5 s each), more on a cold JIT cache
def test_an_ev_cell_never_scores_above_the_session_bound_of_its_days(grid):
    cells = [c for c in _cells(grid) if c["scenario"] == "evgrid/default"]
    bound = {c["seed"]: c["eval"]["revenue"] for c in cells if c["method"] == BOUND}
    assert set(bound) == {0, 1}
    for c in cells:  # each cell's mean over the same two days, below the bound's mean over them
        assert c["eval"]["revenue"] <= bound[c["seed"]] + 1e-6, c["method"]
    assert any(c["eval"]["revenue"] < bound[c["seed"]] - 1e-3 for c in cells if c["method"] == "edf")  # not vacuous
    agg = json.loads((grid / "aggregate.json").read_text())
    t = _task(agg, "evgrid/default")
    assert t["rule"] == "bound" and t["one_from"] == BOUND and t["excluded"] is None
    assert t["one"] == pytest.approx(np.mean(list(bound.values())), rel=1e-12)
    scores = [s for s in agg["scores"] if s["scenario"] == "evgrid/default"]
    assert {s["method"] for s in scores} == {"edf", "equal-share", "random"}  # the bound is no controller
    assert all(s["score"] <= 1.0 + 1e-9 for s in scores)
    assert np.mean([s["score"] for s in scores if s["method"] == "random"]) == pytest.approx(0.0, abs=1e-12)
    gap = np.mean([bound[c["seed"]] - c["eval"]["revenue"] for c in cells if c["method"] == "random"])
    for s in scores:  # 1 - (the days' bound - revenue) / random's mean gap
        c = next(c for c in cells if (c["method"], c["seed"]) == (s["method"], s["seed"]))
        assert s["score"] == pytest.approx(1 - (bound[s["seed"]] - c["eval"]["revenue"]) / gap, rel=1e-9)


@pytest.mark.slow  # the grid: ~1 min of cells (cpsat-ref ~5 s each), more on a cold JIT cache
def test_no_reference_summary_of_the_same_cells_is_todays_rule(grid):
    compare.summarise(grid, references=False)
    agg = json.loads((grid / "aggregate.json").read_text())
    assert agg["normalisation"] == NORMALISATION_MEASURED and agg["references"] is False
    for t in agg["tasks"]:
        assert t["rule"] == "best-measured" and t["reference"] is None
    means = _means([c for c in _cells(grid) if not c["reference"] or c["method"] == "random"], "assembly/J10R3",
                   "objective")
    assert _task(agg, "assembly/J10R3")["one"] == pytest.approx(max(means.values()), rel=1e-12)
    compare.summarise(grid)  # back to compare.json's references = true
    assert json.loads((grid / "aggregate.json").read_text())["normalisation"] == NORMALISATION


def test_real_ev_cells_stay_below_the_session_bound_of_their_days(tmp_path):
    out = tmp_path / "cmp"
    assert cli.main(EV_ARGS + ["--out", str(out)]) == 0
    cells = {c["method"]: c for c in _cells(out)}
    assert set(cells) == {"edf", "equal-share", "random", BOUND} and cells[BOUND]["reference"] is True
    bound = cells[BOUND]["eval"]["revenue"]
    assert cells[BOUND]["eval"]["bound/converged"] == 1.0
    for m in ("edf", "equal-share", "random"):
        assert cells[m]["eval"]["revenue"] <= bound + 1e-6
        assert cells[m]["eval"]["revenue"] < bound - 1e-3  # a full day: no controller reaches the bound
    agg = json.loads((out / "aggregate.json").read_text())
    (t,) = agg["tasks"]
    assert t["rule"] == "bound" and t["one"] == pytest.approx(bound, rel=1e-12)
    assert all(s["score"] < 1.0 for s in agg["scores"]) and {s["method"] for s in agg["scores"]} == {
        "edf", "equal-share", "random"}


def test_no_reference_flag_runs_no_reference_cell(tmp_path, caplog):
    out = tmp_path / "cmp"
    args = ["compare", "--methods", "edf,random", "--scenarios", "evgrid/default", "--seeds", "1", "--eval-episodes",
            "1", "--env-opt", "horizon=24", "--env-opt", "arrival_scale=4", "--no-progress", "--no-reference"]
    with caplog.at_level("INFO"):
        assert cli.main(args + ["--out", str(out)]) == 0
    assert "references off: 1 = the best method measured" in caplog.text
    assert {c["method"] for c in _cells(out)} == {"edf", "random"}
    assert json.loads((out / "compare.json").read_text())["references"] is False
    agg = json.loads((out / "aggregate.json").read_text())
    assert "1 = the best mean of a method without evaluation violations measured in this comparison" in agg["normalisation"]
    (t,) = agg["tasks"]
    if t["excluded"] is None:  # edf above random on that day
        assert t["rule"] == "best-measured" and t["one_from"] == "edf"
        assert [s["score"] for s in agg["scores"] if s["method"] == "edf"] == [pytest.approx(1.0)]


# ------------------------------------------------------------------------------------------------
# the rules on hand-made cells
# ------------------------------------------------------------------------------------------------
def _cell(method: str, scenario: str, seed: int, value: float, viol: float = 0.0, reference: bool = False) -> dict:
    domain = scenario.split("/")[0]
    metric = compare_tables.domain_metric(domain)[0]
    return {"method": method, "scenario": scenario, "domain": domain, "seed": seed, "setting": "",
            "reference": reference, "eval": {metric: value, compare_tables.VIOL_KEY: viol}}


def test_a_method_above_cpsat_ref_gives_the_one_and_is_named():
    cells = [_cell("random", "assembly/J10R3", s, v, reference=True) for s, v in ((0, 1.0), (1, 3.0))]
    cells += [_cell("cpsat-ref", "assembly/J10R3", s, 10.0, reference=True) for s in (0, 1)]
    cells += [_cell("dispatch", "assembly/J10R3", s, v) for s, v in ((0, 6.0), (1, 8.0))]
    (t,), scores = normalised_scores(cells)
    assert (t["zero"], t["one"], t["one_from"], t["beats_reference"]) == (2.0, 10.0, "cpsat-ref", [])
    assert [s["score"] for s in scores if s["method"] == "dispatch"] == [0.5, 0.75]
    cells += [_cell("lirl-ddpg", "assembly/J10R3", s, v) for s, v in ((0, 11.0), (1, 13.0))]
    (t,), scores = normalised_scores(cells)
    assert (t["one"], t["one_from"], t["beats_reference"], t["reference_value"]) == (12.0, "lirl-ddpg", ["lirl-ddpg"],
                                                                                     10.0)
    assert "above cpsat-ref: lirl-ddpg" in t["note"]
    assert [s["score"] for s in scores if s["method"] == "cpsat-ref"] == [0.8, 0.8]
    (t,), _ = normalised_scores(cells, references=False)  # the reference cells left out: today's rule
    assert (t["rule"], t["one_from"], t["one"]) == ("best-measured", "lirl-ddpg", 12.0)


def test_revenue_above_the_bound_raises_naming_the_cell_unless_it_violated():
    ev = "evgrid/default"
    cells = [_cell(BOUND, ev, s, b, reference=True) for s, b in ((0, 10.0), (1, 20.0))]
    cells += [_cell("random", ev, s, r, reference=True) for s, r in ((0, 6.0), (1, 14.0))]
    cells += [_cell("edf", ev, s, r) for s, r in ((0, 10.0), (1, 17.0))]
    (t,), scores = normalised_scores(cells)
    assert t["rule"] == "bound" and t["one"] == 15.0 and t["zero"] == 10.0  # random's mean gap to the bound: 5
    assert [s["score"] for s in scores if s["method"] == "edf"] == [1.0, pytest.approx(0.4)]
    assert [s["score"] for s in scores if s["method"] == "random"] == [pytest.approx(0.2), pytest.approx(-0.2)]
    # llf's 10.5 on seed 0 is above the bound of seed 0's days (10), though below the mean bound (15): a bug
    bad = cells + [_cell("llf", ev, 0, 10.5), _cell("llf", ev, 1, 12.0)]
    with pytest.raises(RuntimeError, match="llf on evgrid/default seed 0 earns revenue 10.5 above the session-bound 10"):
        normalised_scores(bad)
    raw = cells + [_cell("ddpg-raw", ev, 0, 10.5, viol=3.0), _cell("ddpg-raw", ev, 1, 12.0, viol=0.0)]
    (t,), scores = normalised_scores(raw)  # unprojected, with violations: allowed above the bound, and named
    assert t["above_bound"] == [{"method": "ddpg-raw", "seed": 0, "score": pytest.approx(1.1)}]
    assert "above the bound with violations: ddpg-raw" in t["note"]


def test_a_method_with_evaluation_violations_never_gives_the_one():
    """An unprojected baseline whose rejected actions leave a short, cheap schedule may out-score every feasible
    method on the objective alone; the 1 is the best method that violated nothing."""
    sc = "assembly/J10R3"
    cells = [_cell("random", sc, s, v, reference=True) for s, v in ((0, 1.0), (1, 3.0))]
    cells += [_cell("cpsat-ref", sc, s, 10.0, reference=True) for s in (0, 1)]
    cells += [_cell("pdqn", sc, s, 30.0, viol=1e4) for s in (0, 1)]
    (t,), scores = normalised_scores(cells)
    assert (t["one"], t["one_from"], t["beats_reference"]) == (10.0, "cpsat-ref", [])
    assert [s["score"] for s in scores if s["method"] == "pdqn"] == [3.5, 3.5]  # scored, never the scale
    (t,), _ = normalised_scores(cells, references=False)  # without cpsat-ref no feasible method is above random
    assert t["one_from"] == "random" and "nothing to scale by" in t["excluded"]
