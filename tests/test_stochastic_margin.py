"""``scripts/stochastic_margin.py`` (issue 21): the learned policy and the best constant latent are evaluated on the
same held-out episodes, the search gets the learner's env steps (and less than one episode more), and the interval
is the Student-t interval over seeds."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from cps_lirl.errors import UserError
from cps_lirl.experiments.run import evaluate
from cps_lirl.experiments.rundir import iter_rows

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("stochastic_margin", ROOT / "scripts" / "stochastic_margin.py")
sm = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sm)


def test_interval_arithmetic_by_hand():
    # margins 1..5: mean 3, sd sqrt(2.5), t_{0.975,4} = 2.776445, half-width 2.776445 * sqrt(2.5) / sqrt(5)
    s = sm.margin_summary([1.0, 2.0, 3.0, 4.0, 5.0])
    assert s["mean"] == pytest.approx(3.0)
    assert s["half_width"] == pytest.approx(2.776445 * np.sqrt(0.5), rel=1e-6)
    assert s["low"] == pytest.approx(3.0 - 1.963243, abs=1e-5) and s["met"]
    assert not sm.margin_summary([-1.0, 3.0])["met"]  # mean +1 but the interval holds 0
    assert not sm.margin_summary([0.5])["met"]  # one seed: no interval


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("margin")
    args = ["assembly/J10R3", "--env-opt", "time_noise=0.3", "--smoke", "--out", str(out)]
    return out, args, sm.main(args)


def test_same_episodes_and_equal_budgets(smoke):
    out, _, s = smoke
    seeds = list(range(20_000, 20_002))
    for r in s["per_seed"]:
        L = json.loads((out / "cells" / f"learned__s{r['seed']}.json").read_text())
        C = json.loads((out / "cells" / f"constant__s{r['seed']}.json").read_text())
        assert [e["seed"] for e in L["eval"]] == [e["seed"] for e in C["eval"]] == seeds
        # the learner's budget is its training episodes' steps, as the agent counted them
        rows = list(iter_rows(Path(L["run"]) / "episodes.csv"))
        assert L["train_steps"] == int(float(rows[-1]["charts/steps"])) == sum(int(float(x["steps"])) for x in rows)
        # the search stops at the first episode that reaches the budget
        assert C["budget"] == L["train_steps"]
        assert C["steps"] - C["last_episode_steps"] < C["budget"] <= C["steps"]
        assert r["margin"] == pytest.approx(np.mean([e["objective"] for e in L["eval"]])
                                            - np.mean([e["objective"] for e in C["eval"]]))
        assert r["violations"] == 0
        assert r["replay_matches"]  # the learned policy replayed on the seeds scores as its evaluation did
        P = json.loads((out / "cells" / f"policy_mean__s{r['seed']}.json").read_text())
        assert [e["seed"] for e in P["mean_latent_eval"]] == seeds and P["state_std"] >= 0
    # the constant latent's episodes are the episodes `evaluate` plays: z = 0 scores as the zero-latent policy
    env = sm.build_env("assembly/J10R3", None, time_noise=0.3)
    mine = [e["objective"] for e in sm.latent_episodes(env, np.zeros(env.action_space.shape[0]), seeds)]
    ref = evaluate("assembly/J10R3", policy="zero-latent", episodes=2, seed=20_000, env_options={"time_noise": 0.3})
    assert mine == [e["objective"] for e in ref.episodes]
    assert mine[0] != mine[1]  # the noise makes the two episodes differ (else "same episodes" says nothing)
    assert s["margin"]["n"] == 2 and s["margin"]["mean"] == pytest.approx(np.mean([r["margin"] for r in s["per_seed"]]))


def test_rerun_reads_the_cells_and_refuses_another_setting(smoke):
    out, args, s = smoke
    before = {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()}
    again = sm.main(args)
    assert again["margin"] == s["margin"]
    assert {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()} == before
    with pytest.raises(UserError, match="eval_seed=20000, not 30000"):
        sm.main([*args, "--eval-seed", "30000"])


def test_mismatched_episodes_are_refused(smoke):
    out, args, _ = smoke
    a = sm.parse(args)
    L = [json.loads((out / "cells" / "learned__s0.json").read_text())]
    C = [json.loads((out / "cells" / "constant__s0.json").read_text())]
    C[0]["eval"] = C[0]["eval"][::-1]
    with pytest.raises(RuntimeError, match="other episodes"):
        sm.summarise(a, {"time_noise": 0.3}, L, C, {}, [])


def test_init_search_counts_the_search_in_the_learners_budget(tmp_path):
    from cps_lirl.agents.search import cem_search
    from cps_lirl.experiments.rollout import run_episode
    from cps_lirl.experiments.run import SEARCH_EPISODE, episode_seed

    s = sm.main(["assembly/J10R3", "--env-opt", "breakdown_p=0.03", "--smoke", "--seeds", "0", "--init-search", "4",
                 "--out", str(tmp_path)])
    L = json.loads((tmp_path / "cells" / "learned__s0.json").read_text())
    C = json.loads((tmp_path / "cells" / "constant__s0.json").read_text())
    assert L["train_steps"] == sm.training_steps(Path(L["run"])) + L["init_search_steps"] == C["budget"]
    # the search of the start replayed here (train's: float32 latents, pop 2, its own seeds) plays those steps
    env = sm.build_env("assembly/J10R3", None, breakdown_p=0.03)
    steps = []

    def score(z, seed):
        m = run_episode(env, lambda _o, _a: z.astype(np.float32), seed)
        steps.append(int(m["steps"]))
        return m

    cem_search(score, env.action_space.shape[0], 2, 2, 1, 0.5, seed=0,
               seeds_of=lambda i: [episode_seed(0, SEARCH_EPISODE + i)])
    assert L["init_search_steps"] == sum(steps) and len(steps) == 4
    assert s["per_seed"][0]["train_steps"] == L["train_steps"]


def test_selection_counts_in_the_learners_budget(tmp_path):
    sm.main(["assembly/J10R3", "--env-opt", "time_noise=0.3", "--smoke", "--seeds", "0", "--select-every", "1",
             "--select-episodes", "2", "--out", str(tmp_path)])
    L = json.loads((tmp_path / "cells" / "learned__s0.json").read_text())
    sel = sum(int(r["env_steps"]) for r in iter_rows(Path(L["run"]) / "selection.csv"))
    assert sel > 0 and L["selection_steps"] == sel
    assert L["train_steps"] == sm.training_steps(Path(L["run"])) + sel
    assert json.loads((tmp_path / "cells" / "constant__s0.json").read_text())["budget"] == L["train_steps"]
    assert json.loads((tmp_path / "margin.json").read_text())["per_seed"][0]["replay_matches"]  # best.pt replayed
