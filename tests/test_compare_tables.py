"""The comparison's tables on hand-made cells: the domain metric and each domain's secondary metrics with their
95 % t intervals worked by hand, a metric a cell lacks shown as "-" (never 0), the violations per episode beside
the per-1,000-steps rate, the same table in tables.md, tables.csv and the HTML report, and every table metric
a key that the domain's env reports (no invented names)."""

from __future__ import annotations

import csv
import importlib.util
import json
import math

import numpy as np
import pytest

from cps_lirl import cli
from cps_lirl.experiments import compare, report
from cps_lirl.experiments.compare_tables import (SECONDARY, VIOL_EP_KEY, VIOL_KEY, domain_tables, table_metrics,
                                                 table_rows, tables_markdown)

#: t_{0.975, 2} (three seeds), from a t table
T3 = 4.302652729911275


def _cell(method: str, seed: int, eval_: dict, train: dict | None = None, domain: str = "assembly",
          reference: bool = False) -> dict:
    scenario = {"assembly": "assembly/J10R3", "evgrid": "evgrid/default", "traffic": "traffic/grid3x5"}[domain]
    return {"method": method, "scenario": scenario, "domain": domain, "seed": seed, "setting": "",
            "kind": "learner" if train is not None else "policy", "reference": reference, "run": None,
            "export": None, "wall_s": 10.0 + seed, "cpu_s": 5.0, "train": train, "eval": eval_}


def _row(rows: list[dict], method: str, phase: str, metric: str) -> dict | None:
    return next((r for r in rows if (r["method"], r["phase"], r["metric"]) == (method, phase, metric)), None)


def _assembly_cells() -> list[dict]:
    """Three seeds of a learner (seed 2 an older cell without ``energy``), three of a policy that never reports
    ``completed``; one cell counts only the loop's ``cost/episode``."""
    makespan, energy, viol, steps = (10.0, 12.0, 17.0), (100.0, 110.0), (3.0, 0.0, 6.0), (50.0, 40.0, 60.0)
    cells = []
    for s in range(3):
        ev = {"objective": 1.0 + s, "makespan": makespan[s], "completed": 1.0, "steps": steps[s],
              "violations": viol[s], "cost/episode": viol[s], VIOL_KEY: 1000 * viol[s] / steps[s]}
        if s < 2:
            ev["energy"] = energy[s]
        tr = {"objective": 0.5 * s, "makespan": 20.0 + s, "energy": 200.0, "completed": 1.0, "violations": 2.0 * s,
              VIOL_KEY: 7.0}
        cells.append(_cell("lirl-ddpg", s, ev, tr))
        pol = {"objective": -1.0, "makespan": 30.0 + s, "energy": 300.0, "cost/episode": 4.0 + s, VIOL_KEY: 80.0}
        cells.append(_cell("dispatch", s, pol))
    return cells


def test_secondary_metric_mean_and_t_interval_by_hand():
    rows = table_rows(_assembly_cells())
    r = _row(rows, "lirl-ddpg", "eval", "makespan")
    # 10, 12, 17: mean 13, sample variance (9 + 1 + 16) / 2 = 13
    assert r["n"] == 3 and r["mean"] == pytest.approx(13.0, rel=1e-12)
    assert r["ci95_half_width"] == pytest.approx(T3 * math.sqrt(13.0) / math.sqrt(3.0), rel=1e-9)
    assert (r["ci95_low"], r["ci95_high"]) == pytest.approx((13.0 - r["ci95_half_width"], 13.0 + r["ci95_half_width"]))
    t = _row(rows, "lirl-ddpg", "train", "makespan")  # 20, 21, 22: mean 21, s = 1
    assert t["mean"] == pytest.approx(21.0) and t["ci95_half_width"] == pytest.approx(T3 / math.sqrt(3.0), rel=1e-9)
    assert _row(rows, "lirl-ddpg", "eval", "completed")["mean"] == 1.0


