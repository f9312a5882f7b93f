"""Every comparison agent trains, evaluates its run directory and exports on each domain's scenario (issue 18).

The matrix the comparison runs: the hybrid-action and safe-RL baselines on the parameterised view (unprojected,
with and without the mask) on ``assembly/J10R3``, ``evgrid/default``, ``traffic/grid3x5`` (one agent per light,
parameters shared) and ``platform/platform``, through ``cps-lirl train`` and ``cps-lirl evaluate RUN_DIR
--export``. Each run is one short episode with budgets small enough that every agent updates inside it; what is
asserted is the contract, not a score: the run writes its episode log with the violations the checker counted
(``cost/episode`` equals ``violations``: the cost the agent saw is the checker's count), the evaluation of the
run directory names the same violations per episode, and the export is written. Traffic cells start SUMO and are
marked slow.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from cps_lirl.cli import main

#: per agent, options that make one short episode contain its first updates (defaults: 128-2,048 steps first)
SMALL = {
    "pdqn": {"learning_starts": 8, "batch_size": 8},
    "mp-dqn": {"learning_starts": 8, "batch_size": 8},
    "hppo": {"rollout_steps": 16, "minibatch_size": 8},
    "cpo": {"rollout_steps": 16, "minibatch_size": 8},
    "hyar": {"random_steps": 16, "vae_pretrain_steps": 5, "learning_starts": 8, "batch_size": 8},
    "sac-lag": {"learning_starts": 8, "batch_size": 8},
    "ddpg-raw": {"learning_starts": 8, "batch_size": 8},
}
#: per scenario, the env options that keep one episode short
SCENARIOS = {
    "assembly/J10R3": [],
    "evgrid/default": ["--env-opt", "horizon=24"],
    "platform/platform": [],
    "traffic/grid3x5": ["--env-opt", "horizon=60"],
}
CELLS = [pytest.param(agent, scenario, mask, marks=[pytest.mark.slow] if scenario.startswith("traffic") else [],
                      id=f"{agent}{'+mask' if mask else ''}-{scenario}")
         for agent in SMALL for scenario in SCENARIOS for mask in ((False, True) if agent != "ddpg-raw" else (True,))
         if not (scenario == "platform/platform" and mask)]  # Platform's slots are always all feasible


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("agent, scenario, mask", CELLS)
def test_agent_trains_evaluates_and_exports_with_violations_counted(agent, scenario, mask, tmp_path, capsys):
    if scenario.startswith("traffic"):
        pytest.importorskip("libsumo")
    sets = [x for k, v in {**SMALL[agent], "mask": mask}.items() for x in ("--set", f"{k}={str(v).lower()}")]
    code = main(["train", scenario, "--agent", agent, "--episodes", "1", "--seed", "0", "--out", str(tmp_path / "runs"),
                 *SCENARIOS[scenario], *sets])
    assert code == 0, capsys.readouterr().err
    (run,) = (tmp_path / "runs").iterdir()
    (row,) = _rows(run / "episodes.csv")
    assert float(row["cost/episode"]) == float(row["violations"]) >= 0
    assert int(float(row["charts/steps"])) > 0
    code = main(["evaluate", str(run), "--episodes", "1", "--export", str(tmp_path / "export"), "--json"])
    out = capsys.readouterr().out
    assert code == 0
    res = json.loads(out[out.index("{"):])
    (ep,) = res["episodes"]
    assert ep["violations"] >= 0
    assert any((tmp_path / "export").iterdir())
