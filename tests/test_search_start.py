"""The constant-latent search (CEM) and the learner start it gives (``RunConfig.init_search``)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from cps_lirl.agents.ddpg import DDPGAgent
from cps_lirl.agents.ppo import PPOAgent
from cps_lirl.agents.search import cem_search
from cps_lirl.cli import main
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.rollout import run_episode
from cps_lirl.experiments.run import RunConfig, build_env, evaluate, train


def _quadratic(target: np.ndarray):
    def score(z: np.ndarray, _seed: int) -> dict[str, float]:
        return {"charts/episodic_return": -float(np.sum((z - target) ** 2)), "violations": 0}
    return score


def test_cem_finds_the_maximum_of_a_hand_worked_quadratic_and_is_seeded():
    target = np.array([0.6, -0.3, 0.9, 0.0])
    res = cem_search(_quadratic(target), 4, iterations=20, pop=16, elite=4, init_std=0.5, seed=1)
    assert np.allclose(res.latent, target, atol=0.08), res.latent
    assert res.score == pytest.approx(-float(np.sum((res.latent - target) ** 2)))
    assert res.episodes == 20 * 16 and len(res.history) == 20
    assert res.history[-1] >= res.history[0]
    again = cem_search(_quadratic(target), 4, iterations=20, pop=16, elite=4, init_std=0.5, seed=1)
    assert np.array_equal(again.latent, res.latent)
    other = cem_search(_quadratic(target), 4, iterations=20, pop=16, elite=4, init_std=0.5, seed=2)
    assert not np.array_equal(other.latent, res.latent)


def test_cem_stays_in_the_latent_box():
    res = cem_search(_quadratic(np.full(3, 5.0)), 3, iterations=15, pop=16, elite=4, init_std=1.0, seed=0)
    assert np.all(np.abs(res.latent) <= 1.0)
    assert np.allclose(res.latent, 1.0, atol=0.05)  # the box's corner nearest the target


@pytest.mark.parametrize("kw, field", [({"pop": 1}, "pop"), ({"elite": 4, "pop": 4}, "elite"),
                                       ({"init_std": 0.0}, "init_std")])
def test_cem_bad_settings_name_the_field(kw, field):
    args = {"iterations": 2, "pop": 8, "elite": 2, "init_std": 0.5, **kw}
    with pytest.raises(ConfigError, match=field):
        cem_search(_quadratic(np.zeros(2)), 2, **args)


@pytest.mark.parametrize("cls", [DDPGAgent, PPOAgent])
def test_start_at_makes_the_greedy_policy_propose_the_latent_in_every_state(cls):
    z = np.array([0.9, -0.5, 0.0, 1.0, -1.0])
    agent = cls(obs_dim=6, act_dim=5, seed=0)
    agent.start_at(z)
    rng = np.random.default_rng(0)
    for _ in range(5):
        a = agent.act(rng.normal(0, 3, 6).astype(np.float32), explore=False)
        assert np.allclose(a, np.clip(z, -0.995, 0.995), atol=0.02), a


def test_ddpg_prefill_fills_the_buffer_and_skips_the_random_phase():
    agent = DDPGAgent(obs_dim=2, act_dim=3, seed=0, learning_starts=10, batch_size=4, noise_std=0.0, noise_final=0.0)
    agent.start_at(np.array([0.5, 0.5, 0.5]))
    o = np.zeros(2, np.float32)
    from cps_lirl.agents.base import Transition

    agent.prefill([Transition(o, np.full(3, 0.5, np.float32), 1.0, o, False, False, 0.0)] * 12)
    assert len(agent.buffer) == 12 and agent.steps == 0
    # without noise the exploring action is the actor's, not a uniform draw
    assert np.allclose(agent.act(o, explore=True), 0.5, atol=0.02)


def _pull_away(anchor_penalty: float) -> tuple[DDPGAgent, np.ndarray]:
    """One-step episodes whose reward is the latent's sum: the critic learns to push every entry to +1."""
    from cps_lirl.agents.base import Transition

    agent = DDPGAgent(obs_dim=2, act_dim=3, seed=0, learning_starts=64, batch_size=32, actor_lr=3e-3,
                      anchor_penalty=anchor_penalty)
    z0 = np.full(3, -0.5)
    agent.start_at(z0)
    rng = np.random.default_rng(0)
    o = np.zeros(2, np.float32)
    zs = rng.uniform(-1, 1, (256, 3)).astype(np.float32)
    agent.prefill([Transition(o, z, float(z.sum()), o, True, False, 0.0) for z in zs])
    for _ in range(200):
        agent.update()
    return agent, agent.act(o, explore=False) - z0