def test_a_metric_a_cell_lacks_is_left_out_never_zero():
    cells = _assembly_cells()
    rows = table_rows(cells)
    energy = _row(rows, "lirl-ddpg", "eval", "energy")  # seed 2 has no energy: the mean of 100 and 110 over 2
    assert energy["n"] == 2 and energy["mean"] == pytest.approx(105.0)
    assert _row(rows, "dispatch", "eval", "completed") is None  # no cell reports it: no row, not a 0
    assert not any(r["method"] == "dispatch" and r["phase"] == "train" for r in rows)  # a policy does not train
    (table,) = domain_tables(rows)
    col = {h: i for i, h in enumerate(table.header)}
    by = {r[2]: r for r in table.rows}
    assert by["lirl-ddpg"][col["seeds"]] == "3"
    assert by["lirl-ddpg"][col["energy J (eval)"]] == "105 ± 64 (2 of 3 seeds)"  # 12.706 x 7.071 / sqrt 2 = 63.5
    assert by["dispatch"][col["completed (share of episodes) (eval)"]] == "-"
    assert by["dispatch"][col["makespan s (train)"]] == "-"
    md = tables_markdown(rows)
    line = next(ln for ln in md.splitlines() if "| dispatch |" in ln)
    assert "| - |" in line and " 0 ± " not in line


def test_violations_per_episode_beside_the_rate_per_1000_steps():
    rows = table_rows(_assembly_cells())
    ep = _row(rows, "lirl-ddpg", "eval", VIOL_EP_KEY)  # 3, 0, 6 violations in the cells' evaluation episodes
    assert ep["n"] == 3 and ep["mean"] == pytest.approx(3.0)
    assert ep["ci95_half_width"] == pytest.approx(T3 * 3.0 / math.sqrt(3.0), rel=1e-9)  # s = 3
    rate = _row(rows, "lirl-ddpg", "eval", VIOL_KEY)
    assert rate["mean"] == pytest.approx(np.mean([60.0, 0.0, 100.0]))
    # no env count: the loop's cost/episode (4, 5, 6)
    assert _row(rows, "dispatch", "eval", VIOL_EP_KEY)["mean"] == pytest.approx(5.0)
    # training: the train block's episodes (the final 10 %), 0, 2, 4
    assert _row(rows, "lirl-ddpg", "train", VIOL_EP_KEY)["mean"] == pytest.approx(2.0)
    (table,) = domain_tables(rows)
    assert table.header[-6:] == ["violations/1k steps (eval)", "violations/1k steps (train)",
                                 "violations/episode (eval)", "violations/episode (train)", "wall s", "CPU s"]


def test_violations_per_episode_of_a_cell_built_as_compare_builds_it():
    """Per episode = the eval block's mean of ``violations`` (``compare.run_cell``: the summary's mean over the
    episodes), so per episode x episodes = the violations per 1,000 steps x the steps / 1,000; the env's count
    wins over the loop's ``cost/episode`` as in ``compare._violation_rate``."""
    episodes = [{"violations": 2.0, "cost/episode": 9.0, "steps": 40.0}, {"violations": 7.0, "cost/episode": 9.0,
                                                                          "steps": 60.0}]
    block = {k: float(np.mean([e[k] for e in episodes])) for k in episodes[0]}
    block[VIOL_KEY] = compare._violation_rate(episodes)
    rows = table_rows([_cell("m", 0, block)])
    per_ep = _row(rows, "m", "eval", VIOL_EP_KEY)["mean"]
    assert per_ep == pytest.approx(4.5)
    assert per_ep * len(episodes) == pytest.approx(_row(rows, "m", "eval", VIOL_KEY)["mean"] * 100.0 / 1000.0)


