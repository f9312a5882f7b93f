"""The README's first run (issue 21): the mechanisms tried to make 20 DDPG episodes on J10R3 learn.

``n_step``: the critic's n-step target on hand-worked trajectories (rows rewritten to their windows, the
bootstrap's discount per row, the episode's end, a cut episode, streams, checkpoints). Greedy checkpoint
selection (``--select-every``): it keeps the best checkpoint and counts the env steps its rollouts cost.
``warmup="episode"``: the random phase holds one latent per episode.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from cps_lirl.agents.base import Transition
from cps_lirl.agents.ddpg import DDPGAgent
from cps_lirl.errors import ConfigError
from cps_lirl.experiments.run import RunConfig, evaluate, train
from cps_lirl.experiments.rundir import iter_rows


def _t(i: float, reward: float, terminated: bool = False, truncated: bool = False) -> Transition:
    """Observation ``[i]``, next observation ``[i + 1]``."""
    return Transition(np.array([i], np.float32), np.zeros(1, np.float32), float(reward), np.array([i + 1], np.float32),
                      terminated, truncated, 0.0, None)


def _agent(**kw) -> DDPGAgent:
    return DDPGAgent(1, 1, seed=0, learning_starts=1000, buffer_size=1000, **kw)


def test_n_step_rows_of_a_hand_worked_3_step_episode():
    # rewards 1, 2, 4 then the end; gamma 0.5, n 2:
    # row 0: 1 + 0.5 * 2 = 2, bootstraps from s_2 with 0.25; row 1: 2 + 0.5 * 4 = 4, ends (done);
    # row 2: 4, ends (done), its one-step discount 0.5
    ag = _agent(n_step=2, gamma=0.5)
    ag.observe(_t(0, 1.0))
    ag.observe(_t(1, 2.0))
    b = ag.buffer
    assert b.reward[0] == 2.0 and b.next_obs[0, 0] == 2.0 and ag._disc[0] == 0.25 and b.done[0] == 0
    assert b.reward[1] == 2.0 and b.next_obs[1, 0] == 2.0  # its window is still open: a one-step row
    ag.observe(_t(2, 4.0, terminated=True))
    np.testing.assert_array_equal(b.reward[:3], [2.0, 4.0, 4.0])
    np.testing.assert_array_equal(b.next_obs[:3, 0], [2.0, 3.0, 3.0])
    np.testing.assert_array_equal(b.done[:3], [0.0, 1.0, 1.0])
    np.testing.assert_array_equal(ag._disc[:3], [0.25, 0.25, 0.5])
    assert ag._open == {}


def test_n_step_target_is_the_window_return_plus_the_discounted_bootstrap():
    ag = _agent(n_step=3, gamma=0.9)
    for i, r in enumerate((1.0, 2.0, 3.0, 4.0)):
        ag.observe(_t(i, r))
    # row 0 = 1 + 0.9 * 2 + 0.81 * 3, next observation s_3, bootstrap 0.729 Q'(s_3, mu'(s_3))
    assert ag.buffer.reward[0] == pytest.approx(1 + 0.9 * 2 + 0.81 * 3)
    assert ag.buffer.next_obs[0, 0] == 3.0 and ag._disc[0] == pytest.approx(0.729)
    batch = ag.buffer.sample(64, np.random.default_rng(0), ag.device)
    y = ag.critic_target(batch)
    with torch.no_grad():
        q = {i: ag.critic_t(s, ag.actor_t(s)).item() for i in (3.0, 4.0) for s in [torch.tensor([[i]])]}
    want = {0: 1 + 0.9 * 2 + 0.81 * 3 + 0.729 * q[3.0], 1: 2 + 0.9 * 3 + 0.81 * 4 + 0.729 * q[4.0],
            2: 3 + 0.9 * q[3.0], 3: 4 + 0.9 * q[4.0]}  # rows 2, 3: windows still open, one-step rows
    assert set(batch.index.tolist()) == {0, 1, 2, 3}
    for k, row in enumerate(batch.index.tolist()):
        assert float(y[k]) == pytest.approx(want[row], rel=1e-5), row


def test_n_step_cut_episode_bootstraps_over_its_short_windows_and_streams_stay_apart():
    ag = _agent(n_step=3, gamma=0.5)
    ag.observe(_t(0, 1.0), "a")
    ag.observe(_t(10, 8.0), "b")
    ag.observe(_t(1, 2.0, truncated=True), "a")  # cut after 2 steps: windows of 2 and 1, no end flag
    b = ag.buffer  # rows: 0 a, 1 b, 2 a
    np.testing.assert_array_equal(b.reward[[0, 2]], [1 + 0.5 * 2, 2.0])
    np.testing.assert_array_equal(b.next_obs[[0, 2], 0], [2.0, 2.0])
    np.testing.assert_array_equal(b.done[[0, 2]], [0.0, 0.0])
    np.testing.assert_array_equal(ag._disc[[0, 2]], [0.25, 0.5])
    assert b.reward[1] == 8.0 and ag._open == {"b": [1]}


def test_n_step_one_is_the_one_step_target_and_n_step_checkpoints_resume(tmp_path):
    one = _agent()
    assert one._disc is None and "nstep_disc" not in one.state_dict()
    ag = _agent(n_step=2, gamma=0.5)
    ag.observe(_t(0, 1.0))
    ag.observe(_t(1, 2.0))
    ag.observe(_t(2, 4.0))  # open: row 2 (row 1's window is complete)
    ag.save(tmp_path / "a.pt")
    back = _agent(n_step=2, gamma=0.5)
    back.load(tmp_path / "a.pt")
    assert back._open == {0: [2]}
    np.testing.assert_array_equal(back._disc[:3], [0.25, 0.25, 0.5])
    back.observe(_t(3, 8.0, terminated=True))
    assert back.buffer.reward[2] == 4.0 + 0.5 * 8.0 and back.buffer.done[2] == 1.0


def test_n_step_refuses_mc_mix():
    with pytest.raises(ConfigError, match="n_step"):
        _agent(n_step=3, mc_mix=0.5)


def test_selection_keeps_the_best_checkpoint_and_counts_its_env_steps(tmp_path):
    cfg = lambda n: RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=n, seed=1, alpha=0.5,  # noqa: E731
                              checkpoint_every=1, select_every=1, select_initial=True,
                              agent_options={"learning_starts": 40, "batch_size": 32})
    run = train(cfg(3), tmp_path / "a", progress=False)
    sel = [(int(r["episodes_done"]), float(r["score"]), int(r["env_steps"])) for r in iter_rows(run / "selection.csv")]
    assert [e for e, _, _ in sel] == [0, 1, 2, 3] and all(n > 0 for _, _, n in sel)  # updates from the first episode
    best = json.loads((run / "best.json").read_text())
    k = max(range(len(sel)), key=lambda i: (sel[i][1], -i))  # the first of the best scores
    assert (best["episodes_done"], best["score"]) == sel[k][:2]
    assert best["selection_env_steps"] == sum(n for _, _, n in sel[:k + 1])
    assert best["selection_env_steps_total"] == sum(n for _, _, n in sel)
    # a deterministic plant: best.pt's greedy episode reproduces its score, and its length is what was counted
    m = evaluate(str(run), episodes=1).summary()["mean"]
    assert m["return"] == pytest.approx(best["score"], abs=1e-9)
    assert m["charts/length"] == sel[k][2] > 0
    # the training's own step count leaves the selection out: 3 training episodes' steps
    steps = [int(float(r["charts/steps"])) for r in iter_rows(run / "episodes.csv")]
    assert steps[-1] == sum(int(float(r["charts/length"])) for r in iter_rows(run / "episodes.csv"))
    # resumed from episode 2, the count goes on from the kept rows
    train(cfg(2), tmp_path / "b", progress=False)
    resumed = train(cfg(3), tmp_path / "b", resume=True, progress=False)
    assert (resumed / "selection.csv").read_text() == (run / "selection.csv").read_text()
    assert json.loads((resumed / "best.json").read_text()) == best


def test_selection_does_not_play_an_unchanged_policy_again(tmp_path):
    # no update in 2 episodes (learning_starts above their steps): the policy scored at 0 is scored again for free
    run = train(RunConfig(scenario="assembly/J10R3", agent="lirl-ddpg", episodes=2, seed=0, alpha=0.5, select_every=1,
                          select_initial=True, agent_options={"learning_starts": 1000}), tmp_path, progress=False)
    sel = [(int(r["episodes_done"]), float(r["score"]), int(r["env_steps"])) for r in iter_rows(run / "selection.csv")]
    assert [e for e, _, _ in sel] == [0, 1, 2] and sel[1][1] == sel[2][1] == sel[0][1]
    assert sel[0][2] > 0 and sel[1][2] == sel[2][2] == 0
    assert json.loads((run / "best.json").read_text())["selection_env_steps_total"] == sel[0][2]


def test_episode_warmup_holds_one_uniform_latent_per_episode_and_step_warmup_does_not():
    ag = DDPGAgent(1, 3, seed=0, warmup="episode", learning_starts=8, buffer_size=100)
    obs = np.zeros(1, np.float32)
    first = [ag.act(obs) for _ in range(3)]
    assert all(np.array_equal(z, first[0]) for z in first) and np.all(np.abs(first[0]) <= 1)
    for i in range(3):
        ag.observe(_t(i, 0.0, terminated=i == 2))
    second = ag.act(obs)
    assert not np.array_equal(second, first[0])  # the next episode draws its own
    assert np.array_equal(ag.act(obs), second)
    for i in range(5):
        ag.observe(_t(i, 0.0))
    assert len(ag.buffer) == 8  # the random phase is over: the actor's latent plus noise, step by step
    assert not np.array_equal(ag.act(obs), ag.act(obs))
    step = DDPGAgent(1, 3, seed=0, learning_starts=8, buffer_size=100)
    assert not np.array_equal(step.act(obs), step.act(obs))
