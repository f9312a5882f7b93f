"""Stable-Baselines3 PPO and SAC as external learners (``cps_lirl.agents.sb3``): runs through ``train`` with our
episode rows and zero violations, ``evaluate`` on the run directory, data-only checkpoints, resume, options."""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

pytest.importorskip("stable_baselines3", reason="Stable-Baselines3 is not installed (pip install 'cps-lirl[sb3]')")

from stable_baselines3.common.env_checker import check_env  # noqa: E402

from cps_lirl.agents.policies import ZeroLatentPolicy  # noqa: E402
from cps_lirl.errors import ConfigError, UserError  # noqa: E402
from cps_lirl.experiments.rollout import Flattener, run_episode  # noqa: E402
from cps_lirl.experiments.run import RunConfig, build_agent, evaluate, train  # noqa: E402
from cps_lirl.registry import AGENTS, make_env  # noqa: E402

#: small budgets: PPO updates after 32 steps, SAC learns after 20 (an assembly/J10R3 episode is ~40 steps)
FAST = {"sb3-ppo": {"n_steps": 32, "batch_size": 16, "n_epochs": 2, "net_arch": [32, 32]},
        "sb3-sac": {"learning_starts": 20, "batch_size": 16, "net_arch": [32, 32], "buffer_size": 5000}}
EPISODES = {"assembly/J10R3": 2, "evgrid/default": 1}
CASES = [(a, s) for a in FAST for s in EPISODES]


def rows(run_dir: Path) -> list[dict[str, str]]:
    with (run_dir / "episodes.csv").open() as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, str], Path]:
    torch.set_num_threads(1)
    out = tmp_path_factory.mktemp("sb3")
    return {(a, s): train(RunConfig(s, a, episodes=EPISODES[s], checkpoint_every=1, agent_options=FAST[a]),
                          out=out, progress=False)
            for a, s in CASES}


@pytest.mark.parametrize("scenario", list(EPISODES))
def test_check_env_passes(scenario: str) -> None:
    check_env(make_env(scenario), warn=False)


@pytest.mark.parametrize("agent,scenario", CASES)
def test_train_writes_our_rows_with_zero_violations(runs, agent: str, scenario: str) -> None:
    run_dir = runs[agent, scenario]
    got = rows(run_dir)
    assert [int(r["episode"]) for r in got] == list(range(EPISODES[scenario]))
    env = make_env(scenario)
    ours = run_episode(env, lambda o, a: ZeroLatentPolicy().act(env, o, a), 0)  # the keys our own loop writes
    assert set(ours) | {"episode", "charts/steps"} <= set(got[0])
    for r in got:
        assert float(r["cost/episode"]) == 0.0 and float(r["violations"]) == 0.0
    assert any(k.startswith("losses/") and got[-1][k] != "" for k in got[-1])  # SB3 has learned by the last row
    steps = np.cumsum([float(r["charts/length"]) for r in got])
    assert [float(r["charts/steps"]) for r in got] == list(steps)
    ck = torch.load(run_dir / "final.pt", weights_only=True)  # data only: no code is unpickled
    assert ck["agent"] == agent and ck["state"]["episodes"] == EPISODES[scenario]
    assert ck["state"]["num_timesteps"] == steps[-1] == ck["steps"]
    files = sorted(p.name for p in (run_dir / "checkpoints").glob("ep*.pt"))
    assert files == [f"ep{i:06d}.pt" for i in range(1, EPISODES[scenario] + 1)]
    cfg = json.loads((run_dir / "config.json").read_text())
    assert cfg["agent_config"]["net_arch"] == [32, 32] and cfg["run"]["agent"] == agent


@pytest.mark.parametrize("agent", list(FAST))
def test_evaluate_run_dir(runs, agent: str, tmp_path: Path) -> None:
    run_dir = runs[agent, "assembly/J10R3"]
    res = evaluate(str(run_dir), episodes=2, export=tmp_path / "export")
    assert len(res.episodes) == 2 and all(e["cost/episode"] == 0 for e in res.episodes)
    assert (run_dir / "evaluation.json").is_file() and res.exported
    again = evaluate(str(run_dir), episodes=2)  # the greedy policy is deterministic
    assert [e["charts/episodic_return"] for e in again.episodes] == [e["charts/episodic_return"] for e in res.episodes]


