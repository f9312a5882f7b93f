"""The README's first run (issue 21): the train summary's margins over the random feasible policy and the domain's
rule, computed on the trained policy's own evaluation episodes (:mod:`cps_lirl.experiments.margins`)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.agents.ddpg import DDPGAgent
from cps_lirl.cli import main
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.margins import margin_lines, margin_policies, reference_margins
from cps_lirl.experiments.run import evaluate
from cps_lirl.registry import TRAIN_DEFAULTS, train_defaults


def _run_dir(tmp_path):
    (run,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    return run


def test_train_summary_compares_random_and_dispatch_on_the_evaluation_seeds(tmp_path, capsys):
    assert main(["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--eval-episodes", "2",
                 "--set", "learning_starts=1000", "--out", str(tmp_path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    run = _run_dir(tmp_path)
    ev = json.loads((run / "evaluation.json").read_text())
    mg = json.loads((run / "margins.json").read_text())
    assert ev["settings"]["seed"] == 10_000 and ev["n_episodes"] == 2
    assert mg["seeds"] == [10_000, 10_001]
    assert set(mg["references"]) == {"random", "dispatch"}
    for name in ("random", "dispatch"):  # the same episodes as `cps-lirl evaluate SCENARIO --policy NAME`
        direct = evaluate("assembly/J10R3", policy=name, episodes=2, seed=10_000)
        want = [e["objective"] for e in direct.episodes]
        assert [e["objective"] for e in mg["references"][name]["episodes"]] == pytest.approx(want, abs=1e-12)
        for k in ("objective", "makespan", "energy"):
            assert mg["references"][name]["diff"][k] == pytest.approx(ev["mean"][k] - np.mean(
                [e[k] for e in direct.episodes]), abs=1e-9)
    # random draws its latents from the episode's seed: other seeds give other episodes (the check above can fail)
    other = evaluate("assembly/J10R3", policy="random", episodes=2, seed=20_000)
    assert [e["objective"] for e in other.episodes] != pytest.approx(
        [e["objective"] for e in mg["references"]["random"]["episodes"]], abs=1e-6)
    d_r, d_d = mg["references"]["random"]["diff"]["objective"], mg["references"]["dispatch"]["diff"]["objective"]
    assert "random on the same 2 episodes (seeds 10000-10001): objective" in out
    assert "dispatch on the same 2 episodes (seeds 10000-10001): objective" in out
    assert f"trained policy, objective (higher is better): {d_r:+.2f} over random, {d_d:+.2f} over dispatch" in out
    assert "  makespan: " in out and "  energy: " in out


def test_margins_off_prints_and_writes_none_and_set_overrides_the_train_defaults(tmp_path, capsys):
    assert main(["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--eval-episodes", "1",
                 "--set", "learning_starts=1000", "--set", "mc_mix=0.5", "--margins", "off", "--out", str(tmp_path),
                 "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "evaluation over 1 episodes" in out
    assert " over random" not in out and "on the same" not in out
    run = _run_dir(tmp_path)
    assert not (run / "margins.json").exists()
    # the domain's train defaults, recorded as if set, with --set's value over them
    cfg = json.loads((run / "config.json").read_text())
    assert cfg["run"]["agent_options"] == {**TRAIN_DEFAULTS[("assembly", "lirl-ddpg")], "mc_mix": 0.5,
                                           "learning_starts": 1000}
    assert cfg["agent_config"]["noise_type"] == "episode" and cfg["agent_config"]["warmup"] == "episode"
    assert "lirl-ddpg on assembly: warmup=episode, noise_type=episode, noise_std=0.5, mc_mix=0.5" in out


def test_train_defaults_only_where_measured():
    assert train_defaults("assembly/J10R3", "lirl-ddpg") == TRAIN_DEFAULTS[("assembly", "lirl-ddpg")]
    assert train_defaults("assembly/J10R3", "lirl-td3") == {}
    assert train_defaults("evgrid/default", "lirl-ddpg") == {}
    assert train_defaults("traffic/grid3x5", "lirl-ddpg") == {}
    assert DDPGAgent(3, 2).cfg.noise_type == "gaussian"  # the agent's own defaults are unchanged


def test_which_domains_are_compared():
    assert margin_policies("assembly/J10R3") == ("random", "dispatch")
    assert margin_policies("evgrid/default") == ("random", "edf")
    assert margin_policies("traffic/grid3x5") == ()  # full simulations: only on request
    assert margin_policies("traffic/grid3x5", "on") == ("random", "max-pressure")
    assert margin_policies("assembly/J10R3", "off") == ()
    with pytest.raises(ConfigError, match="margins"):
        margin_policies("assembly/J10R3", "sometimes")


def test_margin_lines_follow_the_metric_sense_and_a_chosen_seed():
    # a trained "policy" that is the zero latent on seeds 300-301: its margin over itself is 0, over random the
    # difference of the two evaluations on those seeds
    zero = evaluate("assembly/J10R3", policy="zero-latent", episodes=2, seed=300)
    ms = reference_margins("assembly/J10R3", zero, None, {})
    assert [m.seeds for m in ms] == [[300, 301], [300, 301]]
    rnd = evaluate("assembly/J10R3", policy="random", episodes=2, seed=300)
    want = zero.summary()["mean"]["objective"] - rnd.summary()["mean"]["objective"]
    assert ms[0].diff["objective"] == pytest.approx(want, abs=1e-12)
    lines = margin_lines("assembly/J10R3", ms)
    assert lines[2] == (f"trained policy, objective (higher is better): {ms[0].diff['objective']:+.2f} over random, "
                        f"{ms[1].diff['objective']:+.2f} over dispatch")


@pytest.mark.slow
def test_the_readme_main_job_beats_random_and_dispatch(tmp_path, capsys):
    """The README's main job (``cps-lirl train assembly/J10R3 --agent lirl-ddpg --episodes 150``, seed 0, the
    domain's train defaults) against the random feasible policy and dispatch on its 3 evaluation episodes. Measured
    2026-12-18: objective 10.18 against random 8.83 and dispatch 7.89 (+1.35 / +2.29); asked for: +0.5 and +1.5
    (seeds 0-5 ranged 9.71-10.18, see docs/experiments.md). 45-80 s on 2 loaded cores."""
    assert main(["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "150", "--seed", "0",
                 "--out", str(tmp_path), "--no-progress"]) == 0
    mg = json.loads((_run_dir(tmp_path) / "margins.json").read_text())
    assert mg["references"]["random"]["diff"]["objective"] > 0.5
    assert mg["references"]["dispatch"]["diff"]["objective"] > 1.5
    assert "over random" in capsys.readouterr().out


def test_a_rule_that_does_not_run_on_the_env_is_said_and_the_others_still_compared():
    # the EV rules are station-wide: on the per-charger env edf is refused (one line), random still runs
    opts = {"horizon": 8}
    trained = evaluate("evgrid/default-parallel", policy="random", episodes=1, seed=10_000, env_options=opts)
    ms = reference_margins("evgrid/default-parallel", trained, None, opts)
    assert [m.policy for m in ms] == ["random", "edf"]
    assert not ms[0].skipped and ms[0].diff["revenue"] == pytest.approx(0.0, abs=1e-12)  # random against itself
    assert "station-wide" in ms[1].skipped and ms[1].diff == {}
    lines = margin_lines("evgrid/default-parallel", ms)
    assert lines[1].startswith("edf: not compared (") and lines[2].endswith("+0.00 over random")
