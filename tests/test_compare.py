"""``cps-lirl compare``: cells, tidy results, tables with t intervals, the normalised aggregate, the HTML report,
rerun = no new work, bad input = one line and nothing written, and the statistics on hand-worked samples."""

from __future__ import annotations

import base64
import csv
import json
import logging
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

from cps_lirl import cli
from cps_lirl.experiments import compare
from cps_lirl.experiments.compare import CompareConfig, MethodConfig, load_toml, plan, validate
from cps_lirl.experiments.stats import (iqm, probability_of_improvement, stratified_bootstrap_iqm,
                                        stratified_bootstrap_poi, t_ci)

#: two fast methods (a learner with a 1-episode budget, the random reference) x two domains x two seeds; without
#: the best-known references (their own tests: tests/test_compare_references.py)
ARGS = ["compare", "--methods", "lirl-ddpg,random", "--scenarios", "assembly/J10R3,evgrid/default", "--seeds", "2",
        "--episodes", "1", "--eval-episodes", "1", "--env-opt", "evgrid/default:horizon=24",
        "--env-opt", "evgrid/default:arrival_scale=8", "--no-progress", "--no-reference"]
CELLS = {(m, s, seed) for m in ("lirl-ddpg", "random") for s in ("assembly/J10R3", "evgrid/default") for seed in (0, 1)}


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("compare") / "cmp"
    assert cli.main(ARGS + ["--out", str(out)]) == 0
    return out