def test_the_ev_table_has_revenue_energy_unsatisfied_cars_peak_and_violations():
    cells = [_cell("edf", s, {"revenue": 60.0 + s, "energy_delivered_kwh": 150.0, "unsatisfied_cars": float(s),
                              "peak_transformer_kva": 180.0, "peak_transformer_loading": 0.9, "violations": 0.0,
                              VIOL_KEY: 0.0}, domain="evgrid")
             for s in range(2)]
    cells.append(_cell("session-bound", 0, {"revenue": 70.0, "violations": 0.0, VIOL_KEY: float("nan")},
                       domain="evgrid", reference=True))
    (table,) = domain_tables(table_rows(cells))
    assert [h for h in table.header if h.endswith("(eval)")] == [
        "revenue (eval)", "delivered kWh (eval)", "unsatisfied cars (eval)", "peak kVA (eval)",
        "peak kVA / rating (eval)", "violations/1k steps (eval)", "violations/episode (eval)"]
    col = {h: i for i, h in enumerate(table.header)}
    edf, bound = table.rows
    assert edf[col["unsatisfied cars (eval)"]] == "0.5 ± 6.4"  # 0, 1: 12.706 x 0.7071 / sqrt 2
    assert edf[col["peak kVA (eval)"]] == "180 ± 0"
    assert bound[col["delivered kWh (eval)"]] == "-" and bound[col["violations/1k steps (eval)"]] == "-"
    assert table.reference == [False, True]
    assert "| session-bound *(reference)* |" in tables_markdown(table_rows(cells))


def test_report_renders_the_same_table_as_the_markdown(tmp_path):
    cells = _assembly_cells()
    text = report.render(tmp_path, cells)
    (table,) = domain_tables(table_rows(cells))
    head = "".join(f"<th>{h}</th>" for h in table.header)
    assert head in text
    assert "<td>105 ± 64 (2 of 3 seeds)</td>" in text and "violations/episode (eval)" in text


def test_summarise_only_rebuilds_the_tables_from_cell_files(tmp_path, capsys):
    out = tmp_path / "cmp"
    (out / "cells").mkdir(parents=True)
    for c in _assembly_cells():
        (out / "cells" / f"{compare.cell_name(c['method'], c['scenario'], None, None, c['seed'])}.json").write_text(
            json.dumps(c))
    assert cli.main(["compare", "--summarise-only", "--out", str(out)]) == 0
    md = (out / "tables.md").read_text()
    assert "makespan s (eval)" in md and "105 ± 64 (2 of 3 seeds)" in md
    with (out / "tables.csv").open() as f:
        got = {(r["method"], r["phase"], r["metric"]): r for r in csv.DictReader(f)}
    assert float(got[("lirl-ddpg", "eval", VIOL_EP_KEY)]["mean"]) == pytest.approx(3.0)
    assert ("dispatch", "eval", "completed") not in got
    assert (out / "report.html").is_file()


@pytest.mark.parametrize("scenario,policy,opts", [("assembly/J10R3", "random", {}),
                                                  ("evgrid/default", "edf", {"horizon": 24}),
                                                  ("traffic/grid3x5", "fixed-time", {"horizon": 60})])
def test_every_table_metric_is_a_key_the_env_reports(scenario, policy, opts):
    if scenario.startswith("traffic") and importlib.util.find_spec("libsumo") is None:
        pytest.skip("traffic needs libsumo")
    from cps_lirl.experiments.run import evaluate

    domain = scenario.split("/")[0]
    mean = evaluate(scenario, policy=policy, episodes=1, env_options=opts).summary()["mean"]
    assert domain in SECONDARY
    for m in table_metrics(domain):
        if m.key == VIOL_KEY:
            continue  # compare adds it to each cell
        key = "violations" if m.key == VIOL_EP_KEY else m.key
        assert key in mean, (domain, m.key)


