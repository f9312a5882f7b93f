"""The agents on the parameterised view run through the same train / evaluate path as LIRL (issue 18)."""

from __future__ import annotations

import csv

import pytest

from cps_lirl.errors import ConfigError
from cps_lirl.experiments.run import RunConfig, evaluate, train


def _rows(run):
    with open(run / "episodes.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_ddpg_raw_trains_evaluates_and_counts_violations(tmp_path):
    run = train(RunConfig(scenario="assembly/J10R3", agent="ddpg-raw", episodes=2, seed=0,
                          agent_options={"mask": True, "learning_starts": 20, "batch_size": 16}), tmp_path,
                progress=False)
    rows = _rows(run)
    assert len(rows) == 2
    # unprojected: the trajectories over their boxes break the polytope, and the checker counts it
    assert all(float(r["cost/episode"]) == float(r["violations"]) > 0 for r in rows)
    res = evaluate(str(run), episodes=1, export=tmp_path / "export")
    m = res.episodes[0]
    assert m["completed"] == 1.0 and m["rejected"] == 0  # masked: never an infeasible slot
    assert (tmp_path / "export" / "schedule.json").is_file()


def test_an_unprojected_agent_refuses_the_projection(tmp_path):
    with pytest.raises(ConfigError, match="projection"):
        train(RunConfig(scenario="assembly/J10R3", agent="ddpg-raw", episodes=1,
                        env_options={"projection": "lirl"}), tmp_path, progress=False)


def test_multi_agent_baseline_counts_the_network_violations_once_per_step(tmp_path):
    pytest.importorskip("libsumo")
    run = train(RunConfig(scenario="traffic/grid3x5", agent="pdqn", episodes=1, seed=0,
                          env_options={"horizon": 120}, agent_options={"mask": True}), tmp_path, progress=False)
    (row,) = _rows(run)
    assert float(row["cost/episode"]) == float(row["violations"])
