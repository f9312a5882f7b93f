"""What EV learning depends on: the constant-latent search on training days, held-out days, selection of the start."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.experiments.run import evaluate

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "latent_ceiling.py"


def ceiling(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True, timeout=300)


def test_latent_ceiling_searches_training_days_and_reports_held_out_days():
    run = ceiling("evgrid/default", "--env-opt", "horizon=96", "--iters", "2", "--pop", "3", "--elite", "2",
                  "--train-seeds", "0-1", "--eval-seeds", "10000,10001")
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["objective"] == "revenue" and out["train_seeds"] == [0, 1] and out["eval_seeds"] == [10000, 10001]
    assert out["episodes"] == 2 * 3 * 2 and out["violations"] == 0
    assert out["best_objective"] == pytest.approx(max(out["best_per_iteration"]), abs=1e-4)  # history is rounded
    assert set(out["eval"]) == {"best", "zero"} and all(v["violations"] == 0 for v in out["eval"].values())
    # z = 0 on the held-out days is the zero-latent policy's evaluation of those days
    ref = evaluate("evgrid/default", policy="zero-latent", episodes=2, seed=10000, env_options={"horizon": 96})
    assert out["eval"]["zero"]["revenue"] == pytest.approx(np.mean([e["revenue"] for e in ref.episodes]), rel=1e-9)


def test_latent_ceiling_assembly_output_is_unchanged_without_held_out_days():
    run = ceiling("assembly/J10R3", "--alpha", "0.5", "--iters", "1", "--pop", "2", "--elite", "1")
    assert run.returncode == 0, run.stderr
    assert list(json.loads(run.stdout)) == ["scenario", "alpha", "episodes", "best_objective", "makespan", "energy",
                                            "violations", "best_latent", "best_per_iteration"]


@pytest.mark.parametrize("args, message", [(("--train-seeds", "0-x"), "seeds are 'A-B' or 'A,B,C'"),
                                           (("--init-std", "0"), "--init-std is 0.0")])
def test_latent_ceiling_bad_options_fail_clearly(args, message):
    run = ceiling("evgrid/default", *args)
    assert run.returncode == 2 and message in run.stderr


def _select_cfg(**kw):
    from cps_lirl.experiments.run import RunConfig

    base = dict(scenario="evgrid/default", agent="lirl-ppo", episodes=2, seed=0, env_options={"horizon": 48},
                agent_options={"rollout_steps": 32, "minibatch_size": 16, "mean_out_init": 0.003},
                select_every=2, select_episodes=1)
    return RunConfig(**{**base, **kw})


def test_select_initial_scores_the_untrained_policy_first(tmp_path):
    from cps_lirl.experiments.run import train
    from cps_lirl.experiments.rundir import iter_rows

    run = train(_select_cfg(select_initial=True), tmp_path, progress=False)
    scores = [(int(r["episodes_done"]), float(r["score"])) for r in iter_rows(run / "selection.csv")]
    assert [e for e, _ in scores] == [0, 2]
    best = json.loads((run / "best.json").read_text())
    assert best["score"] == max(sc for _, sc in scores) >= scores[0][1]
    plain = train(_select_cfg(), tmp_path / "plain", progress=False)
    assert [int(r["episodes_done"]) for r in iter_rows(plain / "selection.csv")] == [2]
    # scoring the start does not change the training
    assert [r["revenue"] for r in iter_rows(run / "episodes.csv")] == [r["revenue"] for r in
                                                                        iter_rows(plain / "episodes.csv")]


@pytest.mark.parametrize("kw", [{"select_initial": True, "select_every": 0}, {"select_initial": "yes"}])
def test_select_initial_bad_values_fail_clearly(tmp_path, kw):
    from cps_lirl.errors import ConfigError
    from cps_lirl.experiments.run import train

    with pytest.raises(ConfigError, match="select_initial"):
        train(_select_cfg(**kw), tmp_path, progress=False)