def _csv(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def test_results_csv_has_a_row_per_cell_phase_and_metric(grid):
    rows = _csv(grid / "results.csv")
    assert list(rows[0]) == ["method", "scenario", "domain", "seed", "setting", "phase", "metric", "value"]
    evals = {(r["method"], r["scenario"], int(r["seed"])) for r in rows if r["phase"] == "eval"}
    trains = {(r["method"], r["scenario"], int(r["seed"])) for r in rows if r["phase"] == "train"}
    assert evals == CELLS
    assert trains == {c for c in CELLS if c[0] == "lirl-ddpg"}  # a policy has no training phase
    for r in rows:
        assert r["domain"] == r["scenario"].split("/")[0]
    for method, scenario, seed in CELLS:
        metric = {"assembly/J10R3": "objective", "evgrid/default": "revenue"}[scenario]
        got = [r for r in rows if (r["method"], r["scenario"], int(r["seed"]), r["phase"]) == (method, scenario, seed, "eval")]
        names = {r["metric"] for r in got}
        assert {metric, "violations_per_1k_steps", "charts/episodic_return"} <= names
        cell = json.loads((grid / "cells" / f"{compare.cell_name(method, scenario, None, None, seed)}.json").read_text())
        value = next(float(r["value"]) for r in got if r["metric"] == metric)
        assert value == pytest.approx(cell["eval"][metric], rel=1e-12)


def test_tables_mean_and_t_interval_over_seeds(grid):
    results = _csv(grid / "results.csv")
    table = _csv(grid / "tables.csv")
    for scenario, metric in (("assembly/J10R3", "objective"), ("evgrid/default", "revenue")):
        for method in ("lirl-ddpg", "random"):
            for phase in ("eval", "train") if method == "lirl-ddpg" else ("eval",):
                vals = [float(r["value"]) for r in results if (r["method"], r["scenario"], r["phase"], r["metric"])
                        == (method, scenario, phase, metric)]
                row = next(r for r in table if (r["method"], r["scenario"], r["phase"], r["metric"])
                           == (method, scenario, phase, metric))
                assert int(row["n"]) == 2 and len(vals) == 2
                assert float(row["mean"]) == pytest.approx(np.mean(vals), rel=1e-12)
                half = 12.706204736174705 * np.std(vals, ddof=1) / math.sqrt(2)  # t_{0.975, 1}
                assert float(row["ci95_half_width"]) == pytest.approx(half, rel=1e-9, abs=1e-12)
            assert any((r["method"], r["scenario"], r["metric"]) == (method, scenario, "violations_per_1k_steps")
                       for r in table)
        assert not any(r["method"] == "random" and r["phase"] == "train" for r in table)
    md = (grid / "tables.md").read_text()
    assert "## assembly (objective, higher is better)" in md and "## evgrid (revenue, higher is better)" in md
    assert "violations/1k steps (train)" in md and "violations/episode (eval)" in md


def test_aggregate_random_is_zero_and_best_is_one_on_each_scenario(grid):
    agg = json.loads((grid / "aggregate.json").read_text())
    assert "1 = the best mean of a method without evaluation violations measured in this comparison" in agg["normalisation"]
    tasks = [t for t in agg["tasks"] if not t["excluded"]]
    assert {t["scenario"] for t in tasks} == {"assembly/J10R3", "evgrid/default"}  # both measured above random
    for t in tasks:
        mean = {m: np.mean([s["score"] for s in agg["scores"] if (s["method"], s["scenario"]) == (m, t["scenario"])])
                for m in ("lirl-ddpg", "random")}
        assert mean["random"] == pytest.approx(0.0, abs=1e-12)
        assert mean[t["best"]] == pytest.approx(1.0, abs=1e-12)
        assert max(mean.values()) == pytest.approx(1.0, abs=1e-12)
    for m in ("lirl-ddpg", "random"):
        r = agg["iqm"][m]
        assert r["ci95_low"] <= r["iqm"] <= r["ci95_high"] and r["tasks"] == 2 and r["runs_per_task"] == 2
    (poi,) = agg["probability_of_improvement"]
    assert (poi["x"], poi["y"]) == ("lirl-ddpg", "random") and 0 <= poi["p_x_better"] <= 1


def test_report_is_one_html_file_with_its_images(grid):
    text = (grid / "report.html").read_text()
    images = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert len(images) >= 3  # a learning-curve figure per domain, the aggregate bars
    for b in images:
        assert base64.b64decode(b).startswith(b"\x89PNG\r\n\x1a\n")
    assert not re.search(r'(src|href)="(?!data:)', text)  # nothing to fetch: opens offline
    assert "<h2>assembly" in text and "<h2>evgrid" in text and "Cross-domain aggregate" in text


def test_rerun_does_no_new_work(grid, monkeypatch):
    files = sorted((grid / "cells").glob("*.json"))
    assert len(files) == len(CELLS)
    before = {p: p.stat().st_mtime_ns for p in files}
    runs_before = sorted(p.name for p in (grid / "runs").iterdir())

    def no_work(*a, **k):
        raise AssertionError(f"a finished cell ran again: {a[2:]}")

    monkeypatch.setattr(compare, "run_cell", no_work)
    assert cli.main(ARGS + ["--out", str(grid)]) == 0
    assert {p: p.stat().st_mtime_ns for p in sorted((grid / "cells").glob("*.json"))} == before
    assert sorted(p.name for p in (grid / "runs").iterdir()) == runs_before


def test_a_learner_cell_without_its_file_resumes_its_run(grid, caplog):
    name = compare.cell_name("lirl-ddpg", "evgrid/default", None, None, 1)
    (grid / "cells" / f"{name}.json").unlink()  # as if killed after training, before the cell file
    (run_dir,) = (grid / "runs" / name).iterdir()
    n_rows = len(_csv(run_dir / "episodes.csv"))
    with caplog.at_level(logging.INFO):
        assert cli.main(ARGS + ["--out", str(grid)]) == 0
    assert (grid / "cells" / f"{name}.json").is_file()
    assert [p.name for p in (grid / "runs" / name).iterdir()] == [run_dir.name]  # the same run, resumed
    assert len(_csv(run_dir / "episodes.csv")) == n_rows
    assert "1 to run" in caplog.text and "resuming" in caplog.text


def test_a_finished_cell_with_another_budget_is_an_error_not_reused(grid, capsys):
    before = {p: p.stat().st_mtime_ns for p in (grid / "cells").glob("*.json")}
    results = (grid / "results.csv").stat().st_mtime_ns
    assert cli.main([a if a != "1" or i != ARGS.index("--eval-episodes") + 1 else "2" for i, a in enumerate(ARGS)]
                    + ["--out", str(grid)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "was run with other eval_episodes" in err, err
    assert {p: p.stat().st_mtime_ns for p in (grid / "cells").glob("*.json")} == before
    assert (grid / "results.csv").stat().st_mtime_ns == results


@pytest.mark.parametrize("extra, needle", [
    (["--methods", "lirl-ddpg,nosuch"], "'methods' has 'nosuch'"),
    (["--axis", "nosuch=1,2"], "'axis' is 'nosuch', an option of none of the scenarios"),
    (["--axis", "alpha=0.1,2"], "'alpha' is 2.0"),
    (["--axis", "alpha"], "--axis 'alpha': expected KEY=V1,V2"),
    (["--env-opt", "evgrid/large:horizon=24"], "names 'evgrid/large', not among the scenarios"),
    (["--episodes", "0"], "'episodes' is 0"),
])
def test_bad_input_is_one_line_exit_2_and_nothing_written(tmp_path, capsys, extra, needle):
    out = tmp_path / "cmp"
    assert cli.main(ARGS + extra + ["--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err
    assert not out.exists()


def test_a_policy_of_another_domain_is_skipped_with_one_line(caplog):
    cfg = CompareConfig(methods=[MethodConfig("dispatch"), MethodConfig("edf")],
                        scenarios=["assembly/J10R3", "evgrid/default"], seeds=2, axis=("alpha", [0.1, 0.9]))
    validate(cfg)
    with caplog.at_level(logging.INFO):
        cells = plan(cfg)
    assert {(m, s) for m, s, *_ in cells} == {("dispatch", "assembly/J10R3"), ("edf", "evgrid/default"),
                                              ("random", "assembly/J10R3"), ("random", "evgrid/default"),
                                              ("cpsat-ref", "assembly/J10R3"), ("session-bound", "evgrid/default")}
    assert {(s, k, v) for _, s, k, v, _ in cells} == {("assembly/J10R3", "alpha", 0.1), ("assembly/J10R3", "alpha", 0.9),
                                                      ("evgrid/default", None, None)}  # evgrid has no alpha
    assert caplog.text.count("skip dispatch on evgrid/default") == 1
    assert caplog.text.count("skip edf on assembly/J10R3") == 1
    assert "axis 'alpha' does not apply to evgrid/default" in caplog.text


def test_toml_file(tmp_path):
    p = tmp_path / "c.toml"
    p.write_text('scenarios = ["assembly/J10R3"]\nseeds = 2\naxis = {alpha = [0.1, 0.9]}\n'
                 '[env_options."assembly/J10R3"]\nphysical_check = true\n'
                 '[methods.lirl-ddpg]\nepisodes = 4\noptions = {batch_size = 32}\n[methods.dispatch]\n')
    cfg = CompareConfig(**load_toml(p))
    validate(cfg)
    assert [m.name for m in cfg.methods] == ["lirl-ddpg", "dispatch"]
    assert cfg.budget("lirl-ddpg") == 4 and cfg.budget("dispatch") is None
    assert cfg.method("lirl-ddpg").options == {"batch_size": 32} and cfg.axis == ("alpha", [0.1, 0.9])
    p.write_text('scenarios = ["assembly/J10R3"]\nsede = 2\n')
    with pytest.raises(Exception, match="'sede' is not a key"):
        load_toml(p)


# ------------------------------------------------------------------------------------------------
# statistics on hand-worked samples
# ------------------------------------------------------------------------------------------------
def test_t_interval_of_a_hand_worked_sample():
    ci = t_ci([1.0, 2.0, 3.0, 4.0])
    # mean 2.5; s = sqrt(((1.5^2 + 0.5^2) * 2) / 3) = sqrt(5/3); t_{0.975, 3} = 3.182446305...
    assert ci.mean == 2.5 and ci.n == 4
    assert ci.half_width == pytest.approx(3.1824463052837078 * math.sqrt(5 / 3) / 2, rel=1e-12)
    assert ci.half_width == pytest.approx(2.0542602567605, rel=1e-12)
    assert math.isnan(t_ci([7.0]).half_width) and t_ci([7.0]).mean == 7.0


def test_iqm_and_probability_of_improvement_by_hand():
    assert iqm(np.array([[0.0, 1.0, 2.0, 100.0]])) == pytest.approx(1.5)  # the middle half: 1, 2
    x, y = np.array([[1.0], [3.0]]), np.array([[2.0], [2.0]])
    assert probability_of_improvement(x, y) == 0.5  # pairs (1,2) lose, (3,2) win
    assert probability_of_improvement(np.array([[2.0]]), np.array([[2.0]])) == 0.5  # a tie counts one half
    assert stratified_bootstrap_poi(np.array([[5.0, 5.0]]), np.array([[1.0, 1.0]]), reps=50) == (1.0, 1.0, 1.0)


def test_bootstrap_resamples_within_each_task():
    # task 0 all 0, task 1 all 1: a stratified resample always keeps half of each, so every replicate's IQM is 0.5
    scores = np.array([[0.0, 1.0]] * 4)
    est = stratified_bootstrap_iqm(scores, reps=200, seed=3)
    assert est == (0.5, 0.5, 0.5)
    spread = stratified_bootstrap_iqm(np.array([[0.0], [1.0], [2.0], [3.0]]), reps=500, seed=3)
    assert spread.low < spread.point < spread.high


def test_a_masked_form_is_its_own_method_beside_the_agent():
    from cps_lirl.errors import ConfigError

    cfg = CompareConfig([MethodConfig("pdqn", 1), MethodConfig("pdqn+mask", 1)], ["assembly/J10R3"], seeds=1,
                        references=False)
    validate(cfg)
    assert "mask" not in cfg.method("pdqn").options and cfg.method("pdqn+mask").options["mask"] is True
    assert {c[0] for c in plan(cfg, quiet=True)} == {"pdqn", "pdqn+mask", "random"}
    with pytest.raises(ConfigError, match=r"'lirl-ppo\+mask' \(lirl-ppo has no mask option\)"):
        validate(CompareConfig([MethodConfig("lirl-ppo+mask")], ["assembly/J10R3"], seeds=1))


def test_an_axis_over_a_station_field(tmp_path):
    """A station study as a comparison: ``--axis station_opt=transformer.kva=A,transformer.kva=B`` runs every
    method under each transformer size; each cell's export states the size its env was built with, and its feeder
    never exceeds it."""
    out = tmp_path / "cmp"
    args = ["compare", "--methods", "edf", "--scenarios", "evgrid/default", "--seeds", "1", "--eval-episodes", "1",
            "--env-opt", "horizon=24", "--env-opt", "arrival_scale=8", "--no-progress", "--no-reference",
            "--axis", "station_opt=transformer.kva=200,transformer.kva=315", "--out", str(out)]
    assert cli.main(args) == 0
    rows = _csv(out / "results.csv")
    assert {r["setting"] for r in rows if r["method"] == "edf"} == {"station_opt=transformer.kva=200",
                                                                     "station_opt=transformer.kva=315"}
    for kva in (200, 315):
        cell = out / "exports" / f"evgrid-default__station_opt=transformer.kva={kva}__edf__s0"
        assert json.loads((cell / "limits.json").read_text())["transformer_kva"] == kva
        feeder = _csv(cell / "feeder.csv")
        assert {float(r["transformer_kva_limit"]) for r in feeder} == {kva}
        assert max(float(r["transformer_kva"]) for r in feeder) <= kva * (1 + 1e-6)


def test_each_cell_records_its_wall_and_cpu_seconds_and_the_tables_show_their_mean(grid):
    """A learner cell trains and evaluates in its process: CPU seconds are positive and cannot exceed what the
    cell's threads could use in its wall time; the tables' cost row is the mean over the seeds."""
    table = _csv(grid / "tables.csv")
    for method, scenario, seed in CELLS:
        cell = json.loads((grid / "cells" / f"{compare.cell_name(method, scenario, None, None, seed)}.json").read_text())
        assert cell["cpu_s"] > 0 and cell["wall_s"] > 0
        if method == "lirl-ddpg":
            assert cell["cpu_s"] <= cell["wall_s"] * (os.cpu_count() or 1) + 1.0
    for method, scenario in {(m, s) for m, s, _ in CELLS}:
        cs = [json.loads((grid / "cells" / f"{compare.cell_name(method, scenario, None, None, sd)}.json").read_text())
              for m, s, sd in CELLS if (m, s) == (method, scenario)]
        for key in ("wall_s", "cpu_s"):
            row = next(r for r in table if (r["method"], r["scenario"], r["phase"], r["metric"])
                       == (method, scenario, "cell", key))
            assert float(row["mean"]) == pytest.approx(np.mean([c[key] for c in cs]), rel=1e-12)
    assert "| wall s | CPU s |" in (grid / "tables.md").read_text()


def test_evaluation_env_options_change_only_the_evaluation_episodes(tmp_path, capsys):
    """``--eval-env-opt horizon=24`` over ``--env-opt horizon=12``: the learner trains on 12-step days and every
    method (learner and policy) is evaluated on 24-step days; the cell's identity records the override, and the
    report header shows it. A key of another scenario is one line, nothing written."""
    out = tmp_path / "cmp"
    base = ["compare", "--methods", "lirl-ppo,edf", "--scenarios", "evgrid/default", "--seeds", "1", "--episodes", "1",
            "--eval-episodes", "1", "--env-opt", "horizon=12", "--env-opt", "arrival_scale=8", "--no-progress",
            "--no-reference", "--set", "rollout_steps=12"]
    assert cli.main(base + ["--eval-env-opt", "evgrid/default:horizon=24", "--out", str(out)]) == 0
    cells = {c["method"]: c for c in compare.load_cells(out)}
    assert cells["lirl-ppo"]["train"]["steps"] == 12  # the env's steps (charts/length: its decisions)
    for method in ("lirl-ppo", "edf", "random"):
        assert cells[method]["eval"]["steps"] == 24, method
        assert cells[method]["identity"]["eval_env_options"] == {"horizon": 24}
        assert cells[method]["identity"]["env_options"]["horizon"] == 12
    assert "evaluation env options" in (out / "report.html").read_text()
    bad = tmp_path / "bad"
    assert cli.main(base + ["--eval-env-opt", "evgrid/large:horizon=24", "--out", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert "'eval_env_options' names 'evgrid/large', not among the scenarios" in err and len(err.splitlines()) == 1
    assert not bad.exists()


def test_a_comparison_without_evaluation_options_keeps_its_cells_identity():
    """Cells of a comparison that sets no ``eval_env_options`` have the identity they had before the key existed
    (so finished grids are reused, not refused)."""
    cfg = CompareConfig(methods=[MethodConfig("edf")], scenarios=["evgrid/default"], seeds=1,
                        env_options={"*": {"horizon": 24}})
    cells = compare.grid_cells(cfg, quiet=True)
    assert all(set(c.identity) == {"episodes", "eval_episodes", "options", "env_options", "setting"} for c in cells)


def test_a_learner_with_selection_is_evaluated_with_its_best_policy(tmp_path):
    """``[methods.X] selection = {every = 1, initial = true}``: the learner's run scores its greedy policy after
    every episode and before the first (``selection.csv``, ``best.json``), the cell's identity records it, and the
    evaluation reads ``best.pt``; a bad selection key or value is one line, nothing run."""
    p = tmp_path / "c.toml"
    p.write_text('scenarios = ["evgrid/default"]\nseeds = 1\nepisodes = 2\neval_episodes = 1\nreferences = false\n'
                 '[env_options."evgrid/default"]\nhorizon = 12\narrival_scale = 8\n'
                 '[methods.lirl-ppo]\noptions = {rollout_steps = 12}\nselection = {every = 1, initial = true}\n')
    cfg = CompareConfig(**load_toml(p))
    validate(cfg)
    out = tmp_path / "cmp"
    compare.run_compare(cfg, out, progress=False)
    cell = next(c for c in compare.load_cells(out) if c["method"] == "lirl-ppo")
    assert cell["identity"]["selection"] == {"every": 1, "initial": True}
    run = out / cell["run"]
    rows = _csv(run / "selection.csv")
    assert len(rows) == 3  # the untrained policy, then after episodes 1 and 2
    assert (run / "best.json").is_file() and (run / "best.pt").is_file()
    for text, needle in (("{every = 0}", "'methods.lirl-ppo.selection.every' is 0"),
                         ("{each = 2}", "'methods.lirl-ppo.selection.each' is not a key"),
                         ("{initial = true}", "without every")):
        p.write_text(p.read_text().rsplit("selection = ", 1)[0] + f"selection = {text}\n")
        with pytest.raises(Exception, match=re.escape(needle)):
            validate(CompareConfig(**load_toml(p)))