@pytest.mark.parametrize("agent", list(FAST))
def test_checkpoint_round_trip_gives_identical_actions(runs, agent: str, tmp_path: Path) -> None:
    run_dir = runs[agent, "assembly/J10R3"]
    env = make_env("assembly/J10R3")
    flat = Flattener(env.observation_space)
    obs = [flat(env.reset(seed=s)[0]) for s in range(5)]
    trained = build_agent(agent, env, 1, FAST[agent], "cpu")
    trained.load(run_dir / "final.pt")
    trained.save(tmp_path / "again.pt")
    fresh = build_agent(agent, env, 2, FAST[agent], "cpu")
    before = [fresh.act(o, explore=False) for o in obs]
    want = [trained.act(o, explore=False) for o in obs]
    assert not all(np.array_equal(a, b) for a, b in zip(before, want))  # another seed acts otherwise
    fresh.load(tmp_path / "again.pt")
    assert all(np.array_equal(fresh.act(o, explore=False), w) for o, w in zip(obs, want))
    sd_a, sd_b = trained.model.policy.state_dict(), fresh.model.policy.state_dict()
    assert all(torch.equal(sd_a[k], sd_b[k]) for k in sd_a)
    fresh.load(tmp_path / "again.pt")  # the exploration noise is in the checkpoint too
    noisy = [fresh.act(o, explore=True) for o in obs]
    fresh.load(tmp_path / "again.pt")
    assert all(np.array_equal(fresh.act(o, explore=True), n) for o, n in zip(obs, noisy))


@pytest.mark.parametrize("agent", list(FAST))
def test_resumed_run_continues_its_episode_count(agent: str, tmp_path: Path, one_thread) -> None:
    cfg = RunConfig("assembly/J10R3", agent, episodes=2, checkpoint_every=1, agent_options=FAST[agent])
    run_dir = train(cfg, out=tmp_path / "cut", progress=False)
    (run_dir / "final.pt").unlink()  # killed after its last checkpoint
    cfg.episodes = 3
    assert train(cfg, out=run_dir, resume=True, progress=False) == run_dir
    got = rows(run_dir)
    assert [int(r["episode"]) for r in got] == [0, 1, 2]
    st = torch.load(run_dir / "final.pt", weights_only=True)["state"]
    assert st["episodes"] == 3 and st["num_timesteps"] == sum(float(r["charts/length"]) for r in got)
    if agent == "sb3-sac":  # replay buffer, networks, optimisers and generators restored: the same run
        assert int(st["replay"]["pos"]) == st["num_timesteps"]
        full = train(RunConfig("assembly/J10R3", agent, episodes=3, checkpoint_every=1, agent_options=FAST[agent]),
                     out=tmp_path / "full", progress=False)
        assert rows(full) == got


@pytest.mark.parametrize("agent,options", [("sb3-ppo", {"n_steps": 0}), ("sb3-ppo", {"bogus": 1}),
                                           ("sb3-ppo", {"activation": "gelu"}), ("sb3-sac", {"ent_coef": "often"}),
                                           ("sb3-sac", {"ent_coef": "auto_-1"}), ("sb3-sac", {"tau": 2.0})])
def test_bad_option_is_a_config_error(agent: str, options: dict, tmp_path: Path) -> None:
    with pytest.raises(ConfigError):
        train(RunConfig("assembly/J10R3", agent, episodes=1, agent_options=options), out=tmp_path, progress=False)
    assert not any(tmp_path.iterdir())  # refused before a run directory exists


@pytest.mark.slow  # two full evgrid/default-parallel days per agent: 4-25 s on the shared 2-core machine
@pytest.mark.parametrize("agent", list(FAST))
def test_multiagent_scenario_shares_one_policy(agent: str, tmp_path: Path, one_thread) -> None:
    env = make_env("evgrid/default-parallel")
    n_agents = len(env.possible_agents)
    run_dir = train(RunConfig("evgrid/default-parallel", agent, episodes=1, agent_options=FAST[agent]),
                    out=tmp_path, progress=False)
    (row,) = rows(run_dir)
    assert float(row["cost/episode"]) == 0.0 and float(row["violations"]) == 0.0
    st = torch.load(run_dir / "final.pt", weights_only=True)["state"]
    assert st["num_timesteps"] == n_agents * float(row["charts/length"])  # each agent one sub-env of the VecEnv
    if agent == "sb3-sac":
        assert tuple(st["replay"]["rewards"].shape) == (float(row["charts/length"]), n_agents)
    res = evaluate(str(run_dir), episodes=1)  # our parallel loop, every agent acting with the shared policy
    assert res.episodes[0]["cost/episode"] == 0


def test_refused_settings_are_one_line_errors(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="num_envs"):
        train(RunConfig("assembly/J10R3", "sb3-sac", episodes=1, num_envs=2), out=tmp_path, progress=False)
    assert not any(tmp_path.iterdir())


def test_missing_sb3_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    from cps_lirl.agents import sb3

    assert AGENTS.options_class("sb3-ppo") is sb3.SB3PPOConfig  # listing and options need no SB3
    monkeypatch.setitem(sys.modules, "stable_baselines3", None)  # import fails as if not installed
    with pytest.raises(UserError, match=r"pip install 'cps-lirl\[sb3\]'"):
        build_agent("sb3-ppo", make_env("assembly/J10R3"), 0, {})