def test_anchor_penalty_keeps_the_actor_near_its_start():
    """Without the anchor the actor follows the critic far from the start; with it, the actor moves to where
    the critic's slope (1 per entry) meets the penalty's (2 w d): about 1 / (2 w) = 0.05 for w = 10."""
    _, free = _pull_away(0.0)
    anchored, near = _pull_away(10.0)
    assert np.all(free > 0.6), free
    assert np.allclose(near, 0.05, atol=0.03), near
    again = DDPGAgent(obs_dim=2, act_dim=3, seed=1, anchor_penalty=10.0)
    again.load_state_dict(anchored.state_dict())  # a resumed run keeps its anchor
    assert torch.allclose(again._anchor, torch.full((3,), -0.5))


def test_ddpg_buffer_smaller_than_learning_starts_is_refused():
    with pytest.raises(ConfigError, match="buffer_size"):
        DDPGAgent(obs_dim=2, act_dim=3, buffer_size=10, learning_starts=20)


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_training_from_a_searched_start_scores_it_first_and_never_ends_worse(tmp_path):
    cfg = lambda n: RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=n, seed=2, alpha=0.9,  # noqa: E731
                              checkpoint_every=2, select_every=2, init_search=16, init_search_pop=8,
                              agent_options={"learning_starts": 40, "batch_size": 32})
    run = train(cfg(4), tmp_path / "a", progress=False)
    search = json.loads((run / "search.json").read_text())
    assert search["episodes"] == 16 and search["violations"] == 0 and len(search["history"]) == 2
    # the searched latent, played as a constant, scores what the search recorded (a deterministic plant)
    env = build_env("assembly/J10R3", 0.9)
    z = np.asarray(search["latent"], np.float32)
    m = run_episode(env, lambda _o, _a: z, 0)
    assert m["charts/episodic_return"] == pytest.approx(search["score"], abs=1e-9)
    assert m["violations"] == 0
    # the started policy is scored before the first episode, within the start's tolerance of the search
    sel = _rows(run / "selection.csv")
    assert int(sel[0]["episodes_done"]) == 0
    assert float(sel[0]["score"]) == pytest.approx(search["score"], abs=0.05)
    best = json.loads((run / "best.json").read_text())
    assert best["score"] >= float(sel[0]["score"])
    assert evaluate(str(run), episodes=1).summary()["mean"]["violations"] == 0
    # resume repeats the uninterrupted run (the search is not repeated once a checkpoint exists)
    train(cfg(2), tmp_path / "b", progress=False)
    resumed = train(cfg(4), tmp_path / "b", resume=True, progress=False)
    assert (resumed / "selection.csv").read_text() == (run / "selection.csv").read_text()
    assert [r["return"] for r in _rows(resumed / "episodes.csv")] == [r["return"] for r in _rows(run / "episodes.csv")]
    assert torch.equal(torch.load(resumed / "final.pt", weights_only=False)["state"]["actor"]["net.4.bias"],
                       torch.load(run / "final.pt", weights_only=False)["state"]["actor"]["net.4.bias"])


@pytest.mark.parametrize("argv, needle", [
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--init-search", "-3"], "init_search"),
    (["train", "assembly/J10R3", "--agent", "lirl-ddpg", "--episodes", "1", "--init-search", "5",
      "--init-search-pop", "8"], "episodes"),
    (["sweep", "alpha", "--scales", "J10R3", "--init-search", "160,J99R9=5"], "init_search"),
    (["sweep", "alpha", "--scales", "J10R3", "--init-search", "x"], "--init-search"),
])
def test_bad_search_settings_are_one_line_and_write_nothing(argv, needle, tmp_path, capsys):
    code = main(argv + ["--out", str(tmp_path)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and needle in err, err
    assert list(tmp_path.iterdir()) == []