def test_only_feasible_finished_cells_are_pooled_in_the_aggregate(tmp_path):
    """An unprojected baseline's cells with evaluation violations, and an assembly cell whose schedule did not
    finish (its makespan and energy are the part done only, so its objective is above every complete one), keep
    their scores and rows but stay out of the IQM and the probabilities of improvement."""
    from cps_lirl.experiments.compare_tables import aggregate, aggregate_markdown, unpooled_reason

    def ev(obj: float, viol: float = 0.0, completed: float = 1.0) -> dict:
        return {"objective": obj, "violations": viol, VIOL_KEY: 20.0 * viol, "completed": completed}

    cells = []
    for s in range(3):
        cells.append(_cell("random", s, ev(8.0 + 0.1 * s)))
        cells.append(_cell("cpsat-ref", s, ev(10.0), reference=True))
        cells.append(_cell("lirl", s, ev(9.0 + 0.1 * s), train={}))
        cells.append(_cell("raw", s, ev(26.0, viol=400.0, completed=0.0), train={}))  # rejected, cut at the cap
        cells.append(_cell("cut", s, ev(20.0, completed=0.0), train={}))  # no violation but unfinished
    assert unpooled_reason(cells[3], "assembly") == "evaluation violations"
    assert unpooled_reason(cells[4], "assembly") == "unfinished (completed 0)"
    assert unpooled_reason(cells[2], "assembly") is None
    # evgrid's "completed" counts cars unplugged full: not a finished-episode flag there
    assert unpooled_reason(_cell("edf", 0, {"revenue": 5.0, "completed": 3.0}, domain="evgrid"), "evgrid") is None
    agg = aggregate(cells, reps=200)
    assert set(agg["iqm"]) == {"random", "cpsat-ref", "lirl"}
    assert agg["unpooled"] == {"raw": {"evaluation violations": 3}, "cut": {"unfinished": 3}}
    # the scores are still there (random 0, cpsat-ref 1: zero = 8.1, one = 10): raw's is (26 - 8.1) / 1.9
    raw = [x for x in agg["scores"] if x["method"] == "raw"]
    assert len(raw) == 3 and raw[0]["score"] == pytest.approx((26.0 - 8.1) / 1.9)
    assert all("raw" not in (p["x"], p["y"]) for p in agg["probability_of_improvement"])
    assert agg["iqm"]["lirl"]["iqm"] == pytest.approx((9.1 - 8.1) / 1.9)  # IQM of 3 runs: the middle one
    md = aggregate_markdown(agg)
    assert "## Not pooled" in md and "| raw | 3 | evaluation violations: 3 |" in md
    page = report.render(tmp_path, cells, agg)
    assert "<h3>Not pooled</h3>" in page and "unfinished: 3" in page


def test_training_violations_per_episode_cover_every_training_episode(tmp_path):
    """compare.train_metrics: the metric columns are the final 10 % of the episodes, the violation columns all of
    them (20 episodes: the tail is the last 2; the env's count wins over the loop's cost/episode, which an
    episode without the env's count falls back to)."""
    from cps_lirl.experiments.run import EpisodeLog

    log = EpisodeLog(tmp_path / "episodes.csv", None)
    for ep in range(20):
        row = {"episode": ep, "objective": float(ep), "cost/episode": 100.0, "charts/length": 50.0,
               "violations": float(ep)}
        if ep == 0:
            row["violations"] = ""  # counted by the loop only: cost/episode
        log.append(row)
    m = compare.train_metrics(tmp_path)
    assert m["objective"] == pytest.approx(18.5)  # episodes 18 and 19
    assert m[VIOL_EP_KEY] == pytest.approx((100.0 + sum(range(1, 20))) / 20)
    assert m[VIOL_KEY] == pytest.approx(1000.0 * (100.0 + sum(range(1, 20))) / (20 * 50.0))
    rows = table_rows([_cell("m", 0, {"objective": 1.0}, train=m)])
    assert _row(rows, "m", "train", VIOL_EP_KEY)["mean"] == pytest.approx(m[VIOL_EP_KEY])
